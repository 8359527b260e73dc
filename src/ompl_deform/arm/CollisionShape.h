#pragma once
#include <Eigen/Geometry>
#include <memory>

#include "ompl_deform/fem/SurfaceMesh.h"

namespace ompl_deform::arm {

/** \brief One collision geometry of a link, in the link's frame: a box, cylinder (axis along
    its local z), sphere or triangle mesh, placed by \p origin. */
struct CollisionShape {
  /** \brief Kind of geometry. */
  enum class Type { Box, Cylinder, Sphere, Mesh };
  /** \brief Kind of geometry. */
  Type type = Type::Sphere;
  /** \brief Box: full extents (x, y, z); cylinder: (radius, length, 0); sphere: (radius, 0, 0);
      mesh: the per-axis scale. */
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /** \brief Pose of the shape in the link frame. */
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /** \brief Mesh vertices and triangles, already scaled (Type::Mesh only). */
  std::shared_ptr<const fem::SurfaceMesh> mesh;

  /** \brief Radius of the smallest sphere about the shape's origin that holds it. */
  double boundingRadius() const;
  /** \brief A shape that holds every point within \p margin of this one: a box or cylinder
      grown by \p margin on every side, a sphere's radius grown by it, a mesh replaced by its
      bounding box grown by it. */
  CollisionShape inflated(double margin) const;
};

}  // namespace ompl_deform::arm
