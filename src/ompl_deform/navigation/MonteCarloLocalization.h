#pragma once
#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

#include "ompl_deform/navigation/BeamModel.h"
#include "ompl_deform/navigation/LaserSimulator.h"

namespace ompl_deform::navigation {

/** \brief Monte Carlo localisation (Thrun et al. 2001) on the static map with the beam model,
    leaving out the beams classified as deformable, as the thesis's modified CARMEN module does
    (6.3): the map cannot explain a curtain being pushed. Particles are (x, y, yaw) poses;
    predict() applies an odometry step with Gaussian noise proportional to it, update() weighs
    every particle by the product of BeamModel::probability over the used beams (every
    beamStride-th, expected ranges by the map scanner's rayMap from the particle's scanner
    pose) and resamples (low variance) when the effective sample size falls below half. */
class MonteCarloLocalization {
 public:
  /** \brief Filter settings. */
  struct Settings {
    /** \brief Number of particles (>= 1). */
    unsigned particles = 500;
    /** \brief Use every beamStride-th beam (>= 1). */
    unsigned beamStride = 4;
    /** \brief Standard deviation of the translation noise per m travelled. */
    double translationNoise = 0.05;
    /** \brief Standard deviation of the rotation noise per rad turned and per m travelled. */
    double rotationNoise = 0.05;
    /** \brief Noise added to every step regardless of its length (m, rad), against
        depletion. */
    double baseNoise = 0.005;
  };
  /** \brief Filter on \p mapScanner's map (its settings give the scanner's beams and
      mounting) with \p beamModel and \p settings; \p seed seeds its random numbers. Throws
      NavigationError for a null scanner or invalid settings. */
  MonteCarloLocalization(std::shared_ptr<const LaserSimulator> mapScanner,
                         const BeamModel& beamModel, const Settings& settings,
                         std::uint32_t seed = 1);
  /** \brief Draw the particles from a Gaussian around \p pose with per-axis standard
      deviations \p sd (x, y, yaw). */
  void initialise(const Eigen::Vector3d& pose, const Eigen::Vector3d& sd);
  /** \brief Move every particle by the odometry step \p delta (dx, dy in the robot frame,
      dyaw), with noise. */
  void predict(const Eigen::Vector3d& delta);
  /** \brief Weigh by \p scan, leaving out beams with \p ignore[i] true (empty: use all);
      returns the number of beams used. */
  unsigned update(const LaserScan& scan, const std::vector<bool>& ignore = {});
  /** \brief Weighted mean pose (circular mean of the yaw). */
  Eigen::Vector3d estimate() const;
  /** \brief The particles. */
  const std::vector<Eigen::Vector3d>& particles() const { return particles_; }
  /** \brief Their normalised weights. */
  const std::vector<double>& weights() const { return weights_; }

 private:
  void resample();
  std::shared_ptr<const LaserSimulator> scanner_;
  BeamModel beamModel_;
  Settings settings_;
  std::mt19937 rng_;
  std::vector<Eigen::Vector3d> particles_;
  std::vector<double> weights_;
};

}  // namespace ompl_deform::navigation
