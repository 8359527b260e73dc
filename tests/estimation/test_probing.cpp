#include <gtest/gtest.h>

#include "EstimationTestUtil.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

// Displacement-controlled probing in 1 cm steps: the linear model's force grows linearly with
// depth; the run stops before 30 N or 10 cm; applying the recorded force as a point load
// moves the contact node down by the probe depth (an independent check of the reaction).
TEST(ProbingSimulator, StepsUntilForceOrDepthLimit) {
  const auto model = cube(3, 3);
  ProbingSimulator sim(model, kE, kNu, NoiseModel());
  const auto series = sim.probe(topCentre(), ProbingSimulator::ProbeOptions());
  ASSERT_GE(series.size(), 1u);
  const double f1 = series[0].force.norm();
  EXPECT_LT(std::abs(series[0].force.x()) + std::abs(series[0].force.y()), 1e-9 * f1);
  EXPECT_LT(series[0].force.z(), 0);
  const size_t expected = std::min<size_t>(10, static_cast<size_t>(30.0 / f1));
  EXPECT_EQ(series.size(), expected);
  const int node = model->contactNode(topCentre(), "test");
  for (size_t k = 0; k < series.size(); ++k) {
    EXPECT_NEAR(series[k].force.norm(), (k + 1) * f1, 1e-9 * (k + 1) * f1);
    const Eigen::VectorXd Q = model->displacement(kE, kNu, node, series[k].force);
    EXPECT_NEAR(Q[3 * node + 2], -0.01 * (k + 1), 1e-9);
  }
  // A softer object reaches the depth limit first: exactly 10 samples.
  ProbingSimulator soft(model, kE / 100, kNu, NoiseModel());
  EXPECT_EQ(soft.probe(topCentre(), ProbingSimulator::ProbeOptions()).size(), 10u);
}

TEST(ProbingSimulator, NoiseIsSeededSwitchableAndOfTheRightSize) {
  const auto model = cube(3, 3);
  const auto clean = samples(model, {10})[0];
  NoiseModel depth;
  depth.depth = true;
  depth.seed = 9;
  const auto a = samples(model, {10, 10, 10, 10, 10, 10, 10, 10}, depth);
  const auto b = samples(model, {10}, depth);
  EXPECT_TRUE(a[0].points == b[0].points);  // same seed, same draws
  double sum = 0;
  int n = 0;
  for (const auto& s : a) {
    EXPECT_EQ(s.force, clean.force);
    EXPECT_EQ(s.contact, clean.contact);
    for (size_t i = 0; i < s.points.size(); ++i, ++n)
      sum += (s.points[i] - clean.points[i]).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum / (3 * n)), 0.0025, 0.0002);

  NoiseModel force;
  force.force = true;
  const auto f = samples(model, std::vector<double>(300, 20.0), force);
  const auto clean20 = samples(model, {20})[0];
  double mean = 0, var = 0;
  for (const auto& s : f) {
    EXPECT_NEAR(s.force.normalized().z(), -1, 1e-12);
    EXPECT_TRUE(s.points == clean20.points);
    mean += s.force.norm() / f.size();
  }
  for (const auto& s : f) var += std::pow(s.force.norm() - mean, 2) / (f.size() - 1);
  EXPECT_NEAR(mean, 20, 0.4);
  EXPECT_NEAR(std::sqrt(var), 0.05 * 20 + 1, 0.25);

  NoiseModel contact;
  contact.contact = true;
  const auto c = samples(model, std::vector<double>(300, 10.0), contact);
  double sq = 0;
  for (const auto& s : c) {
    EXPECT_DOUBLE_EQ(s.contact.z(), clean.contact.z());  // perpendicular to the force
    sq += (s.contact - clean.contact).squaredNorm() / (2 * c.size());
  }
  EXPECT_NEAR(std::sqrt(sq), 0.02, 0.0025);
}
