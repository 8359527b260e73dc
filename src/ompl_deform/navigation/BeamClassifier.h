#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "ompl_deform/navigation/BeamModel.h"
#include "ompl_deform/navigation/DeformableSensorModel.h"
#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief How a BeamClassifier reads the learnt models (the defaults are the thesis's Eq. 6.4
    and 6.5). */
struct BeamClassifierOptions {
  /** \brief Pseudo count of DeformableSensorModel::prior() (>= 0; 0: Eq. 6.5, under which a
      prior of 1 classifies every range as deformable however far from the learnt mean). */
  double priorPseudoCount = 0;
  /** \brief Where the robot's cell was never visited in training, use the nearest visited
      cell within this many cells (DeformableSensorModel::nearestVisited; 0: none). */
  unsigned searchRadius = 0;
};

/** \brief Classifies laser beams as observing a deformable object or not (thesis 6.4.2,
    Eq. 6.4): p(c_i | x, z_i) = p(z_i | x, c_i) p(c_i | x) / (p(z_i | x, c_i) p(c_i | x) +
    p(z_i | x, not c_i) (1 - p(c_i | x))), with p(z_i | x, c_i) and p(c_i | x) from the
    learnt DeformableSensorModel of each placed object (the largest posterior over the models
    that apply at x) and p(z_i | x, not c_i) from the BeamModel on the static map (expected
    range by LaserSimulator::rayMap). A beam is deformable if the posterior exceeds the
    threshold (0.5 in the thesis). */
class BeamClassifier {
 public:
  /** \brief A learnt model placed at an object's world pose. */
  struct PlacedModel {
    /** \brief The model. */
    DeformableSensorModelConstPtr model;
    /** \brief World pose of the object. */
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  /** \brief How the learnt models are read. */
  using Options = BeamClassifierOptions;
  /** \brief Classifier with the static-map scanner \p mapScanner (its map and settings give
      the expected ranges), \p beamModel, the placed \p models and \p options. */
  BeamClassifier(std::shared_ptr<const LaserSimulator> mapScanner, const BeamModel& beamModel,
                 std::vector<PlacedModel> models, const Options& options = {});
  /** \brief Eq. 6.4 for one beam from its three terms (0 if the denominator is 0). */
  static double posterior(double likelihoodDeformable, double prior, double likelihoodStatic);
  /** \brief p(c_i | x, z_i) of every beam of \p scan taken at robot pose \p robotPose. */
  std::vector<double> probabilities(const LaserScan& scan, const Eigen::Vector3d& robotPose) const;
  /** \brief probabilities() > \p threshold per beam. */
  std::vector<bool> classify(const LaserScan& scan, const Eigen::Vector3d& robotPose,
                             double threshold = 0.5) const;

 private:
  std::shared_ptr<const LaserSimulator> mapScanner_;
  BeamModel beamModel_;
  std::vector<PlacedModel> models_;
  Options options_;
};

}  // namespace ompl_deform::navigation
