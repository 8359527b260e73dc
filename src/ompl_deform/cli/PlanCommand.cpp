// `ompl-deform plan`: plan in a scene under one or more views of its deformables (ours and the
// baselines of thesis 6.1) and report each plan's cost as predicted and as simulated.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "ompl_deform/cli/ArmPicture.h"
#include "ompl_deform/cli/ArmPlanReport.h"
#include "ompl_deform/cli/ArmTrajectoryVtk.h"
#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/PlanReport.h"
#include "ompl_deform/cli/ScenePicture.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PlannerFactory.h"
#include "ompl_deform/planning/SceneSetup.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

struct PlanArgs {
  std::string scene, planner = "deformation_prmstar", views = "aware", collision = "bullet";
  std::string svg, csv, vtk, roadmapIn, roadmapOut;
  std::vector<std::string> params;
  double alpha = 0.5, risk = 0, time = 2, simplify = 0;
  unsigned milestones = 0;
  std::uint32_t seed = 1;
  bool noSimulate = false, verbose = false;
};

const char* colourOf(std::size_t i) {
  static const char* c[] = {"#222", "#999", "#e67e22", "#8e44ad", "#27ae60", "#c0392b", "#2980b9"};
  return c[i % 7];
}

// True if start and goal are valid states (else a roadmap would be grown for nothing).
bool endsValid(const planning::SceneSetup& setup) {
  const auto& si = *setup.simpleSetup()->getSpaceInformation();
  return si.isValid(setup.space().start().get()) && si.isValid(setup.space().goal().get());
}

void runPlan(const PlanArgs& a) {
  if (!a.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(a.seed);
  const planning::Scene scene = planning::Scene::read(a.scene);
  if (!a.vtk.empty() && scene.robot.kind != planning::RobotKind::Urdf)
    throw std::runtime_error("--vtk: the scene's robot is not an arm (robot type urdf)");
  if (!a.vtk.empty()) {
    const std::filesystem::path folder = std::filesystem::path(a.vtk).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
      throw std::runtime_error("--vtk: folder '" + folder.string() + "' does not exist");
  }
  util::OutputFile::checkAll(
      {{"--svg", a.svg}, {"--csv", a.csv}, {"--roadmap-out", a.roadmapOut}},
      sceneInputs(scene, {{"scene", a.scene}, {"--roadmap-in", a.roadmapIn}}));
  std::map<std::string, std::string> params;
  for (const auto& p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::runtime_error("--set '" + p + "': expected NAME=VALUE");
    params[p.substr(0, eq)] = p.substr(eq + 1);
  }
  // The scene's roadmap parameters unless the command line sets them.
  const unsigned milestones = a.milestones > 0 ? a.milestones : scene.roadmap.milestones;
  if (scene.roadmap.neighbors > 0 && a.planner == "deformation_prmstar")
    params.emplace("max_nearest_neighbors", std::to_string(scene.roadmap.neighbors));
  ScenePicture picture(scene);
  std::unique_ptr<ArmPicture> armPicture;
  std::vector<PlanRow> rows;
  // With deformation_prmstar, the aware and ignore views query one roadmap (multi-query: the
  // ignore view is alpha = 0 on it, the shortest path with deformables invisible); rigid and
  // online views get their own setup.
  std::unique_ptr<planning::SceneSetup> shared;
  ompl::base::PlannerPtr sharedPlanner;
  for (const ViewSpec& v : parseViews(a.views, a.alpha)) {
    const bool share =
        a.planner == "deformation_prmstar" &&
        (v.view == planning::PlanningView::Aware || v.view == planning::PlanningView::Ignore) &&
        !scene.deformables.empty();
    planning::SetupOptions o;
    o.view = share ? planning::PlanningView::Aware : v.view;
    o.alpha = v.view == planning::PlanningView::Ignore ? 0.0 : v.alpha;
    o.riskFactor = a.risk;
    o.collision = a.collision;
    std::unique_ptr<planning::SceneSetup> own;
    ompl::base::PlannerPtr planner;
    planning::SceneSetup* setup = nullptr;
    // A roadmap built (or loaded) before the query answers it at once: the first search of a
    // connected roadmap is its optimum. Otherwise the planner improves until --time.
    bool prebuilt = share && shared;
    const auto t0 = std::chrono::steady_clock::now();
    if (share && shared) {
      setup = shared.get();
      planner = sharedPlanner;
      planner->clearQuery();
      setup->simpleSetup()->getProblemDefinition()->clearSolutionPaths();
      planner->params().setParam("alpha", std::to_string(o.alpha));
    } else {
      own = makeSceneSetup(scene, o);
      setup = own.get();
      planner = setup->setPlanner(a.planner, params);
      setup->simpleSetup()->setup();
      auto* prm = dynamic_cast<planning::DeformationPRMstar*>(planner.get());
      if (prm && share && !a.roadmapIn.empty()) {
        prm->readRoadmap(a.roadmapIn);
        const auto [droppedMilestones, droppedEdges] = prm->lastReadDropped();
        std::cerr << "plan: loaded " << a.roadmapIn << ": " << prm->milestoneCount()
                  << " milestones, " << prm->edgeCount() << " edges";
        if (droppedMilestones + droppedEdges > 0)
          std::cerr << " (dropped " << droppedMilestones << " milestones and " << droppedEdges
                    << " edges invalid in this scene)";
        std::cerr << "\n";
        prebuilt = true;
      } else if (prm && milestones > 0 && endsValid(*setup)) {
        std::cerr << "plan: building a roadmap of " << milestones << " milestones ..."
                  << std::flush;
        prm->growRoadmap(milestones);
        prebuilt = true;
        std::cerr << " " << prm->edgeCount() << " edges, deformation costs in " << std::fixed
                  << std::setprecision(3) << prm->edgeCostSeconds() << " s\n";
      }
    }
    std::cerr << "plan: " << v.label << " with " << a.planner << " ..." << std::flush;
    auto& ss = *setup->simpleSetup();
    const ompl::base::PlannerStatus status =
        prebuilt ? ss.solve(ompl::base::plannerOrTerminationCondition(
                       ompl::base::timedPlannerTerminationCondition(a.time),
                       ompl::base::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())))
                 : ss.solve(a.time);
    const bool simplified = a.simplify > 0 && ss.haveExactSolutionPath();
    if (simplified) setup->simplifySolution(a.simplify);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The row describes the path in the problem definition: the planner's, or its
    // simplification, which the label then says.
    PlanRow row = evaluatePlan(*setup, simplified ? v.label + " simplified" : v.label, o.alpha,
                               status, seconds, !a.noSimulate);
    std::cerr << " " << row.status << " in " << std::fixed << std::setprecision(2) << seconds
              << " s\n";
    if (const arm::ArmGeometryConstPtr arm = armOf(*setup)) {
      if (!armPicture) armPicture = std::make_unique<ArmPicture>(scene, arm);
      armPicture->addPath(v.label, colourOf(rows.size()), row.configurations);
      if (!a.vtk.empty() && row.solved) {
        std::string slug =
            a.vtk + "_" + planning::viewName(v.view) + "_" + std::to_string(rows.size());
        std::cout << "wrote " << ArmTrajectoryVtk::write(slug, *arm, row.configurations) << "\n";
      }
    } else {
      for (std::size_t i = 0; i < setup->predictors().size(); ++i)
        picture.setBoundingRadius(i, setup->predictors()[i]->radius());
      if (share && !shared) picture.setRoadmap(roadmapEdges(*planner, *setup->space().geometry()));
      picture.addPath(v.label, colourOf(rows.size()), row.points);
    }
    rows.push_back(std::move(row));
    if (share && !shared && !a.roadmapOut.empty()) {
      auto* prm = dynamic_cast<planning::DeformationPRMstar*>(planner.get());
      prm->clearQuery();
      prm->writeRoadmap(a.roadmapOut);
      std::cerr << "plan: saved the roadmap to " << a.roadmapOut << "\n";
    }
    if (share && !shared) {
      shared = std::move(own);
      sharedPlanner = planner;
    }
  }
  printPlanTable(std::cout, rows, !a.noSimulate);
  if (armPicture && !a.svg.empty()) {
    armPicture->write(a.svg);
    std::cout << "wrote " << a.svg << "\n";
  }
  writePlanOutputs(picture, armPicture ? "" : a.svg, a.csv, rows);
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* c = app.add_subcommand(
      "plan",
      "Plan a path in a scene (docs/scene-format.md) under one or more views of its "
      "deformables: aware (ours, GP costs, Eq. 6.1), ignore (deformables invisible), rigid "
      "(deformables are obstacles), online (costs simulated at query time). Prints travel "
      "length and deformation cost as predicted and as simulated along the whole path; "
      "optionally draws an SVG of scene, roadmap and paths.");
  c->add_option("scene", a->scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  c->add_option("--views", a->views,
                "comma list of views, each aware|ignore|rigid|online with an optional @ALPHA, "
                "e.g. ignore,rigid,aware@0.2,aware@0.8")
      ->capture_default_str();
  c->add_option(
       "--planner", a->planner,
       "planner: " +
           [] {
             std::string s;
             for (const auto& n : planning::PlannerFactory::names())
               s += (s.empty() ? "" : ", ") + n;
             return s;
           }())
      ->capture_default_str();
  c->add_option("--set", a->params, "planner parameter NAME=VALUE (repeatable; default: none)");
  c->add_option("--alpha", a->alpha, "alpha of Eq. 6.1 for views without @ALPHA")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--risk", a->risk, "k of mean + k stddev (risk-averse plans)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--simplify", a->simplify,
                "simplify each returned path for up to this many s with the cost-aware "
                "DeformationPathSimplifier (0: report the planner's path)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--time", a->time, "planning time limit per view in s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--milestones", a->milestones,
                "deformation_prmstar: grow the roadmap to this many milestones before the query "
                "(default: the scene's roadmap.milestones, else none)")
      ->capture_default_str();
  c->add_option("--collision", a->collision, "rigid collision backend")
      ->check(CLI::IsMember({"bullet", "fcl"}))
      ->capture_default_str();
  c->add_option("--seed", a->seed, "OMPL random seed")->capture_default_str();
  c->add_option("--svg", a->svg,
                "write a top view of scene, roadmap and paths (SVG; default: not written)");
  c->add_option("--vtk", a->vtk,
                "arm scenes: write each solved view's joint trajectory as a VTK time series of "
                "link poses for ParaView, PREFIX_<view>_<n>.pvd with one .vtp per frame "
                "(default: not written)");
  c->add_option("--csv", a->csv,
                "write the paths' world points (CSV: view,index,x,y,z; default: not written)");
  c->add_option(
       "--roadmap-in", a->roadmapIn,
       "deformation_prmstar: answer the aware/ignore queries on this saved roadmap (default: "
       "none, build one)")
      ->check(CLI::ExistingFile);
  c->add_option("--roadmap-out", a->roadmapOut,
                "deformation_prmstar: save the shared roadmap with its edge costs (default: not "
                "written)");
  c->add_flag("--no-simulate", a->noSimulate, "skip simulating the paths (default: simulate)");
  c->add_flag("-v,--verbose", a->verbose, "OMPL's informational output (default: off)");
  c->callback([a] { runPlan(*a); });
}

}  // namespace ompl_deform::cli
