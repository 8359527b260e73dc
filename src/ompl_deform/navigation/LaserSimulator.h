#pragma once
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ompl_deform/navigation/OccupancyGrid.h"

namespace ompl_deform::navigation {

/** \brief What a simulated laser beam hit: the ground truth that replaces the thesis's manual
    labelling (6.4.1). */
enum class BeamClass {
  Map,         ///< an occupied or unknown cell of the static map
  Deformable,  ///< the deformed section of a deformable object
  Person,      ///< a leg of a person (dynamic obstacle)
  Nothing      ///< no hit within the maximum range
};

/** \brief Name of \p c: map, deformable, person, nothing. */
std::string beamClassName(BeamClass c);

/** \brief Settings of the simulated 2D laser scanner (thesis 6.4: a SICK scanner with 180
    beams over 180 degrees at 1 degree, mounted about 0.4 m above the floor). */
struct LaserSettings {
  /** \brief Number of beams (>= 1). */
  unsigned beams = 180;
  /** \brief Opening angle in rad (> 0, <= 2 pi); beam i points at -fov/2 + (i + 0.5) fov /
      beams relative to the scanner's heading. */
  double fov = 3.14159265358979323846;
  /** \brief Largest range in m (> 0); beams that hit nothing report it. */
  double maxRange = 8.0;
  /** \brief Standard deviation of the Gaussian range noise in m (>= 0); noisy ranges are
      clamped to [0, maxRange]. */
  double rangeNoise = 0.01;
  /** \brief Height of the scan plane above the floor in m (the height at which deformable
      objects are cut, see DeformedSection). */
  double mountHeight = 0.4;
  /** \brief Position of the scanner in the robot frame (x forward, y left) in m. */
  Eigen::Vector2d mountOffset = Eigen::Vector2d::Zero();
  /** \brief Throws NavigationError naming the field if a value is invalid. */
  void validate() const;
};

/** \brief One simulated beam. */
struct Beam {
  /** \brief Angle relative to the scanner's heading in rad. */
  double angle = 0;
  /** \brief Measured (noisy) range in m. */
  double range = 0;
  /** \brief Exact distance to what was hit (maxRange if nothing). */
  double trueRange = 0;
  /** \brief Ground-truth class of what was hit. */
  BeamClass label = BeamClass::Nothing;
};

/** \brief One simulated scan. */
struct LaserScan {
  /** \brief World x, y and heading of the scanner. */
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  /** \brief The beams in order of angle. */
  std::vector<Beam> beams;
};

/** \brief A person as two legs (circles) that stand or walk. */
struct Person {
  /** \brief Midpoint between the legs (world, m). */
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /** \brief Walking direction in rad (the legs stand side by side across it). */
  double heading = 0;
  /** \brief Leg radius in m. */
  double legRadius = 0.06;
  /** \brief Distance between the leg centres across the heading in m. */
  double legSeparation = 0.25;
  /** \brief How far the left leg stands ahead of the midpoint along the heading (the right
      leg as far behind) in m; 0: side by side (a walking person alternates its sign). */
  double legOffset = 0;
  /** \brief Centres of the two legs. */
  std::pair<Eigen::Vector2d, Eigen::Vector2d> legs() const;
};

/** \brief A straight 2D segment (world, m), e.g. a piece of a deformed curtain's section. */
struct Segment {
  /** \brief End points. */
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
};

/** \brief Simulated 2D laser range finder over a grid map, people (legs as circles) and the
    sections of deformed objects (segments): each beam reports the nearest hit with its class.
    The map is traversed cell by cell (Amanatides-Woo), so the range to a map obstacle is the
    exact distance to the boundary of the first non-free cell the beam enters; the outside of
    the map counts as nothing. Stateless apart from the scene it is given; scan() is const. */
class LaserSimulator {
 public:
  /** \brief Scanner on \p map (may be null: no static world) with \p settings (validated). */
  LaserSimulator(OccupancyGridConstPtr map, const LaserSettings& settings = {});
  /** \brief The people in the scene. */
  void setPeople(std::vector<Person> people) { people_ = std::move(people); }
  /** \brief The current sections of the deformable objects at the scan height. */
  void setDeformableSections(std::vector<Segment> sections) { sections_ = std::move(sections); }
  /** \brief The current sections of the deformable objects. */
  const std::vector<Segment>& deformableSections() const { return sections_; }
  /** \brief A scan from the robot at world (x, y, yaw) \p robotPose; range noise from \p rng
      (nullptr: exact ranges). */
  LaserScan scan(const Eigen::Vector3d& robotPose, std::mt19937* rng = nullptr) const;
  /** \brief The settings. */
  const LaserSettings& settings() const { return settings_; }

  /** \brief Distance along the ray \p origin + t \p dir (|dir| = 1) to circle (\p centre,
      \p radius), infinity if it misses; 0 if the origin lies inside. */
  static double rayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                          const Eigen::Vector2d& centre, double radius);
  /** \brief Distance along the ray to segment \p s, infinity if it misses (parallel rays
      miss). */
  static double raySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                           const Segment& s);
  /** \brief Distance along the ray to the first non-free cell of the map within \p maxRange
      (infinity if none; 0 if the origin's cell is not free). */
  double rayMap(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double maxRange) const;

 private:
  OccupancyGridConstPtr map_;
  LaserSettings settings_;
  std::vector<Person> people_;
  std::vector<Segment> sections_;
};

}  // namespace ompl_deform::navigation
