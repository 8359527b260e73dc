// ShardedGeneration without MPI: ranks run one after another against a communicator that hands
// rank 0 the rows the other ranks sent; the written file equals the unsharded run's bitwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "GeneratorTestUtil.h"
#include "ompl_deform/cost/ShardedGeneration.h"

namespace ompl_deform::cost {
namespace {

namespace fs = std::filesystem;
using test::cube;
using test::readFile;
using test::tempPath;

/** 5 trajectories of the generator tests' setup on one thread. */
GeneratorSettings small() {
  GeneratorSettings s = test::small(5);
  s.threads = 1;
  return s;
}

/** Ranks run in turn: ranks 1.. store their rows in \p sent, rank 0 gathers them. The minimum
    over ranks is \p others combined with this rank's value. */
class SequentialCommunicator : public ShardCommunicator {
 public:
  SequentialCommunicator(int rank, int size, std::vector<ShardRows>& sent, int others = 1)
      : rank_(rank), size_(size), sent_(sent), others_(others) {}
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int allMin(int value) override { return std::min(value, others_); }
  std::vector<ShardRows> gatherRows(const ShardRows& mine) override {
    sent_[rank_] = mine;
    if (rank_ != 0) return {};
    return sent_;
  }
  int broadcast(int value) override { return value; }

 private:
  int rank_, size_;
  std::vector<ShardRows>& sent_;
  int others_;
};

ShardedGeneration::GeneratorFactory factory(const GeneratorSettings& base) {
  return [base](int rank, int size) {
    GeneratorSettings s = base;
    s.shardIndex = rank;
    s.shardCount = size;
    return std::make_unique<DataSetGenerator>(cube(), s);
  };
}

TEST(ShardedGeneration, ShardsUnionEqualsTheUnshardedDataSetBitwise) {
  const std::string serial = tempPath("serial.ds");
  ASSERT_TRUE(DataSetGenerator(cube(), small()).generate(serial));
  for (int size : {2, 3}) {
    const std::string out = tempPath("sharded" + std::to_string(size) + ".ds");
    std::vector<ShardRows> sent(size);
    std::size_t simulated = 0;
    for (int rank = size - 1; rank >= 0; --rank) {  // rank 0 last: it gathers
      SequentialCommunicator comm(rank, size, sent);
      std::size_t started = 0;
      const auto res =
          ShardedGeneration::run(comm, out, factory(small()),
                                 [&](const DataSetGenerator&, std::size_t n) { started = n; });
      EXPECT_EQ(res.local, ShardedGeneration::Status::Complete) << res.error;
      EXPECT_EQ(res.run, ShardedGeneration::Status::Complete);
      EXPECT_TRUE(res.written) << res.writeError;
      EXPECT_EQ(res.done, started);
      EXPECT_EQ(res.trajectories, 5u);
      EXPECT_FALSE(fs::exists(res.checkpoint));  // removed after the write
      simulated += res.done;
      EXPECT_EQ(sent[rank].size(), static_cast<int>(res.done) * 4);
      if (rank == 0) {
        EXPECT_EQ(res.merged.size(), 20);
      }
    }
    EXPECT_EQ(simulated, 5u);
    EXPECT_EQ(readFile(out), readFile(serial)) << size << " ranks";
  }
}

TEST(ShardedGeneration, PackAndUnpackKeepEveryValue) {
  dataset::DataSet d;
  d.info.dim = 2;
  d.inputs.resize(2, 3);
  d.inputs << 0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 1e-300;
  d.costs.resize(2);
  d.costs << 0.5, 0;
  d.trajectoryIds = {4, 9};
  const ShardRows rows = ShardedGeneration::pack(d);
  EXPECT_EQ(rows.dim, 3);
  EXPECT_EQ(rows.inputs, (std::vector<double>{0.1, 0.2, 0.3, 1.0 / 3, 2.0 / 3, 1e-300}));
  const dataset::DataSet back = ShardedGeneration::unpack(d.info, rows, 1, 4);
  EXPECT_EQ(back.info.simulation.at("shard"), "1/4");
  EXPECT_EQ(back.inputs, d.inputs);
  EXPECT_EQ(back.costs, d.costs);
  EXPECT_EQ(back.trajectoryIds, d.trajectoryIds);
  EXPECT_EQ(ShardedGeneration::checkpointPath("a.ds", 1, 4), "a.ds.rank1of4.partial");
}

TEST(ShardedGeneration, OneFailingRankFailsTheRunWithoutWriting) {
  const std::string out = tempPath("failed.ds");
  std::vector<ShardRows> sent(2);
  // Rank 1 cannot build its generator; rank 0 hears of it through allMin.
  SequentialCommunicator bad(1, 2, sent);
  const auto r1 =
      ShardedGeneration::run(bad, out, [](int, int) -> std::unique_ptr<DataSetGenerator> {
        throw std::runtime_error("--object: no such object");
      });
  EXPECT_EQ(r1.local, ShardedGeneration::Status::Failed);
  EXPECT_EQ(r1.run, ShardedGeneration::Status::Failed);
  EXPECT_EQ(r1.error, "--object: no such object");
  SequentialCommunicator good(0, 2, sent, static_cast<int>(r1.local));
  const auto r0 = ShardedGeneration::run(good, out, factory(small()));
  EXPECT_EQ(r0.local, ShardedGeneration::Status::Complete);
  EXPECT_EQ(r0.run, ShardedGeneration::Status::Failed);
  EXPECT_FALSE(r0.written);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(r0.checkpoint));  // kept for the rerun
  EXPECT_EQ(sent[0].size(), 0);            // nothing was gathered
}

TEST(ShardedGeneration, AnInterruptedRankKeepsItsCheckpoint) {
  const std::string out = tempPath("interrupted.ds");
  std::vector<ShardRows> sent(1);
  SequentialCommunicator comm(0, 1, sent);
  const auto r = ShardedGeneration::run(comm, out, factory(small()), {},
                                        [](const GenerationProgress& p) { return p.done < 2; });
  EXPECT_EQ(r.local, ShardedGeneration::Status::Interrupted);
  EXPECT_EQ(r.run, ShardedGeneration::Status::Interrupted);
  EXPECT_EQ(r.done, 2u);
  EXPECT_EQ(r.total, 5u);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(r.checkpoint));
  fs::remove(r.checkpoint);
}

}  // namespace
}  // namespace ompl_deform::cost
