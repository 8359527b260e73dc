// Fuzz target: deformation-cost data sets (dataset::DataSet::load); the checksum is checked last,
// after every row has been parsed.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/dataset/DataSet.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "input.ds");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::dataset::DataSet::read(path); });
  return 0;
}
