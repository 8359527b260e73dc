// The online-simulation baseline for the arm against the GP edge cost (thesis 6.5.1), and the
// number of body points against the accuracy and time of Eq. 6.3.
//
// Scene: the shipped 7-DOF arm and the 20 cm foam cube (625 tets) placed in its reach at
// (0.45, 0, 0.7), predicted by the shipped 3D GP model (demos/models/foam_cube_3d.gpm) and
// simulated with the arm's link capsules as the moving body (ArmGeometry::contactBody,
// BodyPath resolution 0.05 rad, contact step 1 cm). Edges: 1 rad long in joint space from
// uniformly drawn configurations; "touching" edges are those whose body points (spacing 0.1)
// enter the cube's bounding sphere, the edges the planner costs.
//
// Prints (1) the CPU time of the GP Eq. 6.3 cost of all touching edges (both directions)
// against the online simulation of a sample of them (both directions), extrapolated to all
// touching edges and to the thesis's 6,358 edges; (2) per body-point spacing: body points,
// GP time per edge and the agreement of the predicted edge cost with the simulated cost of
// the arm's body on the sample (Pearson correlation; share of the sample's simulated cost on
// edges the prediction prices at less than a tenth of it, "missed"); before that the sample's
// simulated cost against the body resolution.
// Usage: bench_arm_simulation [EDGES] [SAMPLE]
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "arm/ArmBenchSetup.h"
#include "common/Timing.h"
#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/BodyPath.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

using namespace ompl_deform;
namespace ob = ompl::base;

namespace {

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : NAN;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const int edges = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2000;
  const int sample = argc > 2 ? std::max(1, std::atoi(argv[2])) : 30;
  const std::string root = OMPL_DEFORM_SOURCE_DIR;
  const bench::ArmBenchSetup arm(root);
  const auto& model = arm.model;
  const auto& space = arm.space;

  const Eigen::Isometry3d pose(Eigen::Translation3d(0.45, 0, 0.7));
  const auto gp = planning::GpDeformationCost::read(root + "/demos/models/foam_cube_3d.gpm", "cube",
                                                    pose, "foam_cube");
  const auto cube =
      std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make("foam_cube"));
  const auto sim = planning::SimulatedDeformationCost::forModel(
      gp->model(), cube, cost::RobotShape::sphere(0.05), cost::ContactSettings{}, "cube", pose);

  // Edges of 1 rad in joint space.
  std::mt19937 rng(1);
  std::vector<std::vector<double>> qs;
  while (static_cast<int>(qs.size()) < 2 * edges) {
    std::vector<double> a(7), d(7), b(7);
    double norm = 0;
    for (int v = 0; v < 7; ++v) {
      const auto& j = model->variableJoint(v);
      a[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      d[v] = std::normal_distribution<double>()(rng);
      norm += d[v] * d[v];
    }
    bool inside = true;
    for (int v = 0; v < 7; ++v) {
      b[v] = a[v] + d[v] / std::sqrt(norm);
      inside =
          inside && b[v] >= model->variableJoint(v).lower && b[v] <= model->variableJoint(v).upper;
    }
    if (!inside) continue;
    qs.push_back(a);
    qs.push_back(b);
  }

  arm::BodyPointOptions defaults;
  const auto geometry = std::make_shared<const arm::ArmGeometry>(
      model, space.get(), Eigen::Isometry3d::Identity(), defaults);
  std::vector<ob::ScopedState<>> states;
  for (const auto& q : qs) {
    states.emplace_back(space);
    geometry->setConfiguration(states.back().get(), q.data());
  }
  planning::DeformationCostObjective predicted(arm.si, {gp}, 0.5, geometry);
  std::vector<int> touching;
  for (int e = 0; e < edges; ++e)
    if (predicted.affects(0, states[2 * e].get(), states[2 * e + 1].get())) touching.push_back(e);
  std::printf(
      "%d edges of 1 rad, %zu touching the cube's bounding sphere (body points, spacing "
      "%.2f, %d points)\n",
      edges, touching.size(), defaults.spacing, geometry->numBodyPoints());

  double t0 = bench::cpuSeconds();
  for (int e : touching) {
    planning::DeformationCostObjective::DeformationParts f, r;
    predicted.edgeParts(states[2 * e].get(), states[2 * e + 1].get(), f, r);
  }
  const double gpTime = bench::cpuSeconds() - t0;

  planning::DeformationCostObjective online(arm.si, {sim}, 0.5, geometry);
  std::vector<int> chosen;
  for (std::size_t k = 0; k < touching.size() && static_cast<int>(chosen.size()) < sample; ++k)
    chosen.push_back(
        touching[k * touching.size() / std::min<std::size_t>(sample, touching.size())]);
  std::vector<double> truth;
  t0 = bench::cpuSeconds();
  for (int e : chosen) {
    planning::DeformationCostObjective::DeformationParts f, r;
    online.edgeParts(states[2 * e].get(), states[2 * e + 1].get(), f, r);
    truth.push_back(f.mean);
  }
  const double simPerEdge = (bench::cpuSeconds() - t0) / std::max<std::size_t>(1, chosen.size());
  int contact = 0;
  for (double c : truth) contact += c > 0;
  std::printf("GP Eq. 6.3, all %zu touching edges, both directions: %.3f s (%.1f us per edge)\n",
              touching.size(), gpTime, 1e6 * gpTime / std::max<std::size_t>(1, touching.size()));
  std::printf(
      "online simulation of the links, %zu sampled edges, both directions: %.3f s per "
      "edge (%d of them touch the cube)\n",
      chosen.size(), simPerEdge, contact);
  std::printf(
      "  extrapolated: all %zu touching edges %.0f s; the thesis's 6,358 edges %.0f s "
      "(GP: %.3f s)\n",
      touching.size(), simPerEdge * touching.size(), simPerEdge * 6358,
      gpTime / std::max<std::size_t>(1, touching.size()) * 6358);

  // The body resolution: simulated cost of the sample against the default 0.05 rad.
  std::printf("%-11s %-16s %-12s\n", "resolution", "sample cost (J)", "s per edge");
  for (double res : {0.2, 0.1, 0.05, 0.025}) {
    online.setBodyResolution(res);
    double sum = 0;
    t0 = bench::cpuSeconds();
    for (int e : chosen) sum += online.edgeParts(states[2 * e].get(), states[2 * e + 1].get()).mean;
    std::printf("%-11.3f %-16.4g %-12.3f\n", res, sum,
                (bench::cpuSeconds() - t0) / std::max<std::size_t>(1, chosen.size()));
  }

  std::printf("%-8s %-12s %-13s %-12s %-8s\n", "spacing", "body points", "us per edge",
              "correlation", "missed");
  for (double spacing : {0.0, 0.2, 0.1, 0.05}) {
    arm::BodyPointOptions opt;
    opt.alongShapes = spacing > 0;
    opt.spacing = spacing > 0 ? spacing : 0.1;
    const auto g = std::make_shared<const arm::ArmGeometry>(model, space.get(),
                                                            Eigen::Isometry3d::Identity(), opt);
    planning::DeformationCostObjective obj(arm.si, {gp}, 0.5, g);
    std::vector<double> guess;
    t0 = bench::cpuSeconds();
    for (int e : touching) {
      planning::DeformationCostObjective::DeformationParts f, r;
      obj.edgeParts(states[2 * e].get(), states[2 * e + 1].get(), f, r);
    }
    const double us = 1e6 * (bench::cpuSeconds() - t0) / std::max<std::size_t>(1, touching.size());
    double missed = 0, total = 0;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const int e = chosen[k];
      guess.push_back(
          std::max(0.0, obj.edgeParts(states[2 * e].get(), states[2 * e + 1].get()).mean));
      total += truth[k];
      if (guess.back() < 0.1 * truth[k]) missed += truth[k];
    }
    std::printf("%-8.2f %-12d %-13.1f %-12.3f %.0f %%\n", spacing, g->numBodyPoints(), us,
                correlation(guess, truth), total > 0 ? 100 * missed / total : 0.0);
  }
  return 0;
}
