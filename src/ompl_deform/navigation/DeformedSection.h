#pragma once
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief The section of a deformable object at the laser's scan height, as it is deformed by
    the robot driving along a path: the contact simulation (cost::ContactSimulator::
    simulatePath) of the robot's path in the object frame, its node positions after every
    step, and the cut of the deformed surface triangles with the horizontal plane at the scan
    height (thesis 6.4: the laser sees the curtain the robot pushes). */
class DeformedSection {
 public:
  /** \brief Simulate \p simulator's object placed at world \p pose while the robot's
      reference point follows the world polyline \p path (>= 2 points, z = the plane of the
      object's model); the section is cut at world height \p scanHeight. Throws
      cost::CostError as ContactSimulator::simulatePath. */
  DeformedSection(cost::ContactSimulatorConstPtr simulator, const Eigen::Isometry3d& pose,
                  const std::vector<Eigen::Vector3d>& path, double scanHeight);
  /** \brief World segments of the section when the robot has travelled \p arcLength m along
      the path (the object at rest before the first step, the last simulated state after the
      simulation ended). */
  std::vector<Segment> sectionAt(double arcLength) const;
  /** \brief World segments of the rest shape's section. */
  std::vector<Segment> restSection() const;
  /** \brief Simulated steps (node-position frames). */
  std::size_t frameCount() const { return frames_.size(); }
  /** \brief The cut of the surface \p triangles over object-frame node positions \p x (3 per
      node) placed at \p pose with the plane z = \p height (world): one segment per triangle
      the plane crosses (triangles lying in the plane are skipped). */
  static std::vector<Segment> cut(const std::vector<std::array<int, 3>>& triangles,
                                  const Eigen::VectorXd& x, const Eigen::Isometry3d& pose,
                                  double height);

 private:
  cost::ContactSimulatorConstPtr simulator_;
  Eigen::Isometry3d pose_;
  double scanHeight_ = 0;
  Eigen::VectorXd rest_;
  std::vector<Eigen::VectorXd> frames_;
  std::vector<double> arcLength_;
};

/** \brief Shared pointer to a deformed section. */
using DeformedSectionPtr = std::shared_ptr<DeformedSection>;

}  // namespace ompl_deform::navigation
