// cost_roughness: how smooth is an object's deformation cost as a function of the trajectory?
// Simulates N kept trajectories of the data-set generator (seed 11) and the same trajectories
// with both end points rotated by DELTA metres along the bounding circle (dim 2, about z) or
// sphere (dim 3, about a fixed axis). A predictor that returned the shifted trajectory's cost
// would score sMSE = mean (c - c')^2 / var(c); half of it estimates the noise floor that any
// regression from neighbors DELTA apart cannot beat. Not a test: an experiment for issue #4.
//
//   cost_roughness OBJECT DIM N DELTA     e.g. cost_roughness curtain 2 60 0.01
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ompl_deform/cost/DataSetGenerator.h"

using namespace ompl_deform;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: cost_roughness OBJECT DIM N DELTA (e.g. curtain 2 60 0.01)\n");
    return 2;
  }
  try {
    const std::string name = argv[1];
    const int dim = std::atoi(argv[2]), n = std::atoi(argv[3]);
    const double delta = std::atof(argv[4]);
    if ((dim != 2 && dim != 3) || n < 2 || !(delta > 0))
      throw std::invalid_argument("DIM must be 2 or 3, N >= 2 and DELTA > 0");
    auto object = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(name));
    cost::GeneratorSettings gs;
    gs.dim = dim;
    gs.count = static_cast<std::uint64_t>(n);
    gs.seed = 11;
    const cost::DataSetGenerator gen(object, gs);
    const auto& st = gen.settings();
    const cost::TrajectorySampler sampler(cost::TrajectoryParametrisation(dim, st.radius, 0.0),
                                          gs.seed);
    const cost::ContactSimulator sim(object, *st.robot, st.contact);
    const Eigen::Vector3d axis =
        dim == 2 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(1, 2, 3).normalized();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(delta / st.radius, axis).toRotationMatrix();
    std::vector<double> c, cs, rel;
    for (const auto id : gen.keptIds()) {
      const auto cand = sampler.candidate(id);
      c.push_back(sim.simulate(cand.start, cand.end).cost);
      cs.push_back(sim.simulate(R * cand.start, R * cand.end).cost);
      if (c.back() + cs.back() > 1e-3)
        rel.push_back(std::abs(c.back() - cs.back()) / (0.5 * (c.back() + cs.back())));
    }
    double mean = 0, var = 0, msd = 0;
    for (double x : c) mean += x / c.size();
    for (size_t i = 0; i < c.size(); ++i) {
      var += (c[i] - mean) * (c[i] - mean) / c.size();
      msd += (c[i] - cs[i]) * (c[i] - cs[i]) / c.size();
    }
    std::sort(rel.begin(), rel.end());
    std::printf(
        "%s dim %d, %d trajectories, end points shifted %.4f m: cost mean %.3f J, var %.3f; "
        "sMSE of the shifted cost as predictor %.3f -> noise floor about %.3f; relative change "
        "median %.3f, 90th percentile %.3f\n",
        name.c_str(), dim, n, delta, mean, var, msd / var, msd / (2 * var),
        rel.empty() ? 0.0 : rel[rel.size() / 2], rel.empty() ? 0.0 : rel[rel.size() * 9 / 10]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cost_roughness: %s\n", e.what());
    return 1;
  }
}
