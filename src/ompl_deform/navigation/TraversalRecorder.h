#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/navigation/DeformableSensorModel.h"
#include "ompl_deform/navigation/LaserSimulator.h"
#include "ompl_deform/navigation/OccupancyGrid.h"

namespace ompl_deform::navigation {

class NavigationSetup;

/** \brief How simulated traversals vary around the preferred trajectory. */
struct TraversalSettings {
  /** \brief Standard deviation of the trajectory's lateral offset in m (>= 0). */
  double lateralSd = 0.03;
  /** \brief Standard deviation of the trajectory's heading noise in rad (>= 0): the
      trajectory is turned about its point nearest the reference object. */
  double headingSd = 0.03;
  /** \brief Distance travelled between two scans in m (> 0). */
  double scanSpacing = 0.05;
  /** \brief People per traversal, placed at random where the map is free within
      personRange of the reference object (object frame square), at least personClearance
      from the robot's path at every scan. */
  unsigned people = 0;
  /** \brief Half side of the square around the reference object where people stand (m, > 0). */
  double personRange = 2.0;
  /** \brief Least distance of a person's midpoint from the robot's path in m (>= 0). */
  double personClearance = 0.5;
  /** \brief Largest walking speed in m/s (>= 0); each person walks on a straight line at a
      uniform random speed in [0, walkSpeed] (0: everyone stands). */
  double walkSpeed = 0.2;
  /** \brief Throws NavigationError naming the field if a value is invalid. */
  void validate() const;
};

/** \brief One scan of a traversal with its ground truth. */
struct LabelledScan {
  /** \brief World x, y and heading of the robot. */
  Eigen::Vector3d robotPose = Eigen::Vector3d::Zero();
  /** \brief World pose of the reference object (the model's frame). */
  Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
  /** \brief The scan; every beam carries its ground-truth label. */
  LaserScan scan;
};

/** \brief One simulated traversal. */
struct Traversal {
  /** \brief The perturbed trajectory the robot followed (world, m). */
  std::vector<Eigen::Vector2d> path;
  /** \brief The people at the start of the traversal; each walks along its heading. */
  std::vector<Person> people;
  /** \brief Walking speed of each person in m/s (0: standing). */
  std::vector<double> speeds;
  /** \brief Heading of the preferred trajectory in the reference object's frame (rad) at its
      point nearest the object: the direction of a DeformableSensorModel learnt from it. */
  double direction = 0;
  /** \brief The scans in order of travel. */
  std::vector<LabelledScan> scans;
};

/** \brief A deformable object placed in the world with the contact simulation that deforms it. */
struct DeformablePlacement {
  /** \brief Contact simulation of the object pushed by the robot. */
  cost::ContactSimulatorConstPtr simulator;
  /** \brief World pose of the object frame. */
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/** \brief Simulates traversals of a robot with a laser scanner along a preferred trajectory
    through deformable objects (thesis 6.4.1: the data sets the sensor model is learnt from,
    with ground-truth labels instead of manual ones). Each traversal perturbs the trajectory
    (a lateral offset and a turn about its point nearest the reference object), runs the
    contact simulation of every object along it (DeformedSection), optionally places standing
    or walking people, and scans at a fixed spacing with range noise. The scan plane cuts each
    object LaserSettings::mountHeight above its lowest rest point (the floor). record() is
    const and thread safe. */
class TraversalRecorder {
 public:
  /** \brief Recorder on \p map (may be null) with the objects \p objects (>= 1); the model
      frame is \p objects[\p reference]. Throws NavigationError for invalid settings, no
      object, a null simulator or a reference out of range. */
  TraversalRecorder(OccupancyGridConstPtr map, std::vector<DeformablePlacement> objects,
                    std::size_t reference, const LaserSettings& laser,
                    const TraversalSettings& settings = {});
  /** \brief Recorder for the navigation scene \p setup: its map and all its deformables
      (built-in objects, the scene robot's simulation cylinder, default contact settings);
      the reference object is the one whose origin lies nearest \p trajectory. */
  static TraversalRecorder fromSetup(const NavigationSetup& setup,
                                     const std::vector<Eigen::Vector2d>& trajectory,
                                     const LaserSettings& laser,
                                     const TraversalSettings& settings = {});

  /** \brief One traversal of the world polyline \p trajectory (>= 2 distinct points), noise
      from \p rng. Throws NavigationError for a bad trajectory or people that cannot be
      placed, cost::CostError from the contact simulation. */
  Traversal record(const std::vector<Eigen::Vector2d>& trajectory, std::mt19937& rng) const;
  /** \brief \p count traversals; traversal i draws from std::mt19937 seeded with
      std::seed_seq{seed, i}, so it does not depend on the others. */
  std::vector<Traversal> record(const std::vector<Eigen::Vector2d>& trajectory, unsigned count,
                                unsigned seed) const;

  /** \brief World height of the scan plane through \p object placed at \p pose:
      \p mountHeight above the object's lowest rest point. */
  static double scanHeight(const cost::DeformableObject& object, const Eigen::Isometry3d& pose,
                           double mountHeight);
  /** \brief The objects. */
  const std::vector<DeformablePlacement>& objects() const { return objects_; }
  /** \brief Index of the reference object. */
  std::size_t reference() const { return reference_; }
  /** \brief The laser settings. */
  const LaserSettings& laser() const { return laser_; }
  /** \brief The traversal settings. */
  const TraversalSettings& settings() const { return settings_; }

 private:
  void placePeople(const std::vector<Eigen::Vector3d>& poses, double speed, std::mt19937& rng,
                   Traversal& out) const;
  OccupancyGridConstPtr map_;
  std::vector<DeformablePlacement> objects_;
  std::size_t reference_ = 0;
  LaserSettings laser_;
  TraversalSettings settings_;
};

/** \brief Learn the sensor model of the recordings' reference object (thesis 6.4.1): a
    DeformableSensorModel with cells of \p resolution m over [-\p halfSize, \p halfSize]^2, the
    laser's beam count and the recordings' trajectory direction, to which every scan is
    added (Eq. 6.5 counts and the Gaussian of the deformable ranges). Throws NavigationError
    for no recordings, no scans, or scans of different beam counts. */
DeformableSensorModel learnSensorModel(const std::vector<Traversal>& recordings, double resolution,
                                       double halfSize);

}  // namespace ompl_deform::navigation
