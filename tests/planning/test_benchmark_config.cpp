#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/ScratchFolder.h"
#include "ompl_deform/planning/BenchmarkConfig.h"
#include "ompl_deform/planning/PlanningError.h"

using ompl_deform::planning::BenchmarkConfig;
using ompl_deform::planning::PlanningError;
namespace fs = std::filesystem;

namespace {

std::string writeConfig(const std::string& name, const std::string& text) {
  const fs::path p = ompl_deform::test::processScratch().path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// The message of the PlanningError thrown by loading \p text, or "" if none is thrown.
std::string loadError(const std::string& text) {
  try {
    BenchmarkConfig::read(writeConfig("bad.cfg", text));
  } catch (const PlanningError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(# comment
[problem]
name = corridor
scene = scenes/corridor.yaml
views = aware, ignore,rigid
alpha = 0.2
collision = fcl
[benchmark]
time_limit = 2.5
mem_limit = 1000
run_count = 7
[planner]
deformation_prmstar =
deformation_prmstar.alpha = 0.8
prmstar =
prmstar.max_nearest_neighbors = 10
rrtstar =
)";

}  // namespace

TEST(BenchmarkConfig, ReadsOmplAppStyleConfig) {
  const std::string path = writeConfig("good.cfg", kGood);
  const BenchmarkConfig c = BenchmarkConfig::read(path);
  EXPECT_EQ(c.name, "corridor");
  EXPECT_EQ(c.scene, (fs::path(path).parent_path() / "scenes/corridor.yaml").string());
  ASSERT_EQ(c.views.size(), 3u);
  EXPECT_EQ(c.views[2], "rigid");
  EXPECT_DOUBLE_EQ(c.alpha, 0.2);
  EXPECT_EQ(c.collision, "fcl");
  EXPECT_DOUBLE_EQ(c.timeLimit, 2.5);
  EXPECT_DOUBLE_EQ(c.memLimit, 1000);
  EXPECT_EQ(c.runCount, 7u);
  EXPECT_EQ(c.output, "good");
  ASSERT_EQ(c.planners.size(), 3u);
  EXPECT_EQ(c.planners[0].name, "deformation_prmstar");
  EXPECT_EQ(c.planners[0].params.at("alpha"), "0.8");
  EXPECT_EQ(c.planners[1].params.at("max_nearest_neighbors"), "10");
  EXPECT_TRUE(c.planners[2].params.empty());
}

TEST(BenchmarkConfig, ErrorsNameTheKey) {
  const std::string head = "[problem]\nscene = s.yaml\n[planner]\nprmstar =\n";
  EXPECT_EQ(loadError(head), "");
  EXPECT_NE(loadError(head + "[benchmark]\nrun_count = 2.5\n").find("run_count"),
            std::string::npos);
  EXPECT_NE(loadError(head + "[benchmark]\ntime_limit = abc\n").find("time_limit"),
            std::string::npos);
  // Crashed fuzz/fuzz_bench_config (UBSan): 1e20 was cast to unsigned (undefined; it became 0).
  EXPECT_NE(
      loadError(head + "[benchmark]\nrun_count = 1e20\n").find("run_count: 1e20 runs is more than"),
      std::string::npos);
  EXPECT_EQ(loadError(head + "[benchmark]\nrun_count = 1000000\n"), "");
  EXPECT_NE(loadError(head + "[benchmark]\ntimelimit = 3\n").find("timelimit"), std::string::npos);
  EXPECT_NE(loadError(head + "[extra]\nx = 1\n").find("[extra]"), std::string::npos);
  EXPECT_NE(
      loadError("[problem]\nscene = s.yaml\nalpha = 1.5\n[planner]\nprmstar =\n").find("alpha"),
      std::string::npos);
  EXPECT_NE(loadError("[problem]\nscene = s.yaml\nviews = aware, fly\n[planner]\nprmstar =\n")
                .find("fly"),
            std::string::npos);
  EXPECT_NE(loadError("[problem]\nscene = s.yaml\n[planner]\nrrt.range = 1\n").find("rrt.range"),
            std::string::npos);
  EXPECT_NE(loadError("[problem]\nname = x\n[planner]\nprmstar =\n").find("scene"),
            std::string::npos);
  EXPECT_NE(loadError("[problem]\nscene = s.yaml\n").find("no planner"), std::string::npos);
  // A malformed line is reported with its line number by the INI parser.
  EXPECT_NE(loadError("[problem]\nscene = s.yaml\nthis is not ini\n").find("bad.cfg:3"),
            std::string::npos);
  // A duplicated key is an error, not a silent override.
  EXPECT_NE(loadError(head + "prmstar =\n"), "");
  // run_count beyond the limit is an error (1e20 used to wrap to 0, "as many as possible").
  for (const char* n : {"1e20", "4294967296", "1000001"})
    EXPECT_NE(loadError(head + "[benchmark]\nrun_count = " + n + "\n")
                  .find("[benchmark] run_count: " + std::string(n) +
                        " runs is more than the limit of 1000000"),
              std::string::npos)
        << n;
  EXPECT_EQ(loadError(head + "[benchmark]\nrun_count = 1000000\n"), "");
}

TEST(BenchmarkConfig, NonRegularAndHugeConfigsAreRefused) {
  const std::string path = writeConfig("huge.cfg", "[problem]\n");
  ASSERT_EQ(::truncate(path.c_str(), 1ll << 31), 0);
  try {
    BenchmarkConfig::read(path);
    ADD_FAILURE() << "huge config accepted";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("benchmark config is 2147483648 bytes, larger than"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
  const std::string fifo = ompl_deform::test::processScratch().file("fifo.cfg");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    BenchmarkConfig::read(fifo);  // would block reading
    ADD_FAILURE() << "FIFO accepted";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("benchmark config is not a regular file"),
              std::string::npos)
        << e.what();
  }
  fs::remove(fifo);
}
