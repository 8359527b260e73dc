#pragma once
// Shared helpers of the data-set generation tests: a small, fast generator setup and files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/ScratchFolder.h"
#include "ompl_deform/cost/DataSetGenerator.h"

namespace ompl_deform::cost::test {

inline DeformableObjectConstPtr cube() {
  static const DeformableObjectConstPtr obj =
      std::make_shared<DeformableObject>(ObjectLibrary::make("foam_cube"));
  return obj;
}

/** Small and fast: 6 trajectories through the foam cube with a 4 cm sphere and 2 cm steps. */
inline GeneratorSettings small(int count = 6) {
  GeneratorSettings s;
  s.dim = 3;
  s.count = count;
  s.seed = 7;
  s.rowsPerTrajectory = 4;
  s.robot = RobotShape::sphere(0.04);
  s.contact.stepLength = 0.02;
  s.contact.referenceStep = 0.02;
  return s;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string tempPath(const std::string& name) {
  return ompl_deform::test::processScratch().file(name);
}

}  // namespace ompl_deform::cost::test
