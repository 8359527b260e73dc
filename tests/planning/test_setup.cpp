// SceneSetup end to end in the curtain corridor (thesis 6.1): paths are checked against the rigid
// obstacles by an independent collision backend and an analytic disc-vs-box test, moved objects
// re-cost exactly the touched edges, saved roadmaps answer identically, and PathEvaluator's
// prediction equals the objective's per-segment costs summed.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "FirstSolution.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_deform::planning;

namespace {

const std::string kCorridor =
    std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml";

// OMPL's seed can only be set before the first random number (once per process).
void seedOnce() {
  static const bool seeded = (ompl::RNG::setSeed(7), true);
  (void)seeded;
}

struct Planned {
  std::unique_ptr<SceneSetup> setup;
  DeformationPRMstar* prm = nullptr;
};

// Aware setup of the corridor with DeformationPRMstar and a roadmap of `milestones`.
Planned corridorPrm(unsigned milestones, const std::string& backend = "bullet",
                    double alpha = 0.5) {
  seedOnce();
  SetupOptions o;
  o.view = PlanningView::Aware;
  o.collision = backend;
  o.alpha = alpha;
  Planned p;
  p.setup = std::make_unique<SceneSetup>(Scene::read(kCorridor), o);
  const ob::PlannerPtr planner = p.setup->setPlanner("deformation_prmstar");
  p.prm = dynamic_cast<DeformationPRMstar*>(planner.get());
  p.prm->setThreads(2);
  p.setup->simpleSetup()->setup();
  if (milestones > 0) p.prm->growRoadmap(milestones);
  return p;
}

// Distance in the plane from (x, y) to an axis-aligned box obstacle (0 inside).
double boxDistance(const RigidObstacle& o, double x, double y) {
  const Eigen::Vector3d c = o.pose.translation();
  const double dx = std::max(0.0, std::abs(x - c.x()) - o.size.x() / 2);
  const double dy = std::max(0.0, std::abs(y - c.y()) - o.size.y() / 2);
  return std::hypot(dx, dy);
}

// The path densified to 10x the validity checking resolution.
std::vector<ob::ScopedState<>> densify(const ob::SpaceInformationPtr& si,
                                       const og::PathGeometric& path) {
  std::vector<ob::ScopedState<>> out;
  const auto& space = si->getStateSpace();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const unsigned n =
        10 * std::max(1u, space->validSegmentCount(path.getState(i), path.getState(i + 1)));
    for (unsigned k = 0; k < n; ++k) {
      ob::ScopedState<> s(space);
      space->interpolate(path.getState(i), path.getState(i + 1), double(k) / n, s.get());
      out.push_back(s);
    }
  }
  ob::ScopedState<> last(space);
  space->copyState(last.get(), path.getState(path.getStateCount() - 1));
  out.push_back(last);
  return out;
}

// Independent rigid check of a corridor path: densified states that the other backend or the
// analytic disc-vs-wall test finds in collision.
int collisions(const SceneSetup& setup, const og::PathGeometric& path,
               const CollisionWorld& independent, const std::string& what) {
  const Scene& scene = setup.scene();
  const double r = scene.robot.radius;
  const auto& geometry = *setup.space().geometry();
  int n = 0;
  for (const auto& s : densify(setup.simpleSetup()->getSpaceInformation(), path)) {
    const Eigen::Isometry3d pose = geometry.pose(s.get());
    bool hit = independent.inCollision(pose);
    for (const auto& o : scene.obstacles) {
      EXPECT_EQ(o.kind, ShapeKind::Box);
      hit = hit || boxDistance(o, pose.translation().x(), pose.translation().y()) <= r;
    }
    if (hit && n++ == 0 && !what.empty())
      ADD_FAILURE() << what << ": robot at " << pose.translation().transpose() << " touches a wall";
  }
  return n;
}

// A random valid SE(2) state of the setup.
ob::ScopedState<> randomValid(const SceneSetup& setup) {
  const auto& si = setup.simpleSetup()->getSpaceInformation();
  ob::ScopedState<> s(si->getStateSpace());
  do s.random();
  while (!si->isValid(s.get()));
  return s;
}

std::vector<ob::ScopedState<>> states(const SceneSetup& setup, const og::PathGeometric& p) {
  std::vector<ob::ScopedState<>> out;
  for (std::size_t i = 0; i < p.getStateCount(); ++i) {
    out.emplace_back(setup.simpleSetup()->getStateSpace());
    setup.simpleSetup()->getStateSpace()->copyState(out.back().get(), p.getState(i));
  }
  return out;
}

}  // namespace

// 30 random queries on one DeformationPRMstar roadmap (Bullet), checked with FCL and analytically.
TEST(SceneSetup, DeformationPrmPathsNeverTouchRigidObstacles) {
  Planned p = corridorPrm(500);
  const auto fcl = makeCollisionWorld(p.setup->scene(), "fcl");
  const auto& ss = p.setup->simpleSetup();
  int solved = 0;
  for (int q = 0; q < 30; ++q) {
    const auto a = randomValid(*p.setup), b = randomValid(*p.setup);
    p.prm->clearQuery();
    ss->setStartAndGoalStates(a, b, 1e-6);
    if (ss->solve(planning_test::firstSolution(ss->getProblemDefinition(), 2.0)) !=
        ob::PlannerStatus::EXACT_SOLUTION)
      continue;
    ++solved;
    EXPECT_EQ(collisions(*p.setup, ss->getSolutionPath(), *fcl, "query " + std::to_string(q)), 0);
  }
  std::cout << solved << " of 30 queries solved\n";
  EXPECT_GE(solved, 25);
  // Control: the independent check is not vacuous (a motion through wall_left and one grazing
  // the end of wall_right by 1 cm).
  const auto& si = ss->getSpaceInformation();
  auto motion = [&](double x0, double y0, double x1, double y1) {
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    a = std::vector<double>{x0, y0, 0};
    b = std::vector<double>{x1, y1, 0};
    return og::PathGeometric(si, a.get(), b.get());
  };
  EXPECT_GT(collisions(*p.setup, motion(0.45, 0.5, 0.45, 2.5), *fcl, ""), 0);
  EXPECT_GT(collisions(*p.setup, motion(2.96, 0.5, 2.96, 2.5), *fcl, ""), 0);
  EXPECT_EQ(collisions(*p.setup, motion(2.94, 0.5, 2.94, 2.5), *fcl, ""), 0);
}

// A stock planner (PRMstar) with the DeformationCostObjective, planning with FCL, checked with
// Bullet and analytically.
TEST(SceneSetup, StockPrmStarPathsNeverTouchRigidObstacles) {
  seedOnce();
  SetupOptions o;
  o.collision = "fcl";
  SceneSetup setup(Scene::read(kCorridor), o);
  setup.setPlanner("prmstar");
  const auto& ss = setup.simpleSetup();
  ss->setup();
  const auto bullet = makeCollisionWorld(setup.scene(), "bullet");
  int solved = 0;
  for (int q = 0; q < 30; ++q) {
    const auto a = randomValid(setup), b = randomValid(setup);
    ss->getPlanner()->clearQuery();
    ss->setStartAndGoalStates(a, b, 1e-6);
    if (ss->solve(0.15) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    ++solved;
    EXPECT_EQ(collisions(setup, ss->getSolutionPath(), *bullet, "query " + std::to_string(q)), 0);
  }
  std::cout << solved << " of 30 queries solved\n";
  EXPECT_GE(solved, 20);
}

// Moving a curtain re-costs exactly the edges that may touch it at the old or the new pose; all
// edges then equal a fresh evaluation, and the others are bitwise unchanged.
TEST(SceneSetup, MovedObjectChangesExactlyTheAffectedEdges) {
  Planned p = corridorPrm(300);
  const auto& obj = p.setup->deformationObjective();
  ASSERT_TRUE(obj);
  const auto before = p.prm->edgeCosts();
  ASSERT_GT(before.size(), 100u);
  const DeformationCostFunctionPtr& curtain = p.setup->predictors().at(0);
  const auto& geometry = *p.setup->space().geometry();
  auto pos = [&](std::size_t i) { return geometry.position(p.prm->milestoneState(i)); };

  const Eigen::Isometry3d oldPose = curtain->pose();
  std::vector<bool> touched(before.size());
  for (std::size_t e = 0; e < before.size(); ++e)
    touched[e] = curtain->mayAffect(pos(before[e].u), pos(before[e].v));
  Eigen::Isometry3d newPose = oldPose;
  newPose.translation() += Eigen::Vector3d(0.35, 0.25, 0);
  curtain->setPose(newPose);
  std::size_t expected = 0;
  for (std::size_t e = 0; e < before.size(); ++e) {
    touched[e] = touched[e] || curtain->mayAffect(pos(before[e].u), pos(before[e].v));
    expected += touched[e];
  }
  ASSERT_GT(expected, 0u);
  EXPECT_EQ(p.prm->objectMoved(0, oldPose), expected);

  const auto after = p.prm->edgeCosts();
  ASSERT_EQ(after.size(), before.size());
  std::size_t changed = 0;
  for (std::size_t e = 0; e < after.size(); ++e) {
    ASSERT_EQ(after[e].u, before[e].u);
    ASSERT_EQ(after[e].v, before[e].v);
    const ob::State* su = p.prm->milestoneState(after[e].u);
    const ob::State* sv = p.prm->milestoneState(after[e].v);
    const double fresh = obj->deformationPrediction(su, sv).mean;
    EXPECT_NEAR(after[e].deformationMean, fresh, 1e-12 * (1 + std::abs(fresh))) << "edge " << e;
    EXPECT_NEAR(after[e].travel, obj->travelCost(su, sv), 1e-12);
    if (!touched[e]) {
      EXPECT_EQ(after[e].deformationMean, before[e].deformationMean) << "edge " << e;
      EXPECT_EQ(after[e].weight, before[e].weight) << "edge " << e;
    }
    changed += after[e].deformationMean != before[e].deformationMean;
  }
  EXPECT_GT(changed, 0u);
}

// A saved and reloaded roadmap answers the corridor query with the same path and cost.
TEST(SceneSetup, ReloadedRoadmapGivesIdenticalSolutions) {
  const std::string file =
      (std::filesystem::temp_directory_path() / ("h7_roadmap_" + std::to_string(::getpid())))
          .string();
  Planned a = corridorPrm(400);
  a.prm->writeRoadmap(file);
  ASSERT_EQ(a.setup->simpleSetup()->solve(
                planning_test::firstSolution(a.setup->simpleSetup()->getProblemDefinition(), 2.0)),
            ob::PlannerStatus::EXACT_SOLUTION);
  const auto pathA = states(*a.setup, a.setup->simpleSetup()->getSolutionPath());
  const double costA = a.prm->lastSolutionCost();

  Planned b = corridorPrm(0);
  // RoadmapFile checks StateSpace::getName, which OMPL numbers per process ("SE2CompoundSpace9"):
  // a second setup in the same process needs the saved name.
  b.setup->simpleSetup()->getStateSpace()->setName(
      a.setup->simpleSetup()->getStateSpace()->getName());
  b.prm->readRoadmap(file);
  std::filesystem::remove(file);
  EXPECT_EQ(b.prm->milestoneCount(), a.prm->milestoneCount() - 2);
  ASSERT_EQ(b.setup->simpleSetup()->solve(
                planning_test::firstSolution(b.setup->simpleSetup()->getProblemDefinition(), 2.0)),
            ob::PlannerStatus::EXACT_SOLUTION);
  const auto pathB = states(*b.setup, b.setup->simpleSetup()->getSolutionPath());
  EXPECT_DOUBLE_EQ(b.prm->lastSolutionCost(), costA);
  ASSERT_EQ(pathB.size(), pathA.size());
  for (std::size_t i = 0; i < pathA.size(); ++i)
    EXPECT_EQ(pathA[i].reals(), pathB[i].reals()) << "state " << i;
}

// PathEvaluator's predicted deformation is the objective's per-segment cost summed (weights 1),
// on the planner's path and on the straight start-goal path through the left curtain.
TEST(SceneSetup, PathEvaluatorMatchesObjectiveSegmentCosts) {
  Planned p = corridorPrm(300, "bullet", 0.8);
  const auto& obj = p.setup->deformationObjective();
  for (std::size_t i = 0; i < obj->objects().size(); ++i) obj->setObjectWeight(i, 1.0);
  p.prm->recostAllEdges();
  ASSERT_EQ(p.setup->simpleSetup()->solve(
                planning_test::firstSolution(p.setup->simpleSetup()->getProblemDefinition(), 2.0)),
            ob::PlannerStatus::EXACT_SOLUTION);
  og::PathGeometric straight(p.setup->simpleSetup()->getSpaceInformation(),
                             p.setup->space().start().get(), p.setup->space().goal().get());
  const PathEvaluator evaluator = p.setup->evaluator(false);
  for (const og::PathGeometric* path : {&p.setup->simpleSetup()->getSolutionPath(), &straight}) {
    double deformation = 0, travel = 0;
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i) {
      deformation += obj->deformationCost(path->getState(i), path->getState(i + 1));
      travel += obj->travelCost(path->getState(i), path->getState(i + 1));
    }
    const PathCost c = evaluator.evaluate(*path);
    EXPECT_NEAR(c.predicted.mean, deformation, 1e-9 * (1 + deformation));
    EXPECT_NEAR(c.travelLength, travel, 1e-9 * (1 + travel));
    ASSERT_EQ(c.objects.size(), 2u);
    EXPECT_NEAR(c.objects[0].predicted.mean + c.objects[1].predicted.mean, c.predicted.mean,
                1e-9 * (1 + deformation));
    // The planner's path may slip between the curtains at a predicted cost of 0; the straight
    // one pushes the left curtain.
    if (path == &straight) {
      EXPECT_GT(deformation, 1.0);
      EXPECT_GT(c.objects[0].predicted.mean, 1.0);
    }
  }
}

// readRoadmap compares StateSpace::getName, which OMPL numbers per process; SceneSpace gives its
// spaces fixed names so that a roadmap saved from one setup loads into another of the scene.
TEST(SceneSetup, RoadmapLoadsIntoAnotherSetupOfTheSameScene) {
  const std::string file =
      (std::filesystem::temp_directory_path() / ("h7_roadmap2_" + std::to_string(::getpid())))
          .string();
  Planned a = corridorPrm(100);
  a.prm->writeRoadmap(file);
  Planned b = corridorPrm(0);
  EXPECT_NO_THROW(b.prm->readRoadmap(file));
  std::filesystem::remove(file);
  EXPECT_EQ(b.prm->milestoneCount(), a.prm->milestoneCount());
}

// A 3D model on a 2D scene's deformable (and a 2D model in a 3D scene) is refused when the
// scene is set up, naming the scene, the deformable and both dimensions.
TEST(SceneSetup, ModelOfTheOtherDimensionIsRefused) {
  const std::string demos = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/";
  struct Case {
    std::string scene, from, to, message;
  };
  for (const Case& c : std::vector<Case>{
           {"scenes/curtain_corridor_2d.yaml", "../models/curtain_2d.gpm",
            "../models/foam_cube_3d.gpm", "is a dim 3 model, the scene has dimension 2"},
           {"scenes/foam_cube_table_3d.yaml", "../models/foam_cube_3d.gpm",
            "../models/curtain_2d.gpm", "is a dim 2 model, the scene has dimension 3"}}) {
    std::ifstream in(demos + c.scene);
    std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    yaml.replace(yaml.find(c.from), c.from.size(), c.to);
    // Parsed as if it sat beside the demo scene, so that relative paths resolve the same.
    const Scene scene = Scene::parse(yaml, demos + c.scene);
    for (PlanningView view : {PlanningView::Aware, PlanningView::Ignore}) {
      SetupOptions o;
      o.view = view;
      try {
        SceneSetup setup(scene, o);
        ADD_FAILURE() << c.scene << ": mismatched model accepted";
      } catch (const ompl_deform::planning::PlanningError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(demos + c.scene + ": deformable '"), std::string::npos) << msg;
        EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
      }
    }
  }
}
