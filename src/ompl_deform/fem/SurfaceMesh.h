#pragma once
#include <Eigen/Core>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Triangle surface mesh (a closed or partial boundary of an object), the input of the
    voxel mesher (thesis 4.1.2).

    A value type: vertices, triangles as vertex index triples and the name of its origin
    (file path or generator) for error messages. The mesh need not be closed, manifold or
    connected; triangles are expected, but not required, to be oriented counter-clockwise seen
    from outside. Constructing a mesh validates it: coordinates must be finite and indices in
    range. Triangles that repeat a vertex are dropped (they carry no area). */
class SurfaceMesh {
 public:
  /** \brief An empty mesh. */
  SurfaceMesh() = default;
  /** \brief Build and validate a mesh; \p source names its origin in error messages. */
  SurfaceMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles,
              std::string source = "surface mesh");

  /** \brief Vertex positions. */
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  /** \brief Triangles as vertex index triples. */
  const std::vector<Triangle>& triangles() const { return triangles_; }
  /** \brief Origin of the mesh (file path or generator name). */
  const std::string& source() const { return source_; }
  /** \brief Number of vertices. */
  int numVertices() const { return static_cast<int>(vertices_.size()); }
  /** \brief Number of triangles. */
  int numTriangles() const { return static_cast<int>(triangles_.size()); }
  /** \brief True if the mesh has no triangles. */
  bool empty() const { return triangles_.empty(); }
  /** \brief Axis-aligned bounding box (min, max) of the vertices used by triangles; throws
      FemError for an empty mesh. */
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
  /** \brief Total triangle area. */
  double area() const;
  /** \brief Enclosed volume by the divergence theorem; exact for a closed, outward-oriented
      mesh, meaningless for an open one. */
  double signedVolume() const;
  /** \brief Number of edges used by exactly one triangle (0 for a closed mesh). */
  int boundaryEdges() const;

  /** \brief Append the vertices and triangles of \p other (a union of parts; parts may
      interpenetrate). */
  void append(const SurfaceMesh& other);
  /** \brief A copy with every vertex mapped by x -> scale * x + offset. */
  SurfaceMesh transformed(double scale, const Eigen::Vector3d& offset) const;
  /** \brief A copy keeping only the triangles for which keep(triangle index) is true (e.g. to
      cut a hole); unused vertices are kept. */
  template <class Keep>
  SurfaceMesh filtered(Keep keep) const {
    std::vector<Triangle> tris;
    for (int t = 0; t < numTriangles(); ++t)
      if (keep(t)) tris.push_back(triangles_[t]);
    return SurfaceMesh(vertices_, std::move(tris), source_);
  }

  /** \brief Read an OBJ or STL file chosen by extension (.obj, .stl; case-insensitive). */
  static SurfaceMesh read(const std::string& path);
  /** \brief Read a Wavefront OBJ file: `v x y z [w]` and `f` lines (indices `i`, `i/t`, `i//n`,
      `i/t/n`, negative indices relative to the vertices read so far); polygons are
      fan-triangulated; other statements are ignored. Errors name the file and line. */
  static SurfaceMesh readObj(const std::string& path);
  /** \brief Parse OBJ text from \p in; \p source names it in error messages. */
  static SurfaceMesh parseObj(std::istream& in, const std::string& source);
  /** \brief Read an STL file, ASCII or binary (detected from the file size and the leading
      `solid` keyword). Coincident vertices are merged. Errors name the file and the line
      (ASCII) or triangle (binary). */
  static SurfaceMesh readStl(const std::string& path);
  /** \brief Write the mesh as OBJ (1-based indices). */
  void writeObj(const std::string& path) const;
  /** \brief Write the mesh as binary STL. */
  void writeStlBinary(const std::string& path) const;

  /** \brief Sphere of \p radius made by subdividing an icosahedron \p subdivisions times
      (20 * 4^s triangles), outward oriented. */
  static SurfaceMesh icosphere(double radius, int subdivisions,
                               const Eigen::Vector3d& center = Eigen::Vector3d::Zero());
  /** \brief Axis-aligned ellipsoid with semi-axes \p radii: an icosphere scaled per axis. */
  static SurfaceMesh ellipsoid(const Eigen::Vector3d& radii, int subdivisions,
                               const Eigen::Vector3d& center = Eigen::Vector3d::Zero());
  /** \brief Closest point to \p p on triangle (\p a, \p b, \p c) (Ericson, Real-Time
      Collision Detection, 5.1.5); not finite for a degenerate triangle whose closest point is
      inside. */
  static Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  /** \brief Cylinder of \p radius and \p height with its axis along z, a prism over a regular
      polygon of \p segments sides (>= 3) with closed caps, outward oriented. */
  static SurfaceMesh cylinder(double radius, double height, int segments,
                              const Eigen::Vector3d& center = Eigen::Vector3d::Zero());
  /** \brief Axis-aligned box of extent \p size (12 triangles, outward oriented). */
  static SurfaceMesh box(const Eigen::Vector3d& size,
                         const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Triangle> triangles_;
  std::string source_ = "surface mesh";
};

/** \brief Shared pointer to an immutable surface mesh. */
using SurfaceMeshConstPtr = std::shared_ptr<const SurfaceMesh>;

}  // namespace ompl_deform::fem
