#include "ompl_deform/cli/ProgressBar.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace ompl_deform::cli {

ProgressBar::ProgressBar(std::size_t total, std::string label, std::ostream& out, bool tty,
                         double logInterval)
    : total_(total),
      label_(std::move(label)),
      out_(out),
      tty_(tty),
      logInterval_(logInterval),
      start_(Clock::now()),
      lastPrint_(start_) {}

ProgressBar::ProgressBar(std::size_t total, std::string label)
    : ProgressBar(total, std::move(label), std::cerr, ::isatty(STDERR_FILENO) != 0) {}

void ProgressBar::start(std::size_t initial) {
  std::lock_guard<std::mutex> lock(mutex_);
  initial_ = done_ = initial;
  start_ = Clock::now();
  lastPrint_ = start_;
  if (tty_) print(false);
}

void ProgressBar::update(std::size_t done) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  const double since = std::chrono::duration<double>(Clock::now() - lastPrint_).count();
  // Off a terminal the last state is left to finish(), which prints it once.
  if (since >= (tty_ ? 0.1 : logInterval_) && (tty_ || done_ < total_)) print(false);
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  print(true);
}

void ProgressBar::print(bool final) {
  const auto now = Clock::now();
  lastPrint_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - initial_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - std::min(done_, total_)) / rate : -1.0;
  const std::string text = format(label_, done_, total_, rate, eta, tty_ ? 24 : 0);
  if (tty_)
    out_ << "\r" << text << "\x1b[K" << (final ? "\n" : "") << std::flush;
  else
    out_ << text << (final ? "  (" + formatDuration(elapsed) + " elapsed)" : "") << "\n"
         << std::flush;
}

std::string ProgressBar::formatDuration(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t < 60)
    std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

std::string ProgressBar::format(const std::string& label, std::size_t done, std::size_t total,
                                double rate, double eta, int barWidth) {
  const double frac = total ? std::min(1.0, static_cast<double>(done) / total) : 1.0;
  std::string out = label.empty() ? "" : label + " ";
  if (barWidth > 0) {
    const int filled = static_cast<int>(frac * barWidth);
    out += "[" + std::string(filled, '#') + std::string(barWidth - filled, '.') + "] ";
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "%zu/%zu (%.1f%%)  %.3g/s  ETA %s", done, total, 100 * frac, rate,
                done >= total ? "0s" : formatDuration(eta).c_str());
  return out + buf;
}

}  // namespace ompl_deform::cli
