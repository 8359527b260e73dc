#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief How one ray decides whether its origin lies inside the surface. */
enum class InsideRule {
  /** \brief Odd number of surface crossings (Nooruddin and Turk 2003); needs no orientation. */
  Parity,
  /** \brief Non-zero sum of signed crossings (+1 leaving through an outward-facing triangle,
      -1 entering); right for unions of interpenetrating, consistently oriented closed parts,
      where parity would call the overlap outside. */
  Winding
};

/** \brief Settings of the VoxelMesher. */
struct VoxelMesherOptions {
  /** \brief Cells along the longest axis of the bounding box; used when cellSize <= 0. */
  int cellsAlongLongestAxis = 20;
  /** \brief Target cell edge length; overrides cellsAlongLongestAxis when > 0. */
  double cellSize = 0.0;
  /** \brief Rays cast from every voxel centre (odd avoids ties); directions are spread over
      the sphere and rotated off the axes so that rays rarely graze grid-aligned edges. */
  int numRays = 9;
  /** \brief Per-ray inside test whose majority vote gives the sign of a voxel. */
  InsideRule insideRule = InsideRule::Parity;
  /** \brief Keep only the largest face-connected set of cubes (drops specks, e.g. from noise). */
  bool largestComponentOnly = false;
  /** \brief Smoothing passes over the boundary nodes; 0 keeps the blocky voxel boundary. */
  int smoothingIterations = 0;
  /** \brief Fraction in (0, 1] of the way to the closest surface point a node moves per pass. */
  double smoothingFraction = 0.5;
  /** \brief Weight in [0, 1) pulling a boundary node towards the mean of its boundary
      neighbors before it is projected (Laplacian relaxation); 0 projects only. */
  double laplacianWeight = 0.0;
  /** \brief A move is accepted only if every incident tet keeps at least this fraction of its
      original (voxel) volume; it is halved up to twice, then undone. Must lie in (0, 1). */
  double minVolumeRatio = 0.1;
  /** \brief Nodes farther from the surface than this many cell sizes are not moved (they face
      a part of the surface that is not theirs, e.g. across a gap). */
  double maxProjectionCells = 1.5;
};

/** \brief What the VoxelMesher did: grid, kept cubes, tets and volumes. */
struct VoxelMeshReport {
  /** \brief Cells per axis of the grid. */
  Eigen::Vector3i cells = Eigen::Vector3i::Zero();
  /** \brief Cell edge lengths per axis. */
  Eigen::Vector3d cellSize = Eigen::Vector3d::Zero();
  /** \brief Minimum corner of the grid. */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /** \brief Voxels whose centre was voted inside. */
  int insideCells = 0;
  /** \brief Face-connected components among the inside voxels. */
  int components = 0;
  /** \brief Inside voxels dropped because they were not in the largest component. */
  int droppedCubes = 0;
  /** \brief Cubes turned into tets. */
  int keptCubes = 0;
  /** \brief Tets in the mesh (5 per kept cube). */
  int tets = 0;
  /** \brief Nodes in the mesh (unused grid nodes are dropped). */
  int nodes = 0;
  /** \brief Rays that grazed an edge or vertex (too close to call) and abstained. */
  long ambiguousRays = 0;
  /** \brief Volume of the kept cubes. */
  double voxelVolume = 0.0;
  /** \brief Volume of the final (smoothed) mesh. */
  double volume = 0.0;
  /** \brief Divergence-theorem volume of the input surface (meaningful if it is closed). */
  double surfaceVolume = 0.0;
  /** \brief Boundary nodes moved by smoothing. */
  int smoothedNodes = 0;
  /** \brief Smoothing moves undone because they would have flattened or inverted a tet. */
  int rejectedMoves = 0;
  /** \brief Largest distance of a boundary node to the surface after smoothing. */
  double maxSurfaceDistance = 0.0;
};

/** \brief Tetrahedral mesh from a triangle surface mesh by voxelisation (thesis 4.1.2, after
    Spillmann et al. 2006 and Nooruddin and Turk 2003).

    A grid of cells spans the bounding box of the surface (each axis holds a whole number of
    cells of about the requested size, so the grid ends exactly on the box). The sign of every
    cell centre is the majority vote of several rays in fixed directions, each deciding by its
    crossing count (InsideRule), which tolerates holes and cracks: a hole only misleads the few
    rays that pass through it. Cubes whose centre is inside are split into 5 tets with
    BoxMesher::cubeSplit, mirrored by the parity of the global cell index so that neighboring
    cubes split shared faces alike and the mesh is conforming. Optionally boundary nodes are
    then pulled towards their closest surface point; a move that would shrink an incident tet
    below minVolumeRatio of its volume (in particular invert it) is undone. */
class VoxelMesher {
 public:
  /** \brief Mesher with \p options; throws FemError for invalid settings. */
  explicit VoxelMesher(const VoxelMesherOptions& options = VoxelMesherOptions());

  /** \brief The settings. */
  const VoxelMesherOptions& options() const { return options_; }

  /** \brief Mesh \p surface; fills \p report if given. Throws FemError (naming the surface's
      source) if the surface is empty or no voxel centre is inside. */
  TetMesh mesh(const SurfaceMesh& surface, VoxelMeshReport* report = nullptr) const;

  /** \brief Inside/outside vote for each of \p points with the mesher's rays and rule. */
  std::vector<bool> classify(const SurfaceMesh& surface,
                             const std::vector<Eigen::Vector3d>& points) const;

  /** \brief The \p n unit ray directions used for the vote (a Fibonacci sphere rotated off
      the coordinate axes and planes). */
  static std::vector<Eigen::Vector3d> rayDirections(int n);

 private:
  VoxelMesherOptions options_;
};

/** \brief Shared pointer to a mesher. */
using VoxelMesherConstPtr = std::shared_ptr<const VoxelMesher>;

}  // namespace ompl_deform::fem
