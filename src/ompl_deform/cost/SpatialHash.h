#pragma once
#include <Eigen/Core>
#include <vector>

namespace ompl_deform::cost {

/** \brief Spatial hash of points (Teschner et al. 2003, thesis 3.1.1) for box queries.

    Space is cut into uniform cells of a given size; each point is stored in the bucket of
    its cell's hash (the three large primes of Teschner et al.). A query visits the buckets of
    the cells overlapping the box and filters by the exact box test. Hand-written because the
    hash is rebuilt every simulation step in O(n), which a k-d tree cannot match. */
class SpatialHash {
 public:
  /** \brief Hash with \p cellSize (> 0) and about \p buckets buckets. */
  SpatialHash(double cellSize, int buckets);
  /** \brief Replace the content by points p[0..n) given as a stacked 3n vector. */
  void build(const Eigen::VectorXd& stackedPoints);
  /** \brief Append to \p out the indices of points inside the box [lo, hi]. */
  void query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const;

 private:
  std::size_t bucketOf(long ix, long iy, long iz) const;
  double cellSize_;
  std::vector<int> start_, entries_;
  Eigen::VectorXd copy_;
};

}  // namespace ompl_deform::cost
