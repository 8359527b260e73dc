#pragma once
#include <Eigen/Core>
#include <string>

namespace ompl_deform::cost {

/** \brief Rigid robot body that translates (no rotation) through a deformable object.

    Shapes: a sphere (end effector in 3D), a vertical cylinder (wheeled base in 2D: a disc in
    the xy plane extruded over [zMin, zMax]), an axis-aligned box and a capsule (the points
    within a radius of a segment along z, centred on the reference point: an arm link). Geometry
    is relative to the body's reference point, its position on the trajectory; a MovingBody
    also rotates its shapes. */
class RobotShape {
 public:
  /** \brief Shape type. */
  enum class Type { Sphere, Cylinder, Box, Capsule };

  /** \brief Sphere of \p radius. */
  static RobotShape sphere(double radius);
  /** \brief Vertical cylinder of \p radius spanning z in [zMin, zMax] relative to the body. */
  static RobotShape cylinder(double radius, double zMin, double zMax);
  /** \brief Axis-aligned box of \p halfExtents. */
  static RobotShape box(const Eigen::Vector3d& halfExtents);
  /** \brief Capsule of \p radius around the segment from (0, 0, -halfLength) to
      (0, 0, halfLength); halfLength 0 is a sphere. */
  static RobotShape capsule(double radius, double halfLength);
  /** \brief Parse "sphere:R", "cylinder:R:ZMIN:ZMAX", "box:HX:HY:HZ" or "capsule:R:H"; errors
      name \p field. */
  static RobotShape parse(const std::string& spec, const std::string& field = "robot");

  /** \brief The shape type. */
  Type type() const { return type_; }
  /** \brief Textual form accepted by parse(). */
  std::string toString() const;
  /** \brief Radius of a ball around the reference point containing the shape. */
  double boundingRadius() const;
  /** \brief Half extents of the axis-aligned box around the reference point. */
  Eigen::Vector3d halfExtents() const;
  /** \brief Lower and upper z offsets of the shape relative to the reference point. */
  std::pair<double, double> zRange() const;
  /** \brief Horizontal (xy) radius for sphere, cylinder and capsule, half diagonal for a box. */
  double planarRadius() const;
  /** \brief If \p p (relative to the reference point) is strictly inside, move it to the
      closest point of the surface and return true; otherwise leave it and return false.
      \p normal, if given, receives the surface's outward unit normal there. */
  bool pushOut(Eigen::Vector3d& p, Eigen::Vector3d* normal = nullptr) const;

 private:
  Type type_ = Type::Sphere;
  double radius_ = 0.1;
  double zMin_ = 0, zMax_ = 0;  // cylinder's z range; a capsule's segment is [zMin_, zMax_]
  Eigen::Vector3d half_ = Eigen::Vector3d::Zero();
};

}  // namespace ompl_deform::cost
