// Fuzz target: the rows files of `ompl-deform predict` (gp::PredictionFile::readRows). The
// first byte picks the dimension (even: 2, odd: 3), the rest is the file, read for a model of
// radius 0.5 m.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/gp/PredictionFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int dim = data[0] % 2 == 0 ? 2 : 3;
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1), "input.csv");
  ompl_deform::fuzz::expectCleanResult(
      [&] { ompl_deform::gp::PredictionFile::readRows(path, dim, 0.5); });
  return 0;
}
