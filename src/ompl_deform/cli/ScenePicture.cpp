#include "ompl_deform/cli/ScenePicture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::cli {

namespace {

// Rest surface triangles of a deformable's object in its own frame (empty if unavailable).
std::vector<std::array<Eigen::Vector3d, 3>> objectTriangles(const planning::DeformableInstance& d) {
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  if (!cost::ObjectLibrary::has(d.object)) return tris;  // mesh files: bounding circle only
  const cost::DeformableObject obj = cost::ObjectLibrary::make(d.object);
  const auto& X = obj.mesh.nodes();
  for (const auto& t : obj.mesh.surface()) tris.push_back({X[t[0]], X[t[1]], X[t[2]]});
  return tris;
}

}  // namespace

ScenePicture::ScenePicture(const planning::Scene& scene, double pixelsPerMetre)
    : scene_(scene), scale_(pixelsPerMetre), radii_(scene.deformables.size(), 0.0) {}

void ScenePicture::setRoadmap(std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges) {
  // Every k-th edge, at most kMaxEdges: a denser drawing is grey paint and megabytes of SVG.
  constexpr std::size_t kMaxEdges = 4000;
  const std::size_t k = (edges.size() + kMaxEdges - 1) / kMaxEdges;
  roadmap_.clear();
  for (std::size_t i = 0; i < edges.size(); i += std::max<std::size_t>(k, 1))
    roadmap_.push_back(edges[i]);
  roadmapTotal_ = edges.size();
}

void ScenePicture::setMap(const navigation::OccupancyGrid& map) {
  using Cell = navigation::OccupancyGrid::Cell;
  mapRuns_.clear();
  const double r = map.resolution();
  for (unsigned iy = 0; iy < map.height(); ++iy)
    for (unsigned ix = 0; ix < map.width();) {  // runs of equal non-free cells along a row
      const Cell c = map.at(ix, iy);
      unsigned end = ix + 1;
      while (end < map.width() && map.at(end, iy) == c) ++end;
      if (c != Cell::Free)
        mapRuns_.push_back(
            {{map.toWorld({ix * r, iy * r}), map.toWorld({end * r, iy * r}),
              map.toWorld({end * r, (iy + 1) * r}), map.toWorld({ix * r, (iy + 1) * r})},
             c == Cell::Occupied});
      ix = end;
    }
}

void ScenePicture::addDeformables(const std::vector<planning::DeformableInstance>& deformables,
                                  double radius) {
  for (const auto& d : deformables) {
    scene_.deformables.push_back(d);
    radii_.push_back(radius);
  }
}

void ScenePicture::setBoundingRadius(std::size_t index, double radius) {
  radii_.at(index) = radius;
}

void ScenePicture::addPath(const std::string& label, const std::string& colour,
                           std::vector<Eigen::Vector3d> points) {
  paths_.push_back({label, colour, std::move(points)});
}

void ScenePicture::addSegments(const std::string& label, const std::string& colour,
                               std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments,
                               double width) {
  segments_.push_back({label, colour, std::move(segments), width});
}

std::string ScenePicture::svg() const {
  const Eigen::Vector3d lo = scene_.boundsMin, hi = scene_.boundsMax;
  const double m = 20, legend = 24.0 * (paths_.size() + segments_.size() + 2);
  const double w = (hi.x() - lo.x()) * scale_ + 2 * m, h = (hi.y() - lo.y()) * scale_ + 2 * m;
  auto X = [&](double x) { return m + (x - lo.x()) * scale_; };
  auto Y = [&](double y) { return m + (hi.y() - y) * scale_; };  // y up
  std::ostringstream s;
  s.precision(5);
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h + legend
    << "' font-family='sans-serif' font-size='13'>\n<rect x='" << m << "' y='" << m << "' width='"
    << w - 2 * m << "' height='" << h - 2 * m << "' fill='white' stroke='black'/>\n";
  for (const auto& [q, occupied] : mapRuns_)
    s << "<polygon points='" << X(q[0].x()) << "," << Y(q[0].y()) << " " << X(q[1].x()) << ","
      << Y(q[1].y()) << " " << X(q[2].x()) << "," << Y(q[2].y()) << " " << X(q[3].x()) << ","
      << Y(q[3].y()) << "' fill='" << (occupied ? "#555" : "#ccc") << "'/>\n";
  for (const auto& [a, b] : roadmap_)
    s << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x()) << "' y2='"
      << Y(b.y()) << "' stroke='#bbb' stroke-width='0.4' stroke-opacity='0.5'/>\n";
  for (const auto& o : scene_.obstacles) {
    const Eigen::Vector3d c = o.pose.translation();
    if (o.kind == planning::ShapeKind::Sphere || o.kind == planning::ShapeKind::Cylinder) {
      s << "<circle cx='" << X(c.x()) << "' cy='" << Y(c.y()) << "' r='" << o.radius * scale_
        << "' fill='#777'/>\n";
      continue;
    }
    std::vector<std::array<Eigen::Vector3d, 3>> tris;
    if (o.kind == planning::ShapeKind::Box) {  // top face as two triangles
      const Eigen::Vector3d e = o.size / 2;
      const Eigen::Vector3d p[4] = {
          {-e.x(), -e.y(), 0}, {e.x(), -e.y(), 0}, {e.x(), e.y(), 0}, {-e.x(), e.y(), 0}};
      tris.push_back({o.pose * p[0], o.pose * p[1], o.pose * p[2]});
      tris.push_back({o.pose * p[0], o.pose * p[2], o.pose * p[3]});
    } else {
      for (const auto& t : o.triangles)
        tris.push_back(
            {o.pose * o.vertices[t[0]], o.pose * o.vertices[t[1]], o.pose * o.vertices[t[2]]});
    }
    for (const auto& t : tris)
      s << "<polygon points='" << X(t[0].x()) << "," << Y(t[0].y()) << " " << X(t[1].x()) << ","
        << Y(t[1].y()) << " " << X(t[2].x()) << "," << Y(t[2].y())
        << "' fill='#777' stroke='#777' stroke-width='0.5'/>\n";
  }
  for (std::size_t i = 0; i < scene_.deformables.size(); ++i) {
    const auto& d = scene_.deformables[i];
    for (const auto& t : objectTriangles(d)) {
      Eigen::Vector3d p[3] = {d.pose * t[0], d.pose * t[1], d.pose * t[2]};
      s << "<polygon points='" << X(p[0].x()) << "," << Y(p[0].y()) << " " << X(p[1].x()) << ","
        << Y(p[1].y()) << " " << X(p[2].x()) << "," << Y(p[2].y())
        << "' fill='#6aa6e8' stroke='#3a76b8' stroke-width='0.5'/>\n";
    }
    const Eigen::Vector3d c = d.pose.translation();
    if (radii_[i] > 0)
      s << "<circle cx='" << X(c.x()) << "' cy='" << Y(c.y()) << "' r='" << radii_[i] * scale_
        << "' fill='none' stroke='#3a76b8' stroke-dasharray='4 3'/>\n";
    s << "<text x='" << X(c.x()) + 4 << "' y='" << Y(c.y()) - 6 << "' fill='#3a76b8'>" << d.name
      << "</text>\n";
  }
  double ly = h + 16;
  if (roadmapTotal_ > 0) {
    s << "<text x='" << m << "' y='" << ly << "' fill='#888'>roadmap: " << roadmapTotal_ << " edges"
      << (roadmap_.size() < roadmapTotal_ ? " (" + std::to_string(roadmap_.size()) + " drawn)" : "")
      << "</text>\n";
    ly += 22;
  }
  for (const auto& p : paths_) {
    if (p.points.size() >= 2) {
      s << "<polyline fill='none' stroke='" << p.colour << "' stroke-width='2.5' points='";
      for (const auto& q : p.points) s << X(q.x()) << "," << Y(q.y()) << " ";
      s << "'/>\n";
    }
    s << "<line x1='" << m << "' y1='" << ly - 4 << "' x2='" << m + 30 << "' y2='" << ly - 4
      << "' stroke='" << p.colour << "' stroke-width='3'"
      << (p.points.size() < 2 ? " stroke-dasharray='3 3'" : "") << "/>\n<text x='" << m + 38
      << "' y='" << ly << "'>" << p.label << (p.points.size() < 2 ? " (no solution)" : "")
      << "</text>\n";
    ly += 22;
  }
  for (const auto& g : segments_) {
    for (const auto& [a, b] : g.lines)
      s << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x()) << "' y2='"
        << Y(b.y()) << "' stroke='" << g.colour << "' stroke-width='" << g.width << "'/>\n";
    if (g.label.empty()) continue;
    s << "<line x1='" << m << "' y1='" << ly - 4 << "' x2='" << m + 30 << "' y2='" << ly - 4
      << "' stroke='" << g.colour << "' stroke-width='3'/>\n<text x='" << m + 38 << "' y='" << ly
      << "'>" << g.label << "</text>\n";
    ly += 22;
  }
  auto marker = [&](const std::vector<double>& q, const char* label, const char* colour) {
    if (q.size() < 2) return;
    s << "<circle cx='" << X(q[0]) << "' cy='" << Y(q[1]) << "' r='6' fill='" << colour
      << "'/>\n<text x='" << X(q[0]) + 9 << "' y='" << Y(q[1]) + 4 << "'>" << label << "</text>\n";
  };
  marker(scene_.start, "start", "#2a2");
  marker(scene_.goal, "goal", "#d22");
  s << "</svg>\n";
  return s.str();
}

void ScenePicture::write(const std::string& path) const {
  const std::string doc = svg();
  util::AtomicFileWriter::write(path, [&](std::ostream& out) { out << doc; });
}

}  // namespace ompl_deform::cli
