#include "ompl_deform/navigation/ExecutionMonitor.h"

#include <cmath>
#include <limits>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

ExecutionMonitor::ExecutionMonitor(double stopDistance, double unexpectedMargin,
                                   unsigned minCluster)
    : stopDistance_(stopDistance), margin_(unexpectedMargin), minCluster_(minCluster) {
  if (!(stopDistance >= 0) || !(unexpectedMargin >= 0))
    throw NavigationError("execution monitor: distances must be >= 0");
  if (minCluster == 0) throw NavigationError("execution monitor: minCluster must be >= 1");
}

ExecutionMonitor::Decision ExecutionMonitor::decide(const LaserScan& scan,
                                                    const std::vector<bool>& deformable,
                                                    const LaserSimulator& mapScanner) const {
  if (deformable.size() != scan.beams.size())
    throw NavigationError("execution monitor: one deformable flag per beam needed");
  Decision d;
  d.nearest = std::numeric_limits<double>::infinity();
  const double maxRange = mapScanner.settings().maxRange;
  const std::size_t n = scan.beams.size();
  std::vector<bool> unexpected(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (deformable[i]) continue;
    const Beam& b = scan.beams[i];
    if (b.range >= maxRange) continue;  // no return
    const double a = scan.pose.z() + b.angle;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const double expected =
        std::min(maxRange, mapScanner.rayMap(scan.pose.head<2>(), dir, maxRange));
    unexpected[i] = b.range < expected - margin_;  // else the static map explains it
  }
  // Runs of adjacent unexpected beams with close ranges; shorter runs than minCluster drop.
  std::vector<bool> kept(n, false);
  for (std::size_t i = 0; i < n;) {
    if (!unexpected[i]) {
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < n && unexpected[end] &&
           std::abs(scan.beams[end].range - scan.beams[end - 1].range) < 0.15)
      ++end;
    if (end - i >= minCluster_)
      for (std::size_t j = i; j < end; ++j) kept[j] = true;
    i = end;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!kept[i]) continue;
    const Beam& b = scan.beams[i];
    const double a = scan.pose.z() + b.angle;
    d.obstacles.push_back(scan.pose.head<2>() +
                          Eigen::Vector2d(std::cos(a), std::sin(a)) * b.range);
    if (b.range < d.nearest) {
      d.nearest = b.range;
      d.nearestBeam = static_cast<long>(i);
    }
  }
  if (d.nearest < stopDistance_)
    d.action = Action::Stop;
  else if (!d.obstacles.empty())
    d.action = Action::Replan;
  return d;
}

std::size_t ExecutionMonitor::insertObstacles(OccupancyGrid& map,
                                              const std::vector<Eigen::Vector2d>& points) {
  std::size_t changed = 0;
  for (const auto& p : points) {
    long ix = 0, iy = 0;
    if (!map.cellOf(p, ix, iy)) continue;
    const auto x = static_cast<unsigned>(ix), y = static_cast<unsigned>(iy);
    if (map.at(x, y) != OccupancyGrid::Cell::Occupied) {
      map.set(x, y, OccupancyGrid::Cell::Occupied);
      ++changed;
    }
  }
  return changed;
}

}  // namespace ompl_deform::navigation
