#include "ompl_deform/navigation/MonteCarloLocalization.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

MonteCarloLocalization::MonteCarloLocalization(std::shared_ptr<const LaserSimulator> mapScanner,
                                               const BeamModel& beamModel, const Settings& settings,
                                               std::uint32_t seed)
    : scanner_(std::move(mapScanner)), beamModel_(beamModel), settings_(settings), rng_(seed) {
  if (!scanner_) throw NavigationError("localisation: no map scanner");
  if (settings_.particles == 0 || settings_.beamStride == 0 || !(settings_.translationNoise >= 0) ||
      !(settings_.rotationNoise >= 0) || !(settings_.baseNoise >= 0))
    throw NavigationError(
        "localisation: particles and beam stride must be positive, noise levels >= 0");
}

void MonteCarloLocalization::initialise(const Eigen::Vector3d& pose, const Eigen::Vector3d& sd) {
  std::normal_distribution<double> n(0.0, 1.0);
  particles_.resize(settings_.particles);
  for (auto& p : particles_)
    p = pose + Eigen::Vector3d(sd.x() * n(rng_), sd.y() * n(rng_), sd.z() * n(rng_));
  weights_.assign(particles_.size(), 1.0 / particles_.size());
}

void MonteCarloLocalization::predict(const Eigen::Vector3d& delta) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double dist = delta.head<2>().norm();
  const double st = settings_.translationNoise * dist + settings_.baseNoise;
  const double sr = settings_.rotationNoise * (std::abs(delta.z()) + dist) + settings_.baseNoise;
  for (auto& p : particles_) {
    const double dx = delta.x() + st * n(rng_), dy = delta.y() + st * n(rng_);
    const double c = std::cos(p.z()), s = std::sin(p.z());
    p.x() += c * dx - s * dy;
    p.y() += s * dx + c * dy;
    p.z() = std::remainder(p.z() + delta.z() + sr * n(rng_), 2 * M_PI);
  }
}

unsigned MonteCarloLocalization::update(const LaserScan& scan, const std::vector<bool>& ignore) {
  if (particles_.empty()) throw NavigationError("localisation: initialise() first");
  const LaserSettings& ls = scanner_->settings();
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < scan.beams.size(); i += settings_.beamStride)
    if (ignore.empty() || !ignore.at(i)) used.push_back(i);
  if (used.empty()) return 0;
  std::vector<double> logw(particles_.size());
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const Eigen::Vector3d& p = particles_[k];
    const double c = std::cos(p.z()), s = std::sin(p.z());
    const Eigen::Vector2d origin(p.x() + c * ls.mountOffset.x() - s * ls.mountOffset.y(),
                                 p.y() + s * ls.mountOffset.x() + c * ls.mountOffset.y());
    double lw = std::log(std::max(weights_[k], 1e-300));
    for (const std::size_t i : used) {
      const double a = p.z() + scan.beams[i].angle;
      const double expected =
          std::min(ls.maxRange, scanner_->rayMap(origin, {std::cos(a), std::sin(a)}, ls.maxRange));
      lw += std::log(std::max(beamModel_.probability(scan.beams[i].range, expected), 1e-300));
    }
    logw[k] = lw;
  }
  const double top = *std::max_element(logw.begin(), logw.end());
  double sum = 0;
  for (std::size_t k = 0; k < particles_.size(); ++k) sum += weights_[k] = std::exp(logw[k] - top);
  double sq = 0;
  for (auto& w : weights_) {
    w /= sum;
    sq += w * w;
  }
  if (1.0 / sq < 0.5 * particles_.size()) resample();
  return static_cast<unsigned>(used.size());
}

void MonteCarloLocalization::resample() {
  const std::size_t n = particles_.size();
  std::vector<Eigen::Vector3d> next(n);
  std::uniform_real_distribution<double> u(0.0, 1.0 / n);
  const double r = u(rng_);
  double c = weights_[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const double target = r + static_cast<double>(m) / n;
    while (target > c && i + 1 < n) c += weights_[++i];
    next[m] = particles_[i];
  }
  particles_ = std::move(next);
  weights_.assign(n, 1.0 / n);
}

Eigen::Vector3d MonteCarloLocalization::estimate() const {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  double cs = 0, sn = 0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    m.head<2>() += weights_[k] * particles_[k].head<2>();
    cs += weights_[k] * std::cos(particles_[k].z());
    sn += weights_[k] * std::sin(particles_[k].z());
  }
  m.z() = std::atan2(sn, cs);
  return m;
}

}  // namespace ompl_deform::navigation
