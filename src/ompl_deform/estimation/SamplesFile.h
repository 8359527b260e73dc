#pragma once
#include <string>
#include <vector>

#include "ompl_deform/estimation/Sample.h"

namespace ompl_deform::estimation {

/** \brief The probing-samples file read by `ompl-deform estimate` (docs/estimation.md).

    Plain text, `#` comments, SI units, coordinates in the frame of the object's rest mesh:

        ompl_deform-samples 1
        samples <count>
        sample
        force <fx> <fy> <fz>
        contact <cx> <cy> <cz>
        points <n>
        <x> <y> <z>        (n lines)
        sample
        ...

    The declared counts must match what follows. Each sample read is named
    "<path>:<line> (sample k)" after its `sample` line, so later checks (a zero force, a
    contact point off the surface) name the record too. */
class SamplesFile {
 public:
  /** \brief Version written and accepted. */
  static constexpr int kVersion = 1;
  /** \brief Write \p samples to \p path atomically; throws EstimationError naming the path. */
  static void write(const std::string& path, const std::vector<Sample>& samples);
  /** \brief Read \p path; throws EstimationError "<path>:<line>: ..." for a syntax error, a
      non-finite number or a count that does not match. */
  static std::vector<Sample> read(const std::string& path);
};

}  // namespace ompl_deform::estimation
