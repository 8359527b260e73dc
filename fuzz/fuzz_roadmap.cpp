// Fuzz target: roadmap files (planning::RoadmapFile::read). An input without a checksum line
// gets the right one appended (from the legacy start value for a version 2 header), so that
// mutations reach the parser behind the checksum; an input with one is read as it is.
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/planning/RoadmapFile.h"
#include "ompl_deform/util/Checksum.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("checksum ") == std::string::npos) {
    namespace util = ompl_deform::util;
    const bool legacy = text.rfind("ompl_deform_roadmap 2\n", 0) == 0;
    char line[64];
    std::snprintf(line, sizeof line, "checksum %016" PRIx64 "\n",
                  util::fnv1a64(text.data(), text.size(),
                                legacy ? util::kLegacyFnvBasis : util::kFnv1a64Basis));
    text += line;
  }
  const std::string path = ompl_deform::fuzz::writeInput(text, "input.roadmap");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::planning::RoadmapFile::read(path); });
  return 0;
}
