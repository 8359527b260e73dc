#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/PlanningError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ompl_deform::planning {

std::vector<std::vector<Eigen::Isometry3d>> BodyPath::shapePoses(
    const RobotGeometry& geometry, const ompl::base::StateSpace& space,
    const std::vector<const ompl::base::State*>& states, double resolution) {
  const cost::MovingBodyConstPtr body = geometry.contactBody();
  if (!body) throw PlanningError("BodyPath: the robot has no contact body");
  if (states.size() < 2)
    throw PlanningError("BodyPath: need >= 2 states, got " + std::to_string(states.size()));
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw PlanningError("BodyPath: resolution must be finite and > 0");
  if (body->numBodies() > geometry.numBodies())
    throw PlanningError("BodyPath: the contact body needs " + std::to_string(body->numBodies()) +
                        " bodies, the robot has " + std::to_string(geometry.numBodies()));
  std::vector<Eigen::Isometry3d> bodies(geometry.numBodies());
  std::vector<std::vector<Eigen::Isometry3d>> out;
  const auto add = [&](const ompl::base::State* s) {
    geometry.bodyPoses(s, bodies.data());
    out.push_back(body->place(bodies.data()));
  };
  ompl::base::State* t = space.allocState();
  add(states.front());
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double d = space.distance(states[i - 1], states[i]);
    const int pieces = std::max(1, static_cast<int>(std::ceil(d / resolution - 1e-9)));
    for (int k = 1; k < pieces; ++k) {
      space.interpolate(states[i - 1], states[i], static_cast<double>(k) / pieces, t);
      add(t);
    }
    add(states[i]);
  }
  space.freeState(t);
  return out;
}

}  // namespace ompl_deform::planning
