#pragma once
// Small probing setups shared by the estimation tests.
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/ProbeModel.h"
#include "ompl_deform/estimation/ProbingSimulator.h"
#include "ompl_deform/fem/BoxMesher.h"

namespace ompl_deform::estimation::test {

/** Cube of edge 0.2 m standing on z = 0, \p cells cubes per axis. */
inline ProbeModelPtr cube(int cells = 3, int lattice = 3) {
  auto mesh = std::make_shared<fem::TetMesh>(fem::BoxMesher::mesh(Eigen::Vector3d::Constant(0.2),
                                                                  Eigen::Vector3i::Constant(cells),
                                                                  Eigen::Vector3d(0, 0, 0.1)));
  ProbeModel::Options o;
  o.latticeDivisions = lattice;
  return std::make_shared<ProbeModel>(mesh, o);
}

/** True material of the synthetic tests: E = 100 N/dm^2, nu = 0.3. */
constexpr double kE = 1.0e4, kNu = 0.3;

/** The top-centre contact point of cube(). */
inline Eigen::Vector3d topCentre() { return Eigen::Vector3d(0.0, 0.0, 0.2); }

/** Noise-free samples at the given downward forces (N) on the top centre. */
inline std::vector<Sample> samples(const ProbeModelPtr& model, std::vector<double> forces,
                                   const NoiseModel& noise = NoiseModel()) {
  ProbingSimulator sim(model, kE, kNu, noise);
  std::vector<Sample> out;
  for (double f : forces) out.push_back(sim.sampleAtForce(topCentre(), Eigen::Vector3d(0, 0, -f)));
  return out;
}

/** The message of the EstimationError \p f throws ("" if none). */
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const EstimationError& e) {
    return e.what();
  }
  return "";
}

/** A unique temporary path, removed on destruction. */
struct TempPath {
  std::string path;
  explicit TempPath(const std::string& name)
      : path(testing::TempDir() + "est_" + std::to_string(getpid()) + "_" + name) {}
  ~TempPath() { std::remove(path.c_str()); }
  void write(const std::string& text) const { std::ofstream(path) << text; }
};

}  // namespace ompl_deform::estimation::test
