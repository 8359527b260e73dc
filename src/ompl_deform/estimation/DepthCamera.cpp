#include "ompl_deform/estimation/DepthCamera.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "ompl_deform/estimation/DepthImage.h"
#include "ompl_deform/estimation/EstimationError.h"

namespace ompl_deform::estimation {

DepthCamera::DepthCamera(const Options& o, const Eigen::Isometry3d& cameraToWorld)
    : options_(o), pose_(cameraToWorld) {
  if (o.width < 1 || o.height < 1 || o.width > 10000 || o.height > 10000)
    throw EstimationError("depth camera: image size must lie in [1, 10000]");
  if (!(o.fx > 0 && o.fy > 0) || !std::isfinite(o.cx) || !std::isfinite(o.cy))
    throw EstimationError("depth camera: focal lengths must be > 0, principal point finite");
  if (!(o.minRange > 0 && o.minRange < o.maxRange) || !std::isfinite(o.maxRange))
    throw EstimationError("depth camera: need 0 < minRange < maxRange < infinity");
  if (!(o.depthSigma >= 0)) throw EstimationError("depth camera: depthSigma must be >= 0");
  if (!pose_.matrix().allFinite()) throw EstimationError("depth camera: pose is not finite");
}

Eigen::Isometry3d DepthCamera::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                      const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

namespace {

/** Rasterises the camera-frame triangle (a, b, c), all in front of the camera, into \p depth
    with a z-buffer; depth is interpolated as 1/z (perspective correct). */
void rasterise(const DepthCamera::Options& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
               const Eigen::Vector3d& c, std::vector<double>& depth) {
  const int W = o.width, H = o.height;
  const Eigen::Vector2d pa(o.fx * a.x() / a.z() + o.cx, o.fy * a.y() / a.z() + o.cy);
  const Eigen::Vector2d pb(o.fx * b.x() / b.z() + o.cx, o.fy * b.y() / b.z() + o.cy);
  const Eigen::Vector2d pc(o.fx * c.x() / c.z() + o.cx, o.fy * c.y() / c.z() + o.cy);
  const double area = (pb - pa).x() * (pc - pa).y() - (pb - pa).y() * (pc - pa).x();
  if (!(std::abs(area) >= 1e-12)) return;
  const auto lo = [](double p) { return std::floor(std::clamp(p, -1.0, 1e5)); };
  const auto hi = [](double p) { return std::ceil(std::clamp(p, -1.0, 1e5)); };
  const int u0 = std::max(0, static_cast<int>(lo(std::min({pa.x(), pb.x(), pc.x()}))));
  const int u1 = std::min(W - 1, static_cast<int>(hi(std::max({pa.x(), pb.x(), pc.x()}))));
  const int v0 = std::max(0, static_cast<int>(lo(std::min({pa.y(), pb.y(), pc.y()}))));
  const int v1 = std::min(H - 1, static_cast<int>(hi(std::max({pa.y(), pb.y(), pc.y()}))));
  auto edge = [](const Eigen::Vector2d& s, const Eigen::Vector2d& e, const Eigen::Vector2d& q) {
    return (e - s).x() * (q - s).y() - (e - s).y() * (q - s).x();
  };
  for (int y = v0; y <= v1; ++y)
    for (int x = u0; x <= u1; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const double wa = edge(pb, pc, p) / area, wb = edge(pc, pa, p) / area,
                   wc = edge(pa, pb, p) / area;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = 1.0 / (wa / a.z() + wb / b.z() + wc / c.z());
      double& d = depth[static_cast<size_t>(y) * W + x];
      d = std::min(d, z);
    }
}

/** The part of triangle (a, b, c) with z >= \p nearZ (Sutherland-Hodgman against one plane):
    0, 3 or 4 vertices in order. */
std::vector<Eigen::Vector3d> clipNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c, double nearZ) {
  const Eigen::Vector3d tri[3] = {a, b, c};
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d &p = tri[i], &q = tri[(i + 1) % 3];
    const bool pIn = p.z() >= nearZ, qIn = q.z() >= nearZ;
    if (pIn) out.push_back(p);
    if (pIn != qIn) out.push_back(p + (q - p) * ((nearZ - p.z()) / (q.z() - p.z())));
  }
  return out;
}

}  // namespace

std::vector<double> DepthCamera::depthImage(const fem::SurfaceMesh& mesh) const {
  const Options& o = options_;
  std::vector<double> depth(static_cast<size_t>(o.width) * o.height, INFINITY);
  const Eigen::Isometry3d worldToCamera = pose_.inverse();
  std::vector<Eigen::Vector3d> v(mesh.vertices().size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = worldToCamera * mesh.vertices()[i];
  // Triangles are clipped just in front of the camera, so a surface that passes behind it still
  // shows its visible part; parts nearer than minRange occlude and read 0, as on a sensor.
  const double nearZ = 1e-3 * o.minRange;
  for (const fem::Triangle& t : mesh.triangles()) {
    const Eigen::Vector3d &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    if (a.z() >= nearZ && b.z() >= nearZ && c.z() >= nearZ) {
      rasterise(o, a, b, c, depth);
      continue;
    }
    const std::vector<Eigen::Vector3d> poly = clipNear(a, b, c, nearZ);
    for (size_t k = 2; k < poly.size(); ++k) rasterise(o, poly[0], poly[k - 1], poly[k], depth);
  }
  for (double& d : depth)
    if (!(d >= o.minRange && d <= o.maxRange)) d = 0;
  return depth;
}

DepthImage DepthCamera::image(const fem::SurfaceMesh& mesh) const {
  std::vector<double> depth = depthImage(mesh);
  std::mt19937_64 rng(options_.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  if (options_.depthSigma > 0)
    for (double& z : depth)
      if (z != 0) z = std::max(0.0, z + options_.depthSigma * normal(rng));
  return DepthImage(options_, pose_, std::move(depth), "simulated depth image");
}

std::vector<Eigen::Vector3d> DepthCamera::pointCloud(const fem::SurfaceMesh& mesh) const {
  return image(mesh).points();
}

}  // namespace ompl_deform::estimation
