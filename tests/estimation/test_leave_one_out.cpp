#include <gtest/gtest.h>

#include "EstimationTestUtil.h"
#include "ompl_deform/estimation/LeaveOneOut.h"

using namespace ompl_deform;
using namespace ompl_deform::estimation;
using namespace ompl_deform::estimation::test;

namespace {
JointEstimator estimator() {
  JointEstimator::Options o;
  o.initialE = 5000;
  o.initialNu = 0.2;
  return JointEstimator(o);
}
}  // namespace

TEST(LeaveOneOut, NoiseFreeSamplesPredictTheirOwnForces) {
  const auto model = cube(2, 3);
  const auto s = samples(model, {5, 10, 20});
  const auto r = LeaveOneOut::run(*model, s, estimator());
  ASSERT_EQ(r.rows.size(), 3u);
  for (const auto& row : r.rows) {
    EXPECT_NEAR(row.estimate.youngsModulus, kE, 0.01 * kE);
    EXPECT_NEAR(row.predictedForce, row.measuredForce, 0.01 * row.measuredForce);
    EXPECT_LT(row.displacementRms, 1e-4);
  }
  EXPECT_LT(r.meanAbsRelativeForceError, 0.01);
}

TEST(LeaveOneOut, AMislabelledForceIsPredictedFromTheOthers) {
  // Sample 2 was taken at 10 N but is recorded as 15 N: the other two samples give the true
  // material, which explains its observation with 10 N, a relative error of 10/15 - 1.
  const auto model = cube(2, 3);
  auto s = samples(model, {5, 10, 20});
  s[1].force *= 1.5;
  const auto r = LeaveOneOut::run(*model, s, estimator());
  EXPECT_NEAR(r.rows[1].predictedForce, 10.0, 0.15);
  EXPECT_NEAR(r.rows[1].relativeForceError, 10.0 / 15 - 1, 0.01);
  EXPECT_GT(r.rows[1].displacementRms, 1e-4);  // the 15 N prediction misses the surface
  EXPECT_THROW(LeaveOneOut::run(*model, {s[0]}, estimator()), EstimationError);
}
