#pragma once
#include <string>

namespace ompl_deform::gp {

/** \brief Prediction strategies of thesis 5.5. */
enum class Strategy {
  /** \brief GPF: one GP over all training rows. */
  Full,
  /** \brief GPD: local GP over the M nearest neighbors, global hyperparameters. */
  Decomposition,
  /** \brief GPO: as GPD, hyperparameters re-optimised for each local GP. */
  LocalOptimisation,
  /** \brief IDW: inverse-distance weighted mean of the M nearest neighbors (baseline). */
  InverseDistance
};

/** \brief "gpf", "gpd", "gpo" or "idw". */
std::string toString(Strategy s);
/** \brief Parse "gpf", "gpd", "gpo" or "idw" (case-insensitive); throws GpError otherwise. */
Strategy strategyFromString(const std::string& s);

}  // namespace ompl_deform::gp
