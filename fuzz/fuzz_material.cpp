// Fuzz target: material files (estimation::MaterialFile::read).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/estimation/MaterialFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "input.material.yaml");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::estimation::MaterialFile::read(path); });
  return 0;
}
