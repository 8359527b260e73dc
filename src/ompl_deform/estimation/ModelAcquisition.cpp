#include "ompl_deform/estimation/ModelAcquisition.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/PointIndex.h"
#include "ompl_deform/estimation/TrimmedIcp.h"

namespace ompl_deform::estimation {

namespace {

// Triangulation of an image; used[k] is set for every pixel k in a triangle.
fem::SurfaceMesh triangulateImage(const DepthImage& image, double maxEdge, double minZ,
                                  std::vector<char>& used) {
  const int W = image.width(), H = image.height();
  std::vector<Eigen::Vector3d> world(static_cast<size_t>(W) * H);
  std::vector<char> valid(world.size(), 0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const size_t k = static_cast<size_t>(v) * W + u;
      if (image.depth(u, v) <= 0) continue;
      world[k] = image.pose() * image.cameraPoint(u, v);
      valid[k] = world[k].z() >= minZ;
    }
  const double max2 = maxEdge * maxEdge;
  auto close = [&](size_t a, size_t b) { return (world[a] - world[b]).squaredNorm() < max2; };
  std::vector<int> index(world.size(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<fem::Triangle> triangles;
  auto vertex = [&](size_t k) {
    if (index[k] < 0) {
      index[k] = static_cast<int>(vertices.size());
      vertices.push_back(world[k]);
    }
    return index[k];
  };
  auto add = [&](size_t a, size_t b, size_t c) {
    if (!valid[a] || !valid[b] || !valid[c] || !close(a, b) || !close(b, c) || !close(c, a)) return;
    triangles.push_back({vertex(a), vertex(b), vertex(c)});
  };
  for (int v = 0; v + 1 < H; ++v)
    for (int u = 0; u + 1 < W; ++u) {
      const size_t a = static_cast<size_t>(v) * W + u, c = a + 1, b = a + W, d = b + 1;
      add(a, b, c);  // (u, v), (u, v + 1), (u + 1, v): faces the camera
      add(c, b, d);
    }
  used.assign(world.size(), 0);
  for (size_t k = 0; k < world.size(); ++k) used[k] = index[k] >= 0;
  return fem::SurfaceMesh(std::move(vertices), std::move(triangles), image.source());
}

// One registered scan: its cleaned depths and corrected pose.
struct Fused {
  std::vector<double> depth;
  std::vector<char> table;  // pixel sees the support plane
  Eigen::Isometry3d worldToCamera;
};

// Closed boundary of the inside cells of an nx x ny x nz grid at origin with cell size h.
fem::SurfaceMesh boundary(const std::vector<char>& inside, const Eigen::Vector3i& n,
                          const Eigen::Vector3d& origin, double h) {
  auto at = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= n.x() || j >= n.y() || k >= n.z()) return false;
    return inside[(static_cast<size_t>(k) * n.y() + j) * n.x() + i] != 0;
  };
  std::vector<int> node(static_cast<size_t>(n.x() + 1) * (n.y() + 1) * (n.z() + 1), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<fem::Triangle> triangles;
  auto vertex = [&](int i, int j, int k) {
    int& id = node[(static_cast<size_t>(k) * (n.y() + 1) + j) * (n.x() + 1) + i];
    if (id < 0) {
      id = static_cast<int>(vertices.size());
      vertices.push_back(origin + h * Eigen::Vector3d(i, j, k));
    }
    return id;
  };
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        if (!at(i, j, k)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            Eigen::Vector3i c(i, j, k);
            c[axis] += side ? 1 : -1;
            if (at(c.x(), c.y(), c.z())) continue;
            // The face's four corners, counter-clockwise seen from outside.
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            std::array<Eigen::Vector3i, 4> q;
            for (int m = 0; m < 4; ++m) {
              q[m] = Eigen::Vector3i(i, j, k);
              q[m][axis] += side;
              q[m][a1] += (m == 1 || m == 2);
              q[m][a2] += (m >= 2);
            }
            if (!side) std::swap(q[1], q[3]);
            std::array<int, 4> id;
            for (int m = 0; m < 4; ++m) id[m] = vertex(q[m].x(), q[m].y(), q[m].z());
            triangles.push_back({id[0], id[1], id[2]});
            triangles.push_back({id[0], id[2], id[3]});
          }
      }
  return fem::SurfaceMesh(std::move(vertices), std::move(triangles), "fused scans");
}

// Rigid transform that moves the support plane seen in \p image (the points within \p band of
// z = tableZ under its pose) onto z = tableZ: a least-squares plane refit twice on the points
// near it. Identity if fewer than 100 points are near the table.
Eigen::Isometry3d supportPlaneCorrection(const DepthImage& image, double tableZ, double band) {
  std::vector<Eigen::Vector3d> near;
  for (const auto& p : image.points())
    if (std::abs(p.z() - tableZ) < band) near.push_back(p);
  Eigen::Vector3d centre(0, 0, tableZ), normal = Eigen::Vector3d::UnitZ();
  for (double keep : {band, 0.5 * band, 0.25 * band}) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& p : near)
      if (std::abs((p - centre).dot(normal)) < keep) {
        mean += p;
        ++n;
      }
    if (n < 100) return Eigen::Isometry3d::Identity();
    mean /= n;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : near)
      if (std::abs((p - centre).dot(normal)) < keep) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    normal = eig.eigenvectors().col(0);
    if (normal.z() < 0) normal = -normal;
    centre = mean;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(normal, Eigen::Vector3d::UnitZ()).matrix();
  T.translation() = Eigen::Vector3d(centre.x(), centre.y(), tableZ) - T.linear() * centre;
  return T;
}

}  // namespace

ModelAcquisition::ModelAcquisition(const Options& o) : options_(o) {
  if (!(o.maxEdge > 0) || !(o.cellSize > 0) || !(o.truncation > 0) || !(o.tableMargin >= 0) ||
      !std::isfinite(o.tableZ) || !std::isfinite(o.maxEdge) || !std::isfinite(o.truncation))
    throw EstimationError(
        "model acquisition: maxEdge, cellSize and truncation must be > 0, tableMargin >= 0 "
        "and tableZ finite");
  if (!(o.trimRatio > 0 && o.trimRatio <= 1) || o.icpIterations < 1 || o.smoothingIterations < 0)
    throw EstimationError(
        "model acquisition: trimRatio must lie in (0, 1], icpIterations >= 1, "
        "smoothingIterations >= 0");
}

fem::SurfaceMesh ModelAcquisition::triangulate(const DepthImage& image, double maxEdge,
                                               double minZ) {
  std::vector<char> used;
  return triangulateImage(image, maxEdge, minZ, used);
}

DepthCamera::Options ModelAcquisition::ScanSetup::defaultCamera() {
  DepthCamera::Options o;
  o.width = 320;
  o.height = 240;
  o.fx = o.fy = 300;
  o.cx = 160;
  o.cy = 120;
  return o;
}

std::vector<DepthImage> ModelAcquisition::simulateScans(const fem::SurfaceMesh& object,
                                                        const ScanSetup& setup,
                                                        std::vector<Eigen::Isometry3d>* truePoses) {
  if (setup.views < 0 || (setup.views == 0 && !setup.topView))
    throw EstimationError("scan simulation: need at least one view");
  const auto [lo, hi] = object.bounds();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  fem::SurfaceMesh scene = object;
  if (setup.table) {
    // A 2 m square of 5 cm tiles: DepthCamera drops triangles reaching behind the camera, so
    // the table is tiled finely enough for the visible part to be rendered.
    const int n = 40;
    const double size = 2.0, tile = size / n;
    std::vector<Eigen::Vector3d> v;
    std::vector<fem::Triangle> t;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        v.emplace_back(centre.x() - size / 2 + i * tile, centre.y() - size / 2 + j * tile,
                       setup.tableZ);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        t.push_back({a, b, d});
        t.push_back({a, d, c});
      }
    scene.append(fem::SurfaceMesh(std::move(v), std::move(t), "table"));
  }
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < setup.views; ++k) {
    const double a = 2 * M_PI * k / setup.views;
    const Eigen::Vector3d eye = centre + Eigen::Vector3d(setup.radius * std::cos(a),
                                                         setup.radius * std::sin(a), setup.height);
    poses.push_back(DepthCamera::lookAt(eye, centre));
  }
  if (setup.topView)
    poses.push_back(DepthCamera::lookAt(centre + Eigen::Vector3d(0, 0, setup.radius + setup.height),
                                        centre, Eigen::Vector3d::UnitY()));
  std::mt19937_64 rng(setup.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<DepthImage> out;
  for (size_t k = 0; k < poses.size(); ++k) {
    DepthCamera::Options o = setup.camera;
    o.seed = setup.camera.seed + k;
    const DepthImage truth = DepthCamera(o, poses[k]).image(scene);
    const Eigen::Vector3d rot(normal(rng), normal(rng), normal(rng));
    const Eigen::Vector3d shift(normal(rng), normal(rng), normal(rng));
    Eigen::Isometry3d noise = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d w = setup.poseSigmaRotation * rot;
    if (w.norm() > 0)
      noise.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    noise.translation() = setup.poseSigmaTranslation * shift;
    out.emplace_back(o, noise * poses[k], truth.depths(),
                     "simulated scan " + std::to_string(k + 1));
  }
  if (truePoses) *truePoses = poses;
  return out;
}

ModelAcquisition::Result ModelAcquisition::acquire(const std::vector<DepthImage>& scans,
                                                   const Progress& progress) const {
  const Options& o = options_;
  if (scans.empty()) throw EstimationError("model acquisition: no scans");
  Result result;
  std::vector<Fused> fused;
  std::vector<Eigen::Vector3d> model;  // registered points of the scans so far
  TrimmedIcp::Options io;
  io.trimRatio = o.trimRatio;
  io.maxIterations = o.icpIterations;
  const TrimmedIcp icp(io);
  for (size_t s = 0; s < scans.size(); ++s) {
    // The support plane first corrects the pose's tilt and height, then ICP the rest.
    const Eigen::Isometry3d plane = supportPlaneCorrection(scans[s], o.tableZ, o.tableBand);
    const DepthImage scan(scans[s].intrinsics(), plane * scans[s].pose(), scans[s].depths(),
                          scans[s].source());
    std::vector<char> used;
    fem::SurfaceMesh surface = triangulateImage(scan, o.maxEdge, o.tableZ + o.tableMargin, used);
    ScanReport report;
    report.triangles = surface.numTriangles();
    std::vector<Eigen::Vector3d> points;
    for (int t = 0; t < surface.numVertices(); ++t) points.push_back(surface.vertices()[t]);
    report.points = static_cast<int>(points.size());
    if (points.size() < 3)
      throw EstimationError(scan.source() + ": keeps " + std::to_string(points.size()) +
                            " points above the table after triangulation (need 3)");
    if (s > 0 && o.registerScans) {
      const PointIndex target(model);
      const TrimmedIcp::Result r = icp.align(points, target);
      report.correction = r.transform;
      report.icpMse = r.trimmedMse;
      report.icpIterations = r.iterations;
    }
    for (auto& p : points) p = report.correction * p;
    report.correction = report.correction * plane;
    model.insert(model.end(), points.begin(), points.end());
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : surface.vertices())
      moved.push_back(report.correction * plane.inverse() * p);
    result.scanSurface.append(fem::SurfaceMesh(moved, surface.triangles(), scan.source()));
    Fused f;
    // Carving sees through the table too; only isolated pixels off the table are dropped.
    f.depth = scan.depths();
    f.table.assign(f.depth.size(), 0);
    for (int v = 0; v < scan.height(); ++v)
      for (int u = 0; u < scan.width(); ++u) {
        const size_t k = static_cast<size_t>(v) * scan.width() + u;
        if (f.depth[k] == 0) continue;
        const double z = (report.correction * scans[s].pose() * scan.cameraPoint(u, v)).z();
        f.table[k] = z < o.tableZ + o.tableMargin;
        if (!used[k] && !f.table[k]) f.depth[k] = 0;
      }
    f.worldToCamera = (report.correction * scans[s].pose()).inverse();
    fused.push_back(std::move(f));
    result.scans.push_back(report);
    if (progress) progress("registration", static_cast<int>(s + 1), static_cast<int>(scans.size()));
  }

  // Fusion grid over the registered points (robust bounds: stray points, e.g. table pixels
  // above the margin, are ignored), from the table up.
  Eigen::Vector3d lo, hi;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> x(model.size());
    for (size_t i = 0; i < model.size(); ++i) x[i] = model[i][a];
    const size_t cut = x.size() / 500;
    std::nth_element(x.begin(), x.begin() + cut, x.end());
    lo[a] = x[cut];
    std::nth_element(x.begin(), x.end() - 1 - cut, x.end());
    hi[a] = x[x.size() - 1 - cut];
  }
  const double h = o.cellSize;
  lo -= Eigen::Vector3d::Constant(3 * h);
  hi += Eigen::Vector3d::Constant(3 * h);
  lo.z() = o.tableZ;
  Eigen::Vector3i n;
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / h)));
  if (static_cast<double>(n.x()) * n.y() * n.z() > 5e7)
    throw EstimationError(
        "model acquisition: the fusion grid would hold more than 5e7 cells "
        "(raise the cell size)");
  std::vector<char> inside(static_cast<size_t>(n.x()) * n.y() * n.z(), 0);
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const Eigen::Vector3d x = lo + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        bool free = false, seen = false;
        double sdf = 0;
        int observed = 0;
        for (size_t s = 0; s < fused.size() && !free; ++s) {
          const DepthCamera::Options& c = scans[s].intrinsics();
          const Eigen::Vector3d p = fused[s].worldToCamera * x;
          if (p.z() <= 0) continue;
          const double px = c.fx * p.x() / p.z() + c.cx, py = c.fy * p.y() / p.z() + c.cy;
          if (!(px >= 0 && py >= 0 && px < c.width && py < c.height)) continue;
          const int u = static_cast<int>(px), v = static_cast<int>(py);
          const double d = fused[s].depth[static_cast<size_t>(v) * c.width + u];
          if (d == 0) {
            // Free only if the whole 3 x 3 neighbourhood saw nothing (not a silhouette edge).
            bool empty = true;
            for (int dv = -1; dv <= 1 && empty; ++dv)
              for (int du = -1; du <= 1 && empty; ++du) {
                const int uu = u + du, vv = v + dv;
                if (uu < 0 || vv < 0 || uu >= c.width || vv >= c.height) continue;
                empty = fused[s].depth[static_cast<size_t>(vv) * c.width + uu] == 0;
              }
            free = empty;
            continue;
          }
          seen = true;
          const double diff = d - p.z();
          // In front of the table (not behind an object point): open space.
          if (diff > o.truncation ||
              (diff >= -o.truncation && fused[s].table[static_cast<size_t>(v) * c.width + u])) {
            free = true;
          } else if (diff >= -o.truncation) {
            sdf += diff;
            ++observed;
          }
        }
        inside[(static_cast<size_t>(k) * n.y() + j) * n.x() + i] =
            seen && !free && (observed == 0 || sdf < 0);
      }
    if (progress) progress("fusion", k + 1, n.z());
  }
  if (std::none_of(inside.begin(), inside.end(), [](char c) { return c != 0; }))
    throw EstimationError("model acquisition: no voxel is inside the fused scans");
  result.closedSurface = boundary(inside, n, lo, h);
  fem::VoxelMesherOptions vo;
  vo.cellSize = h;
  vo.largestComponentOnly = true;
  vo.smoothingIterations = o.smoothingIterations;
  const fem::VoxelMesher mesher(vo);
  result.mesh = std::make_shared<const fem::TetMesh>(
      asEstimationError([&] { return mesher.mesh(result.closedSurface, &result.voxels); }));
  if (progress) progress("meshing", 1, 1);
  return result;
}

}  // namespace ompl_deform::estimation
