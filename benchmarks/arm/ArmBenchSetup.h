#pragma once
// The shipped 7-DOF arm, its configuration space and a space information that accepts every
// state, shared by the arm benchmarks.
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>

#include "ompl_deform/arm/ArmGeometry.h"

namespace ompl_deform::bench {

/** \brief The arm of demos/robots/arm7.urdf under \p root with its space. */
struct ArmBenchSetup {
  /** \brief Load the arm. */
  explicit ArmBenchSetup(const std::string& root)
      : model(std::make_shared<const arm::RobotModel>(
            arm::RobotModel::readFile(root + "/demos/robots/arm7.urdf", "base_link", "tcp"))),
        space(arm::ArmGeometry::makeStateSpace(*model)),
        si(std::make_shared<ompl::base::SpaceInformation>(space)) {
    si->setStateValidityChecker([](const ompl::base::State*) { return true; });
    si->setup();
  }
  /** \brief The robot model. */
  std::shared_ptr<const arm::RobotModel> model;
  /** \brief Its configuration space. */
  ompl::base::StateSpacePtr space;
  /** \brief Space information with every state valid. */
  ompl::base::SpaceInformationPtr si;
};

}  // namespace ompl_deform::bench
