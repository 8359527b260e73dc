#include "ompl_deform/navigation/NavigationScenario.h"

#include <cmath>
#include <limits>
#include <random>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {
namespace {

// The end point up to \p reach m from \p q along \p dir whose whole way is free in \p map.
Eigen::Vector2d freeReach(const OccupancyGrid& map, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& dir, double reach) {
  Eigen::Vector2d last = q;
  for (double s = 0.05; s <= reach + 1e-9; s += 0.05) {
    const Eigen::Vector2d p = q + dir * s;
    if (!map.isFreeAt(p)) break;
    last = p;
  }
  return last;
}

// A person crossing the path at arc length \p s at time \p when, at \p speed, from a random
// side.
WalkingPerson crossing(const NavigationSimulation& sim, const PurePursuit& path, double s,
                       double when, double speed, std::mt19937& rng) {
  const Eigen::Vector2d q = path.pointAt(s);
  Eigen::Vector2d t = path.pointAt(s + 0.1) - path.pointAt(s - 0.1);
  t.normalize();
  Eigen::Vector2d n(-t.y(), t.x());
  if (std::uniform_int_distribution<int>(0, 1)(rng)) n = -n;
  const OccupancyGrid& map = *sim.setup().map();
  const Eigen::Vector2d from = freeReach(map, q, -n, 1.2), to = freeReach(map, q, n, 1.2);
  return WalkingPerson({from, q, to}, speed, when - (q - from).norm() / speed);
}

}  // namespace

std::string NavigationScenario::name(Kind kind) {
  switch (kind) {
    case Kind::Curtain:
      return "curtain";
    case Kind::PersonBehindCurtain:
      return "person-behind-curtain";
    case Kind::PersonOnPath:
      return "person-on-path";
  }
  return "curtain";
}

NavigationScenario::Kind NavigationScenario::fromName(const std::string& name) {
  for (Kind k : all())
    if (NavigationScenario::name(k) == name) return k;
  throw NavigationError("unknown scenario '" + name +
                        "' (known: curtain, person-behind-curtain, person-on-path)");
}

std::vector<NavigationScenario::Kind> NavigationScenario::all() {
  return {Kind::Curtain, Kind::PersonBehindCurtain, Kind::PersonOnPath};
}

std::vector<WalkingPerson> NavigationScenario::people(Kind kind,
                                                      const NavigationSimulation& simulation,
                                                      std::uint32_t seed) {
  if (kind == Kind::Curtain) return {};
  std::mt19937 rng(seed);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  PurePursuit path(simulation.settings().follower);
  path.setPath(simulation.plan());
  const double speed = simulation.settings().follower.maxSpeed;
  // Where the path passes the deformable nearest to it.
  const auto& deformables = simulation.setup().scene().deformables;
  if (deformables.empty()) {
    if (kind == Kind::PersonOnPath) {  // no curtain: anywhere in the first half of the path
      const double s = std::min(uniform(1.5, 2.2), path.length() / 2);
      return {crossing(simulation, path, s, s / speed - uniform(1.0, 3.0), uniform(0.6, 1.2), rng)};
    }
    throw NavigationError(simulation.setup().scene().source +
                          ": scenario person-behind-curtain needs a deformable");
  }
  double best = std::numeric_limits<double>::infinity(), sCurtain = 0;
  for (double s = 0; s <= path.length(); s += 0.02)
    for (const auto& d : deformables) {
      const double dist = (path.pointAt(s) - d.pose.translation().head<2>()).norm();
      if (dist < best) {
        best = dist;
        sCurtain = s;
      }
    }
  if (kind == Kind::PersonOnPath) {  // beyond the curtain's reach, before the goal
    const double s = std::min(sCurtain + uniform(1.3, 2.0), path.length() - 0.5);
    return {crossing(simulation, path, s, s / speed - uniform(1.0, 3.0), uniform(0.6, 1.2), rng)};
  }
  const double s = sCurtain + uniform(1.5, 2.0), arrival = sCurtain / speed;
  if (std::uniform_int_distribution<int>(0, 1)(rng))
    return {crossing(simulation, path, s, s / speed - uniform(0.5, 2.5), uniform(0.5, 1.0), rng)};
  // Standing on the path, then walking off sideways at 1 m/s, to the side with more room.
  const std::vector<Eigen::Vector2d> p = crossing(simulation, path, s, 0, 1.0, rng).waypoints();
  const Eigen::Vector2d end = (p[2] - p[1]).norm() >= (p[0] - p[1]).norm() ? p[2] : p[0];
  return {WalkingPerson({p[1], end}, 1.0, arrival + uniform(2.0, 6.0))};
}

}  // namespace ompl_deform::navigation
