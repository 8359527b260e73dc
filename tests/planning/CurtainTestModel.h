// Shared fixtures of the objective tests: a small curtain 2D data set generated in the test
// (fast contact settings) and a GPD-NN model fitted to it. ctest runs every test in its own
// process, so both are cached in the build tree (OMPL_DEFORM_TEST_CACHE_DIR) under a key of the
// generator's fingerprint and the test binary's modification time (any rebuild makes new ones;
// see cachePath() for a cache shared by two builds);
// the CTest fixture curtain_model makes them once before the tests that read them.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/ObjectLibrary.h"
#include "ompl_deform/gp/CostModel.h"

namespace ompl_deform::planning::test {

/** The curtain (1.0 m wide along x, 2 cm thick along y, 1.2 m high), shared. */
inline cost::DeformableObjectConstPtr curtain() {
  static const cost::DeformableObjectConstPtr obj =
      std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make("curtain"));
  return obj;
}

/** Contact settings of the test data: 2 cm steps (twice the default) to keep tests fast. */
inline cost::ContactSettings fastContact() {
  cost::ContactSettings s;
  s.stepLength = 0.02;
  s.referenceStep = 0.02;
  return s;
}

/** Generator settings of the test data set: 2D, default robot and radius. */
inline cost::GeneratorSettings curtainSettings(std::uint64_t count, std::uint64_t seed) {
  cost::GeneratorSettings s;
  s.dim = 2;
  s.count = count;
  s.seed = seed;
  s.rowsPerTrajectory = 5;
  s.contact = fastContact();
  s.threads = 2;
  return s;
}

/** The generator of the training data (160 trajectories, seed 11). */
inline const cost::DataSetGenerator& curtainGenerator() {
  static const cost::DataSetGenerator gen(curtain(), curtainSettings(160, 11));
  return gen;
}

/** Cache file \p name of this binary's build, or, if the environment names a cache shared by
    builds of the same source (OMPL_DEFORM_TEST_SHARED_CACHE: the test command's ThreadSanitizer
    phase reads what its ASan phase made), of that cache. */
inline std::string cachePath(const std::string& name) {
  namespace fs = std::filesystem;
  const char* shared = std::getenv("OMPL_DEFORM_TEST_SHARED_CACHE");
  std::string key = curtainGenerator().fingerprint();
  if (!shared || !*shared) {
    std::error_code ec;
    key +=
        "|" + std::to_string(fs::last_write_time("/proc/self/exe", ec).time_since_epoch().count());
  }
  const fs::path dir = shared && *shared ? fs::path(shared) : fs::path(OMPL_DEFORM_TEST_CACHE_DIR);
  std::error_code ec;
  fs::create_directories(dir, ec);
  return (dir / (std::to_string(std::hash<std::string>()(key)) + "_" + name)).string();
}

/** The training data set. */
inline const dataset::DataSet& curtainData() {
  static const dataset::DataSet data = [] {
    const std::string path = cachePath("curtain_2d.ds");
    try {
      if (std::filesystem::exists(path)) return dataset::DataSet::read(path);
    } catch (const std::exception&) {  // a stale or broken cache file: make it again
    }
    dataset::DataSet d = curtainGenerator().run().data;
    d.write(path);  // atomic: parallel test processes never read half a file
    return d;
  }();
  return data;
}

/** GPD-NN model fitted to curtainData(). */
inline gp::CostModelPtr curtainModel() {
  static const gp::CostModelPtr model = [] {
    const std::string path = cachePath("curtain_2d.gpm");
    try {
      if (std::filesystem::exists(path)) return gp::CostModel::read(path, "curtain");
    } catch (const std::exception&) {
    }
    gp::CostModelOptions o;
    o.kernel = "nn";
    o.strategy = gp::Strategy::Decomposition;
    o.neighbors = 30;
    o.train.restarts = 2;
    gp::CostModelPtr m = gp::CostModel::fit(curtainData(), o);
    m->write(path);
    return gp::CostModel::read(path, "curtain");  // every process uses the saved model
  }();
  return model;
}

}  // namespace ompl_deform::planning::test
