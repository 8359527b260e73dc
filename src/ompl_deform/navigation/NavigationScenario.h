#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ompl_deform/navigation/NavigationSimulation.h"
#include "ompl_deform/navigation/WalkingPerson.h"

namespace ompl_deform::navigation {

/** \brief The people of the closed-loop scenarios of thesis 6.5.2, randomised by a seed
    around the first planned path of a NavigationSimulation:
    - curtain: nobody;
    - person-behind-curtain: a person 1.5-2.0 m behind the deformable the path passes through,
      on the path, hidden by it until the robot has pushed it aside (the simulated curtain
      stays wrapped around the robot's front for about 0.85 m past its rest plane, and there
      is no contact between curtain and person, so a person closer behind it could not be
      seen before the robot touches them); half of the seeds the person
      stands there until 2-6 s after the robot would reach the curtain at full speed and then
      walks off sideways to the side with more room, the other half walks across the path there
   (0.5-1.0 m/s);
    - person-on-path: a person walking (0.6-1.2 m/s) across the path in free space, 1.3-2.0 m
      beyond the deformable (past where the curtain lets go of the robot; without deformables
      1.5-2.2 m from the start).
    Walking people cross the path ahead of the robot: 0.5-2.5 s (behind the curtain) or 1-3 s
    (free space) before the robot would get there at full speed, so that they are not
    scripted to walk into a robot that stopped for them. They walk at most 1.2 m to either
    side of the path, less where the map is not free. */
class NavigationScenario {
 public:
  /** \brief The scenarios. */
  enum class Kind { Curtain, PersonBehindCurtain, PersonOnPath };
  /** \brief Name of \p kind: curtain, person-behind-curtain, person-on-path. */
  static std::string name(Kind kind);
  /** \brief The kind named \p name; NavigationError listing the names otherwise. */
  static Kind fromName(const std::string& name);
  /** \brief All kinds. */
  static std::vector<Kind> all();
  /** \brief The people of \p kind for \p simulation's plan, randomised by \p seed. */
  static std::vector<WalkingPerson> people(Kind kind, const NavigationSimulation& simulation,
                                           std::uint32_t seed);
};

}  // namespace ompl_deform::navigation
