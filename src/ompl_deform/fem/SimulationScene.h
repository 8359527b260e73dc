#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_deform/fem/DynamicSimulator.h"
#include "ompl_deform/fem/FemModel.h"
#include "ompl_deform/fem/Material.h"
#include "ompl_deform/fem/TetMesh.h"

namespace ompl_deform::fem {

/** \brief A mesh with material and fixed nodes that a scene names but fem does not build
    itself (a library object, a surface mesh to voxelise); see SceneObjectSource. */
struct SceneObject {
  /** \brief Rest mesh. */
  TetMesh mesh;
  /** \brief Material of the object (scene materials override it). */
  Material material;
  /** \brief Nodes the object is anchored by. */
  std::vector<int> fixedNodes;
  /** \brief What the object is, for the user (empty for a mesh file). */
  std::string summary;
};

/** \brief Builds the meshes of `mesh.object` and of surface `mesh.file` entries (.obj, .stl)
    for SimulationScene::read; the cost module's object library implements it. */
class SceneObjectSource {
 public:
  virtual ~SceneObjectSource() = default;
  /** \brief The built-in object \p name; throws FemError or std::invalid_argument. */
  virtual SceneObject object(const std::string& name) const = 0;
  /** \brief The surface mesh \p path voxelised with \p voxelCells cells along its longest axis,
      anchored at its "none", "bottom" or "top" (\p anchor) with material \p material. */
  virtual SceneObject fromFile(const std::string& path, const Material& material,
                               const std::string& anchor, int voxelCells) const = 0;
};

/** \brief FEM scene of `ompl-deform simulate` (examples in demos/fem): one object's mesh,
    material, fixed nodes, loads, gravity and a static or dynamic solve, read from a strict YAML
    file whose errors name the file and line (throws FemError). */
class SimulationScene {
 public:
  /** \brief Dynamic steps per run at most. */
  static constexpr double kMaxSteps = 1e9;
  /** \brief Box mesh cells at most (5 to 6 tets each). */
  static constexpr double kMaxCells = 1e7;

  /** \brief Rest mesh. */
  std::shared_ptr<TetMesh> mesh;
  /** \brief mesh.file resolved against the scene's folder; empty for box and object meshes. */
  std::string meshFile;
  /** \brief Material (the object's, overridden by the scene's 'material'). */
  Material material;
  /** \brief Fixed nodes (the object's anchoring, then the 'fixed' selections). */
  std::vector<int> fixed;
  /** \brief Nodal loads in N, 3 per node. */
  Eigen::VectorXd loads;
  /** \brief Gravity in m/s^2. */
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  /** \brief Element formulation. */
  Formulation formulation = Formulation::Corotational;
  /** \brief Dynamic (true) or static solve. */
  bool dynamic = false;
  /** \brief Settings of the dynamic solve (gravity included). */
  DynamicSettings dyn;
  /** \brief Simulated time of a dynamic solve in s. */
  double duration = 1.0;
  /** \brief VTK frames of a dynamic solve (0: none). */
  int frames = 0;
  /** \brief True if solve.solver_tolerance is given (it then also sets the static tolerance). */
  bool toleranceGiven = false;
  /** \brief "file:line: " of the solve section (else of 'fixed', else line 1): the prefix of
      solver errors. */
  std::string solveWhere;
  /** \brief SceneObject::summary of a mesh.object; empty otherwise. */
  std::string objectSummary;

  /** \brief Read and validate \p path; \p objects builds mesh.object and surface mesh.file
      entries (without it they are errors); a box mesh of more than \p maxCells cells is an
      error. Throws FemError naming the file and line. */
  static SimulationScene read(const std::string& path, const SceneObjectSource* objects = nullptr,
                              double maxCells = kMaxCells);

  /** \brief Result of a static or dynamic solve. */
  struct Result {
    /** \brief Nodal displacement, 3 per node. */
    Eigen::VectorXd displacement;
    /** \brief Elastic energy per tet in J. */
    std::vector<double> energy;
    /** \brief Total elastic energy in J. */
    double totalEnergy = 0;
    /** \brief Newton iterations (static). */
    int iterations = 0;
    /** \brief Load steps (static). */
    int loadSteps = 0;
    /** \brief Final relative residual (static). */
    double relativeResidual = 0;
    /** \brief Tolerance of the static solve. */
    double tolerance = 0;
    /** \brief Largest nodal displacement norm in m. */
    double maxDisplacement() const;
  };

  /** \brief Called after dynamic step \p step of \p steps; may throw (the error is prefixed
      with solveWhere like the solver's). */
  using StepCallback =
      std::function<void(std::int64_t step, std::int64_t steps, const DynamicSimulator& sim)>;

  /** \brief Static solve (200 Newton iterations at most; tolerance solve.solver_tolerance or
      1e-9) with the energies at the solution. Throws FemError prefixed with solveWhere. */
  Result solveStatic() const;
  /** \brief ceil(duration / time_step) dynamic steps, \p onStep after each. Throws FemError
      prefixed with solveWhere. */
  Result simulateDynamic(const StepCallback& onStep = {}) const;
  /** \brief Dynamic steps of the run: ceil(duration / time_step). */
  std::int64_t steps() const;
  /** \brief Steps between frames: max(1, steps / frames), 0 without frames. */
  std::int64_t frameEvery() const;
};

}  // namespace ompl_deform::fem
