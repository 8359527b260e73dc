#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "ompl_deform/navigation/BeamClassifier.h"
#include "ompl_deform/navigation/BeamModel.h"
#include "ompl_deform/navigation/DeformedSection.h"
#include "ompl_deform/navigation/ExecutionMonitor.h"
#include "ompl_deform/navigation/LaserSimulator.h"
#include "ompl_deform/navigation/MonteCarloLocalization.h"
#include "ompl_deform/navigation/NavigationSetup.h"
#include "ompl_deform/navigation/PurePursuit.h"
#include "ompl_deform/navigation/TraversalRecorder.h"
#include "ompl_deform/navigation/WalkingPerson.h"

namespace ompl_deform::navigation {

/** \brief The closed loop of thesis 6.4.2 / 6.5.2 in simulation, at a fixed time step: the
    GridPlanner's path (NavigationSetup) followed by PurePursuit on a differential-drive robot;
    every step a LaserSimulator scan (range noise) of the static map, the people (WalkingPerson)
    and the curtains' deformed sections; BeamClassifier (Eq. 6.4) with the learnt models; the
    ExecutionMonitor ignores deformable beams, stops while another unexpected beam is closer
    than the stop distance (and goes on once it is not), and otherwise inserts the unexpected
    returns into a copy of the static map and replans from the robot's pose when they come
    within the robot radius plus a margin of the remaining path (each replan starts from the
    static map with the current scan's returns, so people who walked on leave no trace). Two
    Monte Carlo localisations run alongside on odometry with noise, one leaving the beams
    classified deformable out, one using all beams; their errors are logged. A walking person
    steps around a robot that has stopped (keeping 0.1 m off its disc) instead of walking
    into it; a robot driving into a person, walking or standing, collides.

    Simplifications (stated): the controller, the classifier and the monitor use the true pose
    (the localisation is evaluated, not used); the deformed sections come from one contact
    simulation of each deformable along the first planned path, looked up by the robot's
    progress along that path (the rest shape while the robot is more than sectionTolerance off
    it). The constructor plans and simulates once; run() is const and thread safe. */
class NavigationSimulation {
 public:
  /** \brief Simulation settings. */
  struct Settings {
    /** \brief Time step in s. */
    double timeStep = 0.1;
    /** \brief Time limit per run in s. */
    double maxTime = 60;
    /** \brief alpha of Eq. 6.1 for planning and replanning. */
    double alpha = 0.0;
    /** \brief Path follower. */
    PurePursuit::Settings follower;
    /** \brief Laser (beams, noise, mounting). */
    LaserSettings laser;
    /** \brief Beam model of the static map (classifier and localisation). */
    BeamModel::Parameters beamModel;
    /** \brief Stop distance of the monitor in m. */
    double stopDistance = 0.5;
    /** \brief Margin below the map's expected range at which a return is unexpected, m. */
    double unexpectedMargin = 0.2;
    /** \brief Least run of adjacent unexpected beams that counts (ExecutionMonitor). */
    unsigned minCluster = 3;
    /** \brief Unexpected returns farther than this from the robot do not trigger a replan
        (m): they are looked at again as the robot comes closer. */
    double replanRange = 2.0;
    /** \brief Classify by the ground-truth labels instead of the learnt models (a perfect
        classifier: e.g. to record the robot's typical trajectory to learn the models on). */
    bool oracle = false;
    /** \brief Replan when an unexpected return lies within robot radius + this of the
        remaining path, m. */
    double replanMargin = 0.1;
    /** \brief Largest distance of the robot from the first plan at which the precomputed
        deformed section applies, m. */
    double sectionTolerance = 0.25;
    /** \brief Standard deviations of the initial pose error (x, y in m, yaw in rad). No
        error along x by default: the learnt model's cells start at the path's start. */
    Eigen::Vector3d startNoise{0.0, 0.02, 0.02};
    /** \brief Odometry noise: standard deviation per m travelled (translation) and per rad
        turned (rotation), as fractions. */
    double odometryTranslationNoise = 0.03, odometryRotationNoise = 0.03;
    /** \brief Localisation (particles, beam stride); runLocalization false skips it. */
    MonteCarloLocalization::Settings localization;
    /** \brief Run the two localisations. */
    bool runLocalization = true;
    /** \brief Localisation errors count as "passing the curtain" within this distance of a
        deformable's centre, m. */
    double curtainZone = 1.0;
    /** \brief Keep the per-beam records of every step. */
    bool recordBeams = true;
  };
  /** \brief One time step. */
  struct Step {
    /** \brief Time in s. */
    double time = 0;
    /** \brief True pose and the two localisations' estimates (x, y, yaw). */
    Eigen::Vector3d truePose = Eigen::Vector3d::Zero(), mclPose = Eigen::Vector3d::Zero(),
                    mclAllBeamsPose = Eigen::Vector3d::Zero();
    /** \brief The monitor's decision. */
    ExecutionMonitor::Action decision = ExecutionMonitor::Action::Continue;
    /** \brief A new path was planned at this step. */
    bool replanned = false;
    /** \brief Nearest unexpected return in m (infinity if none). */
    double nearest = 0;
    /** \brief Beam of the nearest unexpected return (-1 if none). */
    long nearestBeam = -1;
    /** \brief The robot's disc overlaps a leg. */
    bool collision = false;
    /** \brief The people as they were at this step (after stepping around the robot). */
    std::vector<Person> people;
    /** \brief Per beam: classified deformable, and the ground-truth label (if recorded). */
    std::vector<bool> deformable;
    /** \brief Ground-truth labels (if recorded). */
    std::vector<BeamClass> labels;
  };
  /** \brief One run. */
  struct Run {
    /** \brief The goal was reached within the time limit. */
    bool reachedGoal = false;
    /** \brief Time to the goal (or the time limit) in s. */
    double time = 0;
    /** \brief Collisions with people (steps entering an overlap of the robot and a leg). */
    unsigned collisions = 0;
    /** \brief Stops (steps entering the stop state); of them, those without a person within
        the stop distance (plus 3 range-noise deviations) of the scanner. */
    unsigned stops = 0, needlessStops = 0;
    /** \brief Replans. */
    unsigned replans = 0;
    /** \brief Mean and largest position error in m of the localisation leaving deformable beams
        out, and of the one using all beams, over the steps within curtainZone of a
        deformable; and the mean over all steps. */
    double curtainError = 0, curtainMaxError = 0, curtainErrorAllBeams = 0,
           curtainMaxErrorAllBeams = 0, meanError = 0, meanErrorAllBeams = 0;
    /** \brief Beams labelled deformable classified deformable / all beams labelled deformable;
        other beams classified deformable / all other beams with a return. */
    std::size_t deformableHits = 0, deformableBeams = 0, falseDeformable = 0, otherBeams = 0;
    /** \brief The steps. */
    std::vector<Step> steps;
    /** \brief Every path followed (the first plan, then each replan), world points. */
    std::vector<std::vector<Eigen::Vector2d>> paths;
    /** \brief A representative scan (the first stop's, else the one with most deformable
        beams), its step index and the deformed sections and people at that time. */
    LaserScan pictureScan;
    /** \brief Step of pictureScan. */
    std::size_t pictureStep = 0;
    /** \brief Sections at pictureScan. */
    std::vector<Segment> pictureSections;
    /** \brief People at pictureScan. */
    std::vector<Person> picturePeople;
  };

  /** \brief Simulation of \p setup's scene with one learnt \p models entry per sensor model
      placement (may be empty: no beam is deformable) and \p settings: plans the first path
      (NavigationError if there is none) and simulates each deformable along it. */
  NavigationSimulation(NavigationSetupPtr setup, std::vector<BeamClassifier::PlacedModel> models,
                       const Settings& settings);
  /** \brief Replace the learnt models (e.g. by learnModel() along plan()). */
  void setModels(std::vector<BeamClassifier::PlacedModel> models);
  /** \brief Classify with \p model placed at the deformable nearest the first plan (the
      reference object of TraversalRecorder::fromSetup). */
  void useModel(DeformableSensorModelConstPtr model);
  /** \brief Learn the model this simulation classifies with: learnModel() from \p traversals
      traversals (seed \p seed; 3 cm lateral offset, 0.03 rad heading noise, a scan every
      5 cm) of typicalTrajectory() (seed \p seed); returns it. */
  BeamClassifier::PlacedModel learnModels(unsigned traversals, std::uint32_t seed);
  /** \brief The robot's trace (true positions) of one run of \p setup's scene without people
      and with the perfect classifier (Settings::oracle), seed \p seed: the typical
      trajectory of the robot through the deformables to learn the models on. */
  static std::vector<Eigen::Vector2d> typicalTrajectory(NavigationSetupPtr setup, Settings settings,
                                                        std::uint32_t seed);
  /** \brief The sensor model learnt (learnSensorModel) from \p traversals simulated
      traversals (TraversalRecorder::fromSetup, variation \p variation, seed \p seed) of \p plan
      (e.g. plan() of a simulation without models) with \p laser, on cells of the map's
      resolution within \p halfSize m of the reference object, placed at that object. */
  static BeamClassifier::PlacedModel learnModel(const NavigationSetup& setup,
                                                const std::vector<Eigen::Vector2d>& plan,
                                                const LaserSettings& laser, unsigned traversals,
                                                unsigned seed, const TraversalSettings& variation,
                                                double halfSize = 3.5);
  /** \brief One run with \p people, random numbers from \p seed. */
  Run run(const std::vector<WalkingPerson>& people, std::uint32_t seed) const;
  /** \brief The first planned path (world points). */
  const std::vector<Eigen::Vector2d>& plan() const { return plan_; }
  /** \brief The settings. */
  const Settings& settings() const { return settings_; }
  /** \brief The setup. */
  const NavigationSetup& setup() const { return *setup_; }
  /** \brief The deformed sections of all deformables when the robot is at \p position with
      progress \p progress along the first plan. */
  std::vector<Segment> sections(const Eigen::Vector2d& position, double progress) const;

 private:
  std::vector<Eigen::Vector2d> planFrom(const OccupancyGridConstPtr& map,
                                        const Eigen::Vector3d& start) const;
  NavigationSetupPtr setup_;
  Settings settings_;
  std::vector<Eigen::Vector2d> plan_;
  PurePursuit planTrack_;
  std::vector<DeformedSection> sections_;
  std::shared_ptr<const LaserSimulator> mapScanner_;
  std::shared_ptr<const BeamClassifier> classifier_;
};

}  // namespace ompl_deform::navigation
