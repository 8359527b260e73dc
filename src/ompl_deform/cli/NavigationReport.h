#pragma once
#include <string>
#include <vector>

#include "ompl_deform/cli/ScenePicture.h"
#include "ompl_deform/navigation/NavigationSimulation.h"

namespace ompl_deform::cli {

/** \brief Draw \p run into \p picture: the first plan and the replans, the robot's true trace
    and the localisation's estimate, the people and the deformed sections at the run's picture
    scan, and that scan's beams coloured by class (classified deformable: blue; otherwise by
    the ground truth: map grey, person red, deformable missed orange; no return: not drawn). */
void drawNavigationRun(ScenePicture& picture, const navigation::NavigationSimulation::Run& run,
                       const navigation::LaserSettings& laser);

/** \brief Write \p runs (their seeds in \p seeds) of scenario \p scenario to \p path atomically:
    one row per step with time, true and estimated poses, decision, and per beam its class
    (d: classified deformable, -: not) and ground-truth label (m map, d deformable, p person,
    n nothing) as strings of one letter per beam. */
void writeNavigationCsv(const std::string& path, const std::string& scenario,
                        const std::vector<navigation::NavigationSimulation::Run>& runs,
                        const std::vector<std::uint32_t>& seeds);

}  // namespace ompl_deform::cli
