#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::cli {

/** \brief Two orthographic projections of an arm scene as SVG, top (x, y) and side (x, z):
    the rigid obstacles (grey, outline of their projected hull), the deformables (blue, hull of
    their rest surface), the arm at start (green) and goal (red) as link-origin skeletons, and
    each view's body-point workspace traces (the end effector's bold) with a legend. */
class ArmPicture {
 public:
  /** \brief Picture of \p scene with the arm \p arm; \p pixelsPerMetre sets the scale. */
  ArmPicture(const planning::Scene& scene, arm::ArmGeometryConstPtr arm,
             double pixelsPerMetre = 220);
  /** \brief Add a path as joint configurations (dense enough for smooth traces) with a legend
      \p label and a CSS colour; an empty path is listed as "no solution". */
  void addPath(const std::string& label, const std::string& colour,
               std::vector<std::vector<double>> configurations);
  /** \brief The SVG document. */
  std::string svg() const;
  /** \brief Write the SVG to \p path atomically (errors name the file). */
  void write(const std::string& path) const;

 private:
  struct Path {
    std::string label, colour;
    std::vector<std::vector<double>> configurations;
  };
  planning::Scene scene_;
  arm::ArmGeometryConstPtr arm_;
  double scale_;
  std::vector<Path> paths_;
};

}  // namespace ompl_deform::cli
