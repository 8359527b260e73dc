#pragma once
#include <stdexcept>
#include <string>

namespace ompl_deform::util {

/** \brief The error of the util module: an input or output path that cannot be used (missing,
    not a regular file, too large, an input given as output, an unwritable folder, a failed
    atomic write) or a YAML value that YamlReader refuses. The message names the path (and
    line and key). */
class IoError : public std::runtime_error {
 public:
  /** \brief Construct with a human-readable message. */
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

/** \brief Call \p f, turning an IoError (a path check) into an \p E with the same message, so
    that a module throws only its own error type. */
template <class E, class F>
auto rethrowAs(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const IoError& e) {
    throw E(e.what());
  }
}

}  // namespace ompl_deform::util
