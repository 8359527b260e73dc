#include "ompl_deform/cost/ShardedGeneration.h"

#include <cstdio>
#include <exception>

namespace ompl_deform::cost {

std::string ShardedGeneration::checkpointPath(const std::string& out, int rank, int size) {
  return out + ".rank" + std::to_string(rank) + "of" + std::to_string(size) + ".partial";
}

ShardRows ShardedGeneration::pack(const dataset::DataSet& shard) {
  ShardRows r;
  r.dim = shard.inputDim();
  const int n = shard.size();
  r.ids.assign(shard.trajectoryIds.begin(), shard.trajectoryIds.end());
  r.costs.assign(shard.costs.data(), shard.costs.data() + n);
  r.inputs.resize(static_cast<size_t>(n) * r.dim);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < r.dim; ++j)
      r.inputs[static_cast<size_t>(i) * r.dim + j] = shard.inputs(i, j);
  return r;
}

dataset::DataSet ShardedGeneration::unpack(const dataset::DataSetInfo& info, const ShardRows& rows,
                                           int rank, int size) {
  dataset::DataSet ds;
  ds.info = info;
  ds.info.simulation["shard"] = std::to_string(rank) + "/" + std::to_string(size);
  const int n = rows.size(), d = ds.inputDim();
  ds.inputs.resize(n, d);
  ds.costs.resize(n);
  for (int i = 0; i < n; ++i) {
    ds.trajectoryIds.push_back(rows.ids[i]);
    ds.costs[i] = rows.costs[i];
    for (int j = 0; j < d; ++j) ds.inputs(i, j) = rows.inputs[static_cast<size_t>(i) * d + j];
  }
  return ds;
}

dataset::DataSet ShardedGeneration::mergeRows(const dataset::DataSetInfo& info,
                                              const std::vector<ShardRows>& rows) {
  const int size = static_cast<int>(rows.size());
  std::vector<std::pair<std::string, dataset::DataSet>> shards;
  for (int r = 0; r < size; ++r)
    shards.emplace_back("rank " + std::to_string(r), unpack(info, rows[r], r, size));
  return DataSetGenerator::merge(shards);
}

ShardedGeneration::Outcome ShardedGeneration::run(
    ShardCommunicator& comm, const std::string& out, const GeneratorFactory& makeGenerator,
    const StartCallback& started, const DataSetGenerator::ProgressCallback& progress) {
  Outcome o;
  const int rank = comm.rank(), size = comm.size();
  o.checkpoint = checkpointPath(out, rank, size);
  dataset::DataSet shard;
  try {
    const std::unique_ptr<DataSetGenerator> gen = makeGenerator(rank, size);
    o.total = gen->shardIds().size();
    o.trajectories = gen->keptIds().size();
    if (started) started(*gen, o.total);
    auto res = gen->run(o.checkpoint, progress);
    o.local = res.complete ? Status::Complete : Status::Interrupted;
    o.done = res.data.size() / gen->settings().rowsPerTrajectory;
    shard = std::move(res.data);
  } catch (const std::exception& e) {
    o.local = Status::Failed;
    o.error = e.what();
  }
  o.run = static_cast<Status>(comm.allMin(static_cast<int>(o.local)));
  if (o.run != Status::Complete) return o;
  const std::vector<ShardRows> all = comm.gatherRows(pack(shard));
  int written = 1;
  if (rank == 0) {
    try {
      o.merged = mergeRows(shard.info, all);
      o.merged.write(out);
    } catch (const std::exception& e) {
      o.writeError = e.what();
      written = 0;
    }
  }
  o.written = comm.broadcast(written) != 0;
  if (o.written) std::remove(o.checkpoint.c_str());
  return o;
}

}  // namespace ompl_deform::cost
