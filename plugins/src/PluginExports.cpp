// The pluginlib registrations of the plugin library (and nothing else: the factories live in
// ompl_deform_plugin_support so that they can be linked as well as loaded).
#include <pluginlib/class_list_macros.hpp>

#include "DeformableStateValidityCheckerFactory.h"
#include "DeformationCostObjectiveFactory.h"
#include "DeformationPRMstarFactory.h"

PLUGINLIB_EXPORT_CLASS(ompl_deform_plugins::DeformationPRMstarFactory,
                       ompl_deform_plugins::PlannerFactory)
PLUGINLIB_EXPORT_CLASS(ompl_deform_plugins::DeformationCostObjectiveFactory,
                       ompl_deform_plugins::ObjectiveFactory)
PLUGINLIB_EXPORT_CLASS(ompl_deform_plugins::DeformableStateValidityCheckerFactory,
                       ompl_deform_plugins::ValidityCheckerFactory)
