#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/StateGeometry.h"

namespace ob = ompl::base;
using ompl_deform::planning::SpaceKind;
using ompl_deform::planning::StateGeometry;

TEST(StateGeometry, PlanarSpacesLieInThePlane) {
  auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
  StateGeometry g(r2.get(), 0.3);
  EXPECT_EQ(g.kind(), SpaceKind::R2);
  EXPECT_EQ(g.dimension(), 2);
  ob::ScopedState<> s(r2);
  s[0] = 1.5;
  s[1] = -2;
  EXPECT_TRUE(g.position(s.get()).isApprox(Eigen::Vector3d(1.5, -2, 0.3)));

  auto se2 = std::make_shared<ob::SE2StateSpace>();
  StateGeometry h(se2.get());
  ob::ScopedState<ob::SE2StateSpace> q(se2);
  h.setPosition(q.get(), {1, 2, 7}, M_PI / 2);
  EXPECT_DOUBLE_EQ(q->getX(), 1);
  EXPECT_DOUBLE_EQ(q->getY(), 2);
  // Rotating the body x axis by the yaw of pi/2 gives the world y axis.
  Eigen::Vector3d x = h.pose(q.get()).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(h.pose(q.get()).translation().z(), 0);
}

TEST(StateGeometry, SpatialSpaces) {
  auto se3 = std::make_shared<ob::SE3StateSpace>();
  StateGeometry g(se3.get());
  EXPECT_EQ(g.kind(), SpaceKind::SE3);
  ob::ScopedState<ob::SE3StateSpace> s(se3);
  g.setPosition(s.get(), {1, 2, 3}, M_PI);
  EXPECT_TRUE(g.position(s.get()).isApprox(Eigen::Vector3d(1, 2, 3)));
  Eigen::Vector3d x = g.pose(s.get()).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x + Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);

  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  StateGeometry h(r3.get(), 5.0);  // plane height is ignored in 3D
  ob::ScopedState<> t(r3);
  h.setPosition(t.get(), {4, 5, 6});
  EXPECT_TRUE(h.position(t.get()).isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(StateGeometry, UnsupportedSpacesAreNamed) {
  auto r4 = std::make_shared<ob::RealVectorStateSpace>(4);
  EXPECT_THROW(StateGeometry(r4.get()), ompl_deform::planning::PlanningError);
  auto so2 = std::make_shared<ob::SO2StateSpace>();
  try {
    StateGeometry g(so2.get());
    FAIL() << "SO2 accepted";
  } catch (const ompl_deform::planning::PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find(so2->getName()), std::string::npos);
  }
}
