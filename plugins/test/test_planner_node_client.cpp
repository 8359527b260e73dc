// Client of a live ompl_deform_planner node (started by run_node_test.sh with a ROS master on
// the loopback): alpha 0.2 and 0.8 on one roadmap take different routes through the curtain
// corridor, the published paths are collision free (checked with the planning module's
// validity checker and motion validator) and their published deformation is the path's own;
// bad requests get an empty path and a reason, and the node keeps serving; bad maps on ~map
// are rejected with a reason, a good one rebuilds the roadmap with its obstacles.
#include <gtest/gtest.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>

#include <ompl_deform/planning/SceneSetup.h>

namespace ob = ompl::base;
namespace odp = ompl_deform::planning;

namespace {

const std::string kNode = "/ompl_deform_planner";

/** Latest messages of the node's latched topics, with counts. */
struct Topics {
  std::mutex mutex;
  nav_msgs::Path path;
  double cost = 0;
  std::string status;
  int paths = 0, costs = 0, statuses = 0;
};
Topics topics;
ros::Publisher mapPublisher;

struct Answer {
  nav_msgs::Path path;
  double cost = 0;
  std::string status;
};

geometry_msgs::PoseStamped pose(double x, double y, const std::string& frame = "map") {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = frame;
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.orientation.z = std::sin(M_PI / 4);
  p.pose.orientation.w = std::cos(M_PI / 4);
  return p;
}

/** Call make_plan and wait for the publications of this call. */
Answer call(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal) {
  int paths, costs, statuses;
  {
    std::lock_guard<std::mutex> lock(topics.mutex);
    paths = topics.paths, costs = topics.costs, statuses = topics.statuses;
  }
  nav_msgs::GetPlan srv;
  srv.request.start = start;
  srv.request.goal = goal;
  EXPECT_TRUE(ros::service::call(kNode + "/make_plan", srv));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10);
  Answer a;
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(topics.mutex);
      if (topics.paths > paths && topics.costs > costs && topics.statuses > statuses) {
        EXPECT_EQ(topics.path.poses.size(), srv.response.plan.poses.size());
        a.path = srv.response.plan;
        a.cost = topics.cost;
        a.status = topics.status;
        return a;
      }
    }
    ros::WallDuration(0.01).sleep();
  }
  ADD_FAILURE() << "no publications after the call";
  return a;
}

/** Publish \p map on the node's ~map and return the status the node publishes for it. */
std::string sendMap(const nav_msgs::OccupancyGrid& map) {
  int statuses;
  {
    std::lock_guard<std::mutex> lock(topics.mutex);
    statuses = topics.statuses;
  }
  mapPublisher.publish(map);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(topics.mutex);
      if (topics.statuses > statuses) return topics.status;
    }
    ros::WallDuration(0.01).sleep();
  }
  ADD_FAILURE() << "no status after the map";
  return "";
}

/** A 40 x 30 map of 0.1 m cells over the corridor, occupied in [2.0, 2.9] x [0.3, 0.5]. */
nav_msgs::OccupancyGrid corridorMap() {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.width = 40;
  m.info.height = 30;
  m.info.resolution = 0.1;
  m.info.origin.orientation.w = 1;
  m.data.assign(40 * 30, 0);
  for (int row : {3, 4})
    for (int col = 20; col <= 28; ++col) m.data[row * 40 + col] = 100;
  return m;
}

/** x where the path crosses the wall's line y = 1.5 (NaN if it does not). */
double crossingX(const nav_msgs::Path& path) {
  for (std::size_t i = 0; i + 1 < path.poses.size(); ++i) {
    const auto& a = path.poses[i].pose.position;
    const auto& b = path.poses[i + 1].pose.position;
    if ((a.y - 1.5) * (b.y - 1.5) <= 0 && a.y != b.y)
      return a.x + (b.x - a.x) * (1.5 - a.y) / (b.y - a.y);
  }
  return std::nan("");
}

/** The node's scene, set up independently of the node. */
odp::SceneSetup& sceneSetup() {
  static std::unique_ptr<odp::SceneSetup> setup;
  if (!setup) {
    std::string scene;
    EXPECT_TRUE(ros::param::get(kNode + "/scene", scene));
    setup = std::make_unique<odp::SceneSetup>(odp::Scene::read(scene), odp::SetupOptions{});
  }
  return *setup;
}

/** States of \p path in the scene's space. */
std::vector<ob::ScopedState<>> states(const nav_msgs::Path& path) {
  const odp::SceneSetup& setup = sceneSetup();
  std::vector<ob::ScopedState<>> out;
  for (const auto& p : path.poses) {
    ob::ScopedState<> s(setup.space().space());
    const auto& q = p.pose.orientation;
    const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    setup.space().geometry()->setPosition(
        s.get(), Eigen::Vector3d(p.pose.position.x, p.pose.position.y, p.pose.position.z), yaw);
    out.push_back(s);
  }
  return out;
}

void expectCollisionFree(const nav_msgs::Path& path) {
  const auto& si = sceneSetup().simpleSetup()->getSpaceInformation();
  const auto s = states(path);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_TRUE(si->isValid(s[i].get())) << "state " << i;
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    EXPECT_TRUE(si->checkMotion(s[i].get(), s[i + 1].get())) << "motion " << i;
}

double predictedDeformation(const nav_msgs::Path& path) {
  const auto s = states(path);
  std::vector<const ob::State*> raw;
  for (const auto& x : s) raw.push_back(x.get());
  return sceneSetup().evaluator(false).evaluate(raw, *sceneSetup().space().space()).predicted.mean;
}

double length(const nav_msgs::Path& path) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < path.poses.size(); ++i)
    l += std::hypot(path.poses[i + 1].pose.position.x - path.poses[i].pose.position.x,
                    path.poses[i + 1].pose.position.y - path.poses[i].pose.position.y);
  return l;
}

}  // namespace

TEST(PlannerNode, AlphaFlipsTheRouteOnOneRoadmap) {
  ASSERT_TRUE(ros::service::waitForService(kNode + "/make_plan", ros::Duration(40)));
  Answer a[2];
  const double alphas[2] = {0.2, 0.8};
  for (int i = 0; i < 2; ++i) {
    ros::param::set(kNode + "/alpha", alphas[i]);
    a[i] = call(pose(1.4, 0.4), pose(1.4, 2.6));
    ASSERT_GE(a[i].path.poses.size(), 2u) << a[i].status;
    EXPECT_EQ(a[i].status.rfind("ok: ", 0), 0u) << a[i].status;
    EXPECT_EQ(a[i].path.header.frame_id, "map");
    expectCollisionFree(a[i].path);
    // The published cost is the GP's prediction for the published path.
    EXPECT_NEAR(a[i].cost, predictedDeformation(a[i].path), 1e-6 * (1 + a[i].cost));
  }
  // alpha 0.2: through the middle of the left curtain (it spans x = 0.9 .. 1.9); alpha 0.8:
  // around it, at a curtain's free edge (0.9, 1.9, 2.1 or 3.1), where pushing it aside is
  // cheap: a longer path with far less deformation.
  const double x02 = crossingX(a[0].path), x08 = crossingX(a[1].path);
  EXPECT_NEAR(x02, 1.4, 0.2) << "alpha 0.2 crosses the wall line at x = " << x02;
  double edgeDistance = 1e9;
  for (double edge : {0.9, 1.9, 2.1, 3.1})
    edgeDistance = std::min(edgeDistance, std::abs(x08 - edge));
  EXPECT_LT(edgeDistance, 0.2) << "alpha 0.8 crosses the wall line at x = " << x08;
  EXPECT_GT(std::abs(x08 - x02), 0.25);
  std::cout << "alpha 0.2: crosses at x = " << x02 << ", " << length(a[0].path) << " m, "
            << a[0].cost << " J; alpha 0.8: crosses at x = " << x08 << ", " << length(a[1].path)
            << " m, " << a[1].cost << " J\n";
  EXPECT_LT(a[1].cost, 0.5 * a[0].cost);
  EXPECT_GT(length(a[1].path), length(a[0].path));
  int builds = 0;
  ASSERT_TRUE(ros::param::get(kNode + "/roadmap_builds", builds));
  EXPECT_EQ(builds, 1);
  ros::param::set(kNode + "/alpha", 0.5);
}

TEST(PlannerNode, BadRequestsGetAnEmptyPathAndAReason) {
  ASSERT_TRUE(ros::service::waitForService(kNode + "/make_plan", ros::Duration(40)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  geometry_msgs::PoseStamped zeroQuaternion = pose(1.4, 0.4);
  zeroQuaternion.pose.orientation.z = zeroQuaternion.pose.orientation.w = 0;
  geometry_msgs::PoseStamped nanOrientation = pose(1.4, 0.4);
  nanOrientation.pose.orientation.x = nan;
  const struct {
    geometry_msgs::PoseStamped start, goal;
    const char* reason;
  } cases[] = {
      {pose(nan, 0.4), pose(1.4, 2.6), "start pose is not finite"},
      {pose(1.4, 0.4), pose(1.4, nan), "goal pose is not finite"},
      {nanOrientation, pose(1.4, 2.6), "start pose is not finite"},
      {zeroQuaternion, pose(1.4, 2.6), "zero quaternion"},
      {pose(1.4, 0.4), pose(1.4, 7.0), "outside the bounds"},
      {pose(0.45, 1.5), pose(1.4, 2.6), "in collision"},
      {pose(1.4, 0.4, "odom"), pose(1.4, 2.6), "unknown frame 'odom'"},
  };
  for (const auto& c : cases) {
    const Answer a = call(c.start, c.goal);
    EXPECT_TRUE(a.path.poses.empty()) << c.reason;
    EXPECT_EQ(a.status.rfind("failed: ", 0), 0u) << a.status;
    EXPECT_NE(a.status.find(c.reason), std::string::npos) << a.status;
    EXPECT_TRUE(std::isnan(a.cost));
  }
  ros::param::set(kNode + "/alpha", 3.0);
  Answer a = call(pose(1.4, 0.4), pose(1.4, 2.6));
  EXPECT_TRUE(a.path.poses.empty());
  EXPECT_NE(a.status.find("alpha must be in [0, 1]"), std::string::npos) << a.status;
  ros::param::set(kNode + "/alpha", "high");
  a = call(pose(1.4, 0.4), pose(1.4, 2.6));
  EXPECT_TRUE(a.path.poses.empty());
  EXPECT_NE(a.status.find("~alpha is not a number"), std::string::npos) << a.status;
  // Still serving: a good request succeeds.
  ros::param::set(kNode + "/alpha", 0.5);
  a = call(pose(1.4, 0.4), pose(1.4, 2.6));
  EXPECT_GE(a.path.poses.size(), 2u) << a.status;
}

TEST(PlannerNode, MapsAreCheckedAndAGoodOneRebuildsTheRoadmap) {
  ASSERT_TRUE(ros::service::waitForService(kNode + "/make_plan", ros::Duration(40)));
  nav_msgs::OccupancyGrid bad = corridorMap();
  bad.data.resize(50);
  std::string status = sendMap(bad);
  EXPECT_NE(status.find("failed: map: 40 x 30 cells but 50 values"), std::string::npos) << status;
  bad = corridorMap();
  bad.info.resolution = std::numeric_limits<float>::quiet_NaN();
  status = sendMap(bad);
  EXPECT_NE(status.find("failed: map: resolution"), std::string::npos) << status;
  bad = corridorMap();
  bad.header.frame_id = "odom";
  status = sendMap(bad);
  EXPECT_NE(status.find("failed: map: unknown frame 'odom'"), std::string::npos) << status;
  int builds = 0;
  ASSERT_TRUE(ros::param::get(kNode + "/roadmap_builds", builds));
  EXPECT_EQ(builds, 1);
  // Before the map (2.45, 0.4) is free; after it, inside the mapped box.
  EXPECT_GE(call(pose(2.45, 0.4), pose(1.4, 2.6)).path.poses.size(), 2u);
  status = sendMap(corridorMap());
  EXPECT_EQ(status, "ok: map of 40 x 30 cells");
  ASSERT_TRUE(ros::param::get(kNode + "/roadmap_builds", builds));
  EXPECT_EQ(builds, 2);
  const Answer a = call(pose(2.45, 0.4), pose(1.4, 2.6));
  EXPECT_TRUE(a.path.poses.empty());
  EXPECT_NE(a.status.find("in collision"), std::string::npos) << a.status;
  EXPECT_GE(call(pose(1.4, 0.4), pose(1.4, 2.6)).path.poses.size(), 2u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "planner_node_client", ros::init_options::AnonymousName);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ros::NodeHandle nh;
  auto onPath = [](const nav_msgs::Path::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(topics.mutex);
    topics.path = *m;
    ++topics.paths;
  };
  auto onCost = [](const std_msgs::Float64::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(topics.mutex);
    topics.cost = m->data;
    ++topics.costs;
  };
  auto onStatus = [](const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(topics.mutex);
    topics.status = m->data;
    ++topics.statuses;
  };
  ros::Subscriber s1 = nh.subscribe<nav_msgs::Path>(kNode + "/plan", 10, +onPath);
  ros::Subscriber s2 = nh.subscribe<std_msgs::Float64>(kNode + "/deformation_cost", 10, +onCost);
  ros::Subscriber s3 = nh.subscribe<std_msgs::String>(kNode + "/status", 10, +onStatus);
  mapPublisher = nh.advertise<nav_msgs::OccupancyGrid>(kNode + "/map", 1, true);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  mapPublisher.shutdown();
  ros::shutdown();
  return rc;
}
