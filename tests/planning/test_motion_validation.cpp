// Motion validation that cannot clip corners: clearance is a lower bound of the analytic
// distance for both backends; ClearanceMotionValidator refuses corner cuts and rotation
// sweeps that sampled checks miss, reports a certified last valid state, and no motion it
// accepts (directly, or in paths planned by RRTConnect and PRM through SceneSetup) penetrates
// an obstacle when sampled at 1 mm, checked with closed-form distances (MotionTestScenes.h).
#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <random>
#include <thread>

#include "MotionTestScenes.h"
#include "ompl_deform/planning/ClearanceMotionValidator.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/DeformableStateValidityChecker.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SceneSetup.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace motion_test;

namespace {

constexpr double kSample = 1e-3;  // independent check: no robot point moves more between samples

/** Space information of a scene with the validity checker, our validator and OMPL's. */
struct World {
  Scene scene;
  SceneSpace space;
  ob::SpaceInformationPtr si;
  CollisionWorldConstPtr world;
  std::shared_ptr<ClearanceMotionValidator> clearance;
  std::shared_ptr<ob::DiscreteMotionValidator> discrete;
  World(const Scene& s, const std::string& backend)
      : scene(s), space(s), si(std::make_shared<ob::SpaceInformation>(space.space())) {
    world = makeCollisionWorld(scene, backend);
    si->setStateValidityChecker(
        std::make_shared<DeformableStateValidityChecker>(si, world, space.geometry()));
    si->setStateValidityCheckingResolution(0.005);
    clearance = std::make_shared<ClearanceMotionValidator>(si, world, space.geometry());
    si->setMotionValidator(clearance);
    si->setup();
    discrete = std::make_shared<ob::DiscreteMotionValidator>(si);
  }
  ob::ScopedState<> state(const std::vector<double>& v) const { return space.state(v, "test"); }
  ob::ScopedState<> randomValid(std::mt19937& rng) const {
    for (;;) {
      ob::ScopedState<> s = state(randomValues(scene, rng));
      if (si->isValid(s.get())) return s;
    }
  }
};

/** Smallest analytic signed distance along s1 -> s2, sampled so that no robot point moves
    more than kSample between samples (own bound: translation plus rotation angle times the
    half diagonal of a box robot; other robots' shapes do not change under their rotations). */
double minDistanceAlong(const Scene& scene, const SceneSpace& space, const ob::State* s1,
                        const ob::State* s2) {
  const StateGeometry& g = *space.geometry();
  const Eigen::Isometry3d a = g.pose(s1), b = g.pose(s2);
  double move = (b.translation() - a.translation()).norm();
  if (scene.robot.kind == RobotKind::RigidBody)
    move += Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 0.5 *
            scene.robot.boxSize.norm();
  const int n = std::max(1, static_cast<int>(std::ceil(move / kSample)));
  ob::ScopedState<> s(space.space());
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    space.space()->interpolate(s1, s2, static_cast<double>(i) / n, s.get());
    best = std::min(best, signedDistance(scene, g.pose(s.get())));
  }
  return best;
}

double minDistanceAlong(const Scene& scene, const SceneSpace& space,
                        const og::PathGeometric& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    best = std::min(best, minDistanceAlong(scene, space, path.getState(i), path.getState(i + 1)));
  return best;
}

Scene cornerScene() {
  return Scene::parse(
      "dimension: 2\n"
      "bounds: {min: [0, 0], max: [4, 4]}\n"
      "robot: {type: point}\n"
      "obstacles:\n"
      "  - {name: block, type: box, position: [1.5, 0.5], size: [1, 1]}\n"
      "start: [0.2, 3]\n"
      "goal: [3, 3]\n",
      "corner.yaml");
}

}  // namespace

TEST(ClearanceBound, BackendsNeverExceedTheAnalyticDistance) {
  for (const auto& c : cases()) {
    for (const std::string& backend : CollisionWorld::backends()) {
      World w(c.scene, backend);
      std::mt19937 rng(3);
      int compared = 0, near = 0;
      double worstOver = -1e9, worstUnder = 0;
      for (int i = 0; i < 1500; ++i) {
        const auto s = w.state(randomValues(c.scene, rng));
        const Eigen::Isometry3d T = w.space.geometry()->pose(s.get());
        const double truth = signedDistance(c.scene, T);
        const double got = w.world->clearance(T);
        if (truth < -1e-6) {
          EXPECT_LE(got, 0) << c.name << " " << backend;
          continue;
        }
        if (truth < 1e-6) continue;
        ++compared;
        near += truth < 0.05;
        worstOver = std::max(worstOver, got - truth);
        worstUnder = std::max(worstUnder, truth - got);
      }
      // Sound: never above the truth (up to double rounding). Tight: exact for points, spheres
      // and the planar disc; box robots may lose a little where a vertex meets an edge (the
      // bound follows the GJK direction there).
      const bool box = c.scene.robot.kind == RobotKind::RigidBody;
      EXPECT_LE(worstOver, 1e-9) << c.name << " " << backend;
      EXPECT_LE(worstUnder, box ? 1e-4 : 1e-9) << c.name << " " << backend;
      EXPECT_GE(compared, 500) << c.name << " " << backend;
      EXPECT_GE(near, 20) << c.name << " " << backend;
      std::printf("%-15s %-6s compared %4d (near %3d): clearance - truth in [%.2e, %.2e]\n",
                  c.name.c_str(), backend.c_str(), compared, near, -worstUnder, worstOver);
    }
  }
}

TEST(ClearanceMotionValidator, RefusesACornerCutThatTheDiscreteValidatorAccepts) {
  for (const std::string& backend : CollisionWorld::backends()) {
    World w(cornerScene(), backend);
    // The line y = x - 0.002 cuts the block's corner (1, 1): inside it for x in (1, 1.002), 1 mm
    // deep at the chord's middle, between two of OMPL's samples (every 0.02 in t).
    const auto s1 = w.state({0.49, 0.488}), s2 = w.state({1.49, 1.488});
    const int nd = static_cast<int>(w.space.space()->validSegmentCount(s1.get(), s2.get()));
    ASSERT_EQ(nd, 50);
    ob::ScopedState<> s(w.space.space());
    for (int j = 0; j <= nd; ++j) {
      w.space.space()->interpolate(s1.get(), s2.get(), static_cast<double>(j) / nd, s.get());
      EXPECT_GT(signedDistance(w.scene, w.space.geometry()->pose(s.get())), 5e-3);
    }
    w.space.space()->interpolate(s1.get(), s2.get(), 0.511, s.get());
    EXPECT_NEAR(signedDistance(w.scene, w.space.geometry()->pose(s.get())), -1e-3 - 1e-4, 1e-6);
    EXPECT_LT(minDistanceAlong(w.scene, w.space, s1.get(), s2.get()), -1e-3);
    EXPECT_TRUE(w.discrete->checkMotion(s1.get(), s2.get())) << backend;
    EXPECT_FALSE(w.clearance->checkMotion(s1.get(), s2.get())) << backend;
    EXPECT_FALSE(w.si->checkMotion(s1.get(), s2.get())) << backend;  // installed
    // 2 mm the other way the line passes the corner 1.3 mm off: accepted.
    const auto t1 = w.state({0.49, 0.492}), t2 = w.state({1.49, 1.492});
    EXPECT_GT(minDistanceAlong(w.scene, w.space, t1.get(), t2.get()), 1e-3);
    EXPECT_TRUE(w.clearance->checkMotion(t1.get(), t2.get())) << backend;
    EXPECT_GT(ClearanceMotionValidator::lastSteps(), 2u);
  }
}

TEST(ClearanceMotionValidator, RotationsSweepTheWholeBody) {
  // A 1 m bar turning about z from yaw -30 to 30 deg at x = 0.5: its tip reaches x = 0.958 at
  // the ends and 1.0 at yaw 0.
  const std::string head =
      "dimension: 3\n"
      "bounds: {min: [0, 0, 0], max: [2, 2, 2]}\n"
      "robot: {type: rigid_body, size: [1.0, 0.1, 0.1]}\n"
      "obstacles:\n";
  const std::string tail =
      "start: [0.5, 1, 1, 0, 0, -0.25881904510252074, 0.9659258262890683]\n"
      "goal: [0.5, 1, 1, 0, 0, 0.25881904510252074, 0.9659258262890683]\n";
  for (const std::string& backend : CollisionWorld::backends()) {
    World hit(
        Scene::parse(head + "  - {type: box, position: [1.03, 1, 1], size: [0.1, 2, 2]}\n" + tail,
                     "bar.yaml"),
        backend);
    World miss(
        Scene::parse(head + "  - {type: box, position: [1.06, 1, 1], size: [0.1, 2, 2]}\n" + tail,
                     "bar.yaml"),
        backend);
    for (World* w : {&hit, &miss}) {
      const auto a = w->space.start(), b = w->space.goal();
      ASSERT_TRUE(w->si->isValid(a.get()) && w->si->isValid(b.get())) << backend;
      const bool free = minDistanceAlong(w->scene, w->space, a.get(), b.get()) > 0;
      EXPECT_EQ(free, w == &miss);
      EXPECT_EQ(w->clearance->checkMotion(a.get(), b.get()), free) << backend;
      EXPECT_NEAR(w->clearance->motionBound(a.get(), b.get()), M_PI / 3 * 0.5 * std::sqrt(1.02),
                  1e-9);
    }
  }
}

TEST(ClearanceMotionValidator, LastValidIsCertifiedAndAtTheContact) {
  for (const std::string& backend : CollisionWorld::backends()) {
    World w(
        planarScene("{type: disc, radius: 0.05, height: 0.1}", "[0.3, 0.3, 0]", "[3.7, 2.7, 0]"),
        backend);
    // Straight into wall_low (face x = 1.95): contact at x = 1.9, t = 0.5, while turning.
    const auto a = w.state({1.4, 0.6, 0}), b = w.state({2.4, 0.6, 1.0});
    ob::ScopedState<> last(w.space.space());
    std::pair<ob::State*, double> lastValid(last.get(), -1);
    EXPECT_FALSE(w.clearance->checkMotion(a.get(), b.get(), lastValid)) << backend;
    EXPECT_LE(lastValid.second, 0.5) << backend;
    EXPECT_GE(lastValid.second, 0.5 - 1e-3) << backend;
    ob::ScopedState<> expect(w.space.space());
    w.space.space()->interpolate(a.get(), b.get(), lastValid.second, expect.get());
    EXPECT_LT(w.space.space()->distance(expect.get(), last.get()), 1e-12);
    EXPECT_GT(minDistanceAlong(w.scene, w.space, a.get(), last.get()), 0) << backend;
    EXPECT_TRUE(w.si->isValid(last.get())) << backend;
    // Without a state pointer only the fraction is written; a valid motion leaves it alone.
    std::pair<ob::State*, double> fractionOnly(nullptr, -1);
    EXPECT_FALSE(w.clearance->checkMotion(a.get(), b.get(), fractionOnly));
    EXPECT_DOUBLE_EQ(fractionOnly.second, lastValid.second);
    const auto c = w.state({1.4, 0.6, 0}), d = w.state({1.7, 0.6, -2});
    std::pair<ob::State*, double> untouched(nullptr, -1);
    EXPECT_TRUE(w.clearance->checkMotion(c.get(), d.get(), untouched));
    EXPECT_EQ(untouched.second, -1);
    // A start inside an obstacle: fraction 0.
    const auto in = w.state({2.0, 0.6, 0});
    EXPECT_FALSE(w.clearance->checkMotion(in.get(), c.get(), fractionOnly));
    EXPECT_EQ(fractionOnly.second, 0);
  }
}

TEST(ClearanceMotionValidator, SettersAndArguments) {
  World w(cornerScene(), "bullet");
  EXPECT_THROW(w.clearance->setMinClearance(0), PlanningError);
  EXPECT_THROW(w.clearance->setMinClearance(NAN), PlanningError);
  EXPECT_THROW(w.clearance->setMaxSteps(0), PlanningError);
  EXPECT_THROW(ClearanceMotionValidator(w.si, nullptr, w.space.geometry()), PlanningError);
  EXPECT_THROW(ClearanceMotionValidator(w.si, w.world, nullptr), PlanningError);
  // A motion sliding 1.3 mm past the corner needs many steps: a small step budget refuses it.
  const auto t1 = w.state({0.49, 0.492}), t2 = w.state({1.49, 1.492});
  EXPECT_TRUE(w.clearance->checkMotion(t1.get(), t2.get()));
  const unsigned steps = ClearanceMotionValidator::lastSteps();
  w.clearance->setMaxSteps(steps - 1);
  EXPECT_FALSE(w.clearance->checkMotion(t1.get(), t2.get()));
  w.clearance->setMaxSteps(ClearanceMotionValidator::kDefaultMaxSteps);
  // A minimum clearance above the pass distance refuses it too.
  w.clearance->setMinClearance(2e-3);
  EXPECT_FALSE(w.clearance->checkMotion(t1.get(), t2.get()));
  // Rotation levers: none for a point or the planar disc, the half diagonal of a box.
  EXPECT_EQ(w.clearance->rotationLever(), 0);
  World box(cases()[4].scene, "bullet");
  EXPECT_NEAR(box.clearance->rotationLever(), 0.5 * Eigen::Vector3d(0.25, 0.1, 0.06).norm(), 1e-12);
  World disc(cases()[2].scene, "bullet");
  EXPECT_EQ(disc.clearance->rotationLever(), 0);
}

TEST(ClearanceMotionValidator, NoAcceptedRandomMotionPenetratesAtOneMillimetre) {
  long total = 0, accepted = 0, penetrating = 0, nearMisses = 0, discretePenetrating = 0;
  for (const auto& c : cases()) {
    for (const std::string& backend : CollisionWorld::backends()) {
      World w(c.scene, backend);
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> u(-0.4, 0.4);
      for (int i = 0; i < 600; ++i) {
        const auto a = w.randomValid(rng);
        ob::ScopedState<> b = w.randomValid(rng);
        if (i % 2) {  // short motions, many of them around corners
          std::vector<double> v = a.reals();
          std::vector<double> r = randomValues(c.scene, rng);
          for (int k = 0; k < c.scene.dimension; ++k)
            v[k] = std::clamp(v[k] + u(rng), c.scene.boundsMin[k], c.scene.boundsMax[k]);
          if (c.scene.robot.kind == RobotKind::Disc) v[2] = r[2];
          if (c.scene.robot.kind == RobotKind::RigidBody)
            std::copy(r.begin() + 3, r.end(), v.begin() + 3);
          b = w.state(v);
          if (!w.si->isValid(b.get())) continue;
        }
        ++total;
        const bool ours = w.clearance->checkMotion(a.get(), b.get());
        const bool theirs = w.discrete->checkMotion(a.get(), b.get());
        if (!ours && !theirs) continue;
        const double d = minDistanceAlong(c.scene, w.space, a.get(), b.get());
        if (ours) {
          ++accepted;
          nearMisses += d < 5e-3;
          if (d <= 0) {
            ++penetrating;
            ADD_FAILURE() << c.name << " " << backend << ": accepted motion penetrates by " << -d;
          }
        }
        discretePenetrating += theirs && d <= 0;
      }
    }
  }
  std::printf(
      "%ld motions, %ld accepted (%ld pass within 5 mm), %ld penetrate; the discrete "
      "validator accepts %ld penetrating motions\n",
      total, accepted, nearMisses, penetrating, discretePenetrating);
  EXPECT_GE(total, 5000);
  EXPECT_GE(accepted, 2000);
  EXPECT_GE(nearMisses, 20);
  EXPECT_EQ(penetrating, 0);
  EXPECT_GT(discretePenetrating, 0);  // the check finds corner cuts where they exist
}

TEST(ClearanceMotionValidator, PlannedPathsNeverPenetrateAtOneMillimetre) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  struct Run {
    int caseIndex;
    std::string backend, planner;
    int queries;
  };
  const std::vector<Run> runs = {{0, "bullet", "rrtconnect", 150}, {1, "fcl", "rrtconnect", 150},
                                 {2, "bullet", "rrtconnect", 200}, {3, "bullet", "rrtconnect", 150},
                                 {4, "bullet", "rrtconnect", 150}, {4, "fcl", "rrtconnect", 50},
                                 {2, "bullet", "prm", 100},        {3, "fcl", "prm", 50}};
  const auto all = cases();
  int queries = 0, solved = 0, penetrating = 0, near = 0;
  for (const Run& run : runs) {
    const Case& c = all[run.caseIndex];
    SetupOptions options;
    options.view = PlanningView::Ignore;
    options.collision = run.backend;
    SceneSetup setup(c.scene, options);
    const og::SimpleSetupPtr& ss = setup.simpleSetup();
    ASSERT_TRUE(std::dynamic_pointer_cast<ClearanceMotionValidator>(
        ss->getSpaceInformation()->getMotionValidator()));
    setup.setPlanner(run.planner);
    // Stop at the first solution (PRM otherwise grows until the time limit).
    ss->getOptimizationObjective()->setCostThreshold(ob::Cost(1e9));
    std::mt19937 rng(23 + run.caseIndex);
    World sampler(c.scene, run.backend);
    for (int i = 0; i < run.queries; ++i) {
      const auto a = sampler.randomValid(rng), b = sampler.randomValid(rng);
      ss->getPlanner()->clearQuery();
      ss->getProblemDefinition()->clearSolutionPaths();
      ss->setStartAndGoalStates(a, b, c.scene.goalTolerance);
      ++queries;
      if (ss->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) continue;
      ++solved;
      og::PathGeometric path = ss->getSolutionPath();
      if (i % 3 == 0) {  // OMPL's simplifier and smoothing also go through checkMotion
        ss->simplifySolution(0.05);
        path = ss->getSolutionPath();
      }
      const double d = minDistanceAlong(c.scene, setup.space(), path);
      near += d < 5e-3;
      if (d <= 0) {
        ++penetrating;
        ADD_FAILURE() << c.name << " " << run.backend << " " << run.planner
                      << ": path penetrates by " << -d;
      }
    }
  }
  std::printf("%d planning queries, %d solved (%d pass within 5 mm), %d penetrate\n", queries,
              solved, near, penetrating);
  EXPECT_GE(queries, 1000);
  EXPECT_GE(solved, 950);
  EXPECT_EQ(penetrating, 0);
}

TEST(ClearanceMotionValidator, ConcurrentChecksMatchSerialAnswers) {
  for (const std::string& backend : CollisionWorld::backends()) {
    World w(cases()[2].scene, backend);
    std::mt19937 rng(29);
    std::vector<ob::ScopedState<>> from, to;
    for (int i = 0; i < 300; ++i) {
      from.push_back(w.randomValid(rng));
      to.push_back(w.randomValid(rng));
    }
    std::vector<int> serial(from.size()), parallel(from.size());
    std::vector<double> serialLast(from.size()), parallelLast(from.size());
    const auto check = [&](std::size_t i, std::vector<int>& ok, std::vector<double>& last) {
      std::pair<ob::State*, double> lv(nullptr, 1.0);
      ok[i] = w.clearance->checkMotion(from[i].get(), to[i].get(), lv);
      last[i] = lv.second;
    };
    for (std::size_t i = 0; i < from.size(); ++i) check(i, serial, serialLast);
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
      threads.emplace_back([&, t] {
        for (std::size_t i = t; i < from.size(); i += 3) check(i, parallel, parallelLast);
      });
    for (auto& th : threads) th.join();
    EXPECT_EQ(serial, parallel) << backend;
    EXPECT_EQ(serialLast, parallelLast) << backend;
    EXPECT_EQ(w.clearance->getCheckedMotionCount(), 2 * from.size()) << backend;
  }
}
