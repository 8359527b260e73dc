#pragma once
#include <ompl/base/Planner.h>
#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/planning/SceneSetup.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {

/** \brief One view to plan with: `aware@0.2` etc. */
struct ViewSpec {
  /** \brief The view. */
  planning::PlanningView view = planning::PlanningView::Aware;
  /** \brief alpha of Eq. 6.1. */
  double alpha = 0.5;
  /** \brief Label for tables and legends. */
  std::string label;
};

/** \brief Views of a comma list such as "ignore,rigid,aware@0.2"; \p defaultAlpha for items
    without @ALPHA. Throws std::runtime_error naming a bad item. */
std::vector<ViewSpec> parseViews(const std::string& list, double defaultAlpha);

/** \brief Result of one plan: status, costs (predicted and simulated) and world points. */
struct PlanRow {
  /** \brief View label. */
  std::string label;
  /** \brief OMPL status, e.g. "Exact solution". */
  std::string status;
  /** \brief True for an exact solution. */
  bool solved = false;
  /** \brief Planning time in s. */
  double seconds = 0;
  /** \brief Costs of the solution path (zero when unsolved). */
  planning::PathCost cost;
  /** \brief Eq. 6.1 summed over the path with the predicted costs and the scene's weights. */
  double objective = 0;
  /** \brief Robot reference points of the path (world; an arm's end effector). */
  std::vector<Eigen::Vector3d> points;
  /** \brief An arm's joint values along the path, densely interpolated (empty otherwise). */
  std::vector<std::vector<double>> configurations;
  /** \brief Why the path could not be simulated ("" if it was, or was not asked to be). */
  std::string simulationNote;
};

/** \brief Costs of the solution of \p setup (if \p status is an exact solution), simulated too
    if \p simulate (pathCost()); the objective column uses \p alpha. If the path cannot be
    simulated, PlanRow::simulationNote says why. */
PlanRow evaluatePlan(const planning::SceneSetup& setup, const std::string& label, double alpha,
                     const ompl::base::PlannerStatus& status, double seconds, bool simulate);

/** \brief World end points of the edges of \p planner's roadmap (its PlannerData). */
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> roadmapEdges(
    const ompl::base::Planner& planner, const planning::StateGeometry& geometry);

/** \brief The table of \p rows (with the simulated columns and their legend if \p simulated:
    PathCost::simulatedCost and PathCost::simulatedWholePath). */
void printPlanTable(std::ostream& out, const std::vector<PlanRow>& rows, bool simulated);

/** \brief Write the paths as CSV (view,index,x,y,z), atomically. */
void writePathsCsv(const std::string& path, const std::vector<PlanRow>& rows);

class ScenePicture;
/** \brief Write \p picture to \p svg and \p rows to \p csv (each skipped if empty), saying so
    on standard output. */
void writePlanOutputs(const ScenePicture& picture, const std::string& svg, const std::string& csv,
                      const std::vector<PlanRow>& rows);

/** \brief \p extra plus the files \p scene reads (each deformable's model file and mesh
    object, resolved against the scene's folder): the inputs an output must not be. */
std::vector<util::OutputFile::Named> sceneInputs(const planning::Scene& scene,
                                                 std::vector<util::OutputFile::Named> extra);

}  // namespace ompl_deform::cli
