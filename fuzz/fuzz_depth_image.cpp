// Fuzz target: depth images (estimation::DepthImageFile::read), a 16-bit PNG and its companion
// YAML. The first byte chooses the file the rest of the input becomes; the other one is a valid
// fixed file (a 2 x 2 PNG of the seeds, or minimal intrinsics).
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/estimation/DepthImageFile.h"

namespace {
// A 2 x 2 16-bit grayscale PNG with the values {1000, 0; 2000, 65535}.
const char kPng[] =
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02\x00\x00\x00"
    "\x02\x10\x00\x00\x00\x00\x07\x4d\x8e\xbb\x00\x00\x00\x12\x49\x44\x41\x54\x78\x9c\x63\x60\x7e"
    "\xc1\xc0\xc0\xc0\x7e\xe1\xff\x7f\x00\x0c\xee\x03\xc1\x20\x68\xfe\x7d\x00\x00\x00\x00\x49\x45"
    "\x4e\x44\xae\x42\x60\x82";
const char kYaml[] = "format: ompl_deform-depth-camera\nfx: 2\nfy: 2\ncx: 1\ncy: 1\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool png = data[0] % 2 == 0;
  const std::string pngPath =
      ompl_deform::fuzz::writeInput(png ? rest : std::string(kPng, sizeof(kPng) - 1), "fuzz.png");
  const std::string yamlPath = ompl_deform::fuzz::writeInput(png ? kYaml : rest, "fuzz.yaml");
  ompl_deform::fuzz::expectCleanResult(
      [&] { ompl_deform::estimation::DepthImageFile::read(pngPath, yamlPath); });
  return 0;
}
