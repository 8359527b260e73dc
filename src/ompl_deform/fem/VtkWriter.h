#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Writes a tet mesh as a VTK unstructured grid for ParaView/VisIt.

    The format follows the extension of the path (case-insensitive): ".vtu" writes the XML
    format, ".vtk" the legacy format (version 3.0); anything else is an error. Cells are
    VTK_TETRA (type 10) with the mesh's node order.

    Points are the DEFORMED positions, rest + displacement (the rest positions when no
    displacement is given), so ParaView shows the deformed shape directly; the point array
    "displacement" (3 components) warps back to the rest shape with Warp By Vector at scale
    -1 (do not warp by +1: that would apply the displacement twice). The optional cell array
    "energy" holds one double per tet.

    Encoding::Ascii writes text with 17 significant digits. Encoding::Binary writes the same
    values bit-exactly in about half the size: in .vtu as raw appended data
    (<AppendedData encoding="raw">, each array preceded by its UInt64 byte count,
    little-endian, header_type="UInt64"), in .vtk as the legacy BINARY format (big-endian).
    The file is written atomically (util::AtomicFileWriter: "<path>.tmp.<pid>" then rename). */
class VtkWriter {
 public:
  /** \brief How data arrays are stored. */
  enum class Encoding { Ascii, Binary };
  /** \brief Write \p mesh to \p path. \p displacement (one vector per node) and \p energy
      (one value per tet) are optional (nullptr). Throws FemError naming the file if a size
      does not match, a value is not finite, the extension is unknown or writing fails. */
  static void write(const std::string& path, const TetMesh& mesh,
                    const std::vector<Eigen::Vector3d>* displacement = nullptr,
                    const std::vector<double>* energy = nullptr,
                    Encoding encoding = Encoding::Ascii);
};

}  // namespace ompl_deform::fem
