#include "ompl_deform/fem/BoxMesher.h"

#include <cmath>
#include <sstream>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

namespace {
// Corners numbered x + 2y + 4z. The even split keeps the odd-sum corners {1,2,4,7} as the
// central tet; the odd split keeps {0,3,5,6}.
const int kEven[5][4] = {{1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 7, 2}, {5, 1, 4, 7}, {6, 2, 7, 4}};
const int kOdd[5][4] = {{0, 3, 5, 6}, {1, 0, 5, 3}, {2, 0, 3, 6}, {4, 0, 6, 5}, {7, 3, 6, 5}};
}  // namespace

const int (&BoxMesher::cubeSplit(bool odd))[5][4] { return odd ? kOdd : kEven; }

TetMesh BoxMesher::mesh(const Eigen::Vector3d& size, const Eigen::Vector3i& cells,
                        const Eigen::Vector3d& center) {
  if (!size.allFinite() || (size.array() <= 0).any()) {
    std::ostringstream s;
    s << "box mesher: size (" << size.transpose() << ") must be finite and positive";
    throw FemError(s.str());
  }
  if ((cells.array() < 1).any()) throw FemError("box mesher: cells per axis must be >= 1");
  if (cells.cast<double>().prod() > kMaxCells) {
    std::ostringstream s;
    s << "box mesher: " << cells.x() << " x " << cells.y() << " x " << cells.z()
      << " cells, at most " << kMaxCells << " in all";
    throw FemError(s.str());
  }
  const int nx = cells.x() + 1, ny = cells.y() + 1, nz = cells.z() + 1;
  const Eigen::Vector3d lo = center - 0.5 * size;
  const Eigen::Vector3d h = size.cwiseQuotient(cells.cast<double>());
  std::vector<Eigen::Vector3d> nodes;
  nodes.reserve(static_cast<size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) nodes.push_back(lo + Eigen::Vector3d(i, j, k).cwiseProduct(h));
  auto id = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  std::vector<Tet> tets;
  tets.reserve(5 * static_cast<size_t>(cells.prod()));
  for (int k = 0; k < cells.z(); ++k)
    for (int j = 0; j < cells.y(); ++j)
      for (int i = 0; i < cells.x(); ++i) {
        int corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
        for (const auto& t : cubeSplit((i + j + k) % 2 == 1)) {
          Tet tet{corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]};
          if (signedTetVolume(nodes[tet[0]], nodes[tet[1]], nodes[tet[2]], nodes[tet[3]]) < 0)
            std::swap(tet[2], tet[3]);
          tets.push_back(tet);
        }
      }
  return TetMesh(std::move(nodes), std::move(tets), false, "box mesher");
}

}  // namespace ompl_deform::fem
