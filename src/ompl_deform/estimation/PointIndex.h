#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace ompl_deform::estimation {

/** \brief Nearest-neighbor search over a fixed set of 3D points: a k-d tree (nanoflann).
    The points are copied; searches are const and thread safe. */
class PointIndex {
 public:
  /** \brief Build the tree over \p points (may be empty: searches then throw). */
  explicit PointIndex(std::vector<Eigen::Vector3d> points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /** \brief Index of the point nearest to \p query and its squared distance in \p sqDist;
      throws EstimationError if the index is empty. */
  int nearest(const Eigen::Vector3d& query, double& sqDist) const;
  /** \brief The indexed points. */
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /** \brief Number of points. */
  int size() const { return static_cast<int>(points_.size()); }

 private:
  struct Tree;
  std::vector<Eigen::Vector3d> points_;
  std::unique_ptr<Tree> tree_;
};

/** \brief Shared pointer to an immutable point index. */
using PointIndexConstPtr = std::shared_ptr<const PointIndex>;

}  // namespace ompl_deform::estimation
