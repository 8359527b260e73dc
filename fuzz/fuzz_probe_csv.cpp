// Fuzz target: probing CSV files of contact points and forces (estimation::ProbeCsvFile::read).
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/estimation/ProbeCsvFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::estimation::ProbeCsvFile::read(path); });
  return 0;
}
