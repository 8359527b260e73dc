// ompl-deform: one command-line tool whose subcommands expose every capability.
#include <exception>
#include <iostream>

#include "ompl_deform/cli/Commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ompl-deform: motion planning through deformable objects (FEM, GP cost "
      "functions, OMPL planners)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ompl-deform 0.1.0");
  ompl_deform::cli::addSimulateCommand(app);
  ompl_deform::cli::addGenerateCommand(app);
  ompl_deform::cli::addTrainCommand(app);
  ompl_deform::cli::addEvaluateCommand(app);
  ompl_deform::cli::addPlanCommand(app);
  ompl_deform::cli::addBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "ompl-deform: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
