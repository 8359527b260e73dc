#include "ompl_deform_plugins/OccupancyGrid.h"

#include <cmath>
#include <string>

#include "ompl_deform_plugins/PluginError.h"

namespace odp = ompl_deform::planning;

namespace ompl_deform_plugins {

odp::Scene sceneWithGrid(const odp::Scene& scene, const OccupancyGrid& grid, int threshold) {
  const double cells = double(grid.width) * double(grid.height);
  if (cells > 1e8)
    throw PluginError("map: " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                      " cells is more than 1e8");
  if (double(grid.data.size()) != cells)
    throw PluginError("map: " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                      " cells but " + std::to_string(grid.data.size()) + " values");
  if (!std::isfinite(grid.resolution) || !(grid.resolution > 0))
    throw PluginError("map: resolution must be finite and > 0, got " +
                      std::to_string(grid.resolution));
  if (!grid.origin.matrix().allFinite()) throw PluginError("map: origin is not finite");
  if (scene.dimension != 2)
    throw PluginError("map: an occupancy grid needs a scene of dimension 2, " + scene.source +
                      " has dimension " + std::to_string(scene.dimension));
  for (std::size_t i = 0; i < grid.data.size(); ++i)
    if (grid.data[i] < -1 || grid.data[i] > 100)
      throw PluginError("map: cell " + std::to_string(i) + " has value " +
                        std::to_string(int(grid.data[i])) + " (allowed: -1 .. 100)");
  const Eigen::Vector3d xAxis = grid.origin.rotation().col(0);
  const double yaw = std::atan2(xAxis.y(), xAxis.x());
  const Eigen::Vector3d o = grid.origin.translation();
  odp::Scene out = scene;
  const double r = grid.resolution;
  for (std::uint32_t row = 0; row < grid.height; ++row) {
    std::uint32_t col = 0;
    while (col < grid.width) {
      const auto occupied = [&](std::uint32_t c) {
        return grid.data[std::size_t(row) * grid.width + c] >= threshold;
      };
      if (!occupied(col)) {
        ++col;
        continue;
      }
      const std::uint32_t first = col;
      while (col < grid.width && occupied(col)) ++col;
      // The run's centre in the grid frame, then in the world.
      const Eigen::Vector2d local((first + col) * r / 2, (row + 0.5) * r);
      odp::RigidObstacle box;
      box.name = "map row " + std::to_string(row) + " cells " + std::to_string(first) + ".." +
                 std::to_string(col - 1);
      box.kind = odp::ShapeKind::Box;
      box.pose = Eigen::Isometry3d::Identity();
      box.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      box.pose.translation() = Eigen::Vector3d(
          o.x() + std::cos(yaw) * local.x() - std::sin(yaw) * local.y(),
          o.y() + std::sin(yaw) * local.x() + std::cos(yaw) * local.y(), scene.planeHeight);
      box.size = Eigen::Vector3d((col - first) * r, r, scene.extrusionHeight);
      out.obstacles.push_back(std::move(box));
    }
  }
  return out;
}

}  // namespace ompl_deform_plugins
