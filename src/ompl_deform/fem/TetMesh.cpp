#include "ompl_deform/fem/TetMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

double signedTetVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

TetMesh::TetMesh(std::vector<Eigen::Vector3d> nodes, std::vector<Tet> tets, bool fixOrientation,
                 const std::string& source)
    : nodes_(std::move(nodes)), tets_(std::move(tets)) {
  validate(fixOrientation, source);
  buildSurface();
}

void TetMesh::validate(bool fixOrientation, const std::string& source) {
  if (nodes_.empty()) throw FemError(source + ": mesh has no nodes");
  if (tets_.empty()) throw FemError(source + ": mesh has no tetrahedra");
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (!nodes_[i].allFinite()) {
      std::ostringstream s;
      s << source << ": node " << i << " has a non-finite coordinate";
      throw FemError(s.str());
    }
  const int n = numNodes();
  for (size_t t = 0; t < tets_.size(); ++t) {
    Tet& tet = tets_[t];
    for (int k = 0; k < 4; ++k)
      if (tet[k] < 0 || tet[k] >= n) {
        std::ostringstream s;
        s << source << ": tet " << t << " references node " << tet[k] << " outside [0, " << n
          << ")";
        throw FemError(s.str());
      }
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (tet[a] == tet[b]) {
          std::ostringstream s;
          s << source << ": tet " << t << " repeats node " << tet[a];
          throw FemError(s.str());
        }
    const auto& p = nodes_;
    double vol = signedTetVolume(p[tet[0]], p[tet[1]], p[tet[2]], p[tet[3]]);
    double maxEdge = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) maxEdge = std::max(maxEdge, (p[tet[a]] - p[tet[b]]).norm());
    // A tet is degenerate when its volume is negligible against the cube of its longest edge.
    if (std::abs(vol) <= 1e-10 * maxEdge * maxEdge * maxEdge) {
      std::ostringstream s;
      s << source << ": tet " << t << " is degenerate (volume " << vol << ")";
      throw FemError(s.str());
    }
    if (vol < 0) {
      if (!fixOrientation) {
        std::ostringstream s;
        s << source << ": tet " << t << " is inverted (negative volume " << vol << ")";
        throw FemError(s.str());
      }
      std::swap(tet[2], tet[3]);
      ++flipped_;
    }
  }
}

void TetMesh::buildSurface() {
  // Faces of a positively oriented tet (a,b,c,d) with outward normals.
  static const int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, Triangle>> faces;
  for (const Tet& tet : tets_)
    for (const auto& f : kFaces) {
      Triangle tri{tet[f[0]], tet[f[1]], tet[f[2]]};
      std::array<int, 3> key = tri;
      std::sort(key.begin(), key.end());
      auto it = faces.find(key);
      if (it == faces.end())
        faces.emplace(key, std::make_pair(1, tri));
      else
        ++it->second.first;
    }
  std::vector<char> onSurface(nodes_.size(), 0);
  for (const auto& [key, entry] : faces)
    if (entry.first == 1) {
      surface_.push_back(entry.second);
      for (int v : entry.second) onSurface[v] = 1;
    }
  for (int i = 0; i < numNodes(); ++i)
    if (onSurface[i]) surfaceNodes_.push_back(i);
}

double TetMesh::tetVolume(int t) const {
  const Tet& tet = tets_.at(t);
  return signedTetVolume(nodes_[tet[0]], nodes_[tet[1]], nodes_[tet[2]], nodes_[tet[3]]);
}

double TetMesh::volume() const {
  double v = 0.0;
  for (int t = 0; t < numTets(); ++t) v += tetVolume(t);
  return v;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> TetMesh::bounds() const {
  Eigen::Vector3d lo = nodes_[0], hi = nodes_[0];
  for (const auto& p : nodes_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

}  // namespace ompl_deform::fem
