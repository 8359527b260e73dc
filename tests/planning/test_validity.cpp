// DeformableStateValidityChecker: bounds, rigid obstacles, deformables valid (C_def), clearance,
// and the rigid-view baseline making states inside deformables invalid.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/DeformableStateValidityChecker.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace ob = ompl::base;
using namespace ompl_deform::planning;

namespace {

// A disc robot in SE(2) between a wall and a foam cube (0.2 m, deformable) in the plane z = 0.3.
const char* kScene =
    "dimension: 2\n"
    "bounds: {min: [0, 0], max: [3, 2]}\n"
    "plane_height: 0.3\n"
    "robot: {type: disc, radius: 0.05, height: 0.05}\n"
    "obstacles:\n"
    "  - {name: wall, type: box, position: [1, 1], size: [0.2, 1]}\n"
    "deformables:\n"
    "  - {name: cube, object: foam_cube, position: [2, 1], yaw_deg: 20}\n"
    "start: [0.5, 1, 0]\n"
    "goal: [2.5, 1, 0]\n";

struct Problem {
  Scene scene;
  SceneSpace space;
  ob::SpaceInformationPtr si;
  DeformableStateValidityCheckerPtr checker;
  Problem(const Scene& s, const std::string& backend)
      : scene(s), space(s), si(std::make_shared<ob::SpaceInformation>(space.space())) {
    checker = std::make_shared<DeformableStateValidityChecker>(
        si, makeCollisionWorld(scene, backend), space.geometry());
    si->setStateValidityChecker(checker);
    si->setup();
  }
  ob::ScopedState<> at(double x, double y, double yaw = 0) const {
    return space.state({x, y, yaw}, "test state");
  }
};

}  // namespace

TEST(DeformableStateValidityChecker, BoundsAndRigidObstaclesDecideDeformablesDoNot) {
  const Scene scene = Scene::parse(kScene, "validity.yaml");
  for (const std::string backend : {"bullet", "fcl"}) {
    Problem s(scene, backend);
    EXPECT_EQ(s.checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);
    EXPECT_TRUE(s.checker->isValid(s.space.start().get())) << backend;
    EXPECT_TRUE(s.checker->isValid(s.space.goal().get())) << backend;
    EXPECT_FALSE(s.checker->isValid(s.at(1, 1).get())) << backend;     // in the wall
    EXPECT_FALSE(s.checker->isValid(s.at(1.14, 1).get())) << backend;  // disc touches it
    EXPECT_TRUE(s.checker->isValid(s.at(1.16, 1).get())) << backend;
    EXPECT_TRUE(s.checker->isValid(s.at(2, 1).get())) << backend;  // inside the deformable
    // Outside the bounds (built by hand: SceneSpace::state rejects it).
    ob::ScopedState<ob::SE2StateSpace> out(s.space.space());
    out->setXY(3.5, 1);
    out->setYaw(0);
    EXPECT_FALSE(s.checker->isValid(out.get())) << backend;
    double d = 0;
    EXPECT_FALSE(s.checker->isValid(out.get(), d)) << backend;
    // Clearance: the wall's face at x = 1.1, the disc radius 0.05.
    EXPECT_NEAR(s.checker->clearance(s.at(1.5, 1).get()), 0.35, 1e-3) << backend;
    EXPECT_TRUE(s.checker->isValid(s.at(1.5, 1).get(), d)) << backend;
    EXPECT_NEAR(d, 0.35, 1e-3) << backend;
    EXPECT_FALSE(s.checker->isValid(s.at(1, 1).get(), d)) << backend;
    EXPECT_LE(d, 0) << backend;
    EXPECT_LE(s.checker->clearance(s.at(1, 1).get()), 0) << backend;
    // The deformable is not an obstacle: clearance inside it is the wall's.
    EXPECT_NEAR(s.checker->clearance(s.at(2, 1).get()), 0.85, 1e-3) << backend;
    // OMPL's motion check uses the checker: a motion through the wall is invalid, one
    // through the deformable valid.
    EXPECT_FALSE(s.si->checkMotion(s.space.start().get(), s.space.goal().get())) << backend;
    EXPECT_TRUE(s.si->checkMotion(s.at(1.5, 1).get(), s.space.goal().get())) << backend;
  }
}

TEST(DeformableStateValidityChecker, RigidViewMakesStatesInsideDeformablesInvalid) {
  const Scene scene = Scene::parse(kScene, "validity.yaml");
  const Scene rigid = scene.rigidView();
  for (const std::string backend : {"bullet", "fcl"}) {
    Problem normal(scene, backend), view(rigid, backend);
    // Centre of the cube (robot entirely inside: the closed-surface test) and near a face.
    for (const auto& p : {Eigen::Vector2d(2, 1), Eigen::Vector2d(2.05, 0.98)}) {
      EXPECT_TRUE(normal.checker->isValid(normal.at(p.x(), p.y()).get())) << backend;
      EXPECT_FALSE(view.checker->isValid(view.at(p.x(), p.y()).get())) << backend;
    }
    // Away from the cube both agree.
    EXPECT_TRUE(view.checker->isValid(view.at(2.5, 1).get())) << backend;
    EXPECT_TRUE(view.checker->isValid(view.at(2, 1.3).get())) << backend;
    EXPECT_FALSE(view.si->checkMotion(view.at(1.5, 1).get(), view.at(2.5, 1).get())) << backend;
    EXPECT_TRUE(normal.si->checkMotion(normal.at(1.5, 1).get(), normal.at(2.5, 1).get()))
        << backend;
    // withoutDeformables: same answers as the normal scene.
    Problem none(scene.withoutDeformables(), backend);
    EXPECT_TRUE(none.checker->isValid(none.at(2, 1).get())) << backend;
  }
}

TEST(DeformableStateValidityChecker, PlaneHeightConstructorAndNullArguments) {
  Scene scene = Scene::parse(kScene, "validity.yaml");
  SceneSpace space(scene);
  auto si = std::make_shared<ob::SpaceInformation>(space.space());
  const auto world = makeCollisionWorld(scene);
  // The wall spans z in [0.3 - 1, 0.3 + 1]: a plane far above misses it.
  DeformableStateValidityChecker inPlane(si, world, 0.3), above(si, world, 5.0);
  const auto wall = space.state({1, 1, 0}, "s");
  EXPECT_FALSE(inPlane.isValid(wall.get()));
  EXPECT_TRUE(above.isValid(wall.get()));
  EXPECT_DOUBLE_EQ(inPlane.geometry()->planeHeight(), 0.3);
  EXPECT_THROW(DeformableStateValidityChecker(si, nullptr, space.geometry()), PlanningError);
  EXPECT_THROW(DeformableStateValidityChecker(si, world, StateGeometryConstPtr()), PlanningError);
}
