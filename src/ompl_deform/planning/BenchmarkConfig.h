#pragma once
#include <map>
#include <string>
#include <vector>

namespace ompl_deform::planning {

/** \brief One planner line of a benchmark config: `[planner]` key `name=` plus its
    `name.param=value` settings. */
struct PlannerEntry {
  /** \brief Planner name as PlannerFactory knows it (e.g. deformation_prmstar, prmstar). */
  std::string name;
  /** \brief Parameters set by name through the planner's ParamSet. */
  std::map<std::string, std::string> params;
};

/** \brief An OMPL.app-style benchmark config (INI, as read by boost program_options there):

    \code
    [problem]
    name = curtain_corridor
    scene = curtain_corridor.yaml   # our scene file (replaces OMPL.app's world/robot)
    views = aware, ignore, rigid    # one OMPL log per view (aware, ignore, rigid, online)
    alpha = 0.2
    [benchmark]
    time_limit = 5
    mem_limit = 1000
    run_count = 10
    [planner]
    deformation_prmstar =
    prmstar =
    prmstar.max_nearest_neighbors = 10
    \endcode

    Unknown sections or keys and bad values are errors naming the file and key. */
struct BenchmarkConfig {
  /** \brief File the config was read from. */
  std::string source;
  /** \brief [problem] name: the experiment name written into the logs. */
  std::string name;
  /** \brief [problem] scene: scene file, resolved against the config's folder. */
  std::string scene;
  /** \brief [problem] views: aware (default), ignore, rigid, online. */
  std::vector<std::string> views{"aware"};
  /** \brief [problem] collision: bullet (default) or fcl. */
  std::string collision = "bullet";
  /** \brief [problem] alpha of Eq. 6.1 for deformation-aware views. */
  double alpha = 0.5;
  /** \brief [problem] risk_factor: k of mean + k stddev. */
  double riskFactor = 0;
  /** \brief [problem] simulate: also simulate each solution path (simulated deformation). */
  bool simulate = true;
  /** \brief [benchmark] time_limit in s per run. */
  double timeLimit = 5;
  /** \brief [benchmark] mem_limit in MB per run. */
  double memLimit = 4096;
  /** \brief Largest accepted run_count. */
  static constexpr unsigned kMaxRunCount = 1000000;
  /** \brief [benchmark] run_count: an integer in [1, kMaxRunCount]. */
  unsigned runCount = 10;
  /** \brief [benchmark] output: log file prefix (default: the config's file stem, in the working
     folder); the log of view V is <output>.<V>.log. */
  std::string output;
  /** \brief [planner] entries, in file order. */
  std::vector<PlannerEntry> planners;

  /** \brief Read and validate \p path (at most util::InputFile::kMaxConfigBytes); throws
      PlanningError naming file (and line) and key. */
  static BenchmarkConfig read(const std::string& path);
};

}  // namespace ompl_deform::planning
