#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/RobotModel.h"

using ompl_deform::arm::CollisionShape;
using ompl_deform::arm::KinematicJoint;
using ompl_deform::arm::RobotModel;
using ompl_deform::arm::test::arm7Path;

namespace {

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

void expectPose(const Eigen::Isometry3d& T, const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  EXPECT_LT((T.translation() - p).norm(), 1e-12) << T.translation().transpose();
  EXPECT_LT((T.linear() - R).norm(), 1e-12) << T.linear();
}

}  // namespace

TEST(RobotModel, ReadsTheShippedArmChain) {
  const RobotModel m = RobotModel::readFile(arm7Path(), "base_link", "tcp");
  EXPECT_EQ(m.name(), "arm7");
  EXPECT_EQ(m.numVariables(), 7);
  EXPECT_EQ(m.numLinks(), 10);
  EXPECT_EQ(m.linkName(0), "base_link");
  EXPECT_EQ(m.linkName(9), "tcp");
  EXPECT_EQ(m.linkIndex("link4"), 4);
  EXPECT_EQ(m.linkIndex("nope"), -1);
  EXPECT_EQ(m.variableJoint(1).name, "a2");
  EXPECT_DOUBLE_EQ(m.variableJoint(1).lower, -2.094);
  EXPECT_DOUBLE_EQ(m.variableJoint(1).upper, 2.094);
  EXPECT_EQ(m.variableJoint(6).type, KinematicJoint::Type::Revolute);
  EXPECT_DOUBLE_EQ(m.variableJoint(6).upper, 3.054);
  EXPECT_EQ(m.joints().back().type, KinematicJoint::Type::Fixed);
  ASSERT_EQ(m.collisionShapes(1).size(), 1u);
  const CollisionShape& s = m.collisionShapes(1)[0];
  EXPECT_EQ(s.type, CollisionShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(s.size.x(), 0.07);
  EXPECT_DOUBLE_EQ(s.size.y(), 0.14);
  EXPECT_DOUBLE_EQ(s.origin.translation().z(), 0.07);
  EXPECT_EQ(m.collisionShapes(6)[0].type, CollisionShape::Type::Box);
  EXPECT_TRUE(m.collisionShapes(9).empty());
}

TEST(RobotModel, SubChainStartsAtTheNamedBase) {
  const RobotModel m = RobotModel::readFile(arm7Path(), "link2", "link4");
  EXPECT_EQ(m.numLinks(), 3);
  EXPECT_EQ(m.numVariables(), 2);
  EXPECT_EQ(m.variableJoint(0).name, "a3");
  const RobotModel root = RobotModel::readFile(arm7Path(), "", "link1");
  EXPECT_EQ(root.linkName(0), "base_link");
}

// Hand-computed: shoulder (a2) 0.34 m above the base, 0.96 m from the shoulder to the tcp,
// the elbow (a4) 0.4 m above the shoulder.
TEST(RobotModel, ForwardKinematicsMatchesHandComputedPoses) {
  const RobotModel m = RobotModel::readFile(arm7Path(), "base_link", "tcp");
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  std::vector<double> q(7, 0.0);
  expectPose(m.tipPose(q.data()), {0, 0, 1.30}, Eigen::Matrix3d::Identity());

  q[1] = M_PI / 2;  // shoulder forward: the arm points along +x
  expectPose(m.tipPose(q.data()), {0.96, 0, 0.34}, rot(M_PI / 2, Y));

  q[0] = M_PI / 2;  // and turned to +y
  expectPose(m.tipPose(q.data()), {0, 0.96, 0.34}, rot(M_PI / 2, Z) * rot(M_PI / 2, Y));

  q = std::vector<double>(7, 0.0);
  q[3] = -M_PI / 2;  // elbow back: the forearm points along -x
  q[6] = 0.3;        // the flange turns about its own axis, the tcp stays on it
  expectPose(m.tipPose(q.data()), {-0.56, 0, 0.74}, rot(-M_PI / 2, Y) * rot(0.3, Z));

  // Link poses: link 4 (after a4) sits at the elbow, turned by a4.
  std::vector<Eigen::Isometry3d> poses(m.numLinks());
  m.linkPoses(q.data(), poses.data());
  expectPose(poses[0], {0, 0, 0}, Eigen::Matrix3d::Identity());
  expectPose(poses[4], {0, 0, 0.74}, rot(-M_PI / 2, Y));
  expectPose(poses[9], m.tipPose(q.data()).translation(), m.tipPose(q.data()).linear());
}

TEST(RobotModel, ContinuousJointHasAFullTurnAndWraps) {
  const std::string urdf = R"(<robot name="wheel"><link name="a"/><link name="b"/>
    <joint name="spin" type="continuous"><parent link="a"/><child link="b"/>
      <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/></joint></robot>)";
  const RobotModel m = RobotModel::parse(urdf, "wheel.urdf", "a", "b");
  ASSERT_EQ(m.numVariables(), 1);
  EXPECT_EQ(m.variableJoint(0).type, KinematicJoint::Type::Continuous);
  EXPECT_DOUBLE_EQ(m.variableJoint(0).lower, -M_PI);
  EXPECT_DOUBLE_EQ(m.variableJoint(0).upper, M_PI);
  const double a = 0.4, b = 0.4 + 2 * M_PI;
  EXPECT_TRUE(m.tipPose(&a).isApprox(m.tipPose(&b), 1e-12));
  expectPose(m.tipPose(&a), {0.1, 0, 0}, rot(0.4, Eigen::Vector3d::UnitY()));
}

TEST(RobotModel, PrismaticAndFixedJointsAndOrigins) {
  // A rotated fixed mount, a prismatic joint along its local x, a revolute joint about z.
  const std::string urdf = R"(<robot name="slider">
    <link name="base"/>
    <joint name="mount" type="fixed"><parent link="base"/><child link="rail"/>
      <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/></joint>
    <link name="rail"/>
    <joint name="slide" type="prismatic"><parent link="rail"/><child link="cart"/>
      <axis xyz="2 0 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/></joint>
    <link name="cart"><collision><origin xyz="0 0 0.1"/>
      <geometry><sphere radius="0.05"/></geometry></collision></link>
    <joint name="turn" type="revolute"><parent link="cart"/><child link="hand"/>
      <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <link name="hand"/>
  </robot>)";
  const RobotModel m = RobotModel::parse(urdf, "slider.urdf", "base", "hand");
  ASSERT_EQ(m.numVariables(), 2);
  EXPECT_EQ(m.variableJoint(0).type, KinematicJoint::Type::Prismatic);
  EXPECT_TRUE(m.variableJoint(0).axis.isApprox(Eigen::Vector3d::UnitX()));
  const double q[2] = {0.25, 0.5};
  // The rail's x is the world's y: the cart moves to (1, 0.25, 0); the hand is 0.2 above it.
  expectPose(m.tipPose(q), {1, 0.25, 0.2},
             rot(M_PI / 2, Eigen::Vector3d::UnitZ()) * rot(0.5, Eigen::Vector3d::UnitZ()));
}

TEST(RobotModel, ReadsMeshCollisionShapesScaled) {
  const std::string urdf = R"(<robot name="m"><link name="a"><collision>
    <geometry><mesh filename="pyramid.obj" scale="2 2 2"/></geometry></collision></link>
    </robot>)";
  const std::string dir = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes";
  const RobotModel m = RobotModel::parse(urdf, "m.urdf", "", "a", dir);
  ASSERT_EQ(m.collisionShapes(0).size(), 1u);
  const CollisionShape& s = m.collisionShapes(0)[0];
  ASSERT_TRUE(s.mesh);
  const auto original = ompl_deform::fem::SurfaceMesh::read(dir + "/pyramid.obj");
  ASSERT_EQ(s.mesh->numVertices(), original.numVertices());
  EXPECT_TRUE(s.mesh->vertices()[1].isApprox(2 * original.vertices()[1]));
}
