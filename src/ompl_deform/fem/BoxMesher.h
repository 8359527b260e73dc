#pragma once
#include <Eigen/Core>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Regular grid of cubes over an axis-aligned box, 5 tets per cube (thesis 4.1.2).

    Neighboring cubes use mirrored decompositions so that shared faces are split along the
    same diagonal and the mesh is conforming. */
class BoxMesher {
 public:
  /** \brief Most cubes a mesh may have in all (5 tets each); more throws FemError. */
  static constexpr int kMaxCells = 1000000;
  /** \brief Mesh a box of extent \p size with \p cells cubes per axis, centred at \p center. */
  static TetMesh mesh(const Eigen::Vector3d& size, const Eigen::Vector3i& cells,
                      const Eigen::Vector3d& center = Eigen::Vector3d::Zero());
  /** \brief The 5-tet split of the unit cube with corners numbered x + 2y + 4z; \p odd selects
      the mirrored split used on cells whose index sum is odd. */
  static const int (&cubeSplit(bool odd))[5][4];
};

}  // namespace ompl_deform::fem
