#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "ompl_deform/estimation/PointIndex.h"

namespace ompl_deform::estimation {

/** \brief Trimmed Iterative Closest Point (Chetverikov et al. 2002), thesis 4.1.2 and 4.2.2.

    Aligns a source point cloud to a target by a rigid transform: each iteration pairs every
    transformed source point with its nearest target point (k-d tree), keeps the trimRatio
    best pairs and solves for the rigid transform minimising their squared distances in
    closed form (Umeyama / Kabsch). Stops when the trimmed mean squared distance improves by
    less than tolerance (relative) or after maxIterations. */
class TrimmedIcp {
 public:
  /** \brief Parameters. */
  struct Options {
    /** \brief Fraction of the pairs kept in each alignment step, in (0, 1]. */
    double trimRatio = 0.8;
    /** \brief Most iterations. */
    int maxIterations = 50;
    /** \brief Relative improvement of the trimmed MSE below which the iteration stops. */
    double tolerance = 1e-7;
  };
  /** \brief Outcome of an alignment. */
  struct Result {
    /** \brief Transform mapping the source onto the target. */
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    /** \brief Mean squared distance of the kept pairs at the end. */
    double trimmedMse = 0;
    /** \brief Iterations run. */
    int iterations = 0;
    /** \brief For each source point, the index of its nearest target point after alignment. */
    std::vector<int> correspondences;
    /** \brief For each source point, the squared distance to that target point. */
    std::vector<double> squaredDistances;
  };

  /** \brief ICP with \p options; throws EstimationError if they are out of range. */
  explicit TrimmedIcp(const Options& options);
  /** \brief ICP with default options. */
  TrimmedIcp() : TrimmedIcp(Options()) {}
  /** \brief Align \p source to the points of \p target starting from \p initial; throws
      EstimationError if either is empty or a point is not finite. */
  Result align(const std::vector<Eigen::Vector3d>& source, const PointIndex& target,
               const Eigen::Isometry3d& initial = Eigen::Isometry3d::Identity()) const;
  /** \brief Least-squares rigid transform T minimising sum |T src_i - dst_i|^2 (closed form,
      Umeyama without scaling); needs at least three pairs. */
  static Eigen::Isometry3d rigidAlign(const std::vector<Eigen::Vector3d>& src,
                                      const std::vector<Eigen::Vector3d>& dst);
  /** \brief The options. */
  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace ompl_deform::estimation
