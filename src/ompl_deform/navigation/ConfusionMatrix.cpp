#include "ompl_deform/navigation/ConfusionMatrix.h"

#include <iomanip>
#include <sstream>

#include "ompl_deform/navigation/BeamClassifier.h"
#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {

double ConfusionMatrix::rate(bool deformable, bool predictedDeformable) const {
  const std::size_t n = total(deformable);
  return n == 0 ? 0.0 : static_cast<double>(count(deformable, predictedDeformable)) / n;
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& other) {
  for (int t = 0; t < 2; ++t)
    for (int p = 0; p < 2; ++p) counts_[t][p] += other.counts_[t][p];
  return *this;
}

std::string ConfusionMatrix::table(const std::string& otherName) const {
  std::ostringstream o;
  auto cell = [&](bool t, bool p) {
    std::ostringstream c;
    c << count(t, p) << " (" << std::fixed << std::setprecision(1) << 100 * rate(t, p) << "%)";
    return c.str();
  };
  const int w = 18;
  o << std::left << std::setw(w) << "" << std::setw(w) << ""
    << "True class\n"
    << std::setw(w) << "" << std::setw(w) << "" << std::setw(w) << "Deformable" << otherName << "\n"
    << std::setw(w) << "Predicted class" << std::setw(w) << "Deformable" << std::setw(w)
    << cell(true, true) << cell(false, true) << "\n"
    << std::setw(w) << "" << std::setw(w) << otherName << std::setw(w) << cell(true, false)
    << cell(false, false) << "\n"
    << std::setw(w) << "" << std::setw(w) << "Total" << std::setw(w) << total(true) << total(false)
    << "\n";
  return o.str();
}

ConfusionMatrix leaveOneOut(const std::vector<Traversal>& recordings,
                            std::shared_ptr<const LaserSimulator> mapScanner,
                            const BeamModel& beamModel, double resolution, double halfSize,
                            BeamClass other, double threshold,
                            const BeamClassifier::Options& options) {
  if (recordings.size() < 2)
    throw NavigationError("leave-one-out: needs at least 2 recordings, got " +
                          std::to_string(recordings.size()));
  ConfusionMatrix sum;
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    if (recordings[k].scans.empty()) continue;
    std::vector<Traversal> training;
    for (std::size_t j = 0; j < recordings.size(); ++j)
      if (j != k) training.push_back(recordings[j]);
    auto model = std::make_shared<const DeformableSensorModel>(
        learnSensorModel(training, resolution, halfSize));
    const Eigen::Isometry3d& pose = recordings[k].scans.front().objectPose;
    const BeamClassifier classifier(mapScanner, beamModel, {{model, pose}}, options);
    for (const auto& s : recordings[k].scans) {
      if (model->cellOf(s.robotPose, s.objectPose) < 0) continue;
      const std::vector<bool> predicted = classifier.classify(s.scan, s.robotPose, threshold);
      for (std::size_t i = 0; i < predicted.size(); ++i) {
        const BeamClass label = s.scan.beams[i].label;
        if (label == BeamClass::Deformable || label == other)
          sum.add(label == BeamClass::Deformable, predicted[i]);
      }
    }
  }
  return sum;
}

}  // namespace ompl_deform::navigation
