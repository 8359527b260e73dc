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
};

}  // namespace ompl_deform::arm
