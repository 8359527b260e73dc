#pragma once
// Test-only closed-form geometry (independent of the collision backends): signed distances of
// points to boxes, box-box separation (SAT) and exact box-box distance.
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace analytic {

/** \brief Signed distance from local point \p p to the box of half extents \p h. */
inline double boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/** \brief SAT separation of two boxes (half extents, poses): > 0 separated by at least that,
    <= 0 overlapping (the 15 axes decide overlap exactly). */
inline double boxBoxSeparation(const Eigen::Vector3d& ha, const Eigen::Isometry3d& A,
                               const Eigen::Vector3d& hb, const Eigen::Isometry3d& B) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(A.linear().col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(B.linear().col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = A.linear().col(i).cross(B.linear().col(j));
      if (c.norm() > 1e-6) axes.push_back(c.normalized());
    }
  const Eigen::Vector3d d = B.translation() - A.translation();
  double sep = -1e9;
  for (const auto& L : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += ha[i] * std::abs(A.linear().col(i).dot(L));
      rb += hb[i] * std::abs(B.linear().col(i).dot(L));
    }
    sep = std::max(sep, std::abs(d.dot(L)) - ra - rb);
  }
  return sep;
}

/** \brief Distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision
    Detection 5.1.9). */
inline double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + d1 * s - (p2 + d2 * t)).norm();
}

/** \brief Corners of a box (half extents \p h, pose \p T). */
inline std::array<Eigen::Vector3d, 8> boxCorners(const Eigen::Vector3d& h,
                                                 const Eigen::Isometry3d& T) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] =
        T * Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  return c;
}

/** \brief Exact distance between two disjoint boxes: the closest points of two convex
    polytopes lie on a vertex of one and the other solid, or on two edges. Only meaningful when
    boxBoxSeparation() > 0. */
inline double boxBoxDistance(const Eigen::Vector3d& ha, const Eigen::Isometry3d& A,
                             const Eigen::Vector3d& hb, const Eigen::Isometry3d& B) {
  const auto ca = boxCorners(ha, A), cb = boxCorners(hb, B);
  double best = 1e300;
  for (const auto& v : ca) best = std::min(best, boxDistance(B.inverse() * v, hb));
  for (const auto& v : cb) best = std::min(best, boxDistance(A.inverse() * v, ha));
  // Edges: corner pairs differing in one bit.
  for (int i = 0; i < 8; ++i)
    for (int bi : {1, 2, 4}) {
      if (i & bi) continue;
      for (int j = 0; j < 8; ++j)
        for (int bj : {1, 2, 4}) {
          if (j & bj) continue;
          best = std::min(best, segmentDistance(ca[i], ca[i | bi], cb[j], cb[j | bj]));
        }
    }
  return best;
}

}  // namespace analytic
