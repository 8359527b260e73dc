// Fuzz target: point clouds (estimation::PointCloudFile), PLY or PCD by the input's first
// line: "ply" selects the PLY reader, anything else the PCD reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/estimation/PointCloudFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const bool ply = text.rfind("ply", 0) == 0;
  const std::string path = ompl_deform::fuzz::writeInput(text, ply ? "input.ply" : "input.pcd");
  ompl_deform::fuzz::expectCleanResult([&] {
    using ompl_deform::estimation::PointCloudFile;
    if (ply)
      PointCloudFile::readPly(path);
    else
      PointCloudFile::readPcd(path);
  });
  return 0;
}
