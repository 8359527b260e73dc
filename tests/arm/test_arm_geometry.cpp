#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>
#include <random>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/ArmError.h"
#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ob = ompl::base;
using ompl_deform::arm::ArmError;
using ompl_deform::arm::ArmGeometry;
using ompl_deform::arm::BodyPointOptions;
using ompl_deform::arm::RobotModel;

namespace {

std::shared_ptr<const RobotModel> arm7() {
  return std::make_shared<const RobotModel>(
      RobotModel::readFile(ompl_deform::arm::test::arm7Path(), "base_link", "tcp"));
}

Eigen::Isometry3d someBase() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.5, -0.2, 0.8);
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// Three links a - b - c on z joints; c's sphere folds back onto a's sphere at q2 = pi: the
// centres are |cos(q2 / 2)| apart, the spheres (radius 0.1) touch below 0.2.
const char* kFolding = R"(<robot name="fold">
  <link name="a"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="c"><collision><origin xyz="0.5 0 0"/>
    <geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3.2" upper="3.2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.2" upper="3.2" effort="1" velocity="1"/></joint>
</robot>)";

}  // namespace

TEST(ArmGeometry, PointRobotsAreOneBodyAndOneBodyPoint) {
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  const ompl_deform::planning::StateGeometry g(r3.get());
  const ompl_deform::planning::RobotGeometry& robot = g;
  ob::ScopedState<> s(r3);
  s[0] = 0.1;
  s[1] = 0.2;
  s[2] = 0.3;
  ASSERT_EQ(robot.numBodies(), 1);
  ASSERT_EQ(robot.numBodyPoints(), 1);
  Eigen::Vector3d p;
  Eigen::Isometry3d T;
  robot.bodyPoints(s.get(), &p);
  robot.bodyPoses(s.get(), &T);
  EXPECT_EQ(p, g.position(s.get()));
  EXPECT_EQ(T.matrix(), g.pose(s.get()).matrix());
  EXPECT_FALSE(robot.selfCollides(s.get()));
}

TEST(ArmGeometry, StateSpaceCarriesTheJointLimits) {
  const auto model = arm7();
  const auto space = ArmGeometry::makeStateSpace(*model);
  const auto* rv = space->as<ob::RealVectorStateSpace>();
  ASSERT_EQ(rv->getDimension(), 7u);
  EXPECT_DOUBLE_EQ(rv->getBounds().low[1], -2.094);
  EXPECT_DOUBLE_EQ(rv->getBounds().high[6], 3.054);
  EXPECT_EQ(rv->getDimensionName(3), "a4");
  auto wrong = std::make_shared<ob::RealVectorStateSpace>(6);
  EXPECT_THROW(ArmGeometry(model, wrong.get()), ArmError);
}

TEST(ArmGeometry, BodiesAndBodyPointsFollowTheLinks) {
  const auto model = arm7();
  const auto space = ArmGeometry::makeStateSpace(*model);
  BodyPointOptions opt;
  opt.spacing = 0.05;
  const ArmGeometry g(model, space.get(), someBase(), opt);
  EXPECT_EQ(g.numBodies(), 9);  // every link but tcp has one shape
  // Cylinders of length 0.14 .. 0.2 get 4 or 5 points at 0.05 m, boxes by their longest side.
  int expected = 1;
  for (int i = 0; i < g.numBodies(); ++i) {
    const auto& s = g.bodyShape(i);
    const double len =
        s.type == ompl_deform::arm::CollisionShape::Type::Cylinder ? s.size.y() : s.size.maxCoeff();
    expected += 1 + static_cast<int>(std::ceil(len / 0.05));
  }
  EXPECT_EQ(g.numBodyPoints(), expected);

  std::mt19937 rng(3);
  ob::ScopedState<> st(space);
  std::vector<Eigen::Isometry3d> bodies(g.numBodies()), links(model->numLinks());
  std::vector<Eigen::Vector3d> points(g.numBodyPoints());
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(7);
    for (int v = 0; v < 7; ++v)
      q[v] = std::uniform_real_distribution<double>(model->variableJoint(v).lower,
                                                    model->variableJoint(v).upper)(rng);
    g.setConfiguration(st.get(), q.data());
    g.bodyPoses(st.get(), bodies.data());
    g.bodyPoints(st.get(), points.data());
    model->linkPoses(q.data(), links.data());
    EXPECT_TRUE(points[0].isApprox(someBase() * model->tipPose(q.data()).translation(), 1e-12));
    for (int i = 0; i < g.numBodies(); ++i) {
      const Eigen::Isometry3d want = someBase() * links[g.bodyLink(i)] * g.bodyShape(i).origin;
      EXPECT_TRUE(bodies[i].isApprox(want, 1e-12));
    }
    // Each shape point lies on its body's axis (cylinder: local z within the length).
    for (int b = 1; b < g.numBodyPoints(); ++b) {
      const auto& def = g.bodyPointDefinitions()[b];
      bool onAxis = false;
      for (int i = 0; i < g.numBodies(); ++i) {
        if (g.bodyLink(i) != def.link) continue;
        const Eigen::Vector3d local = bodies[i].inverse() * points[b];
        const auto& s = g.bodyShape(i);
        if (s.type == ompl_deform::arm::CollisionShape::Type::Cylinder)
          onAxis |= local.head<2>().norm() < 1e-9 && std::abs(local.z()) <= s.size.y() / 2 + 1e-9;
        else
          onAxis |= (local.array().abs() <= s.size.array() / 2 + 1e-9).all();
      }
      EXPECT_TRUE(onAxis) << "body point " << b;
    }
  }
}

TEST(ArmGeometry, BodyPointCountIsCappedAndCanBeTheEndEffectorOnly) {
  const auto model = arm7();
  const auto space = ArmGeometry::makeStateSpace(*model);
  BodyPointOptions opt;
  opt.maxPoints = 6;
  EXPECT_EQ(ArmGeometry(model, space.get(), Eigen::Isometry3d::Identity(), opt).numBodyPoints(), 6);
  opt.alongShapes = false;
  EXPECT_EQ(ArmGeometry(model, space.get(), Eigen::Isometry3d::Identity(), opt).numBodyPoints(), 1);
  opt.spacing = 0;
  EXPECT_THROW(ArmGeometry(model, space.get(), Eigen::Isometry3d::Identity(), opt), ArmError);
}

TEST(ArmGeometry, SelfCollisionMatchesTheFoldingDistance) {
  const auto model =
      std::make_shared<const RobotModel>(RobotModel::parse(kFolding, "fold.urdf", "a", "c"));
  const auto space = ArmGeometry::makeStateSpace(*model);
  const ArmGeometry g(model, space.get());
  // Only the non-adjacent pair (a, c) is tested: a and b overlap at every angle.
  ASSERT_EQ(g.selfCollision().linkPairs().size(), 1u);
  ob::ScopedState<> s(space);
  int hits = 0;
  for (int k = 0; k <= 640; ++k) {
    const double q2 = -3.2 + 0.01 * k;
    const double gap = std::abs(std::cos(q2 / 2)) - 0.2;
    if (std::abs(gap) < 1e-6) continue;
    const double q[2] = {0.3, q2};
    g.setConfiguration(s.get(), q);
    EXPECT_EQ(g.selfCollides(s.get()), gap < 0) << "q2 = " << q2;
    hits += gap < 0;
  }
  EXPECT_GT(hits, 10);
  const ArmGeometry allowed(model, space.get(), Eigen::Isometry3d::Identity(), {}, {{"c", "a"}});
  const double folded[2] = {0, M_PI};
  allowed.setConfiguration(s.get(), folded);
  EXPECT_FALSE(allowed.selfCollides(s.get()));
  EXPECT_TRUE(g.selfCollides(s.get()));
  EXPECT_THROW(ArmGeometry(model, space.get(), Eigen::Isometry3d::Identity(), {}, {{"a", "x"}}),
               ArmError);
}

TEST(ArmGeometry, TheShippedArmIsFreeOfItselfStretchedOut) {
  const auto model = arm7();
  const auto space = ArmGeometry::makeStateSpace(*model);
  const ArmGeometry g(model, space.get());
  ob::ScopedState<> s(space);
  const std::vector<double> zero(7, 0.0);
  g.setConfiguration(s.get(), zero.data());
  EXPECT_FALSE(g.selfCollides(s.get()));
}

TEST(ArmGeometry, ContinuousJointsUseSo2AndWrap) {
  const std::string urdf = R"(<robot name="w"><link name="a"/><link name="b"/><link name="c"/>
    <joint name="spin" type="continuous"><parent link="a"/><child link="b"/>
      <axis xyz="0 0 1"/></joint>
    <joint name="lift" type="prismatic"><parent link="b"/><child link="c"/>
      <origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
      <limit lower="0" upper="0.5" effort="1" velocity="1"/></joint></robot>)";
  const auto model =
      std::make_shared<const RobotModel>(RobotModel::parse(urdf, "w.urdf", "a", "c"));
  const auto space = ArmGeometry::makeStateSpace(*model);
  auto* compound = space->as<ob::CompoundStateSpace>();
  ASSERT_EQ(compound->getSubspaceCount(), 2u);
  EXPECT_NE(dynamic_cast<const ob::SO2StateSpace*>(compound->getSubspace(0).get()), nullptr);
  const ArmGeometry g(model, space.get());
  ob::ScopedState<> s(space);
  const double q[2] = {M_PI / 2 + 2 * M_PI, 0.25};
  g.setConfiguration(s.get(), q);
  double back[2];
  g.configuration(s.get(), back);
  EXPECT_NEAR(back[0], M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(back[1], 0.25);
  Eigen::Vector3d tip;
  g.bodyPoints(s.get(), &tip);
  EXPECT_LT((tip - Eigen::Vector3d(0, 0.3, 0.25)).norm(), 1e-12);
  // Interpolation takes the short way round through +-pi.
  ob::ScopedState<> from(space), to(space), mid(space);
  const double qa[2] = {3.0, 0}, qb[2] = {-3.0, 0};
  g.setConfiguration(from.get(), qa);
  g.setConfiguration(to.get(), qb);
  space->interpolate(from.get(), to.get(), 0.5, mid.get());
  g.configuration(mid.get(), back);
  EXPECT_NEAR(std::abs(back[0]), M_PI, 1e-9);
}
