#include "ompl_deform/navigation/NavigationSimulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "ompl_deform/navigation/NavigationError.h"

namespace ompl_deform::navigation {
namespace {

using Action = ExecutionMonitor::Action;

double distanceToLegSurface(const Eigen::Vector2d& p, const Person& person) {
  const auto [l, r] = person.legs();
  return std::min((p - l).norm(), (p - r).norm()) - person.legRadius;
}

Eigen::Vector2d scannerPosition(const Eigen::Vector3d& pose, const LaserSettings& s) {
  const double c = std::cos(pose.z()), sn = std::sin(pose.z());
  return pose.head<2>() + Eigen::Vector2d(c * s.mountOffset.x() - sn * s.mountOffset.y(),
                                          sn * s.mountOffset.x() + c * s.mountOffset.y());
}

// Whether any of \p points within \p range of \p robot lies within \p clearance of the path
// after arc length \p from.
bool blocks(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& robot, double range,
            const PurePursuit& follower, double from, double clearance) {
  const double step = 0.05;
  for (double s = from; s <= follower.length() + step; s += step) {
    const Eigen::Vector2d q = follower.pointAt(s);
    for (const auto& p : points)
      if ((p - q).norm() < clearance && (p - robot).norm() < range) return true;
  }
  return false;
}

}  // namespace

NavigationSimulation::NavigationSimulation(NavigationSetupPtr setup,
                                           std::vector<BeamClassifier::PlacedModel> models,
                                           const Settings& settings)
    : setup_(std::move(setup)), settings_(settings), planTrack_(settings.follower) {
  if (!setup_) throw NavigationError("navigation simulation: null setup");
  if (!(settings_.timeStep > 0) || !(settings_.maxTime > 0))
    throw NavigationError("navigation simulation: timeStep and maxTime must be positive");
  const planning::Scene& scene = setup_->scene();
  plan_ = planFrom(setup_->map(), {scene.start[0], scene.start[1], 0.0});
  if (plan_.empty())
    throw NavigationError(scene.source + ": no path from 'start' to 'goal' on the map");
  planTrack_.setPath(plan_);
  std::vector<Eigen::Vector3d> path3;
  for (const auto& p : plan_) path3.emplace_back(p.x(), p.y(), scene.planeHeight);
  if (!scene.deformables.empty()) {
    const TraversalRecorder objects = TraversalRecorder::fromSetup(*setup_, plan_, settings_.laser);
    for (const auto& o : objects.objects())
      sections_.emplace_back(o.simulator, o.pose, path3,
                             TraversalRecorder::scanHeight(o.simulator->object(), o.pose,
                                                           settings_.laser.mountHeight));
  }
  mapScanner_ = std::make_shared<const LaserSimulator>(setup_->map(), settings_.laser);
  setModels(std::move(models));
}

void NavigationSimulation::setModels(std::vector<BeamClassifier::PlacedModel> models) {
  classifier_ = std::make_shared<const BeamClassifier>(
      mapScanner_, BeamModel(settings_.beamModel, settings_.laser.maxRange), std::move(models));
}

std::vector<Eigen::Vector2d> NavigationSimulation::typicalTrajectory(NavigationSetupPtr setup,
                                                                     Settings settings,
                                                                     std::uint32_t seed) {
  settings.oracle = true;
  settings.runLocalization = false;
  settings.recordBeams = false;
  const NavigationSimulation sim(std::move(setup), {}, settings);
  std::vector<Eigen::Vector2d> trace;
  for (const auto& s : sim.run({}, seed).steps)
    if (trace.empty() || (s.truePose.head<2>() - trace.back()).norm() > 1e-6)
      trace.push_back(s.truePose.head<2>());
  return trace;
}

BeamClassifier::PlacedModel NavigationSimulation::learnModel(
    const NavigationSetup& setup, const std::vector<Eigen::Vector2d>& plan,
    const LaserSettings& laser, unsigned traversals, unsigned seed,
    const TraversalSettings& variation, double halfSize) {
  const TraversalRecorder recorder = TraversalRecorder::fromSetup(setup, plan, laser, variation);
  auto model = std::make_shared<const DeformableSensorModel>(learnSensorModel(
      recorder.record(plan, traversals, seed), setup.map()->resolution(), halfSize));
  return {model, recorder.objects().at(recorder.reference()).pose};
}

BeamClassifier::PlacedModel NavigationSimulation::learnModels(unsigned traversals,
                                                              std::uint32_t seed) {
  const auto typical = typicalTrajectory(setup_, settings_, seed);
  // The variation of the traversals, fixed here: 3 cm lateral offset, 0.03 rad heading noise,
  // a scan every 5 cm.
  TraversalSettings variation;
  variation.lateralSd = 0.03;
  variation.headingSd = 0.03;
  variation.scanSpacing = 0.05;
  BeamClassifier::PlacedModel m =
      learnModel(*setup_, typical, settings_.laser, traversals, seed, variation);
  setModels({m});
  return m;
}

void NavigationSimulation::useModel(DeformableSensorModelConstPtr model) {
  const TraversalRecorder r = TraversalRecorder::fromSetup(*setup_, plan_, settings_.laser);
  setModels({{std::move(model), r.objects().at(r.reference()).pose}});
}

std::vector<Eigen::Vector2d> NavigationSimulation::planFrom(const OccupancyGridConstPtr& map,
                                                            const Eigen::Vector3d& start) const {
  GridPlannerPtr planner;
  const auto ss = setup_->makeSetup(map, start, settings_.alpha, &planner);
  std::vector<Eigen::Vector2d> out;
  if (ss->solve(10.0) != ompl::base::PlannerStatus::EXACT_SOLUTION) return out;
  const auto& path = ss->getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    out.push_back(setup_->space().geometry()->position(path.getState(i)).head<2>());
  return out;
}

std::vector<Segment> NavigationSimulation::sections(const Eigen::Vector2d& position,
                                                    double progress) const {
  const bool onPlan = planTrack_.distanceToPath(position) <= settings_.sectionTolerance;
  std::vector<Segment> out;
  for (const auto& s : sections_) {
    const auto segs = onPlan ? s.sectionAt(progress) : s.restSection();
    out.insert(out.end(), segs.begin(), segs.end());
  }
  return out;
}

NavigationSimulation::Run NavigationSimulation::run(const std::vector<WalkingPerson>& people,
                                                    std::uint32_t seed) const {
  const Settings& st = settings_;
  const planning::Scene& scene = setup_->scene();
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Run run;
  Eigen::Vector3d pose(
      scene.start[0] + st.startNoise.x() * gauss(rng),
      scene.start[1] + st.startNoise.y() * gauss(rng),
      (scene.start.size() > 2 ? scene.start[2] : 0.0) + st.startNoise.z() * gauss(rng));
  PurePursuit follower(st.follower), track = planTrack_;
  follower.setPath(plan_);
  run.paths.push_back(plan_);
  const ExecutionMonitor monitor(st.stopDistance, st.unexpectedMargin, st.minCluster);
  const BeamModel beamModel(st.beamModel, st.laser.maxRange);
  MonteCarloLocalization mcl(mapScanner_, beamModel, st.localization, seed + 1);
  MonteCarloLocalization mclAll(mapScanner_, beamModel, st.localization, seed + 2);
  const Eigen::Vector3d spread = st.startNoise.cwiseMax(Eigen::Vector3d::Constant(0.02));
  mcl.initialise(pose, spread);
  mclAll.initialise(pose, spread);
  LaserSimulator world(setup_->map(), st.laser);
  const double r = setup_->robotRadius();
  bool stopped = false, inCollision = false;
  std::vector<bool> stepping(people.size(), false);  // stepping around the robot
  double errorSum = 0, errorSumAll = 0, zoneSum = 0, zoneSumAll = 0;
  std::size_t zoneSteps = 0, mostDeformable = 0;
  bool pictureIsStop = false;
  const auto maxSteps = static_cast<std::size_t>(std::ceil(st.maxTime / st.timeStep));
  for (std::size_t k = 0; k <= maxSteps; ++k) {
    Step step;
    step.time = k * st.timeStep;
    step.truePose = pose;
    std::vector<Person> now;
    for (std::size_t i = 0; i < people.size(); ++i) {
      Person p = people[i].at(step.time);
      // A walking person steps around a robot that stopped (keeping 0.1 m off its disc) and
      // stays clear of it until past it.
      const Eigen::Vector2d off = p.position - pose.head<2>();
      const double keep = r + 0.1 + p.legRadius + std::hypot(p.legSeparation / 2, p.legOffset);
      const bool walking = (people[i].at(step.time - st.timeStep).position - p.position).norm() > 0;
      stepping[i] = off.norm() < keep && off.norm() > 0 && walking && (stopped || stepping[i]);
      if (stepping[i]) p.position = pose.head<2>() + off.normalized() * keep;
      now.push_back(p);
    }
    const double progress = track.project(pose.head<2>());
    world.setPeople(now);
    world.setDeformableSections(sections(pose.head<2>(), progress));
    const LaserScan scan = world.scan(pose, &rng);
    std::vector<bool> deformable(scan.beams.size());
    if (st.oracle)
      for (std::size_t i = 0; i < deformable.size(); ++i)
        deformable[i] = scan.beams[i].label == BeamClass::Deformable;
    else
      deformable = classifier_->classify(scan, pose);
    for (std::size_t i = 0; i < scan.beams.size(); ++i) {
      const Beam& b = scan.beams[i];
      if (b.label == BeamClass::Deformable) {
        ++run.deformableBeams;
        run.deformableHits += deformable[i];
      } else if (b.label != BeamClass::Nothing) {
        ++run.otherBeams;
        run.falseDeformable += deformable[i];
      }
    }
    // Localisation: the scan at this pose.
    if (st.runLocalization) {
      mcl.update(scan, deformable);
      mclAll.update(scan);
      step.mclPose = mcl.estimate();
      step.mclAllBeamsPose = mclAll.estimate();
      const double e = (step.mclPose - pose).head<2>().norm();
      const double eAll = (step.mclAllBeamsPose - pose).head<2>().norm();
      errorSum += e;
      errorSumAll += eAll;
      bool inZone = false;
      for (const auto& d : scene.deformables)
        inZone |= (d.pose.translation().head<2>() - pose.head<2>()).norm() < st.curtainZone;
      if (inZone) {
        ++zoneSteps;
        zoneSum += e;
        zoneSumAll += eAll;
        run.curtainMaxError = std::max(run.curtainMaxError, e);
        run.curtainMaxErrorAllBeams = std::max(run.curtainMaxErrorAllBeams, eAll);
      }
    }
    // Execution monitor.
    const ExecutionMonitor::Decision d = monitor.decide(scan, deformable, *mapScanner_);
    step.decision = d.action;
    step.nearest = d.nearest;
    step.nearestBeam = d.nearestBeam;
    bool stopNow = d.action == Action::Stop;
    if (d.action == Action::Replan && blocks(d.obstacles, pose.head<2>(), st.replanRange, follower,
                                             follower.progress(), r + st.replanMargin)) {
      auto map = std::make_shared<OccupancyGrid>(*setup_->map());
      ExecutionMonitor::insertObstacles(*map, d.obstacles);
      auto path = planFrom(map, pose);
      if (path.empty()) {
        stopNow = true;  // no way around now: wait
      } else {
        follower.setPath(path);
        run.paths.push_back(std::move(path));
        step.replanned = true;
        ++run.replans;
      }
    }
    if (stopNow && !stopped) {
      ++run.stops;
      const Eigen::Vector2d sp = scannerPosition(pose, st.laser);
      bool person = false;
      for (const auto& p : now)
        person |= distanceToLegSurface(sp, p) < st.stopDistance + 3 * st.laser.rangeNoise;
      run.needlessStops += !person;
    }
    stopped = stopNow;
    // Collisions with people.
    for (const auto& p : now) {
      const auto [a, b] = p.legs();
      step.collision |=
          std::min((a - pose.head<2>()).norm(), (b - pose.head<2>()).norm()) < r + p.legRadius;
    }
    run.collisions += step.collision && !inCollision;
    step.people = now;
    inCollision = step.collision;
    // The picture's scan.
    const auto nDef = static_cast<std::size_t>(
        std::count_if(scan.beams.begin(), scan.beams.end(),
                      [](const Beam& b) { return b.label == BeamClass::Deformable; }));
    if (!pictureIsStop && ((stopNow && !people.empty()) || nDef > mostDeformable || k == 0)) {
      pictureIsStop = stopNow && !people.empty();
      mostDeformable = std::max(mostDeformable, nDef);
      run.pictureScan = scan;
      run.pictureStep = k;
      run.pictureSections = world.deformableSections();
      run.picturePeople = now;
    }
    if (st.recordBeams) {
      step.deformable = deformable;
      for (const auto& b : scan.beams) step.labels.push_back(b.label);
    }
    run.steps.push_back(std::move(step));
    if (follower.done()) {
      run.reachedGoal = true;
      break;
    }
    if (k == maxSteps) break;
    // Drive and integrate the odometry.
    const PurePursuit::Command cmd = stopNow ? PurePursuit::Command() : follower.command(pose);
    const Eigen::Vector3d next = PurePursuit::integrate(pose, cmd, st.timeStep);
    if (st.runLocalization) {
      const double c = std::cos(pose.z()), sn = std::sin(pose.z());
      const Eigen::Vector2d dw = next.head<2>() - pose.head<2>();
      Eigen::Vector3d delta(c * dw.x() + sn * dw.y(), -sn * dw.x() + c * dw.y(),
                            std::remainder(next.z() - pose.z(), 2 * M_PI));
      const double trans = delta.head<2>().norm();
      delta.x() += st.odometryTranslationNoise * trans * gauss(rng);
      delta.y() += st.odometryTranslationNoise * trans * gauss(rng);
      delta.z() += st.odometryRotationNoise * (std::abs(delta.z()) + trans) * gauss(rng);
      mcl.predict(delta);
      mclAll.predict(delta);
    }
    pose = next;
  }
  run.time = run.steps.back().time;
  const double n = static_cast<double>(run.steps.size());
  run.meanError = errorSum / n;
  run.meanErrorAllBeams = errorSumAll / n;
  if (zoneSteps > 0) {
    run.curtainError = zoneSum / zoneSteps;
    run.curtainErrorAllBeams = zoneSumAll / zoneSteps;
  }
  return run;
}

}  // namespace ompl_deform::navigation
