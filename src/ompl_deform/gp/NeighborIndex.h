#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_deform/gp/Kernel.h"

namespace ompl_deform::gp {

/** \brief Exact Euclidean k-nearest-neighbor search over fixed points (Eq. 5.16): a k-d tree
    with buckets of up to 64 points stored coordinate by coordinate and pruned by their
    bounding boxes, searched without heap allocation. Results equal bruteForce(): nearest
    first, ties by lower index. Points are given in the kernel's neighbor geometry
    (Kernel::neighborPoints). Searches are const and thread safe. */
class NeighborIndex {
 public:
  /** \brief Build the tree over the rows of \p points. */
  explicit NeighborIndex(RowMatrix points);
  ~NeighborIndex();
  NeighborIndex(const NeighborIndex&) = delete;
  NeighborIndex& operator=(const NeighborIndex&) = delete;
  /** \brief Indices (nearest first) and squared distances of the \p k nearest rows to
      \p query; returns how many were found (min(k, size())). */
  int knn(const double* query, int k, int* indices, double* squaredDistances) const;
  /** \brief Same result by brute force (reference for tests). */
  int bruteForce(const double* query, int k, int* indices, double* squaredDistances) const;
  /** \brief Number of points. */
  int size() const { return static_cast<int>(points_.rows()); }
  /** \brief Point dimension. */
  int dim() const { return static_cast<int>(points_.cols()); }
  /** \brief The points. */
  const RowMatrix& points() const { return points_; }

 private:
  struct Tree;
  RowMatrix points_;
  std::unique_ptr<Tree> tree_;
};

/** \brief Shared pointer to a neighbor index. */
using NeighborIndexPtr = std::shared_ptr<NeighborIndex>;

}  // namespace ompl_deform::gp
