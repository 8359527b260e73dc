// Fuzz target: planning scene YAML (planning::Scene::parse). Relative mesh paths resolve
// against demos/scenes, so the shipped pyramid.obj can be referenced.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/planning/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ompl_deform::fuzz::expectCleanResult([&] {
    ompl_deform::planning::Scene::parse(text, OMPL_DEFORM_SOURCE_DIR "/demos/scenes/fuzz.yaml");
  });
  return 0;
}
