#include "ompl_deform/arm/SelfCollisionChecker.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>

#include "ompl_deform/arm/ArmError.h"

namespace ompl_deform::arm {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> toFcl(const CollisionShape& s) {
  switch (s.type) {
    case CollisionShape::Type::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case CollisionShape::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case CollisionShape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x());
    case CollisionShape::Type::Mesh: {
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      for (const auto& t : s.mesh->triangles()) tris.emplace_back(t[0], t[1], t[2]);
      model->beginModel(static_cast<int>(tris.size()), s.mesh->numVertices());
      model->addSubModel(s.mesh->vertices(), tris);
      model->endModel();
      return model;
    }
  }
  return nullptr;
}

}  // namespace

struct SelfCollisionChecker::Impl {
  struct Body {
    int link;
    Eigen::Isometry3d origin;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
  };
  std::vector<Body> bodies;
  std::vector<std::pair<int, int>> bodyPairs;
};

SelfCollisionChecker::SelfCollisionChecker(
    const RobotModel& model, const std::vector<std::pair<std::string, std::string>>& allowed,
    double margin) {
  if (!(margin >= 0) || !std::isfinite(margin))
    throw ArmError("SelfCollisionChecker: margin must be finite and >= 0");
  auto impl = std::make_unique<Impl>();
  std::vector<std::pair<int, int>> skip;
  for (const auto& [a, b] : allowed) {
    const int i = model.linkIndex(a), j = model.linkIndex(b);
    if (i < 0 || j < 0)
      throw ArmError(model.source() + ": allowed collision pair (" + a + ", " + b + "): link '" +
                     (i < 0 ? a : b) + "' is not on the chain");
    skip.emplace_back(std::min(i, j), std::max(i, j));
  }
  for (int l = 0; l < model.numLinks(); ++l)
    for (const CollisionShape& s : model.collisionShapes(l))
      impl->bodies.push_back({l, s.origin, toFcl(margin > 0 ? s.inflated(margin) : s)});
  for (int i = 0; i < model.numLinks(); ++i)
    for (int j = i + 2; j < model.numLinks(); ++j) {
      if (model.collisionShapes(i).empty() || model.collisionShapes(j).empty()) continue;
      if (std::find(skip.begin(), skip.end(), std::make_pair(i, j)) != skip.end()) continue;
      linkPairs_.emplace_back(i, j);
    }
  const int n = static_cast<int>(impl->bodies.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const auto key = std::make_pair(impl->bodies[a].link, impl->bodies[b].link);
      if (std::find(linkPairs_.begin(), linkPairs_.end(), key) != linkPairs_.end())
        impl->bodyPairs.emplace_back(a, b);
    }
  impl_ = std::move(impl);
}

SelfCollisionChecker::~SelfCollisionChecker() = default;

bool SelfCollisionChecker::collides(const Eigen::Isometry3d* linkPoses) const {
  const fcl::CollisionRequestd request;
  for (const auto& [a, b] : impl_->bodyPairs) {
    const Impl::Body& p = impl_->bodies[a];
    const Impl::Body& q = impl_->bodies[b];
    fcl::CollisionResultd result;
    const fcl::Transform3d tp = linkPoses[p.link] * p.origin, tq = linkPoses[q.link] * q.origin;
    if (fcl::collide(p.geometry.get(), tp, q.geometry.get(), tq, request, result) > 0) return true;
  }
  return false;
}

}  // namespace ompl_deform::arm
