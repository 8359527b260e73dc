#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "TempFolderTest.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/NavigationSetup.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace fs = std::filesystem;
using namespace ompl_deform;

namespace {

const std::string kScenes = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/scenes/";

/** A copy of the corridor scene in a temporary folder with \p from replaced by \p to. */
class EditedScene : public TempFolderTest {
 protected:
  std::string edited(const std::string& from, const std::string& to) const {
    std::ifstream in(kScenes + "curtain_corridor_map.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto p = text.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) text.replace(p, from.size(), to);
    // The demo's relative paths, made absolute for the copy.
    const std::string src = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/";
    for (const char* rel : {"../maps/", "../models/"}) {
      std::string::size_type q;
      while ((q = text.find(rel)) != std::string::npos)
        text.replace(q, std::string(rel).size(), src + std::string(rel).substr(3));
    }
    const std::string path = (dir_ / "scene.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  std::string error(const std::string& from, const std::string& to) const {
    try {
      navigation::NavigationSetup::read(edited(from, to));
    } catch (const navigation::NavigationError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(EditedScene, BadScenesNameFileAndField) {
  EXPECT_NE(error("start: [0.8, 1.8, 0]", "start: [2, 1.12, 0]").find("'start' [2, 1.12]"),
            std::string::npos);
  EXPECT_NE(error("goal: [7.2, 1.8, 0]", "goal: [7.2, 0.03, 0]").find("'goal'"), std::string::npos);
  EXPECT_NE(error("position: [4.0, 1.8]", "position: [4.0, 7.5]")
                .find("'deformables[0].position' [4, 7.5] lies outside the map"),
            std::string::npos);
  EXPECT_NE(error("map: ../maps/corridor.yaml", "map: nowhere.yaml").find("'map'"),
            std::string::npos);
  EXPECT_NE(error("map: ", "# map: ").find("missing field 'map'"), std::string::npos);
  EXPECT_NE(error("deformables:",
                  "obstacles: [{type: box, position: [1, 1], size: [1, 1]}]\n"
                  "deformables:")
                .find("'obstacles' must be empty"),
            std::string::npos);
  // The map's own errors name the map file.
  const std::string map = (dir_ / "bad.yaml").string();
  std::ofstream(map) << "image: corridor.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n";
  fs::copy_file(std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/maps/corridor.pgm",
                dir_ / "corridor.pgm");
  const std::string e = error("map: ../maps/corridor.yaml", "map: " + map);
  EXPECT_NE(e.find("bad.yaml:2: 'resolution'"), std::string::npos) << e;
  // The scene key itself: dimension 2 only.
  try {
    planning::Scene::parse(
        "dimension: 3\nmap: x.yaml\nbounds: {min: [0, 0, 0], max: [1, 1, 1]}\n"
        "robot: {type: point}\nstart: [0.5, 0.5, 0.5]\ngoal: [0.6, 0.5, 0.5]\n",
        (dir_ / "s3.yaml").string());
    ADD_FAILURE() << "a map in dimension 3 was accepted";
  } catch (const planning::PlanningError& e) {
    EXPECT_NE(std::string(e.what()).find("s3.yaml:2: 'map' is for dimension 2"), std::string::npos)
        << e.what();
  }
  // The rigid-world setup refuses a scene whose static world is a map.
  EXPECT_THROW(planning::SceneSetup(planning::Scene::read(kScenes + "curtain_corridor_map.yaml"),
                                    planning::SetupOptions{}),
               planning::PlanningError);
}

namespace {

/** y where the plan of \p alpha in \p setup crosses the curtains' line x = 4. */
double crossing(navigation::NavigationSetup& setup, double alpha) {
  auto& ss = *setup.simpleSetup();
  {
    ss.getProblemDefinition()->clearSolutionPaths();
    setup.planner()->setAlpha(alpha);
    EXPECT_EQ(ss.solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto& path = ss.getSolutionPath();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      const Eigen::Vector3d a = setup.space().geometry()->position(path.getState(i));
      const Eigen::Vector3d b = setup.space().geometry()->position(path.getState(i + 1));
      if ((a.x() - 4.0) * (b.x() - 4.0) <= 0) return (a.y() + b.y()) / 2;
    }
  }
  return -1.0;
}

}  // namespace

// Thesis Figures 6.16 and 6.17 on the shipped corridor (curtains 1.3-2.3 m and 2.5-3.5 m;
// moved: 1.7-2.7 m and 2.9-3.9 m).
TEST(NavigationScene, CorridorRoutesFollowAlpha) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto setup = navigation::NavigationSetup::read(kScenes + "curtain_corridor_map.yaml");
  EXPECT_NEAR(crossing(*setup, 0.0), 1.8, 0.06);  // straight through the lower curtain
  EXPECT_NEAR(crossing(*setup, 0.2), 2.4, 0.11);  // through the gap between the curtains
  EXPECT_GT(crossing(*setup, 0.8), 3.5 + 0.1);    // around the upper curtain
  auto moved = navigation::NavigationSetup::read(kScenes + "curtain_corridor_map_moved.yaml");
  EXPECT_LT(crossing(*moved, 0.2), 1.7);  // now below the lower curtain
}
