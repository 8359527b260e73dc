#pragma once
#include <Eigen/Core>
#include <vector>

#include "ompl_deform/fem/FemModel.h"
#include "ompl_deform/fem/LaggedCholeskyPreconditioner.h"

namespace ompl_deform::fem {

/** \brief Time integration scheme for M Q'' + D Q' + K Q = F (Eq. 3.30). */
enum class Integrator {
  /** \brief Position Verlet of Eq. 3.10 with lumped masses; explicit, needs dt below the
      stability limit 2 / omega_max (about h_min / wave speed), which the simulator checks
      on construction. */
  Verlet,
  /** \brief Linearised backward Euler (one Newton step per time step, Baraff & Witkin 1998)
      solved with conjugate gradients; stable for stiff materials at planner time steps. */
  BackwardEuler
};

/** \brief Settings of a dynamic simulation. */
struct DynamicSettings {
  /** \brief Time step in s. */
  double timeStep = 1e-3;
  /** \brief Integration scheme. */
  Integrator integrator = Integrator::BackwardEuler;
  /** \brief Body acceleration (gravity) in m/s^2. */
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  /** \brief Relative residual at which CG stops (backward Euler). */
  double solverTolerance = 1e-6;
  /** \brief Maximum CG iterations per step (backward Euler). */
  int maxSolverIterations = 200;
  /** \brief Maximum iterations of the warm-started rotation extraction per step. Rotations
      change little per step and every step refines the previous one, so 2 suffice. */
  int rotationIterations = 2;
  /** \brief Backward Euler: precondition CG with a lagged sparse Cholesky factor of the step
      matrix (refreshed when CG needs more than refactorIterations or the set of constrained
      DOFs changes); false uses Jacobi. */
  bool laggedCholesky = true;
  /** \brief CG iterations above which the lagged factor is refreshed for the next step. */
  int refactorIterations = 6;
  /** \brief Rotation update (rad) below which the rotation extraction stops early. */
  double rotationTolerance = 1e-9;
  /** \brief Throw FemError in validate() naming the field if a value is invalid. */
  void validate() const;
};

/** \brief Dynamic FEM simulation of one object with fixed, kinematic and loaded nodes.

    Fixed nodes stay at their rest positions. Kinematic nodes reach a prescribed position at
    the end of the next step; contact nodes end it on a prescribed plane, sliding freely along
    it (used for robot contact). Targets and planes apply to one step only. */
class DynamicSimulator {
 public:
  /** \brief Simulator at rest for \p model. Throws FemError if a setting is invalid or, for
      Verlet, if the time step exceeds stableTimeStep() (such a run would blow up). */
  DynamicSimulator(FemModelConstPtr model, const DynamicSettings& settings = {});
  /** \brief Fix nodes at their rest positions for the rest of the simulation. */
  void fixNodes(const std::vector<int>& nodes);
  /** \brief Prescribe where \p node is after the next step(). */
  void setKinematicTarget(int node, const Eigen::Vector3d& position);
  /** \brief Frictionless sliding contact for the next step(): \p node ends the step on the
      plane through \p point with unit \p normal, free to slide along it. Backward Euler
      constrains only the normal velocity (Baraff & Witkin 1998): the node's DOFs are solved in
      the basis [normal, tangent, tangent]; Verlet projects the node onto the plane. Ignored
      for fixed and kinematic nodes. */
  void setContactPlane(int node, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  /** \brief Constant external point force (N) on \p node for all later steps. */
  void setExternalForce(int node, const Eigen::Vector3d& force);
  /** \brief Advance one time step. Throws FemError if the state becomes non-finite. A step
      from exact rest with no kinematic targets, point forces or gravity is skipped (it would
      leave the state exactly unchanged). */
  void step();
  /** \brief Current positions (3n). */
  const Eigen::VectorXd& positions() const { return x_; }
  /** \brief Current velocities (3n). */
  const Eigen::VectorXd& velocities() const { return v_; }
  /** \brief Overwrite the state; velocities default to zero. */
  void setState(const Eigen::VectorXd& positions, const Eigen::VectorXd& velocities = {});
  /** \brief Positions minus rest positions. */
  Eigen::VectorXd displacement() const { return x_ - model_->restPositions(); }
  /** \brief Elastic energy of the current state (the deformation cost, thesis 5.1). */
  double elasticEnergy(std::vector<double>* perElement = nullptr) const;
  /** \brief The same value as elasticEnergy(), keeping the refined rotations for the next
      step(), which then does not extract them again (identical results, less work). */
  double updateElasticEnergy();
  /** \brief Kinetic energy 0.5 v^T M v. */
  double kineticEnergy() const;
  /** \brief Simulated time in s. */
  double time() const { return time_; }
  /** \brief CG iterations of the last backward Euler step. */
  int lastSolverIterations() const { return lastIterations_; }
  /** \brief Number of lagged Cholesky factorisations so far. */
  int factorisations() const { return factorisations_; }
  /** \brief The model. */
  const FemModel& model() const { return *model_; }
  /** \brief Verlet only: largest stable time step (2 / omega_max)(sqrt(1 + xi^2) - xi) of
      central differences with the damping ratio xi = (a / omega_max + b omega_max) / 2 of
      the highest mode; 0 for backward Euler. */
  double stableTimeStep() const { return stableTimeStep_; }
  /** \brief The settings. */
  const DynamicSettings& settings() const { return settings_; }
  /** \brief True for nodes fixed by fixNodes(). */
  bool isFixed(int node) const { return fixed_[node] != 0; }

 private:
  void stepVerlet();
  void stepBackwardEuler();
  void checkNode(int node, const char* what) const;
  void refreshRotations();  // rot_ for x_, extracted at most once per state
  Eigen::VectorXd externalForces() const;

  FemModelConstPtr model_;
  DynamicSettings settings_;
  Eigen::VectorXd x_, v_, xPrev_;
  std::vector<char> fixed_;
  std::vector<std::pair<int, Eigen::Vector3d>> targets_;
  std::vector<std::pair<int, Eigen::Vector3d>> forces_;
  struct ContactPlane {
    int node;
    Eigen::Vector3d point, normal;
  };
  std::vector<ContactPlane> planes_;
  // Rotates A_, b and dvGuess_ of the contact nodes to their [n t1 t2] bases (returned).
  std::vector<Eigen::Matrix3d> rotateToContactBases(Eigen::VectorXd& b, std::vector<char>& contact);
  RotationState rot_;
  FemModel::SparseMatrix A_;
  std::vector<int> diagonal_, transpose_;  // value indices in A_ (symmetric pattern)
  Eigen::VectorXd dvGuess_;
  std::unique_ptr<LaggedCholeskyPreconditioner::Factor> factor_;
  bool refactor_ = true, factorOk_ = false;
  bool atRest_ = true;             // x == rest and v == 0 exactly
  bool rotationsCurrent_ = false;  // rot_ already refined for x_ (updateElasticEnergy)
  std::vector<char> factorConstrained_;
  double time_ = 0;
  double stableTimeStep_ = 0;
  int lastIterations_ = 0;
  int factorisations_ = 0;
};

}  // namespace ompl_deform::fem
