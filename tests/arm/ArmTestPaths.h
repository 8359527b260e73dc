#pragma once
#include <string>

namespace ompl_deform::arm::test {

/** \brief The shipped 7-DOF arm. */
inline std::string arm7Path() {
  return std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/robots/arm7.urdf";
}

}  // namespace ompl_deform::arm::test
