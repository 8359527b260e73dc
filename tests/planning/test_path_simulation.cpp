// PathEvaluator: a plan's cost as predicted (segment costs summed) and as measured by
// simulating each object along the whole path in its frame, with a per-object breakdown.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <cstdio>

#include "CurtainTestModel.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/PathEvaluator.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_deform::planning {
namespace {

using test::curtainModel;
using Vec = Eigen::Vector3d;

Eigen::Isometry3d at(double x, double y, double yaw = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec(x, y, 0);
  T.linear() = Eigen::AngleAxisd(yaw, Vec::UnitZ()).toRotationMatrix();
  return T;
}

SimulatedDeformationCostPtr simAt(const Eigen::Isometry3d& pose, std::size_t cache = 256) {
  const auto& gen = test::curtainGenerator();
  return SimulatedDeformationCost::forModel(*curtainModel(), test::curtain(), *gen.settings().robot,
                                            gen.settings().contact, "curtain", pose, cache);
}

std::vector<Vec> transformed(const Eigen::Isometry3d& T, const std::vector<Vec>& pts) {
  std::vector<Vec> out;
  for (const auto& p : pts) out.push_back(T * p);
  return out;
}

TEST(PathEvaluator, StraightPathSimulationMatchesTheSummedChordCost) {
  // A straight crossing of the circle cut into 5 segments: the per-segment simulated costs
  // (Eq. 6.2 on one cached chord) telescope to the chord's cost, and simulating the
  // polyline continuously is the same motion.
  const Eigen::Isometry3d T = at(0.5, -0.2, 0.4);
  auto sim = simAt(T);
  cost::TrajectoryParametrisation::Segment seg;
  ASSERT_TRUE(sim->parametrisation().intersect(Vec(0.05, -0.9, 0), Vec(-0.05, 0.9, 0), seg));
  std::vector<Vec> local;
  for (int i = 0; i <= 5; ++i) local.push_back(seg.start + (seg.end - seg.start) * (i / 5.0));
  const auto world = transformed(T, local);
  const PathEvaluator eval(
      std::make_shared<StateGeometry>(std::make_shared<ob::RealVectorStateSpace>(2).get()), {sim},
      {sim});
  const PathCost c = eval.evaluatePoints(world, 1.8);
  ASSERT_TRUE(c.simulated);
  ASSERT_EQ(c.objects.size(), 1u);
  const auto& o = c.objects[0];
  ASSERT_GT(o.simulatedCost, 0);
  EXPECT_EQ(sim->simulations(), 1u);  // all pieces share the chord
  EXPECT_NEAR(o.predicted.mean, sim->segmentCost(world.front(), world.back()).mean,
              1e-9 * o.predicted.mean);
  EXPECT_NEAR(o.simulatedCost, o.predicted.mean, 0.01 * o.predicted.mean);
  EXPECT_EQ(c.simulatedCost, o.simulatedCost);
  EXPECT_NEAR(c.workspaceLength, (world.back() - world.front()).norm(), 1e-9);
  EXPECT_EQ(c.travelLength, 1.8);
  EXPECT_NEAR(o.simulatedWholePath, o.simulatedCost, 1e-9 * o.simulatedCost);
  // Extended 0.23 m beyond the circle on both sides: the curtain is still pushed and swings
  // after the robot has left the circle. The simulated cost counts, as the chord does, only
  // the steps inside the circle; the whole-path figure counts the rest too.
  const std::vector<Vec> longer = {Vec(0.05, -0.9, 0), Vec(-0.05, 0.9, 0)};
  const PathCost d = eval.evaluatePoints(transformed(T, longer), 1.8);
  std::printf(
      "straight crossing: chord (Eq. 6.2 sum) %.6g J, circle-clipped path %.6g J, "
      "path 0.23 m beyond the circle %.6g J inside it, %.6g J in all\n",
      o.predicted.mean, o.simulatedCost, d.simulatedCost, d.simulatedWholePath);
  EXPECT_NEAR(d.predicted.mean, o.predicted.mean, 1e-9 * o.predicted.mean);
  // The same motion on another grid of steps: within the 3 % by which the step length itself
  // changes a cost (ContactSettings::stepLength).
  EXPECT_NEAR(d.simulatedCost, o.predicted.mean, 0.03 * o.predicted.mean);
  EXPECT_GT(d.simulatedWholePath, 1.2 * d.simulatedCost);
  EXPECT_EQ(d.objects[0].simulatedWholePath, d.simulatedWholePath);
  // The whole-path figure is the object-frame simulation of the local polyline.
  EXPECT_NEAR(d.simulatedWholePath, sim->simulator().simulatePath(longer).cost,
              1e-6 * d.simulatedWholePath);
  double whole = 0;
  EXPECT_EQ(eval.simulateObject(0, transformed(T, longer), &whole), d.simulatedCost);
  EXPECT_EQ(whole, d.simulatedWholePath);
}

TEST(PathEvaluator, BreaksCostsDownPerObjectAndCarriesTheStateAcrossCorners) {
  ob::StateSpacePtr space = std::make_shared<ob::SE2StateSpace>();
  space->as<ob::SE2StateSpace>()->setBounds([] {
    ob::RealVectorBounds b(2);
    b.setLow(-3);
    b.setHigh(3);
    return b;
  }());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  auto geometry = std::make_shared<StateGeometry>(space.get());
  const Eigen::Isometry3d near = at(0, 0), far = at(2.5, 2.5);
  auto gpNear = GpDeformationCost::create(curtainModel(), "near", near);
  auto gpFar = GpDeformationCost::create(curtainModel(), "far", far);
  auto simNear = simAt(near);
  // Into the curtain, sideways while it is deformed, out: a corner inside the object.
  og::PathGeometric path(si);
  for (const Vec& p : {Vec(0, -0.8, 0), Vec(0, 0.1, 0), Vec(0.8, 0.1, 0), Vec(0.8, 0.9, 0)}) {
    ob::ScopedState<ob::SE2StateSpace> s(space);
    geometry->setPosition(s.get(), p, 0.3);
    path.append(s.get());
  }
  const PathEvaluator eval(geometry, {gpNear, gpFar}, {simNear, nullptr});
  const PathCost c = eval.evaluate(path);
  ASSERT_EQ(c.objects.size(), 2u);
  EXPECT_EQ(c.objects[0].name, "near");
  EXPECT_FALSE(c.simulated);  // "far" has no simulator
  EXPECT_TRUE(c.objects[0].simulated);
  EXPECT_FALSE(c.objects[1].simulated);
  EXPECT_EQ(c.objects[1].predicted.mean, 0.0);
  EXPECT_EQ(c.objects[1].segmentsAffected, 0);
  EXPECT_NEAR(c.travelLength, path.length(), 1e-12);
  // Predicted: the sum of the GP segment costs.
  double sum = 0, var = 0;
  for (size_t i = 1; i < path.getStateCount(); ++i) {
    const auto p = gpNear->segmentCost(geometry->position(path.getState(i - 1)),
                                       geometry->position(path.getState(i)));
    sum += p.mean;
    var += p.variance;
  }
  EXPECT_NEAR(c.predicted.mean, sum, 1e-9 * (1 + sum));
  EXPECT_NEAR(c.predicted.variance, var, 1e-9 * (1 + var));
  // Simulated: one continuous run, unlike restarting the object at every state.
  const auto& simulator = simNear->simulator();
  const std::vector<Vec> pts = {Vec(0, -0.8, 0), Vec(0, 0.1, 0), Vec(0.8, 0.1, 0),
                                Vec(0.8, 0.9, 0)};
  double restarted = 0;
  for (size_t i = 1; i < pts.size(); ++i) restarted += simulator.simulate(pts[i - 1], pts[i]).cost;
  std::printf(
      "corner path: predicted %.6g J (sd %.3g), simulated %.6g J inside the circle, %.6g J in "
      "all, restarted %.6g J\n",
      c.predicted.mean, std::sqrt(c.predicted.variance), c.simulatedCost, c.simulatedWholePath,
      restarted);
  const double whole = c.objects[0].simulatedWholePath;
  EXPECT_NEAR(whole, simulator.simulatePath(pts).cost, 1e-6 * whole);
  EXPECT_GT(std::abs(whole - restarted), 0.05 * whole);
  // The steps inside the circle count, those outside do not, the ones crossing it in part.
  const auto at = simulator.stepPoints(pts);
  const auto r = simulator.simulatePath(pts);
  ASSERT_EQ(at.size(), r.cumulativeCost.size());
  double inside = 0, crossing = 0;
  for (size_t k = 0; k < at.size(); ++k) {
    const double e = r.cumulativeCost[k] - (k > 0 ? r.cumulativeCost[k - 1] : 0.0);
    const bool in0 = (k > 0 ? at[k - 1] : pts.front()).norm() <= simNear->radius();
    const bool in1 = at[k].norm() <= simNear->radius();
    if (in0 && in1) inside += e;
    if (in0 != in1) crossing += e;
  }
  ASSERT_GT(crossing, 0);
  EXPECT_GE(c.objects[0].simulatedCost, inside - 1e-9 * whole);
  EXPECT_LE(c.objects[0].simulatedCost, inside + crossing + 1e-9 * whole);
  EXPECT_LT(c.objects[0].simulatedCost, whole);
  EXPECT_THROW(eval.simulateObject(1, pts), PlanningError);
}

TEST(PathEvaluator, RejectsMismatchedSimulatorLists) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  auto geometry = std::make_shared<StateGeometry>(space.get());
  auto gp = GpDeformationCost::create(curtainModel(), "a");
  EXPECT_THROW(PathEvaluator(geometry, {gp, gp}, {nullptr}), PlanningError);
  EXPECT_THROW(PathEvaluator(nullptr, {gp}), PlanningError);
  EXPECT_THROW(PathEvaluator(geometry, {nullptr}), PlanningError);
  const PathEvaluator eval(geometry, {gp});
  const PathCost c = eval.evaluatePoints({Vec(0, -1, 0)}, 0);
  EXPECT_EQ(c.predicted.mean, 0.0);
  EXPECT_FALSE(c.simulated);
}

}  // namespace
}  // namespace ompl_deform::planning
