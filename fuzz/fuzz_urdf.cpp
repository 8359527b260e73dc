// Fuzz target: URDF robot models (arm::RobotModel::parse), the chain from the root to "tcp".
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/arm/RobotModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ompl_deform::fuzz::expectCleanResult([&] {
    ompl_deform::arm::RobotModel::parse(text, "fuzz.urdf", "", "tcp", ompl_deform::fuzz::tempDir());
  });
  return 0;
}
