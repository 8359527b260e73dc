#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::cost {

/** \brief Error raised by the cost module: invalid simulation, parametrisation or generator
 * settings, robot shapes, checkpoints and shards that do not match. The message names the field,
 * file or value concerned. */
class CostError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit CostError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ompl_deform::cost
