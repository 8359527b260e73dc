// Tests of the trajectory parametrisation (thesis 5.2, Eq. 6.2) and the deterministic candidate
// sampler (thesis 5.5). Truths: closed-form directions (axes, poles), Archimedes' equal-area
// zones and the hexagonal spacing for a uniform point set on the sphere, brute-force sampling
// of segments against the ball, the published splitmix64 outputs, and chi-square bounds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ompl_deform/cost/CostError.h"
#include "ompl_deform/cost/TrajectoryParametrisation.h"
#include "ompl_deform/cost/TrajectorySampler.h"

using ompl_deform::cost::CostError;
using ompl_deform::cost::TrajectoryParametrisation;
using ompl_deform::cost::TrajectorySampler;
using Segment = TrajectoryParametrisation::Segment;

namespace {

constexpr double kPi = 3.14159265358979323846;

/** Nearest-neighbor distance of every point (brute force). */
std::vector<double> nearestNeighborDistances(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> nn(p.size(), 1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = (p[i] - p[j]).norm();
      nn[i] = std::min(nn[i], d);
      nn[j] = std::min(nn[j], d);
    }
  }
  return nn;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/** Pearson chi-square statistic of counts against a uniform expectation. */
double chiSquare(const std::vector<int>& counts) {
  double total = 0;
  for (int c : counts) total += c;
  const double expected = total / static_cast<double>(counts.size());
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

/** Loose bound: chi-square with k dof has mean k and sd sqrt(2k); accept within 6 sd. */
void expectChiSquareUniform(const std::vector<int>& counts, const char* what) {
  const double k = static_cast<double>(counts.size() - 1);
  const double chi2 = chiSquare(counts);
  EXPECT_LT(chi2, k + 6.0 * std::sqrt(2.0 * k)) << what;
  EXPECT_GT(chi2, k - 6.0 * std::sqrt(2.0 * k)) << what;
}

/** Brute-force clip of a -> b with the ball: length inside and first/last inside samples. */
struct BruteClip {
  double length = 0;
  bool any = false;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
};

BruteClip bruteClip(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, int samples) {
  BruteClip c;
  int inside = 0;
  for (int i = 0; i < samples; ++i) {
    const double t = (i + 0.5) / samples;  // midpoints of equal sub-intervals
    const Eigen::Vector3d p = a + t * (b - a);
    if (p.norm() < r) {
      if (!c.any) c.first = p;
      c.any = true;
      c.last = p;
      ++inside;
    }
  }
  c.length = (b - a).norm() * inside / samples;
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Point sets

TEST(SpiralPoints, DefaultCountAndPolesAndUnitLength) {
  const auto p = TrajectoryParametrisation::spiralPoints();
  ASSERT_EQ(p.size(), 5473u);  // thesis 5.5
  EXPECT_NEAR((p.front() - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.back() - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  for (const auto& q : p) EXPECT_NEAR(q.norm(), 1.0, 1e-14);
  // z = h_k is evenly spaced by 2 / (n - 1).
  EXPECT_NEAR(p[1].z() - p[0].z(), 2.0 / 5472.0, 1e-15);
  EXPECT_THROW(TrajectoryParametrisation::spiralPoints(1), CostError);
}

namespace {

/** Checks the spacing of the spiral of \p n points; the two poles are treated apart. */
void expectUniformAwayFromPoles(int n) {
  const auto all = TrajectoryParametrisation::spiralPoints(n);
  // The plain spiral's only crowding: h is evenly spaced, so the pole and its neighbor at
  // h = -1 + 2 / (n - 1) are sqrt(2 (1 + h)) = 2 / sqrt(n - 1) apart, about 0.57 of the mean
  // spacing (closed form, exact).
  EXPECT_NEAR((all[1] - all[0]).norm(), 2.0 / std::sqrt(n - 1.0), 1e-12);
  EXPECT_NEAR((all[n - 2] - all[n - 1]).norm(), 2.0 / std::sqrt(n - 1.0), 1e-12);
  const std::vector<Eigen::Vector3d> p(all.begin() + 1, all.end() - 1);
  const auto nn = nearestNeighborDistances(p);
  const double minNn = *std::min_element(nn.begin(), nn.end());
  const double meanNn = mean(nn);
  EXPECT_GT(minNn / meanNn, 0.8) << "n = " << n;
  // A uniform point set on the unit sphere in hexagonal order has spacing
  // sqrt(8 pi / (sqrt(3) n)); the mean nearest-neighbor distance is close to it.
  const double hex = std::sqrt(8.0 * kPi / (std::sqrt(3.0) * n));
  EXPECT_NEAR(meanNn / hex, 1.0, 0.1) << "n = " << n;
}

}  // namespace

TEST(SpiralPoints, DistinctAndNearUniform) {
  const int n = 1000;
  const auto p = TrajectoryParametrisation::spiralPoints(n);
  ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
  const auto nn = nearestNeighborDistances(p);
  // n distinct points, the closest pair (a pole and its neighbor) at 2 / sqrt(n - 1).
  EXPECT_NEAR(*std::min_element(nn.begin(), nn.end()), 2.0 / std::sqrt(n - 1.0), 1e-12);
  expectUniformAwayFromPoles(n);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : p) centroid += q;
  centroid /= n;
  EXPECT_LT(centroid.norm(), 1e-2);
  // Archimedes: zones of equal height have equal area, so a uniform set puts n / 10 points in
  // each of 10 z-slabs; also the azimuth halves x > 0 and x < 0 get about n / 2 each.
  std::vector<int> zone(10, 0);
  int east = 0;
  for (const auto& q : p) {
    zone[std::min(9, static_cast<int>((q.z() + 1.0) * 5.0))]++;
    if (q.x() > 0) ++east;
  }
  for (int c : zone) EXPECT_NEAR(c, n / 10, 2);
  EXPECT_NEAR(east, n / 2, 0.05 * n);
}

TEST(SpiralPoints, ThesisSetIsNearUniform) {
  expectUniformAwayFromPoles(5473);
  // Thesis 5.5: 5,473 points "with a minimum distance of approximately 10 cm" between
  // neighbors; the unit-sphere mean spacing of 0.048 makes that a sphere of radius ~2 m.
  const auto nn = nearestNeighborDistances(TrajectoryParametrisation::spiralPoints(5473));
  EXPECT_NEAR(mean(nn), 0.048, 0.002);
}

TEST(CircleAngles, OneDegreeGives360) {
  const auto a = TrajectoryParametrisation::circleAngles();
  ASSERT_EQ(a.size(), 360u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], static_cast<double>(k) * kPi / 180.0, 1e-14);
    EXPECT_GE(a[k], 0.0);
    EXPECT_LT(a[k], 2.0 * kPi);
  }
  EXPECT_EQ(TrajectoryParametrisation::circleAngles(0.5).size(), 720u);
  EXPECT_EQ(TrajectoryParametrisation::circleAngles(90.0).size(), 4u);
  EXPECT_THROW(TrajectoryParametrisation::circleAngles(0.0), CostError);
  EXPECT_THROW(TrajectoryParametrisation::circleAngles(-1.0), CostError);
  EXPECT_THROW(TrajectoryParametrisation::circleAngles(180.0), CostError);
}

// ---------------------------------------------------------------------------------------------
// Angles and input vectors

TEST(Angles, KnownDirections) {
  double t = -1, p = -1;
  TrajectoryParametrisation::anglesOf({1, 0, 0}, t, p);
  EXPECT_DOUBLE_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(p, 0.0);
  TrajectoryParametrisation::anglesOf({0, 2, 0}, t, p);
  EXPECT_NEAR(t, kPi / 2, 1e-15);
  TrajectoryParametrisation::anglesOf({-1, 0, 0}, t, p);
  EXPECT_NEAR(t, kPi, 1e-15);
  TrajectoryParametrisation::anglesOf({0, -1, 0}, t, p);
  EXPECT_NEAR(t, 1.5 * kPi, 1e-15);
  TrajectoryParametrisation::anglesOf({1, 0, 1}, t, p);
  EXPECT_NEAR(t, 0.0, 1e-15);
  EXPECT_NEAR(p, kPi / 4, 1e-15);
  const Eigen::Vector3d u = TrajectoryParametrisation::unitVector(kPi / 2, kPi / 4);
  EXPECT_NEAR((u - Eigen::Vector3d(0, std::sqrt(0.5), std::sqrt(0.5))).norm(), 0.0, 1e-15);
}

TEST(Angles, PolesAndWrap) {
  double t = -1, p = 0;
  TrajectoryParametrisation::anglesOf({0, 0, 3}, t, p);
  EXPECT_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(p, kPi / 2);
  TrajectoryParametrisation::anglesOf({0, 0, -1}, t, p);
  EXPECT_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(p, -kPi / 2);
  TrajectoryParametrisation::anglesOf({1e-20, -1e-20, 1}, t, p);  // numerically at the pole
  EXPECT_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(p, kPi / 2);
  TrajectoryParametrisation::anglesOf({0, 0, 0}, t, p);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(p, 0.0);
  // Elevation near the pole is accurate (asin would lose half the digits).
  TrajectoryParametrisation::anglesOf(TrajectoryParametrisation::unitVector(1.0, kPi / 2 - 1e-9), t,
                                      p);
  EXPECT_NEAR(p, kPi / 2 - 1e-9, 1e-15);
  EXPECT_NEAR(t, 1.0, 1e-6);
  // Wrap: negative azimuths come back in [0, 2 pi), a tiny negative one as 0 and not 2 pi.
  TrajectoryParametrisation::anglesOf(TrajectoryParametrisation::unitVector(-0.1), t, p);
  EXPECT_NEAR(t, 2 * kPi - 0.1, 1e-14);
  TrajectoryParametrisation::anglesOf({1, -1e-17, 0}, t, p);
  EXPECT_GE(t, 0.0);
  EXPECT_LT(t, 2 * kPi);
  EXPECT_EQ(TrajectoryParametrisation::normaliseAzimuth(-1e-17), 0.0);
  EXPECT_NEAR(TrajectoryParametrisation::normaliseAzimuth(2 * kPi + 0.3), 0.3, 1e-14);
  EXPECT_NEAR(TrajectoryParametrisation::normaliseAzimuth(-4 * kPi - 0.3), 2 * kPi - 0.3, 1e-13);
}

TEST(Angles, RoundTripAndNormalise) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> th(0.0, 2 * kPi), ph(-kPi / 2, kPi / 2), wide(-20.0, 20.0);
  for (int i = 0; i < 2000; ++i) {
    const double t0 = th(rng), p0 = ph(rng);
    double t = 0, p = 0;
    TrajectoryParametrisation::anglesOf(TrajectoryParametrisation::unitVector(t0, p0), t, p);
    EXPECT_NEAR(p, p0, 1e-12);
    // Compare azimuths on the circle (a value near 2 pi may come back near 0).
    EXPECT_NEAR(std::abs(std::remainder(t - t0, 2 * kPi)), 0.0, 1e-12 / std::cos(p0));
    // Any angles normalise into the ranges and keep the direction.
    const double tw = wide(rng), pw = wide(rng);
    double tn = tw, pn = pw;
    TrajectoryParametrisation::normaliseAngles(tn, pn);
    EXPECT_GE(tn, 0.0);
    EXPECT_LT(tn, 2 * kPi);
    EXPECT_GE(pn, -kPi / 2);
    EXPECT_LE(pn, kPi / 2);
    EXPECT_NEAR((TrajectoryParametrisation::unitVector(tn, pn) -
                 TrajectoryParametrisation::unitVector(tw, pw))
                    .norm(),
                0.0, 1e-12);
  }
  double t = 0.3, p = kPi / 2 + 0.2;  // over the north pole
  TrajectoryParametrisation::normaliseAngles(t, p);
  EXPECT_NEAR(t, 0.3 + kPi, 1e-14);
  EXPECT_NEAR(p, kPi / 2 - 0.2, 1e-14);
}

TEST(Parametrisation, ConstructionChecks) {
  EXPECT_THROW(TrajectoryParametrisation(4, 1.0), CostError);
  EXPECT_THROW(TrajectoryParametrisation(3, 0.0), CostError);
  EXPECT_THROW(TrajectoryParametrisation(3, -1.0), CostError);
  const TrajectoryParametrisation d;
  EXPECT_EQ(d.dim(), 2);
  EXPECT_EQ(d.planeHeight(), 0.0);
  EXPECT_EQ(d.inputDim(), 3);
  EXPECT_EQ(TrajectoryParametrisation(3, 2.0).inputDim(), 5);
  EXPECT_EQ(TrajectoryParametrisation(3, 2.0), TrajectoryParametrisation(3, 2.0));
  EXPECT_NE(TrajectoryParametrisation(2, 2.0, 0.1), TrajectoryParametrisation(2, 2.0));
}

TEST(Parametrisation, InputRoundTrip3D) {
  const TrajectoryParametrisation par(3, 0.7);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> uf(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d s = 0.7 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d e = 0.7 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double l = uf(rng) * (e - s).norm();
    const Eigen::VectorXd x = par.toInput(s, e, l);
    ASSERT_EQ(x.size(), 5);
    for (int k : {0, 2}) {
      EXPECT_GE(x[k], 0.0);
      EXPECT_LT(x[k], 2 * kPi);
    }
    for (int k : {1, 3}) EXPECT_LE(std::abs(x[k]), kPi / 2);
    EXPECT_EQ(x[4], l);
    Eigen::Vector3d s2, e2;
    double l2 = -1;
    par.fromInput(x, s2, e2, l2);
    EXPECT_NEAR((s2 - s).norm(), 0.0, 1e-14);
    EXPECT_NEAR((e2 - e).norm(), 0.0, 1e-14);
    EXPECT_EQ(l2, l);
    EXPECT_NEAR(par.chordLength(x), (e - s).norm(), 1e-14);
    // Chord from the angle between the directions: 2 r sin(gamma / 2).
    const double gamma = std::acos(std::clamp(s.normalized().dot(e.normalized()), -1.0, 1.0));
    EXPECT_NEAR(par.chordLength(x[0], x[1], x[2], x[3]), 2 * 0.7 * std::sin(gamma / 2), 1e-7);
  }
  // Points off the sphere are projected radially; the poles survive the round trip.
  Eigen::Vector3d s, e;
  double l = 0;
  par.fromInput(par.toInput({0, 0, 5}, {0, 0, -0.1}, 0.2), s, e, l);
  EXPECT_NEAR((s - Eigen::Vector3d(0, 0, 0.7)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((e - Eigen::Vector3d(0, 0, -0.7)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(par.chordLength(par.toInput({0, 0, 1}, {0, 0, -1}, 0)), 1.4, 1e-15);
  EXPECT_THROW(par.fromInput(Eigen::VectorXd::Zero(3), s, e, l), CostError);
}

TEST(Parametrisation, InputRoundTrip2D) {
  const TrajectoryParametrisation par(2, 1.5, 0.4);
  const Eigen::VectorXd x = par.toInput({0, 1.5, 9.0}, {-3.0, 0, -2.0}, 1.0);  // z ignored
  ASSERT_EQ(x.size(), 3);
  EXPECT_NEAR(x[0], kPi / 2, 1e-15);
  EXPECT_NEAR(x[1], kPi, 1e-15);
  EXPECT_EQ(x[2], 1.0);
  Eigen::Vector3d s, e;
  double l = 0;
  par.fromInput(x, s, e, l);
  EXPECT_NEAR((s - Eigen::Vector3d(0, 1.5, 0.4)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((e - Eigen::Vector3d(-1.5, 0, 0.4)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(par.chordLength(x), 1.5 * std::sqrt(2.0), 1e-15);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> th(0.0, 2 * kPi);
  for (int i = 0; i < 200; ++i) {
    const double a = th(rng), b = th(rng);
    Eigen::VectorXd xi(3);
    xi << a, b, 0.5;
    par.fromInput(xi, s, e, l);
    const Eigen::VectorXd back = par.toInput(s, e, l);
    EXPECT_NEAR(std::abs(std::remainder(back[0] - a, 2 * kPi)), 0.0, 1e-13);
    EXPECT_NEAR(std::abs(std::remainder(back[1] - b, 2 * kPi)), 0.0, 1e-13);
    EXPECT_NEAR(s.z(), 0.4, 0.0);
  }
  EXPECT_THROW(par.fromInput(Eigen::VectorXd::Zero(5), s, e, l), CostError);
}

// ---------------------------------------------------------------------------------------------
// Segment clipping (Eq. 6.2)

namespace {

/** Check intersect() on a -> b against brute-force sampling; counts hits and misses. */
void checkIntersect(const TrajectoryParametrisation& par, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b, int* nTrue, int* nMiss) {
  const double r = par.radius();
  Eigen::Vector3d pa = a, pb = b;
  if (par.dim() == 2) pa.z() = pb.z() = 0.0;
  const int samples = 20000;
  const BruteClip bc = bruteClip(pa, pb, r, samples);
  const double len = (pb - pa).norm();
  const double tol = 2.0 * len / samples + 1e-12;
  Segment s;
  const bool hit = par.intersect(a, b, s);
  EXPECT_EQ(s.aInside, pa.norm() < r);
  EXPECT_EQ(s.bInside, pb.norm() < r);
  if (bc.length > 3 * tol) {
    EXPECT_TRUE(hit);
  } else if (!bc.any) {
    // No sample inside: a miss unless the clipped part is shorter than one sample spacing.
    if (hit) {
      EXPECT_LT(s.l1 - s.l2, tol);
    }
  }
  if (hit) {
    ++*nTrue;
    EXPECT_NEAR(s.l1 - s.l2, bc.length, tol);
    EXPECT_GE(s.l2, 0.0);
    EXPECT_LE(s.l1, s.chordLength + 1e-12);
    EXPECT_NEAR((s.end - s.start).norm(), s.chordLength, 1e-12);
    Eigen::Vector3d ss = s.start, se = s.end;
    if (par.dim() == 2) {
      EXPECT_DOUBLE_EQ(s.start.z(), par.planeHeight());
      EXPECT_DOUBLE_EQ(s.end.z(), par.planeHeight());
      ss.z() = se.z() = 0.0;
    }
    EXPECT_NEAR(ss.norm(), r, 1e-12);  // on the sphere (circle)
    EXPECT_NEAR(se.norm(), r, 1e-12);
    const Eigen::Vector3d u = (pb - pa) / len;
    EXPECT_GT((se - ss).dot(u), 0.0);  // entry before exit along a -> b
    // On the line through a and b.
    EXPECT_NEAR(((ss - pa) - (ss - pa).dot(u) * u).norm(), 0.0, 1e-12);
    EXPECT_NEAR(((se - pa) - (se - pa).dot(u) * u).norm(), 0.0, 1e-12);
    // The clipped ends are s + l2 u and s + l1 u, next to the first and last inside samples.
    if (bc.any) {
      EXPECT_NEAR((ss + s.l2 * u - bc.first).norm(), 0.0, tol);
      EXPECT_NEAR((ss + s.l1 * u - bc.last).norm(), 0.0, tol);
    }
    if (!s.aInside) {
      EXPECT_EQ(s.l2, 0.0);
    }
    if (s.aInside) {
      EXPECT_NEAR(s.l2, (pa - ss).norm(), 1e-12);
    }  // l2 = |i_o - i_b|
    if (!s.bInside) {
      EXPECT_EQ(s.l1, s.chordLength);
    }
    if (s.bInside) {
      EXPECT_NEAR(s.l1, (pb - ss).norm(), 1e-12);
    }  // l1 = |j_o - i_b|
  } else {
    ++*nMiss;
    EXPECT_LT(bc.length, 3 * tol);
  }
}

void randomIntersections(const TrajectoryParametrisation& par) {
  std::mt19937_64 rng(par.dim() * 1000 + 3);
  std::uniform_real_distribution<double> box(-2.0, 2.0);
  std::normal_distribution<double> g;
  const double r = par.radius();
  int nTrue = 0, nMiss = 0;
  auto randomPoint = [&](double scale) -> Eigen::Vector3d {
    return Eigen::Vector3d(box(rng), box(rng), box(rng)) * scale;
  };
  auto insidePoint = [&]() -> Eigen::Vector3d {
    Eigen::Vector3d p;
    do {
      p = randomPoint(r / 2.0);
      if (par.dim() == 2) p.z() = 0;
    } while (p.norm() >= 0.95 * r);
    if (par.dim() == 2) p.z() = box(rng);  // 2D: z is ignored
    return p;
  };
  auto outsidePoint = [&]() -> Eigen::Vector3d {
    Eigen::Vector3d p;
    Eigen::Vector3d q;
    do {
      p = randomPoint(r);
      q = p;
      if (par.dim() == 2) q.z() = 0;
    } while (q.norm() <= 1.05 * r);
    return p;
  };
  for (int i = 0; i < 300; ++i) {
    checkIntersect(par, insidePoint(), insidePoint(), &nTrue, &nMiss);    // inside
    checkIntersect(par, insidePoint(), outsidePoint(), &nTrue, &nMiss);   // leaving
    checkIntersect(par, outsidePoint(), insidePoint(), &nTrue, &nMiss);   // entering
    checkIntersect(par, outsidePoint(), outsidePoint(), &nTrue, &nMiss);  // crossing or missing
    checkIntersect(par, randomPoint(r), randomPoint(r), &nTrue, &nMiss);  // anything
  }
  // Lines that surely miss: offset from the centre by more than r, perpendicular to the line.
  for (int i = 0; i < 100; ++i) {
    Eigen::Vector3d d(g(rng), g(rng), par.dim() == 2 ? 0.0 : g(rng));
    d.normalize();
    Eigen::Vector3d n = d.unitOrthogonal();
    if (par.dim() == 2) n = Eigen::Vector3d(-d.y(), d.x(), 0);
    const Eigen::Vector3d c = n * r * 1.01;
    Segment s;
    EXPECT_FALSE(par.intersect(c - 3 * r * d, c + 3 * r * d, s));
    checkIntersect(par, c - 3 * r * d, c + 3 * r * d, &nTrue, &nMiss);
    // A segment on a crossing line that ends before the entry or starts after the exit.
    EXPECT_FALSE(par.intersect(-3 * r * d, -1.5 * r * d, s));
    EXPECT_EQ(s.l1, 0.0);
    EXPECT_EQ(s.l2, 0.0);
    EXPECT_NEAR(s.chordLength, 2 * r, 1e-12);
    EXPECT_FALSE(par.intersect(1.5 * r * d, 3 * r * d, s));
  }
  EXPECT_GT(nTrue, 1000);
  EXPECT_GT(nMiss, 100);
}

}  // namespace

TEST(Intersect, RandomSegments3D) { randomIntersections(TrajectoryParametrisation(3, 0.8)); }

TEST(Intersect, RandomSegments2D) { randomIntersections(TrajectoryParametrisation(2, 1.3, -0.25)); }

TEST(Intersect, KnownCases) {
  const TrajectoryParametrisation par(3, 1.0);
  Segment s;
  // Through the centre along x, from inside (-0.5) to outside (2): l2 = 0.5, l1 = 2.
  ASSERT_TRUE(par.intersect({-0.5, 0, 0}, {2, 0, 0}, s));
  EXPECT_NEAR((s.start - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.end - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.l2, 0.5, 1e-15);
  EXPECT_NEAR(s.l1, 2.0, 1e-15);
  EXPECT_TRUE(s.aInside);
  EXPECT_FALSE(s.bInside);
  // Offset chord at distance 0.6: half length 0.8; a outside, b inside at x = 0.
  ASSERT_TRUE(par.intersect({-5, 0.6, 0}, {0, 0.6, 0}, s));
  EXPECT_NEAR(s.chordLength, 1.6, 1e-14);
  EXPECT_EQ(s.l2, 0.0);
  EXPECT_NEAR(s.l1, 0.8, 1e-14);
  // Tangent and degenerate segments: no deformation.
  EXPECT_FALSE(par.intersect({-2, 1, 0}, {2, 1, 0}, s));
  EXPECT_FALSE(par.intersect({0.1, 0, 0}, {0.1, 0, 0}, s));
  EXPECT_TRUE(s.aInside);
  // Far away, nearly through the centre: robust (no cancellation in the quadratic).
  ASSERT_TRUE(par.intersect({-1e8, 0.5, 0}, {1e8, 0.5, 0}, s));
  EXPECT_NEAR(s.chordLength, 2 * std::sqrt(0.75), 1e-9);
  // 2D: the z of the segment does not matter, the result lies in the plane.
  const TrajectoryParametrisation par2(2, 1.0, 0.3);
  ASSERT_TRUE(par2.intersect({-2, 0, 5}, {0, 0, -7}, s));
  EXPECT_NEAR((s.start - Eigen::Vector3d(-1, 0, 0.3)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.end - Eigen::Vector3d(1, 0, 0.3)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.l1, 1.0, 1e-15);
  EXPECT_FALSE(par2.intersect({0.2, 0.2, 0}, {0.2, 0.2, 3}, s));  // vertical: no xy motion
  // Eq. 6.2 bookkeeping: splitting a path at inner points, the [l2, l1] pieces tile the chord.
  const Eigen::Vector3d p0(-3, 0.2, 0.1), p1(-0.3, 0.2, 0.1), p2(0.4, 0.2, 0.1), p3(4, 0.2, 0.1);
  Segment s1, s2, s3;
  ASSERT_TRUE(par.intersect(p0, p1, s1));
  ASSERT_TRUE(par.intersect(p1, p2, s2));
  ASSERT_TRUE(par.intersect(p2, p3, s3));
  EXPECT_NEAR(s1.l1, s2.l2, 1e-14);
  EXPECT_NEAR(s2.l1, s3.l2, 1e-14);
  EXPECT_NEAR((s1.l1 - s1.l2) + (s2.l1 - s2.l2) + (s3.l1 - s3.l2), s1.chordLength, 1e-14);
  EXPECT_NEAR((s1.start - s3.start).norm(), 0.0, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// Candidate sampler

TEST(Sampler, Splitmix64ReferenceValues) {
  // Published outputs of splitmix64 seeded with 0: the first two words.
  EXPECT_EQ(TrajectorySampler::splitmix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(TrajectorySampler::splitmix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
}

TEST(Sampler, PointSets) {
  const TrajectorySampler s2(TrajectoryParametrisation(2, 1.2, 0.5), 1);
  ASSERT_EQ(s2.points().size(), 360u);
  for (const auto& p : s2.points()) {
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 1.2, 1e-14);
    EXPECT_EQ(p.z(), 0.5);
  }
  // 1 degree on a circle of radius r: neighbors 2 r sin(0.5 deg) apart.
  EXPECT_NEAR((s2.points()[1] - s2.points()[0]).norm(), 2 * 1.2 * std::sin(kPi / 360), 1e-14);
  const TrajectorySampler s3(TrajectoryParametrisation(3, 2.0), 1);
  ASSERT_EQ(s3.points().size(), 5473u);
  for (const auto& p : s3.points()) EXPECT_NEAR(p.norm(), 2.0, 1e-13);
  EXPECT_EQ(TrajectorySampler(TrajectoryParametrisation(3, 1.0), 1, 100).points().size(), 100u);
  EXPECT_EQ(TrajectorySampler(TrajectoryParametrisation(2, 1.0), 1, 72).points().size(), 72u);
  EXPECT_THROW(TrajectorySampler(TrajectoryParametrisation(3, 1.0), 1, 1), CostError);
  EXPECT_THROW(TrajectorySampler(TrajectoryParametrisation(2, 1.0), 1, 2), CostError);
}

TEST(Sampler, DeterministicDistinctAndOrderIndependent) {
  const TrajectoryParametrisation par(3, 0.9);
  const TrajectorySampler a(par, 42), b(par, 42), other(par, 43);
  const int n = 2000;
  std::vector<TrajectorySampler::Candidate> forward;
  for (int id = 0; id < n; ++id) forward.push_back(a.candidate(id));
  int differ = 0;
  for (int id = n - 1; id >= 0; --id) {  // reverse order, another instance
    const auto c = b.candidate(id);
    EXPECT_EQ(c.id, static_cast<std::uint64_t>(id));
    EXPECT_EQ(c.startIndex, forward[id].startIndex);
    EXPECT_EQ(c.endIndex, forward[id].endIndex);
    EXPECT_NE(c.startIndex, c.endIndex);
    EXPECT_EQ(c.start, a.points()[c.startIndex]);
    EXPECT_EQ(c.end, a.points()[c.endIndex]);
    const auto o = other.candidate(id);
    if (o.startIndex != c.startIndex || o.endIndex != c.endIndex) ++differ;
  }
  EXPECT_GT(differ, n * 99 / 100);  // another seed gives other trajectories
  // Threads drawing interleaved ids (as shards would) get the same candidates.
  std::vector<TrajectorySampler::Candidate> threaded(n);
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t) {
    pool.emplace_back([&, t] {
      for (int id = t; id < n; id += 4) threaded[id] = a.candidate(id);
    });
  }
  for (auto& th : pool) th.join();
  for (int id = 0; id < n; ++id) {
    EXPECT_EQ(threaded[id].startIndex, forward[id].startIndex);
    EXPECT_EQ(threaded[id].endIndex, forward[id].endIndex);
  }
  // Large ids work and are deterministic too.
  const std::uint64_t big = 0xFFFFFFFFFFFFFFF0ULL;
  EXPECT_EQ(a.candidate(big).startIndex, b.candidate(big).startIndex);
  EXPECT_EQ(a.candidate(big).endIndex, b.candidate(big).endIndex);
  // Almost all of 2000 candidates over 5473 x 5472 ordered pairs are different pairs.
  std::set<std::pair<int, int>> pairs;
  for (const auto& c : forward) pairs.insert({c.startIndex, c.endIndex});
  EXPECT_GT(pairs.size(), static_cast<std::size_t>(n - 5));
}

TEST(Sampler, UniformOverPointsAndPairs) {
  // dim 2 thesis set: 360 points, 100 draws per bin.
  const TrajectorySampler s(TrajectoryParametrisation(2, 1.0), 2024);
  const int n = 360, draws = 36000;
  std::vector<int> start(n, 0), end(n, 0), offset(n - 1, 0);
  for (int id = 0; id < draws; ++id) {
    const auto c = s.candidate(static_cast<std::uint64_t>(id));
    ASSERT_NE(c.startIndex, c.endIndex);
    start[c.startIndex]++;
    end[c.endIndex]++;
    offset[(c.endIndex - c.startIndex + n) % n - 1]++;  // the end given the start
  }
  expectChiSquareUniform(start, "start index");
  expectChiSquareUniform(end, "end index");
  expectChiSquareUniform(offset, "end offset");
  // dim 3 with a small point set: all ordered pairs of 12 points, 60 draws per pair.
  const TrajectorySampler s3(TrajectoryParametrisation(3, 1.0), 5, 12);
  std::vector<int> pairCounts(12 * 12, 0);
  for (int id = 0; id < 12 * 11 * 60; ++id) {
    const auto c = s3.candidate(static_cast<std::uint64_t>(id));
    pairCounts[c.startIndex * 12 + c.endIndex]++;
  }
  std::vector<int> offDiagonal;
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(pairCounts[i * 12 + i], 0);
    for (int j = 0; j < 12; ++j) {
      if (i != j) offDiagonal.push_back(pairCounts[i * 12 + j]);
    }
  }
  expectChiSquareUniform(offDiagonal, "ordered pairs");
}

TEST(Sampler, LengthFractions) {
  const TrajectorySampler s(TrajectoryParametrisation(3, 1.0), 9);
  const TrajectorySampler t(TrajectoryParametrisation(3, 1.0), 9);
  EXPECT_EQ(s.lengthFractions(3, 1), std::vector<double>{1.0});
  EXPECT_THROW(s.lengthFractions(3, 0), CostError);
  std::vector<int> bins(10, 0);
  for (std::uint64_t id = 0; id < 2000; ++id) {
    const auto f = s.lengthFractions(id, 6);
    ASSERT_EQ(f.size(), 6u);
    EXPECT_EQ(f.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
    for (double v : f) {
      EXPECT_GT(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
    EXPECT_EQ(f, t.lengthFractions(id, 6));  // deterministic
    // A prefix of the draws: more rows add fractions, the first ones stay.
    const auto g = s.lengthFractions(id, 11);
    for (double v : f) EXPECT_TRUE(std::find(g.begin(), g.end(), v) != g.end());
    for (int i = 0; i + 1 < 6; ++i) bins[std::min(9, static_cast<int>(f[i] * 10))]++;
  }
  expectChiSquareUniform(bins, "length fractions");
  // Drawing fractions does not change the candidate and vice versa.
  const auto c = s.candidate(77);
  (void)s.lengthFractions(77, 50);
  EXPECT_EQ(s.candidate(77).startIndex, c.startIndex);
  EXPECT_EQ(s.candidate(77).endIndex, c.endIndex);
}
