#pragma once
#include <string>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Reads tetrahedral meshes from Gmsh ASCII .msh files, format 2.x (2.2) and 4.1.

    Only 4-node tetrahedra (element type 4) are read; all other elements (points, lines,
    triangles, quadratic tets, ...) and all other sections ($PhysicalNames, $Entities,
    $NodeData, ...) are skipped. Node tags may be arbitrary and non-contiguous: nodes are
    renumbered 0..n-1 in the order they appear in the file, and nodes used by no
    tetrahedron (e.g. of point or surface-only entities) are dropped, so every node of the
    result belongs to a tet. Binary files and format 4.0 / 3.0 are rejected with a clear error.

    Every error throws FemError "<file>:<line>: <message>". Geometric validation (degenerate
    tets) is done by TetMesh with the file path as source; inverted tets are re-oriented. */
class GmshReader {
 public:
  /** \brief Read the tetrahedra of the .msh file \p path. */
  static TetMesh read(const std::string& path);
};

}  // namespace ompl_deform::fem
