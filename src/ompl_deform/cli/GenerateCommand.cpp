// `ompl-deform generate`: deformation-cost data sets (thesis 5.5) - deterministic, parallel,
// resumable, shardable (--shard i/n plus --merge) and, when built with MPI, run under mpirun.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/ProgressBar.h"
#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/cost/ShardedGeneration.h"
#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/fem/MaterialFile.h"
#include "ompl_deform/util/OutputFile.h"

#ifdef OMPL_DEFORM_WITH_MPI
#include <mpi.h>
#endif

namespace ompl_deform::cli {
namespace {

using cost::DataSetGenerator;
using dataset::DataSet;

struct GenerateOptions {
  std::string object, out, shard, robot, anchor = "bottom", merge, contact = "sliding";
  std::vector<std::string> shardFiles;
  int dim = 0, rows = 5, threads = 0, voxelCells = 16;
  long long count = 0;
  std::uint64_t seed = 0;
  double radius = 0, stepLength = 0, maxTimeStep = 0;
  double youngsModulus = 0, poissonRatio = 0, density = 0;
  std::string material;
  bool seedGiven = false, threadsGiven = false, quiet = false;
};

std::atomic<bool> gInterrupted{false};

extern "C" void onSignal(int sig) {
  gInterrupted = true;
  std::signal(sig, SIG_DFL);  // a second Ctrl-C kills at once (the checkpoint stays valid)
}

[[noreturn]] void optionError(const std::string& option, const std::string& what) {
  throw std::runtime_error(option + ": " + what);
}

// The material file of --material (E, nu, density), or nothing.
std::optional<fem::Material> materialFile(const GenerateOptions& o) {
  if (o.material.empty()) return std::nullopt;
  if (o.youngsModulus > 0 || o.poissonRatio > 0 || o.density > 0)
    optionError("--material", "replaces --youngs-modulus, --poisson-ratio and --density");
  try {
    return fem::MaterialFile::read(o.material).material;
  } catch (const fem::FemError& e) {
    optionError("--material", e.what());
  }
}

cost::DeformableObjectConstPtr readObject(const GenerateOptions& o) {
  const std::optional<fem::Material> fromFile = materialFile(o);
  if (cost::ObjectLibrary::has(o.object)) {
    auto obj = cost::ObjectLibrary::make(o.object);
    if (fromFile) {
      // The estimated elasticity and density; the object's damping stays.
      obj.material.youngsModulus = fromFile->youngsModulus;
      obj.material.poissonRatio = fromFile->poissonRatio;
      obj.material.density = fromFile->density;
      obj.material.validate("--material " + o.material);
    }
    return std::make_shared<cost::DeformableObject>(std::move(obj));
  }
  if (!std::filesystem::is_regular_file(o.object)) {
    std::string names;
    for (const auto& n : cost::ObjectLibrary::names()) names += (names.empty() ? "" : ", ") + n;
    optionError("--object", "'" + o.object + "' is neither a built-in object (" + names +
                                ") nor an existing mesh file");
  }
  fem::Material mat;
  if (fromFile) {
    mat.youngsModulus = fromFile->youngsModulus;
    mat.poissonRatio = fromFile->poissonRatio;
    mat.density = fromFile->density;
  }
  if (o.youngsModulus > 0) mat.youngsModulus = o.youngsModulus;
  if (o.poissonRatio > 0) mat.poissonRatio = o.poissonRatio;
  if (o.density > 0) mat.density = o.density;
  mat.validate("--youngs-modulus/--poisson-ratio/--density");
  cost::AnchorRule rule = cost::AnchorRule::Bottom;
  if (o.anchor == "top")
    rule = cost::AnchorRule::Top;
  else if (o.anchor == "none")
    rule = cost::AnchorRule::None;
  else if (o.anchor != "bottom")
    optionError("--anchor", "must be bottom, top or none, is '" + o.anchor + "'");
  return std::make_shared<cost::DeformableObject>(
      cost::ObjectLibrary::fromFile(o.object, mat, rule, 0.02, o.voxelCells));
}

cost::GeneratorSettings makeSettings(const GenerateOptions& o) {
  if (o.object.empty()) optionError("--object", "is required");
  if (o.out.empty()) optionError("--out", "is required");
  if (o.dim != 2 && o.dim != 3) optionError("--dim", "is required and must be 2 or 3");
  if (o.count < 1) optionError("--count", "is required and must be >= 1");
  if (!o.seedGiven) optionError("--seed", "is required");
  if (o.rows < 1) optionError("--rows", "must be >= 1");
  if (o.threads < 0) optionError("--threads", "must be >= 0 (0: all cores)");
  cost::GeneratorSettings s;
  s.dim = o.dim;
  s.count = static_cast<std::uint64_t>(o.count);
  s.seed = o.seed;
  s.rowsPerTrajectory = o.rows;
  s.threads = o.threads;
  if (o.radius < 0) optionError("--radius", "must be > 0 (or 0 for the default)");
  s.radius = o.radius;
  if (!o.robot.empty()) s.robot = cost::RobotShape::parse(o.robot, "--robot");
  if (o.stepLength < 0) optionError("--step-length", "must be > 0");
  if (o.stepLength > 0) s.contact.stepLength = o.stepLength;
  if (o.maxTimeStep < 0) optionError("--max-time-step", "must be > 0");
  if (o.maxTimeStep > 0) s.contact.maxTimeStep = o.maxTimeStep;
  try {
    s.contact.response = cost::contactResponseFromName(o.contact);
  } catch (const cost::CostError& e) {
    optionError("--contact", e.what());
  }
  if (!o.shard.empty()) {
    const size_t slash = o.shard.find('/');
    bool ok = slash != std::string::npos;
    try {
      size_t a = 0, b = 0;
      if (ok) {
        s.shardIndex = std::stoi(o.shard.substr(0, slash), &a);
        s.shardCount = std::stoi(o.shard.substr(slash + 1), &b);
        ok = a == slash && b == o.shard.size() - slash - 1;
      }
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok || s.shardCount < 1 || s.shardIndex < 0 || s.shardIndex >= s.shardCount)
      optionError("--shard", "expected i/n with 0 <= i < n, got '" + o.shard + "'");
  }
  return s;
}

void describe(const DataSetGenerator& gen, const cost::DeformableObject& obj, std::size_t todo) {
  const auto& s = gen.settings();
  std::cout << "object " << obj.name << " (" << obj.mesh.numTets() << " tets, "
            << obj.mesh.numNodes() << " nodes), dim " << s.dim << ", radius " << s.radius
            << " m, robot " << s.robot->toString() << ", step " << s.contact.stepLength << " m, "
            << cost::contactResponseName(s.contact.response) << " contact\n"
            << "candidates drawn " << gen.trajectoriesDrawn() << ", discarded "
            << gen.trajectoriesDiscarded() << " (cannot touch), kept " << gen.keptIds().size();
  if (s.shardCount > 1) std::cout << "; shard " << s.shardIndex << "/" << s.shardCount;
  std::cout << "; simulating " << todo << " trajectories on " << s.threads << " thread(s)\n"
            << std::flush;
}

/* The files generate reads: a mesh --object (both files of a TetGen pair), --material and shard
   files. */
std::vector<util::OutputFile::Named> inputsOf(const GenerateOptions& o) {
  std::vector<util::OutputFile::Named> in;
  if (!o.object.empty() && !cost::ObjectLibrary::has(o.object)) {
    in.emplace_back("--object", o.object);
    const std::filesystem::path p(o.object);
    if (p.extension() == ".node" || p.extension() == ".ele")
      in.emplace_back("--object",
                      std::filesystem::path(p)
                          .replace_extension(p.extension() == ".node" ? ".ele" : ".node")
                          .string());
  }
  if (!o.material.empty()) in.emplace_back("--material", o.material);
  for (const auto& f : o.shardFiles) in.emplace_back("shard file", f);
  return in;
}

void runMerge(const GenerateOptions& o) {
  if (o.shardFiles.empty()) optionError("--merge", "needs the shard files after OUT");
  util::OutputFile::checkAll({{"--merge", o.merge}}, inputsOf(o));
  std::vector<std::pair<std::string, DataSet>> shards;
  for (const auto& f : o.shardFiles) shards.emplace_back(f, DataSet::read(f));
  const DataSet merged = DataSetGenerator::merge(shards);
  merged.write(o.merge);
  std::cout << "merged " << shards.size() << " shards into " << o.merge << ": " << merged.size()
            << " rows of " << merged.info.trajectoriesDrawn - merged.info.trajectoriesDiscarded
            << " trajectories, checksum " << merged.checksum() << "\n";
}

std::string interruptedMessage(const std::string& checkpoint, std::size_t done, std::size_t total) {
  return "interrupted after " + std::to_string(done) + "/" + std::to_string(total) +
         " trajectories; they are kept in " + checkpoint + " - rerun the same command to resume";
}

#ifdef OMPL_DEFORM_WITH_MPI
/** True if this process was started by mpirun/mpiexec (Open MPI, MPICH/PMI or PMIx). */
bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

/** MPI_Init / MPI_Finalize. */
struct MpiSession {
  int rank = 0, size = 1;
  MpiSession() {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
};

/** The collectives of cost::ShardedGeneration over MPI_COMM_WORLD. */
class MpiCommunicator : public cost::ShardCommunicator {
 public:
  explicit MpiCommunicator(const MpiSession& mpi) : mpi_(mpi) {}
  int rank() const override { return mpi_.rank; }
  int size() const override { return mpi_.size; }
  int allMin(int value) override {
    int worst = value;
    MPI_Allreduce(&value, &worst, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return worst;
  }
  /** Counts, then ids, costs and inputs (row-major) to rank 0. */
  std::vector<cost::ShardRows> gatherRows(const cost::ShardRows& mine) override {
    const int d = mine.dim, n = mine.size(), size = mpi_.size, root = mpi_.rank == 0;
    std::vector<int> counts(size), offsets(size);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size; ++r) {
      offsets[r] = total;
      total += counts[r];
    }
    std::vector<std::int64_t> allIds(root ? total : 0);
    std::vector<double> allX(root ? static_cast<size_t>(total) * d : 0), allY(root ? total : 0);
    MPI_Gatherv(mine.ids.data(), n, MPI_INT64_T, allIds.data(), counts.data(), offsets.data(),
                MPI_INT64_T, 0, MPI_COMM_WORLD);
    MPI_Gatherv(mine.costs.data(), n, MPI_DOUBLE, allY.data(), counts.data(), offsets.data(),
                MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::vector<int> countsX(size), offsetsX(size);
    for (int r = 0; r < size; ++r) {
      countsX[r] = counts[r] * d;
      offsetsX[r] = offsets[r] * d;
    }
    MPI_Gatherv(mine.inputs.data(), n * d, MPI_DOUBLE, allX.data(), countsX.data(), offsetsX.data(),
                MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::vector<cost::ShardRows> out;
    if (!root) return out;
    for (int r = 0; r < size; ++r) {
      cost::ShardRows rows;
      rows.dim = d;
      rows.ids.assign(allIds.begin() + offsets[r], allIds.begin() + offsets[r] + counts[r]);
      rows.costs.assign(allY.begin() + offsets[r], allY.begin() + offsets[r] + counts[r]);
      rows.inputs.assign(allX.begin() + offsetsX[r], allX.begin() + offsetsX[r] + countsX[r]);
      out.push_back(std::move(rows));
    }
    return out;
  }
  int broadcast(int value) override {
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
  }

 private:
  const MpiSession& mpi_;
};

/** Rank r simulates shard r/size; rank 0 gathers the rows and writes the merged file. */
void runMpi(const GenerateOptions& o, const MpiSession& mpi) {
  using cost::ShardedGeneration;
  MpiCommunicator comm(mpi);
  std::unique_ptr<ProgressBar> bar;
  const auto res = ShardedGeneration::run(
      comm, o.out,
      [&](int rank, int size) {
        if (!o.shard.empty())
          optionError("--shard", "cannot be combined with mpirun (ranks shard)");
        auto s = makeSettings(o);
        util::OutputFile::checkAll(
            {{"--out", o.out},
             {"--out (checkpoint)", ShardedGeneration::checkpointPath(o.out, rank, size)}},
            inputsOf(o));
        const auto obj = readObject(o);
        s.shardIndex = rank;
        s.shardCount = size;
        if (!o.threadsGiven) s.threads = 1;
        return std::make_unique<DataSetGenerator>(obj, s);
      },
      [&](const DataSetGenerator& gen, std::size_t total) {
        if (mpi.rank != 0) return;
        describe(gen, gen.simulator().object(), total);
        std::cout << "MPI: " << mpi.size << " ranks, each simulates one shard (progress: rank 0)\n"
                  << std::flush;
        if (!o.quiet)
          bar = std::make_unique<ProgressBar>(total, "rank 0/" + std::to_string(mpi.size));
      },
      [&](const cost::GenerationProgress& p) {
        if (bar) {
          if (p.done == p.resumed) bar->start(p.resumed);
          bar->update(p.done);
        }
        return !gInterrupted.load();
      });
  if (bar) bar->finish();
  using Status = ShardedGeneration::Status;
  if (res.run != Status::Complete) {
    if (res.local != Status::Complete)
      std::cerr << "ompl-deform: rank " << mpi.rank << ": "
                << (res.local == Status::Interrupted
                        ? interruptedMessage(res.checkpoint, res.done, res.total)
                        : res.error)
                << "\n";
    throw std::runtime_error(res.run == Status::Interrupted
                                 ? "MPI run interrupted; rerun the same mpirun command to resume"
                                 : "MPI run failed on at least one rank");
  }
  if (!res.written) {
    if (mpi.rank == 0) throw std::runtime_error(res.writeError);
    throw std::runtime_error("rank 0 could not write " + o.out);
  }
  if (mpi.rank == 0)
    std::cout << "wrote " << o.out << ": " << res.merged.size() << " rows of " << res.trajectories
              << " trajectories from " << mpi.size << " ranks, checksum " << res.merged.checksum()
              << "\n";
}
#endif

void runGenerate(const GenerateOptions& o) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  if (!o.merge.empty()) {
    runMerge(o);
    return;
  }
  if (!o.shardFiles.empty())
    optionError("generate", "shard files are only accepted with --merge OUT");
#ifdef OMPL_DEFORM_WITH_MPI
  if (launchedByMpi()) {
    MpiSession mpi;
    if (mpi.size > 1) {
      runMpi(o, mpi);
      return;
    }
  }
#endif
  if (o.object.empty()) optionError("--object", "is required");
  const auto settings = makeSettings(o);  // option errors before the object is built
  util::OutputFile::checkAll(
      {{"--out", o.out}, {"--out (checkpoint)", DataSetGenerator::checkpointPath(o.out)}},
      inputsOf(o));
  const auto obj = readObject(o);
  const auto t0 = std::chrono::steady_clock::now();
  DataSetGenerator gen(obj, settings);
  const std::size_t total = gen.shardIds().size();
  describe(gen, *obj, total);
  std::unique_ptr<ProgressBar> bar;
  const std::string label = settings.shardCount > 1 ? obj->name + " " + o.shard : obj->name;
  if (!o.quiet) bar = std::make_unique<ProgressBar>(total, label);
  const std::string checkpoint = DataSetGenerator::checkpointPath(o.out);
  std::size_t resumed = 0, done = 0;
  const bool complete = gen.generate(o.out, [&](const cost::GenerationProgress& p) {
    if (p.done == p.resumed) {
      resumed = p.resumed;
      if (resumed)
        std::cout << "resuming: " << resumed << " trajectories read from " << checkpoint << "\n"
                  << std::flush;
      if (bar) bar->start(p.resumed);
    }
    done = p.done;
    if (bar) bar->update(p.done);
    return !gInterrupted.load();
  });
  if (bar) bar->finish();
  if (!complete) throw std::runtime_error(interruptedMessage(checkpoint, done, total));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t simulated = total - resumed;
  std::cout << "wrote " << o.out << ": " << total * settings.rowsPerTrajectory << " rows of "
            << total << " trajectories (" << simulated << " simulated in " << secs << " s, "
            << (secs > 0 ? simulated / secs : 0.0) << " per s)\n";
}

}  // namespace

void addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate",
      "Generate a deformation-cost data set (thesis 5.5): random straight trajectories between "
      "points of the bounding circle (dim 2, 1 deg) or sphere (dim 3, 5,473-point spiral); the "
      "ones that cannot touch the object are discarded and counted, the others simulated. "
      "Deterministic for a seed and identical for any --threads, --shard split or MPI rank "
      "count; resumable (finished trajectories are kept in OUT.partial; rerun the same command "
      "after an interruption). Merge shards with: generate --merge OUT SHARD...");
  auto o = std::make_shared<GenerateOptions>();
  cmd->add_option("--object", o->object,
                  "built-in object (ball, curtain, foam_cube, foam_mat, rubber_duck, teddy) or a "
                  "mesh file (.obj/.stl/.node/.ele/.msh); required");
  cmd->add_option("--dim", o->dim, "2: planar trajectories (z = 0 plane), 3: spatial; required");
  cmd->add_option("--count", o->count, "number N of simulated (kept) trajectories; required");
  cmd->add_option("--seed", o->seed, "seed of the trajectory sampler; required")
      ->each([o](const std::string&) { o->seedGiven = true; });
  cmd->add_option("--out", o->out, "output data-set file (docs/dataset-format.md); required");
  cmd->add_option("--rows", o->rows,
                  "rows per trajectory: cumulative cost at random lengths l, the last the whole "
                  "chord")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0: all cores; 1 per rank under MPI)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->threadsGiven = true; });
  cmd->add_option("--shard", o->shard,
                  "i/n: simulate only the kept trajectories k with k % n == i (merge the n shard "
                  "files with --merge; default: the whole data set)");
  cmd->add_option("--robot", o->robot,
                  "robot body: sphere:R, cylinder:R:ZMIN:ZMAX or box:HX:HY:HZ (default: dim 2 "
                  "cylinder:0.15 over the object's height, dim 3 sphere:0.05)");
  cmd->add_option("--radius", o->radius,
                  "radius of the bounding circle/sphere in m (default: object's bounding radius "
                  "+ robot radius + 0.02)");
  cmd->add_option("--step-length", o->stepLength,
                  "robot advance per simulation step in m (default 0: 0.01)");
  cmd->add_option("--max-time-step", o->maxTimeStep,
                  "largest FEM time step in s (default 0: 0.005)");
  cmd->add_option("--contact", o->contact,
                  "contact response: sliding (frictionless, nodes slide along the robot) or held "
                  "(nodes held at their closest surface point, the first release's)")
      ->capture_default_str();
  cmd->add_option("--youngs-modulus", o->youngsModulus,
                  "Young's modulus in Pa (mesh files; default 0: 1e4)");
  cmd->add_option("--poisson-ratio", o->poissonRatio, "Poisson ratio (mesh files; default 0: 0.3)");
  cmd->add_option("--density", o->density, "density in kg/m^3 (mesh files; default 0: 100)");
  cmd->add_option("--material", o->material,
                  "material file (estimate --material-out): E, nu and density of the object, "
                  "built-in or mesh file (replaces --youngs-modulus/--poisson-ratio/--density)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--anchor", o->anchor, "fixed nodes of a mesh file: bottom, top or none")
      ->capture_default_str();
  cmd->add_option("--voxel-cells", o->voxelCells, "voxel cells along the longest axis (.obj/.stl)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar (default: a progress bar)");
  cmd->add_option("--merge", o->merge,
                  "merge mode: write the data set OUT from the shard files given as arguments "
                  "(checks they come from one run and are complete; default: generate)");
  cmd->add_option("shards", o->shardFiles, "shard files (with --merge; default: none)");
  cmd->callback([o] { runGenerate(*o); });
}

}  // namespace ompl_deform::cli
