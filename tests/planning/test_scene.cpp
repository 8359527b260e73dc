// Scene files: parsing round-trips values, every error names file:line and key, rigid view,
// and the OMPL spaces and start/goal states of SceneSpace.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/ScratchFolder.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/planning/CollisionWorld.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/Scene.h"
#include "ompl_deform/planning/SceneSpace.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
using namespace ompl_deform::planning;

namespace {

/** A fresh folder with cube.obj (unit cube) and model.gpm (existence is all a scene needs). */
fs::path sceneDir(const std::string& name) {
  const fs::path dir = ompl_deform::test::processScratch().path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  ompl_deform::fem::SurfaceMesh::box({1, 1, 1}).writeObj((dir / "cube.obj").string());
  std::ofstream(dir / "model.gpm") << "placeholder\n";
  return dir;
}

// Line numbers matter: the error cases below replace single lines.
const std::vector<std::string> kScene2d = {
    "dimension: 2",                                                                   // 1
    "bounds: {min: [0, 0], max: [4, 3]}",                                             // 2
    "plane_height: 0.5",                                                              // 3
    "extrusion_height: 1.5",                                                          // 4
    "robot: {type: disc, radius: 0.2, height: 0.1}",                                  // 5
    "obstacles:",                                                                     // 6
    "  - {name: wall, type: box, position: [1, 1], size: [0.5, 0.2], yaw_deg: 30}",   // 7
    "  - {type: sphere, position: [2, 2, 0.7], radius: 0.3}",                         // 8
    "  - {type: cylinder, position: [3, 1], radius: 0.25}",                           // 9
    "  - {type: mesh, file: cube.obj, position: [3, 2.5], yaw_deg: 45, scale: 0.5}",  // 10
    "deformables:",                                                                   // 11
    "  - {name: cube1, model: model.gpm, object: foam_cube, position: [1, 2.5], yaw_deg: 90}",
    "start: [0.5, 0.5, 0]",   // 13
    "goal: [3.5, 2.5, 1.5]",  // 14
    "goal_tolerance: 0.05",   // 15
};

std::string text(std::vector<std::string> lines, int replaceLine = 0,
                 const std::string& with = "") {
  if (replaceLine > 0) lines[replaceLine - 1] = with;
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string errorOf(const std::string& yaml, const std::string& source) {
  try {
    Scene::parse(yaml, source);
  } catch (const PlanningError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Scene, Parses2dSceneAndRoundTripsValues) {
  const fs::path dir = sceneDir("parse2d");
  const fs::path file = dir / "scene.yaml";
  std::ofstream(file) << text(kScene2d);
  const Scene s = Scene::read(file.string());
  EXPECT_EQ(s.source, file.string());
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.boundsMin.x(), 0);
  EXPECT_DOUBLE_EQ(s.boundsMax.x(), 4);
  EXPECT_DOUBLE_EQ(s.boundsMax.y(), 3);
  EXPECT_DOUBLE_EQ(s.planeHeight, 0.5);
  EXPECT_DOUBLE_EQ(s.extrusionHeight, 1.5);
  EXPECT_EQ(s.robot.kind, RobotKind::Disc);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.2);
  EXPECT_DOUBLE_EQ(s.robot.height, 0.1);
  ASSERT_EQ(s.obstacles.size(), 4u);

  const RigidObstacle& box = s.obstacles[0];
  EXPECT_EQ(box.name, "wall");
  EXPECT_EQ(box.kind, ShapeKind::Box);
  EXPECT_TRUE(box.pose.translation().isApprox(Eigen::Vector3d(1, 1, 0.5)));
  EXPECT_TRUE(box.size.isApprox(Eigen::Vector3d(0.5, 0.2, 1.5)));  // extruded
  EXPECT_TRUE(box.pose.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix()));

  const RigidObstacle& sphere = s.obstacles[1];
  EXPECT_EQ(sphere.name, "obstacle 1");
  EXPECT_EQ(sphere.kind, ShapeKind::Sphere);
  EXPECT_DOUBLE_EQ(sphere.radius, 0.3);
  EXPECT_TRUE(sphere.pose.translation().isApprox(Eigen::Vector3d(2, 2, 0.7)));  // explicit z

  const RigidObstacle& cyl = s.obstacles[2];
  EXPECT_EQ(cyl.kind, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl.radius, 0.25);
  EXPECT_DOUBLE_EQ(cyl.height, 1.5);  // extrusion height by default

  const RigidObstacle& mesh = s.obstacles[3];
  EXPECT_EQ(mesh.kind, ShapeKind::Mesh);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  double maxCoord = 0;
  for (const auto& v : mesh.vertices) maxCoord = std::max(maxCoord, v.cwiseAbs().maxCoeff());
  EXPECT_DOUBLE_EQ(maxCoord, 0.25);  // unit cube scaled by 0.5

  ASSERT_EQ(s.deformables.size(), 1u);
  const DeformableInstance& d = s.deformables[0];
  EXPECT_EQ(d.name, "cube1");
  EXPECT_EQ(d.object, "foam_cube");
  EXPECT_EQ(d.modelFile, (dir / "model.gpm").string());  // resolved against the scene folder
  EXPECT_TRUE(d.pose.translation().isApprox(Eigen::Vector3d(1, 2.5, 0.5)));
  EXPECT_TRUE((d.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));

  EXPECT_EQ(s.start, (std::vector<double>{0.5, 0.5, 0}));
  EXPECT_EQ(s.goal, (std::vector<double>{3.5, 2.5, 1.5}));
  EXPECT_DOUBLE_EQ(s.goalTolerance, 0.05);
  EXPECT_EQ(s.resolve("a/b.obj"), (dir / "a" / "b.obj").string());
  EXPECT_EQ(s.resolve("/abs/x.obj"), "/abs/x.obj");
  fs::remove_all(dir);
}

TEST(Scene, Parses3dSceneWithRpyAndMeshScale) {
  const fs::path dir = sceneDir("parse3d");
  const std::string yaml =
      "dimension: 3\n"
      "bounds: {min: [-1, -2, -3], max: [1, 2, 3]}\n"
      "robot: {type: rigid_body, size: [0.3, 0.2, 0.1]}\n"
      "obstacles:\n"
      "  - {type: box, position: [0, 0, 1], size: [1, 2, 3], rpy_deg: [90, 0, 0]}\n"
      "  - {type: cylinder, position: [0, 1, 0], radius: 0.1, height: 0.4}\n"
      "  - {type: mesh, file: cube.obj, position: [0, 0, 0], scale: [1, 2, 4]}\n"
      "deformables:\n"
      "  - {name: a, object: cube.obj, position: [0.5, 0, 0], rpy_deg: [0, 0, 180]}\n"
      "  - {name: b, object: ball, position: [-0.5, 0, 0]}\n"
      "start: [0, -1, 0, 0, 0, 0, 1]\n"
      "goal: [0, 1, 0, 0, 0, 1, 0]\n";
  const Scene s = Scene::parse(yaml, (dir / "s3.yaml").string());
  EXPECT_EQ(s.dimension, 3);
  EXPECT_TRUE(s.boundsMin.isApprox(Eigen::Vector3d(-1, -2, -3)));
  EXPECT_EQ(s.robot.kind, RobotKind::RigidBody);
  EXPECT_TRUE(s.robot.boxSize.isApprox(Eigen::Vector3d(0.3, 0.2, 0.1)));
  ASSERT_EQ(s.obstacles.size(), 3u);
  // roll 90 deg: local y -> world z
  EXPECT_TRUE((s.obstacles[0].pose.linear() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_DOUBLE_EQ(s.obstacles[1].height, 0.4);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& v : s.obstacles[2].vertices) hi = hi.cwiseMax(v);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.5, 1, 2)));
  ASSERT_EQ(s.deformables.size(), 2u);
  EXPECT_EQ(s.deformables[0].object, (dir / "cube.obj").string());
  EXPECT_TRUE(s.deformables[0].modelFile.empty());
  EXPECT_TRUE((s.deformables[0].pose.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_EQ(s.start.size(), 7u);

  // STL meshes (binary) read like OBJ ones; a 2D mesh position takes z = plane_height.
  ompl_deform::fem::SurfaceMesh::box({0.2, 0.4, 0.6}).writeStlBinary((dir / "part.stl").string());
  const std::string yaml2 =
      "dimension: 2\n"
      "bounds: {min: [0, 0], max: [1, 1]}\n"
      "plane_height: 0.25\n"
      "robot: {type: point}\n"
      "obstacles:\n"
      "  - {type: mesh, file: part.stl, position: [0.5, 0.5]}\n"
      "start: [0.1, 0.1]\n"
      "goal: [0.9, 0.9]\n";
  const Scene p = Scene::parse(yaml2, (dir / "s2.yaml").string());
  ASSERT_EQ(p.obstacles.size(), 1u);
  EXPECT_EQ(p.obstacles[0].triangles.size(), 12u);
  EXPECT_EQ(p.obstacles[0].vertices.size(), 8u);  // coincident STL vertices merged
  EXPECT_TRUE(p.obstacles[0].pose.translation().isApprox(Eigen::Vector3d(0.5, 0.5, 0.25)));
  EXPECT_EQ(p.robot.kind, RobotKind::Point);
  EXPECT_DOUBLE_EQ(p.robot.height, 0.1);
  fs::remove_all(dir);
}

TEST(Scene, EveryErrorNamesFileLineAndKey) {
  const fs::path dir = sceneDir("errors");
  const std::string src = (dir / "scene.yaml").string();
  struct Case {
    int line;          // line to replace (0: append nothing)
    std::string with;  // replacement text
    int errorLine;     // line the error must name
    std::string key;   // text the error must contain
  };
  const std::vector<Case> cases = {
      {1, "dimension: 4", 1, "'dimension'"},
      {1, "dimension: two", 1, "'dimension'"},
      {2, "bounds: {min: [0, 0], max: [0, 3]}", 2, "'bounds.max'"},
      {2, "bounds: {min: [0, 0, 0], max: [4, 3]}", 2, "'bounds.min'"},
      {2, "bounds: {min: [0, .nan], max: [4, 3]}", 2, "'bounds.min'"},
      {2, "bounds: {min: [0, 0], max: [1e160, 3]}", 2, "'bounds.max'"},
      {2, "bounds: {min: [-2e6, 0], max: [4, 3]}", 2, "'bounds.min'"},
      {2, "bounds: {min: [0, 0], max: [4, 3], mid: [1, 1]}", 2, "'bounds.mid'"},
      {3, "plane_height: [1]", 3, "'plane_height'"},
      {4, "extrusion_height: 0", 4, "'extrusion_height'"},
      {5, "robot: {type: disc, radius: -0.2}", 5, "'robot.radius'"},
      {5, "robot: {type: tank, radius: 0.2}", 5, "'robot.type'"},
      {5, "robot: {type: disc, radius: 0.2, size: [1, 1, 1]}", 5, "'robot.size'"},
      {5, "robot: {type: disc, radus: 0.2}", 5, "'robot.radus'"},
      {5, "robot: {type: rigid_body, size: [1, 1, 1]}", 5, "'robot.type'"},
      {5, "robot: {type: disc}", 5, "'robot.radius'"},
      {7, "  - {type: box, position: [1, 1], size: [0.5, -0.2]}", 7, "'obstacles[0].size'"},
      {7, "  - {type: box, position: [1], size: [0.5, 0.2]}", 7, "'obstacles[0].position'"},
      {7, "  - {type: box, positon: [1, 1], size: [0.5, 0.2]}", 7, "'obstacles[0].positon'"},
      {7, "  - {type: box, position: [1, 1], size: [0.5, 0.2], radius: 1}", 7,
       "'obstacles[0].radius'"},
      {7, "  - {type: box, position: [1, 1], size: [0.5, 0.2], yaw_deg: .inf}", 7,
       "'obstacles[0].yaw_deg'"},
      {8, "  - {type: sphere, position: [2, 2], radius: 0}", 8, "'obstacles[1].radius'"},
      {9, "  - {type: cylinder, position: [3, 1], radius: 0.25, rpy_deg: [0, 0, 1]}", 9,
       "'obstacles[2].rpy_deg'"},
      {10, "  - {type: mesh, file: missing.obj, position: [3, 2.5]}", 10, "'obstacles[3].file'"},
      {10, "  - {type: wedge, position: [3, 2.5]}", 10, "'obstacles[3].type'"},
      {10, "  - {type: mesh, file: cube.obj, position: [3, 2.5], scale: -1}", 10,
       "'obstacles[3].scale'"},
      {12, "  - {name: c, object: no_such_object, position: [1, 2.5]}", 12,
       "'deformables[0].object'"},
      {12, "  - {name: c, model: missing.gpm, object: ball, position: [1, 2.5]}", 12,
       "'deformables[0].model'"},
      {12, "  - {name: c, object: ball, position: [1, 2.5], rpy_deg: [0, 0, 0]}", 12,
       "'deformables[0].rpy_deg'"},
      {12, "  - {name: c, object: ball, position: [1, 2.5, 0]}", 12, "'deformables[0].position'"},
      {12, "  - {object: ball, position: [1, 2.5]}", 12, "'deformables[0].name'"},
      {12,
       "  - {name: c, object: ball, position: [1, 2.5]}\n"
       "  - {name: c, object: ball, position: [2, 2.5]}",
       13, "'deformables[1].name'"},
      {13, "start: [0.5, 0.5]", 13, "'start'"},
      {13, "start: [5, 0.5, 0]", 13, "'start'"},
      {14, "goal: [3.5, 2.5, abc]", 14, "'goal'"},
      {15, "goal_tolerance: -1", 15, "'goal_tolerance'"},
      {15, "goal_toleranse: 1", 15, "'goal_toleranse'"},
      {15, "dimension: 3", 15, "'dimension'"},  // given twice
      {5, "# the robot is missing", 1, "'robot'"},
  };
  for (const auto& c : cases) {
    const std::string msg = errorOf(text(kScene2d, c.line, c.with), src);
    const std::string where = src + ":" + std::to_string(c.errorLine) + ":";
    EXPECT_NE(msg.find(where), std::string::npos) << c.with << "\n  -> " << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.with << "\n  -> " << msg;
  }
  // The unchanged scene parses (so the cases above fail for their own reason).
  EXPECT_NO_THROW(Scene::parse(text(kScene2d), src));
  // YAML syntax errors and missing files.
  EXPECT_NE(errorOf("dimension: [2\n", src).find(src + ":"), std::string::npos);
  try {
    Scene::read((dir / "nope.yaml").string());
    ADD_FAILURE() << "no error for a missing scene file";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(Scene, RigidViewTurnsDeformablesIntoPosedMeshes) {
  const fs::path dir = sceneDir("rigid");
  const Scene s = Scene::parse(text(kScene2d), (dir / "scene.yaml").string());
  const Scene rigid = s.rigidView();
  EXPECT_TRUE(rigid.deformables.empty());
  ASSERT_EQ(rigid.obstacles.size(), s.obstacles.size() + 1);
  const RigidObstacle& m = rigid.obstacles.back();
  EXPECT_EQ(m.kind, ShapeKind::Mesh);
  EXPECT_EQ(m.name, "deformable cube1");
  EXPECT_TRUE(m.pose.isApprox(s.deformables[0].pose));
  ASSERT_FALSE(m.triangles.empty());
  // foam_cube: a 0.2 m cube centred at the object origin.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(m.vertices[t[k]]);
      hi = hi.cwiseMax(m.vertices[t[k]]);
    }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d::Constant(-0.1), 1e-9));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d::Constant(0.1), 1e-9));

  const Scene none = s.withoutDeformables();
  EXPECT_TRUE(none.deformables.empty());
  EXPECT_EQ(none.obstacles.size(), s.obstacles.size());
  EXPECT_EQ(none.start, s.start);

  // Mesh-file objects keep their surface, centred at its bounding-box centre.
  Scene fileScene = s;
  ompl_deform::fem::SurfaceMesh::box({0.4, 0.2, 0.2}, {5, 5, 5})
      .writeObj((dir / "offset.obj").string());
  fileScene.deformables[0].object = (dir / "offset.obj").string();
  const RigidObstacle f = fileScene.rigidView().obstacles.back();
  EXPECT_EQ(f.triangles.size(), 12u);
  lo.setConstant(1e9);
  hi = -lo;
  for (const auto& v : f.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.2, -0.1, -0.1), 1e-9));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.2, 0.1, 0.1), 1e-9));
  fs::remove_all(dir);
}

TEST(SceneSpace, BuildsTheRobotsSpaceWithBounds) {
  Scene s;
  s.dimension = 2;
  s.boundsMin = {-1, -2, 0};
  s.boundsMax = {3, 4, 0};
  s.robot.kind = RobotKind::Point;
  s.start = {0, 0};
  s.goal = {2, 3};
  {
    SceneSpace sp(s);
    EXPECT_EQ(sp.kind(), SpaceKind::R2);
    auto* rv = sp.space()->as<ob::RealVectorStateSpace>();
    EXPECT_EQ(rv->getDimension(), 2u);
    EXPECT_DOUBLE_EQ(rv->getBounds().low[1], -2);
    EXPECT_DOUBLE_EQ(rv->getBounds().high[0], 3);
    const auto g = sp.goal();
    EXPECT_DOUBLE_EQ(g[0], 2);
    EXPECT_DOUBLE_EQ(g[1], 3);
    EXPECT_EQ(sp.geometry()->kind(), SpaceKind::R2);
  }
  s.robot.kind = RobotKind::Disc;
  s.robot.radius = 0.1;
  s.start = {0, 0, 3 * M_PI / 2};  // wrapped to -pi/2
  s.goal = {1, 1, 0};
  {
    SceneSpace sp(s);
    EXPECT_EQ(sp.kind(), SpaceKind::SE2);
    const auto st = sp.start();
    EXPECT_NEAR(st->as<ob::SE2StateSpace::StateType>()->getYaw(), -M_PI / 2, 1e-12);
    EXPECT_TRUE(sp.space()->satisfiesBounds(st.get()));
  }
  s.dimension = 3;
  s.boundsMin = {-1, -1, -1};
  s.boundsMax = {1, 1, 2};
  s.robot.kind = RobotKind::Sphere;
  s.start = {0, 0, 1.5};
  s.goal = {0, 0, -1};
  EXPECT_EQ(SceneSpace(s).kind(), SpaceKind::R3);
  s.robot.kind = RobotKind::RigidBody;
  s.start = {0, 0, 0, 0, 0, 0, 2};  // normalised
  s.goal = {0.5, 0, 0, 0, 0, 1, 1};
  {
    SceneSpace sp(s);
    EXPECT_EQ(sp.kind(), SpaceKind::SE3);
    auto* se3 = sp.space()->as<ob::SE3StateSpace>();
    EXPECT_DOUBLE_EQ(se3->getBounds().high[2], 2);
    const auto st = sp.start();
    EXPECT_DOUBLE_EQ(st->as<ob::SE3StateSpace::StateType>()->rotation().w, 1);
    const auto g = sp.goal();
    EXPECT_NEAR(g->as<ob::SE3StateSpace::StateType>()->rotation().z, std::sqrt(0.5), 1e-12);
  }
}

TEST(SceneSpace, RejectsWrongLengthsOutOfBoundsAndBadRobots) {
  Scene s;
  s.source = "x.yaml";
  s.dimension = 2;
  s.boundsMin = {0, 0, 0};
  s.boundsMax = {1, 1, 0};
  s.robot.kind = RobotKind::Disc;
  s.robot.radius = 0.1;
  s.start = {0.5, 0.5};  // SE2 needs 3
  s.goal = {2, 0.5, 0};  // outside
  SceneSpace sp(s);
  try {
    sp.start();
    ADD_FAILURE() << "no error for a start of 2 values in SE2";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("start has 2 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs 3"), std::string::npos) << e.what();
  }
  try {
    sp.goal();
    ADD_FAILURE() << "no error for a goal outside the bounds";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("goal (2 0.5 0) is outside the bounds"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(sp.state({0.5, 0.5, NAN}, "s"), PlanningError);
  s.robot.kind = RobotKind::RigidBody;  // needs dimension 3
  EXPECT_THROW(SceneSpace{s}, PlanningError);
  s.dimension = 3;
  s.boundsMax = {1, 1, 1};
  SceneSpace se3(s);
  EXPECT_THROW(se3.state({0.5, 0.5, 0.5, 0, 0, 0, 0}, "q"), PlanningError);
  s.boundsMax = {1, 1, 0};  // min == max on z
  EXPECT_THROW(SceneSpace{s}, PlanningError);
}

TEST(Scene, DemoScenesLoadAndTheirStartAndGoalAreFree) {
  for (const std::string name : {"curtain_doorway_2d.yaml", "foam_cube_table_3d.yaml"}) {
    const Scene s = Scene::read(std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/" + name);
    ASSERT_EQ(s.deformables.size(), 1u) << name;
    EXPECT_TRUE(fs::is_regular_file(s.deformables[0].modelFile)) << name;
    const SceneSpace space(s);
    const auto start = space.start();
    const auto goal = space.goal();
    EXPECT_TRUE(space.space()->satisfiesBounds(start.get())) << name;
    EXPECT_FALSE(s.obstacles.empty()) << name;
    for (const Scene& view : {s, s.rigidView()})
      for (const std::string backend : {"bullet", "fcl"}) {
        const auto world = makeCollisionWorld(view, backend);
        EXPECT_FALSE(world->inCollision(space.geometry()->pose(start.get()))) << name << backend;
        EXPECT_FALSE(world->inCollision(space.geometry()->pose(goal.get()))) << name << backend;
      }
    // The deformable's centre is free, but not in the rigid view.
    const Eigen::Isometry3d centre = s.deformables[0].pose;
    EXPECT_FALSE(makeCollisionWorld(s)->inCollision(centre)) << name;
    EXPECT_TRUE(makeCollisionWorld(s.rigidView())->inCollision(centre)) << name;
  }
}

TEST(Scene, CostWeightIsReadAndChecked) {
  const fs::path dir = sceneDir("weight");
  const std::string src = (dir / "scene.yaml").string();
  EXPECT_DOUBLE_EQ(Scene::parse(text(kScene2d), src).deformables[0].costWeight, 1.0);
  const std::string line12 =
      "  - {name: cube1, model: model.gpm, object: foam_cube, position: [1, 2.5], cost_weight: ";
  EXPECT_DOUBLE_EQ(
      Scene::parse(text(kScene2d, 12, line12 + "0.25}"), src).deformables[0].costWeight, 0.25);
  const std::string msg = errorOf(text(kScene2d, 12, line12 + "-1}"), src);
  EXPECT_NE(msg.find(src + ":12"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cost_weight"), std::string::npos) << msg;
  // Weights that would overflow the objective are refused; the cap itself is accepted.
  for (const char* w : {"1e308}", "1e7}"}) {
    const std::string big = errorOf(text(kScene2d, 12, line12 + w), src);
    EXPECT_NE(big.find(src + ":12"), std::string::npos) << big;
    EXPECT_NE(big.find("cost_weight' must be in [0, 1000000]"), std::string::npos) << big;
  }
  EXPECT_DOUBLE_EQ(Scene::parse(text(kScene2d, 12, line12 + "1e6}"), src).deformables[0].costWeight,
                   1e6);
}

// A scene file is read only up to the config size cap (a huge file fails without being read).
TEST(Scene, HugeSceneFilesFailFromTheirSize) {
  const fs::path dir = sceneDir("huge");
  const std::string path = (dir / "scene.yaml").string();
  std::ofstream(path) << "dimension: 2\n";
  ASSERT_EQ(::truncate(path.c_str(), 1ll << 31), 0);  // sparse: no disk used
  try {
    Scene::read(path);
    ADD_FAILURE() << "a 2 GiB scene file was accepted";
  } catch (const PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": scene file is 2147483648 bytes, larger than "
                                                "the limit of 16777216 bytes"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

// A urdf robot: its keys round-trip, joint values of any length are kept for the arm module to
// check, the roadmap section is read, and errors name file, line and key.
TEST(Scene, UrdfRobotAndRoadmapAreReadAndChecked) {
  const fs::path dir = sceneDir("urdf");
  const std::string urdf = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/robots/arm7.urdf";
  const std::vector<std::string> lines = {
      "dimension: 3",                                                          // 1
      "bounds: {min: [-1, -1, 0], max: [1, 1, 2]}",                            // 2
      "robot: {type: urdf, file: '" + urdf + "', base: base_link, tip: tcp,",  // 3
      "  position: [0.1, 0.2, 0.3], yaw_deg: 90,",                             // 4
      "  body_points: {spacing: 0.05, pieces: 3, max: 40},",                   // 5
      "  disable_collisions: [[link5, link7]]}",                               // 6
      "roadmap: {milestones: 1000, neighbors: 50, edge_checks: 50}",           // 7
      "start: [0, 0, 0, 0, 0, 0, 0]",                                          // 8
      "goal: [0.1, 0.2, 0, 1, 0, 0, 0]"};                                      // 9
  const std::string src = (dir / "arm.yaml").string();
  const Scene s = Scene::parse(text(lines), src);
  EXPECT_EQ(s.robot.kind, RobotKind::Urdf);
  const UrdfRobotSpec& u = s.robot.urdf;
  EXPECT_EQ(u.file, fs::path(urdf).lexically_normal().string());
  EXPECT_EQ(u.baseLink, "base_link");
  EXPECT_EQ(u.tipLink, "tcp");
  EXPECT_TRUE(u.basePose.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(u.basePose.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_DOUBLE_EQ(u.bodyPointSpacing, 0.05);
  EXPECT_EQ(u.edgePieces, 3);
  EXPECT_EQ(u.maxBodyPoints, 40);
  EXPECT_TRUE(u.bodyPointsAlongShapes);
  ASSERT_EQ(u.disableCollisions.size(), 1u);
  EXPECT_EQ(u.disableCollisions[0].second, "link7");
  EXPECT_EQ(s.roadmap.milestones, 1000u);
  EXPECT_EQ(s.roadmap.neighbors, 50u);
  EXPECT_EQ(s.roadmap.edgeChecks, 50u);
  EXPECT_EQ(s.start.size(), 7u);
  EXPECT_DOUBLE_EQ(s.goal[3], 1.0);
  EXPECT_THROW(SceneSpace{s}, PlanningError);  // the arm module builds its space

  auto replace = [&](std::size_t line, const std::string& with) {
    std::vector<std::string> l = lines;
    l[line - 1] = with;
    return text(l);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(2, "dimension: 2\nbounds: {min: [-1, -1], max: [1, 1]}").substr(13),
       ":3: 'robot.type' 'urdf' needs dimension 3"},
      {replace(3, "robot: {type: urdf, file: nowhere.urdf, tip: tcp,"),
       ":3: 'robot.file' names a missing file"},
      {replace(3, "robot: {type: urdf, file: '" + urdf + "',"), "missing key 'robot.tip'"},
      {replace(4, "  radius: 0.1,"), "unknown key 'robot.radius'"},
      {replace(5, "  body_points: {spacing: 0, pieces: 3},"), ":5: 'robot.body_points.spacing'"},
      {replace(5, "  body_points: {pieces: 0},"),
       ":5: 'robot.body_points.pieces' must be in [1, 1000]"},
      {replace(5, "  body_points: {spacing: 0.1, count: 3},"),
       "unknown key 'robot.body_points.count'"},
      {replace(6, "  disable_collisions: [[link5]]}"),
       ":6: 'robot.disable_collisions[0]' must be a pair"},
      {replace(7, "roadmap: {milestones: -1}"), ":7: 'roadmap.milestones' must be >= 0"},
      {replace(7, "roadmap: {nodes: 5}"), "unknown key 'roadmap.nodes'"},
      {replace(8, "start: []"), ":8: 'start' must be a list of joint values"},
      {replace(8, "start: [0, .nan]"), "'start[1]'"}};
  for (const auto& [yaml, expected] : cases) {
    const std::string e = errorOf(yaml, src);
    EXPECT_NE(e.find(src), std::string::npos) << e;
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
  }
}
