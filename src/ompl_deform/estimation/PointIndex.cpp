#include "ompl_deform/estimation/PointIndex.h"

#include <nanoflann.hpp>

#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

namespace {
// nanoflann's dataset adaptor over the point vector.
struct Cloud {
  const std::vector<Eigen::Vector3d>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return (*points)[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using Tree3 = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                  Cloud, 3, uint32_t>;
}  // namespace

struct PointIndex::Tree {
  Cloud cloud;
  Tree3 tree;
  explicit Tree(const std::vector<Eigen::Vector3d>* p)
      : cloud{p}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
};

PointIndex::PointIndex(std::vector<Eigen::Vector3d> points) : points_(std::move(points)) {
  tree_ = std::make_unique<Tree>(&points_);
}

PointIndex::~PointIndex() = default;

int PointIndex::nearest(const Eigen::Vector3d& query, double& sqDist) const {
  if (points_.empty()) throw EstimationError("nearest-neighbor search in an empty point set");
  uint32_t index = 0;
  double d = 0;
  tree_->tree.knnSearch(query.data(), 1, &index, &d);
  sqDist = d;
  return static_cast<int>(index);
}

}  // namespace ompl_deform::estimation
