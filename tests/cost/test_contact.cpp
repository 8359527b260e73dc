// Robot-object contact simulation: zero cost on a miss, monotonic in depth and stiffness,
// symmetric, convergent in the step length; spatial hash and push-out against brute force;
// polyline paths: a two-point path is simulate() exactly, corners carry the object's state,
// stepPoints() gives the robot position of every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ContactResultCheck.h"
#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/SpatialHash.h"

namespace ompl_deform::cost {
namespace {

DeformableObjectConstPtr cube(double scaleE = 1.0) {
  auto obj = ObjectLibrary::make("foam_cube");
  obj.material.youngsModulus *= scaleE;
  return std::make_shared<DeformableObject>(std::move(obj));
}

double top(const DeformableObject& o) { return o.mesh.bounds().second.z(); }

// Sphere robot sweeping along +y over the cube at depth d below its top face.
double sweepCost(const ContactSimulator& sim, double depth, double x = 0.0) {
  const double r = sim.robot().boundingRadius();
  const double z = top(sim.object()) + r - depth;
  return sim.simulate({x, -0.3, z}, {x, 0.3, z}).cost;
}

TEST(Contact, MissingTrajectoryCostsExactlyZero) {
  ContactSimulator sim(cube(), RobotShape::sphere(0.04));
  // Far away, and close enough to pass the bounding-box pre-check but above the top face.
  EXPECT_FALSE(sim.mayTouch({1, -1, 1}, {1, 1, 1}));
  EXPECT_EQ(sim.simulate({1, -1, 1}, {1, 1, 1}).cost, 0.0);
  EXPECT_EQ(sweepCost(sim, -0.005), 0.0);
  EXPECT_GT(sweepCost(sim, 0.02), 0.0);
}

TEST(Contact, CostGrowsWithPenetrationDepthAndStiffness) {
  ContactSimulator soft(cube(), RobotShape::sphere(0.04)),
      stiff(cube(3.0), RobotShape::sphere(0.04));
  double prev = 0;
  for (double d : {0.01, 0.02, 0.04}) {
    const double c = sweepCost(soft, d);
    EXPECT_GT(c, prev) << "depth " << d;
    prev = c;
  }
  EXPECT_GT(sweepCost(stiff, 0.02), 2.0 * sweepCost(soft, 0.02));
}

TEST(Contact, MirrorSymmetricTrajectoriesCostTheSame) {
  ContactSimulator sim(cube(), RobotShape::sphere(0.04));
  const double left = sweepCost(sim, 0.03, -0.04), right = sweepCost(sim, 0.03, 0.04);
  ASSERT_GT(left, 0);
  // The 5-tet split is not mirror symmetric, so agreement is up to discretisation error.
  EXPECT_NEAR(left, right, 0.1 * left);
  // Reversing the direction of a path through the centre plane is an exact mirror image
  // of the mesh only up to the same split; it must agree to the same tolerance.
  const double z = top(sim.object()) + 0.04 - 0.03;
  EXPECT_NEAR(sim.simulate({0, 0.3, z}, {0, -0.3, z}).cost,
              sim.simulate({0, -0.3, z}, {0, 0.3, z}).cost, 0.1 * left);
}

TEST(Contact, HalvingTheStepLengthChangesTheCostByLessThanThreePercent) {
  // Documented bound (ContactSettings::stepLength): from the 1 cm default down to 2.5 mm each
  // halving moves the normalised cost by less than 3 %.
  double prev = -1;
  for (double step : {0.01, 0.005, 0.0025}) {
    ContactSettings s;
    s.stepLength = step;
    ContactSimulator sim(cube(), RobotShape::sphere(0.04), s);
    const double c = sweepCost(sim, 0.03);
    if (prev > 0) {
      EXPECT_NEAR(c, prev, 0.03 * prev) << "step " << step;
    }
    prev = c;
  }
}

TEST(Contact, CurtainIsPushedByACylinderRobotAndRelaxes) {
  auto curtain = std::make_shared<DeformableObject>(ObjectLibrary::make("curtain"));
  const auto [lo, hi] = curtain->mesh.bounds();
  ContactSimulator sim(curtain, RobotShape::cylinder(0.15, lo.z() - 0.1, hi.z() - 0.3));
  std::vector<Eigen::VectorXd> frames;
  const auto r = sim.simulate({0, -0.6, 0}, {0, 0.6, 0}, &frames);
  EXPECT_GT(r.cost, 0);
  EXPECT_GT(r.contactSteps, 5);
  // No free node ends inside the robot at any step's end position (beyond solver tolerance).
  for (size_t k = 0; k < frames.size(); ++k) {
    const Eigen::Vector3d p(0, -0.6 + r.arcLength[k], 0);
    for (int i = 0; i < curtain->mesh.numNodes(); ++i) {
      Eigen::Vector3d local = frames[k].segment<3>(3 * i) - p;
      const Eigen::Vector3d before = local;
      if (sim.robot().pushOut(local)) {
        EXPECT_LT((local - before).norm(), 0.03) << "step " << k;
      }
    }
  }
  // Cumulative costs never decrease and the partial cost is the prefix sum.
  for (size_t k = 1; k < r.cumulativeCost.size(); ++k)
    EXPECT_GE(r.cumulativeCost[k], r.cumulativeCost[k - 1]);
  EXPECT_DOUBLE_EQ(r.costAt(1.2), r.cost);
  EXPECT_EQ(r.costAt(0.1), 0.0);
}

// Curtain pushed by the 2D data sets' default robot (cylinder of 0.15 m over its height).
ContactSimulator curtainSim(const ContactSettings& s = {}) {
  auto curtain = std::make_shared<DeformableObject>(ObjectLibrary::make("curtain"));
  const auto [lo, hi] = curtain->mesh.bounds();
  return ContactSimulator(curtain, RobotShape::cylinder(0.15, lo.z() - 0.15, hi.z() + 0.15), s);
}

// Largest distance between two nodes that share their rest (x, z): the slab's thickness.
double slabThickness(const DeformableObject& o, const Eigen::VectorXd& x) {
  const auto& rest = o.mesh.nodes();
  double t = 0;
  for (size_t i = 0; i < rest.size(); ++i)
    for (size_t j = i + 1; j < rest.size(); ++j)
      if (std::abs(rest[i].x() - rest[j].x()) < 1e-9 && std::abs(rest[i].z() - rest[j].z()) < 1e-9)
        t = std::max(t, (x.segment<3>(3 * i) - x.segment<3>(3 * j)).norm());
  return t;
}

TEST(Contact, SlidingContactPushesAThinSlabHitEdgeOnAsideWhole) {
  // The 2 cm curtain met edge-on (in its plane) or at 3 deg: with sliding contact the slab
  // keeps its thickness (it is pushed aside as a body); holding each node at its own closest
  // point splits the two faces around the robot (benchmarks/cost/contact_edge_on).
  ContactSettings held;
  held.response = ContactResponse::Held;
  const ContactSimulator sliding = curtainSim(), holding = curtainSim(held);
  std::vector<double> cost;
  for (double deg : {0.0, 3.0, 90.0}) {
    const double a = deg * M_PI / 180;
    const Eigen::Vector3d d(0.7 * std::cos(a), 0.7 * std::sin(a), 0);
    std::vector<Eigen::VectorXd> frames;
    cost.push_back(sliding.simulate(-d, d, &frames).cost);
    EXPECT_LT(slabThickness(sliding.object(), frames[frames.size() * 3 / 4]), 0.025) << deg;
    if (deg == 0.0) {
      frames.clear();
      holding.simulate(-d, d, &frames);
      EXPECT_GT(slabThickness(holding.object(), frames[frames.size() * 3 / 4]), 0.05);
    }
  }
  // Edge-on and 3 deg cost about the same; face-on, where the whole width bends, costs more.
  EXPECT_NEAR(cost[1], cost[0], 0.3 * cost[0]);
  EXPECT_GT(cost[2], 3 * cost[0]);
}

TEST(ContactPath, TwoPointPathIsSimulateBitwise) {
  const ContactSimulator curtain = curtainSim();
  const Eigen::Vector3d a(0.1, -0.6, 0), b(-0.05, 0.6, 0);
  const auto straight = curtain.simulate(a, b);
  ASSERT_GT(straight.cost, 0);
  expectSameResult(curtain.simulatePath({a, b}), straight);
  ContactSimulator cube(std::make_shared<DeformableObject>(ObjectLibrary::make("foam_cube")),
                        RobotShape::sphere(0.04));
  const double z = top(cube.object()) + 0.04 - 0.03;
  const Eigen::Vector3d c(0.02, -0.3, z), d(-0.01, 0.3, z);
  expectSameResult(cube.simulatePath({c, d}), cube.simulate(c, d));
  // A miss is all zeros either way.
  expectSameResult(curtain.simulatePath({{2, -1, 0}, {2, 1, 0}}),
                   curtain.simulate({2, -1, 0}, {2, 1, 0}));
  EXPECT_THROW(curtain.simulatePath({a}), CostError);
  EXPECT_THROW(curtain.simulatePath({a, Eigen::Vector3d(NAN, 0, 0)}), CostError);
}

// Push 0.25 m into the curtain, turn, drag sideways out of it.
const std::vector<Eigen::Vector3d> kCornerPath = {{0, -0.5, 0}, {0, 0.1, 0}, {0.8, 0.1, 0}};

TEST(ContactPath, CornerCarriesTheStateAndRestartingDiffers) {
  const ContactSimulator sim = curtainSim();
  const auto path = sim.simulatePath(kCornerPath);
  const double restarted = sim.simulate(kCornerPath[0], kCornerPath[1]).cost +
                           sim.simulate(kCornerPath[1], kCornerPath[2]).cost;
  ASSERT_GT(path.cost, 0);
  std::printf("corner path %.6g J, restarted at the corner %.6g J\n", path.cost, restarted);
  // Restarting puts the rest curtain inside the robot at the corner: a different motion.
  EXPECT_GT(std::abs(path.cost - restarted), 0.05 * path.cost);
  // The first leg's steps are the straight simulation's as long as the corner is not
  // reached (same step grid when the legs are whole multiples of the step).
  const auto first = sim.simulate(kCornerPath[0], kCornerPath[1]);
  for (size_t k = 0; k + 1 < first.cumulativeCost.size(); ++k)
    EXPECT_NEAR(path.cumulativeCost[k], first.cumulativeCost[k],
                1e-9 * (1 + first.cumulativeCost[k]))
        << "step " << k;
  for (size_t k = 1; k < path.cumulativeCost.size(); ++k)
    EXPECT_GE(path.cumulativeCost[k], path.cumulativeCost[k - 1]);
  EXPECT_NEAR(path.arcLength.back(), 1.4, 1e-12);
}

TEST(ContactPath, CornerPathCostConvergesWhenTheStepHalves) {
  std::vector<double> costs;
  for (double step : {0.02, 0.01, 0.005}) {
    ContactSettings s;
    s.stepLength = step;
    costs.push_back(curtainSim(s).simulatePath(kCornerPath).cost);
    std::printf("step %.4f m: corner path cost %.6g J\n", step, costs.back());
  }
  const double d1 = std::abs(costs[1] - costs[0]), d2 = std::abs(costs[2] - costs[1]);
  // Documented bound of ContactSettings::stepLength for straight motions, met by paths too.
  EXPECT_LT(d2, 0.03 * costs[2]);
  EXPECT_LT(d2, d1 + 0.01 * costs[2]);
}

TEST(ContactPath, CollinearMidpointChangesNothing) {
  // A vertex on the line at a whole number of steps: the same motion and step grid.
  const ContactSimulator sim = curtainSim();
  const Eigen::Vector3d a(0, -0.5, 0), m(0, 0.1, 0), b(0, 0.5, 0);
  const double straight = sim.simulate(a, b).cost, split = sim.simulatePath({a, m, b}).cost;
  ASSERT_GT(straight, 0);
  EXPECT_NEAR(split, straight, 1e-6 * straight);
}

TEST(ContactPath, StepPointsAreTheConfigurationsOfTheSteps) {
  const ContactSimulator sim = curtainSim();
  // 1.4 m at 1 cm: 140 equal steps along the polyline, the last at its end.
  const auto at = sim.stepPoints(kCornerPath);
  const auto path = sim.simulatePath(kCornerPath);
  ASSERT_EQ(at.size(), path.arcLength.size());
  ASSERT_EQ(at.size(), 140u);
  for (size_t k = 0; k < at.size(); ++k) {
    const double t = path.arcLength[k];  // arc length after step k
    const Eigen::Vector3d expected =
        t <= 0.6 ? Eigen::Vector3d(0, -0.5 + t, 0) : Eigen::Vector3d(t - 0.6, 0.1, 0);
    EXPECT_LT((at[k] - expected).norm(), 1e-12) << "step " << k;
  }
  // A straight line: a + (b - a) k / n, with a step count rounded up.
  const Eigen::Vector3d a(0.1, -0.6, 0), b(-0.05, 0.6, 0);
  const auto line = sim.stepPoints({a, b});
  const size_t n = static_cast<size_t>(std::ceil((b - a).norm() / 0.01));
  ASSERT_EQ(line.size(), n);
  EXPECT_LT((line.back() - b).norm(), 1e-15);
  EXPECT_LT((line[0] - (a + (b - a) / static_cast<double>(n))).norm(), 1e-15);
  EXPECT_THROW(sim.stepPoints({a}), CostError);
}

TEST(SpatialHash, BoxQueriesMatchBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd pts(3 * 2000);
  for (int i = 0; i < pts.size(); ++i) pts[i] = u(rng);
  SpatialHash hash(0.1, 997);
  hash.build(pts);
  for (int q = 0; q < 200; ++q) {
    Eigen::Vector3d c(u(rng), u(rng), u(rng)),
        h = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseAbs();
    if (q % 50 == 0) h *= 10;  // covers more cells than buckets
    std::vector<int> got, want;
    hash.query(c - h, c + h, got);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d p = pts.segment<3>(3 * i);
      if (((p - c).cwiseAbs().array() <= h.array()).all()) want.push_back(i);
    }
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
  }
}

TEST(RobotShape, PushOutLandsOnTheSurfaceAndParsesSpecs) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (const auto& shape : {RobotShape::sphere(0.3), RobotShape::cylinder(0.2, -0.4, 0.3),
                            RobotShape::box({0.3, 0.2, 0.1})}) {
    EXPECT_EQ(RobotShape::parse(shape.toString()).toString(), shape.toString());
    for (int t = 0; t < 500; ++t) {
      Eigen::Vector3d p(u(rng), u(rng), u(rng)), q = p;
      if (!shape.pushOut(q)) {
        EXPECT_EQ(q, p);
        continue;
      }
      // On the surface: a tiny step outward leaves the body, a tiny step inward is inside.
      Eigen::Vector3d out = p + (q - p) * 1.001, in = p + (q - p) * 0.999;
      EXPECT_FALSE(shape.pushOut(out));
      EXPECT_TRUE(shape.pushOut(in));
      EXPECT_LE((q - p).norm(), shape.boundingRadius() + 1e-12);
      // The normal is the outward unit normal there: the push runs along it.
      Eigen::Vector3d n, r = p;
      ASSERT_TRUE(shape.pushOut(r, &n));
      EXPECT_EQ(r, q);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      EXPECT_NEAR((q - p).dot(n), (q - p).norm(), 1e-12);
      Eigen::Vector3d outside = q + 1e-6 * n, inside = q - 1e-6 * n;
      EXPECT_FALSE(shape.pushOut(outside));
      EXPECT_TRUE(shape.pushOut(inside));
    }
  }
  EXPECT_THROW(RobotShape::parse("cone:1"), CostError);
  EXPECT_THROW(RobotShape::parse("sphere:-1"), CostError);
}

}  // namespace
}  // namespace ompl_deform::cost
