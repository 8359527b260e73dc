#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include <ompl_deform/planning/Scene.h>

namespace ompl_deform_plugins {

/** \brief A 2D occupancy grid as nav_msgs/OccupancyGrid carries it, without ROS: row-major
    cells (x fastest), -1 unknown, 0 free .. 100 occupied. */
struct OccupancyGrid {
  /** \brief Cells along x. */
  std::uint32_t width = 0;
  /** \brief Cells along y. */
  std::uint32_t height = 0;
  /** \brief Side of a cell in m. */
  double resolution = 0;
  /** \brief Pose of the corner of cell (0, 0) in the world (only its yaw about z is used). */
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /** \brief width * height values. */
  std::vector<std::int8_t> data;
};

/** \brief \p scene (dimension 2) with the occupied cells of \p grid (value >= \p threshold;
    unknown cells count as free) added as rigid boxes, one per horizontal run of occupied cells,
    extruded as the scene's other 2D obstacles. Throws PluginError naming the field for a grid
    whose data size is not width * height, a resolution that is not finite and > 0, a
    non-finite origin, a value outside [-1, 100], more than 1e8 cells, or a 3D scene. */
ompl_deform::planning::Scene sceneWithGrid(const ompl_deform::planning::Scene& scene,
                                           const OccupancyGrid& grid, int threshold = 65);

}  // namespace ompl_deform_plugins
