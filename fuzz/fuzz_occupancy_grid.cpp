// Fuzz target: map_server maps (navigation::OccupancyGrid::read). The input is the YAML text,
// a line "@pgm", then the image bytes, written as input.yaml and input.pgm (no such line: all of
// it is the YAML, the image empty); the seeds' YAML names "image: input.pgm".
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/navigation/OccupancyGrid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [yaml, image] = ompl_deform::fuzz::splitInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "\n@pgm\n");
  ompl_deform::fuzz::writeInput(image, "input.pgm");
  const std::string path = ompl_deform::fuzz::writeInput(yaml, "input.yaml");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::navigation::OccupancyGrid::read(path); });
  return 0;
}
