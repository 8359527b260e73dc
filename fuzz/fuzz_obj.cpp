// Fuzz target: Wavefront OBJ meshes (fem::SurfaceMesh::parseObj).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/fem/SurfaceMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  ompl_deform::fuzz::expectCleanResult(
      [&] { ompl_deform::fem::SurfaceMesh::parseObj(in, "fuzz.obj"); });
  return 0;
}
