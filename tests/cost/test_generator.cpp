// Data-set generation (thesis 5.5): serial, threaded, sharded-and-merged and resumed runs give
// byte-identical files; discarded candidates match a brute-force mayTouch count; merge and
// resume reject mismatched, incomplete or foreign inputs with clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "GeneratorTestUtil.h"
#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/DataSetGenerator.h"

namespace ompl_deform::cost {
namespace {

using dataset::DataSet;
using dataset::DataSetInfo;

namespace fs = std::filesystem;
using namespace test;  // NOLINT: cube(), small(), readFile(), tempPath()

std::string mergeError(const std::vector<std::pair<std::string, DataSet>>& shards) {
  try {
    DataSetGenerator::merge(shards);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Generator, SerialThreadsShardsAndResumeGiveIdenticalFiles) {
  const std::string serial = tempPath("serial.ds"), threaded = tempPath("threads.ds"),
                    merged = tempPath("merged.ds"), resumed = tempPath("resumed.ds");
  DataSetGenerator gen(cube(), small());
  ASSERT_TRUE(gen.generate(serial));
  EXPECT_FALSE(fs::exists(DataSetGenerator::checkpointPath(serial)));
  const DataSet ds = DataSet::read(serial);
  ASSERT_EQ(ds.size(), 6 * 4);
  EXPECT_EQ(ds.info.trajectoriesDrawn - ds.info.trajectoriesDiscarded, 6u);
  // Rows per trajectory: ids ascending, l ascending ending at the chord, costs cumulative.
  for (int t = 0; t < 6; ++t) {
    for (int k = 1; k < 4; ++k) {
      const int i = 4 * t + k;
      EXPECT_EQ(ds.trajectoryIds[i], ds.trajectoryIds[i - 1]);
      EXPECT_GE(ds.inputs(i, 4), ds.inputs(i - 1, 4));
      EXPECT_GE(ds.costs[i], ds.costs[i - 1]);
    }
    if (t > 0) {
      EXPECT_LT(ds.trajectoryIds[4 * (t - 1)], ds.trajectoryIds[4 * t]);
    }
    EXPECT_EQ(static_cast<std::uint64_t>(ds.trajectoryIds[4 * t]), gen.keptIds()[t]);
    const auto& p = gen.sampler().parametrisation();
    EXPECT_NEAR(ds.inputs(4 * t + 3, 4), p.chordLength(ds.inputs.row(4 * t + 3).transpose()),
                1e-12);
  }
  EXPECT_GT(ds.costs.maxCoeff(), 0.0);

  auto s2 = small();
  s2.threads = 2;
  ASSERT_TRUE(DataSetGenerator(cube(), s2).generate(threaded));
  EXPECT_EQ(readFile(serial), readFile(threaded));

  std::vector<std::pair<std::string, DataSet>> shards;
  for (int i = 0; i < 2; ++i) {
    auto s = small();
    s.shardIndex = i;
    s.shardCount = 2;
    const std::string path = tempPath("shard" + std::to_string(i) + ".ds");
    ASSERT_TRUE(DataSetGenerator(cube(), s).generate(path));
    shards.emplace_back(path, DataSet::read(path));
    EXPECT_EQ(shards.back().second.info.simulation.at("shard"), std::to_string(i) + "/2");
    EXPECT_EQ(shards.back().second.size(), 3 * 4);
  }
  DataSetGenerator::merge(shards).write(merged);
  EXPECT_EQ(readFile(serial), readFile(merged));

  // Interrupt after two trajectories, add a torn line as a kill mid-write would, resume.
  int calls = 0;
  auto stopAfterTwo = [&](const GenerationProgress& p) {
    ++calls;
    return p.done < 2;
  };
  EXPECT_FALSE(gen.generate(resumed, stopAfterTwo));
  EXPECT_FALSE(fs::exists(resumed));
  const std::string cp = DataSetGenerator::checkpointPath(resumed);
  ASSERT_TRUE(fs::exists(cp));
  {
    std::ofstream torn(cp, std::ios::app | std::ios::binary);
    torn << "traj " << gen.keptIds()[5] << " 0.25 1.5";
  }
  std::size_t resumedCount = 0, simulatedBefore = 0;
  const auto r = gen.run(cp, [&](const GenerationProgress& p) {
    if (p.done == p.resumed) resumedCount = p.resumed;
    return true;
  });
  simulatedBefore = r.resumed;
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(resumedCount, 2u);
  EXPECT_EQ(simulatedBefore, 2u);
  EXPECT_EQ(r.simulated, 4u);          // neither lost nor duplicated
  ASSERT_TRUE(gen.generate(resumed));  // everything is in the checkpoint now: no simulation
  EXPECT_FALSE(fs::exists(cp));
  EXPECT_EQ(readFile(serial), readFile(resumed));
  fs::remove_all(fs::path(serial).parent_path());
}

TEST(Generator, DiscardedCountMatchesBruteForceMayTouch) {
  for (int dim : {2, 3}) {
    auto s = small(40);
    s.dim = dim;
    s.robot.reset();
    DataSetGenerator gen(cube(), s);
    const auto& sampler = gen.sampler();
    std::vector<std::uint64_t> kept;
    std::uint64_t discarded = 0;
    for (std::uint64_t id = 0; id < gen.trajectoriesDrawn(); ++id) {
      const auto c = sampler.candidate(id);
      if (gen.simulator().mayTouch(c.start, c.end))
        kept.push_back(id);
      else
        ++discarded;
    }
    EXPECT_EQ(kept, gen.keptIds()) << "dim " << dim;
    EXPECT_EQ(discarded, gen.trajectoriesDiscarded()) << "dim " << dim;
    EXPECT_GT(discarded, 0u) << "dim " << dim;
    EXPECT_EQ(gen.keptIds().back() + 1, gen.trajectoriesDrawn());
    const DataSetInfo info = gen.info();
    EXPECT_EQ(info.trajectoriesDrawn, gen.trajectoriesDrawn());
    EXPECT_EQ(info.trajectoriesDiscarded, discarded);
  }
}

TEST(Generator, DefaultsAndSelfDescription) {
  auto curtain = std::make_shared<DeformableObject>(ObjectLibrary::make("curtain"));
  GeneratorSettings s;
  s.count = 3;
  DataSetGenerator g2(curtain, s);
  const auto [lo, hi] = curtain->mesh.bounds();
  EXPECT_EQ(g2.settings().robot->type(), RobotShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(g2.settings().robot->planarRadius(), 0.15);
  EXPECT_LE(g2.settings().robot->zRange().first, lo.z());
  EXPECT_GE(g2.settings().robot->zRange().second, hi.z());
  EXPECT_DOUBLE_EQ(g2.settings().radius, curtain->boundingCircleRadius() + 0.15 + 0.02);
  const auto info = g2.info();
  EXPECT_EQ(info.object, "curtain");
  EXPECT_EQ(info.youngsModulus, curtain->material.youngsModulus);
  EXPECT_EQ(info.dim, 2);
  for (const char* key : {"robot", "step_length", "reference_step", "speed", "max_time_step",
                          "mass_damping", "stiffness_damping", "solver_tolerance",
                          "settle_tolerance", "rows_per_trajectory", "point_set", "integrator"})
    EXPECT_TRUE(info.simulation.contains(key)) << key;
  EXPECT_EQ(info.simulation["point_set"], "circle 1 deg");
  EXPECT_EQ(info.simulation["integrator"], "backward_euler");
  EXPECT_FALSE(info.simulation.contains("shard"));
  s.dim = 3;
  DataSetGenerator g3(curtain, s);
  EXPECT_EQ(g3.settings().robot->type(), RobotShape::Type::Sphere);
  EXPECT_DOUBLE_EQ(g3.settings().radius, curtain->boundingRadius() + 0.05 + 0.02);
  EXPECT_EQ(g3.info().simulation["point_set"], "spiral 5473");
  EXPECT_THROW(
      {
        auto bad = s;
        bad.shardIndex = 2;
        bad.shardCount = 2;
        DataSetGenerator(curtain, bad);
      },
      CostError);
}

/** Shards of a 5-trajectory data set with fabricated rows (no simulation). */
std::vector<std::pair<std::string, DataSet>> fakeShards(const GeneratorSettings& base, int n) {
  std::vector<std::pair<std::string, DataSet>> out;
  for (int i = 0; i < n; ++i) {
    auto s = base;
    s.shardIndex = i;
    s.shardCount = n;
    DataSetGenerator gen(cube(), s);
    std::vector<TrajectoryRecord> recs;
    for (auto id : gen.shardIds()) {
      TrajectoryRecord r;
      r.id = id;
      r.inputs = Eigen::MatrixXd::Constant(s.rowsPerTrajectory, 5, 0.5);
      r.costs = Eigen::VectorXd::LinSpaced(s.rowsPerTrajectory, 0, 1) * double(id);
      recs.push_back(r);
    }
    out.emplace_back("shard" + std::to_string(i) + ".ds",
                     DataSetGenerator::assemble(gen.info(), recs));
  }
  return out;
}

TEST(Generator, MergeRejectsMismatchedOrIncompleteShards) {
  const auto base = small(5);
  const auto good = fakeShards(base, 2);
  const DataSet merged = DataSetGenerator::merge(good);
  EXPECT_EQ(merged.size(), 5 * 4);
  EXPECT_FALSE(merged.info.simulation.contains("shard"));
  EXPECT_EQ(merged.info.simulation, DataSetGenerator(cube(), base).info().simulation);
  // Orders of the shard files do not matter.
  EXPECT_EQ(DataSetGenerator::merge({good[1], good[0]}).checksum(), merged.checksum());

  EXPECT_NE(mergeError({good[0]}).find("shard 1/2 is missing"), std::string::npos)
      << mergeError({good[0]});
  EXPECT_NE(mergeError({good[0], good[0]}).find("also given"), std::string::npos);

  auto otherSeed = base;
  otherSeed.seed = 8;
  auto mixed = good;
  mixed[1] = fakeShards(otherSeed, 2)[1];
  const std::string seedErr = mergeError(mixed);
  EXPECT_NE(seedErr.find("different settings"), std::string::npos) << seedErr;
  EXPECT_NE(seedErr.find("'seed'"), std::string::npos) << seedErr;

  auto otherStep = base;
  otherStep.contact.stepLength = 0.01;
  mixed = good;
  mixed[1] = fakeShards(otherStep, 2)[1];
  EXPECT_NE(mergeError(mixed).find("simulation.step_length"), std::string::npos)
      << mergeError(mixed);

  const auto three = fakeShards(base, 3);
  EXPECT_NE(mergeError({good[0], three[1]}).find("is shard 1/3"), std::string::npos)
      << mergeError({good[0], three[1]});

  // Drop the last trajectory of shard 0: incomplete.
  auto cut = good;
  DataSet& d = cut[0].second;
  const int keep = d.size() - 4;
  d.inputs.conservativeResize(keep, Eigen::NoChange);
  d.costs.conservativeResize(keep);
  d.trajectoryIds.resize(keep);
  EXPECT_NE(mergeError(cut).find("incomplete shard"), std::string::npos) << mergeError(cut);
  // Drop one row: wrong row count of a trajectory.
  cut = good;
  cut[0].second.inputs.conservativeResize(good[0].second.size() - 1, Eigen::NoChange);
  cut[0].second.costs.conservativeResize(good[0].second.size() - 1);
  cut[0].second.trajectoryIds.pop_back();
  EXPECT_NE(mergeError(cut).find("rows"), std::string::npos) << mergeError(cut);
  // A whole data set is not a shard.
  auto whole = good;
  whole[0].second.info.simulation.erase("shard");
  EXPECT_NE(mergeError(whole).find("not a shard"), std::string::npos);
}

TEST(Generator, CheckpointFromOtherSettingsIsRejected) {
  const std::string cp = tempPath("other.ds.partial");
  {
    GenerationCheckpoint c(cp, DataSetGenerator(cube(), small(3)).fingerprint(), 5, 4);
    c.open();
  }
  auto other = small(3);
  other.seed = 99;
  try {
    DataSetGenerator(cube(), other).run(cp);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("different settings"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(cp), std::string::npos) << e.what();
  }
  {
    std::ofstream junk(cp, std::ios::binary | std::ios::trunc);
    junk << "hello\n";
  }
  EXPECT_THROW(DataSetGenerator(cube(), other).run(cp), std::runtime_error);
  fs::remove_all(fs::path(cp).parent_path());
}

TEST(Generator, CheckpointRoundTripsValuesExactly) {
  const std::string cp = tempPath("exact.partial");
  TrajectoryRecord r;
  r.id = 42;
  r.inputs = Eigen::MatrixXd::Random(3, 5);
  r.costs = Eigen::VectorXd::Random(3).cwiseAbs() * 1e-7;
  {
    GenerationCheckpoint c(cp, "{\"x\":1}", 5, 3);
    EXPECT_TRUE(c.open().empty());
    c.append(r);
  }
  GenerationCheckpoint c(cp, "{\"x\":1}", 5, 3);
  const auto back = c.open();
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, 42u);
  EXPECT_TRUE(back[0].inputs == r.inputs);
  EXPECT_TRUE(back[0].costs == r.costs);
  c.remove();
  EXPECT_FALSE(fs::exists(cp));
  fs::remove_all(fs::path(cp).parent_path());
}

}  // namespace
}  // namespace ompl_deform::cost
