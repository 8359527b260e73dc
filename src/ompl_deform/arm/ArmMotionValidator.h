#pragma once
#include <ompl/base/MotionValidator.h>
#include <memory>
#include <utility>

#include "ompl_deform/arm/ArmValidityChecker.h"

namespace ompl_deform::arm {

/** \brief Certified motion check of an arm: a straight motion in configuration space is
    accepted only if the arm is free, with every shape grown by a margin m, at configurations
    at most step() apart (both ends included). No point of the arm moves farther than
    sweepBound() * d for a configuration change of distance d (sum over joints of the joint's
    change times the largest distance of a point beyond it from the joint), so with
    step() = 2 m / sweepBound() every configuration between two checked ones is within m of a
    checked one and the exact arm is free along the whole motion, against the obstacles and
    itself. With minChecks() > 0 at least that many configurations are checked per motion
    (the thesis's fixed count of 50 per edge), never fewer than the certified ones. Thread
    safe. */
class ArmMotionValidator : public ompl::base::MotionValidator {
 public:
  /** \brief Validator over \p si with the grown-shape checker \p inflated (margin > 0),
      checking at least \p minChecks configurations per motion (0: the certified ones). */
  ArmMotionValidator(const ompl::base::SpaceInformationPtr& si,
                     std::shared_ptr<const ArmValidityChecker> inflated, unsigned minChecks = 0);
  /** \brief True if the motion s1 -> s2 is free (see the class comment). */
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /** \brief As above; on failure \p lastValid gets the last checked free configuration. */
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
  /** \brief Largest workspace displacement per unit of configuration distance. */
  double sweepBound() const { return sweep_; }
  /** \brief Largest configuration distance between checked configurations. */
  double step() const { return step_; }
  /** \brief Least number of configurations checked per motion (both ends included). */
  unsigned minChecks() const { return minChecks_; }
  /** \brief A bound of the workspace motion per unit of configuration distance of \p model's
      chain (the Euclidean norm of the per-joint lever arms; 1 per prismatic joint). */
  static double sweepBound(const RobotModel& model);

 private:
  std::shared_ptr<const ArmValidityChecker> checker_;
  double sweep_ = 0, step_ = 0;
  unsigned minChecks_ = 0;
};

}  // namespace ompl_deform::arm
