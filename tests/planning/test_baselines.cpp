// The baselines of thesis 6.1 against the deformation-aware planner: the rigid view fails where
// deformables close the only passage (2D corridor with both collision backends, 3D foam niche),
// and alpha = 0 on the shared roadmap is the shortest roadmap path (Dijkstra in the test).
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "FirstSolution.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_deform::planning;

namespace {

std::string scenePath(const std::string& name) {
  return std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/" + name;
}

std::unique_ptr<SceneSetup> makeSetup(const std::string& scene, PlanningView view,
                                      const std::string& backend, double alpha = 0.5) {
  static const bool seeded = (ompl::RNG::setSeed(3), true);  // once per process
  (void)seeded;
  SetupOptions o;
  o.view = view;
  o.collision = backend;
  o.alpha = alpha;
  auto s = std::make_unique<SceneSetup>(Scene::read(scenePath(scene)), o);
  s->setPlanner("deformation_prmstar");
  s->simpleSetup()->setup();
  if (auto* prm = dynamic_cast<DeformationPRMstar*>(s->simpleSetup()->getPlanner().get()))
    prm->setThreads(2);
  return s;
}

bool exact(const ob::PlannerStatus& s) { return s == ob::PlannerStatus::EXACT_SOLUTION; }

double pathLength(const ob::SpaceInformation& si, const og::PathGeometric& p) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < p.getStateCount(); ++i)
    l += si.distance(p.getState(i), p.getState(i + 1));
  return l;
}

}  // namespace

class CorridorBackends : public ::testing::TestWithParam<std::string> {};

// The curtains close the corridor's only opening: rigid fails, aware goes through them.
TEST_P(CorridorBackends, RigidViewFailsAwareSucceeds) {
  auto rigid = makeSetup("curtain_corridor_2d.yaml", PlanningView::Rigid, GetParam());
  EXPECT_FALSE(exact(rigid->simpleSetup()->solve(1.0)));
  EXPECT_FALSE(rigid->simpleSetup()->haveExactSolutionPath());

  auto aware = makeSetup("curtain_corridor_2d.yaml", PlanningView::Aware, GetParam());
  ASSERT_TRUE(exact(aware->simpleSetup()->solve(
      planning_test::firstSolution(aware->simpleSetup()->getProblemDefinition(), 5.0))));
  // The path crosses the wall line y = 1.5 between the walls (x in 0.9 .. 3.1).
  const og::PathGeometric& path = aware->simpleSetup()->getSolutionPath();
  const auto& g = *aware->space().geometry();
  bool crossed = false;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const Eigen::Vector3d a = g.position(path.getState(i)), b = g.position(path.getState(i + 1));
    if ((a.y() - 1.5) * (b.y() - 1.5) <= 0 && a.y() != b.y()) {
      const double x = a.x() + (1.5 - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      EXPECT_GT(x, 0.9 + 0.15);
      EXPECT_LT(x, 3.1 - 0.15);
      crossed = true;
    }
  }
  EXPECT_TRUE(crossed);
}

INSTANTIATE_TEST_SUITE_P(Baselines, CorridorBackends, ::testing::Values("bullet", "fcl"));

// 3D: the foam closes the niche; rigid fails, aware reaches the goal through the foam's sphere.
TEST(Baselines, FoamNicheRigidFailsAwareGoesThroughFoam) {
  auto rigid = makeSetup("foam_niche_3d.yaml", PlanningView::Rigid, "bullet");
  EXPECT_FALSE(exact(rigid->simpleSetup()->solve(1.0)));

  auto aware = makeSetup("foam_niche_3d.yaml", PlanningView::Aware, "bullet");
  ASSERT_TRUE(exact(aware->simpleSetup()->solve(
      planning_test::firstSolution(aware->simpleSetup()->getProblemDefinition(), 10.0))));
  const auto& foam = *aware->predictors().at(0);
  const Eigen::Vector3d c = foam.pose().translation();
  og::PathGeometric path = aware->simpleSetup()->getSolutionPath();
  path.interpolate(1000);
  const auto& g = *aware->space().geometry();
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    closest = std::min(closest, (g.position(path.getState(i)) - c).norm());
  EXPECT_LT(closest, foam.radius()) << "path misses the foam's bounding sphere";
}

// alpha = 0 on the shared roadmap: the travel length of the solution is the shortest path over
// the exported roadmap with PathLengthOptimizationObjective weights (Dijkstra here).
TEST(Baselines, AlphaZeroIsTheIgnoringPlannersCost) {
  auto s = makeSetup("curtain_corridor_2d.yaml", PlanningView::Aware, "bullet", 0.8);
  auto* prm = dynamic_cast<DeformationPRMstar*>(s->simpleSetup()->getPlanner().get());
  ASSERT_NE(prm, nullptr);
  prm->growRoadmap(400);
  ASSERT_TRUE(exact(s->simpleSetup()->solve(
      planning_test::firstSolution(s->simpleSetup()->getProblemDefinition(), 2.0))));
  const double aware =
      pathLength(*s->simpleSetup()->getSpaceInformation(), s->simpleSetup()->getSolutionPath());

  prm->clearQuery();
  s->simpleSetup()->getProblemDefinition()->clearSolutionPaths();
  prm->setAlpha(0);
  ASSERT_TRUE(exact(s->simpleSetup()->solve(
      planning_test::firstSolution(s->simpleSetup()->getProblemDefinition(), 2.0))));
  const auto& si = s->simpleSetup()->getSpaceInformation();
  const double travel = pathLength(*si, s->simpleSetup()->getSolutionPath());

  ob::PlannerData data(si);
  prm->getPlannerData(data);
  ob::PathLengthOptimizationObjective length(si);
  const unsigned n = data.numVertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, unsigned>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (unsigned i = 0; i < n; ++i)
    if (data.isStartVertex(i)) queue.push({dist[i] = 0, i});
  ASSERT_FALSE(queue.empty());
  double best = std::numeric_limits<double>::infinity();
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (data.isGoalVertex(u)) best = std::min(best, d);
    std::vector<unsigned> out;
    data.getEdges(u, out);
    for (unsigned v : out) {
      const double w =
          length.motionCost(data.getVertex(u).getState(), data.getVertex(v).getState()).value();
      if (d + w < dist[v]) queue.push({dist[v] = d + w, v});
    }
  }
  EXPECT_NEAR(travel, best, 1e-9);
  EXPECT_NEAR(prm->lastSolutionCost(), best, 1e-9);
  EXPECT_LE(travel, aware + 1e-9);
}
