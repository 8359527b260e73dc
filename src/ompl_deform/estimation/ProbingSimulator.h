#pragma once
#include <Eigen/Core>
#include <random>
#include <vector>

#include "ompl_deform/estimation/NoiseModel.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/Sample.h"

namespace ompl_deform::estimation {

/** \brief Synthetic probing experiment of thesis 4.1.3 / 4.4.1 on a ProbeModel with known
    material: the object stands on the table, a probe pushes a contact point down and each
    step yields a Sample (observed surface points, contact point, force) with the noise of a
    NoiseModel. Force noise acts along the force direction (a draw leaving less than 1 % of
    the force is redrawn, so forces keep pushing); contact noise moves the reported contact
    point perpendicular to the force; depth noise perturbs every observed point. */
class ProbingSimulator {
 public:
  /** \brief Probing options (thesis 4.1.3). */
  struct ProbeOptions {
    /** \brief Probe advance per step (m). */
    double step = 0.01;
    /** \brief Stop once the force would exceed this (N). */
    double maxForce = 30;
    /** \brief Stop once the probe would move farther than this (m). */
    double maxDepth = 0.1;
  };

  /** \brief Simulator on \p model with true Young's modulus \p E (Pa) and Poisson ratio
      \p nu. */
  ProbingSimulator(ProbeModelConstPtr model, double E, double nu, const NoiseModel& noise);
  /** \brief Probe at the free surface node nearest \p contact, pushing it down in steps until
      the force exceeds maxForce or the depth maxDepth: one sample per step. */
  std::vector<Sample> probe(const Eigen::Vector3d& contact, const ProbeOptions& options);
  /** \brief One sample with force \p force applied at the node nearest \p contact. */
  Sample sampleAtForce(const Eigen::Vector3d& contact, const Eigen::Vector3d& force);

 private:
  Sample observe(const Eigen::VectorXd& Q, int node, const Eigen::Vector3d& force);

  ProbeModelConstPtr model_;
  double E_, nu_;
  NoiseModel noise_;
  std::mt19937_64 rng_;
  int count_ = 0;
};

}  // namespace ompl_deform::estimation
