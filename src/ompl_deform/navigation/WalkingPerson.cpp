#include "ompl_deform/navigation/WalkingPerson.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

WalkingPerson::WalkingPerson(std::vector<Eigen::Vector2d> waypoints, double speed, double startTime,
                             double stride, const Person& body)
    : waypoints_(std::move(waypoints)),
      speed_(speed),
      startTime_(startTime),
      stride_(stride),
      body_(body) {
  if (waypoints_.empty()) throw NavigationError("walking person: no waypoints");
  if (!(speed >= 0) || !std::isfinite(speed))
    throw NavigationError("walking person: speed must be >= 0");
  if (!std::isfinite(startTime)) throw NavigationError("walking person: bad start time");
  if (!(stride > 0)) throw NavigationError("walking person: stride must be positive");
  cumulative_.assign(1, 0.0);
  for (std::size_t i = 1; i < waypoints_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (waypoints_[i] - waypoints_[i - 1]).norm());
  // Facing along the first segment before walking.
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const Eigen::Vector2d d = waypoints_[i] - waypoints_[0];
    if (d.norm() > 0) {
      body_.heading = std::atan2(d.y(), d.x());
      break;
    }
  }
}

double WalkingPerson::walked(double t) const {
  return std::clamp(speed_ * (t - startTime_), 0.0, length());
}

Person WalkingPerson::at(double t) const {
  Person p = body_;
  const double s = walked(t);
  p.position = waypoints_.back();
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const double l = cumulative_[i + 1] - cumulative_[i];
    if (s > cumulative_[i + 1] || l <= 0) continue;
    const Eigen::Vector2d d = (waypoints_[i + 1] - waypoints_[i]) / l;
    p.position = waypoints_[i] + d * (s - cumulative_[i]);
    p.heading = std::atan2(d.y(), d.x());
    break;
  }
  if (s >= length() && waypoints_.size() > 1) {  // keep the last segment's heading
    for (std::size_t i = waypoints_.size() - 1; i > 0; --i) {
      const Eigen::Vector2d d = waypoints_[i] - waypoints_[i - 1];
      if (d.norm() > 0) {
        p.heading = std::atan2(d.y(), d.x());
        break;
      }
    }
  }
  // Standing at the end: legs side by side again.
  p.legOffset = s < length() ? stride_ / 2 * std::sin(M_PI * s / stride_) : 0.0;
  return p;
}

}  // namespace ompl_deform::navigation
