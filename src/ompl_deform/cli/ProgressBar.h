#pragma once
#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

namespace ompl_deform::cli {

/** \brief Progress display for long runs: done/total, percentage, rate per second and ETA.

    On a terminal the line is redrawn in place (at most ten times a second); otherwise (logs,
    CI) a full line is written at most every \p logInterval seconds, plus one at the end, so
    the output is not spammy. Thread safe. */
class ProgressBar {
 public:
  /** \brief Bar for \p total items labelled \p label writing to \p out; \p tty selects the
      redraw-in-place mode (default: whether stderr is a terminal). */
  ProgressBar(std::size_t total, std::string label, std::ostream& out, bool tty,
              double logInterval = 5.0);
  /** \brief Bar on std::cerr, redrawn in place when stderr is a terminal. */
  ProgressBar(std::size_t total, std::string label);
  /** \brief Start timing; \p initial items are already done (resumed) and do not count
      toward the rate. */
  void start(std::size_t initial = 0);
  /** \brief Report \p done items finished; prints if due. */
  void update(std::size_t done);
  /** \brief Print the final state and end the line (idempotent). */
  void finish();
  /** \brief The status text, e.g. "curtain  12/100 (12.0%)  0.52/s  ETA 2m49s". */
  static std::string format(const std::string& label, std::size_t done, std::size_t total,
                            double ratePerSecond, double etaSeconds, int barWidth);
  /** \brief Duration as "45s", "2m49s" or "3h05m"; "?" for a negative or non-finite value. */
  static std::string formatDuration(double seconds);

 private:
  void print(bool final);
  using Clock = std::chrono::steady_clock;
  std::size_t total_, initial_ = 0, done_ = 0;
  std::string label_;
  std::ostream& out_;
  bool tty_, finished_ = false;
  double logInterval_;
  Clock::time_point start_, lastPrint_;
  std::mutex mutex_;
};

}  // namespace ompl_deform::cli
