#include "ompl_deform/cli/NavigationReport.h"

#include <cmath>
#include <iomanip>

#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::cli {
namespace {

using Lines = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;

const char* decisionName(navigation::ExecutionMonitor::Action a) {
  switch (a) {
    case navigation::ExecutionMonitor::Action::Continue:
      return "continue";
    case navigation::ExecutionMonitor::Action::Replan:
      return "replan";
    case navigation::ExecutionMonitor::Action::Stop:
      return "stop";
  }
  return "continue";
}

std::vector<Eigen::Vector3d> lifted(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) out.emplace_back(p.x(), p.y(), 0.0);
  return out;
}

}  // namespace

void drawNavigationRun(ScenePicture& picture, const navigation::NavigationSimulation::Run& run,
                       const navigation::LaserSettings& laser) {
  using navigation::BeamClass;
  for (std::size_t i = 0; i < run.paths.size(); ++i)
    picture.addPath(i == 0 ? "plan" : "replan " + std::to_string(i), i == 0 ? "#8e44ad" : "#e67e22",
                    lifted(run.paths[i]));
  std::vector<Eigen::Vector3d> trace, estimate;
  for (const auto& s : run.steps) {
    trace.emplace_back(s.truePose.x(), s.truePose.y(), 0.0);
    estimate.emplace_back(s.mclPose.x(), s.mclPose.y(), 0.0);
  }
  picture.addPath("robot trace", "#222", trace);
  picture.addPath("localisation (deformable beams left out)", "#27ae60", estimate);
  Lines sections, legs;
  for (const auto& s : run.pictureSections) sections.emplace_back(s.a, s.b);
  for (const auto& p : run.picturePeople)
    for (const Eigen::Vector2d& c : {p.legs().first, p.legs().second})
      for (int k = 0; k < 12; ++k) {
        auto at = [&](int j) {
          return Eigen::Vector2d(
              c + p.legRadius * Eigen::Vector2d(std::cos(j * M_PI / 6), std::sin(j * M_PI / 6)));
        };
        legs.emplace_back(at(k), at(k + 1));
      }
  Lines classified, map, person, missed;
  const auto& scan = run.pictureScan;
  const auto& step = run.steps.at(run.pictureStep);
  const Eigen::Vector2d o = scan.pose.head<2>();
  for (std::size_t i = 0; i < scan.beams.size(); ++i) {
    const auto& b = scan.beams[i];
    if (b.range >= laser.maxRange) continue;
    const double a = scan.pose.z() + b.angle;
    const std::pair<Eigen::Vector2d, Eigen::Vector2d> line{
        o, o + b.range * Eigen::Vector2d(std::cos(a), std::sin(a))};
    if (!step.deformable.empty() && step.deformable[i])
      classified.push_back(line);
    else if (b.label == BeamClass::Person)
      person.push_back(line);
    else if (b.label == BeamClass::Deformable)
      missed.push_back(line);
    else
      map.push_back(line);
  }
  std::ostringstream t;
  t << "scan at t = " << std::fixed << std::setprecision(1) << step.time << " s: ";
  picture.addSegments(t.str() + "static map", "#999", map, 0.6);
  picture.addSegments("classified deformable (ignored)", "#2f6fd0", classified, 0.8);
  picture.addSegments("deformable, not recognised", "#f39c12", missed, 0.8);
  picture.addSegments("person", "#e03030", person, 0.8);
  picture.addSegments("deformed section", "#1a3f7a", sections, 2.0);
  picture.addSegments("legs", "#e03030", legs, 2.0);
}

void writeNavigationCsv(const std::string& path, const std::string& scenario,
                        const std::vector<navigation::NavigationSimulation::Run>& runs,
                        const std::vector<std::uint32_t>& seeds) {
  util::AtomicFileWriter::write(path, [&](std::ostream& out) {
    out << "scenario,run,seed,step,time,x,y,theta,mcl_x,mcl_y,mcl_theta,mcl_all_x,mcl_all_y,"
           "mcl_all_theta,decision,replanned,nearest,collision,beam_class,beam_label\n";
    out << std::setprecision(6);
    for (std::size_t r = 0; r < runs.size(); ++r)
      for (std::size_t k = 0; k < runs[r].steps.size(); ++k) {
        const auto& s = runs[r].steps[k];
        out << scenario << "," << r << "," << seeds.at(r) << "," << k << "," << s.time;
        for (const Eigen::Vector3d* p : {&s.truePose, &s.mclPose, &s.mclAllBeamsPose})
          out << "," << p->x() << "," << p->y() << "," << p->z();
        out << "," << decisionName(s.decision) << "," << s.replanned << ","
            << (std::isfinite(s.nearest) ? s.nearest : -1) << "," << s.collision << ",";
        for (bool d : s.deformable) out << (d ? 'd' : '-');
        out << ",";
        for (auto l : s.labels) out << navigation::beamClassName(l).front();
        out << "\n";
      }
  });
}

}  // namespace ompl_deform::cli
