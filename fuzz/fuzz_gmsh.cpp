// Fuzz target: Gmsh .msh meshes (fem::GmshReader).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/fem/GmshReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "input.msh");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::fem::GmshReader::read(path); });
  return 0;
}
