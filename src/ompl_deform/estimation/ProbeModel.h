#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <array>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "ompl_deform/estimation/Sample.h"
#include "ompl_deform/fem/FemModel.h"
#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::estimation {

/** \brief The simulation FEMSim(M, c_t, f_t, E, nu) of thesis 4.2.1 and its sensitivities.

    The object's tet mesh stands on a table: the nodes within tableTolerance of the lowest z
    are fixed. A force is applied as a point load at the free surface node nearest to the
    contact point and the static equilibrium F = K(E, nu) Q (Eq. 4.2) of the linear
    small-strain model is solved with fem::StaticSolver. The surface is observed through
    surface points: every surface node of a triangle not lying on the table plus the interior
    points of a barycentric lattice on each such triangle, so that a simulated surface point
    is a fixed linear combination of three nodal displacements.

    The estimators solve through solveLoads, which caches the factorisation of K(1, nu);
    the probing simulation uses fem::StaticSolver. K is linear in E, so Q(E, nu) = Q(1, nu) / E and
   dQ/dE = -Q / E; dQ/dnu solves K dQ/dnu = -(dK/dnu) Q with dK_e/dnu = V_e B_e^T (dC/dnu) B_e from
   the derivatives of the Lame parameters. */
class ProbeModel {
 public:
  /** \brief Parameters. */
  struct Options {
    /** \brief Nodes with z below the lowest z plus this are fixed (m). */
    double tableTolerance = 1e-6;
    /** \brief Lattice divisions per triangle edge for the surface points (>= 1; 1 gives the
        surface nodes only, n gives (n - 1)(n - 2) / 2 interior points per triangle). */
    int latticeDivisions = 6;
    /** \brief A contact point farther than this from every free surface node is an error (m).
     */
    double maxContactDistance = 0.05;
    /** \brief Density of the simulated material (kg/m^3; does not affect statics). */
    double density = 100;
  };
  /** \brief One surface point: three nodes and barycentric weights. */
  struct SurfacePoint {
    /** \brief Node indices. */
    std::array<int, 3> nodes;
    /** \brief Weights summing to one. */
    Eigen::Vector3d weights;
  };

  /** \brief Model of \p mesh; throws EstimationError for bad options or if no node is free. */
  ProbeModel(fem::TetMeshConstPtr mesh, const Options& options);
  /** \brief Model with default options. */
  explicit ProbeModel(fem::TetMeshConstPtr mesh) : ProbeModel(std::move(mesh), Options()) {}

  /** \brief The mesh. */
  const fem::TetMesh& mesh() const { return *mesh_; }
  /** \brief Shared pointer to the mesh. */
  const fem::TetMeshConstPtr& meshPtr() const { return mesh_; }
  /** \brief The options. */
  const Options& options() const { return options_; }
  /** \brief Nodes fixed on the table. */
  const std::vector<int>& fixedNodes() const { return fixed_; }
  /** \brief The observed surface points. */
  const std::vector<SurfacePoint>& surfacePoints() const { return points_; }
  /** \brief Positions of the surface points for nodal displacements \p Q (3n). */
  std::vector<Eigen::Vector3d> surfacePositions(const Eigen::VectorXd& Q) const;
  /** \brief Displacements of the surface points for nodal displacements \p dQ, stacked 3m. */
  Eigen::VectorXd surfaceDisplacements(const Eigen::VectorXd& dQ) const;

  /** \brief Free surface node nearest to \p contact; throws EstimationError naming \p record
      if it is farther than maxContactDistance or \p contact is not finite. */
  int contactNode(const Eigen::Vector3d& contact, const std::string& record) const;
  /** \brief Nodal load vector (3n) of force \p force applied at \p contact: the contact is
      projected onto the nearest observed surface triangle and the force split over its
      nodes by barycentric weights (the share of fixed nodes goes to the table). Throws
      EstimationError naming \p record if the contact is farther than maxContactDistance
      from that triangle or not finite. */
  Eigen::VectorXd contactLoad(const Eigen::Vector3d& contact, const Eigen::Vector3d& force,
                              const std::string& record) const;
  /** \brief Area-weighted outward normal of the surface at \p node (unit length). */
  Eigen::Vector3d outwardNormal(int node) const;
  /** \brief Throw EstimationError naming the sample's record if it has no points, a point or
      the force is not finite, the force is zero or points out of the object (a pull), or the
      contact point is far from the surface. */
  void checkSample(const Sample& sample) const;

  /** \brief Linear FEM model of the mesh with Young's modulus \p E (Pa) and Poisson ratio
      \p nu; throws EstimationError for an invalid material. */
  fem::FemModelConstPtr femModel(double E, double nu) const;
  /** \brief Static displacements Q (3n) for the nodal \p loads (3n; loads on fixed nodes are
      ignored) at (E, nu), by a factorisation of the free block of K(1, nu) that is cached
      for the last few nu (K(E, nu) = E K(1, nu)). Thread safe. */
  Eigen::VectorXd solveLoads(double E, double nu, const Eigen::VectorXd& loads) const;
  /** \brief Static displacements Q (3n) for force \p force at \p node (fem::StaticSolver). */
  Eigen::VectorXd displacement(double E, double nu, int node, const Eigen::Vector3d& force) const;
  /** \brief Static displacements for the given prescribed displacement \p depth of \p node
      along -z (the probe pushing down) and the reaction force there in \p force. */
  Eigen::VectorXd pushDown(double E, double nu, int node, double depth,
                           Eigen::Vector3d& force) const;
  /** \brief (dK/dnu) Q at (E, nu): the derivative of the stiffness applied to \p Q. */
  Eigen::VectorXd stiffnessNuDerivativeTimes(double E, double nu, const Eigen::VectorXd& Q) const;
  /** \brief Exact sensitivity dQ/dnu of the static solution \p Q at (E, nu) (fixed nodes have
      zero sensitivity). dQ/dE is -Q / E. */
  Eigen::VectorXd nuSensitivity(double E, double nu, const Eigen::VectorXd& Q) const;

 private:
  using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;
  std::shared_ptr<const Factor> unitFactor(double nu) const;
  int closestTriangle(const Eigen::Vector3d& p, Eigen::Vector3d& closest) const;

  fem::TetMeshConstPtr mesh_;
  Options options_;
  std::vector<int> fixed_;
  std::vector<char> isFixed_;
  std::vector<int> freeSurfaceNodes_;
  std::vector<SurfacePoint> points_;
  std::vector<Eigen::Vector3d> normals_;  // per node, area weighted, unnormalised
  std::vector<fem::Triangle> observedTriangles_;
  std::vector<int> freeIndex_;  // DOF -> index in the free block, -1 if fixed
  mutable std::mutex cacheMutex_;
  mutable std::deque<std::pair<double, std::shared_ptr<const Factor>>> factors_;
};

/** \brief Shared pointer to an immutable probe model. */
using ProbeModelConstPtr = std::shared_ptr<const ProbeModel>;
/** \brief Shared pointer to a probe model. */
using ProbeModelPtr = std::shared_ptr<ProbeModel>;

}  // namespace ompl_deform::estimation
