#include "ompl_deform/cost/TrajectorySampler.h"
#include "ompl_deform/cost/CostError.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ompl_deform::cost {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
// Streams of one candidate's random words.
constexpr std::uint64_t kEndpointStream = 1;
constexpr std::uint64_t kLengthStream = 2;

std::vector<Eigen::Vector3d> makePoints(const TrajectoryParametrisation& param, int pointCount) {
  std::vector<Eigen::Vector3d> pts;
  if (param.dim() == 2) {
    if (pointCount < 3) {
      throw CostError("TrajectorySampler: dim 2 needs at least 3 points, got " +
                      std::to_string(pointCount));
    }
    for (double theta : TrajectoryParametrisation::circleAngles(360.0 / pointCount)) {
      pts.push_back(param.point(theta));
    }
  } else {
    if (pointCount < 2) {
      throw CostError("TrajectorySampler: dim 3 needs at least 2 points, got " +
                      std::to_string(pointCount));
    }
    for (const auto& u : TrajectoryParametrisation::spiralPoints(pointCount)) {
      pts.push_back(param.radius() * u);
    }
  }
  return pts;
}

}  // namespace

TrajectorySampler::TrajectorySampler(const TrajectoryParametrisation& param, std::uint64_t seed)
    : TrajectorySampler(param, seed, param.dim() == 2 ? 360 : 5473) {}

TrajectorySampler::TrajectorySampler(const TrajectoryParametrisation& param, std::uint64_t seed,
                                     int pointCount)
    : param_(param), seed_(seed), points_(makePoints(param, pointCount)) {}

std::uint64_t TrajectorySampler::splitmix64(std::uint64_t x) {
  x += kGolden;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t TrajectorySampler::word(std::uint64_t id, std::uint64_t stream,
                                      std::uint64_t counter) const {
  const std::uint64_t key = splitmix64(splitmix64(seed_) ^ id);
  const std::uint64_t streamKey = splitmix64(key + stream * kGolden);
  return splitmix64(streamKey + counter * kGolden);
}

std::uint64_t TrajectorySampler::uniformIndex(std::uint64_t id, std::uint64_t stream,
                                              std::uint64_t& counter, std::uint64_t n) const {
  // Accept words >= 2^64 mod n so that the accepted range is a multiple of n.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t w = word(id, stream, counter++);
    if (w >= threshold) return w % n;
  }
}

TrajectorySampler::Candidate TrajectorySampler::candidate(std::uint64_t id) const {
  const auto n = static_cast<std::uint64_t>(points_.size());
  std::uint64_t counter = 0;
  const std::uint64_t s = uniformIndex(id, kEndpointStream, counter, n);
  std::uint64_t e = uniformIndex(id, kEndpointStream, counter, n - 1);
  if (e >= s) ++e;  // uniform over the points other than s
  Candidate c;
  c.id = id;
  c.startIndex = static_cast<int>(s);
  c.endIndex = static_cast<int>(e);
  c.start = points_[s];
  c.end = points_[e];
  return c;
}

std::vector<double> TrajectorySampler::lengthFractions(std::uint64_t id, int rows) const {
  if (rows < 1) {
    throw CostError("TrajectorySampler::lengthFractions: rows must be >= 1, got " +
                    std::to_string(rows));
  }
  std::vector<double> f(static_cast<std::size_t>(rows));
  for (int i = 0; i + 1 < rows; ++i) {
    // 53 random bits mapped to (0, 1]: (k + 1) / 2^53 for k in [0, 2^53).
    const std::uint64_t k = word(id, kLengthStream, static_cast<std::uint64_t>(i)) >> 11;
    f[static_cast<std::size_t>(i)] = static_cast<double>(k + 1) * 0x1.0p-53;
  }
  f.back() = 1.0;
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace ompl_deform::cost
