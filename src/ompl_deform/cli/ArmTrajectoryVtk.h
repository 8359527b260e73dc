#pragma once
#include <string>
#include <vector>

#include "ompl_deform/arm/ArmGeometry.h"

namespace ompl_deform::cli {

/** \brief A joint trajectory of an arm as a VTK time series that ParaView plays back: a
    collection file `<prefix>.pvd` and one PolyData file `<prefix>_<k>.vtp` per frame, each with
    the link origins joined by a polyline (the arm's skeleton), the body points as vertices
    and, per point, its link index ("link", -1 for none). Every file is written atomically. */
class ArmTrajectoryVtk {
 public:
  /** \brief Largest number of frames written (longer trajectories are evenly thinned). */
  static constexpr std::size_t kMaxFrames = 400;
  /** \brief Write \p configurations (joint values per frame) of \p arm under \p prefix (a
      path without extension); the frames' times are their cumulative joint-space distance.
      Returns the .pvd path. Throws util::IoError naming a file that cannot be written. */
  static std::string write(const std::string& prefix, const arm::ArmGeometry& arm,
                           const std::vector<std::vector<double>>& configurations);
  /** \brief The PolyData document of one frame at joint values \p q. */
  static std::string frame(const arm::ArmGeometry& arm, const std::vector<double>& q);
};

}  // namespace ompl_deform::cli
