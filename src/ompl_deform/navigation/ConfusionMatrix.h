#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/navigation/BeamClassifier.h"
#include "ompl_deform/navigation/BeamModel.h"
#include "ompl_deform/navigation/LaserSimulator.h"
#include "ompl_deform/navigation/TraversalRecorder.h"

namespace ompl_deform::navigation {

/** \brief Confusion matrix of the beam classification deformable / other (thesis Tables 6.1
    and 6.2): beams counted by true and predicted class. */
class ConfusionMatrix {
 public:
  /** \brief Count one beam whose true class is deformable (\p deformable) or the other class,
      predicted deformable (\p predictedDeformable) or not. */
  void add(bool deformable, bool predictedDeformable) {
    ++counts_[deformable ? 0 : 1][predictedDeformable ? 0 : 1];
  }
  /** \brief Beams of true class \p deformable predicted as \p predictedDeformable. */
  std::size_t count(bool deformable, bool predictedDeformable) const {
    return counts_[deformable ? 0 : 1][predictedDeformable ? 0 : 1];
  }
  /** \brief Beams of true class \p deformable. */
  std::size_t total(bool deformable) const {
    return count(deformable, true) + count(deformable, false);
  }
  /** \brief count() / total() of the true class (0 without beams of that class). */
  double rate(bool deformable, bool predictedDeformable) const;
  /** \brief Add the counts of \p other. */
  ConfusionMatrix& operator+=(const ConfusionMatrix& other);
  /** \brief The matrix as the thesis prints it: columns the true class, rows the predicted
      one, each cell with its percentage of the column, and a Total row; \p otherName names
      the other class (e.g. "Non-deformable", "Dynamic"). */
  std::string table(const std::string& otherName) const;

 private:
  std::array<std::array<std::size_t, 2>, 2> counts_{};  // [true][predicted], 0 = deformable
};

/** \brief Leave-one-out evaluation of the beam classification (thesis 6.4.2, Tables 6.1 and
    6.2): for each recording k, learnSensorModel() on all the others (cells of \p resolution
    m, \p halfSize), a BeamClassifier with that model at the recordings' reference object
    pose, \p mapScanner, \p beamModel and \p options, and Eq. 6.4
    with \p threshold on every scan of k
    where the model applies; the beams labelled Deformable count as deformable, those labelled
    \p other as the other class, all others are left out. Returns the sum over k. Throws
    NavigationError for fewer than 2 recordings. */
ConfusionMatrix leaveOneOut(const std::vector<Traversal>& recordings,
                            std::shared_ptr<const LaserSimulator> mapScanner,
                            const BeamModel& beamModel, double resolution, double halfSize,
                            BeamClass other, double threshold = 0.5,
                            const BeamClassifier::Options& options = {});

}  // namespace ompl_deform::navigation
