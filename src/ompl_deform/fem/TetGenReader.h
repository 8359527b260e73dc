#pragma once
#include <string>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Reads and writes TetGen .node/.ele mesh pairs.

    Format (TetGen manual, section 5.2):
    - .node: header "<#points> <dim = 3> [<#attributes> [<boundary marker 0|1>]]", then one
      line "<index> <x> <y> <z> [attributes...] [marker]" per point.
    - .ele: header "<#tets> <nodes per tet = 4|10> [<#attributes>]", then one line
      "<index> <n1> ... <nk> [attributes...]" per tet; of 10-node tets the 4 corners are kept.
    Indices are 0- or 1-based as TetGen writes them (with or without -z): the first node
    index sets the base, which node references in the .ele file share; indices must be
    consecutive. '#' starts a comment. Attributes and markers are read and ignored.

    Every error throws FemError "<file>:<line>: <message>". Geometric validation (degenerate
    tets) is done by TetMesh with the .ele path as source; inverted tets are re-oriented. */
class TetGenReader {
 public:
  /** \brief Read the pair named by \p nodeOrBasePath: "x", "x.node" or "x.ele" all read
      x.node and x.ele. */
  static TetMesh read(const std::string& nodeOrBasePath);

  /** \brief Write \p mesh as basePath.node and basePath.ele (1-based, no attributes, no
      markers, 17 significant digits so that read(write(m)) reproduces m exactly). A trailing
      ".node" or ".ele" on \p basePath is stripped. Each file is written atomically; both
      temporary files are completed before either is renamed into place. */
  static void write(const std::string& basePath, const TetMesh& mesh);

  /** \brief The base path ("x") of "x", "x.node" or "x.ele". */
  static std::string basePath(const std::string& nodeOrBasePath);
};

}  // namespace ompl_deform::fem
