// parallelFor: every item exactly once, the stop condition evaluated by the caller only and
// honoured between items, errors rethrown after the workers joined.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ompl_deform/planning/ParallelFor.h"

using ompl_deform::planning::parallelFor;

TEST(ParallelFor, EveryItemOnceOnAnyThreadCount) {
  for (unsigned threads : {0u, 1u, 2u, 7u, 1000u}) {
    std::vector<std::atomic<int>> hits(500);
    const std::size_t started =
        parallelFor(hits.size(), threads, [&](std::size_t i) { ++hits[i]; });
    EXPECT_EQ(started, hits.size());
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads << " threads";
  }
  EXPECT_EQ(parallelFor(0, 4, [](std::size_t) { FAIL(); }), 0u);
}

TEST(ParallelFor, StopIsEvaluatedByTheCallerAndEndsTheWork) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> done{0}, foreign{0};
  // Each item takes 20 us, so the other worker cannot finish all of them (2 s) while the
  // caller waits to be scheduled.
  auto item = [&](std::size_t) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(20)) {
    }
    ++done;
  };
  const std::size_t started = parallelFor(100000, 2, item, [&] {
    if (std::this_thread::get_id() != caller) ++foreign;
    return done.load() >= 100;
  });
  EXPECT_EQ(foreign.load(), 0);
  EXPECT_GE(started, 100u);
  EXPECT_LT(started, 100000u);
  EXPECT_EQ(static_cast<std::size_t>(done.load()), started);  // the items started all ran
}

TEST(ParallelFor, FirstErrorIsRethrown) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallelFor(1000, 3,
                           [&](std::size_t i) {
                             if (i == 10) throw std::runtime_error("item 10");
                             ++done;
                           }),
               std::runtime_error);
  EXPECT_LT(done.load(), 1000);
}
