#pragma once
// Timing helpers shared by the benchmark programs.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace ompl_deform::bench {

/** \brief Clock of all wall-time measurements. */
using Clock = std::chrono::steady_clock;

/** \brief Seconds from \p a to \p b. */
inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/** \brief CPU seconds of the whole process (all threads): a load-independent measure. */
inline double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/** \brief Median of \p v (NaN if empty). */
inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace ompl_deform::bench
