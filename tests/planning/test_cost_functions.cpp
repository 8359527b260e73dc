// Deformation cost functions (thesis 6.1.2, Eq. 6.2): the GP cost telescopes over pieces of a
// straight segment, is exactly 0 off the bounding circle, moves with the object's pose (2D and
// 3D); the simulated cost is the contact simulation of the chord and the data the GP learnt;
// GP and simulation agree on held-out chords to the measured tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "CurtainTestModel.h"
#include "common/ScratchFolder.h"
#include "ompl_deform/cost/TrajectorySampler.h"
#include "ompl_deform/planning/GpDeformationCost.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/SimulatedDeformationCost.h"

namespace ompl_deform::planning {
namespace {

using test::curtain;
using test::curtainModel;
using Vec = Eigen::Vector3d;

Eigen::Isometry3d planarPose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Vec::UnitZ()).toRotationMatrix();
  return T;
}

// Entry and exit of the line a -> b through the circle |xy| = r, by the quadratic formula
// (independent of TrajectoryParametrisation::intersect).
void circleChord(const Vec& a, const Vec& b, double r, Vec& s, Vec& e) {
  const Eigen::Vector2d p = a.head<2>(), d = (b - a).head<2>();
  const double A = d.squaredNorm(), B = 2 * p.dot(d), C = p.squaredNorm() - r * r;
  const double disc = std::sqrt(B * B - 4 * A * C);
  const double t0 = (-B - disc) / (2 * A), t1 = (-B + disc) / (2 * A);
  s = Vec((p + t0 * d).x(), (p + t0 * d).y(), 0);
  e = Vec((p + t1 * d).x(), (p + t1 * d).y(), 0);
}

TEST(GpDeformationCost, MatchesEquation62ByHand) {
  const auto f = GpDeformationCost::create(curtainModel(), "curtain");
  const double r = curtainModel()->radius();
  const cost::TrajectoryParametrisation param(2, r);
  const Vec a(0.05, -0.2, 0), b(-0.02, 0.3, 0);  // both inside the circle
  Vec s, e;
  circleChord(a, b, r, s, e);
  const double l1 = (b - s).norm(), l2 = (a - s).norm();
  const auto p1 = curtainModel()->predict(param.toInput(s, e, l1));
  const auto p2 = curtainModel()->predict(param.toInput(s, e, l2));
  const auto c = f->segmentCost(a, b);
  EXPECT_NEAR(c.mean, std::max(0.0, p1.mean - p2.mean), 1e-9 * (1 + p1.mean));
  EXPECT_NEAR(c.variance, p1.variance + p2.variance, 1e-9 * (p1.variance + p2.variance));
  // a outside: the second term is skipped.
  const Vec out(0.1, -1.5, 0);
  circleChord(out, b, r, s, e);
  const auto q1 = curtainModel()->predict(param.toInput(s, e, (b - s).norm()));
  const auto d = f->segmentCost(out, b);
  EXPECT_NEAR(d.mean, q1.mean, 1e-9 * (1 + q1.mean));
  EXPECT_NEAR(d.variance, q1.variance, 1e-9 * q1.variance);
  EXPECT_FALSE(f->evaluate(out, b).startEvaluated);
  EXPECT_EQ(f->radius(), r);
  EXPECT_EQ(f->dimension(), 2);
}

TEST(GpDeformationCost, SplittingASegmentTelescopes) {
  const auto f = GpDeformationCost::create(curtainModel(), "curtain");
  // Straight through the curtain, from outside to outside the circle.
  const Vec A(0.08, -1.0, 0), B(-0.04, 1.0, 0);
  const auto whole = f->evaluate(A, B);
  ASSERT_TRUE(whole.overlaps);
  ASSERT_GT(whole.atEnd.mean, 0);
  const double tol = 1e-9 * (1 + whole.atEnd.mean);
  for (int k : {2, 3, 7, 16}) {
    double unclamped = 0, clamped = 0;
    bool anyClamped = false;
    for (int i = 0; i < k; ++i) {
      const Vec a = A + (B - A) * (double(i) / k), b = A + (B - A) * (double(i + 1) / k);
      const auto ev = f->evaluate(a, b);
      if (!ev.overlaps) continue;
      unclamped += ev.unclampedMean();
      clamped += f->segmentCost(a, b).mean;
      anyClamped = anyClamped || ev.unclampedMean() < 0;
    }
    EXPECT_NEAR(unclamped, whole.unclampedMean(), tol) << k << " pieces";
    // Clamping at 0 only breaks the sum where the GP decreases along l.
    if (!anyClamped) {
      EXPECT_NEAR(clamped, f->segmentCost(A, B).mean, tol) << k << " pieces";
    }
  }
  // From the sphere entry point or any other outside point on the line: the same cost.
  Vec s, e;
  circleChord(A, B, f->radius(), s, e);
  const Vec farther = A - (B - A) * 0.7;
  EXPECT_NEAR(f->segmentCost(s, B).mean, f->segmentCost(A, B).mean, tol);
  EXPECT_NEAR(f->segmentCost(farther, B).mean, f->segmentCost(A, B).mean, tol);
  // Inside the circle, half way: the two halves add up.
  const Vec m = 0.5 * (A + B);
  EXPECT_NEAR(f->evaluate(A, m).unclampedMean() + f->evaluate(m, B).unclampedMean(),
              whole.unclampedMean(), tol);
}

TEST(GpDeformationCost, SegmentsMissingTheCircleCostExactlyZero) {
  const auto f = GpDeformationCost::create(curtainModel(), "curtain", planarPose(3, 1, 0, 0.4));
  const double r = f->radius();
  // Passes at 1.01 r from the centre; ends before the circle; lies beyond it; zero length.
  const std::vector<std::pair<Vec, Vec>> misses = {
      {{3 - 2, 1 + 1.01 * r, 0}, {3 + 2, 1 + 1.01 * r, 0}},
      {{3 - 3, 1, 0}, {3 - 1.01 * r, 1, 0}},
      {{3 + 1.01 * r, 1, 0}, {3 + 3, 1, 0}},
      {{3 + 0.1, 1, 0}, {3 + 0.1, 1, 0}}};
  for (const auto& [a, b] : misses) {
    const auto c = f->segmentCost(a, b);
    EXPECT_EQ(c.mean, 0.0);
    EXPECT_EQ(c.variance, 0.0);
  }
  EXPECT_FALSE(f->mayAffect(misses[0].first, misses[0].second));
  EXPECT_FALSE(f->mayAffect(misses[1].first, misses[1].second));
  EXPECT_TRUE(f->mayAffect({3, -2, 0}, {3, 4, 0}));
  EXPECT_GT(f->segmentCost({3, -2, 0}, {3, 4, 0}).variance, 0);
  // The 2D circle is a prism along z: height does not matter.
  EXPECT_EQ(f->segmentCost({3, -2, 0}, {3, 4, 0}).mean, f->segmentCost({3, -2, 5}, {3, 4, 5}).mean);
}

TEST(GpDeformationCost, MovingObjectAndSegmentTogetherKeepsTheCost) {
  const auto at0 = GpDeformationCost::create(curtainModel(), "c0");
  const Eigen::Isometry3d T = planarPose(1.7, -2.3, 0.0, 2.1);
  const auto atT = GpDeformationCost::create(curtainModel(), "cT", T);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  int hits = 0;
  for (int i = 0; i < 50; ++i) {
    const Vec a(u(rng), u(rng), 0), b(u(rng), u(rng), 0);
    const auto c0 = at0->segmentCost(a, b), cT = atT->segmentCost(T * a, T * b);
    EXPECT_NEAR(cT.mean, c0.mean, 1e-9 * (1 + c0.mean));
    EXPECT_NEAR(cT.variance, c0.variance, 1e-9 * (1 + c0.variance));
    hits += c0.mean > 0;
  }
  EXPECT_GT(hits, 10);
}

// Synthetic 3D model: a smooth cost of (theta_s, phi_s, theta_e, phi_e, l) on a 0.3 m sphere.
gp::CostModelPtr synthetic3d() {
  dataset::DataSet ds;
  ds.info.object = "synthetic";
  ds.info.dim = 3;
  ds.info.radius = 0.3;
  const int n = 300;
  ds.inputs.resize(n, 5);
  ds.costs.resize(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double ts = 2 * M_PI * u(rng), ps = M_PI * (u(rng) - 0.5), te = 2 * M_PI * u(rng),
                 pe = M_PI * (u(rng) - 0.5), l = 0.6 * u(rng);
    ds.inputs.row(i) << ts, ps, te, pe, l;
    ds.costs[i] = l * (2 + std::sin(ts) * std::cos(pe) + 0.5 * std::cos(te - ps));
    ds.trajectoryIds.push_back(i);
  }
  gp::CostModelOptions o;
  o.kernel = "se";
  o.neighbors = 30;
  o.train.restarts = 1;
  return gp::CostModel::fit(ds, o);
}

TEST(GpDeformationCost, MovingObjectAndSegmentTogetherKeepsTheCost3d) {
  const auto model = synthetic3d();
  ASSERT_EQ(model->dim(), 3);
  const auto at0 = GpDeformationCost::create(model, "s0");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.9, Vec(1, -2, 0.5).normalized()).toRotationMatrix();
  T.translation() = Vec(0.4, 1.1, -0.7);
  const auto atT = GpDeformationCost::create(model, "sT", T);
  EXPECT_EQ(atT->dimension(), 3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  int hits = 0;
  for (int i = 0; i < 50; ++i) {
    const Vec a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const auto c0 = at0->segmentCost(a, b), cT = atT->segmentCost(T * a, T * b);
    EXPECT_NEAR(cT.mean, c0.mean, 1e-8 * (1 + c0.mean));
    EXPECT_NEAR(cT.variance, c0.variance, 1e-8 * (1 + c0.variance));
    hits += c0.mean > 0;
  }
  EXPECT_GT(hits, 10);
  // The sphere is a sphere in 3D: the same segment lifted above it misses.
  EXPECT_EQ(at0->segmentCost({-1, 0, 0.31}, {1, 0, 0.31}).mean, 0.0);
}

TEST(GpDeformationCost, LoadNamesTheInstanceAndFile) {
  try {
    GpDeformationCost::read("/nonexistent/model.gpm", "duck 1");
    FAIL() << "no exception";
  } catch (const PlanningError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("duck 1"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/model.gpm"), std::string::npos) << what;
  }
  const auto path = ompl_deform::test::processScratch().file("h2_curtain.gpm");
  curtainModel()->write(path);
  EXPECT_THROW(GpDeformationCost::read(path, "c", Eigen::Isometry3d::Identity(), "teddy"),
               PlanningError);
  const auto f = GpDeformationCost::read(path, "c", Eigen::Isometry3d::Identity(), "curtain");
  const auto g = GpDeformationCost::create(curtainModel(), "c");
  EXPECT_EQ(f->segmentCost({0, -1, 0}, {0, 1, 0}).mean, g->segmentCost({0, -1, 0}, {0, 1, 0}).mean);
  std::filesystem::remove(path);
  EXPECT_THROW(GpDeformationCost::create(nullptr, "x"), PlanningError);
}

SimulatedDeformationCostPtr simulated(
    std::size_t cache, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  const auto& gen = test::curtainGenerator();
  return SimulatedDeformationCost::forModel(*curtainModel(), curtain(), *gen.settings().robot,
                                            gen.settings().contact, "curtain", pose, cache);
}

TEST(SimulatedDeformationCost, IsTheContactSimulationOfTheChord) {
  const auto f = simulated(0);
  const auto& sim = f->simulator();
  const Vec a(0.03, -0.25, 0), b(-0.02, 0.35, 0);  // inside, across the curtain
  Vec s, e;
  circleChord(a, b, f->radius(), s, e);
  const auto run = sim.simulate(s, e);
  const double want = run.costAt((b - s).norm()) - run.costAt((a - s).norm());
  ASSERT_GT(want, 0);
  const auto c = f->segmentCost(a, b);
  EXPECT_NEAR(c.mean, want, 1e-9 * want);
  EXPECT_EQ(c.variance, 0.0);
  // From outside to outside: the whole chord's cost.
  EXPECT_NEAR(f->segmentCost(s - (e - s), e + (e - s)).mean, run.cost, 1e-9 * run.cost);
  EXPECT_EQ(f->segmentCost({2, -1, 0}, {2, 1, 0}).mean, 0.0);
  // The cached variant simulates the chord rounded to 1 um: the same to solver accuracy.
  const auto g = simulated(16);
  EXPECT_NEAR(g->segmentCost(a, b).mean, want, 1e-3 * want);
  EXPECT_EQ(g->segmentCost(a, b).mean, g->segmentCost(a, b).mean);
  EXPECT_EQ(g->simulations(), 1u);
  EXPECT_EQ(g->cacheHits(), 2u);
}

TEST(SimulatedDeformationCost, ReproducesTheTrainingData) {
  // The rows of a data-set trajectory are costAt(l) of its chord: segments from outside the
  // circle to the row's point on the chord must cost exactly that.
  const auto& gen = test::curtainGenerator();
  const auto f = simulated(8);
  f->setCacheQuantum(1e-12);  // rounding far below the data's precision
  int checked = 0;
  for (int t = 0; t < 3; ++t) {
    const auto rec = gen.simulateTrajectory(gen.keptIds()[t]);
    const auto c = gen.sampler().candidate(gen.keptIds()[t]);
    for (int k = 0; k < rec.costs.size(); ++k) {
      const double l = rec.inputs(k, 2);
      const Vec u = (c.end - c.start).normalized();
      const Vec from = c.start - 0.5 * u, to = c.start + l * u;
      EXPECT_NEAR(f->segmentCost(from, to).mean, rec.costs[k], 1e-6 * (1 + rec.costs[k]))
          << "trajectory " << t << " row " << k;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);
  EXPECT_EQ(f->simulations(), 3u);
}

TEST(SimulatedDeformationCost, MovingObjectAndSegmentTogetherKeepsTheCost) {
  const Eigen::Isometry3d T = planarPose(-1.2, 0.8, 0.0, -0.9);
  const auto f0 = simulated(0), fT = simulated(0, T);
  const Vec a(0.1, -0.8, 0), b(0.0, 0.2, 0);
  const double c0 = f0->segmentCost(a, b).mean;
  ASSERT_GT(c0, 0);
  EXPECT_NEAR(fT->segmentCost(T * a, T * b).mean, c0, 1e-6 * c0);
  EXPECT_THROW(SimulatedDeformationCost(nullptr, 2, 1.0, "x"), PlanningError);
  auto teddy = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make("foam_cube"));
  EXPECT_THROW(SimulatedDeformationCost::forModel(*curtainModel(), teddy,
                                                  cost::RobotShape::sphere(0.05), {}, "x"),
               PlanningError);
}

struct Agreement {
  int n = 0;
  double rmse = 0, smse = 0, meanSim = 0, meanGp = 0, within2Sigma = 0;
  // Standard error of the mean GP - simulation difference.
  double biasStandardError() const { return rmse / std::sqrt(double(n)); }
};

// GP mean against simulation on chords the model did not see: held-out candidates of another
// sampler seed that can touch the curtain, costed from outside the circle to a random point
// on the chord (the segment kind that starts every crossing).
Agreement heldOut(const GpDeformationCost& gpCost, const SimulatedDeformationCost& simCost,
                  int count, std::uint64_t seed) {
  const cost::TrajectorySampler sampler(
      cost::TrajectoryParametrisation(gpCost.dimension(), gpCost.radius()), seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> frac(0.3, 1.2);
  std::vector<double> gp, sim, sd;
  for (std::uint64_t id = 0; static_cast<int>(gp.size()) < count; ++id) {
    const auto c = sampler.candidate(id);
    if (!simCost.simulator().mayTouch(c.start, c.end)) continue;
    const Vec u = (c.end - c.start).normalized();
    const Vec from = c.start - 0.3 * u, to = c.start + frac(rng) * (c.end - c.start);
    const auto p = gpCost.segmentCost(from, to);
    gp.push_back(p.mean);
    sd.push_back(std::sqrt(p.variance));
    sim.push_back(simCost.segmentCost(from, to).mean);
  }
  Agreement a;
  a.n = count;
  double var = 0;
  for (int i = 0; i < count; ++i) a.meanSim += sim[i] / count;
  for (int i = 0; i < count; ++i) {
    a.meanGp += gp[i] / count;
    a.rmse += (gp[i] - sim[i]) * (gp[i] - sim[i]) / count;
    var += (sim[i] - a.meanSim) * (sim[i] - a.meanSim) / count;
    a.within2Sigma += (std::abs(gp[i] - sim[i]) <= 2 * sd[i]) / double(count);
  }
  a.smse = a.rmse / var;
  a.rmse = std::sqrt(a.rmse);
  return a;
}

void print(const char* what, const Agreement& a) {
  std::printf(
      "%s: %d held-out chords, mean sim %.4g J, mean GP %.4g J, RMSE %.4g J, SMSE %.3f, "
      "within 2 sigma %.0f %%\n",
      what, a.n, a.meanSim, a.meanGp, a.rmse, a.smse, 100 * a.within2Sigma);
}

// Tolerances, from the measured agreement (40 held-out chords, sliding contact): test model
// SMSE 0.023 (mean 15.7 vs 17.8 J), shipped curtain model 0.002 (36.1 vs 35.4 J), shipped
// foam cube model 0.030 (7.5 vs 7.6 J), 98-100 % within 2 sigma. With the first release's
// held contact the curtain models scored 0.47-0.48: meeting the curtain edge-on split it,
// and neighboring angles differed by hundreds of J. So: the GP must explain most of the
// variance (SMSE < 0.2, 1 being the trivial mean predictor), its variance must be honest
// (>= 85 % within 2 sigma) and its mean unbiased within 3 standard errors.
void expectAgreement(const Agreement& a, double maxSmse = 0.2) {
  EXPECT_LT(a.smse, maxSmse);
  EXPECT_GE(a.within2Sigma, 0.85);
  EXPECT_NEAR(a.meanGp, a.meanSim, 3 * a.biasStandardError());
}

TEST(GpVsSimulation, HeldOutChordsOfTheTestModel) {
  const auto gpCost = GpDeformationCost::create(curtainModel(), "curtain");
  const auto simCost = simulated(0);
  const Agreement a = heldOut(*gpCost, *simCost, 40, 1234);
  print("test model (160 trajectories, 2 cm steps)", a);
  expectAgreement(a);
}

TEST(GpVsSimulation, HeldOutChordsOfTheShippedModel) {
  // The 1,500-trajectory model of demos/models (ompl-deform train on curtain_2d.ds, 1 cm
  // steps); skipped when it is not there.
  std::string path = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/models/curtain_2d.gpm";
  if (!std::filesystem::exists(path)) path = "/tmp/data/curtain_2d.gpm";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no curtain_2d.gpm";
  const auto gpCost =
      GpDeformationCost::read(path, "curtain", Eigen::Isometry3d::Identity(), "curtain");
  const auto robot = cost::DataSetGenerator::defaultRobot(*curtain(), 2);
  const auto simCost = SimulatedDeformationCost::forModel(
      gpCost->model(), curtain(), robot, {}, "curtain", Eigen::Isometry3d::Identity(), 0);
  const Agreement a = heldOut(*gpCost, *simCost, 40, 1234);
  print(path.c_str(), a);
  expectAgreement(a);
}

// A shipped 3D model of demos/models (sphere robot of 5 cm, 1 cm steps) of the built-in
// \p object against its simulation on 40 held-out chords, SMSE below \p maxSmse; skipped
// when the file is not there.
void expectShipped3dAgreement(const std::string& file, const std::string& object,
                              double maxSmse = 0.2) {
  std::string path = std::string(OMPL_DEFORM_SOURCE_DIR) + "/demos/models/" + file;
  if (!std::filesystem::exists(path)) path = "/tmp/data/" + file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << file;
  const auto gpCost = GpDeformationCost::read(path, object, Eigen::Isometry3d::Identity(), object);
  auto obj = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(object));
  const auto robot = cost::DataSetGenerator::defaultRobot(*obj, 3);
  const auto simCost = SimulatedDeformationCost::forModel(gpCost->model(), obj, robot, {}, object,
                                                          Eigen::Isometry3d::Identity(), 0);
  const Agreement a = heldOut(*gpCost, *simCost, 40, 1234);
  print(path.c_str(), a);
  expectAgreement(a, maxSmse);
}

TEST(GpVsSimulation, HeldOutChordsOfTheShippedFoamCubeModel) {
  expectShipped3dAgreement("foam_cube_3d.gpm", "foam_cube");
}

// The 5 cm thin foam mat is harder: chords that graze its faces or its free top edge cost
// anything from 0 to a few J. Measured SMSE 0.28 (mean 1.67 J simulated, 1.76 J predicted);
// with 6,000 trajectories or 1,000 training rows it was 0.39-0.43.
TEST(GpVsSimulation, HeldOutChordsOfTheShippedFoamMatModel) {
  expectShipped3dAgreement("foam_mat_3d.gpm", "foam_mat", 0.35);
}

}  // namespace
}  // namespace ompl_deform::planning
