// Planning benchmarks of thesis 6.1 on the curtain corridor (demos/scenes/curtain_corridor_2d):
//   1. edge-cost precomputation of about 6,400 roadmap edges (GP, 1 and 2 threads) against
//      costing the same edges by contact simulation (thesis: 420 s for 6,358 edges);
//   2. query time of DeformationPRMstar against stock PRMstar (path length) on the same
//      roadmap (target: at most 1.5x);
//   3. GP plan against the online-simulation plan on one roadmap (thesis: deformation 14 %
//      under the simulated, length 9.5 % off; target: within 5 %).
//
//   bench_planning [--quick] [--edges N] [--queries N] [--milestones-online N] [--seed S]
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "../common/Timing.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_deform::planning;
using ompl_deform::bench::Clock;
using ompl_deform::bench::median;

namespace {

struct Args {
  std::string scene =
      std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/curtain_corridor_2d.yaml";
  std::size_t edges = 6400;
  unsigned queries = 20, reps = 5, sampleEdges = 30, onlineMilestones = 60, onlineNeighbors = 0;
  std::vector<int> figures{1, 2, 3, 4};
  unsigned clearMilestones = 20000;
  double alpha = 0.5;
  std::uint32_t seed = 1;
  bool quick = false;
};

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double rel(double a, double b) { return b != 0 ? 100.0 * (a - b) / std::fabs(b) : NAN; }

// og::PRMstar on an exported roadmap. PRM(const PlannerData&) of OMPL 1.5 calls make_set only
// for vertices without listed edges and unites the others from unset parents, so rebuild the
// connected components from the copied edges (the graph itself is PRM's).
class PRMstarFromData : public og::PRMstar {
 public:
  explicit PRMstarFromData(const ob::PlannerData& data) : og::PRMstar(data) {
    for (auto v : boost::make_iterator_range(boost::vertices(g_))) disjointSets_.make_set(v);
    for (auto e : boost::make_iterator_range(boost::edges(g_)))
      uniteComponents(boost::source(e, g_), boost::target(e, g_));
  }
};

DeformationPRMstar& prmOf(const ob::PlannerPtr& p) {
  return *std::dynamic_pointer_cast<DeformationPRMstar>(p);
}

// Re-plan on the shared roadmap: drop the query and the old solutions (as PlanCommand).
ob::PlannerStatus query(ob::Planner& planner, const ob::ProblemDefinitionPtr& pdef,
                        double timeLimit, double& seconds) {
  planner.clearQuery();
  pdef->clearSolutionPaths();
  // Ours answers on the multi-query fast path (the first solution of a built roadmap is its
  // optimum); the peer's objective has a threshold of infinity, so it stops there too.
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(timeLimit);
  if (dynamic_cast<DeformationPRMstar*>(&planner))
    ptc = ob::plannerOrTerminationCondition(ptc, ob::exactSolnPlannerTerminationCondition(pdef));
  const auto t0 = Clock::now();
  const ob::PlannerStatus s = planner.solve(ptc);
  seconds = since(t0);
  return s;
}

// Sum of SimulatedDeformationCost::segmentCost over the path's segments (the clipped quantity
// the online planner optimises), unweighted, in J; \p detail gets the affected segments.
double simulatedSegmentSum(const SceneSetup& setup, const og::PathGeometric& path,
                           std::string& detail) {
  const StateGeometry& g = *setup.space().geometry();
  const auto& sims = setup.simulators();
  double sum = 0;
  char buf[160];
  for (std::size_t k = 0; k < sims.size(); ++k)
    for (std::size_t i = 1; i < path.getStateCount(); ++i) {
      const Eigen::Vector3d a = g.position(path.getState(i - 1)), b = g.position(path.getState(i));
      if (!sims[k]->mayAffect(a, b)) continue;
      const double sim = sims[k]->segmentCost(a, b).mean;
      const double gp = setup.predictors()[k]->segmentCost(a, b).mean;
      sum += sim;
      std::snprintf(buf, sizeof buf, " [%s seg %zu: GP %.1f sim %.1f]", sims[k]->name().c_str(), i,
                    gp, sim);
      detail += buf;
    }
  return sum;
}

// ---------------------------------------------------------------------------------------------
// Figure 1: edge-cost precomputation.
void figureEdgeCosts(const Args& a, SceneSetup& setup, DeformationPRMstar& prm) {
  const StateGeometry& g = *setup.space().geometry();
  const auto& predictors = setup.predictors();
  std::printf("\n== 1. Edge-cost precomputation (GP) vs contact simulation of the same edges ==\n");

  std::vector<double> t1, t2;
  for (unsigned threads : {1u, 2u}) {
    prm.setThreads(threads);
    for (unsigned r = 0; r < a.reps; ++r) {
      prm.recostAllEdges();
      (threads == 1 ? t1 : t2).push_back(prm.edgeCostSeconds());
    }
  }

  // Edges whose segment touches a bounding circle, per (edge, object) pair.
  struct Pair {
    std::size_t edge, object;
  };
  std::vector<Pair> pairs;
  std::size_t touched = 0;
  const auto costs = prm.edgeCosts();
  for (std::size_t e = 0; e < costs.size(); ++e) {
    const Eigen::Vector3d pa = g.position(prm.milestoneState(costs[e].u));
    const Eigen::Vector3d pb = g.position(prm.milestoneState(costs[e].v));
    bool any = false;
    for (std::size_t o = 0; o < predictors.size(); ++o)
      if (predictors[o]->mayAffect(pa, pb)) {
        pairs.push_back({e, o});
        any = true;
      }
    touched += any;
  }

  // Peer: simulate a random sample of the affected (edge, object) pairs, same direction.
  const auto& sims = setup.simulators();
  ompl::RNG rng;
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[rng.uniformInt(0, static_cast<int>(i) - 1)]);
  const std::size_t n = std::min<std::size_t>(a.sampleEdges, order.size());
  std::vector<double> simT;
  for (std::size_t i = 0; i < n; ++i) {
    const Pair& p = pairs[order[i]];
    const Eigen::Vector3d pa = g.position(prm.milestoneState(costs[p.edge].u));
    const Eigen::Vector3d pb = g.position(prm.milestoneState(costs[p.edge].v));
    const auto t0 = Clock::now();
    sims[p.object]->segmentCost(pa, pb);
    simT.push_back(since(t0));
  }
  const double perPair =
      std::accumulate(simT.begin(), simT.end(), 0.0) / std::max<std::size_t>(1, n);
  const double simAll = perPair * static_cast<double>(pairs.size());
  const double m1 = median(t1), m2 = median(t2);

  std::printf(
      "roadmap: %zu milestones, %zu edges; %zu edges touch a bounding circle "
      "(%zu edge-object pairs)\n",
      prm.milestoneCount(), prm.edgeCount(), touched, pairs.size());
  std::printf("%-44s %12s %12s\n", "method", "median s", "per edge ms");
  std::printf("%-44s %12.4f %12.4f\n", "ours: GP costs, threads = 1", m1,
              1e3 * m1 / prm.edgeCount());
  std::printf("%-44s %12.4f %12.4f\n", "ours: GP costs, threads = 2", m2,
              1e3 * m2 / prm.edgeCount());
  std::printf("%-44s %12.1f %12.4f\n", "peer: simulation, 1 thread (extrapolated)", simAll,
              1e3 * simAll / prm.edgeCount());
  std::printf("%-44s %12.1f %12.4f\n", "peer: simulation, 2 threads (ideal: half)", simAll / 2,
              0.5e3 * simAll / prm.edgeCount());
  std::printf("peer sample: %zu pairs, mean %.1f ms, median %.1f ms per simulated pair\n", n,
              1e3 * perPair, 1e3 * median(simT));
  std::printf(
      "ratio peer / ours at equal threads: %.0fx (1), %.0fx (2); our speed-up on 2 threads "
      "%.2fx; thesis 420 s for 6,358 edges; target < 1 s: %s\n",
      simAll / m1, simAll / 2 / m2, m1 / m2, m2 < 1.0 ? "met" : "NOT met");
}

// ---------------------------------------------------------------------------------------------
// Figure 2: query time against PRMstar on the same roadmap.
void figureQueries(const Args& a, SceneSetup& setup, DeformationPRMstar& prm) {
  std::printf(
      "\n== 2. Query time: DeformationPRMstar (alpha %.2f, GP) vs PRMstar (path length), "
      "same roadmap ==\n",
      a.alpha);
  const ob::SpaceInformationPtr& si = setup.simpleSetup()->getSpaceInformation();
  const ob::ProblemDefinitionPtr& ourPdef = setup.simpleSetup()->getProblemDefinition();
  const double tol = setup.scene().goalTolerance;
  prm.clearQuery();
  ourPdef->clearSolutionPaths();

  // Export the roadmap, keep one direction per edge (PRM adds every listed edge, so both
  // directions would double its graph) and weight it by path length.
  auto length = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  length->setCostThreshold(length->infiniteCost());  // return on the first solution
  ob::PlannerData data(si);
  prm.getPlannerData(data);
  for (unsigned v = 0; v < data.numVertices(); ++v) {
    std::vector<unsigned> out;
    data.getEdges(v, out);
    for (unsigned w : out)
      if (w < v) data.removeEdge(v, w);
  }
  data.computeEdgeWeights(*length);
  auto stock = std::make_shared<PRMstarFromData>(data);
  auto stockPdef = std::make_shared<ob::ProblemDefinition>(si);
  stockPdef->setOptimizationObjective(length);
  stock->setProblemDefinition(stockPdef);
  stock->setup();
  const std::size_t stockM0 = stock->milestoneCount(), stockE0 = stock->edgeCount();
  std::printf(
      "roadmap: ours %zu milestones / %zu edges; PRMstar from PlannerData %zu / %zu "
      "(%s)\n",
      prm.milestoneCount(), prm.edgeCount(), stockM0, stockE0,
      stockM0 == prm.milestoneCount() && stockE0 == prm.edgeCount() ? "same roadmap" : "MISMATCH");

  prm.setThreads(1);
  ob::StateSamplerPtr sampler = si->allocStateSampler();
  ob::ScopedState<> s(si), gl(si);
  auto randomValid = [&](ob::ScopedState<>& st) {
    do sampler->sampleUniform(st.get());
    while (!si->isValid(st.get()));
  };
  std::vector<double> ours, theirs, ratios, ourLen, theirLen;
  unsigned failed = 0;
  for (unsigned q = 0; q < a.queries; ++q) {
    randomValid(s);
    randomValid(gl);
    ourPdef->setStartAndGoalStates(s, gl, tol);
    stockPdef->setStartAndGoalStates(s, gl, tol);
    double tOurs = 0, tStock = 0;
    const auto r1 = query(prm, ourPdef, 10.0, tOurs);
    const auto r2 = query(*stock, stockPdef, 10.0, tStock);
    if (r1 != ob::PlannerStatus::EXACT_SOLUTION || r2 != ob::PlannerStatus::EXACT_SOLUTION) {
      ++failed;
      continue;
    }
    ours.push_back(tOurs);
    theirs.push_back(tStock);
    ratios.push_back(tOurs / tStock);
    ourLen.push_back(ourPdef->getSolutionPath()->length());
    theirLen.push_back(stockPdef->getSolutionPath()->length());
  }
  const double mo = median(ours), mt = median(theirs);
  std::printf("%u random valid queries (%u not solved by both within 10 s)\n", a.queries, failed);
  std::printf("%-36s %12s %12s %14s\n", "planner", "median ms", "max ms", "median length");
  std::printf("%-36s %12.3f %12.3f %14.3f\n", "ours: DeformationPRMstar (1 thread)", 1e3 * mo,
              ours.empty() ? NAN : 1e3 * *std::max_element(ours.begin(), ours.end()),
              median(ourLen));
  std::printf("%-36s %12.3f %12.3f %14.3f\n", "peer: og::PRMstar", 1e3 * mt,
              theirs.empty() ? NAN : 1e3 * *std::max_element(theirs.begin(), theirs.end()),
              median(theirLen));
  std::printf(
      "ratio of medians ours / PRMstar: %.2f; median of per-query ratios: %.2f; "
      "target <= 1.5x: %s\n",
      mo / mt, median(ratios), median(ratios) <= 1.5 && mo / mt <= 1.5 ? "met" : "NOT met");
  std::printf(
      "PRMstar roadmap after the queries: %zu milestones / %zu edges (it keeps query "
      "milestones and grows while it searches); ours: %zu / %zu\n",
      stock->milestoneCount(), stock->edgeCount(), prm.milestoneCount(), prm.edgeCount());
  prm.clearQuery();
}

// ---------------------------------------------------------------------------------------------
// Figure 3: GP plan vs online-simulation plan on one roadmap.
struct PlanRow {
  std::string label;
  double alpha = 0, seconds = 0, edgeSeconds = 0;
  std::string detail;
  double predicted = 0, segmentSum = 0, wholePath = 0, travel = 0, length = 0, objective = 0;
  std::size_t states = 0;
  bool ok = false;
};

void figureGpVsOnline(const Args& a, const Scene& scene) {
  std::printf(
      "\n== 3. GP plan vs online-simulation plan (same roadmap, %u milestones, k = %u; 0: PRM* "
      "rule) ==\n",
      a.onlineMilestones, a.onlineNeighbors);
  SetupOptions go;
  go.view = PlanningView::Aware;
  go.alpha = 0.8;
  SceneSetup gp(scene, go);
  ob::PlannerPtr planner = gp.setPlanner("deformation_prmstar");
  DeformationPRMstar& prm = prmOf(planner);
  prm.setThreads(2);
  prm.setMaxNearestNeighbors(a.onlineNeighbors);
  gp.simpleSetup()->setup();
  const auto tb = Clock::now();
  prm.growRoadmap(a.onlineMilestones);
  const double build = since(tb), gpEdgeSeconds = prm.edgeCostSeconds();
  SetupOptions oo = go;
  oo.view = PlanningView::Online;
  SceneSetup online(scene, oo);
  const ob::ProblemDefinitionPtr& pdef = gp.simpleSetup()->getProblemDefinition();
  const PathEvaluator eval = gp.evaluator(true);
  const double w = scene.deformables.empty() ? 1.0 : scene.deformables[0].costWeight;

  std::vector<PlanRow> rows;
  auto plan = [&](const std::string& label, double alpha, double edgeSeconds0) {
    PlanRow r;
    r.label = label;
    r.alpha = alpha;
    prm.setAlpha(alpha);
    const ob::PlannerStatus st = query(prm, pdef, 7200.0, r.seconds);
    r.edgeSeconds = edgeSeconds0;
    r.ok = st == ob::PlannerStatus::EXACT_SOLUTION;
    if (r.ok) {
      const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
      const PathCost c = eval.evaluate(*path);
      r.predicted = c.predicted.mean;
      r.wholePath = c.simulatedWholePath;
      r.segmentSum = simulatedSegmentSum(gp, *path, r.detail);
      r.travel = c.travelLength;
      r.length = c.workspaceLength;
      r.states = path->getStateCount();
      r.objective = alpha * w * r.segmentSum + (1 - alpha) * r.travel;
    }
    rows.push_back(r);
  };
  for (double alpha : {0.8, 0.2}) plan("gp", alpha, gpEdgeSeconds);
  // Online: the same planner and roadmap with the online setup's objective (simulated edge
  // costs); the first query re-costs every edge by simulation.
  prm.clearQuery();
  prm.setAlpha(0.8);
  pdef->setOptimizationObjective(online.deformationObjective());
  const auto tr = Clock::now();
  prm.recostAllEdges();
  const double onlineEdgeSeconds = since(tr);
  std::size_t chords = 0;
  for (const auto& sim : online.simulators()) chords += sim->simulations();
  for (double alpha : {0.8, 0.2}) plan("online", alpha, onlineEdgeSeconds);
  std::printf(
      "roadmap: %zu milestones, %zu edges, built in %.2f s (GP edge costs %.3f s, "
      "2 threads); online edge costs by simulation %.1f s (2 threads, %zu chords simulated)\n",
      prm.milestoneCount(), prm.edgeCount(), build, gpEdgeSeconds, onlineEdgeSeconds, chords);

  std::printf(
      "deformation in J (unweighted); seg-sim = sum of SimulatedDeformationCost::"
      "segmentCost over the plan's segments, path-sim = PathEvaluator whole-path "
      "simulation; true obj = alpha * w * seg-sim + (1 - alpha) * travel, w = %g;\n"
      "edges s = costing all roadmap edges under the plan's objective (once per "
      "objective; for the online planner part of its planning time)\n",
      w);
  std::printf("%-7s %5s %9s %9s %9s %9s %8s %8s %9s %8s %6s\n", "plan", "alpha", "GP pred",
              "seg-sim", "path-sim", "ws length", "travel", "true obj", "query s", "edges s",
              "states");
  for (const auto& r : rows) {
    if (!r.ok) {
      std::printf("%-7s %5.2f  no solution\n", r.label.c_str(), r.alpha);
      continue;
    }
    std::printf("%-7s %5.2f %9.1f %9.1f %9.1f %9.3f %8.3f %8.3f %9.3f %8.2f %6zu\n",
                r.label.c_str(), r.alpha, r.predicted, r.segmentSum, r.wholePath, r.length,
                r.travel, r.objective, r.seconds, r.edgeSeconds, r.states);
  }
  for (const auto& r : rows)
    if (r.ok)
      std::printf("%s @%.1f affected segments:%s\n", r.label.c_str(), r.alpha, r.detail.c_str());
  std::printf("%-5s %14s %14s %14s %14s %14s\n", "alpha", "GP pred/seg %", "GP pred/path %",
              "def GP-onl %", "length GP-onl %", "true obj %");
  for (std::size_t i = 0; i < 2; ++i) {
    const PlanRow &g = rows[i], &o = rows[i + 2];
    if (!g.ok || !o.ok) continue;
    std::printf("%-5.2f %14.1f %14.1f %14.1f %14.1f %14.1f\n", g.alpha,
                rel(g.predicted, g.segmentSum), rel(g.predicted, g.wholePath),
                rel(g.segmentSum, o.segmentSum), rel(g.length, o.length),
                rel(g.objective, o.objective));
  }
  std::printf(
      "(GP pred/seg: GP plan's predicted vs its simulated deformation, thesis -14 %%; "
      "def/length GP-onl: GP plan vs online plan, thesis length 9.5 %%; true obj: GP "
      "plan's simulated objective vs the online plan's, >= 0; target within 5 %%)\n");
}

// ---------------------------------------------------------------------------------------------
// Figure 4: clear() of a large roadmap, ours against og::PRMstar's of the same size (empty unit
// square, path length: only the graph's bookkeeping is measured).
void figureClear(const Args& a) {
  std::printf("\n== 4. clear() of a %u-milestone roadmap: DeformationPRMstar vs PRMstar ==\n",
              a.clearMilestones);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  std::vector<double> ours, theirs;
  for (unsigned r = 0; r < a.reps; ++r) {
    DeformationPRMstar prm(si);
    prm.setProblemDefinition(pdef);
    prm.setup();
    prm.growRoadmap(a.clearMilestones);
    const std::size_t edges = prm.edgeCount();
    auto t0 = Clock::now();
    prm.clear();
    ours.push_back(since(t0));
    og::PRMstar stock(si);
    stock.setProblemDefinition(pdef);
    stock.setup();
    while (stock.milestoneCount() < a.clearMilestones) stock.growRoadmap(0.05);
    const std::size_t stockMilestones = stock.milestoneCount(), stockEdges = stock.edgeCount();
    t0 = Clock::now();
    stock.clear();
    theirs.push_back(since(t0));
    if (r == 0)
      std::printf("roadmaps: ours %u milestones / %zu edges, PRMstar %zu / %zu\n",
                  a.clearMilestones, edges, stockMilestones, stockEdges);
  }
  std::printf("%-28s %12s\n", "planner", "median ms");
  std::printf("%-28s %12.3f\n", "ours: DeformationPRMstar", 1e3 * median(ours));
  std::printf("%-28s %12.3f\n", "peer: og::PRMstar", 1e3 * median(theirs));
  std::printf("ratio ours / PRMstar: %.3f (%u reps)\n", median(ours) / median(theirs), a.reps);
}

void figuresOneTwo(const Args& a, const Scene& scene, bool one, bool two) {
  SetupOptions o;
  o.view = PlanningView::Aware;
  o.alpha = a.alpha;
  SceneSetup setup(scene, o);
  ob::PlannerPtr planner = setup.setPlanner("deformation_prmstar");
  DeformationPRMstar& prm = prmOf(planner);
  prm.setThreads(1);
  setup.simpleSetup()->setup();
  // Grow one milestone at a time to find the milestone count that gives the edge target.
  const auto tb = Clock::now();
  while (prm.edgeCount() < a.edges) prm.growRoadmap(1);
  std::printf("roadmap for figures 1-2: %zu milestones give %zu edges (>= %zu), grown in %.1f s\n",
              prm.milestoneCount(), prm.edgeCount(), a.edges, since(tb));
  std::fflush(stdout);
  if (one) figureEdgeCosts(a, setup, prm);
  std::fflush(stdout);
  if (two) figureQueries(a, setup, prm);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{
      "Planning benchmarks of thesis 6.1 on the curtain corridor: edge costing, query "
      "time against PRMstar, GP plan against the online-simulation plan."};
  app.add_option("--scene", a.scene, "2D scene with GP models")->capture_default_str();
  app.add_option("--edges", a.edges, "grow the roadmap to at least this many edges")
      ->capture_default_str();
  app.add_option("--queries", a.queries, "random queries of figure 2")->capture_default_str();
  app.add_option("--reps", a.reps, "repetitions of the edge costing")->capture_default_str();
  app.add_option("--sample-edges", a.sampleEdges, "affected edges simulated by the peer")
      ->capture_default_str();
  app.add_option("--milestones-online", a.onlineMilestones, "roadmap size of figure 3")
      ->capture_default_str();
  app.add_option("--neighbors-online", a.onlineNeighbors,
                 "max_nearest_neighbors of the figure 3 roadmap (0: PRM* rule)")
      ->capture_default_str();
  app.add_option("--figures", a.figures, "figures to run")->capture_default_str();
  app.add_option("--clear-milestones", a.clearMilestones, "roadmap size of figure 4")
      ->capture_default_str();
  app.add_option("--alpha", a.alpha, "alpha of the figure 2 queries")->capture_default_str();
  app.add_option("--seed", a.seed, "OMPL random seed")->capture_default_str();
  app.add_flag("--quick", a.quick, "smaller runs: 5 queries, 3 reps, 30 milestones online");
  CLI11_PARSE(app, argc, argv);
  if (a.quick) {
    a.queries = std::min(a.queries, 5u);
    a.reps = std::min(a.reps, 3u);
    a.onlineMilestones = std::min(a.onlineMilestones, 30u);
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(a.seed);

  std::printf("command:");
  for (int i = 0; i < argc; ++i) std::printf(" %s", argv[i]);
  std::printf("\nscene: %s; seed %u\n", a.scene.c_str(), a.seed);
  const auto t0 = Clock::now();
  const Scene scene = Scene::read(a.scene);

  auto run = [&](int f) {
    return std::find(a.figures.begin(), a.figures.end(), f) != a.figures.end();
  };
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0) std::printf("load average at start: %.2f (2 cores)\n", load[0]);
  if (run(1) || run(2)) figuresOneTwo(a, scene, run(1), run(2));
  std::fflush(stdout);
  if (run(3)) figureGpVsOnline(a, scene);
  std::fflush(stdout);
  if (run(4)) figureClear(a);
  std::printf("\ntotal %.1f s\n", since(t0));
  return 0;
}
