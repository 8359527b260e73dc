// Fuzz target: the FEM scene YAML of `ompl-deform simulate` (read and validated, not run).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/cost/ObjectSceneSource.h"
#include "ompl_deform/fem/SimulationScene.h"

// Box meshes up to 4,096 cells: each input is read in milliseconds (the default cap of 1e7
// cells is checked by tests/fem/test_simulation_scene.cpp).
constexpr double kMaxFuzzCells = 4096;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "scene.yaml");
  const ompl_deform::cost::ObjectSceneSource objects;
  ompl_deform::fuzz::expectCleanResult(
      [&] { ompl_deform::fem::SimulationScene::read(path, &objects, kMaxFuzzCells); });
  return 0;
}
