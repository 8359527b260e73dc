#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/fem/Material.h"
#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::cost {

/** \brief A deformable obstacle ready for simulation: rest mesh, material and anchoring.

    Frame: metres, z up, the mesh's bounding-box centre at the origin, so that the bounding
    sphere (3D data sets) and bounding circle in the xy plane (2D data sets) of thesis 5.2 are
    centred at the origin. */
struct DeformableObject {
  /** \brief Library name ("curtain", ...) or the file stem of a loaded mesh. */
  std::string name;
  /** \brief Rest mesh in the object's frame. */
  fem::TetMesh mesh;
  /** \brief Elastic material (SI units). */
  fem::Material material;
  /** \brief Indices of nodes held fixed (the object's anchoring), sorted. */
  std::vector<int> fixedNodes;
  /** \brief What the fixed nodes are and why (e.g. "top edge nodes: curtain rod"). */
  std::string anchoring;
  /** \brief Shape, size and where the material values come from. */
  std::string description;
  /** \brief Tet count of the thesis's model of this object (Table 5.1, 4.3), 0 if none. */
  int thesisTets = 0;

  /** \brief Radius of the bounding sphere centred at the origin: max node distance. */
  double boundingRadius() const;
  /** \brief Radius of the bounding circle in the xy plane centred at the origin. */
  double boundingCircleRadius() const;
};

/** \brief Shared pointer to an immutable object. */
using DeformableObjectConstPtr = std::shared_ptr<const DeformableObject>;

/** \brief Which nodes of a mesh loaded from a file are fixed. */
enum class AnchorRule {
  /** \brief No node is fixed. */
  None,
  /** \brief Nodes within a tolerance of the lowest z (object standing on a table, pot or
      mount). */
  Bottom,
  /** \brief Nodes within a tolerance of the highest z (hanging from a rod). */
  Top
};

/** \brief Built-in deformable objects shaped like the thesis's (Tables 4.1 and 5.1) and
    loading of objects from mesh files.

    Built-in objects: "ball", "curtain", "foam_cube", "foam_mat", "rubber_duck", "teddy".
    Meshes are generated: boxes with fem::BoxMesher, round shapes as analytic triangulated
    surfaces (unions of ellipsoids) meshed with fem::VoxelMesher. Every object is deterministic,
    valid and has a non-empty anchoring. */
class ObjectLibrary {
 public:
  /** \brief Names of the built-in objects, sorted. */
  static std::vector<std::string> names();
  /** \brief True if \p name is a built-in object. */
  static bool has(const std::string& name);
  /** \brief Build the built-in object \p name; throws CostError listing the known
      names for an unknown one. */
  static DeformableObject make(const std::string& name);
  /** \brief Load an object from \p meshPath: .obj/.stl surfaces are voxel-meshed with
      \p voxelCells cells along the longest axis (9-ray parity vote, largest component,
      smoothed); .node/.ele (TetGen) and .msh (Gmsh) are read as they are. The mesh is moved
      so its bounding-box centre is the origin; nodes within \p anchorTolerance times the
      object's height of the bottom or top (\p rule) are fixed. Errors name the file. */
  static DeformableObject fromFile(const std::string& meshPath, const fem::Material& material,
                                   AnchorRule rule = AnchorRule::Bottom,
                                   double anchorTolerance = 0.02, int voxelCells = 16);
  /** \brief Nodes of \p mesh within \p tolerance (absolute, metres) of its lowest (Bottom) or
      highest (Top) z; empty for None. */
  static std::vector<int> anchorNodes(const fem::TetMesh& mesh, AnchorRule rule, double tolerance);
  /** \brief \p mesh translated so that its bounding-box centre is the origin. */
  static fem::TetMesh centred(const fem::TetMesh& mesh);
};

}  // namespace ompl_deform::cost
