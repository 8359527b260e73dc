#include "ompl_deform/navigation/BeamClassifier.h"

#include <algorithm>
#include <cmath>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

BeamClassifier::BeamClassifier(std::shared_ptr<const LaserSimulator> mapScanner,
                               const BeamModel& beamModel, std::vector<PlacedModel> models,
                               const Options& options)
    : mapScanner_(std::move(mapScanner)),
      beamModel_(beamModel),
      models_(std::move(models)),
      options_(options) {
  if (!mapScanner_) throw NavigationError("beam classifier: no map scanner");
  if (!(options_.priorPseudoCount >= 0) || !std::isfinite(options_.priorPseudoCount))
    throw NavigationError("beam classifier: the prior pseudo count must be finite and >= 0");
  for (const auto& m : models_)
    if (!m.model || m.model->beams() != mapScanner_->settings().beams)
      throw NavigationError("beam classifier: every sensor model needs the scanner's " +
                            std::to_string(mapScanner_->settings().beams) + " beams");
}

double BeamClassifier::posterior(double likelihoodDeformable, double prior,
                                 double likelihoodStatic) {
  const double num = likelihoodDeformable * prior;
  const double den = num + likelihoodStatic * (1 - prior);
  return den > 0 ? num / den : 0.0;
}

std::vector<double> BeamClassifier::probabilities(const LaserScan& scan,
                                                  const Eigen::Vector3d& robotPose) const {
  std::vector<double> out(scan.beams.size(), 0.0);
  std::vector<long> cells;
  for (const auto& m : models_) {
    const long cell = m.model->cellOf(robotPose, m.pose);
    const long near = options_.searchRadius > 0 && cell >= 0
                          ? m.model->nearestVisited(cell, options_.searchRadius)
                          : -1;
    cells.push_back(near >= 0 ? near : cell);
  }
  if (std::all_of(cells.begin(), cells.end(), [](long c) { return c < 0; })) return out;
  const double maxRange = mapScanner_->settings().maxRange;
  const Eigen::Vector2d origin = scan.pose.head<2>();
  for (std::size_t i = 0; i < scan.beams.size(); ++i) {
    const Beam& b = scan.beams[i];
    const double a = scan.pose.z() + b.angle;
    const double expected =
        std::min(maxRange, mapScanner_->rayMap(origin, {std::cos(a), std::sin(a)}, maxRange));
    const double pStatic = beamModel_.probability(b.range, expected);
    for (std::size_t k = 0; k < models_.size(); ++k) {
      if (cells[k] < 0) continue;
      const auto beam = static_cast<unsigned>(i);
      out[i] = std::max(
          out[i],
          posterior(models_[k].model->likelihood(cells[k], beam, b.range),
                    models_[k].model->prior(cells[k], beam, options_.priorPseudoCount), pStatic));
    }
  }
  return out;
}

std::vector<bool> BeamClassifier::classify(const LaserScan& scan, const Eigen::Vector3d& robotPose,
                                           double threshold) const {
  const std::vector<double> p = probabilities(scan, robotPose);
  std::vector<bool> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i] > threshold;
  return out;
}

}  // namespace ompl_deform::navigation
