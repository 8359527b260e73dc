#pragma once
#include <Eigen/Core>

#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/Sample.h"
#include "ompl_deform/estimation/SurfaceError.h"

namespace ompl_deform::estimation {

/** \brief Err(E, nu) of one sample (Eq. 4.5 on FEMSim(M, c_t, f_t, E, nu)).

    Since Q(E, nu) = Q(1, nu) / E for the linear model, the unit-modulus solution of the last
    Poisson ratio is cached: changing only E costs no new FEM solve. Not thread safe. */
class SampleObjective {
 public:
  /** \brief Objective of \p sample on \p model; checks the sample (ProbeModel::checkSample).
      Both must outlive this object. */
  SampleObjective(const ProbeModel& model, const Sample& sample, const SurfaceError& error);
  /** \brief Nodal displacements at (E, nu). */
  Eigen::VectorXd displacement(double E, double nu);
  /** \brief Eq. 4.5 at (E, nu), with its registration (warm-started from the previous
      evaluation's); the simulated surface points go to \p simulated if given. */
  SurfaceError::Result evaluate(double E, double nu,
                                std::vector<Eigen::Vector3d>* simulated = nullptr);
  /** \brief Eq. 4.5 at (E, nu). */
  double error(double E, double nu) { return evaluate(E, nu).error; }
  /** \brief Move the assumed contact point to \p contact (the sample's is the start); throws
      EstimationError if it is off the surface. */
  void setContact(const Eigen::Vector3d& contact);
  /** \brief The assumed contact point. */
  const Eigen::Vector3d& contact() const { return contact_; }
  /** \brief The nodal loads of the sample's force at the assumed contact point. */
  const Eigen::VectorXd& loads() const { return loads_; }
  /** \brief The sample. */
  const Sample& sample() const { return sample_; }
  /** \brief The model. */
  const ProbeModel& model() const { return model_; }
  /** \brief FEM solves run so far. */
  int solves() const { return solves_; }

 private:
  const ProbeModel& model_;
  const Sample& sample_;
  const SurfaceError& error_;
  Eigen::Vector3d contact_;
  Eigen::VectorXd loads_;
  double cachedNu_ = -1;
  Eigen::VectorXd unit_;  // Q(1, cachedNu_)
  Eigen::Isometry3d registration_ = Eigen::Isometry3d::Identity();
  int solves_ = 0;
};

}  // namespace ompl_deform::estimation
