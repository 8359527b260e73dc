#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Writes a tet mesh as a VTK unstructured grid for ParaView/VisIt.

    The format follows the extension of the path (case-insensitive): ".vtu" writes the XML
    format (ASCII data arrays), ".vtk" the legacy format (version 3.0, ASCII); anything else
    is an error. Cells are VTK_TETRA (type 10) with the mesh's node order.

    Points are the deformed positions, rest + displacement (the rest positions when no
    displacement is given), so ParaView shows the deformed shape directly; the point array
    "displacement" (3 components) allows warping back to the rest shape (Warp By Vector with
    scale -1). The optional cell array "energy" holds one double per tet. Values are written
    with 17 significant digits. The file is written atomically ("<path>.tmp" then rename). */
class VtkWriter {
 public:
  /** \brief Write \p mesh to \p path. \p displacement (one vector per node) and \p energy
      (one value per tet) are optional (nullptr). Throws FemError naming the file if a size
      does not match, a value is not finite, the extension is unknown or writing fails. */
  static void write(const std::string& path, const TetMesh& mesh,
                    const std::vector<Eigen::Vector3d>* displacement = nullptr,
                    const std::vector<double>* energy = nullptr);
};

}  // namespace ompl_deform::fem
