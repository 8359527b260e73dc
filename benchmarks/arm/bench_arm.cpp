// Arm kinematics and edge costing on the shipped 7-DOF arm: CPU time of forward kinematics
// (all link poses), of the body points of one state, and of Eq. 6.3 for random edges against
// the number of body points and polyline pieces. The cost function is the shipped 3D GP model
// (foam cube, demos/models/foam_cube_3d.gpm) placed in the arm's reach: the repository ships
// no foam-mat model, so these are timings of the cost evaluation, not of the Figure 6.6 scene.
// Usage: bench_arm [EDGES]
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "arm/ArmBenchSetup.h"
#include "common/Timing.h"
#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/GpDeformationCost.h"

using namespace ompl_deform;
namespace ob = ompl::base;

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const int edges = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2000;
  const std::string root = OMPL_DEFORM_SOURCE_DIR;
  const bench::ArmBenchSetup arm(root);
  const auto& model = arm.model;
  const auto& space = arm.space;
  const auto& si = arm.si;

  std::mt19937 rng(1);
  std::vector<std::vector<double>> qs(2 * edges, std::vector<double>(7));
  for (auto& q : qs)
    for (int v = 0; v < 7; ++v)
      q[v] = std::uniform_real_distribution<double>(model->variableJoint(v).lower,
                                                    model->variableJoint(v).upper)(rng);

  std::vector<Eigen::Isometry3d> links(model->numLinks());
  const int fkCalls = 200000;
  double t0 = bench::cpuSeconds();
  double sink = 0;
  for (int i = 0; i < fkCalls; ++i) {
    model->linkPoses(qs[i % qs.size()].data(), links.data());
    sink += links.back().translation().x();
  }
  std::printf("forward kinematics (10 link poses): %.3f us per call\n",
              1e6 * (bench::cpuSeconds() - t0) / fkCalls);

  const auto cube = planning::GpDeformationCost::read(
      root + "/demos/models/foam_cube_3d.gpm", "cube",
      Eigen::Isometry3d(Eigen::Translation3d(0.45, 0, 0.7)), "foam_cube");
  std::printf("%-8s %-7s %-12s %-14s %-10s\n", "spacing", "pieces", "body points", "us per edge",
              "costed");
  for (double spacing : {0.0, 0.2, 0.1, 0.05}) {
    arm::BodyPointOptions opt;
    opt.alongShapes = spacing > 0;
    opt.spacing = spacing > 0 ? spacing : 0.1;
    const auto geometry = std::make_shared<const arm::ArmGeometry>(
        model, space.get(), Eigen::Isometry3d::Identity(), opt);
    planning::DeformationCostObjective obj(si, {cube}, 0.5, geometry);
    std::vector<ob::ScopedState<>> states;
    for (const auto& q : qs) {
      states.emplace_back(space);
      geometry->setConfiguration(states.back().get(), q.data());
    }
    for (int pieces : {1, 4}) {
      obj.setEdgePieces(pieces);
      int costed = 0;
      t0 = bench::cpuSeconds();
      for (int e = 0; e < edges; ++e) {
        planning::DeformationCostObjective::DeformationParts f, r;
        obj.edgeParts(states[2 * e].get(), states[2 * e + 1].get(), f, r);
        costed += f.mean > 0 || r.mean > 0;
      }
      std::printf("%-8.2f %-7d %-12d %-14.1f %d/%d\n", spacing, pieces, geometry->numBodyPoints(),
                  1e6 * (bench::cpuSeconds() - t0) / edges, costed, edges);
    }
  }
  return sink == 12345.678 ? 1 : 0;
}
