#include "ompl_deform/navigation/DeformableSensorModel.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"

namespace ompl_deform::navigation {
namespace {

const char* kMagic = "ompl_deform_sensor_model";

}  // namespace

DeformableSensorModel::DeformableSensorModel(double resolution, double halfSize, unsigned beams,
                                             double direction)
    : resolution_(resolution), halfSize_(halfSize), beams_(beams), direction_(direction) {
  if (!(resolution > 0) || !(halfSize > 0) || !std::isfinite(halfSize) || beams == 0 ||
      !std::isfinite(direction) || halfSize / resolution > 1e5)
    throw NavigationError(
        "sensor model: resolution and half size must be positive (at most 1e5 cells per side), "
        "beams at least 1, direction finite");
  side_ = static_cast<long>(std::ceil(2 * halfSize / resolution - 1e-9));
}

long DeformableSensorModel::cellOf(const Eigen::Vector3d& robotPose,
                                   const Eigen::Isometry3d& objectPose) const {
  const Eigen::Vector3d local =
      objectPose.inverse() *
      Eigen::Vector3d(robotPose.x(), robotPose.y(), objectPose.translation().z());
  const Eigen::Vector3d heading =
      objectPose.linear().transpose() *
      Eigen::Vector3d(std::cos(robotPose.z()), std::sin(robotPose.z()), 0);
  const double off = std::remainder(std::atan2(heading.y(), heading.x()) - direction_, 2 * M_PI);
  if (std::abs(off) > M_PI / 4) return -1;
  const double fx = std::floor((local.x() + halfSize_) / resolution_);
  const double fy = std::floor((local.y() + halfSize_) / resolution_);
  if (!(fx >= 0 && fy >= 0 && fx < side_ && fy < side_)) return -1;
  return static_cast<long>(fy) * side_ + static_cast<long>(fx);
}

bool DeformableSensorModel::add(const LaserScan& scan, const Eigen::Vector3d& robotPose,
                                const Eigen::Isometry3d& objectPose) {
  if (scan.beams.size() != beams_)
    throw NavigationError("sensor model: a scan of " + std::to_string(scan.beams.size()) +
                          " beams, the model has " + std::to_string(beams_));
  const long cell = cellOf(robotPose, objectPose);
  if (cell < 0) return false;
  for (unsigned i = 0; i < beams_; ++i) {
    Stats& s = stats_[{cell, i}];
    if (scan.beams[i].label == BeamClass::Deformable) {
      ++s.hit;
      s.sum += scan.beams[i].range;
      s.sumSq += scan.beams[i].range * scan.beams[i].range;
    } else {
      ++s.miss;
    }
  }
  return true;
}

bool DeformableSensorModel::visited(long cell) const {
  const auto it = stats_.lower_bound({cell, 0u});
  return it != stats_.end() && it->first.first == cell;
}

long DeformableSensorModel::nearestVisited(long cell, unsigned radius) const {
  if (cell < 0 || cell >= side_ * side_) return -1;
  if (visited(cell)) return cell;
  const long cx = cell % side_, cy = cell / side_, r = static_cast<long>(radius);
  long best = -1, bestDist = 0;
  for (long y = std::max(0L, cy - r); y <= std::min(side_ - 1, cy + r); ++y)
    for (long x = std::max(0L, cx - r); x <= std::min(side_ - 1, cx + r); ++x) {
      const long d = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (visited(y * side_ + x) && (best < 0 || d < bestDist)) {
        best = y * side_ + x;
        bestDist = d;
      }
    }
  return best;
}

DeformableSensorModel::Stats DeformableSensorModel::stats(long cell, unsigned beam) const {
  const auto it = stats_.find({cell, beam});
  return it == stats_.end() ? Stats{} : it->second;
}

double DeformableSensorModel::prior(long cell, unsigned beam, double pseudoCount) const {
  const Stats s = stats(cell, beam);
  return s.hit + s.miss == 0 ? 0.0 : (s.hit + pseudoCount) / (s.hit + s.miss + 2 * pseudoCount);
}

bool DeformableSensorModel::gaussian(long cell, unsigned beam, double& mean,
                                     double& variance) const {
  const Stats s = stats(cell, beam);
  if (s.hit == 0) return false;
  mean = s.sum / s.hit;
  variance = std::max(kMinVariance, s.sumSq / s.hit - mean * mean);
  return true;
}

double DeformableSensorModel::likelihood(long cell, unsigned beam, double z) const {
  double mean = 0, var = 0;
  if (!gaussian(cell, beam, mean, var)) return 0;
  return std::exp(-0.5 * (z - mean) * (z - mean) / var) / std::sqrt(2 * M_PI * var);
}

void DeformableSensorModel::write(const std::string& path) const {
  try {
    util::AtomicFileWriter w(path);
    auto& o = w.stream();
    o.precision(17);
    o << kMagic << " " << kVersion << "\n"
      << resolution_ << " " << halfSize_ << " " << beams_ << " " << direction_ << " "
      << stats_.size() << "\n";
    for (const auto& [key, s] : stats_)
      o << key.first << " " << key.second << " " << s.hit << " " << s.miss << " " << s.sum << " "
        << s.sumSq << "\n";
    w.commit();
  } catch (const fem::FemError& e) {
    throw NavigationError(e.what());
  }
}

DeformableSensorModel DeformableSensorModel::read(const std::string& path) {
  std::string text;
  try {
    text = util::InputFile::readAll(path, util::InputFile::kMaxDataBytes, "sensor model");
  } catch (const util::IoError& e) {
    throw NavigationError(e.what());
  }
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) -> NavigationError {
    return NavigationError(path + ":" + std::to_string(lineNo) + ": " + what);
  };
  auto next = [&](std::istringstream& fields) {
    ++lineNo;
    if (!std::getline(in, line)) throw fail("unexpected end of file");
    fields.clear();
    fields.str(line);
  };
  std::istringstream f;
  next(f);
  std::string magic;
  int version = 0;
  if (!(f >> magic >> version) || magic != kMagic)
    throw fail("not a sensor model file (expected '" + std::string(kMagic) + " <version>')");
  if (version != kVersion)
    throw fail("sensor model version " + std::to_string(version) + " (this build reads " +
               std::to_string(kVersion) + ")");
  next(f);
  double res = 0, half = 0, dir = 0;
  unsigned beams = 0;
  std::size_t n = 0;
  if (!(f >> res >> half >> beams >> dir >> n))
    throw fail("bad header (resolution half_size beams direction entries)");
  DeformableSensorModel m = [&] {
    try {
      return DeformableSensorModel(res, half, beams, dir);
    } catch (const NavigationError& e) {
      throw fail(e.what());
    }
  }();
  if (!util::InputFile::fits(n, 12, text.size())) throw fail("entry count larger than the file");
  for (std::size_t k = 0; k < n; ++k) {
    next(f);
    long cell = 0;
    unsigned beam = 0;
    Stats s;
    if (!(f >> cell >> beam >> s.hit >> s.miss >> s.sum >> s.sumSq))
      throw fail("bad entry (cell beam hit miss sum sum_sq)");
    if (cell < 0 || cell >= m.side_ * m.side_ || beam >= beams || !std::isfinite(s.sum) ||
        !std::isfinite(s.sumSq) || s.sum < 0 || s.sumSq < 0)
      throw fail("entry out of range");
    if (!m.stats_.emplace(std::make_pair(cell, beam), s).second) throw fail("repeated entry");
  }
  return m;
}

}  // namespace ompl_deform::navigation
