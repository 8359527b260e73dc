// ompl-deform: one command-line tool whose subcommands expose every capability.
#include <exception>
#include <iostream>
#include <string>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/util/Version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "ompl-deform: motion planning through deformable objects (FEM, GP cost "
      "functions, OMPL planners)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ompl-deform " OMPL_DEFORM_VERSION);
  ompl_deform::cli::addSimulateCommand(app);
  ompl_deform::cli::addGenerateCommand(app);
  ompl_deform::cli::addTrainCommand(app);
  ompl_deform::cli::addEvaluateCommand(app);
  ompl_deform::cli::addPlanCommand(app);
  ompl_deform::cli::addBenchCommand(app);
  ompl_deform::cli::addAcquireCommand(app);
  ompl_deform::cli::addEstimateCommand(app);
  ompl_deform::cli::addPredictCommand(app);
  ompl_deform::cli::addNavigatePlanCommand(app);
  ompl_deform::cli::addLearnSensorCommand(app);
  ompl_deform::cli::addNavigateCommand(app);
  // CLI11 would show the main help for `ompl-deform estimate --help` and exit 0.
  const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
  auto known = [&](const std::string& name) {
    for (const CLI::App* sub : subcommands)
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::string names;
    for (const CLI::App* sub : subcommands) names += (names.empty() ? "" : ", ") + sub->get_name();
    std::cerr << "ompl-deform: error: unknown subcommand '" << argv[1]
              << "' (expected one of: " << names << "; see ompl-deform --help)\n";
    return 1;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every error, CLI11's own (a missing input file, a bad
    // option) included, exits 1 like the commands' errors.
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "ompl-deform: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
