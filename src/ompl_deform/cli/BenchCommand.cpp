// `ompl-deform bench`: OMPL.app-style benchmark configs run through ompl::tools::Benchmark,
// writing OMPL .log files (ompl_benchmark_statistics.py -> SQLite -> Planner Arena) with the
// deformation, travel and simulated costs of every solution as extra run properties.
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ompl_deform/cli/ArmPlanReport.h"
#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/PlanReport.h"
#include "ompl_deform/planning/BenchmarkConfig.h"
#include "ompl_deform/planning/PlannerFactory.h"
#include "ompl_deform/planning/SceneSetup.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/NumberParser.h"
#include "ompl_deform/util/OutputFile.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace ompl_deform::cli {
namespace {

struct BenchArgs {
  std::string config, output;
  int runs = 0;
  double time = 0, simplify = 0;
  std::uint32_t seed = 1;
  bool noSimulate = false, verbose = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double property(const ot::Benchmark::RunProperties& run, const std::string& key) {
  const auto it = run.find(key);
  if (it == run.end() || it->second.empty()) return std::nan("");
  double v = 0;
  const auto status = util::NumberParser::parseDouble(it->second, v, true);
  return status == util::NumberParser::Status::Ok ? v : std::nan("");
}

void printSummary(const ot::Benchmark::CompleteExperiment& e, bool simulated) {
  std::cout << std::left << std::setw(26) << "planner" << std::right << std::setw(8) << "solved"
            << std::setw(10) << "time s" << std::setw(11) << "length m" << std::setw(14)
            << "C_def pred J" << (simulated ? "   C_def sim J" : "") << std::setw(12) << "objective"
            << "\n";
  for (const auto& p : e.planners) {
    std::vector<double> time, length, pred, sim, obj;
    int solved = 0;
    for (const auto& r : p.runs) {
      if (property(r, "solved BOOLEAN") != 1 || property(r, "approximate solution BOOLEAN") == 1)
        continue;
      ++solved;
      time.push_back(property(r, "time REAL"));
      length.push_back(property(r, "travel cost REAL"));
      pred.push_back(property(r, "deformation cost REAL"));
      sim.push_back(property(r, "simulated deformation REAL"));
      obj.push_back(property(r, "objective REAL"));
    }
    std::ostringstream sv;
    sv << solved << "/" << p.runs.size();
    std::cout << std::left << std::setw(26) << p.name << std::right << std::setw(8) << sv.str()
              << std::fixed << std::setprecision(3) << std::setw(10) << median(time)
              << std::setw(11) << median(length) << std::setprecision(2) << std::setw(14)
              << median(pred);
    if (simulated) std::cout << std::setw(14) << median(sim);
    std::cout << std::setprecision(3) << std::setw(12) << median(obj) << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  std::cout << "(medians over solved runs)\n";
}

void runBench(const BenchArgs& a) {
  if (!a.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(a.seed);
  planning::BenchmarkConfig c = planning::BenchmarkConfig::read(a.config);
  if (a.runs > 0) c.runCount = static_cast<unsigned>(a.runs);
  if (a.time > 0) c.timeLimit = a.time;
  if (!a.output.empty()) c.output = a.output;
  if (a.noSimulate) c.simulate = false;
  const planning::Scene scene = planning::Scene::read(c.scene);
  std::vector<util::OutputFile::Named> logs;
  for (const std::string& viewName : c.views)
    logs.emplace_back("log of view " + viewName, c.output + "." + viewName + ".log");
  util::OutputFile::checkAll(logs, sceneInputs(scene, {{"config", a.config}, {"scene", c.scene}}));
  for (const std::string& viewName : c.views) {
    planning::SetupOptions o;
    o.view = planning::viewFromName(viewName);
    o.alpha = c.alpha;
    o.riskFactor = c.riskFactor;
    o.collision = c.collision;
    const std::unique_ptr<planning::SceneSetup> setupPtr = makeSceneSetup(scene, o);
    planning::SceneSetup& setup = *setupPtr;
    og::SimpleSetup& ss = *setup.simpleSetup();
    const bool canEvaluate = setup.predictors().size() == scene.deformables.size();
    std::string note;  // why an arm's paths are not simulated
    ot::Benchmark b(ss, c.name + "." + viewName);
    b.addExperimentParameter("view", "VARCHAR(16)", viewName);
    b.addExperimentParameter("alpha", "REAL", std::to_string(c.alpha));
    b.addExperimentParameter("collision", "VARCHAR(16)", c.collision);
    for (const auto& p : c.planners) {
      ob::PlannerPtr planner = planning::PlannerFactory::make(p.name, ss.getSpaceInformation());
      planning::PlannerFactory::setParams(*planner, p.params);
      b.addPlanner(planner);
    }
    // Every figure describes the path the planner returned: Benchmark's own simplification is
    // off (og::PathSimplifier ignores the objective); --simplify records the cost-aware
    // simplifier's result separately, as "simplified ..." properties.
    auto record = [&](ot::Benchmark::RunProperties& run, const std::string& prefix,
                      const og::PathGeometric& path) {
      const planning::PathCost cost = pathCost(setup, path, c.simulate && canEvaluate, &note);
      run[prefix + "travel cost REAL"] = std::to_string(cost.travelLength);
      run[prefix + "deformation cost REAL"] = std::to_string(cost.predicted.mean);
      run[prefix + "deformation cost stddev REAL"] =
          std::to_string(std::sqrt(cost.predicted.variance));
      run[prefix + "objective REAL"] = std::to_string(cost.predictedObjective(c.alpha));
      if (cost.simulated)
        run[prefix + "simulated deformation REAL"] = std::to_string(cost.simulatedCost);
    };
    b.setPostRunEvent([&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
      const auto pdef = planner->getProblemDefinition();
      if (!pdef->hasExactSolution()) return;
      const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      record(run, "", path);
      if (a.simplify > 0) {
        og::PathGeometric simplified(path);
        setup.simplifier()->simplify(simplified, a.simplify);
        record(run, "simplified ", simplified);
      }
    });
    ot::Benchmark::Request req(c.timeLimit, c.memLimit, c.runCount);
    req.displayProgress = true;
    req.simplify = false;
    // BIT*'s progress properties read planner state without synchronisation while Benchmark's
    // progress thread polls them (ompl/ompl#673): a polling interval longer than the run means
    // no poll happens.
    const bool racy = std::any_of(c.planners.begin(), c.planners.end(), [](const auto& p) {
      return p.name == "bitstar" || p.name == "abitstar";
    });
    if (racy) {
      req.timeBetweenUpdates = 2 * c.timeLimit + 60;
      std::cerr << "bench: progress properties are not collected for this config (BIT*'s "
                   "progress properties race with Benchmark's progress thread)\n";
    }
    std::cerr << "bench: " << c.name << ", view " << viewName << ": " << c.planners.size()
              << " planner(s) x " << c.runCount << " run(s), " << c.timeLimit << " s each\n";
    b.benchmark(req);
    const std::string log = c.output + "." + viewName + ".log";
    // OMPL's saveResultsToFile falls back to another file name when the path fails; write the
    // log atomically to exactly this path instead.
    std::ostringstream text;
    if (!b.saveResultsToStream(text)) throw std::runtime_error(log + ": cannot format the results");
    util::AtomicFileWriter::write(log, [&](std::ostream& out) { out << text.str(); });
    std::cout << "view " << viewName << ": wrote " << log << "\n";
    if (!note.empty()) std::cout << "view " << viewName << ": not simulated: " << note << "\n";
    printSummary(b.getRecordedExperimentData(), c.simulate && canEvaluate && note.empty());
  }
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* c = app.add_subcommand(
      "bench",
      "Run an OMPL.app-style benchmark config (see benchmarks/configs) with "
      "ompl::tools::Benchmark: one OMPL .log per view (turn them into a database for Planner "
      "Arena with ompl_benchmark_statistics.py), with each solution's travel cost, predicted "
      "deformation cost and simulated deformation as extra run properties.");
  c->add_option("config", a->config, "benchmark config (.cfg)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--output", a->output,
                "log file prefix (default: [benchmark] output of the config)");
  c->add_option("--runs", a->runs, "runs per planner (default: run_count of the config)")
      ->check(CLI::PositiveNumber);
  c->add_option("--time", a->time, "time limit per run in s (default: time_limit of the config)")
      ->check(CLI::PositiveNumber);
  c->add_option("--seed", a->seed, "OMPL random seed")->capture_default_str();
  c->add_option("--simplify", a->simplify,
                "also record each solution simplified for up to this many s by the cost-aware "
                "DeformationPathSimplifier, as 'simplified ...' properties (0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_flag("--no-simulate", a->noSimulate, "do not simulate solution paths (default: simulate)");
  c->add_flag("-v,--verbose", a->verbose, "OMPL's informational output (default: off)");
  c->callback([a] { runBench(*a); });
}

}  // namespace ompl_deform::cli
