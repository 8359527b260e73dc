#include "ompl_deform/cost/PoseTrack.h"

#include <algorithm>
#include <cmath>

namespace ompl_deform::cost {

PoseTrack::PoseTrack(std::vector<Poses> waypoints, const std::vector<RobotShape>& shapes,
                     double stepLength)
    : waypoints_(std::move(waypoints)) {
  cum_.assign(waypoints_.size(), 0.0);
  ratio_.assign(waypoints_.size() - 1, 1.0);
  for (std::size_t w = 1; w < waypoints_.size(); ++w) {
    double d = 0, travel = 0;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Eigen::Isometry3d &a = waypoints_[w - 1][i], &b = waypoints_[w][i];
      const double shift = (b.translation() - a.translation()).norm();
      double move = shift;
      if (a.linear() != b.linear())
        move += Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() *
                shapes[i].boundingRadius();
      d = std::max(d, move);
      travel = std::max(travel, shift);
    }
    cum_[w] = cum_[w - 1] + d;
    if (travel > 0 && travel < d) ratio_[w - 1] = travel / d;
  }
  steps_ = std::max(1, static_cast<int>(std::ceil(cum_.back() / stepLength - 1e-9)));
  step_ = cum_.back() / steps_;
}

std::vector<PoseTrack::Poses> PoseTrack::translations(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Poses> w(points.size(), Poses(1, Eigen::Isometry3d::Identity()));
  for (std::size_t j = 0; j < points.size(); ++j) w[j][0].translation() = points[j];
  return w;
}

std::size_t PoseTrack::segmentAt(double t) const {
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), t);
  const std::size_t j = it == cum_.begin() ? 0 : static_cast<std::size_t>(it - cum_.begin()) - 1;
  return std::min(j, waypoints_.size() - 2);
}

double PoseTrack::travel(int k) const {
  return step_ * ratio_[straight() ? 0 : segmentAt(step_ * (k + 0.5))];
}

void PoseTrack::interpolate(const Poses& a, const Poses& b, double f, Poses& out) {
  out.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[i] = a[i];
    out[i].translation() = a[i].translation() + (b[i].translation() - a[i].translation()) * f;
    if (a[i].linear() != b[i].linear())
      out[i].linear() = Eigen::Quaterniond(a[i].linear())
                            .slerp(f, Eigen::Quaterniond(b[i].linear()))
                            .toRotationMatrix();
  }
}

void PoseTrack::at(double t, Poses& out) const {
  if (t <= 0) {
    out = waypoints_.front();
  } else if (t >= cum_.back()) {
    out = waypoints_.back();
  } else {
    const std::size_t j = segmentAt(t);
    const double len = cum_[j + 1] - cum_[j];
    if (!(len > 0))
      out = waypoints_[j + 1];
    else
      interpolate(waypoints_[j], waypoints_[j + 1], (t - cum_[j]) / len, out);
  }
}

void PoseTrack::stepPoses(int k, Poses& out) const {
  // A straight track keeps the arithmetic of a straight trajectory exactly.
  if (straight())
    interpolate(waypoints_.front(), waypoints_.back(), static_cast<double>(k) / steps_, out);
  else if (k >= steps_)
    out = waypoints_.back();
  else
    at(step_ * k, out);
}

void PoseTrack::subStepPoses(int k, int s, int substeps, const Poses& p0, const Poses& p1,
                             Poses& out) const {
  const double f = static_cast<double>(s) / substeps;
  if (straight())
    interpolate(p0, p1, f, out);
  else if (s == substeps)
    out = p1;
  else
    at(step_ * (k + f), out);
}

}  // namespace ompl_deform::cost
