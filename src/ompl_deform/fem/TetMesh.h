#pragma once
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ompl_deform::fem {

/** \brief A surface triangle of a tet mesh; nodes ordered so the normal points outward. */
using Triangle = std::array<int, 3>;
/** \brief A tetrahedron given by four node indices with positive signed volume. */
using Tet = std::array<int, 4>;

/** \brief Tetrahedral mesh: rest positions of nodes, tets and the derived surface.

    Constructing a mesh validates it: coordinates must be finite, indices in range,
    no tet may repeat a node or be degenerate. Tets with negative signed volume are
    re-ordered (swap of two nodes) when fixOrientation is true, rejected otherwise. */
class TetMesh {
 public:
  /** \brief Build and validate a mesh. \p source names the origin in error messages. */
  TetMesh(std::vector<Eigen::Vector3d> nodes, std::vector<Tet> tets, bool fixOrientation = true,
          const std::string& source = "mesh");

  /** \brief Rest positions of the nodes. */
  const std::vector<Eigen::Vector3d>& nodes() const { return nodes_; }
  /** \brief Tetrahedra, each with positive signed volume. */
  const std::vector<Tet>& tets() const { return tets_; }
  /** \brief Boundary triangles (faces used by exactly one tet), outward oriented. */
  const std::vector<Triangle>& surface() const { return surface_; }
  /** \brief Indices of nodes that lie on the surface, sorted. */
  const std::vector<int>& surfaceNodes() const { return surfaceNodes_; }
  /** \brief Number of nodes. */
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  /** \brief Number of tets. */
  int numTets() const { return static_cast<int>(tets_.size()); }
  /** \brief Signed volume of tet \p t at rest. */
  double tetVolume(int t) const;
  /** \brief Total rest volume. */
  double volume() const;
  /** \brief Axis-aligned bounding box (min, max) of the rest nodes. */
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
  /** \brief Number of tets whose orientation was flipped on construction. */
  int flippedTets() const { return flipped_; }
  /** \brief Indices of nodes whose rest position satisfies pred(x). */
  template <class Pred>
  std::vector<int> nodesWhere(Pred pred) const {
    std::vector<int> out;
    for (int i = 0; i < numNodes(); ++i)
      if (pred(nodes_[i])) out.push_back(i);
    return out;
  }

 private:
  void validate(bool fixOrientation, const std::string& source);
  void buildSurface();

  std::vector<Eigen::Vector3d> nodes_;
  std::vector<Tet> tets_;
  std::vector<Triangle> surface_;
  std::vector<int> surfaceNodes_;
  int flipped_ = 0;
};

/** \brief Shared pointer to an immutable mesh. */
using TetMeshConstPtr = std::shared_ptr<const TetMesh>;

/** \brief Signed volume of the tet (a, b, c, d): det[b-a, c-a, d-a] / 6. */
double signedTetVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d);

}  // namespace ompl_deform::fem
