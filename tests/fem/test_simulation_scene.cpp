// fem::SimulationScene: the FEM scene format of `ompl-deform simulate`, read from C++.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/ScratchFolder.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/MaterialFile.h"
#include "ompl_deform/fem/SimulationScene.h"

namespace ompl_deform::fem {
namespace {

namespace fs = std::filesystem;

/** Write \p text to a scene file in a fresh test folder; returns its path. */
std::string writeScene(const std::string& name, const std::string& text) {
  const fs::path p = test::processScratch().path() / (name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

const char* kBox = "mesh:\n  box: {size: [1.0, 0.1, 0.1], cells: [4, 1, 1], center: [0.5, 0, 0]}\n";

TEST(SimulationScene, ReadsAStaticScene) {
  const std::string path = writeScene("static", std::string(kBox) +
                                                    "material:\n"
                                                    "  youngs_modulus: {value: 2, unit: MPa}\n"
                                                    "  poisson_ratio: 0.25\n"
                                                    "  density: 100\n"
                                                    "formulation: linear\n"
                                                    "fixed:\n"
                                                    "  - plane: {axis: x, value: 0.0}\n"
                                                    "loads:\n"
                                                    "  - plane: {axis: x, value: 1.0}\n"
                                                    "    force: [0, 0, -2.0]\n"
                                                    "gravity: [0, 0, -9.81]\n");
  const SimulationScene s = SimulationScene::read(path);
  // A 4x1x1 box: 5 x 2 x 2 nodes, 4 on each end face.
  ASSERT_EQ(s.mesh->numNodes(), 20);
  EXPECT_EQ(s.fixed.size(), 4u);
  for (int i : s.fixed) EXPECT_NEAR(s.mesh->nodes()[i].x(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.material.youngsModulus, 2e6);
  EXPECT_DOUBLE_EQ(s.material.poissonRatio, 0.25);
  EXPECT_DOUBLE_EQ(s.material.density, 100);
  EXPECT_EQ(s.formulation, Formulation::Linear);
  EXPECT_FALSE(s.dynamic);
  EXPECT_FALSE(s.toleranceGiven);
  EXPECT_TRUE(s.meshFile.empty());
  EXPECT_TRUE(s.objectSummary.empty());
  EXPECT_EQ(s.gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(s.dyn.gravity, s.gravity);
  // The total force is spread evenly over the 4 loaded nodes.
  int loaded = 0;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int i = 0; i < s.mesh->numNodes(); ++i)
    if (s.loads.segment<3>(3 * i).squaredNorm() > 0) {
      ++loaded;
      EXPECT_NEAR(s.mesh->nodes()[i].x(), 1.0, 1e-12);
      EXPECT_NEAR(s.loads[3 * i + 2], -0.5, 1e-15);
      total += s.loads.segment<3>(3 * i);
    }
  EXPECT_EQ(loaded, 4);
  EXPECT_NEAR(total.z(), -2.0, 1e-15);
  EXPECT_EQ(s.solveWhere, path + ":9: ");  // no solve section: the first line of fixed

  const auto r = s.solveStatic();
  EXPECT_DOUBLE_EQ(r.tolerance, 1e-9);
  EXPECT_EQ(r.iterations, 1);  // linear elements: one Newton step
  for (int i : s.fixed) EXPECT_EQ(r.displacement.segment<3>(3 * i).norm(), 0.0);
  double tip = 0;
  for (int i = 0; i < s.mesh->numNodes(); ++i)
    if (s.mesh->nodes()[i].x() > 0.99) tip += r.displacement[3 * i + 2] / 4;
  EXPECT_LT(tip, 0.0);  // the load and gravity bend the free end down
  EXPECT_GT(r.totalEnergy, 0.0);
  EXPECT_EQ(r.energy.size(), static_cast<size_t>(s.mesh->numTets()));
  EXPECT_GE(r.maxDisplacement(), -tip);
}

TEST(SimulationScene, ReadsADynamicScene) {
  const std::string path = writeScene("dynamic", std::string(kBox) +
                                                     "fixed:\n"
                                                     "  - nodes: [0, 1, 2]\n"
                                                     "solve:\n"
                                                     "  mode: dynamic\n"
                                                     "  integrator: verlet\n"
                                                     "  time_step: 1.0e-4\n"
                                                     "  duration: 1.0e-3\n"
                                                     "  frames: 3\n"
                                                     "  solver_tolerance: 1.0e-3\n");
  const SimulationScene s = SimulationScene::read(path);
  EXPECT_TRUE(s.dynamic);
  EXPECT_EQ(s.dyn.integrator, Integrator::Verlet);
  EXPECT_DOUBLE_EQ(s.dyn.timeStep, 1e-4);
  EXPECT_DOUBLE_EQ(s.duration, 1e-3);
  EXPECT_TRUE(s.toleranceGiven);
  EXPECT_DOUBLE_EQ(s.dyn.solverTolerance, 1e-3);
  EXPECT_EQ(s.fixed, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.solveWhere, path + ":6: ");  // the first line inside solve
  EXPECT_EQ(s.steps(), 10);                // ceil(1e-3 / 1e-4)
  EXPECT_EQ(s.frameEvery(), 3);            // 10 / 3
  std::int64_t calls = 0;
  const auto r = s.simulateDynamic([&](std::int64_t k, std::int64_t n, const DynamicSimulator&) {
    EXPECT_EQ(k, ++calls);
    EXPECT_EQ(n, 10);
  });
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(r.displacement.size(), 3 * s.mesh->numNodes());
  EXPECT_EQ(r.displacement.norm(), 0.0);  // no load, no gravity: the box stays at rest
}

TEST(SimulationScene, ErrorsInTheStepCallbackNameTheSolveSection) {
  const std::string path =
      writeScene("callback", std::string(kBox) + "solve:\n  mode: dynamic\n  duration: 0.002\n");
  const SimulationScene s = SimulationScene::read(path);
  try {
    s.simulateDynamic([](std::int64_t, std::int64_t, const DynamicSimulator&) {
      throw FemError("frame: cannot write");
    });
    FAIL() << "no error";
  } catch (const FemError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":4: frame: cannot write");
  }
}

struct BadScene {
  const char* name;
  std::string text;
  std::string message;  // expected after "<path>:"
};

class SimulationSceneError : public ::testing::TestWithParam<BadScene> {};

TEST_P(SimulationSceneError, NamesFileAndLine) {
  const BadScene& c = GetParam();
  const std::string path = writeScene(c.name, c.text);
  try {
    const SimulationScene s = SimulationScene::read(path);
    if (s.dynamic)
      s.simulateDynamic();
    else
      s.solveStatic();
    FAIL() << c.name << ": no error";
  } catch (const FemError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":" + c.message, 0), 0u) << what;
  }
}

const std::string kFix = "fixed:\n  - plane: {axis: x, value: 0.0}\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulationSceneError,
    ::testing::Values(
        BadScene{"no_mesh", "material: {density: 10}\n", "1: scene needs a 'mesh'"},
        BadScene{"unknown_top", std::string(kBox) + "colour: red\n",
                 "3: unknown key 'scene.colour' (expected one of: mesh, material"},
        BadScene{"unknown_material", std::string(kBox) + "material:\n  young: 1\n",
                 "4: unknown key 'material.young'"},
        BadScene{"duplicate_key", std::string(kBox) + "material:\n  density: 1\n  density: 2\n",
                 "5: key 'material.density' is given twice"},
        BadScene{"parse", "mesh: [1, 2\nfixed: {\n", ""},
        BadScene{"box_and_file",
                 "mesh:\n  box: {size: [1, 1, 1], cells: [1, 1, 1]}\n  file: a.msh\n",
                 "2: mesh takes only one of 'box', 'file' or 'object'"},
        BadScene{"mesh_none", "mesh:\n  anchor: top\n",
                 "2: mesh needs one of 'box', 'file' or 'object'"},
        BadScene{"box_no_cells", "mesh:\n  box: {size: [1, 1, 1]}\n",
                 "2: mesh.box needs 'size' and 'cells'"},
        BadScene{"cells_fraction", "mesh:\n  box: {size: [1, 1, 1], cells: [2.5, 1, 1]}\n",
                 "2: 'mesh.box.cells' must be an integer in [1, 10000]"},
        BadScene{"cells_two", "mesh:\n  box: {size: [1, 1, 1], cells: [2, 1]}\n",
                 "2: 'mesh.box.cells' must be a list of 3 integers"},
        BadScene{"too_many_cells", "mesh:\n  box: {size: [1, 1, 1], cells: [10000, 10000, 1]}\n",
                 "2: 'mesh.box.cells' gives more than 1e7 cells"},
        BadScene{"size_nan", "mesh:\n  box: {size: [.nan, 1, 1], cells: [1, 1, 1]}\n",
                 "2: 'mesh.box.size' is not finite"},
        BadScene{"object_without_source", "mesh:\n  object: curtain\n",
                 "2: mesh.object needs an object library"},
        BadScene{"obj_without_source", "mesh:\n  file: shape.obj\n",
                 "2: mesh.file (.obj, .stl) needs an object library"},
        BadScene{"missing_msh", "mesh:\n  file: no_such_mesh.msh\n", "2: mesh: "},
        BadScene{"bad_anchor", "mesh:\n  file: shape.obj\n  anchor: side\n",
                 "3: mesh.anchor must be 'none', 'bottom' or 'top'"},
        BadScene{"bad_poisson", std::string(kBox) + "material:\n  poisson_ratio: 0.5\n",
                 "4: material: poisson_ratio = 0.5 is invalid"},
        BadScene{"bad_unit",
                 std::string(kBox) + "material:\n  youngs_modulus: {value: 1, unit: psi}\n",
                 "4: material.youngs_modulus"},
        BadScene{"bad_formulation", std::string(kBox) + "formulation: cubic\n",
                 "3: formulation must be 'linear' or 'corotational'"},
        BadScene{"fixed_none", std::string(kBox) + "fixed:\n  - plane: {axis: x, value: 7}\n",
                 "4: fixed[] selects no node"},
        BadScene{"fixed_empty_entry", std::string(kBox) + "fixed:\n  - {}\n",
                 "4: fixed[] needs one of 'plane', 'box' or 'nodes'"},
        BadScene{"plane_axis", std::string(kBox) + "fixed:\n  - plane: {axis: w, value: 0}\n",
                 "4: fixed[].plane.axis must be x, y or z"},
        BadScene{"node_range", std::string(kBox) + "fixed:\n  - nodes: [0, 20]\n",
                 "4: fixed[].nodes: node 20 outside [0, 20)"},
        BadScene{
            "load_no_force",
            std::string(kBox) + kFix + "loads:\n  - box: {min: [0.9, -1, -1], max: [2, 1, 1]}\n",
            "6: loads[] needs 'force' (total, N)"},
        BadScene{"load_force_two",
                 std::string(kBox) + kFix + "loads:\n  - nodes: [3]\n    force: [1, 2]\n",
                 "7: 'loads[].force' must be a list of 3 numbers"},
        BadScene{"solve_mode", std::string(kBox) + kFix + "solve:\n  mode: quasi\n",
                 "6: solve.mode must be 'static' or 'dynamic'"},
        BadScene{"solve_integrator", std::string(kBox) + kFix + "solve:\n  integrator: rk4\n",
                 "6: solve.integrator must be 'backward_euler' or 'verlet'"},
        BadScene{"solve_duration", std::string(kBox) + kFix + "solve:\n  duration: 0\n",
                 "6: solve.duration must be > 0"},
        BadScene{"solve_time_step", std::string(kBox) + kFix + "solve:\n  time_step: -1\n",
                 "6: solve.time_step must be > 0"},
        BadScene{"solve_frames", std::string(kBox) + kFix + "solve:\n  frames: -1\n",
                 "6: 'solve.frames' must be an integer in [0, 1000000000]"},
        BadScene{"solve_tolerance", std::string(kBox) + kFix + "solve:\n  solver_tolerance: 1\n",
                 "6: solve.solver_tolerance must be in (0, 1)"},
        BadScene{"solve_steps",
                 std::string(kBox) + kFix +
                     "solve:\n  mode: dynamic\n  time_step: 1.0e-9\n  duration: 10\n",
                 "8: solve.duration / solve.time_step = 1e+10 steps is more than the limit"},
        BadScene{"unconstrained", std::string(kBox) + "solve:\n  mode: static\n",
                 "4: static solve: the problem is unconstrained"}));

TEST(SimulationScene, ReadsTheMaterialFromAMaterialFile) {
  // An estimated material (estimate --material-out) named relative to the scene; a key
  // beside the file overrides it.
  MaterialEstimate m;
  m.material.youngsModulus = 14890;
  m.material.poissonRatio = 0.27;
  m.material.density = 25;
  const std::string scene =
      writeScene("with_material", std::string(kBox) + "material: {file: foam.material.yaml}\n");
  const std::string matPath = (fs::path(scene).parent_path() / "foam.material.yaml").string();
  MaterialFile::write(matPath, m);
  const SimulationScene s = SimulationScene::read(scene);
  EXPECT_DOUBLE_EQ(s.material.youngsModulus, 14890);
  EXPECT_DOUBLE_EQ(s.material.poissonRatio, 0.27);
  EXPECT_DOUBLE_EQ(s.material.density, 25);
  const SimulationScene o = SimulationScene::read(
      writeScene("with_material_override",
                 std::string(kBox) + "material: {file: foam.material.yaml, poisson_ratio: 0.1}\n"));
  EXPECT_DOUBLE_EQ(o.material.youngsModulus, 14890);
  EXPECT_DOUBLE_EQ(o.material.poissonRatio, 0.1);
  // A broken material file: the error names the scene line and the material file's line.
  std::ofstream(matPath) << "format: ompl_deform-material\nversion: 1\nyoungs_modulus: -3\n";
  try {
    SimulationScene::read(scene);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(scene + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(matPath + ":3: youngs_modulus must be > 0"), std::string::npos) << what;
  }
  fs::remove(matPath);
}

TEST(SimulationScene, MissingAndNonRegularFilesAreNamed) {
  const std::string missing = (fs::temp_directory_path() / "no_such_scene_17.yaml").string();
  try {
    SimulationScene::read(missing);
    FAIL();
  } catch (const FemError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open scene file (no such file)");
  }
  const std::string dir = fs::temp_directory_path().string();
  try {
    SimulationScene::read(dir);
    FAIL();
  } catch (const FemError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": cannot open scene file (not a regular file)");
  }
}

}  // namespace
}  // namespace ompl_deform::fem
