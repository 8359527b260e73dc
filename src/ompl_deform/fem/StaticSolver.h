#pragma once
#include <Eigen/Core>
#include <map>
#include <vector>

#include "ompl_deform/fem/FemModel.h"

namespace ompl_deform::fem {

/** \brief Static equilibrium F = K Q (Eq. 3.29) with Dirichlet nodes and point loads.

    Linear models need one sparse LDL^T solve. Corotational models iterate Newton steps
    K_T(x) dx = f_ext + f_el(x) with the consistent tangent K_T (warped stiffness plus the
    derivative of the rotation, FemModel::assembleTangent), so they converge quadratically, and
    a backtracking line search on the total potential. When the full load does not converge,
    the load and prescribed displacements are applied in increments. */
class StaticSolver {
 public:
  /** \brief Outcome of a solve. */
  struct Result {
    /** \brief Nodal displacements stacked as a 3n vector. */
    Eigen::VectorXd displacement;
    /** \brief Elastic energy of the equilibrium state. */
    double energy = 0;
    /** \brief Work of the external loads, f_ext . Q. */
    double externalWork = 0;
    /** \brief Newton iterations used over all load steps (1 for linear models). */
    int iterations = 0;
    /** \brief Load increments that converged (1 when the full load converged directly). */
    int loadSteps = 0;
    /** \brief Final residual norm relative to the load norm. */
    double relativeResidual = 0;
    /** \brief Relative residual before each Newton iteration of the last load step and after
        the last one (its ratios show the convergence rate). */
    std::vector<double> residuals;
  };

  /** \brief Solver for \p model. */
  explicit StaticSolver(FemModelConstPtr model);
  /** \brief Fix \p nodes at their rest positions. */
  void fixNodes(const std::vector<int>& nodes);
  /** \brief Prescribe the displacement of one node (non-homogeneous Dirichlet). */
  void prescribeDisplacement(int node, const Eigen::Vector3d& u);
  /** \brief Prescribe one displacement component (\p axis 0, 1, 2) of a node. */
  void prescribeComponent(int node, int axis, double u);
  /** \brief Add a point load (N) at a node. */
  void addLoad(int node, const Eigen::Vector3d& f);
  /** \brief Body force per unit mass (e.g. gravity, m/s^2), applied through the lumped mass. */
  void setGravity(const Eigen::Vector3d& g) { gravity_ = g; }
  /** \brief Solve until the residual relative to the load norm is below \p tolerance; throws
      FemError if the problem is unconstrained or singular, or if the corotational iteration
      does not converge within \p maxIterations Newton iterations (over all load steps). */
  Result solve(int maxIterations = 200, double tolerance = 1e-9) const;
  /** \brief Stacked external force vector (loads plus gravity). */
  Eigen::VectorXd externalForces() const;

 private:
  void checkNode(int node, const char* what) const;
  FemModelConstPtr model_;
  std::map<int, double> prescribed_;  // DOF index -> displacement
  Eigen::VectorXd loads_;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
};

}  // namespace ompl_deform::fem
