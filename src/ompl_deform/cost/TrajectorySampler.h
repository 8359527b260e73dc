#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_deform/cost/TrajectoryParametrisation.h"

namespace ompl_deform::cost {

/** \brief Deterministic random candidate trajectories for deformation-cost data sets (thesis
    5.5): a start and an end point drawn from a fixed point set on the bounding circle (dim 2,
    1 degree resolution) or sphere (dim 3, Rakhmanov spiral of 5,473 points).

    Counter-based: every value for candidate \p id is a pure function of (seed, id), computed
    with the splitmix64 mixer, so candidate id's trajectory never depends on threads, shards,
    MPI ranks or the order in which candidates are drawn. The class is immutable after
    construction and safe to use from several threads. */
class TrajectorySampler {
 public:
  /** \brief One candidate trajectory. */
  struct Candidate {
    /** \brief The id the candidate was drawn for. */
    std::uint64_t id = 0;
    /** \brief Index of the start point in points(). */
    int startIndex = 0;
    /** \brief Index of the end point in points(); always != startIndex. */
    int endIndex = 0;
    /** \brief Start point on the bounding circle/sphere (object frame, scaled by the radius;
        dim 2 at z = planeHeight). */
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    /** \brief End point on the bounding circle/sphere. */
    Eigen::Vector3d end = Eigen::Vector3d::Zero();
  };

  /** \brief Sampler over the thesis point set of \p param: circleAngles(1.0) for dim 2,
      spiralPoints(5473) for dim 3. */
  TrajectorySampler(const TrajectoryParametrisation& param, std::uint64_t seed);
  /** \brief Sampler over \p pointCount points: for dim 2 evenly spaced azimuths
      (TrajectoryParametrisation::circleAngles(360 / pointCount)), for dim 3
      spiralPoints(pointCount). Throws CostError if pointCount < 2 (dim 3) or
      < 3 (dim 2). */
  TrajectorySampler(const TrajectoryParametrisation& param, std::uint64_t seed, int pointCount);

  /** \brief Candidate trajectory number \p id: start and end indices uniform over the ordered
      pairs of distinct points. */
  Candidate candidate(std::uint64_t id) const;
  /** \brief \p rows >= 1 sorted fractions in (0, 1] of the chord length at which the rows of
      candidate \p id are recorded (l = fraction * |end - start|): rows - 1 independent uniform
      values, sorted, then 1.0 as the last. The random values for fewer rows are a subset of
      those for more rows. Independent of candidate(id)'s draws. Throws
      CostError for rows < 1. */
  std::vector<double> lengthFractions(std::uint64_t id, int rows) const;

  /** \brief Points on the bounding circle/sphere (scaled by the radius) that candidates are
      drawn from. */
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /** \brief The parametrisation the points lie on. */
  const TrajectoryParametrisation& parametrisation() const { return param_; }
  /** \brief The seed. */
  std::uint64_t seed() const { return seed_; }

  /** \brief The splitmix64 output function (Steele, Lea and Flood 2014): a bijective 64-bit
      mixer. */
  static std::uint64_t splitmix64(std::uint64_t x);
  /** \brief Word number \p counter of the random stream \p stream of candidate \p id: a pure
      function of (seed, id, stream, counter). */
  std::uint64_t word(std::uint64_t id, std::uint64_t stream, std::uint64_t counter) const;

 private:
  /** Uniform integer in [0, n) from the stream, by rejection (no modulo bias). */
  std::uint64_t uniformIndex(std::uint64_t id, std::uint64_t stream, std::uint64_t& counter,
                             std::uint64_t n) const;

  TrajectoryParametrisation param_;
  std::uint64_t seed_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace ompl_deform::cost
