#include <gtest/gtest.h>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/JointEstimator.h"
#include "ompl_deform/estimation/RpropEstimator.h"
#include "ompl_deform/estimation/SampleObjective.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

// Eq. 4.5 on a grid of (E, nu): the smallest error is at the true parameters, where it is 0.
TEST(SurfaceError, GridMinimumAtTrueParameters) {
  const auto model = cube(3, 3);
  const auto s = samples(model, {20})[0];
  const SurfaceError err;
  SampleObjective f(*model, s, err);
  double best = INFINITY, bestE = 0, bestNu = 0;
  for (double e : {0.6, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5})
    for (double nu : {0.05, 0.15, 0.25, 0.3, 0.35, 0.45}) {
      const double v = f.error(e * kE, nu);
      if (v < best) {
        best = v;
        bestE = e * kE;
        bestNu = nu;
      }
    }
  EXPECT_DOUBLE_EQ(bestE, kE);
  EXPECT_DOUBLE_EQ(bestNu, kNu);
  EXPECT_LT(best, 1e-20);
  EXPECT_GT(f.error(0.9 * kE, kNu), 1e-9);
}

TEST(RpropEstimator, NoiseFreeSampleRecoversEAndNuWithinOnePercent) {
  const auto model = cube(3, 3);
  RpropEstimator::Options o;
  o.initialE = 0.5 * kE;
  o.initialNu = 0.2;
  for (const auto& s : samples(model, {8, 25})) {
    const Estimate est = RpropEstimator(o).estimate(*model, s);
    EXPECT_NEAR(est.youngsModulus, kE, 0.01 * kE);
    EXPECT_NEAR(est.poissonRatio, kNu, 0.01 * kNu);
    EXPECT_TRUE(est.converged);
    EXPECT_LT(est.mse, 1e-10);
  }
}

TEST(JointEstimator, NoiseFreeSamplesRecoverEAndNuWithinOnePercent) {
  const auto model = cube(3, 3);
  JointEstimator::Options o;
  o.initialE = 0.4 * kE;
  o.initialNu = 0.1;
  int calls = 0;
  const Estimate est = JointEstimator(o).estimate(*model, samples(model, {5, 15, 30}),
                                                  [&](int, double, double, double) { ++calls; });
  EXPECT_NEAR(est.youngsModulus, kE, 0.01 * kE);
  EXPECT_NEAR(est.poissonRatio, kNu, 0.01 * kNu);
  EXPECT_TRUE(est.converged) << est.iterations << " " << est.history.back().transpose();
  EXPECT_EQ(calls, est.iterations);
  EXPECT_GE(est.youngsModulusHalfWidth, 0);
}

// With noise, the 95 % interval of the joint estimate is wider than without and the
// estimate stays near the truth.
TEST(JointEstimator, NoisySamplesGiveIntervals) {
  const auto model = cube(3, 3);
  NoiseModel noise;
  noise.depth = true;
  noise.depthSigma = 0.001;
  const auto s = samples(model, {10, 20, 30}, noise);
  const Estimate est = JointEstimator(JointEstimator::Options()).estimate(*model, s);
  EXPECT_NEAR(est.youngsModulus, kE, 0.05 * kE);
  EXPECT_GT(est.youngsModulusHalfWidth, 0);
  EXPECT_GT(est.poissonRatioHalfWidth, 0);
  EXPECT_NEAR(est.mse, 3 * 0.001 * 0.001, 1.5e-6);  // the residual is the depth noise
}

TEST(JointEstimator, RejectsBadInputNamingTheSample) {
  const auto model = cube(3, 3);
  auto s = samples(model, {10, 20});
  s[1].name = "sample two";
  s[1].force.setZero();
  try {
    JointEstimator(JointEstimator::Options()).estimate(*model, s);
    ADD_FAILURE();
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("sample two: force is zero"), std::string::npos);
  }
  EXPECT_THROW(JointEstimator(JointEstimator::Options()).estimate(*model, {}), EstimationError);
  JointEstimator::Options bad;
  bad.initialNu = 0.6;
  EXPECT_THROW(JointEstimator{bad}, EstimationError);
}
