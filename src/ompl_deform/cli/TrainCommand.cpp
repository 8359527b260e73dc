// `ompl-deform train`: learn a GP deformation cost function from a data set (thesis 5.3-5.5)
// and save it as a model file.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/dataset/DataSet.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

/* Defaults are gp::CostModelOptions' (shared with `evaluate`). */
struct TrainArgs {
  const gp::CostModelOptions defaults{};
  std::string data, out, kernel = defaults.kernel, strategy = "gpd", target = defaults.target,
                         backTransform = defaults.backTransform, features = defaults.features;
  double targetScale = defaults.targetScale, minNoise = defaults.train.minNoiseRatio;
  int neighbors = 0, maxTrain = defaults.maxTrainSamples, maxFull = defaults.maxFullSamples,
      restarts = defaults.train.restarts, localIterations = defaults.localIterations;
  std::uint64_t seed = defaults.train.seed;
  bool keepZeros = false, quiet = false;
};

void runTrain(const TrainArgs& a) {
  using Clock = std::chrono::steady_clock;
  util::OutputFile::checkAll({{"--out", a.out}}, {{"--data", a.data}});
  const auto t0 = Clock::now();
  const dataset::DataSet data = dataset::DataSet::read(a.data);
  const double loadS = std::chrono::duration<double>(Clock::now() - t0).count();
  gp::CostModelOptions o;
  o.kernel = a.kernel;
  o.strategy = gp::strategyFromString(a.strategy);
  // Thesis 5.5.5: M = 25 neighbors in 2D, 50 in 3D; IDW uses 10.
  o.neighbors =
      a.neighbors > 0
          ? a.neighbors
          : (o.strategy == gp::Strategy::InverseDistance ? 10 : (data.info.dim == 2 ? 25 : 50));
  o.maxTrainSamples = a.maxTrain;
  o.maxFullSamples = a.maxFull;
  o.excludeZeroCosts = !a.keepZeros;
  o.localIterations = a.localIterations;
  o.target = a.target;
  o.targetScale = a.targetScale;
  o.backTransform = a.backTransform;
  o.features = a.features;
  o.train.restarts = a.restarts;
  o.train.minNoiseRatio = a.minNoise;
  o.train.seed = a.seed;
  if (!a.quiet) o.train.progress = [](const std::string& s) { std::cerr << "  " << s << "\n"; };
  std::cerr << "train: " << a.data << ": object '" << data.info.object << "', dim " << data.info.dim
            << ", " << data.size() << " rows (loaded in " << std::fixed << std::setprecision(3)
            << loadS << " s)\n";
  const auto t1 = Clock::now();
  const gp::CostModelPtr m = gp::CostModel::fit(data, o);
  const double fitS = std::chrono::duration<double>(Clock::now() - t1).count();
  m->write(a.out);
  const auto t2 = Clock::now();
  const gp::CostModelPtr check = gp::CostModel::read(a.out, data.info.object);
  const double reloadMs = std::chrono::duration<double, std::milli>(Clock::now() - t2).count();

  std::cout << "model      " << a.out << " (" << std::filesystem::file_size(a.out) / 1024
            << " KiB, reloads in " << std::setprecision(1) << reloadMs << " ms)\n"
            << "strategy   " << gp::toString(m->strategy()) << ", M = " << m->neighbors()
            << ", kernel " << m->kernelOption() << "\n"
            << "target     " << m->target().name();
  if (m->target().kind() == gp::TargetTransform::Kind::Log)
    std::cout << ": z = log(1 + y / c), c = " << std::setprecision(6) << m->target().scale()
              << ", back-transform " << m->target().backTransformName();
  std::cout << "\n"
            << "features   " << gp::TrajectoryFeatures::toString(m->features()) << "\n"
            << "rows       " << m->size() << " used of " << data.size() << " ("
            << (data.costs.array() == 0.0).count() << " with zero cost"
            << (a.keepZeros ? ", kept" : ", left out") << ")\n";
  if (m->strategy() != gp::Strategy::InverseDistance) {
    std::cout << "hyperparam";
    const auto names = m->kernel().paramNames();
    for (int i = 0; i < m->kernel().numParams(); ++i)
      std::cout << " " << names[i].substr(4) << "=" << std::setprecision(4)
                << std::exp(m->kernel().logParams()[i]);
    std::cout << " sigma_n=" << std::exp(m->logNoise()) << "\n"
              << "log ML     " << std::fixed << std::setprecision(2) << m->trainResult().initialLml
              << " -> " << m->trainResult().finalLml << " (" << m->trainResult().evaluations
              << " evaluations)\n";
  }
  std::cout << "time       " << std::setprecision(2) << fitS << " s\n";
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* c = app.add_subcommand("train", "Learn a GP deformation cost function from a data set");
  c->add_option("--data", a->data, "Data set file (ompl_deform_dataset)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", a->out, "Model file to write")->required();
  c->add_option("--kernel", a->kernel,
                "Covariance: se (trajectory SE, chordal), nn, se_ard, se_geodesic")
      ->check(CLI::IsMember({"se", "nn", "se_ard", "se_geodesic"}))
      ->capture_default_str();
  c->add_option("--strategy", a->strategy,
                "gpd (local GPs), gpo (locally optimised), gpf (full), idw")
      ->check(CLI::IsMember({"gpd", "gpo", "gpf", "idw"}))
      ->capture_default_str();
  c->add_option("--neighbors", a->neighbors,
                "M nearest neighbors (default 0: 25 in 2D, 50 in 3D, 10 for idw)")
      ->check(CLI::Range(0, gp::CostModel::kMaxNeighbors));
  c->add_option("--target", a->target,
                "Output warp of the GP strategies: none (GPs on the costs), log (GPs on "
                "z = log(1 + y / c); helps with heavy-tailed costs; not for idw) or auto (log "
                "for gpd, gpo, gpf; none for idw)")
      ->check(CLI::IsMember({"auto", "none", "log"}))
      ->capture_default_str();
  c->add_option("--target-scale", a->targetScale,
                "c of --target log (default 0: the median of the non-zero training costs)");
  c->add_option("--back-transform", a->backTransform,
                "Cost of a log-target prediction N(m, s^2): median c (e^m - 1) (robust) or mean "
                "c (e^(m + s^2/2) - 1)")
      ->check(CLI::IsMember({"median", "mean"}))
      ->capture_default_str();
  c->add_option("--features", a->features,
                "Kernel features of a trajectory: endpoints (u_s, u_e, l; thesis 5.3.2), chord "
                "(midpoint, half chord, signed distance past the midpoint; separates where a "
                "line passes from where it points) or auto (chord for 3D data, endpoints for 2D, "
                "idw and se_geodesic)")
      ->check(CLI::IsMember({"auto", "endpoints", "chord"}))
      ->capture_default_str();
  c->add_option("--max-train", a->maxTrain, "Rows used to train hyperparameters (as in evaluate)")
      ->capture_default_str();
  c->add_option("--max-full", a->maxFull, "Rows a full GP conditions on (as in evaluate)")
      ->capture_default_str();
  c->add_option("--restarts", a->restarts, "Optimiser restarts (as in evaluate)")
      ->capture_default_str();
  c->add_option("--min-noise", a->minNoise,
                "Lower bound of the noise sd sigma_n relative to the RMS of the training targets")
      ->check(CLI::Range(1e-6, 0.99))
      ->capture_default_str();
  c->add_option("--local-iterations", a->localIterations, "GPO iterations per query")
      ->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of subsets and restarts")->capture_default_str();
  c->add_flag("--keep-zeros", a->keepZeros, "Train on zero-cost rows too (default: left out)");
  c->add_flag("--quiet", a->quiet, "No progress output (default: progress on stderr)");
  c->callback([a] { runTrain(*a); });
}

}  // namespace ompl_deform::cli
