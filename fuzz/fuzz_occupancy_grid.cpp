// Fuzz target: map_server maps (navigation::OccupancyGrid::read). The input is the YAML text,
// a line "@pgm", then the image bytes, written as input.yaml and input.pgm (no such line: all of
// it is the YAML, the image empty); the seeds' YAML names "image: input.pgm".
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/navigation/OccupancyGrid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::string_view separator = "\n@pgm\n";
  const std::size_t cut = all.find(separator);
  const std::string_view yaml = all.substr(0, cut);
  const std::string_view image =
      cut == std::string_view::npos ? std::string_view() : all.substr(cut + separator.size());
  ompl_deform::fuzz::writeInput(image, "input.pgm");
  const std::string path = ompl_deform::fuzz::writeInput(yaml, "input.yaml");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::navigation::OccupancyGrid::read(path); });
  return 0;
}
