// ProgressBar: status text (done/total, rate, ETA) and non-terminal output that is not spammy.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "ompl_deform/cli/ProgressBar.h"

namespace ompl_deform::cli {
namespace {

TEST(ProgressBar, FormatShowsCountRateAndEta) {
  const std::string s = ProgressBar::format("curtain", 12, 100, 0.52, 169.2, 0);
  EXPECT_NE(s.find("curtain 12/100 (12.0%)"), std::string::npos) << s;
  EXPECT_NE(s.find("0.52/s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 2m49s"), std::string::npos) << s;
  EXPECT_NE(ProgressBar::format("", 5, 10, 1, 5, 10).find("[#####.....]"), std::string::npos);
  EXPECT_NE(ProgressBar::format("", 10, 10, 1, 0, 0).find("ETA 0s"), std::string::npos);
  EXPECT_EQ(ProgressBar::formatDuration(45), "45s");
  EXPECT_EQ(ProgressBar::formatDuration(3 * 3600 + 5 * 60 + 7), "3h05m");
  EXPECT_EQ(ProgressBar::formatDuration(-1), "?");
}

TEST(ProgressBar, NotATerminalWritesFewLines) {
  std::ostringstream out;
  ProgressBar bar(1000, "x", out, /*tty=*/false, /*logInterval=*/3600);
  bar.start();
  for (std::size_t i = 1; i <= 1000; ++i) bar.update(i);
  bar.finish();
  bar.finish();
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1) << s;  // only the final line
  EXPECT_NE(s.find("1000/1000"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
}

TEST(ProgressBar, TerminalRedrawsInPlace) {
  std::ostringstream out;
  ProgressBar bar(3, "x", out, /*tty=*/true);
  bar.start(1);
  bar.update(3);
  bar.finish();
  const std::string s = out.str();
  EXPECT_NE(s.find('\r'), std::string::npos);
  EXPECT_EQ(s.back(), '\n');
}

}  // namespace
}  // namespace ompl_deform::cli
