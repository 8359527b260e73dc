#include "ompl_deform/navigation/DeformedSection.h"

#include <algorithm>

namespace ompl_deform::navigation {

DeformedSection::DeformedSection(cost::ContactSimulatorConstPtr simulator,
                                 const Eigen::Isometry3d& pose,
                                 const std::vector<Eigen::Vector3d>& path, double scanHeight)
    : simulator_(std::move(simulator)), pose_(pose), scanHeight_(scanHeight) {
  const auto& nodes = simulator_->object().mesh.nodes();
  rest_.resize(3 * static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) rest_.segment<3>(3 * i) = nodes[i];
  std::vector<Eigen::Vector3d> local;
  for (const auto& p : path) local.push_back(pose_.inverse() * p);
  const cost::TrajectoryResult r = simulator_->simulatePath(local, &frames_);
  arcLength_ = r.arcLength;
  arcLength_.resize(frames_.size());
}

std::vector<Segment> DeformedSection::cut(const std::vector<std::array<int, 3>>& triangles,
                                          const Eigen::VectorXd& x, const Eigen::Isometry3d& pose,
                                          double height) {
  std::vector<Segment> out;
  for (const auto& t : triangles) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = pose * Eigen::Vector3d(x.segment<3>(3 * t[k]));
    Eigen::Vector2d hits[3];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = p[k];
      const Eigen::Vector3d& b = p[(k + 1) % 3];
      const double da = a.z() - height, db = b.z() - height;
      // Half-open rule (a vertex on the plane counts as above) so that shared edges agree.
      if ((da < 0) == (db < 0)) continue;
      const double f = da / (da - db);
      hits[n++] = (a + (b - a) * f).head<2>();
    }
    if (n == 2) out.push_back({hits[0], hits[1]});
  }
  return out;
}

std::vector<Segment> DeformedSection::restSection() const {
  return cut(simulator_->object().mesh.surface(), rest_, pose_, scanHeight_);
}

std::vector<Segment> DeformedSection::sectionAt(double arcLength) const {
  // Frame k is the state after step k, reached at arcLength_[k].
  const auto it = std::upper_bound(arcLength_.begin(), arcLength_.end(), arcLength + 1e-12);
  if (it == arcLength_.begin()) return restSection();
  const std::size_t k = static_cast<std::size_t>(it - arcLength_.begin()) - 1;
  return cut(simulator_->object().mesh.surface(), frames_[k], pose_, scanHeight_);
}

}  // namespace ompl_deform::navigation
