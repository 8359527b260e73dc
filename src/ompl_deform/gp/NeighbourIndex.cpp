#include "ompl_deform/gp/NeighbourIndex.h"

#include <algorithm>
#include <nanoflann.hpp>
#include <numeric>

#include "ompl_deform/gp/GpError.h"

namespace ompl_deform::gp {

/* nanoflann dataset adaptor over the row-major point matrix. */
struct PointAdaptor {
  const RowMatrix* pts;
  size_t kdtree_get_point_count() const { return static_cast<size_t>(pts->rows()); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*pts)(i, d); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointAdaptor>,
                                        PointAdaptor, -1, int>;

struct NeighbourIndex::Tree {
  PointAdaptor adaptor;
  KdTree tree;
  Tree(const RowMatrix* p, int dim)
      : adaptor{p}, tree(dim, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

NeighbourIndex::NeighbourIndex(RowMatrix points) : points_(std::move(points)) {
  if (points_.rows() == 0) throw GpError("NeighbourIndex: no points");
  if (!points_.allFinite()) throw GpError("NeighbourIndex: non-finite point");
  tree_ = std::make_unique<Tree>(&points_, static_cast<int>(points_.cols()));
}

NeighbourIndex::~NeighbourIndex() = default;

int NeighbourIndex::knn(const double* query, int k, int* indices, double* d2) const {
  k = std::min(k, size());
  return static_cast<int>(tree_->tree.knnSearch(query, static_cast<size_t>(k), indices, d2));
}

int NeighbourIndex::bruteForce(const double* query, int k, int* indices, double* d2) const {
  k = std::min(k, size());
  const int n = size(), d = dim();
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int j = 0; j < d; ++j) {
      const double t = points_(i, j) - query[j];
      s += t * t;
    }
    dist[i] = s;
  }
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](int a, int b) {
    return dist[a] < dist[b] || (dist[a] == dist[b] && a < b);
  });
  for (int i = 0; i < k; ++i) {
    indices[i] = idx[i];
    d2[i] = dist[idx[i]];
  }
  return k;
}

}  // namespace ompl_deform::gp
