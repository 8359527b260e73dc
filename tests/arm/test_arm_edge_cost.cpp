// Eq. 6.3 for arm edges against a brute-force evaluation: joint values interpolated linearly,
// body points from the model's own link poses, every body point and every piece costed.
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "ArmTestPaths.h"
#include "ompl_deform/arm/ArmGeometry.h"
#include "ompl_deform/planning/DeformationCostObjective.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PathEvaluator.h"

namespace ob = ompl::base;
using ompl_deform::arm::ArmGeometry;
using ompl_deform::arm::RobotModel;
using ompl_deform::planning::DeformationCostFunction;
using ompl_deform::planning::DeformationCostFunctionPtr;
using ompl_deform::planning::DeformationCostObjective;

namespace {

// A ball object: cost = length of the segment inside the ball times a direction-dependent
// factor (so forward and reverse differ), variance proportional to that length.
class BallCost : public DeformationCostFunction {
 public:
  BallCost(const Eigen::Vector3d& centre, double radius)
      : DeformationCostFunction("ball", radius, 3,
                                Eigen::Isometry3d(Eigen::Translation3d(centre))) {}
  ompl_deform::gp::Prediction segmentCost(const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) const override {
    const Eigen::Vector3d c = pose().translation();
    double inside = 0;
    const int n = 200;  // midpoint rule on the segment
    for (int i = 0; i < n; ++i)
      if ((a + (b - a) * (i + 0.5) / n - c).norm() < radius()) inside += 1.0 / n;
    const double len = inside * (b - a).norm();
    const double dir = (b - a).norm() > 0 ? (b - a).normalized().x() : 0;
    return {len * (1.0 + 0.5 * dir), 0.01 * len + 0.001 * len * len};
  }
};

struct Parts {
  double mean = 0, stddev = 0, variance = 0;
};

// The shipped arm, its configuration space and space information (no validity checker).
std::tuple<std::shared_ptr<const RobotModel>, ob::StateSpacePtr, ob::SpaceInformationPtr>
arm7Space() {
  auto model = std::make_shared<const RobotModel>(
      RobotModel::readFile(ompl_deform::arm::test::arm7Path(), "base_link", "tcp"));
  auto space = ArmGeometry::makeStateSpace(*model);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return {model, space, si};
}

}  // namespace

TEST(ArmEdgeCost, MaxOverBodyPointsEqualsBruteForce) {
  std::shared_ptr<const RobotModel> model;  // (lambdas below may not capture structured bindings)
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::tie(model, space, si) = arm7Space();
  ompl_deform::arm::BodyPointOptions opt;
  opt.spacing = 0.08;
  const auto geometry =
      std::make_shared<const ArmGeometry>(model, space.get(), Eigen::Isometry3d::Identity(), opt);
  const std::vector<DeformationCostFunctionPtr> objects{
      std::make_shared<BallCost>(Eigen::Vector3d(0.5, 0.1, 0.7), 0.35),
      std::make_shared<BallCost>(Eigen::Vector3d(-0.3, -0.4, 0.9), 0.3)};
  DeformationCostObjective obj(si, objects, 0.5, geometry);
  obj.setObjectWeight(1, 2.0);
  obj.setRiskFactor(1.5);

  std::mt19937 rng(63);
  const int m = geometry->numBodyPoints();
  ASSERT_GT(m, 20);
  std::vector<Eigen::Isometry3d> links(model->numLinks());
  int costed = 0;
  for (int pieces : {1, 4}) {
    obj.setEdgePieces(pieces);
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<double> qa(7), qb(7);
      for (int v = 0; v < 7; ++v) {
        std::uniform_real_distribution<double> u(model->variableJoint(v).lower,
                                                 model->variableJoint(v).upper);
        qa[v] = u(rng);
        qb[v] = std::clamp(qa[v] + 0.6 * (u(rng) - qa[v]), model->variableJoint(v).lower,
                           model->variableJoint(v).upper);
      }
      ob::ScopedState<> a(space), b(space);
      geometry->setConfiguration(a.get(), qa.data());
      geometry->setConfiguration(b.get(), qb.data());

      // Brute force: body point p at configuration k, per point the sum over pieces.
      std::vector<std::vector<Eigen::Vector3d>> at(pieces + 1, std::vector<Eigen::Vector3d>(m));
      for (int k = 0; k <= pieces; ++k) {
        std::vector<double> q(7);
        for (int v = 0; v < 7; ++v) q[v] = qa[v] + (qb[v] - qa[v]) * k / pieces;
        model->linkPoses(q.data(), links.data());
        for (int p = 0; p < m; ++p) {
          const auto& def = geometry->bodyPointDefinitions()[p];
          at[k][p] = links[def.link] * def.local;
        }
      }
      Parts best, bestRev;
      for (int p = 0; p < m; ++p) {
        Parts f, r;
        for (int k = 0; k < pieces; ++k)
          for (std::size_t o = 0; o < objects.size(); ++o) {
            const double w = o == 1 ? 2.0 : 1.0;
            const auto pf = objects[o]->segmentCost(at[k][p], at[k + 1][p]);
            const auto pr = objects[o]->segmentCost(at[pieces - k][p], at[pieces - k - 1][p]);
            f.mean += w * pf.mean;
            f.stddev += w * std::sqrt(pf.variance);
            f.variance += w * w * pf.variance;
            r.mean += w * pr.mean;
            r.stddev += w * std::sqrt(pr.variance);
            r.variance += w * w * pr.variance;
          }
        if (p == 0 || f.mean > best.mean) best = f;
        if (p == 0 || r.mean > bestRev.mean) bestRev = r;
      }
      DeformationCostObjective::DeformationParts fwd, rev;
      obj.edgeParts(a.get(), b.get(), fwd, rev);
      EXPECT_NEAR(fwd.mean, best.mean, 1e-9);
      EXPECT_NEAR(fwd.stddev, best.stddev, 1e-9);
      EXPECT_NEAR(fwd.variance, best.variance, 1e-9);
      EXPECT_NEAR(rev.mean, bestRev.mean, 1e-9);
      EXPECT_NEAR(rev.variance, bestRev.variance, 1e-9);
      const double priced = std::max(0.0, best.mean + 1.5 * best.stddev);
      EXPECT_NEAR(obj.deformationCost(a.get(), b.get()), priced, 1e-9);
      EXPECT_NEAR(obj.deformationPrediction(a.get(), b.get()).variance, best.variance, 1e-9);
      EXPECT_NEAR(obj.motionCost(a.get(), b.get()).value(),
                  0.5 * priced + 0.5 * si->distance(a.get(), b.get()), 1e-9);
      costed += best.mean > 0;
    }
  }
  EXPECT_GT(costed, 10);  // the balls are in reach: many edges are costed
}

TEST(ArmEdgeCost, OnePieceOfTheEndEffectorIsTheChordCost) {
  std::shared_ptr<const RobotModel> model;  // (lambdas below may not capture structured bindings)
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::tie(model, space, si) = arm7Space();
  ompl_deform::arm::BodyPointOptions opt;
  opt.alongShapes = false;
  const auto geometry =
      std::make_shared<const ArmGeometry>(model, space.get(), Eigen::Isometry3d::Identity(), opt);
  const auto ball = std::make_shared<BallCost>(Eigen::Vector3d(0.4, 0, 0.9), 0.4);
  DeformationCostObjective obj(si, {ball}, 1.0, geometry);
  const std::vector<double> qa{0, 0.3, 0, -0.5, 0, 0.2, 0}, qb{0.4, 0.9, 0.1, -1.2, 0, 0.6, 0};
  ob::ScopedState<> a(space), b(space);
  geometry->setConfiguration(a.get(), qa.data());
  geometry->setConfiguration(b.get(), qb.data());
  const Eigen::Vector3d pa = model->tipPose(qa.data()).translation(),
                        pb = model->tipPose(qb.data()).translation();
  const double chord = ball->segmentCost(pa, pb).mean;
  ASSERT_GT(chord, 0);
  EXPECT_NEAR(obj.deformationCost(a.get(), b.get()), chord, 1e-12);
  EXPECT_THROW(obj.setEdgePieces(0), std::runtime_error);
}

// DeformationPRMstar on the arm: its cached two-direction costs are the objective's Eq. 6.3
// parts, alpha re-combines them, and moving an object re-costs what it touches.
TEST(ArmEdgeCost, DeformationPrmStarCachesTheArmEdgeCosts) {
  std::shared_ptr<const RobotModel> model;  // (lambdas below may not capture structured bindings)
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::tie(model, space, si) = arm7Space();
  ompl_deform::arm::BodyPointOptions opt;
  opt.spacing = 0.15;
  const auto geometry =
      std::make_shared<const ArmGeometry>(model, space.get(), Eigen::Isometry3d::Identity(), opt);
  si->setStateValidityChecker([g = geometry](const ob::State* s) { return !g->selfCollides(s); });
  si->setup();
  auto ball = std::make_shared<BallCost>(Eigen::Vector3d(0.5, 0.1, 0.7), 0.35);
  auto obj = std::make_shared<DeformationCostObjective>(
      si, std::vector<DeformationCostFunctionPtr>{ball}, 0.5, geometry);
  obj->setEdgePieces(3);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  const std::vector<double> qs(7, 0.0), qg{1.0, 0.8, 0, -0.9, 0, 0.5, 0};
  geometry->setConfiguration(start.get(), qs.data());
  geometry->setConfiguration(goal.get(), qg.data());
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(obj);
  auto planner = std::make_shared<ompl_deform::planning::DeformationPRMstar>(si);
  planner->setThreads(1);
  planner->setMaxNearestNeighbors(8);
  planner->setProblemDefinition(pdef);
  planner->setup();
  planner->growRoadmap(80);

  const auto check = [&](double alpha) {
    int touched = 0;
    const auto edges = planner->edgeCosts();
    EXPECT_GT(edges.size(), 100u);
    for (const auto& e : edges) {
      const ob::State* u = planner->milestoneState(e.u);
      const ob::State* v = planner->milestoneState(e.v);
      DeformationCostObjective::DeformationParts f, r;
      obj->edgeParts(u, v, f, r);
      EXPECT_TRUE(e.costed);
      EXPECT_EQ(e.deformationMean, f.mean);
      EXPECT_EQ(e.deformationStddev, f.stddev);
      EXPECT_EQ(e.deformationMeanReverse, r.mean);
      EXPECT_DOUBLE_EQ(e.weight, alpha * std::max(0.0, f.mean) + (1 - alpha) * e.travel);
      EXPECT_DOUBLE_EQ(e.travel, si->distance(u, v));
      touched += f.mean > 0;
    }
    return touched;
  };
  EXPECT_GT(check(0.5), 5);
  planner->setAlpha(0.2);
  check(0.2);
  const Eigen::Isometry3d oldPose = ball->pose();
  ball->setPose(Eigen::Isometry3d(Eigen::Translation3d(-0.4, 0.3, 0.8)));
  EXPECT_GT(planner->objectMoved(0, oldPose), 0u);
  EXPECT_GT(check(0.2), 5);
  obj->setEdgePieces(1);  // other polylines: the next roadmap step re-costs every edge
  planner->growRoadmap(1);
  EXPECT_GT(check(0.2), 5);
}

// PathEvaluator prices an arm path as the objective charges it (Eq. 6.3 per segment, the same
// pieces, weights and risk factor), and its per-object predictions are those of the chosen body
// point.
TEST(ArmEdgeCost, PathEvaluatorPricesArmPathsAsTheObjective) {
  std::shared_ptr<const RobotModel> model;
  ob::StateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::tie(model, space, si) = arm7Space();
  ompl_deform::arm::BodyPointOptions opt;
  opt.spacing = 0.1;
  const auto geometry =
      std::make_shared<const ArmGeometry>(model, space.get(), Eigen::Isometry3d::Identity(), opt);
  const std::vector<DeformationCostFunctionPtr> objects{
      std::make_shared<BallCost>(Eigen::Vector3d(0.5, 0.1, 0.7), 0.35),
      std::make_shared<BallCost>(Eigen::Vector3d(-0.3, -0.4, 0.9), 0.3)};
  for (int pieces : {1, 3}) {
    DeformationCostObjective obj(si, objects, 0.5, geometry);
    obj.setObjectWeight(1, 2.0);
    obj.setRiskFactor(1.5);
    obj.setEdgePieces(pieces);
    ompl_deform::planning::PathPricing pricing;
    pricing.weights = {1.0, 2.0};
    pricing.riskFactor = 1.5;
    pricing.edgePieces = pieces;
    const ompl_deform::planning::PathEvaluator evaluator(geometry, objects, {}, pricing);
    std::mt19937 rng(7 + pieces);
    std::vector<ob::ScopedState<>> states;
    for (int i = 0; i < 8; ++i) {
      std::vector<double> q(7);
      for (int v = 0; v < 7; ++v)
        q[v] = std::uniform_real_distribution<double>(-1.2, 1.2)(rng) * (v % 2 ? 0.8 : 1.0);
      states.emplace_back(space);
      geometry->setConfiguration(states.back().get(), q.data());
    }
    std::vector<const ob::State*> raw;
    for (const auto& s : states) raw.push_back(s.get());
    double priced = 0, weightedMean = 0;
    for (std::size_t i = 1; i < raw.size(); ++i) {
      priced += obj.deformationCost(raw[i - 1], raw[i]);
      weightedMean += obj.edgeParts(raw[i - 1], raw[i]).mean;
    }
    const ompl_deform::planning::PathCost c = evaluator.evaluate(raw, *space);
    ASSERT_GT(priced, 0) << "the path must touch the balls";
    EXPECT_NEAR(c.pricedDeformation, priced, 1e-9 * priced);
    EXPECT_NEAR(c.objects[0].predicted.mean + 2.0 * c.objects[1].predicted.mean, weightedMean,
                1e-9 * weightedMean);
  }
}
