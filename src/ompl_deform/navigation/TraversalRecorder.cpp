#include "ompl_deform/navigation/TraversalRecorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_deform/navigation/DeformedSection.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/navigation/NavigationSetup.h"
#include "ompl_deform/planning/SceneSetup.h"

namespace ompl_deform::navigation {
namespace {

// Closest point of the polyline to p: segment index and parameter in [0, 1].
std::pair<std::size_t, double> nearestOnPath(const std::vector<Eigen::Vector2d>& path,
                                             const Eigen::Vector2d& p) {
  std::pair<std::size_t, double> best{0, 0.0};
  double bestDist = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - path[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (path[i] + t * d - p).norm();
    if (dist < bestDist) {
      bestDist = dist;
      best = {i, t};
    }
  }
  return best;
}

double distanceToPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  const auto [i, t] = nearestOnPath(path, p);
  return (path[i] + t * (path[i + 1] - path[i]) - p).norm();
}

// Robot poses (x, y, heading) every spacing m along the polyline, its end included.
std::vector<Eigen::Vector3d> posesAlong(const std::vector<Eigen::Vector2d>& path, double spacing,
                                        std::vector<double>& arcLength) {
  std::vector<Eigen::Vector3d> poses;
  double start = 0;  // arc length at the start of the current segment
  double next = 0;   // arc length of the next scan
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double len = d.norm();
    if (len == 0) continue;
    const double heading = std::atan2(d.y(), d.x());
    const bool last = i + 2 == path.size();
    while (next < start + len || (last && next <= start + len + 1e-9)) {
      const Eigen::Vector2d p = path[i] + d * std::min(1.0, (next - start) / len);
      poses.emplace_back(p.x(), p.y(), heading);
      arcLength.push_back(next);
      next += spacing;
    }
    start += len;
  }
  return poses;
}

}  // namespace

void TraversalSettings::validate() const {
  auto check = [](bool ok, const char* field) {
    if (!ok) throw NavigationError(std::string("traversal settings: invalid '") + field + "'");
  };
  check(lateralSd >= 0 && std::isfinite(lateralSd), "lateral_sd");
  check(headingSd >= 0 && std::isfinite(headingSd), "heading_sd");
  check(scanSpacing > 0 && std::isfinite(scanSpacing), "scan_spacing");
  check(people <= 100, "people");
  check(personRange > 0 && std::isfinite(personRange), "person_range");
  check(personClearance >= 0 && std::isfinite(personClearance), "person_clearance");
  check(walkSpeed >= 0 && std::isfinite(walkSpeed), "walk_speed");
}

TraversalRecorder::TraversalRecorder(OccupancyGridConstPtr map,
                                     std::vector<DeformablePlacement> objects,
                                     std::size_t reference, const LaserSettings& laser,
                                     const TraversalSettings& settings)
    : map_(std::move(map)),
      objects_(std::move(objects)),
      reference_(reference),
      laser_(laser),
      settings_(settings) {
  laser_.validate();
  settings_.validate();
  if (objects_.empty()) throw NavigationError("traversal recorder: no deformable object");
  for (const auto& o : objects_)
    if (!o.simulator) throw NavigationError("traversal recorder: an object without a simulator");
  if (reference_ >= objects_.size())
    throw NavigationError("traversal recorder: reference object " + std::to_string(reference_) +
                          " of " + std::to_string(objects_.size()));
}

TraversalRecorder TraversalRecorder::fromSetup(const NavigationSetup& setup,
                                               const std::vector<Eigen::Vector2d>& trajectory,
                                               const LaserSettings& laser,
                                               const TraversalSettings& settings) {
  const planning::Scene& scene = setup.scene();
  if (scene.deformables.empty())
    throw NavigationError(scene.source + ": the scene has no deformable object");
  if (trajectory.size() < 2)
    throw NavigationError("traversal recorder: a trajectory of < 2 points");
  std::vector<DeformablePlacement> objects;
  std::size_t reference = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& d : scene.deformables) {
    cost::DeformableObjectConstPtr object;
    try {
      object = planning::SceneSetup::readObject(scene, d);
    } catch (const std::exception& e) {
      throw NavigationError(e.what());
    }
    auto sim = std::make_shared<const cost::ContactSimulator>(
        object, planning::SceneSetup::simulationRobot(scene, *object));
    const double dist = distanceToPath(trajectory, d.pose.translation().head<2>());
    if (dist < nearest) {
      nearest = dist;
      reference = objects.size();
    }
    objects.push_back({sim, d.pose});
  }
  return TraversalRecorder(setup.map(), std::move(objects), reference, laser, settings);
}

double TraversalRecorder::scanHeight(const cost::DeformableObject& object,
                                     const Eigen::Isometry3d& pose, double mountHeight) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& n : object.mesh.nodes()) lowest = std::min(lowest, (pose * n).z());
  return lowest + mountHeight;
}

void TraversalRecorder::placePeople(const std::vector<Eigen::Vector3d>& poses, double speed,
                                    std::mt19937& rng, Traversal& out) const {
  const Eigen::Isometry3d& object = objects_[reference_].pose;
  std::uniform_real_distribution<double> side(-settings_.personRange, settings_.personRange);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> walk(0.0, settings_.walkSpeed);
  for (unsigned k = 0; k < settings_.people; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < 1000 && !placed; ++attempt) {
      Person p;
      p.position = (object * Eigen::Vector3d(side(rng), side(rng), 0)).head<2>();
      p.heading = angle(rng);
      const double v = walk(rng);
      const Eigen::Vector2d velocity =
          v * Eigen::Vector2d(std::cos(p.heading), std::sin(p.heading));
      placed = true;
      for (std::size_t i = 0; i < poses.size() && placed; ++i) {
        Person now = p;
        now.position += velocity * (i * settings_.scanSpacing / speed);
        const auto [l, r] = now.legs();
        const bool free = !map_ || (map_->isFreeAt(l) && map_->isFreeAt(r));
        placed = free && distanceToPath(out.path, now.position) >= settings_.personClearance;
      }
      if (placed) {
        out.people.push_back(p);
        out.speeds.push_back(v);
      }
    }
    if (!placed)
      throw NavigationError("traversal recorder: no free place for person " + std::to_string(k) +
                            " within " + std::to_string(settings_.personRange) +
                            " m of the object and " + std::to_string(settings_.personClearance) +
                            " m of the path");
  }
}

Traversal TraversalRecorder::record(const std::vector<Eigen::Vector2d>& trajectory,
                                    std::mt19937& rng) const {
  double length = 0;
  for (std::size_t i = 0; i + 1 < trajectory.size(); ++i) {
    if (!trajectory[i].allFinite() || !trajectory[i + 1].allFinite())
      throw NavigationError("traversal recorder: a trajectory point is not finite");
    length += (trajectory[i + 1] - trajectory[i]).norm();
  }
  if (trajectory.size() < 2 || !(length > 0))
    throw NavigationError("traversal recorder: the trajectory needs >= 2 distinct points");
  const Eigen::Isometry3d& object = objects_[reference_].pose;
  const auto [seg, t] = nearestOnPath(trajectory, object.translation().head<2>());
  const Eigen::Vector2d pivot = trajectory[seg] + t * (trajectory[seg + 1] - trajectory[seg]);
  const Eigen::Vector2d dir = (trajectory[seg + 1] - trajectory[seg]).normalized();
  const Eigen::Vector3d local = object.linear().transpose() * Eigen::Vector3d(dir.x(), dir.y(), 0);

  Traversal out;
  out.direction = std::atan2(local.y(), local.x());
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double offset = settings_.lateralSd * gauss(rng);
  const Eigen::Rotation2Dd turn(settings_.headingSd * gauss(rng));
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  for (const auto& p : trajectory) out.path.push_back(pivot + turn * (p - pivot) + offset * normal);

  std::vector<double> arcLength;
  const std::vector<Eigen::Vector3d> poses = posesAlong(out.path, settings_.scanSpacing, arcLength);
  const double speed = objects_[reference_].simulator->settings().speed;
  placePeople(poses, speed, rng, out);

  std::vector<DeformedSection> sections;
  for (const auto& o : objects_) {
    std::vector<Eigen::Vector3d> path3;
    for (const auto& p : out.path) path3.emplace_back(p.x(), p.y(), o.pose.translation().z());
    sections.emplace_back(o.simulator, o.pose, path3,
                          scanHeight(o.simulator->object(), o.pose, laser_.mountHeight));
  }
  LaserSimulator laser(map_, laser_);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::vector<Segment> cut;
    for (const auto& s : sections) {
      const auto part = s.sectionAt(arcLength[i]);
      cut.insert(cut.end(), part.begin(), part.end());
    }
    laser.setDeformableSections(std::move(cut));
    std::vector<Person> people = out.people;
    for (std::size_t k = 0; k < people.size(); ++k)
      people[k].position +=
          out.speeds[k] * (arcLength[i] / speed) *
          Eigen::Vector2d(std::cos(people[k].heading), std::sin(people[k].heading));
    laser.setPeople(std::move(people));
    out.scans.push_back({poses[i], object, laser.scan(poses[i], &rng)});
  }
  return out;
}

std::vector<Traversal> TraversalRecorder::record(const std::vector<Eigen::Vector2d>& trajectory,
                                                 unsigned count, unsigned seed) const {
  std::vector<Traversal> out;
  for (unsigned i = 0; i < count; ++i) {
    std::seed_seq seq{seed, i};
    std::mt19937 rng(seq);
    out.push_back(record(trajectory, rng));
  }
  return out;
}

DeformableSensorModel learnSensorModel(const std::vector<Traversal>& recordings, double resolution,
                                       double halfSize) {
  const LabelledScan* first = nullptr;
  for (const auto& r : recordings)
    if (!r.scans.empty() && !first) first = &r.scans.front();
  if (!first) throw NavigationError("sensor model learning: no recorded scan");
  const auto beams = static_cast<unsigned>(first->scan.beams.size());
  DeformableSensorModel model(resolution, halfSize, beams, recordings.front().direction);
  for (const auto& r : recordings)
    for (const auto& s : r.scans) model.add(s.scan, s.robotPose, s.objectPose);
  return model;
}

}  // namespace ompl_deform::navigation
