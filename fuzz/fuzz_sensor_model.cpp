// Fuzz target: learnt sensor models of deformable objects
// (navigation::DeformableSensorModel::read).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/navigation/DeformableSensorModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "input.sensor");
  ompl_deform::fuzz::expectCleanResult(
      [&] { ompl_deform::navigation::DeformableSensorModel::read(path); });
  return 0;
}
