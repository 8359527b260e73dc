#pragma once
#include <cstdint>

namespace ompl_deform::estimation {

/** \brief Observation noise of the synthetic probing experiment (thesis 4.4.1), each source
    switchable. Gaussian, drawn from one generator seeded by seed. */
struct NoiseModel {
  /** \brief Depth noise on the observed surface points (per coordinate). */
  bool depth = false;
  /** \brief Force noise along the force direction, sigma = forceRelative |f| + forceAbsolute. */
  bool force = false;
  /** \brief Contact-point noise in the plane perpendicular to the force. */
  bool contact = false;
  /** \brief Depth noise sigma (m). */
  double depthSigma = 0.0025;
  /** \brief Force noise sigma, part proportional to |f|. */
  double forceRelative = 0.05;
  /** \brief Force noise sigma, constant part (N). */
  double forceAbsolute = 1.0;
  /** \brief Contact-point noise sigma per in-plane axis (m). */
  double contactSigma = 0.02;
  /** \brief Seed of the noise generator. */
  std::uint64_t seed = 1;

  /** \brief All three sources on (run 4 of the thesis). */
  static NoiseModel all(std::uint64_t seed = 1) {
    NoiseModel n;
    n.depth = n.force = n.contact = true;
    n.seed = seed;
    return n;
  }
};

}  // namespace ompl_deform::estimation
