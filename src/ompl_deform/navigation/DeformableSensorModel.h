#pragma once
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>

#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief The learnt sensor model of one deformable object along one typical trajectory
    (thesis 6.4.1): for every cell of the robot's position relative to the object and every
    beam, the counts hit_def (beams labelled deformable) and miss_def (all other beams), so
    that p(c_i | x) = hit_def / (hit_def + miss_def) (Eq. 6.5), and the mean and variance of
    the ranges of the deformable beams, the Gaussian p(z_i | x, c_i).

    Positions are taken in the object frame (the model moves with the object) on a square grid
    of side 2 halfSize centred at the object with cells of the map's resolution. The model
    applies only while the robot's heading in the object frame lies within 45 degrees of the
    trajectory's direction (one model per preferred trajectory, as in the thesis). */
class DeformableSensorModel {
 public:
  /** \brief Counts and range sums of one cell and beam. */
  struct Stats {
    /** \brief Beams labelled deformable (hit_def). */
    unsigned hit = 0;
    /** \brief Other beams (miss_def). */
    unsigned miss = 0;
    /** \brief Sum of the deformable beams' ranges. */
    double sum = 0;
    /** \brief Sum of their squares. */
    double sumSq = 0;
  };
  /** \brief Smallest variance of p(z | x, c) in m^2 (a cell seen once has variance 0). */
  static constexpr double kMinVariance = 1e-4;
  /** \brief Format version of write(). */
  static constexpr int kVersion = 1;

  /** \brief Empty model with cells of \p resolution m covering [-halfSize, halfSize]^2 around
      the object, \p beams beams per scan, and trajectory direction \p direction (rad, object
      frame). Throws NavigationError for non-positive sizes or zero beams. */
  DeformableSensorModel(double resolution, double halfSize, unsigned beams, double direction);

  /** \brief Count one labelled scan taken by the robot at world (x, y, yaw) \p robotPose
      with the object at world \p objectPose; returns false (nothing counted) where the
      model does not apply (outside its grid or heading off the trajectory) and throws
      NavigationError for a scan of another beam count. */
  bool add(const LaserScan& scan, const Eigen::Vector3d& robotPose,
           const Eigen::Isometry3d& objectPose);
  /** \brief Cell index of the robot pose, or -1 where the model does not apply. */
  long cellOf(const Eigen::Vector3d& robotPose, const Eigen::Isometry3d& objectPose) const;
  /** \brief True if some scan was counted in \p cell. */
  bool visited(long cell) const;
  /** \brief The visited cell nearest \p cell (by centre distance, ties to the lower index)
      within \p radius cells along each axis (\p cell itself if visited); -1 if none. */
  long nearestVisited(long cell, unsigned radius) const;
  /** \brief Counts of \p cell (from cellOf) and \p beam (zero counts if never seen). */
  Stats stats(long cell, unsigned beam) const;
  /** \brief p(c_i | x) of Eq. 6.5 (0 where nothing was counted); with \p pseudoCount a > 0
      the smoothed (hit + a) / (hit + miss + 2 a) (a = 1: Laplace's rule of succession), which
      keeps a prior learnt from few scans away from 0 and 1. */
  double prior(long cell, unsigned beam, double pseudoCount = 0) const;
  /** \brief p(z | x, c_i): the Gaussian of the deformable ranges of \p cell and \p beam at
      \p z (0 without deformable beams). */
  double likelihood(long cell, unsigned beam, double z) const;
  /** \brief Mean and variance (at least kMinVariance) of the deformable ranges; false if
      none was counted. */
  bool gaussian(long cell, unsigned beam, double& mean, double& variance) const;

  /** \brief Write the model to \p path atomically (text, versioned; errors name the file). */
  void write(const std::string& path) const;
  /** \brief Read a model written by write(); NavigationError naming the file and line for a
      missing or malformed file, another version, or counts out of range. */
  static DeformableSensorModel read(const std::string& path);

  /** \brief Cell side in m. */
  double resolution() const { return resolution_; }
  /** \brief Half side of the covered square in m. */
  double halfSize() const { return halfSize_; }
  /** \brief Beams per scan. */
  unsigned beams() const { return beams_; }
  /** \brief Trajectory direction in the object frame (rad). */
  double direction() const { return direction_; }
  /** \brief Cells per side. */
  long cellsPerSide() const { return side_; }
  /** \brief Number of (cell, beam) entries with counts. */
  std::size_t entries() const { return stats_.size(); }

 private:
  double resolution_, halfSize_;
  unsigned beams_;
  double direction_;
  long side_;
  std::map<std::pair<long, unsigned>, Stats> stats_;
};

/** \brief Shared pointer to a constant sensor model. */
using DeformableSensorModelConstPtr = std::shared_ptr<const DeformableSensorModel>;

}  // namespace ompl_deform::navigation
