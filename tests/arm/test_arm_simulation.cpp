// The arm's links as the contact simulation's moving body: capsules that enclose the link
// shapes; PathEvaluator's simulated cost and the online-simulation objective of arm paths
// through and clear of a foam cube; a motion in which only the tool touches the cube against
// the single-shape simulation of the tool's trajectory.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

namespace ob = ompl::base;
namespace cost = ompl_deform::cost;
namespace planning = ompl_deform::planning;
using ompl_deform::arm::ArmGeometry;
using ompl_deform::arm::CollisionShape;
using ompl_deform::arm::RobotModel;

namespace {

// The shipped arm with its tool pointing straight down, 0.66 m from the base axis, turned by
// yaw about the base: the tool's capsule stays vertical and moves on a horizontal circle.
std::vector<double> toolDown(double yaw, double lift = 0.0) {
  const double a2 = 0.9 - lift, a4 = 1.2;
  return {yaw, a2, 0, a4, 0, M_PI - a2 - a4, 0};
}

struct ArmScene {
  std::shared_ptr<const RobotModel> model = std::make_shared<const RobotModel>(
      RobotModel::readFile(ompl_deform::arm::test::arm7Path(), "base_link", "tcp"));
  ob::StateSpacePtr space = ArmGeometry::makeStateSpace(*model);
  std::shared_ptr<const ArmGeometry> geometry =
      std::make_shared<const ArmGeometry>(model, space.get());
  std::shared_ptr<const cost::DeformableObject> cube =
      std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make("foam_cube"));
  cost::ContactSettings settings;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int tool = -1;  // the tool's body (the last collision shape)

  ArmScene() {
    settings.stepLength = 0.02;
    tool = geometry->numBodies() - 1;
    // The cube's top face 3 cm above the lowest point of the tool's capsule at yaw 0.
    const std::vector<Eigen::Isometry3d> shapes = shapePoses(toolDown(0));
    const cost::RobotShape& capsule = geometry->contactBody()->shape(tool);
    const double low = shapes[tool].translation().z() - capsule.halfExtents().z();
    const auto [lo, hi] = cube->mesh.bounds();
    pose.translation() = Eigen::Vector3d(shapes[tool].translation().x(), 0, low + 0.03) -
                         Eigen::Vector3d((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, hi.z());
  }
  std::vector<Eigen::Isometry3d> shapePoses(const std::vector<double>& q) const {
    ob::ScopedState<> s(space);
    geometry->setConfiguration(s.get(), q.data());
    std::vector<Eigen::Isometry3d> bodies(geometry->numBodies());
    geometry->bodyPoses(s.get(), bodies.data());
    return geometry->contactBody()->place(bodies.data());
  }
  planning::SimulatedDeformationCostPtr simulated() const {
    return planning::SimulatedDeformationCost::create(cube, cost::RobotShape::sphere(0.04),
                                                      settings, 3, 0.35, "cube", pose);
  }
  // Yaw sweep from -0.35 to 0.35 rad (across the cube) at \p lift.
  std::vector<ob::ScopedState<>> sweep(double lift) const {
    std::vector<ob::ScopedState<>> out;
    for (double yaw : {-0.35, 0.35}) {
      out.emplace_back(space);
      geometry->setConfiguration(out.back().get(), toolDown(yaw, lift).data());
    }
    return out;
  }
};

std::vector<const ob::State*> raw(const std::vector<ob::ScopedState<>>& s) {
  std::vector<const ob::State*> out;
  for (const auto& x : s) out.push_back(x.get());
  return out;
}

}  // namespace

TEST(ArmSimulation, CapsulesEncloseTheLinkShapes) {
  ArmScene scene;
  const cost::MovingBody& body = *scene.geometry->contactBody();
  ASSERT_EQ(body.numShapes(), scene.geometry->numBodies());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < body.numShapes(); ++i) {
    const CollisionShape& shape = scene.geometry->bodyShape(i);
    EXPECT_EQ(body.body(i), i);
    // Points of the shape (in its frame) are inside or on the capsule.
    int inside = 0;
    for (int t = 0; t < 400; ++t) {
      const Eigen::Vector3d f(u(rng), u(rng), u(rng));
      Eigen::Vector3d p;
      if (shape.type == CollisionShape::Type::Box)
        p = f.cwiseProduct(shape.size);
      else if (shape.type == CollisionShape::Type::Cylinder)
        p = Eigen::Vector3d(2 * f.x() * shape.size.x(), 2 * f.y() * shape.size.x(),
                            f.z() * shape.size.y());
      else
        continue;
      if (shape.type == CollisionShape::Type::Cylinder && p.head<2>().norm() > shape.size.x())
        continue;
      ++inside;
      Eigen::Vector3d local = body.offset(i).inverse() * p;
      // Distance to the capsule's segment at most its radius.
      const double h = body.shape(i).halfExtents().z() - body.shape(i).planarRadius();
      const Eigen::Vector3d foot(0, 0, std::max(-h, std::min(h, local.z())));
      EXPECT_LE((local - foot).norm(), body.shape(i).planarRadius() + 1e-12) << "shape " << i;
    }
    EXPECT_GT(inside, 100);
  }
}

TEST(ArmSimulation, PathThroughTheCubeCostsAndAClearPathCostsZero) {
  ArmScene scene;
  const auto sim = scene.simulated();
  const planning::PathEvaluator evaluator(scene.geometry, {sim}, {sim}, {}, 0.05);
  const auto through = scene.sweep(0.0), clear = scene.sweep(0.35);
  const planning::PathCost c = evaluator.evaluate(raw(through), *scene.space);
  ASSERT_TRUE(c.simulated);
  EXPECT_GT(c.simulatedCost, 0);
  EXPECT_EQ(c.simulatedCost, c.simulatedWholePath);
  // The same as simulating the body directly through the interpolated configurations.
  const auto poses =
      planning::BodyPath::shapePoses(*scene.geometry, *scene.space, raw(through), 0.05);
  EXPECT_EQ(poses.size(), 15u);  // 0.7 rad of yaw in pieces of at most 0.05
  EXPECT_EQ(c.simulatedCost, sim->simulateBody(*scene.geometry->contactBody(), poses).cost);
  const planning::PathCost d = evaluator.evaluate(raw(clear), *scene.space);
  EXPECT_EQ(d.simulatedCost, 0.0);
  EXPECT_EQ(d.simulatedWholePath, 0.0);
  std::printf("arm sweep through the cube: simulated %.4g J; lifted clear of it: %.4g J\n",
              c.simulatedCost, d.simulatedCost);
  EXPECT_THROW(planning::PathEvaluator(scene.geometry, {sim}, {sim}, {}, 0.0),
               planning::PlanningError);
}

TEST(ArmSimulation, OnlineObjectiveSimulatesTheLinks) {
  ArmScene scene;
  auto si = std::make_shared<ob::SpaceInformation>(scene.space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  const auto sim = scene.simulated();
  planning::DeformationCostObjective objective(si, {sim}, 0.5, scene.geometry);
  EXPECT_TRUE(objective.costsBody(0));
  objective.setBodyResolution(0.1);
  const auto through = scene.sweep(0.0), clear = scene.sweep(0.35);
  const auto poses =
      planning::BodyPath::shapePoses(*scene.geometry, *scene.space, raw(through), 0.1);
  const double edge = objective.deformationCost(through[0].get(), through[1].get());
  EXPECT_GT(edge, 0);
  EXPECT_EQ(edge, sim->simulateBody(*scene.geometry->contactBody(), poses).cost);
  EXPECT_EQ(objective.deformationCost(clear[0].get(), clear[1].get()), 0.0);
  EXPECT_THROW(objective.setBodyResolution(-1), planning::PlanningError);
}

TEST(ArmSimulation, ToolOnlyContactAgreesWithTheToolsOwnTrajectory) {
  ArmScene scene;
  const auto sim = scene.simulated();
  const cost::MovingBody& body = *scene.geometry->contactBody();
  const auto poses =
      planning::BodyPath::shapePoses(*scene.geometry, *scene.space, raw(scene.sweep(0.0)), 0.05);
  const cost::TrajectoryResult arm = sim->simulateBody(body, poses);
  // Every shape but the tool: no contact.
  cost::MovingBody rest;
  std::vector<std::vector<Eigen::Isometry3d>> restPoses(poses.size());
  for (int i = 0; i < body.numShapes(); ++i) {
    if (i == scene.tool) continue;
    rest.add(body.shape(i), i, body.offset(i));
    for (std::size_t w = 0; w < poses.size(); ++w) restPoses[w].push_back(poses[w][i]);
  }
  EXPECT_EQ(sim->simulateBody(rest, restPoses).contactSteps, 0);
  // The tool's capsule is vertical and symmetric about its axis: the arm's motion moves it as
  // an upright capsule translating through its centres (independent of the pose arithmetic).
  std::vector<Eigen::Vector3d> centres;
  for (const auto& w : poses) {
    EXPECT_NEAR(std::abs(w[scene.tool].linear()(2, 2)), 1.0, 1e-9);
    centres.push_back(scene.pose.inverse() * w[scene.tool].translation());
  }
  const cost::ContactSimulator tool(scene.cube, body.shape(scene.tool), scene.settings);
  const cost::TrajectoryResult single = tool.simulatePath(centres);
  ASSERT_GT(single.cost, 0);
  std::printf("tool-only contact: arm body %.5g J, tool capsule alone %.5g J (%.2f %%)\n", arm.cost,
              single.cost, 100 * (arm.cost / single.cost - 1));
  // Both weight the energy by the tool centre's travel, but the body's steps are shorter (its
  // step length counts the tool's rotation about the base axis), so the step grids differ:
  // agreement within 2 % (the step-length convergence of tests/cost/test_contact.cpp).
  EXPECT_NEAR(arm.cost, single.cost, 0.02 * single.cost);
}

// An object costed by simulating the links is flagged as affected by every edge on which the
// simulation finds contact, also when only a link (not the tool, the only body point here)
// comes near it: moved objects re-cost what the arm's links touch.
TEST(ArmSimulation, EdgesWhoseLinksTouchABodyObjectAffectIt) {
  ArmScene scene;
  ompl_deform::arm::BodyPointOptions toolOnly;
  toolOnly.alongShapes = false;
  const auto geometry = std::make_shared<const ArmGeometry>(
      scene.model, scene.space.get(), Eigen::Isometry3d::Identity(), toolOnly);
  auto si = std::make_shared<ob::SpaceInformation>(scene.space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  planning::DeformationCostObjective objective(si, {scene.simulated()}, 0.5, geometry);
  objective.setBodyResolution(0.1);
  ASSERT_TRUE(objective.costsBody(0));
  const cost::MovingBody& body = *geometry->contactBody();
  std::mt19937 rng(5);
  int touched = 0, linkOnly = 0;
  for (int trial = 0; trial < 24; ++trial) {
    std::vector<double> qa(7), qb(7), qm(7);
    for (int v = 0; v < 7; ++v) {
      const auto& j = scene.model->variableJoint(v);
      qa[v] = std::uniform_real_distribution<double>(j.lower * 0.6, j.upper * 0.6)(rng);
      qb[v] = std::clamp(qa[v] + std::uniform_real_distribution<double>(-0.5, 0.5)(rng), j.lower,
                         j.upper);
      qm[v] = 0.5 * (qa[v] + qb[v]);
    }
    // The cube's centre where a middle link's shape is half way along the edge.
    const int link = 2 + trial % (geometry->numBodies() - 3);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const auto [lo, hi] = scene.cube->mesh.bounds();
    pose.translation() = scene.shapePoses(qm)[link].translation() - 0.5 * (lo + hi);
    ob::ScopedState<> a(scene.space), b(scene.space);
    geometry->setConfiguration(a.get(), qa.data());
    geometry->setConfiguration(b.get(), qb.data());
    const auto sim = planning::SimulatedDeformationCost::create(
        scene.cube, cost::RobotShape::sphere(0.04), scene.settings, 3, 0.35, "cube", pose);
    const auto poses =
        planning::BodyPath::shapePoses(*geometry, *scene.space, {a.get(), b.get()}, 0.1);
    if (sim->simulateBody(body, poses).contactSteps == 0) continue;
    ++touched;
    Eigen::Vector3d ta, tb;
    geometry->bodyPoints(a.get(), &ta);
    geometry->bodyPoints(b.get(), &tb);
    linkOnly += !sim->mayAffect(ta, tb);
    EXPECT_TRUE(objective.affectsAt(0, pose, a.get(), b.get())) << "trial " << trial;
  }
  std::printf("%d of 24 edges touch the cube, %d of them with a link only\n", touched, linkOnly);
  EXPECT_GT(touched, 10);
  EXPECT_GT(linkOnly, 0) << "no edge where only a link touches: the test checks nothing new";
}
