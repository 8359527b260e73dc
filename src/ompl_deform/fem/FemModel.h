#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "ompl_deform/fem/Material.h"
#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief Element formulation: small-strain linear, or corotational (Mueller & Gross 2004). */
enum class Formulation { Linear, Corotational };

/** \brief Per-element rotations of a deformed state; warm start for the next extraction. */
struct RotationState {
  /** \brief One unit quaternion per tet (identity for the linear formulation). */
  std::vector<Eigen::Quaterniond> rotations;
};

/** \brief Linear-elastic tetrahedral FEM model of one object (thesis 3.2.2).

    Precomputes per tet the strain matrix B (Eq. 3.23) and stiffness K_e = V_e B^T C B
    (Eq. 3.24). Positions are stacked 3n vectors. For the corotational formulation the
    element force is f_e = -R K_e (R^T x_e - X_e) (Eq. 3.31) with R the rotation of the polar
    decomposition of the deformation gradient; the stiffness is the warped R K_e R^T.
    All methods are const and thread safe; deformed-state data lives in RotationState. */
class FemModel {
 public:
  /** \brief 12 x 12 element stiffness. */
  using Matrix12d = Eigen::Matrix<double, 12, 12>;
  /** \brief 6 x 12 element strain-displacement matrix. */
  using Matrix6x12d = Eigen::Matrix<double, 6, 12>;
  /** \brief Row-major sparse matrix used for global systems. */
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  /** \brief Build the model; validates the material. */
  FemModel(TetMeshConstPtr mesh, const Material& material,
           Formulation formulation = Formulation::Corotational);

  /** \brief The mesh. */
  const TetMesh& mesh() const { return *mesh_; }
  /** \brief The material. */
  const Material& material() const { return material_; }
  /** \brief The element formulation. */
  Formulation formulation() const { return formulation_; }
  /** \brief 3 x number of nodes. */
  int numDofs() const { return 3 * mesh_->numNodes(); }
  /** \brief Rest positions stacked as a 3n vector. */
  const Eigen::VectorXd& restPositions() const { return rest_; }
  /** \brief Lumped mass per DOF (density * volume / 4 per node, repeated for x, y, z). */
  const Eigen::VectorXd& lumpedMass() const { return mass_; }
  /** \brief Isotropic elasticity matrix C of Eq. 3.16. */
  Eigen::Matrix<double, 6, 6> elasticityMatrix() const;
  /** \brief Rest stiffness K_e of tet \p e. */
  const Matrix12d& elementStiffness(int e) const { return elements_[e].K; }
  /** \brief Strain matrix B of tet \p e. */
  const Matrix6x12d& strainMatrix(int e) const { return elements_[e].B; }

  /** \brief A rotation state with identity rotations for every tet. */
  RotationState identityRotations() const;
  /** \brief Extract per-tet rotations of positions \p x into \p state, warm-started from its
      contents; no-op for the linear formulation. \p maxIterations bounds the iterative polar
      decomposition, which stops once its rotation update is below \p tolerance (rad).
      decomposition. */
  void updateRotations(const Eigen::VectorXd& x, RotationState& state, int maxIterations = 20,
                       double tolerance = 1e-15) const;
  /** \brief Restoring elastic forces f = -dLambda/dx at \p x into \p f (resized to 3n). */
  void elasticForces(const Eigen::VectorXd& x, const RotationState& state,
                     Eigen::VectorXd& f) const;
  /** \brief Adds -K v (warped stiffness times \p v) into \p f; used for Rayleigh damping. */
  void addStiffnessProduct(const Eigen::VectorXd& v, const RotationState& state, double scale,
                           Eigen::VectorXd& f) const;
  /** \brief Highest natural angular frequency (rad/s) of the unconstrained lumped-mass system
      at rest, sqrt of the largest eigenvalue of M^-1 K, by \p iterations power iterations
      (converges from below). */
  double highestFrequency(int iterations = 100) const;
  /** \brief Elastic energy of tet \p e (Eq. 3.24, in the corotated frame if corotational). */
  double elementEnergy(int e, const Eigen::VectorXd& x, const RotationState& state) const;
  /** \brief Total elastic energy; optionally writes the per-tet energies. */
  double energy(const Eigen::VectorXd& x, const RotationState& state,
                std::vector<double>* perElement = nullptr) const;

  /** \brief Global matrix with the stiffness sparsity pattern, all values zero. */
  const SparseMatrix& stiffnessPattern() const { return pattern_; }
  /** \brief Assemble the (warped) global stiffness into \p K, which must carry the pattern of
      stiffnessPattern(); values are overwritten, sum of R K_e R^T. */
  void assembleStiffness(const RotationState& state, SparseMatrix& K) const;
  /** \brief Assemble the consistent tangent -d f_el / dx at \p x into \p K (pattern of
      stiffnessPattern()): the warped stiffness plus the derivative of the rotation, which
      restores Newton's quadratic convergence under large rotations. \p state must hold the
      converged polar rotations of \p x. With \p project the rotation term of each tet is
      clipped to be positive semi-definite, so the tangent is positive definite wherever the
      warped stiffness is. Equals assembleStiffness() for the linear formulation. */
  void assembleTangent(const Eigen::VectorXd& x, const RotationState& state, SparseMatrix& K,
                       bool project = false) const;

 private:
  struct Element {
    std::array<int, 4> nodes;
    double volume;
    Eigen::Matrix3d restInverse;  // inverse of [X1-X0, X2-X0, X3-X0]
    Eigen::Matrix<double, 12, 1> rest;
    Matrix6x12d B;
    Matrix12d K;
    Eigen::Matrix<double, 3, 4> grad;  // shape-function gradients, one column per node
    Eigen::Matrix4d gradDot;           // V mu grad_a . grad_b (rotation invariant)
    std::array<int, 16> blockOffset;   // value index of (row 3a, col 3b) for local nodes a, b
  };
  void buildPattern();
  Eigen::Matrix3d corotatedStrain(const Eigen::VectorXd& x, const Element& el,
                                  const Eigen::Matrix3d& R) const;

  TetMeshConstPtr mesh_;
  Material material_;
  Formulation formulation_;
  Eigen::VectorXd rest_;
  Eigen::VectorXd mass_;
  std::vector<Element> elements_;
  SparseMatrix pattern_;
  std::vector<int> rowStride_;  // per node-row block: value distance between rows 3i and 3i+1
  double lambda_ = 0, mu_ = 0;  // Lame parameters of the material
};

/** \brief Shared pointer to an FEM model. */
using FemModelConstPtr = std::shared_ptr<const FemModel>;

/** \brief Rotation of the polar decomposition of \p A, refined in place in \p q.

    Iterative method of Mueller et al. 2016 ("A robust method to extract the rotational part of
    deformations"): hand-written because it warm-starts from the previous step's rotation,
    which makes it several times cheaper than an SVD per tet per step. */
void extractRotation(const Eigen::Matrix3d& A, Eigen::Quaterniond& q, int maxIterations,
                     double tolerance = 1e-15);

}  // namespace ompl_deform::fem
