#pragma once
#include <CLI/CLI.hpp>

namespace ompl_deform::cli {

/** \brief Register `ompl-deform simulate` (FEM statics and dynamics from a scene file). */
void addSimulateCommand(CLI::App& app);

}  // namespace ompl_deform::cli
