#include "ompl_deform/cli/ArmPicture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::cli {
namespace {

// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// World points whose hull is the obstacle's outline in any projection.
std::vector<Eigen::Vector3d> outlinePoints(const planning::RigidObstacle& o) {
  std::vector<Eigen::Vector3d> pts;
  switch (o.kind) {
    case planning::ShapeKind::Box:
      for (int c = 0; c < 8; ++c)
        pts.push_back(o.pose * Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * o.size.x(),
                                               (c & 2 ? 0.5 : -0.5) * o.size.y(),
                                               (c & 4 ? 0.5 : -0.5) * o.size.z()));
      break;
    case planning::ShapeKind::Sphere:
    case planning::ShapeKind::Cylinder: {
      const double h = o.kind == planning::ShapeKind::Sphere ? 0 : o.height / 2;
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24, c = o.radius * std::cos(a), s = o.radius * std::sin(a);
        for (const Eigen::Vector3d& q : {Eigen::Vector3d(c, s, h), Eigen::Vector3d(c, s, -h),
                                         Eigen::Vector3d(c, 0, s), Eigen::Vector3d(0, c, s)})
          if (o.kind == planning::ShapeKind::Sphere || q.z() == h || q.z() == -h)
            pts.push_back(o.pose * q);
      }
      break;
    }
    case planning::ShapeKind::Mesh:
      for (const auto& v : o.vertices) pts.push_back(o.pose * v);
      break;
  }
  return pts;
}

}  // namespace

ArmPicture::ArmPicture(const planning::Scene& scene, arm::ArmGeometryConstPtr arm,
                       double pixelsPerMetre)
    : scene_(scene), arm_(std::move(arm)), scale_(pixelsPerMetre) {}

void ArmPicture::addPath(const std::string& label, const std::string& colour,
                         std::vector<std::vector<double>> configurations) {
  paths_.push_back({label, colour, std::move(configurations)});
}

std::string ArmPicture::svg() const {
  const Eigen::Vector3d lo = scene_.boundsMin, hi = scene_.boundsMax;
  const double m = 20;
  const double w = (hi.x() - lo.x()) * scale_;
  const double panelH[2] = {(hi.y() - lo.y()) * scale_, (hi.z() - lo.z()) * scale_};
  const double legend = 22.0 * (paths_.size() + 2);
  const double width = 2 * w + 3 * m, height = std::max(panelH[0], panelH[1]) + 2 * m + 16;
  std::ostringstream s;
  s.precision(5);
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height + legend
    << "' font-family='sans-serif' font-size='13'>\n";
  // Panel 0: top view (x right, y up); panel 1: side view (x right, z up).
  auto P = [&](int panel, const Eigen::Vector3d& q) {
    const int axis = panel == 0 ? 1 : 2;
    return Eigen::Vector2d(m + panel * (w + m) + (q.x() - lo.x()) * scale_,
                           m + 16 + (hi(axis) - q(axis)) * scale_);
  };
  auto polygon = [&](int panel, const std::vector<Eigen::Vector3d>& pts, const char* fill,
                     const char* stroke) {
    std::vector<Eigen::Vector2d> p2;
    for (const auto& q : pts) p2.push_back(P(panel, q));
    s << "<polygon points='";
    for (const auto& p : hull(p2)) s << p.x() << "," << p.y() << " ";
    s << "' fill='" << fill << "' stroke='" << stroke << "' stroke-width='0.8'/>\n";
  };
  auto polyline = [&](int panel, const std::vector<Eigen::Vector3d>& pts, const std::string& colour,
                      double widthPx, double opacity) {
    s << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << widthPx
      << "' stroke-opacity='" << opacity << "' points='";
    for (const auto& q : pts) s << P(panel, q).x() << "," << P(panel, q).y() << " ";
    s << "'/>\n";
  };
  const int nLinks = arm_->model().numLinks(), nPoints = arm_->numBodyPoints();
  std::vector<Eigen::Isometry3d> links(nLinks);
  auto skeleton = [&](const std::vector<double>& q) {
    arm_->linkPoses(q.data(), links.data());
    std::vector<Eigen::Vector3d> pts;
    for (const auto& l : links) pts.push_back(l.translation());
    return pts;
  };
  for (int panel = 0; panel < 2; ++panel) {
    const Eigen::Vector2d c0 = P(panel, lo), c1 = P(panel, hi);
    s << "<rect x='" << c0.x() << "' y='" << c1.y() << "' width='" << c1.x() - c0.x()
      << "' height='" << c0.y() - c1.y() << "' fill='white' stroke='black'/>\n<text x='" << c0.x()
      << "' y='" << c1.y() - 5 << "'>" << (panel == 0 ? "top view (x, y)" : "side view (x, z)")
      << "</text>\n";
    for (const auto& o : scene_.obstacles) polygon(panel, outlinePoints(o), "#999", "#666");
    for (const auto& d : scene_.deformables) {
      if (!cost::ObjectLibrary::has(d.object)) continue;
      std::vector<Eigen::Vector3d> pts;
      const cost::DeformableObject object = cost::ObjectLibrary::make(d.object);
      for (const auto& v : object.mesh.nodes()) pts.push_back(d.pose * v);
      polygon(panel, pts, "#6aa6e8", "#3a76b8");
    }
    for (const auto& p : paths_) {
      if (p.configurations.size() < 2) continue;
      std::vector<std::vector<Eigen::Vector3d>> traces(nPoints);
      for (const auto& q : p.configurations) {
        arm_->linkPoses(q.data(), links.data());
        for (int b = 0; b < nPoints; ++b) {
          const auto& def = arm_->bodyPointDefinitions()[b];
          traces[b].push_back(links[def.link] * def.local);
        }
      }
      for (int b = nPoints - 1; b >= 0; --b)
        polyline(panel, traces[b], p.colour, b == 0 ? 2.5 : 0.8, b == 0 ? 1.0 : 0.35);
    }
    if (!scene_.start.empty()) polyline(panel, skeleton(scene_.start), "#2a2", 3, 0.9);
    if (!scene_.goal.empty()) polyline(panel, skeleton(scene_.goal), "#d22", 3, 0.9);
  }
  double ly = height + 8;
  s << "<text x='" << m << "' y='" << ly
    << "'>arm at start (green) and goal (red); thin lines: " << nPoints
    << " body points, bold: end effector</text>\n";
  ly += 22;
  for (const auto& p : paths_) {
    const bool none = p.configurations.size() < 2;
    s << "<line x1='" << m << "' y1='" << ly - 4 << "' x2='" << m + 30 << "' y2='" << ly - 4
      << "' stroke='" << p.colour << "' stroke-width='3'" << (none ? " stroke-dasharray='3 3'" : "")
      << "/>\n<text x='" << m + 38 << "' y='" << ly << "'>" << p.label
      << (none ? " (no solution)" : "") << "</text>\n";
    ly += 22;
  }
  s << "</svg>\n";
  return s.str();
}

void ArmPicture::write(const std::string& path) const {
  const std::string doc = svg();
  util::AtomicFileWriter::write(path, [&](std::ostream& out) { out << doc; });
}

}  // namespace ompl_deform::cli
