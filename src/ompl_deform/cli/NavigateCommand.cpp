// `ompl-deform navigate-plan`: plan on the grid map of navigation scenes (thesis 6.3, Figures
// 6.16 and 6.17) for several alphas, print each plan's costs and draw them over the map.
// `ompl-deform navigate`: the closed-loop navigation simulation (thesis 6.4.2, 6.5.2).
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/NavigationReport.h"
#include "ompl_deform/cli/PlanReport.h"
#include "ompl_deform/cli/ProgressBar.h"
#include "ompl_deform/cli/ScenePicture.h"
#include "ompl_deform/navigation/DeformableSensorModel.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/NavigationScenario.h"
#include "ompl_deform/navigation/NavigationSetup.h"
#include "ompl_deform/navigation/RunSummary.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

struct NavigatePlanArgs {
  std::vector<std::string> scenes;
  std::vector<double> alphas{0.0, 0.2, 0.8};
  unsigned connectivity = 4;
  double time = 10;
  std::string svg, csv;
};

const char* pathColour(std::size_t i) {
  static const char* c[] = {"#222", "#e67e22", "#8e44ad", "#27ae60", "#c0392b", "#2980b9"};
  return c[i % 6];
}

void runNavigatePlan(const NavigatePlanArgs& a) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::vector<navigation::NavigationSetupPtr> setups;
  std::vector<util::OutputFile::Named> inputs;
  for (const auto& file : a.scenes) {
    setups.push_back(navigation::NavigationSetup::read(file, a.alphas.front(), a.connectivity));
    inputs = sceneInputs(setups.back()->scene(), inputs);
    inputs.emplace_back("scene", file);
    inputs.emplace_back("map", setups.back()->scene().map);
    if (!util::OutputFile::sameFile(setups.back()->scene().map, setups.front()->scene().map))
      throw navigation::NavigationError(file + ": names another map than " + a.scenes.front() +
                                        " (one picture shows one map)");
  }
  util::OutputFile::checkAll({{"--svg", a.svg}, {"--csv", a.csv}}, inputs);
  ScenePicture picture(setups.front()->scene(), 100);
  picture.setMap(*setups.front()->map());
  std::vector<PlanRow> rows;
  std::cout << std::left << std::setw(34) << "scene / alpha" << std::right << std::setw(8)
            << "solved" << std::setw(11) << "length m" << std::setw(14) << "C_def pred J"
            << std::setw(11) << "objective" << std::setw(8) << "nodes" << std::setw(8) << "edges"
            << std::setw(11) << "costing s" << std::setw(10) << "query s"
            << "\n";
  for (std::size_t si = 0; si < setups.size(); ++si) {
    const auto& setup = *setups[si];
    const std::string name = std::filesystem::path(a.scenes[si]).stem().string();
    if (si > 0) {
      double radius = 0;
      for (const auto& c : setup.costs()) radius = std::max(radius, c->radius());
      std::vector<planning::DeformableInstance> moved = setup.scene().deformables;
      for (auto& d : moved) d.name += " (" + name + ")";
      picture.addDeformables(moved, radius);
    } else {
      for (std::size_t i = 0; i < setup.costs().size(); ++i)
        picture.setBoundingRadius(i, setup.costs()[i]->radius());
    }
    const planning::PathEvaluator evaluator(setup.space().geometry(), setup.costs());
    for (double alpha : a.alphas) {
      auto& ss = *setup.simpleSetup();
      ss.getProblemDefinition()->clearSolutionPaths();
      setup.planner()->setAlpha(alpha);
      const auto t0 = std::chrono::steady_clock::now();
      const ompl::base::PlannerStatus status = ss.solve(a.time);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      PlanRow row;
      std::ostringstream label;
      label << name << " alpha " << alpha;
      row.label = label.str();
      row.status = status.asString();
      row.solved = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
      row.seconds = seconds;
      if (row.solved) {
        const auto& path = ss.getSolutionPath();
        row.cost = evaluator.evaluate(path);
        row.objective = setup.planner()->lastSolutionCost();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
          row.points.push_back(setup.space().geometry()->position(path.getState(i)));
      }
      std::cout << std::left << std::setw(34) << row.label << std::right << std::setw(8)
                << (row.solved ? "yes" : "no") << std::fixed << std::setprecision(3)
                << std::setw(11) << row.cost.workspaceLength << std::setprecision(1)
                << std::setw(14) << row.cost.predicted.mean << std::setprecision(3) << std::setw(11)
                << row.objective << std::setw(8) << setup.planner()->nodeCount() << std::setw(8)
                << setup.planner()->edgeCount() << std::setprecision(4) << std::setw(11)
                << setup.planner()->edgeCostSeconds() << std::setw(10)
                << setup.planner()->searchSeconds() << "\n";
      picture.addPath(row.label, pathColour(rows.size()), row.points);
      rows.push_back(std::move(row));
    }
  }
  std::cout << "(costing s: the edges' deformation costs in both directions, done once per "
               "scene; query s: the A* search)\n";
  writePlanOutputs(picture, a.svg, a.csv, rows);
}

struct NavigateArgs {
  std::string scene, scenario = "curtain", sensorModel, svg, csv;
  unsigned runs = 1;
  std::uint32_t seed = 1;
  double alpha = 0, maxTime = 60;
  unsigned particles = 200, traversals = 12;
  std::string saveModel;
};

void runNavigate(const NavigateArgs& a) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto kind = navigation::NavigationScenario::fromName(a.scenario);
  auto setup = navigation::NavigationSetup::read(a.scene, a.alpha);
  std::vector<util::OutputFile::Named> inputs = sceneInputs(setup->scene(), {});
  inputs.emplace_back("scene", a.scene);
  inputs.emplace_back("map", setup->scene().map);
  if (!a.sensorModel.empty()) inputs.emplace_back("--sensor-model", a.sensorModel);
  util::OutputFile::checkAll({{"--svg", a.svg}, {"--csv", a.csv}, {"--save-model", a.saveModel}},
                             inputs);
  navigation::NavigationSimulation::Settings settings;
  settings.alpha = a.alpha;
  settings.maxTime = a.maxTime;
  settings.localization.particles = a.particles;
  settings.localization.beamStride = 6;
  navigation::NavigationSimulation sim(setup, {}, settings);
  if (!a.sensorModel.empty()) {
    auto model = std::make_shared<const navigation::DeformableSensorModel>(
        navigation::DeformableSensorModel::read(a.sensorModel));
    if (model->beams() != settings.laser.beams)
      throw navigation::NavigationError(a.sensorModel + ": the model has " +
                                        std::to_string(model->beams()) + " beams, the laser " +
                                        std::to_string(settings.laser.beams));
    sim.useModel(model);
  } else if (!setup->scene().deformables.empty()) {
    std::cerr << "learning the sensor model from " << a.traversals
              << " simulated traversals of the robot's typical trajectory...\n";
    const auto learnt = sim.learnModels(a.traversals, a.seed);
    if (!a.saveModel.empty()) {
      learnt.model->write(a.saveModel);
      std::cout << "wrote " << a.saveModel << "\n";
    }
  }
  std::vector<navigation::NavigationSimulation::Run> runs;
  std::vector<std::uint32_t> seeds;
  ProgressBar progress(a.runs, a.scenario);
  progress.start();
  for (unsigned r = 0; r < a.runs; ++r) {
    seeds.push_back(a.seed + r);
    runs.push_back(
        sim.run(navigation::NavigationScenario::people(kind, sim, seeds.back()), seeds.back()));
    progress.update(r + 1);
  }
  progress.finish();
  std::cout << "first plan: " << sim.plan().size() << " points; runs from seed " << a.seed << "\n"
            << navigation::RunSummary::header() << "\n"
            << navigation::RunSummary::of(runs).row(a.scenario) << "\n"
            << "(goal: runs that reached it; coll.: collisions with people; needless: runs with a "
               "stop without a person within 0.5 m, and their share; time: mean (max) time to "
               "goal; loc. err.: mean (max) localisation error in m within 1 m of a curtain, "
               "deformable beams left out / all beams used; def. ok: curtain beams classified "
               "deformable; false def.: other returns classified deformable)\n";
  if (!a.svg.empty()) {
    ScenePicture picture(setup->scene(), 100);
    picture.setMap(*setup->map());
    drawNavigationRun(picture, runs.front(), settings.laser);
    picture.write(a.svg);
    std::cout << "wrote " << a.svg << " (run 1)\n";
  }
  if (!a.csv.empty()) {
    writeNavigationCsv(a.csv, a.scenario, runs, seeds);
    std::cout << "wrote " << a.csv << "\n";
  }
}

}  // namespace

void addNavigateCommand(CLI::App& app) {
  auto a = std::make_shared<NavigateArgs>();
  CLI::App* c = app.add_subcommand(
      "navigate",
      "Closed-loop navigation simulation (thesis 6.4.2, 6.5.2): plan on the scene's map, follow "
      "the path (pure pursuit), scan with a simulated laser, classify beams as deformable with "
      "the learnt sensor model (Eq. 6.4), stop for people closer than 0.5 m, replan around "
      "other unexpected returns, and localise (Monte Carlo) with and without the deformable "
      "beams; prints a summary over the runs.");
  c->add_option("scene", a->scene, "navigation scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--scenario", a->scenario, "curtain, person-behind-curtain or person-on-path")
      ->check(CLI::IsMember({"curtain", "person-behind-curtain", "person-on-path"}))
      ->capture_default_str();
  c->add_option("--runs", a->runs, "randomised runs (seeds seed, seed + 1, ...)")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  c->add_option("--seed", a->seed, "first seed")->capture_default_str();
  c->add_option("--sensor-model", a->sensorModel,
                "learnt sensor model file (e.g. --save-model of an earlier run), placed at the "
                "deformable the path passes; without it the model is learnt first")
      ->check(CLI::ExistingFile);
  c->add_option("--traversals", a->traversals,
                "without --sensor-model: simulated traversals to learn the model from")
      ->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  c->add_option("--save-model", a->saveModel, "write the learnt sensor model to this file");
  c->add_option("--alpha", a->alpha, "alpha of Eq. 6.1 for planning")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--max-time", a->maxTime, "simulated time limit per run in s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--particles", a->particles, "particles of each localisation")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  c->add_option("--svg", a->svg,
                "write the map, the plan, the robot's trace and one scan of run 1 (SVG)");
  c->add_option("--csv", a->csv, "write every step of every run (CSV)");
  c->callback([a] { runNavigate(*a); });
}

void addNavigatePlanCommand(CLI::App& app) {
  auto a = std::make_shared<NavigatePlanArgs>();
  CLI::App* c = app.add_subcommand(
      "navigate-plan",
      "Plan on the occupancy grid map of navigation scenes (a scene file with a `map`, "
      "docs/scene-format.md): the grid as a roadmap (thesis 6.3) with GP deformation costs, A* "
      "per alpha of Eq. 6.1. Several scenes on the same map (e.g. the curtains moved, Figure "
      "6.17) are drawn into one picture.");
  c->add_option("scenes", a->scenes, "navigation scene files (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--alphas", a->alphas, "alphas of Eq. 6.1 to plan with")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--connectivity", a->connectivity, "grid connectivity")
      ->check(CLI::IsMember({4u, 8u}))
      ->capture_default_str();
  c->add_option("--time", a->time, "time limit per plan in s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--svg", a->svg, "write the map, the curtains and the paths (SVG)");
  c->add_option("--csv", a->csv, "write the paths' world points (CSV: view,index,x,y,z)");
  c->callback([a] { runNavigatePlan(*a); });
}

}  // namespace ompl_deform::cli
