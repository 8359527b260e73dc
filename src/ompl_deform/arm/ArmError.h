#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::arm {

/** \brief Error of the arm module: a bad URDF file or robot description. The message names
    the file and the offending element (link, joint, collision shape). */
class ArmError : public std::runtime_error {
 public:
  /** \brief Error with message \p what. */
  explicit ArmError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::arm
