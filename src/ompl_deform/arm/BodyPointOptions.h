#pragma once

namespace ompl_deform::arm {

/** \brief How body points are sampled on an arm (thesis 6.2): the end effector (the tip
    link's origin) always, plus, if \p alongShapes, points along each collision shape's main
    axis (a cylinder's axis, a box's longest side, a mesh's longest bounding-box side; a
    sphere's centre) at most \p spacing apart, both ends included. */
struct BodyPointOptions {
  /** \brief Sample points along the collision shapes (false: the end effector only). */
  bool alongShapes = true;
  /** \brief Largest distance in m between neighbouring points on one shape's axis (> 0). */
  double spacing = 0.1;
  /** \brief Most body points in all, end effector included (0: no limit); when more are
      sampled, an evenly spread subset of the shape points is kept. */
  int maxPoints = 0;
};

}  // namespace ompl_deform::arm
