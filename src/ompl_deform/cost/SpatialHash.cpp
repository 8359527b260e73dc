#include "ompl_deform/cost/SpatialHash.h"
#include "ompl_deform/cost/CostError.h"

#include <cmath>
#include <stdexcept>

namespace ompl_deform::cost {

SpatialHash::SpatialHash(double cellSize, int buckets)
    : cellSize_(cellSize), start_(std::max(buckets, 1) + 1, 0) {
  if (!(cellSize > 0) || !std::isfinite(cellSize))
    throw CostError("SpatialHash: cell size must be finite and > 0");
}

std::size_t SpatialHash::bucketOf(long ix, long iy, long iz) const {
  const auto h = static_cast<std::size_t>((ix * 73856093L) ^ (iy * 19349663L) ^ (iz * 83492791L));
  return h % (start_.size() - 1);
}

void SpatialHash::build(const Eigen::VectorXd& p) {
  copy_ = p;
  const int n = static_cast<int>(p.size() / 3);
  const size_t nb = start_.size() - 1;
  std::vector<size_t> bucket(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c = (p.segment<3>(3 * i) / cellSize_).array().floor();
    bucket[i] =
        bucketOf(static_cast<long>(c.x()), static_cast<long>(c.y()), static_cast<long>(c.z()));
    ++start_[bucket[i] + 1];
  }
  for (size_t b = 0; b < nb; ++b) start_[b + 1] += start_[b];
  entries_.assign(n, 0);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) entries_[fill[bucket[i]]++] = i;
}

void SpatialHash::query(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        std::vector<int>& out) const {
  const Eigen::Vector3d a = (lo / cellSize_).array().floor(), b = (hi / cellSize_).array().floor();
  const long cells = static_cast<long>((b - a + Eigen::Vector3d::Ones()).prod());
  if (cells > static_cast<long>(start_.size())) {  // the box covers more cells than buckets
    for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
      const Eigen::Vector3d q = copy_.segment<3>(3 * i);
      if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) out.push_back(i);
    }
    return;
  }
  std::vector<size_t> seen;
  for (long ix = static_cast<long>(a.x()); ix <= static_cast<long>(b.x()); ++ix)
    for (long iy = static_cast<long>(a.y()); iy <= static_cast<long>(b.y()); ++iy)
      for (long iz = static_cast<long>(a.z()); iz <= static_cast<long>(b.z()); ++iz) {
        const size_t bk = bucketOf(ix, iy, iz);
        bool dup = false;
        for (size_t s : seen) dup = dup || s == bk;  // cells may share a bucket
        if (dup) continue;
        seen.push_back(bk);
        for (int k = start_[bk]; k < start_[bk + 1]; ++k) {
          const int i = entries_[k];
          const Eigen::Vector3d q = copy_.segment<3>(3 * i);
          if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) out.push_back(i);
        }
      }
}

}  // namespace ompl_deform::cost
