#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace ompl_deform::cost {
namespace {

/** Candidates examined per wanted trajectory before giving up (plus a fixed allowance). */
constexpr std::uint64_t kMaxCandidatesPerKept = 10000;
constexpr std::uint64_t kMaxCandidatesExtra = 1000000;

std::string shardMarker(int i, int n) { return std::to_string(i) + "/" + std::to_string(n); }

bool parseShard(const std::string& s, int& i, int& n) {
  const size_t slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    size_t a = 0, b = 0;
    i = std::stoi(s.substr(0, slash), &a);
    n = std::stoi(s.substr(slash + 1), &b);
    return a == slash && b == s.size() - slash - 1 && n >= 1 && i >= 0 && i < n;
  } catch (const std::exception&) {
    return false;
  }
}

/** Name of the first field (a.b for nested objects) whose value differs in \p a and \p b. */
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (a.contains(it.key()) && a[it.key()] == it.value()) continue;
    if (it.value().is_object() && a.contains(it.key()) && a[it.key()].is_object())
      return it.key() + "." + firstDifference(a[it.key()], it.value());
    return it.key();
  }
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key())) return it.key();
  return "?";
}

/** Value of the field \p key (a.b) of \p j as JSON text, "(missing)" if absent. */
std::string lookup(const nlohmann::json& j, const std::string& key) {
  const size_t dot = key.find('.');
  const std::string head = key.substr(0, dot);
  if (!j.is_object() || !j.contains(head)) return "(missing)";
  return dot == std::string::npos ? j[head].dump() : lookup(j[head], key.substr(dot + 1));
}

}  // namespace

void GeneratorSettings::validate() const {
  auto bad = [](const std::string& what) { throw CostError("generator settings: " + what); };
  if (dim != 2 && dim != 3) bad("dim must be 2 or 3, is " + std::to_string(dim));
  if (count < 1) bad("count must be >= 1");
  if (rowsPerTrajectory < 1) bad("rows must be >= 1, is " + std::to_string(rowsPerTrajectory));
  if (!std::isfinite(radius)) bad("radius must be finite");
  if (threads < 0) bad("threads must be >= 0, is " + std::to_string(threads));
  if (shardCount < 1 || shardIndex < 0 || shardIndex >= shardCount)
    bad("shard must be i/n with 0 <= i < n, is " + shardMarker(shardIndex, shardCount));
  contact.validate();
}

DataSetGenerator::DataSetGenerator(DeformableObjectConstPtr object,
                                   const GeneratorSettings& settings)
    : object_(std::move(object)), settings_(settings) {
  if (!object_) throw CostError("DataSetGenerator: object is null");
  settings_.validate();
  if (!settings_.robot) settings_.robot = defaultRobot(*object_, settings_.dim);
  if (!(settings_.radius > 0))
    settings_.radius = defaultRadius(*object_, *settings_.robot, settings_.dim);
  if (settings_.threads == 0) settings_.threads = std::max(1u, std::thread::hardware_concurrency());
  simulator_ = std::make_shared<ContactSimulator>(object_, *settings_.robot, settings_.contact);
  sampler_ = std::make_unique<TrajectorySampler>(
      TrajectoryParametrisation(settings_.dim, settings_.radius, 0.0), settings_.seed);
  // The kept id list: identical in every thread, shard and rank.
  const std::uint64_t cap = kMaxCandidatesPerKept * settings_.count + kMaxCandidatesExtra;
  keptIds_.reserve(settings_.count);
  std::uint64_t id = 0;
  for (; keptIds_.size() < settings_.count; ++id) {
    if (id >= cap)
      throw CostError("DataSetGenerator: only " + std::to_string(keptIds_.size()) + " of " +
                      std::to_string(id) + " candidate trajectories can touch object '" +
                      object_->name + "' (radius " + std::to_string(settings_.radius) +
                      " m); check the radius and robot");
    const auto c = sampler_->candidate(id);
    if (simulator_->mayTouch(c.start, c.end)) keptIds_.push_back(id);
  }
  drawn_ = id;
}

RobotShape DataSetGenerator::defaultRobot(const DeformableObject& object, int dim) {
  if (dim == 3) return RobotShape::sphere(0.05);
  const double r = 0.15;
  const auto [lo, hi] = object.mesh.bounds();
  return RobotShape::cylinder(r, lo.z() - r, hi.z() + r);
}

double DataSetGenerator::defaultRadius(const DeformableObject& object, const RobotShape& robot,
                                       int dim) {
  if (dim == 2) return object.boundingCircleRadius() + robot.planarRadius() + 0.02;
  return object.boundingRadius() + robot.boundingRadius() + 0.02;
}

std::vector<std::uint64_t> DataSetGenerator::shardIds() const {
  std::vector<std::uint64_t> ids;
  for (size_t k = settings_.shardIndex; k < keptIds_.size();
       k += static_cast<size_t>(settings_.shardCount))
    ids.push_back(keptIds_[k]);
  return ids;
}

dataset::DataSetInfo DataSetGenerator::info() const {
  dataset::DataSetInfo info;
  info.object = object_->name;
  info.youngsModulus = object_->material.youngsModulus;
  info.poissonRatio = object_->material.poissonRatio;
  info.density = object_->material.density;
  info.radius = settings_.radius;
  info.dim = settings_.dim;
  info.seed = settings_.seed;
  info.trajectoriesDrawn = trajectoriesDrawn();
  info.trajectoriesDiscarded = trajectoriesDiscarded();
  const ContactSettings& c = settings_.contact;
  nlohmann::json s;
  s["robot"] = settings_.robot->toString();
  s["step_length"] = c.stepLength;
  s["reference_step"] = c.referenceStep;
  s["speed"] = c.speed;
  s["max_time_step"] = c.maxTimeStep;
  s["mass_damping"] = c.massDamping;
  s["stiffness_damping"] = c.stiffnessDamping;
  s["solver_tolerance"] = c.solverTolerance;
  s["settle_tolerance"] = c.settleTolerance;
  s["contact"] = contactResponseName(c.response);
  s["rows_per_trajectory"] = settings_.rowsPerTrajectory;
  s["point_set"] = settings_.dim == 2 ? "circle 1 deg" : "spiral 5473";
  s["integrator"] = "backward_euler";
  if (settings_.shardCount > 1)
    s["shard"] = shardMarker(settings_.shardIndex, settings_.shardCount);
  info.simulation = s;
  return info;
}

std::string DataSetGenerator::fingerprint() const {
  nlohmann::json j = info().toJson();
  j["count"] = settings_.count;
  j["tets"] = object_->mesh.numTets();
  j["nodes"] = object_->mesh.numNodes();
  return j.dump();
}

TrajectoryRecord DataSetGenerator::simulateTrajectory(std::uint64_t id) const {
  const auto c = sampler_->candidate(id);
  const TrajectoryResult res = simulator_->simulate(c.start, c.end);
  const auto fractions = sampler_->lengthFractions(id, settings_.rowsPerTrajectory);
  const double chord = (c.end - c.start).norm();
  const auto& param = sampler_->parametrisation();
  TrajectoryRecord r;
  r.id = id;
  r.inputs.resize(settings_.rowsPerTrajectory, param.inputDim());
  r.costs.resize(settings_.rowsPerTrajectory);
  for (int k = 0; k < settings_.rowsPerTrajectory; ++k) {
    const double l = fractions[k] * chord;
    r.inputs.row(k) = param.toInput(c.start, c.end, l).transpose();
    r.costs[k] = res.costAt(l);
  }
  return r;
}

DataSetGenerator::Result DataSetGenerator::run(const std::string& checkpoint,
                                               const ProgressCallback& progress) const {
  const std::vector<std::uint64_t> ids = shardIds();
  std::unordered_map<std::uint64_t, size_t> position;
  for (size_t k = 0; k < ids.size(); ++k) position[ids[k]] = k;
  std::vector<TrajectoryRecord> records(ids.size());
  std::vector<char> have(ids.size(), 0);
  std::unique_ptr<GenerationCheckpoint> cp;
  Result result;
  if (!checkpoint.empty()) {
    cp = std::make_unique<GenerationCheckpoint>(checkpoint, fingerprint(),
                                                sampler_->parametrisation().inputDim(),
                                                settings_.rowsPerTrajectory);
    for (auto& r : cp->open()) {
      const auto it = position.find(r.id);
      if (it == position.end())
        throw CostError(checkpoint + ": trajectory " + std::to_string(r.id) +
                        " does not belong to this run; delete the checkpoint");
      have[it->second] = 1;
      records[it->second] = std::move(r);
      ++result.resumed;
    }
  }
  std::vector<size_t> todo;
  for (size_t k = 0; k < ids.size(); ++k)
    if (!have[k]) todo.push_back(k);

  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  GenerationProgress prog;
  prog.total = ids.size();
  prog.resumed = result.resumed;
  prog.done = result.resumed;
  if (progress && !progress(prog)) stop = true;
  auto worker = [&] {
    while (!stop) {
      const size_t t = next++;
      if (t >= todo.size()) break;
      try {
        TrajectoryRecord r = simulateTrajectory(ids[todo[t]]);
        if (cp) cp->append(r);
        std::lock_guard<std::mutex> lock(mutex);
        records[todo[t]] = std::move(r);
        have[todo[t]] = 1;
        ++result.simulated;
        ++prog.done;
        if (progress && !progress(prog)) stop = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  const int nThreads = static_cast<int>(
      std::min<size_t>(std::max(1, settings_.threads), std::max<size_t>(1, todo.size())));
  if (nThreads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int i = 0; i < nThreads; ++i) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  if (cp) cp->close();
  if (error) std::rethrow_exception(error);
  std::vector<TrajectoryRecord> done;
  for (size_t k = 0; k < ids.size(); ++k)
    if (have[k]) done.push_back(std::move(records[k]));
  result.complete = done.size() == ids.size();
  result.data = assemble(info(), std::move(done));
  return result;
}

bool DataSetGenerator::generate(const std::string& out, const ProgressCallback& progress) const {
  const std::string cp = checkpointPath(out);
  Result r = run(cp, progress);
  if (!r.complete) return false;
  r.data.write(out);
  std::remove(cp.c_str());
  return true;
}

dataset::DataSet DataSetGenerator::assemble(const dataset::DataSetInfo& info,
                                            std::vector<TrajectoryRecord> records) {
  std::stable_sort(
      records.begin(), records.end(),
      [](const TrajectoryRecord& a, const TrajectoryRecord& b) { return a.id < b.id; });
  dataset::DataSet ds;
  ds.info = info;
  const int d = info.dim == 2 ? 3 : 5;
  Eigen::Index n = 0;
  for (const auto& r : records) {
    if (r.inputs.cols() != d || r.inputs.rows() != r.costs.size())
      throw CostError("DataSetGenerator::assemble: record " + std::to_string(r.id) +
                      " has the wrong shape");
    n += r.costs.size();
  }
  ds.inputs.resize(n, d);
  ds.costs.resize(n);
  ds.trajectoryIds.reserve(n);
  Eigen::Index row = 0;
  for (const auto& r : records) {
    ds.inputs.middleRows(row, r.inputs.rows()) = r.inputs;
    ds.costs.segment(row, r.costs.size()) = r.costs;
    for (Eigen::Index k = 0; k < r.costs.size(); ++k)
      ds.trajectoryIds.push_back(static_cast<std::int64_t>(r.id));
    row += r.costs.size();
  }
  return ds;
}

dataset::DataSet DataSetGenerator::merge(
    const std::vector<std::pair<std::string, dataset::DataSet>>& shards) {
  if (shards.empty()) throw CostError("merge: no shard files given");
  auto fail = [](const std::string& file, const std::string& what) {
    throw CostError("merge: " + file + ": " + what);
  };
  int count = 0;
  std::vector<const std::pair<std::string, dataset::DataSet>*> byIndex;
  nlohmann::json reference;
  const std::string& first = shards.front().first;
  for (const auto& entry : shards) {
    const auto& [file, ds] = entry;
    const auto& sim = ds.info.simulation;
    if (!sim.is_object() || !sim.contains("shard") || !sim["shard"].is_string())
      fail(file, "not a shard (no simulation.shard \"i/n\"; written without --shard)");
    int i = 0, n = 0;
    if (!parseShard(sim["shard"].get<std::string>(), i, n))
      fail(file, "simulation.shard '" + sim["shard"].get<std::string>() + "' is not i/n");
    if (count == 0) {
      count = n;
      byIndex.assign(n, nullptr);
    } else if (n != count) {
      fail(file, "is shard " + shardMarker(i, n) + " but " + first + " is one of " +
                     std::to_string(count) + " shards");
    }
    if (byIndex[i])
      fail(file, "shard " + shardMarker(i, n) + " is also given as " + byIndex[i]->first);
    byIndex[i] = &entry;
    nlohmann::json j = ds.info.toJson();
    j["simulation"].erase("shard");
    if (reference.is_null()) {
      reference = j;
    } else if (j != reference) {
      const std::string key = firstDifference(j, reference);
      fail(file, "comes from different settings than " + first + ": '" + key + "' is " +
                     lookup(j, key) + ", there " + lookup(reference, key));
    }
  }
  for (int i = 0; i < count; ++i)
    if (!byIndex[i])
      throw CostError("merge: shard " + shardMarker(i, count) + " is missing (got " +
                      std::to_string(shards.size()) + " of " + std::to_string(count) +
                      " shard files)");
  dataset::DataSetInfo info = shards.front().second.info;
  info.simulation.erase("shard");
  const std::uint64_t total = info.trajectoriesDrawn - info.trajectoriesDiscarded;
  const int rows = info.simulation.value("rows_per_trajectory", 0);
  if (rows < 1) fail(first, "simulation.rows_per_trajectory is missing");
  // Split every shard into trajectories and check each has its rows.
  std::vector<TrajectoryRecord> records;
  std::map<std::uint64_t, int> owner;
  const int d = info.dim == 2 ? 3 : 5;
  for (int i = 0; i < count; ++i) {
    const auto& [file, ds] = *byIndex[i];
    const std::uint64_t expected = total > static_cast<std::uint64_t>(i)
                                       ? (total - i + count - 1) / static_cast<std::uint64_t>(count)
                                       : 0;
    std::uint64_t found = 0;
    for (int r = 0; r < ds.size();) {
      const std::int64_t id = ds.trajectoryIds[r];
      int e = r;
      while (e < ds.size() && ds.trajectoryIds[e] == id) ++e;
      if (e - r != rows)
        fail(file, "trajectory " + std::to_string(id) + " has " + std::to_string(e - r) +
                       " rows, rows_per_trajectory is " + std::to_string(rows));
      if (!owner.emplace(static_cast<std::uint64_t>(id), i).second)
        fail(file, "trajectory " + std::to_string(id) + " is also in " +
                       byIndex[owner[static_cast<std::uint64_t>(id)]]->first);
      TrajectoryRecord rec;
      rec.id = static_cast<std::uint64_t>(id);
      rec.inputs = ds.inputs.middleRows(r, rows);
      rec.costs = ds.costs.segment(r, rows);
      if (rec.inputs.cols() != d) fail(file, "wrong input dimension");
      records.push_back(std::move(rec));
      ++found;
      r = e;
    }
    if (found != expected)
      fail(file, "incomplete shard: holds " + std::to_string(found) + " trajectories, shard " +
                     shardMarker(i, count) + " of a " + std::to_string(total) +
                     "-trajectory data set needs " + std::to_string(expected));
  }
  // Position k in id order must belong to shard k % n (the kept list is split round-robin).
  size_t k = 0;
  for (const auto& [id, shard] : owner) {
    if (static_cast<int>(k % count) != shard)
      fail(byIndex[shard]->first,
           "trajectory " + std::to_string(id) +
               " is not one this shard generates; shards of different runs?");
    ++k;
  }
  return assemble(info, std::move(records));
}

}  // namespace ompl_deform::cost
