// Arm scenes (robot type urdf): errors of arm::ArmSceneRobot name the scene file and field, and
// the foam-mat demo scene (thesis Figure 6.13): the aware view reaches the goal with several
// times less predicted deformation than the ignore view, the rigid view finds no path, and
// every returned path, re-checked at 10x the motion validator's resolution, touches neither
// the rigid obstacles nor the arm itself.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ArmTestPaths.h"
#include "common/ScratchFolder.h"
#include "ompl_deform/arm/ArmMotionValidator.h"
#include "ompl_deform/arm/ArmSceneRobot.h"
#include "ompl_deform/arm/ArmValidityChecker.h"
#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SceneSetup.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_deform::arm::ArmSceneRobot;
using namespace ompl_deform::planning;

namespace {

std::string armScene(const std::string& robotExtra, const std::string& start) {
  return "dimension: 3\nbounds: {min: [-1, -1, 0], max: [1, 1, 2]}\n"
         "robot: {type: urdf, file: '" +
         ompl_deform::arm::test::arm7Path() + "', tip: tcp" + robotExtra + "}\nstart: " + start +
         "\ngoal: [0, 0, 0, 0, 0, 0, 0]\n";
}

std::string errorOf(const std::string& yaml, const std::string& source) {
  try {
    const Scene s = Scene::parse(yaml, source);
    ArmSceneRobot robot(s);
    ob::ScopedState<> st(robot.stateSpace());
    robot.setState(s.start, source + ": start", st.get());
  } catch (const PlanningError& e) {
    return e.what();
  }
  return "(no error)";
}

// Sum over the path's edges of the objective's Eq. 6.3 deformation cost.
double pathDeformation(const DeformationCostObjective& objective, const og::PathGeometric& p) {
  double sum = 0;
  for (std::size_t i = 1; i < p.getStateCount(); ++i)
    sum += objective.deformationCost(p.getState(i - 1), p.getState(i));
  return sum;
}

// Every configuration of \p path at 10x the validator's resolution is free of the rigid
// obstacles of \p scene and of self-collision (exact shapes); returns the number checked.
int expectDenselyFree(const og::PathGeometric& path, const ArmSceneRobot& robot,
                      const Scene& scene) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const auto* validator =
      dynamic_cast<const ompl_deform::arm::ArmMotionValidator*>(si->getMotionValidator().get());
  EXPECT_NE(validator, nullptr);
  if (validator == nullptr) return 0;
  const ompl_deform::arm::ArmValidityChecker exact(si, robot.arm(), scene);
  const double step = validator->step() / 10;
  ob::ScopedState<> t(si->getStateSpace());
  int checked = 0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const ob::State *a = path.getState(i - 1), *b = path.getState(i);
    const int n = std::max(1, static_cast<int>(std::ceil(si->distance(a, b) / step)));
    for (int k = 0; k <= n; ++k, ++checked) {
      si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, t.get());
      EXPECT_FALSE(exact.touchesObstacle(t.get())) << "edge " << i << " at " << k << "/" << n;
      EXPECT_FALSE(exact.selfCollides(t.get())) << "edge " << i << " at " << k << "/" << n;
    }
  }
  return checked;
}

}  // namespace

TEST(ArmScene, ErrorsNameTheSceneFileAndField) {
  const std::string src = (ompl_deform::test::processScratch().path() / "arm_errors.yaml").string();
  const std::string zero = "[0, 0, 0, 0, 0, 0, 0]";
  EXPECT_EQ(errorOf(armScene("", zero), src), "(no error)");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {armScene("", "[0, 0, 0]"), src + ": start has 3 joint values, the arm 'arm7' has 7"},
      {armScene("", "[0, 3, 0, 0, 0, 0, 0]"), src + ": start: joint 'a2' = 3 is outside"},
      {armScene(", disable_collisions: [[link1, nope]]", zero),
       src + ": 'robot.disable_collisions': link 'nope' is not on the chain"},
      {armScene(", base: nowhere", zero), src + ": 'robot.file': "},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string e = errorOf(yaml, src);
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
  }
  // A urdf scene needs its robot, and a built-in robot's scene takes none.
  const Scene s = Scene::parse(armScene("", zero), src);
  EXPECT_THROW(SceneSetup(s, SetupOptions{}), PlanningError);
}

TEST(ArmScene, FoamMatAwareBeatsIgnoreAndRigidFails) {
  Scene scene =
      Scene::read(std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/arm_foam_mat.yaml");
  ASSERT_EQ(scene.robot.kind, RobotKind::Urdf);
  ASSERT_EQ(scene.roadmap.milestones, 1000u);  // the thesis's roadmap; smaller here
  auto robot = std::make_shared<const ArmSceneRobot>(scene);
  ompl::RNG::setSeed(7);  // one roadmap (one edge-costing thread)

  SetupOptions options;
  options.alpha = 0.9;
  SceneSetup aware(scene, options, robot);
  auto planner =
      aware.setPlanner("deformation_prmstar", {{"threads", "1"}, {"max_nearest_neighbors", "30"}});
  aware.simpleSetup()->setup();
  auto* prm = dynamic_cast<DeformationPRMstar*>(planner.get());
  ASSERT_NE(prm, nullptr);
  prm->growRoadmap(800);
  const auto& pdef = aware.simpleSetup()->getProblemDefinition();
  auto solve = [&](double alpha) {
    planner->clearQuery();
    pdef->clearSolutionPaths();
    planner->params().setParam("alpha", std::to_string(alpha));
    // The roadmap is built: its first solution is its optimum (the time cap guards a hang).
    return aware.simpleSetup()->solve(ob::plannerOrTerminationCondition(
        ob::exactSolnPlannerTerminationCondition(pdef), ob::timedPlannerTerminationCondition(120)));
  };
  ASSERT_EQ(solve(0.9), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric awarePath = aware.simpleSetup()->getSolutionPath();
  ASSERT_EQ(solve(0.0), ob::PlannerStatus::EXACT_SOLUTION);  // the ignore view
  const og::PathGeometric ignorePath = aware.simpleSetup()->getSolutionPath();

  const auto& objective = *aware.deformationObjective();
  const double awareDef = pathDeformation(objective, awarePath);
  const double ignoreDef = pathDeformation(objective, ignorePath);
  std::printf("predicted deformation: ignore %.3f J, aware %.3f J; travel %.3f vs %.3f rad\n",
              ignoreDef, awareDef, ignorePath.length(), awarePath.length());
  EXPECT_GT(ignoreDef, 3 * awareDef);
  EXPECT_GT(ignoreDef, 0.5);  // the ignore path pushes through the mat
  EXPECT_LE(ignorePath.length(), awarePath.length() + 1e-9);
  EXPECT_GT(expectDenselyFree(awarePath, *robot, scene), 100);
  EXPECT_GT(expectDenselyFree(ignorePath, *robot, scene), 100);
  // The simulator's truth: the arm's link capsules pushed through the mat along each path.
  const PathEvaluator evaluator = aware.evaluator(true);
  const double ignoreSim = evaluator.evaluate(ignorePath).simulatedCost;
  const double awareSim = evaluator.evaluate(awarePath).simulatedCost;
  std::printf("simulated deformation: ignore %.3f J, aware %.3f J\n", ignoreSim, awareSim);
  EXPECT_GT(ignoreSim, 3 * awareSim);

  // The rigid view: the goal has the wrist in the mat, so no path.
  options.view = PlanningView::Rigid;
  SceneSetup rigid(scene, options, robot);
  rigid.setPlanner("deformation_prmstar", {{"threads", "1"}});
  rigid.simpleSetup()->setup();
  EXPECT_FALSE(rigid.simpleSetup()->getSpaceInformation()->isValid(rigid.space().goal().get()));
  EXPECT_TRUE(rigid.simpleSetup()->getSpaceInformation()->isValid(rigid.space().start().get()));
  EXPECT_NE(rigid.simpleSetup()->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

// Arm roadmaps survive a file round trip (same milestones, edges and cached Eq. 6.3 costs), and
// a roadmap loaded into a scene with a new wall keeps no milestone or edge that the wall blocks.
TEST(ArmScene, RoadmapFilesRoundTripAndAreRevalidated) {
  const std::string path = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/arm_foam_mat.yaml";
  const Scene scene = Scene::read(path);
  auto makePlanner = [](SceneSetup& setup) {
    auto p =
        setup.setPlanner("deformation_prmstar", {{"threads", "1"}, {"max_nearest_neighbors", "8"}});
    setup.simpleSetup()->setup();
    return std::dynamic_pointer_cast<DeformationPRMstar>(p);
  };
  ompl::RNG::setSeed(3);
  SceneSetup a(scene, SetupOptions{}, std::make_shared<const ArmSceneRobot>(scene));
  const auto pa = makePlanner(a);
  ASSERT_NE(pa, nullptr);
  pa->growRoadmap(80);
  const std::string file = ompl_deform::test::processScratch().file("arm.roadmap");
  pa->writeRoadmap(file);

  SceneSetup b(scene, SetupOptions{}, std::make_shared<const ArmSceneRobot>(scene));
  const auto pb = makePlanner(b);
  pb->readRoadmap(file);
  EXPECT_EQ(pb->lastReadDropped(), (std::pair<std::size_t, std::size_t>(0, 0)));
  ASSERT_EQ(pb->milestoneCount(), pa->milestoneCount());
  const auto ca = pa->edgeCosts(), cb = pb->edgeCosts();
  ASSERT_EQ(ca.size(), cb.size());
  ASSERT_GT(ca.size(), 50u);
  int deformed = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].u, cb[i].u);
    EXPECT_EQ(ca[i].v, cb[i].v);
    EXPECT_EQ(ca[i].travel, cb[i].travel);
    EXPECT_EQ(ca[i].deformationMean, cb[i].deformationMean);
    EXPECT_EQ(ca[i].deformationStddev, cb[i].deformationStddev);
    EXPECT_EQ(ca[i].deformationMeanReverse, cb[i].deformationMeanReverse);
    EXPECT_EQ(ca[i].weight, cb[i].weight);
    deformed += ca[i].deformationMean > 0;
  }
  EXPECT_GT(deformed, 0) << "no edge touches the mat: the costs were not checked";

  // A wall beside the arm (y = 0.35 .. 0.45, the arm's left): loaded milestones and edges
  // that meet it are dropped, and the rest are densely free of it.
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "obstacles:\n";
  text.insert(text.find(key) + key.size(),
              "  - {name: wall, type: box, position: [0, 0.4, 0.6], size: [1.2, 0.1, 1.2]}\n");
  const Scene walled = Scene::parse(text, path);
  auto robot = std::make_shared<const ArmSceneRobot>(walled);
  SceneSetup c(walled, SetupOptions{}, robot);
  const auto pc = makePlanner(c);
  pc->readRoadmap(file);
  const auto [droppedMilestones, droppedEdges] = pc->lastReadDropped();
  EXPECT_GT(droppedMilestones + droppedEdges, 0u);
  EXPECT_EQ(pc->milestoneCount() + droppedMilestones, pa->milestoneCount());
  const ob::SpaceInformationPtr& si = c.simpleSetup()->getSpaceInformation();
  int checked = 0;
  const auto kept = pc->edgeCosts();
  for (std::size_t i = 0; i < kept.size(); i += 2) {  // every other edge keeps the test short
    og::PathGeometric edge(si, pc->milestoneState(kept[i].u), pc->milestoneState(kept[i].v));
    checked += expectDenselyFree(edge, *robot, walled);
  }
  EXPECT_GT(checked, 100);
}

// The online view of an arm scene costs a motion by simulating the arm's link capsules through
// the mat: the setup's objective charges exactly the simulator's cost of the body's motion.
TEST(ArmScene, OnlineViewSimulatesTheLinksThroughTheMat) {
  const Scene scene =
      Scene::read(std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/arm_foam_mat.yaml");
  SetupOptions options;
  options.view = PlanningView::Online;
  options.alpha = 1.0;
  SceneSetup online(scene, options, std::make_shared<const ArmSceneRobot>(scene));
  const auto& objective = *online.deformationObjective();
  ASSERT_TRUE(objective.costsBody(0));
  const ob::StateSpacePtr& space = online.space().space();
  // Start (tool in front of the mat) to goal (forearm on its top edge): through the mat.
  const ob::ScopedState<> start = online.space().start(), goal = online.space().goal();
  const auto poses = BodyPath::shapePoses(*online.space().robotGeometry(), *space,
                                          {start.get(), goal.get()}, objective.bodyResolution());
  const double simulated = online.simulators()
                               .at(0)
                               ->simulateBody(*online.space().robotGeometry()->contactBody(), poses)
                               .cost;
  EXPECT_GT(simulated, 0.1);
  EXPECT_EQ(objective.deformationCost(start.get(), goal.get()), simulated);
  // The same motion with the base turned to a1 = 1.6 rad, away from the mat: exactly 0.
  ob::ScopedState<> a = start, b = goal;
  a[0] = b[0] = 1.6;
  EXPECT_EQ(objective.deformationCost(a.get(), b.get()), 0.0);
}
