#include "ompl_deform/fem/VoxelMesher.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

namespace {

using Vec3 = Eigen::Vector3d;

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  double squaredDistance(const Vec3& p) const {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
  }
};

/** Bounding-volume hierarchy over the triangles of a surface mesh, answering "all crossings
    of a ray" and "closest surface point" queries.

    Hand-written on purpose: the fem library depends on Eigen only, and the Debian candidates
    (CGAL's AABB_tree, Embree, FCL) are heavy dependencies for two tiny queries on meshes of a
    few thousand triangles. Median split on the longest centroid axis, up to 4 triangles per
    leaf, built once per mesh call. */
class TriangleBvh {
 public:
  explicit TriangleBvh(const SurfaceMesh& m) : v_(m.vertices()), t_(m.triangles()) {
    order_.resize(t_.size());
    std::iota(order_.begin(), order_.end(), 0);
    centroid_.reserve(t_.size());
    for (const auto& t : t_) centroid_.push_back((v_[t[0]] + v_[t[1]] + v_[t[2]]) / 3.0);
    nodes_.reserve(2 * t_.size() + 1);
    if (!t_.empty()) {
      nodes_.emplace_back();
      fill(0, 0, static_cast<int>(t_.size()));
    }
  }

  /** Counts the crossings of the ray o + s d, s > 0. Returns false if the ray passes too close
      to an edge, a vertex or its own origin to be trusted. */
  bool cast(const Vec3& o, const Vec3& d, int& crossings, int& winding) const {
    crossings = 0;
    winding = 0;
    if (nodes_.empty()) return true;
    const Vec3 inv = d.cwiseInverse();
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!hitsBox(n.box, o, inv)) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i) {
          const auto& tri = t_[order_[i]];
          const Vec3 &a = v_[tri[0]], &b = v_[tri[1]], &c = v_[tri[2]];
          // Moeller-Trumbore with tolerance bands: hits within eps of an edge are ambiguous
          // (the ray might be counted by both neighbors or by neither).
          const Vec3 e1 = b - a, e2 = c - a;
          const Vec3 pv = d.cross(e2);
          const double det = e1.dot(pv);
          const double scale = e1.norm() * e2.norm();
          if (std::abs(det) <= 1e-12 * scale) continue;  // ray parallel to the triangle
          const double invDet = 1.0 / det;
          const Vec3 tv = o - a;
          const double u = tv.dot(pv) * invDet;
          const double eps = 1e-9;
          if (u < -eps || u > 1 + eps) continue;
          const Vec3 qv = tv.cross(e1);
          const double w = d.dot(qv) * invDet;
          if (w < -eps || u + w > 1 + eps) continue;
          const double s = e2.dot(qv) * invDet;
          const double len = std::sqrt(scale);
          if (s < -eps * len) continue;
          if (u < eps || w < eps || u + w > 1 - eps || s < eps * len) return false;
          ++crossings;
          winding += det < 0 ? 1 : -1;  // det < 0: d along the outward normal (leaving)
        }
      } else {
        if (top + 2 > 64) throw FemError("voxel mesher: BVH too deep");
        stack[top++] = n.left;
        stack[top++] = n.left + 1;
      }
    }
    return true;
  }

  /** Closest point on the surface to p. */
  Vec3 closest(const Vec3& p) const {
    Vec3 best = p;
    double bestD = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (n.box.squaredDistance(p) >= bestD) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i) {
          const auto& tri = t_[order_[i]];
          const Vec3 q = SurfaceMesh::closestOnTriangle(p, v_[tri[0]], v_[tri[1]], v_[tri[2]]);
          const double dd = (q - p).squaredNorm();
          if (dd < bestD) {
            bestD = dd;
            best = q;
          }
        }
      } else {
        // Visit the nearer child last so it is popped first.
        const int l = n.left, r = n.left + 1;
        const bool leftNear = nodes_[l].box.squaredDistance(p) <= nodes_[r].box.squaredDistance(p);
        stack[top++] = leftNear ? r : l;
        stack[top++] = leftNear ? l : r;
      }
    }
    return best;
  }

 private:
  struct Node {
    Aabb box;
    int left = -1;  // children at left and left + 1 (inner node)
    int first = 0;  // triangle range in order_ (leaf)
    int count = 0;
  };

  void fill(int id, int first, int count) {
    Aabb box, cbox;
    for (int i = first; i < first + count; ++i) {
      const auto& tri = t_[order_[i]];
      for (int k = 0; k < 3; ++k) box.grow(v_[tri[k]]);
      cbox.grow(centroid_[order_[i]]);
    }
    nodes_[id].box = box;
    const Vec3 ext = cbox.hi - cbox.lo;
    int axis = 0;
    ext.maxCoeff(&axis);
    if (count <= 4 || ext[axis] <= 0) {
      nodes_[id].first = first;
      nodes_[id].count = count;
      return;
    }
    const int mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](int a, int b) { return centroid_[a][axis] < centroid_[b][axis]; });
    // Children must be adjacent in nodes_, so both slots are allocated before either is filled.
    const int left = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[id].left = left;
    fill(left, first, mid - first);
    fill(left + 1, mid, first + count - mid);
  }

  static bool hitsBox(const Aabb& b, const Vec3& o, const Vec3& inv) {
    double tmin = 0.0, tmax = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double t1 = (b.lo[a] - o[a]) * inv[a], t2 = (b.hi[a] - o[a]) * inv[a];
      if (t1 > t2) std::swap(t1, t2);
      tmin = std::max(tmin, t1);
      tmax = std::min(tmax, t2);
    }
    // Slack so that triangles lying in a box face are not missed through rounding.
    return tmin <= tmax * (1 + 1e-12) + 1e-12;
  }

  const std::vector<Vec3>& v_;
  const std::vector<Triangle>& t_;
  std::vector<int> order_;
  std::vector<Vec3> centroid_;
  std::vector<Node> nodes_;
};

/** Majority vote over the rays; counts abstaining rays in \p ambiguous. */
bool voteInside(const TriangleBvh& bvh, const Vec3& p, const std::vector<Vec3>& dirs,
                InsideRule rule, long& ambiguous) {
  int in = 0, out = 0;
  for (const Vec3& d : dirs) {
    int crossings, winding;
    if (!bvh.cast(p, d, crossings, winding)) {
      ++ambiguous;
      continue;
    }
    const bool inside = rule == InsideRule::Parity ? (crossings % 2 == 1) : (winding != 0);
    (inside ? in : out)++;
  }
  return in > out;
}

}  // namespace

VoxelMesher::VoxelMesher(const VoxelMesherOptions& options) : options_(options) {
  const auto& o = options_;
  if (!(o.cellSize >= 0) || !std::isfinite(o.cellSize))
    throw FemError("voxel mesher: cellSize must be finite and >= 0");
  if (o.cellSize == 0 && o.cellsAlongLongestAxis < 1)
    throw FemError("voxel mesher: cellsAlongLongestAxis must be >= 1");
  if (o.numRays < 1 || o.numRays > 99) throw FemError("voxel mesher: numRays must lie in [1, 99]");
  if (o.smoothingIterations < 0) throw FemError("voxel mesher: smoothingIterations must be >= 0");
  if (!(o.smoothingFraction > 0 && o.smoothingFraction <= 1))
    throw FemError("voxel mesher: smoothingFraction must lie in (0, 1]");
  if (!(o.laplacianWeight >= 0 && o.laplacianWeight < 1))
    throw FemError("voxel mesher: laplacianWeight must lie in [0, 1)");
  if (!(o.minVolumeRatio > 0 && o.minVolumeRatio < 1))
    throw FemError("voxel mesher: minVolumeRatio must lie in (0, 1)");
  if (!(o.maxProjectionCells > 0)) throw FemError("voxel mesher: maxProjectionCells must be > 0");
}

std::vector<Eigen::Vector3d> VoxelMesher::rayDirections(int n) {
  // Fibonacci sphere, then a fixed rotation by irrational-looking angles so that no direction
  // lies in a coordinate plane (axis-aligned rays would run along grid-aligned mesh edges).
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(0.3183, Vec3::UnitZ()) * Eigen::AngleAxisd(0.7071, Vec3::UnitY()) *
       Eigen::AngleAxisd(0.5772, Vec3::UnitX()))
          .toRotationMatrix();
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> dirs;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i + 0.1234;
    Vec3 d = rot * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    for (int a = 0; a < 3; ++a)
      if (std::abs(d[a]) < 1e-3) d[a] = std::copysign(1e-3, d[a]);
    dirs.push_back(d.normalized());
  }
  return dirs;
}

std::vector<bool> VoxelMesher::classify(const SurfaceMesh& surface,
                                        const std::vector<Eigen::Vector3d>& points) const {
  const TriangleBvh bvh(surface);
  const auto dirs = rayDirections(options_.numRays);
  std::vector<bool> out(points.size());
  long ambiguous = 0;
  for (size_t i = 0; i < points.size(); ++i)
    out[i] = voteInside(bvh, points[i], dirs, options_.insideRule, ambiguous);
  return out;
}

TetMesh VoxelMesher::mesh(const SurfaceMesh& surface, VoxelMeshReport* reportOut) const {
  const std::string src = "voxel mesher (" + surface.source() + ")";
  if (surface.empty()) throw FemError(src + ": surface mesh has no triangles");
  VoxelMeshReport rep;
  const auto [lo, hi] = surface.bounds();
  const Vec3 ext = hi - lo;
  const double target =
      options_.cellSize > 0 ? options_.cellSize : ext.maxCoeff() / options_.cellsAlongLongestAxis;
  if (!(target > 0)) throw FemError(src + ": surface has zero extent");
  // Whole number of cells per axis so that the grid spans the bounding box exactly (flat
  // surfaces, e.g. a planar table cut, then coincide with a grid plane).
  Eigen::Vector3i n;
  Vec3 h;
  for (int a = 0; a < 3; ++a) {
    n[a] = std::max(1, static_cast<int>(std::lround(ext[a] / target)));
    h[a] = ext[a] / n[a] >= 0.5 * target ? ext[a] / n[a] : target;
  }
  if (static_cast<double>(n.x()) * n.y() * n.z() > 2.0e7)
    throw FemError(src + ": grid of more than 2e7 cells; choose a coarser resolution");
  const Vec3 origin = 0.5 * (lo + hi) - 0.5 * n.cast<double>().cwiseProduct(h);
  rep.cells = n;
  rep.cellSize = h;
  rep.origin = origin;
  rep.surfaceVolume = surface.signedVolume();

  // 1. Sign of every cell centre by majority vote of ray parities (or windings).
  const TriangleBvh bvh(surface);
  const auto dirs = rayDirections(options_.numRays);
  const int nx = n.x(), ny = n.y(), nz = n.z();
  auto cellId = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  std::vector<char> inside(static_cast<size_t>(nx) * ny * nz, 0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 c = origin + (Vec3(i, j, k) + Vec3::Constant(0.5)).cwiseProduct(h);
        inside[cellId(i, j, k)] =
            voteInside(bvh, c, dirs, options_.insideRule, rep.ambiguousRays) ? 1 : 0;
      }
  rep.insideCells = static_cast<int>(std::count(inside.begin(), inside.end(), 1));
  if (rep.insideCells == 0)
    throw FemError(src + ": no voxel centre is inside the surface at cell size " +
                   std::to_string(h.maxCoeff()) + "; increase the resolution");

  // 2. Face-connected components of the inside cells.
  std::vector<int> comp(inside.size(), -1);
  std::vector<int> compSize;
  std::vector<int> queue;
  for (int start = 0; start < static_cast<int>(inside.size()); ++start) {
    if (!inside[start] || comp[start] >= 0) continue;
    const int c = static_cast<int>(compSize.size());
    compSize.push_back(0);
    queue.assign(1, start);
    comp[start] = c;
    while (!queue.empty()) {
      const int id = queue.back();
      queue.pop_back();
      ++compSize[c];
      const int i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                            {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= nx || q[1] >= ny || q[2] >= nz) continue;
        const int qid = cellId(q[0], q[1], q[2]);
        if (inside[qid] && comp[qid] < 0) {
          comp[qid] = c;
          queue.push_back(qid);
        }
      }
    }
  }
  rep.components = static_cast<int>(compSize.size());
  int keepComp = -1;  // -1: all
  if (options_.largestComponentOnly && compSize.size() > 1) {
    keepComp =
        static_cast<int>(std::max_element(compSize.begin(), compSize.end()) - compSize.begin());
    rep.droppedCubes = rep.insideCells - compSize[keepComp];
  }

  // 3. Five tets per kept cube on shared grid nodes; unused grid nodes are never created.
  const int gx = nx + 1, gy = ny + 1;
  auto gridNode = [&](int i, int j, int k) { return i + gx * (j + gy * k); };
  std::vector<int> nodeIndex(static_cast<size_t>(gx) * gy * (nz + 1), -1);
  std::vector<int> keptCells;
  for (int id = 0; id < static_cast<int>(inside.size()); ++id)
    if (inside[id] && (keepComp < 0 || comp[id] == keepComp)) keptCells.push_back(id);
  // Number nodes in grid order so the numbering does not depend on the cell visiting order.
  for (int id : keptCells) {
    const int i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
    for (int c = 0; c < 8; ++c)
      nodeIndex[gridNode(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))] = 0;
  }
  std::vector<Vec3> nodes;
  for (int g = 0; g < static_cast<int>(nodeIndex.size()); ++g)
    if (nodeIndex[g] == 0) {
      nodeIndex[g] = static_cast<int>(nodes.size());
      const int i = g % gx, j = (g / gx) % gy, k = g / (gx * gy);
      nodes.push_back(origin + Vec3(i, j, k).cwiseProduct(h));
    }
  std::vector<Tet> tets;
  tets.reserve(5 * keptCells.size());
  for (int id : keptCells) {
    const int i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
    int corner[8];
    for (int c = 0; c < 8; ++c)
      corner[c] = nodeIndex[gridNode(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2))];
    for (const auto& t : BoxMesher::cubeSplit((i + j + k) % 2 == 1)) {
      Tet tet{corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
      if (signedTetVolume(nodes[tet[0]], nodes[tet[1]], nodes[tet[2]], nodes[tet[3]]) < 0)
        std::swap(tet[2], tet[3]);
      tets.push_back(tet);
    }
  }
  rep.keptCubes = static_cast<int>(keptCells.size());
  rep.tets = static_cast<int>(tets.size());
  rep.nodes = static_cast<int>(nodes.size());
  rep.voxelVolume = rep.keptCubes * h.prod();

  TetMesh voxels(nodes, tets, false, src);
  if (options_.smoothingIterations == 0) {
    rep.volume = voxels.volume();
    if (reportOut) *reportOut = rep;
    return voxels;
  }

  // 4. Smoothing: pull boundary nodes towards the surface, never letting a tet collapse.
  const auto& boundary = voxels.surfaceNodes();
  std::vector<std::vector<int>> incident(nodes.size());
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
    for (int v : tets[t]) incident[v].push_back(t);
  std::vector<std::vector<int>> neighbors(nodes.size());
  for (const auto& tri : voxels.surface())
    for (int a = 0; a < 3; ++a) {
      neighbors[tri[a]].push_back(tri[(a + 1) % 3]);
      neighbors[tri[a]].push_back(tri[(a + 2) % 3]);
    }
  for (auto& nb : neighbors) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  std::vector<double> restVol(tets.size());
  for (size_t t = 0; t < tets.size(); ++t) restVol[t] = voxels.tetVolume(static_cast<int>(t));
  const double maxDist = options_.maxProjectionCells * h.maxCoeff();
  auto acceptable = [&](int v) {
    for (int t : incident[v]) {
      const Tet& q = tets[t];
      if (signedTetVolume(nodes[q[0]], nodes[q[1]], nodes[q[2]], nodes[q[3]]) <
          options_.minVolumeRatio * restVol[t])
        return false;
    }
    return true;
  };
  std::vector<char> moved(nodes.size(), 0);
  for (int it = 0; it < options_.smoothingIterations; ++it)
    for (int v : boundary) {
      const Vec3 old = nodes[v];
      Vec3 p = old;
      if (options_.laplacianWeight > 0 && !neighbors[v].empty()) {
        Vec3 mean = Vec3::Zero();
        for (int u : neighbors[v]) mean += nodes[u];
        mean /= static_cast<double>(neighbors[v].size());
        p = (1 - options_.laplacianWeight) * p + options_.laplacianWeight * mean;
      }
      const Vec3 c = bvh.closest(p);
      if ((c - p).norm() > maxDist) continue;
      const Vec3 step = (p - old) + options_.smoothingFraction * (c - p);
      bool ok = false;
      for (double s = 1.0; s >= 0.25 && !ok; s *= 0.5) {
        nodes[v] = old + s * step;
        ok = acceptable(v);
      }
      if (!ok) {
        nodes[v] = old;
        ++rep.rejectedMoves;
      } else if (step.squaredNorm() > 0) {
        moved[v] = 1;
      }
    }
  rep.smoothedNodes = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  for (int v : boundary)
    rep.maxSurfaceDistance =
        std::max(rep.maxSurfaceDistance, (bvh.closest(nodes[v]) - nodes[v]).norm());
  TetMesh smoothed(std::move(nodes), std::move(tets), false, src);
  rep.volume = smoothed.volume();
  if (reportOut) *reportOut = rep;
  return smoothed;
}

}  // namespace ompl_deform::fem
