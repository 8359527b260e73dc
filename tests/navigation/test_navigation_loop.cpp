#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <fstream>
#include <string>

#include "TempFolderTest.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/NavigationScenario.h"

using namespace ompl_deform::navigation;

namespace {

const std::string kDemos = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/";

/** Smallest clearance between the robot's disc and any leg over the run, from the recorded
    people (independent of the simulation's own collision flags); also checks that each
    recorded person is within 0.5 m of where its walk puts it (stepping around the robot). */
double minClearance(const NavigationSimulation::Run& run, const std::vector<WalkingPerson>& people,
                    double robotRadius) {
  double best = 1e9;
  for (const auto& s : run.steps)
    for (std::size_t i = 0; i < people.size(); ++i) {
      EXPECT_EQ(s.people.size(), people.size());
      if (s.people.size() != people.size()) return -1;
      const Person& p = s.people[i];
      EXPECT_LT((p.position - people[i].at(s.time).position).norm(), 0.5);
      for (const Eigen::Vector2d& leg : {p.legs().first, p.legs().second})
        best = std::min(best, (leg - s.truePose.head<2>()).norm() - robotRadius - p.legRadius);
    }
  return best;
}

NavigationSimulation::Settings fastSettings() {
  NavigationSimulation::Settings s;
  s.localization.particles = 100;
  s.localization.beamStride = 10;
  return s;
}

/** The corridor without curtains: a plain map scene in a temporary folder. */
class EmptyCorridor : public TempFolderTest {
 protected:
  NavigationSetupPtr setup() const {
    const std::string path = (dir_ / "corridor.yaml").string();
    std::ofstream(path) << "dimension: 2\nmap: " << kDemos
                        << "maps/corridor.yaml\nbounds: {min: [0, 0], max: [8, 5]}\n"
                           "robot: {type: disc, radius: 0.15, height: 0.1}\n"
                           "start: [0.8, 2.6, 0]\ngoal: [7.2, 2.6, 0]\ngoal_tolerance: 0.05\n";
    return NavigationSetup::read(path);
  }
};

}  // namespace

TEST_F(EmptyCorridor, APersonCrossingThePathIsAvoidedAndTheGoalReached) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const NavigationSimulation sim(setup(), {}, fastSettings());
  ASSERT_GE(sim.plan().size(), 2u);
  // Nobody: straight to the goal without a stop or a replan.
  NavigationSimulation::Run r = sim.run({}, 1);
  EXPECT_TRUE(r.reachedGoal);
  EXPECT_EQ(r.stops, 0u);
  EXPECT_EQ(r.replans, 0u);
  // 6.4 m at 0.5 m/s.
  EXPECT_GT(r.time, 12.8);
  EXPECT_LT(r.time, 16.0);
  EXPECT_LT(r.meanError, 0.1);
  const double plainTime = r.time;
  unsigned stopsOrReplans = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const auto people =
        NavigationScenario::people(NavigationScenario::Kind::PersonOnPath, sim, seed);
    ASSERT_EQ(people.size(), 1u);
    r = sim.run(people, seed);
    EXPECT_TRUE(r.reachedGoal) << seed;
    EXPECT_EQ(r.collisions, 0u) << seed;
    EXPECT_GT(minClearance(r, people, 0.15), 0.0) << seed;
    EXPECT_EQ(r.needlessStops, 0u) << seed;
    stopsOrReplans += r.stops + r.replans;
    EXPECT_GE(r.time, plainTime - 0.5) << seed;
  }
  EXPECT_GT(stopsOrReplans, 0u);  // the person was met
}

namespace {

/** The corridor scene with the sensor model learnt once for all tests of the suite. */
class CorridorLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    sim_ = new NavigationSimulation(
        NavigationSetup::read(kDemos + "scenes/curtain_corridor_map.yaml"), {}, fastSettings());
    sim_->learnModels(8, 1);
  }
  static void TearDownTestSuite() {
    delete sim_;
    sim_ = nullptr;
  }
  static NavigationSimulation* sim_;
};
NavigationSimulation* CorridorLoop::sim_ = nullptr;

}  // namespace

TEST_F(CorridorLoop, CurtainRunsReachTheGoalWithoutStopping) {
  for (std::uint32_t seed : {2u, 3u}) {
    const auto r = sim_->run({}, seed);
    EXPECT_TRUE(r.reachedGoal) << seed;
    EXPECT_EQ(r.stops, 0u) << seed;
    EXPECT_EQ(r.replans, 0u) << seed;
    // The curtain was seen and recognised: most of its beams classified deformable.
    EXPECT_GT(r.deformableBeams, 1000u) << seed;
    EXPECT_GT(static_cast<double>(r.deformableHits) / r.deformableBeams, 0.95) << seed;
    // Leaving the curtain's beams out keeps the localisation within 0.1 m near it.
    EXPECT_LT(r.curtainMaxError, 0.1) << seed;
  }
}

TEST_F(CorridorLoop, APersonBehindTheCurtainIsStoppedForAndNeverTouched) {
  unsigned stops = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const auto people =
        NavigationScenario::people(NavigationScenario::Kind::PersonBehindCurtain, *sim_, seed);
    ASSERT_EQ(people.size(), 1u);
    const auto r = sim_->run(people, seed);
    EXPECT_EQ(r.collisions, 0u) << seed;
    EXPECT_GT(minClearance(r, people, 0.15), 0.0) << seed;
    EXPECT_EQ(r.needlessStops, 0u) << seed;
    EXPECT_TRUE(r.reachedGoal) << seed;  // the person walks on or away
    stops += r.stops;
  }
  EXPECT_GT(stops, 0u);
}

TEST(NavigationScenario, NamesRoundTrip) {
  for (auto k : NavigationScenario::all())
    EXPECT_EQ(NavigationScenario::fromName(NavigationScenario::name(k)), k);
  try {
    NavigationScenario::fromName("crowd");
    ADD_FAILURE() << "unknown scenario accepted";
  } catch (const NavigationError& e) {
    EXPECT_NE(std::string(e.what()).find("person-on-path"), std::string::npos);
  }
}
