// Loads the plugins by name through pluginlib's ClassLoader (ctest runs each test in a fresh
// process, with AMENT_PREFIX_PATH naming the build tree's prefix) and plans with them.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <pluginlib/class_loader.hpp>

#include <ompl_deform/planning/DeformableStateValidityChecker.h>
#include <ompl_deform/planning/DeformationCostObjective.h>

#include "PluginTestScene.h"
#include "ompl_deform_plugins/ObjectiveFactory.h"
#include "ompl_deform_plugins/PlannerFactory.h"
#include "ompl_deform_plugins/ValidityCheckerFactory.h"

namespace ob = ompl::base;
namespace odp = ompl_deform::planning;
using namespace ompl_deform_plugins;

TEST(PluginLoader, LoadsAllThreeByNameAndSolvesTheCorridor) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(2);
  pluginlib::ClassLoader<PlannerFactory> planners("ompl_deform_plugins",
                                                  "ompl_deform_plugins::PlannerFactory");
  pluginlib::ClassLoader<ObjectiveFactory> objectives("ompl_deform_plugins",
                                                      "ompl_deform_plugins::ObjectiveFactory");
  pluginlib::ClassLoader<ValidityCheckerFactory> checkers(
      "ompl_deform_plugins", "ompl_deform_plugins::ValidityCheckerFactory");
  ASSERT_TRUE(planners.isClassAvailable("ompl_deform_plugins/DeformationPRMstar"));
  auto plannerFactory = planners.createSharedInstance("ompl_deform_plugins/DeformationPRMstar");
  auto objectiveFactory =
      objectives.createSharedInstance("ompl_deform_plugins/DeformationCostObjective");
  auto checkerFactory =
      checkers.createSharedInstance("ompl_deform_plugins/DeformableStateValidityChecker");

  auto ss = test::corridorSetup();
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  const ParameterMap scene = {{"scene", test::corridorScene()}};
  ob::StateValidityCheckerPtr checker = checkerFactory->create(si, scene);
  ASSERT_NE(dynamic_cast<odp::DeformableStateValidityChecker*>(checker.get()), nullptr);
  ss->setStateValidityChecker(checker);
  ParameterMap objectiveParams = scene;
  objectiveParams["alpha"] = "0.8";
  auto objective = objectiveFactory->create(si, objectiveParams);
  auto* deformation = dynamic_cast<odp::DeformationCostObjective*>(objective.get());
  ASSERT_NE(deformation, nullptr);
  EXPECT_DOUBLE_EQ(deformation->alpha(), 0.8);
  ss->setOptimizationObjective(objective);
  ss->setPlanner(plannerFactory->create(si, objectiveParams));
  ss->setup();
  // The planner installs its own objective (same scene and alpha).
  auto* installed =
      dynamic_cast<odp::DeformationCostObjective*>(ss->getOptimizationObjective().get());
  ASSERT_NE(installed, nullptr);
  EXPECT_DOUBLE_EQ(installed->alpha(), 0.8);
  const ob::PlannerStatus status = ss->solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(20.0),
      ob::exactSolnPlannerTerminationCondition(ss->getProblemDefinition())));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(test::pathValid(*si, ss->getSolutionPath()));
  // The checker rejects a state inside the left wall.
  ob::ScopedState<> wall(si);
  wall[0] = 0.45;
  wall[1] = 1.5;
  wall[2] = 0;
  EXPECT_FALSE(si->isValid(wall.get()));
}

TEST(PluginLoader, UnknownNamesAndBadParametersAreClearErrors) {
  pluginlib::ClassLoader<PlannerFactory> planners("ompl_deform_plugins",
                                                  "ompl_deform_plugins::PlannerFactory");
  EXPECT_FALSE(planners.isClassAvailable("ompl_deform_plugins/NoSuchPlanner"));
  try {
    planners.createSharedInstance("ompl_deform_plugins/NoSuchPlanner");
    FAIL() << "an unknown plugin name was loaded";
  } catch (const pluginlib::PluginlibException& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("NoSuchPlanner"), std::string::npos) << what;
    EXPECT_NE(what.find("ompl_deform_plugins/DeformationPRMstar"), std::string::npos) << what;
  }
  pluginlib::ClassLoader<ObjectiveFactory> objectives("ompl_deform_plugins",
                                                      "ompl_deform_plugins::ObjectiveFactory");
  auto objectiveFactory =
      objectives.createSharedInstance("ompl_deform_plugins/DeformationCostObjective");
  auto si = test::corridorSetup()->getSpaceInformation();
  auto message = [&](const ParameterMap& p) {
    try {
      objectiveFactory->create(si, p);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({}).find("missing parameter 'scene'"), std::string::npos);
  EXPECT_NE(message({{"scene", test::corridorScene()}, {"alpah", "0.3"}})
                .find("unknown parameter 'alpah' (known: scene, alpha, risk_factor)"),
            std::string::npos);
  EXPECT_NE(message({{"scene", test::corridorScene()}, {"risk_factor", "-1"}}).find("risk_factor"),
            std::string::npos);
  // An unknown base class package is an error too.
  EXPECT_THROW(pluginlib::ClassLoader<PlannerFactory>("no_such_package_xyz",
                                                      "ompl_deform_plugins::PlannerFactory"),
               pluginlib::PluginlibException);
}
