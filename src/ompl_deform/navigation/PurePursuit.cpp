#include "ompl_deform/navigation/PurePursuit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {
namespace {

// Parameter in [0, 1] of the point of segment a-b nearest to p.
double projectOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double l2 = d.squaredNorm();
  return l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
}

}  // namespace

PurePursuit::PurePursuit() : PurePursuit(Settings()) {}

PurePursuit::PurePursuit(const Settings& settings) : settings_(settings) {
  const std::pair<const char*, double> fields[] = {{"lookAhead", settings.lookAhead},
                                                   {"maxSpeed", settings.maxSpeed},
                                                   {"maxTurnRate", settings.maxTurnRate},
                                                   {"goalTolerance", settings.goalTolerance},
                                                   {"goalGain", settings.goalGain}};
  for (const auto& [name, value] : fields)
    if (!(value > 0) || !std::isfinite(value))
      throw NavigationError(std::string("pure pursuit: '") + name + "' must be positive");
}

void PurePursuit::setPath(std::vector<Eigen::Vector2d> path) {
  if (path.empty()) throw NavigationError("pure pursuit: empty path");
  path_ = std::move(path);
  cumulative_.assign(1, 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (path_[i] - path_[i - 1]).norm());
  segment_ = 0;
  progress_ = 0;
  done_ = false;
}

Eigen::Vector2d PurePursuit::pointAt(double s) const {
  if (path_.size() == 1 || s <= 0) return path_.front();
  if (s >= length()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  const double l = cumulative_[i + 1] - cumulative_[i];
  return path_[i] + (path_[i + 1] - path_[i]) * (l > 0 ? (s - cumulative_[i]) / l : 0.0);
}

double PurePursuit::distanceToPath(const Eigen::Vector2d& p) const {
  double best = (p - path_.front()).norm();
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    const double t = projectOnSegment(path_[i], path_[i + 1], p);
    best = std::min(best, (p - (path_[i] + t * (path_[i + 1] - path_[i]))).norm());
  }
  return best;
}

double PurePursuit::project(const Eigen::Vector2d& p) {
  if (path_.empty()) throw NavigationError("pure pursuit: no path set");
  // Forward search for the nearest point, within one look-ahead of the last projection, so the
  // projection cannot jump to a later part of the path that passes close by.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = segment_; i + 1 < path_.size(); ++i) {
    if (cumulative_[i] > progress_ + settings_.lookAhead) break;
    const double t = projectOnSegment(path_[i], path_[i + 1], p);
    const double d = (p - (path_[i] + t * (path_[i + 1] - path_[i]))).norm();
    const double s = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    if (d < best && s >= progress_) {
      best = d;
      segment_ = i;
      progress_ = s;
    }
  }
  return progress_;
}

PurePursuit::Command PurePursuit::command(const Eigen::Vector3d& pose) {
  if (path_.empty()) throw NavigationError("pure pursuit: no path set");
  const Eigen::Vector2d p = pose.head<2>();
  const double remaining = (path_.back() - p).norm();
  if (done_ || remaining <= settings_.goalTolerance) {
    done_ = true;
    return {};
  }
  project(p);
  const Eigen::Vector2d target = pointAt(progress_ + settings_.lookAhead);
  const double c = std::cos(pose.z()), sn = std::sin(pose.z());
  const Eigen::Vector2d rel = target - p;
  const double fx = c * rel.x() + sn * rel.y(), fy = -sn * rel.x() + c * rel.y();
  const double d2 = fx * fx + fy * fy;
  Command cmd;
  if (d2 <= 0) return cmd;
  if (fx <= 0) {  // target beside or behind: turn on the spot towards it
    cmd.turnRate = std::copysign(settings_.maxTurnRate, fy);
    return cmd;
  }
  const double curvature = 2 * fy / d2;
  cmd.speed = std::min(settings_.maxSpeed, settings_.goalGain * remaining);
  if (std::abs(curvature) * cmd.speed > settings_.maxTurnRate)
    cmd.speed = settings_.maxTurnRate / std::abs(curvature);
  cmd.turnRate = curvature * cmd.speed;
  return cmd;
}

Eigen::Vector3d PurePursuit::integrate(const Eigen::Vector3d& pose, const Command& command,
                                       double dt) {
  const double v = command.speed, w = command.turnRate, th = pose.z();
  Eigen::Vector3d out = pose;
  if (std::abs(w) < 1e-9) {
    out.x() += v * dt * std::cos(th);
    out.y() += v * dt * std::sin(th);
  } else {
    out.x() += v / w * (std::sin(th + w * dt) - std::sin(th));
    out.y() += -v / w * (std::cos(th + w * dt) - std::cos(th));
  }
  out.z() = std::remainder(th + w * dt, 2 * M_PI);
  return out;
}

}  // namespace ompl_deform::navigation
