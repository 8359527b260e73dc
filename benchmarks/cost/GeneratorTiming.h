#pragma once
// Data-set generation throughput as bench_generate and bench_contact_vs_bullet time it.
#include "../common/Timing.h"
#include "ompl_deform/cost/DataSetGenerator.h"

namespace ompl_deform::bench {

/** \brief Median trajectories simulated per second over repetitions. */
struct GeneratorRates {
  /** \brief Per second of wall time. */
  double wall = 0;
  /** \brief Per CPU second of the process (load-independent). */
  double cpu = 0;
};

/** \brief Time \p reps runs of DataSetGenerator::run for \p object with \p settings on
    \p threads threads. */
inline GeneratorRates timeGenerator(const cost::DeformableObjectConstPtr& object,
                                    cost::GeneratorSettings settings, int threads, int reps) {
  settings.threads = threads;
  std::vector<double> wall, cpu;
  for (int r = 0; r < reps; ++r) {
    const cost::DataSetGenerator g(object, settings);
    const auto t0 = Clock::now();
    const double cpu0 = cpuSeconds();
    const auto res = g.run();
    wall.push_back(res.simulated / seconds(t0, Clock::now()));
    cpu.push_back(res.simulated / (cpuSeconds() - cpu0));
  }
  return {median(wall), median(cpu)};
}

}  // namespace ompl_deform::bench
