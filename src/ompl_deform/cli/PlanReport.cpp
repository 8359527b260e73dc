#include "ompl_deform/cli/PlanReport.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "ompl_deform/cli/ArmPlanReport.h"
#include "ompl_deform/cli/ScenePicture.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/NumberParser.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::cli {

std::vector<ViewSpec> parseViews(const std::string& list, double defaultAlpha) {
  std::vector<ViewSpec> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    ViewSpec v;
    const auto at = item.find('@');
    v.view = planning::viewFromName(item.substr(0, at));
    v.alpha = defaultAlpha;
    if (at != std::string::npos) {
      const bool ok = util::NumberParser::parseDouble(std::string_view(item).substr(at + 1),
                                                      v.alpha) == util::NumberParser::Status::Ok;
      if (!ok || !(v.alpha >= 0 && v.alpha <= 1))
        throw std::runtime_error("--views: '" + item + "': alpha must be a number in [0, 1]");
    }
    const bool usesAlpha =
        v.view == planning::PlanningView::Aware || v.view == planning::PlanningView::Online;
    std::ostringstream label;
    label << planning::viewName(v.view);
    if (usesAlpha) label << " (alpha " << v.alpha << ")";
    v.label = label.str();
    out.push_back(v);
  }
  if (out.empty()) throw std::runtime_error("--views: no view given");
  return out;
}

PlanRow evaluatePlan(const planning::SceneSetup& setup, const std::string& label, double alpha,
                     const ob::PlannerStatus& status, double seconds, bool simulate) {
  PlanRow row;
  row.label = label;
  row.status = status.asString();
  row.seconds = seconds;
  auto& ss = *setup.simpleSetup();
  row.solved = status == ob::PlannerStatus::EXACT_SOLUTION && ss.haveExactSolutionPath();
  if (!row.solved) return row;
  const og::PathGeometric& path = ss.getSolutionPath();
  row.cost = pathCost(setup, path, simulate, &row.simulationNote);
  if (const arm::ArmGeometryConstPtr arm = armOf(setup)) {
    std::vector<Eigen::Vector3d> points(arm->numBodyPoints());
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      arm->bodyPoints(path.getState(i), points.data());
      row.points.push_back(points[0]);
    }
    row.configurations = denseConfigurations(*arm, path);
  } else {
    const auto& geometry = *setup.space().geometry();
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      row.points.push_back(geometry.position(path.getState(i)));
  }
  row.objective = row.cost.predictedObjective(alpha);
  return row;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> roadmapEdges(
    const ob::Planner& planner, const planning::StateGeometry& geometry) {
  ob::PlannerData data(planner.getSpaceInformation());
  planner.getPlannerData(data);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> out;
    data.getEdges(i, out);
    for (unsigned j : out)
      if (i < j)
        edges.emplace_back(geometry.position(data.getVertex(i).getState()),
                           geometry.position(data.getVertex(j).getState()));
  }
  return edges;
}

void printPlanTable(std::ostream& out, const std::vector<PlanRow>& rows, bool simulated) {
  int width = 22;
  for (const auto& r : rows) width = std::max(width, static_cast<int>(r.label.size()) + 2);
  out << std::left << std::setw(width) << "view" << std::right << std::setw(10) << "solved"
      << std::setw(10) << "time s" << std::setw(11) << "length m" << std::setw(15) << "C_def pred J"
      << std::setw(11) << "+- 1 sd";
  if (simulated) out << std::setw(14) << "C_def sim J" << std::setw(14) << "whole sim J";
  out << std::setw(12) << "objective"
      << "\n";
  out << std::fixed;
  for (const auto& r : rows) {
    out << std::left << std::setw(width) << r.label << std::right << std::setw(10)
        << (r.solved ? "yes" : "no") << std::setw(10) << std::setprecision(2) << r.seconds;
    if (!r.solved) {
      out << std::setw(11) << "-" << std::setw(15) << "-" << std::setw(11) << "-";
      if (simulated) out << std::setw(14) << "-" << std::setw(14) << "-";
      out << std::setw(12) << "-"
          << "\n";
      continue;
    }
    out << std::setw(11) << std::setprecision(3) << r.cost.travelLength << std::setw(15)
        << std::setprecision(2) << r.cost.predicted.mean << std::setw(11)
        << std::sqrt(r.cost.predicted.variance);
    if (simulated && r.simulationNote.empty())
      out << std::setw(14) << r.cost.simulatedCost << std::setw(14) << r.cost.simulatedWholePath;
    else if (simulated)
      out << std::setw(14) << "n/a" << std::setw(14) << "n/a";
    out << std::setw(12) << std::setprecision(3) << r.objective << "\n";
  }
  out.unsetf(std::ios::fixed);
  for (const auto& r : rows)
    if (!r.simulationNote.empty())
      out << r.label << ": not simulated: " << r.simulationNote << "\n";
  if (simulated)
    out << "C_def sim: the path simulated continuously, energy counted while the robot is inside "
           "an object's bounding circle (sphere) as the data sets count a chord's (what C_def "
           "pred predicts); whole sim: all of it, also the object's motion after the robot has "
           "left the circle.\n";
}

void writePathsCsv(const std::string& path, const std::vector<PlanRow>& rows) {
  util::AtomicFileWriter::write(path, [&](std::ostream& out) {
    out << "view,index,x,y,z\n" << std::setprecision(9);
    for (const auto& r : rows)
      for (std::size_t i = 0; i < r.points.size(); ++i)
        out << '"' << r.label << "\"," << i << ',' << r.points[i].x() << ',' << r.points[i].y()
            << ',' << r.points[i].z() << "\n";
  });
}

void writePlanOutputs(const ScenePicture& picture, const std::string& svg, const std::string& csv,
                      const std::vector<PlanRow>& rows) {
  if (!svg.empty()) {
    picture.write(svg);
    std::cout << "wrote " << svg << "\n";
  }
  if (!csv.empty()) {
    writePathsCsv(csv, rows);
    std::cout << "wrote " << csv << "\n";
  }
}

std::vector<util::OutputFile::Named> sceneInputs(const planning::Scene& scene,
                                                 std::vector<util::OutputFile::Named> extra) {
  if (scene.robot.kind == planning::RobotKind::Urdf)
    extra.emplace_back("robot file", scene.robot.urdf.file);
  for (const auto& d : scene.deformables) {
    const std::string what = "deformable '" + d.name + "'";
    if (!d.modelFile.empty()) extra.emplace_back(what + " model", scene.resolve(d.modelFile));
    if (!d.object.empty() && !cost::ObjectLibrary::has(d.object))
      extra.emplace_back(what + " object", scene.resolve(d.object));
  }
  return extra;
}

}  // namespace ompl_deform::cli
