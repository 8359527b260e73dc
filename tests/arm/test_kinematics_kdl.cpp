// Forward kinematics against orocos-kdl: the chain is built from urdfdom's model the way
// kdl_parser does, independently of RobotModel's chain extraction.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>

#include <random>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/RobotModel.h"

using ompl_deform::arm::RobotModel;

namespace {

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

KDL::Joint toKdl(const urdf::Joint& j) {
  const KDL::Frame F = toKdl(j.parent_to_joint_origin_transform);
  const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(j.name, F.p, F.M * axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(j.name, F.p, F.M * axis, KDL::Joint::TransAxis);
    default:
      return KDL::Joint(j.name, KDL::Joint::None);
  }
}

// Chain from base to tip, one segment per joint.
KDL::Chain kdlChain(const std::string& path, const std::string& base, const std::string& tip) {
  const auto model = urdf::parseURDFFile(path);
  std::vector<urdf::LinkConstSharedPtr> links;
  for (auto l = model->getLink(tip); l->name != base;
       l = model->getLink(l->parent_joint->parent_link_name))
    links.insert(links.begin(), l);
  KDL::Chain chain;
  for (const auto& l : links)
    chain.addSegment(KDL::Segment(l->name, toKdl(*l->parent_joint),
                                  toKdl(l->parent_joint->parent_to_joint_origin_transform)));
  return chain;
}

}  // namespace

TEST(KinematicsKdl, ThousandRandomConfigurationsAgree) {
  const std::string path = ompl_deform::arm::test::arm7Path();
  const RobotModel m = RobotModel::readFile(path, "base_link", "tcp");
  const KDL::Chain chain = kdlChain(path, "base_link", "tcp");
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), m.numVariables());
  ASSERT_EQ(static_cast<int>(chain.getNrOfSegments()), m.numLinks() - 1);
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(16);
  std::vector<double> q(m.numVariables());
  std::vector<Eigen::Isometry3d> poses(m.numLinks());
  KDL::JntArray jq(m.numVariables());
  double worst = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    for (int v = 0; v < m.numVariables(); ++v) {
      const auto& j = m.variableJoint(v);
      q[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      jq(v) = q[v];
    }
    m.linkPoses(q.data(), poses.data());
    for (int s = 0; s < static_cast<int>(chain.getNrOfSegments()); ++s) {
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(jq, F, s + 1), 0);
      const Eigen::Isometry3d& T = poses[s + 1];
      for (int r = 0; r < 3; ++r) {
        worst = std::max(worst, std::abs(T.translation()(r) - F.p(r)));
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(T.linear()(r, c) - F.M(r, c)));
      }
    }
    const Eigen::Isometry3d tip = m.tipPose(q.data());
    EXPECT_TRUE(tip.isApprox(poses.back(), 1e-12));
  }
  EXPECT_LT(worst, 1e-12);
}
