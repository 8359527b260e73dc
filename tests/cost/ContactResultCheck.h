#pragma once
#include <gtest/gtest.h>

#include "ompl_deform/cost/ContactSimulator.h"

namespace ompl_deform::cost {

/** \brief Expect two simulation results to be the same bitwise. */
inline void expectSameResult(const TrajectoryResult& a, const TrajectoryResult& b) {
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.arcLength, b.arcLength);
  EXPECT_EQ(a.cumulativeCost, b.cumulativeCost);
  EXPECT_EQ(a.contactSteps, b.contactSteps);
  EXPECT_EQ(a.peakEnergy, b.peakEnergy);
  EXPECT_EQ(a.simulatedSteps, b.simulatedSteps);
}

}  // namespace ompl_deform::cost
