// Data-set generation throughput: trajectories simulated per second for the curtain (2D) and
// the foam mat (3D), serial and on 2 threads, with the same trajectories (same seed), and a
// phase profile of one contact simulation (where the time goes).
//
//   bench_generate [--count N] [--reps R] [--step-length M] [--objects curtain,foam_mat]
//                  [--compare-held] (--help)
//
// Thesis anchor (Table 5.1): curtain 4,693 trajectories in 10 h (0.13/s), foam 22,950 in 24 h
// (0.27/s). Target on a 2-core machine: full curtain set < 5 min, full foam set < 30 min.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "GeneratorTiming.h"
#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/SpatialHash.h"

using namespace ompl_deform;
using bench::Clock;
using bench::cpuSeconds;
using bench::median;
using bench::seconds;

namespace {

struct Phases {
  double hash = 0, contact = 0, fem = 0, energy = 0, settle = 0, skipped = 0, total = 0;
  long femSteps = 0, idleSteps = 0;
};

/** The loop of ContactSimulator::simulate with timers around its phases (same calls, same
    order), for one trajectory. */
Phases profile(const cost::ContactSimulator& sim, const Eigen::Vector3d& a,
               const Eigen::Vector3d& b) {
  Phases ph;
  const auto t0 = Clock::now();
  const auto& st = sim.settings();
  const auto& robot = sim.robot();
  const auto& obj = sim.object();
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / st.stepLength - 1e-9)));
  const double step = length / steps;
  const int substeps =
      std::max(1, static_cast<int>(std::ceil(step / (st.speed * st.maxTimeStep) - 1e-9)));
  fem::DynamicSettings dyn;
  dyn.timeStep = step / st.speed / substeps;
  dyn.solverTolerance = st.solverTolerance;
  fem::DynamicSimulator fs(sim.model(), dyn);
  fs.fixNodes(obj.fixedNodes);
  double maxEdge = 0;
  const auto& p = obj.mesh.nodes();
  for (const auto& t : obj.mesh.surface())
    for (int k = 0; k < 3; ++k) maxEdge = std::max(maxEdge, (p[t[k]] - p[t[(k + 1) % 3]]).norm());
  cost::SpatialHash hash(std::max(robot.boundingRadius(), maxEdge), 4 * obj.mesh.numNodes() + 1);
  std::vector<int> cand;
  const auto [lo, hi] = obj.mesh.bounds();
  const Eigen::Vector3d h = robot.halfExtents();
  const auto [zLo, zHi] = robot.zRange();
  double peak = 0;
  bool started = false, later = true;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d p0 = a + (b - a) * (double(k) / steps);
    const Eigen::Vector3d p1 = a + (b - a) * (double(k + 1) / steps);
    if (!started) {
      const Eigen::Vector3d rlo(p1.x() - h.x(), p1.y() - h.y(), p1.z() + zLo);
      const Eigen::Vector3d rhi(p1.x() + h.x(), p1.y() + h.y(), p1.z() + zHi);
      if (!((rlo.array() <= hi.array()).all() && (rhi.array() >= lo.array()).all())) {
        ++ph.idleSteps;
        continue;
      }
      started = true;
    }
    for (int s = 1; s <= substeps; ++s) {
      const Eigen::Vector3d q = p0 + (p1 - p0) * (double(s) / substeps);
      auto c0 = Clock::now();
      hash.build(fs.positions());
      cand.clear();
      hash.query(Eigen::Vector3d(q.x() - h.x(), q.y() - h.y(), q.z() + zLo),
                 Eigen::Vector3d(q.x() + h.x(), q.y() + h.y(), q.z() + zHi), cand);
      auto c1 = Clock::now();
      for (int i : cand) {
        if (fs.isFixed(i)) continue;
        Eigen::Vector3d local = fs.positions().segment<3>(3 * i) - q, normal;
        if (!robot.pushOut(local, &normal)) continue;
        if (sim.settings().response == cost::ContactResponse::Sliding)
          fs.setContactPlane(i, q + local, normal);
        else
          fs.setKinematicTarget(i, q + local);
      }
      auto c2 = Clock::now();
      fs.step();
      auto c3 = Clock::now();
      ph.hash += seconds(c0, c1);
      ph.contact += seconds(c1, c2);
      ph.fem += seconds(c2, c3);
      ++ph.femSteps;
    }
    auto e0 = Clock::now();
    const double e = fs.elasticEnergy();
    peak = std::max(peak, e);
    const double kin = fs.kineticEnergy();
    auto e1 = Clock::now();
    if (later && k > 0) {
      // ContactSimulator's order: the cheap box test (margin: longest surface edge) first.
      const Eigen::Vector3d m = h + Eigen::Vector3d::Constant(maxEdge);
      const Eigen::Vector3d rlo(p1.x() - m.x(), p1.y() - m.y(), p1.z() + zLo - maxEdge);
      const Eigen::Vector3d rhi(p1.x() + m.x(), p1.y() + m.y(), p1.z() + zHi + maxEdge);
      const bool near = (rlo.array() <= hi.array()).all() && (rhi.array() >= lo.array()).all();
      if (!near && !sim.mayTouch(p1, b)) later = false;
    }
    ph.energy += seconds(e0, e1);
    ph.settle += seconds(e1, Clock::now());
    if (!later && st.settleTolerance > 0 && e + kin <= st.settleTolerance * peak) break;
  }
  ph.total = seconds(t0, Clock::now());
  return ph;
}

struct Row {
  std::string name;
  int dim, tets, threads;
  double rate, cpuRate, thesisRate;
  std::uint64_t fullCount;
  double targetMinutes;
};

/** Cost error and CPU throughput of coarser discretisations against the defaults. */
int runSweep(const std::vector<std::string>& objects, int count) {
  const std::vector<std::pair<double, double>> variants{{0.01, 0.005}, {0.01, 0.01}, {0.01, 0.02},
                                                        {0.01, 0.04},  {0.02, 0.01}, {0.02, 0.08}};
  for (const auto& name : objects) {
    const bool curtain = name.rfind("curtain", 0) == 0;
    auto obj = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(name));
    std::printf("\n%s (dim %d), %d trajectories, serial\n%12s %14s %12s %14s %14s %12s\n",
                name.c_str(), curtain ? 2 : 3, count, "step_length", "max_time_step", "traj/CPU-s",
                "median |rel|", "max |rel|", "total rel");
    Eigen::VectorXd reference;
    for (const auto& [step, dt] : variants) {
      cost::GeneratorSettings s;
      s.dim = curtain ? 2 : 3;
      s.count = count;
      s.seed = 1;
      s.rowsPerTrajectory = 1;  // the whole chord
      s.contact.stepLength = step;
      s.contact.maxTimeStep = dt;
      cost::DataSetGenerator g(obj, s);
      const double cpu0 = cpuSeconds();
      const auto res = g.run();
      const double rate = res.simulated / (cpuSeconds() - cpu0);
      const Eigen::VectorXd c = res.data.costs;
      if (reference.size() == 0) reference = c;
      std::vector<double> rel;
      const double floor = 0.01 * reference.maxCoeff();
      for (int i = 0; i < c.size(); ++i)
        if (reference[i] > floor) rel.push_back(std::abs(c[i] / reference[i] - 1));
      std::printf("%12.3g %14.3g %12.3f %13.2f%% %13.2f%% %11.2f%%\n", step, dt, rate,
                  rel.empty() ? 0.0 : 100 * median(rel),
                  rel.empty() ? 0.0 : 100 * *std::max_element(rel.begin(), rel.end()),
                  100 * (c.sum() / reference.sum() - 1));
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 6, reps = 3;
  double stepLength = 0.01, maxTimeStep = 0.005;
  bool sweep = false, compareHeld = false;
  std::vector<std::string> objects{"curtain", "foam_mat"};
  CLI::App app{
      "bench_generate: data-set generation throughput (trajectories per second) and a "
      "phase profile of one contact simulation"};
  app.add_option("--count", count, "trajectories per object")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--reps", reps, "timing repetitions (medians reported)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--step-length", stepLength, "robot advance per step, m")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-time-step", maxTimeStep, "largest FEM time step, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--objects", objects, "built-in objects")->delimiter(',')->capture_default_str();
  app.add_flag("--sweep", sweep,
               "cost error and speed of coarser step lengths / FEM time steps against the "
               "defaults, on the same trajectories");
  app.add_flag("--compare-held", compareHeld,
               "also time the first release's held contact on the same trajectories (1 thread) "
               "and print the sliding / held CPU time ratio");
  CLI11_PARSE(app, argc, argv);
  if (sweep) return runSweep(objects, count);
  std::vector<Row> rows;
  for (const auto& name : objects) {
    const bool curtain = name.rfind("curtain", 0) == 0;
    const int dim = curtain ? 2 : 3;
    auto obj = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(name));
    cost::GeneratorSettings s;
    s.dim = dim;
    s.count = count;
    s.seed = 1;
    s.contact.stepLength = stepLength;
    s.contact.maxTimeStep = maxTimeStep;
    const auto c0 = Clock::now();
    cost::DataSetGenerator gen(obj, s);
    const double select = seconds(c0, Clock::now());
    // Selection cost of the full thesis-sized set (mayTouch over all candidates).
    auto sFull = s;
    sFull.count = curtain ? 4693 : 22950;
    const auto f0 = Clock::now();
    cost::DataSetGenerator full(obj, sFull);
    const double selectFull = seconds(f0, Clock::now());
    std::printf(
        "\n%s (dim %d): %d tets, %d nodes, robot %s, radius %.3f m, step %.3g m\n"
        "  candidate selection: %.3f s for %d kept; %.2f s for the thesis-sized set of %llu "
        "(%llu drawn, %.1f%% discarded)\n",
        name.c_str(), dim, obj->mesh.numTets(), obj->mesh.numNodes(),
        gen.settings().robot->toString().c_str(), gen.settings().radius, stepLength, select, count,
        selectFull, static_cast<unsigned long long>(sFull.count),
        static_cast<unsigned long long>(full.trajectoriesDrawn()),
        100.0 * full.trajectoriesDiscarded() / full.trajectoriesDrawn());
    // Phase profile over the benchmark trajectories.
    Phases sum;
    for (auto id : gen.keptIds()) {
      const auto c = gen.sampler().candidate(id);
      const Phases p = profile(gen.simulator(), c.start, c.end);
      sum.hash += p.hash;
      sum.contact += p.contact;
      sum.fem += p.fem;
      sum.energy += p.energy;
      sum.settle += p.settle;
      sum.total += p.total;
      sum.femSteps += p.femSteps;
      sum.idleSteps += p.idleSteps;
    }
    const double other = sum.total - sum.hash - sum.contact - sum.fem - sum.energy - sum.settle;
    std::printf(
        "  phases over %d trajectories (%.1f FEM steps/trajectory, %.1f robot steps skipped "
        "before contact):\n"
        "    FEM step %.1f%% (%.2f ms/step), spatial hash %.1f%%, push-out %.1f%%, energy "
        "evaluation %.1f%%, settle test (mayTouch) %.1f%%, other %.1f%%; %.3f s/trajectory\n",
        count, double(sum.femSteps) / count, double(sum.idleSteps) / count,
        100 * sum.fem / sum.total, 1e3 * sum.fem / std::max(1L, sum.femSteps),
        100 * sum.hash / sum.total, 100 * sum.contact / sum.total, 100 * sum.energy / sum.total,
        100 * sum.settle / sum.total, 100 * other / sum.total, sum.total / count);
    for (int threads : {1, 2}) {
      const bench::GeneratorRates rate = bench::timeGenerator(obj, s, threads, reps);
      rows.push_back({name, dim, obj->mesh.numTets(), threads, rate.wall, rate.cpu,
                      curtain ? 4693.0 / 36000 : 22950.0 / 86400, sFull.count,
                      curtain ? 5.0 : 30.0});
      std::printf(
          "  %d thread(s): median %.3f trajectories/s (wall) over %d reps; %.3f per CPU-second "
          "(load-independent)\n",
          threads, rate.wall, reps, rate.cpu);
      if (compareHeld && threads == 1) {
        auto held = s;
        held.contact.response = cost::ContactResponse::Held;
        const bench::GeneratorRates h = bench::timeGenerator(obj, held, 1, reps);
        std::printf(
            "  held contact, 1 thread: %.3f per CPU-second; sliding / held CPU time %.2fx\n", h.cpu,
            h.cpu / rate.cpu);
      }
    }
  }
  // "idle" assumes every thread gets a core: full set / (rate per CPU-second * threads).
  std::printf("\n%-9s %3s %4s %3s %8s %9s %8s %7s %6s %10s %10s %6s\n", "object", "dim", "tets",
              "thr", "traj/s", "traj/CPUs", "thesis/s", "speedup", "full", "est.(wall)",
              "est.(idle)", "target");
  for (const auto& r : rows) {
    const double wall = r.fullCount / r.rate / 60,
                 idle = r.fullCount / (r.cpuRate * r.threads) / 60;
    std::printf("%-9s %3d %4d %3d %8.3f %9.3f %8.3f %6.1fx %6llu %8.1f m %8.1f m %4.0f m%s\n",
                r.name.c_str(), r.dim, r.tets, r.threads, r.rate, r.cpuRate, r.thesisRate,
                r.rate / r.thesisRate, static_cast<unsigned long long>(r.fullCount), wall, idle,
                r.targetMinutes, std::min(wall, idle) <= r.targetMinutes ? "" : "  (missed)");
  }
  return 0;
}
