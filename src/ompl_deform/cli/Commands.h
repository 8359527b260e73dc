#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace ompl_deform::cli {

/** \brief Register `ompl-deform simulate` (FEM statics and dynamics from a scene file). */
void addSimulateCommand(CLI::App& app);
/** \brief Register `ompl-deform generate` (deformation-cost data sets, thesis 5.5). */ void
addGenerateCommand(CLI::App& app);
/** \brief Register `ompl-deform train` (GP cost model from a data set). */ void addTrainCommand(
    CLI::App& app);
/** \brief Register `ompl-deform evaluate` (cross-validated GP scores). */ void addEvaluateCommand(
    CLI::App& app);

/** \brief Register `ompl-deform predict` (a model's mean and sd for rows from a CSV file). */
void addPredictCommand(CLI::App& app);

/** \brief Register `ompl-deform plan` (plans under the deformation-aware view and baselines). */
void addPlanCommand(CLI::App& app);

/** \brief Register `ompl-deform navigate-plan` (grid-map planning, thesis 6.3). */
void addNavigatePlanCommand(CLI::App& app);

/** \brief Register `ompl-deform learn-sensor` (sensor model from simulated traversals, 6.4.1). */
void addLearnSensorCommand(CLI::App& app);
/** \brief Register `ompl-deform navigate` (closed-loop navigation simulation, thesis 6.5.2). */
void addNavigateCommand(CLI::App& app);

/** \brief Register `ompl-deform bench` (OMPL benchmark configs, OMPL .log files). */
void addBenchCommand(CLI::App& app);

/** \brief Register `ompl-deform acquire` (tet mesh from depth scans, thesis 4.1.2). */
void addAcquireCommand(CLI::App& app);

/** \brief Register `ompl-deform estimate` (E and nu from probing samples, thesis 4.2). */
void addEstimateCommand(CLI::App& app);

}  // namespace ompl_deform::cli
