#pragma once
// Synthetic data sets for the GP tests: a smooth, non-negative cost over trajectory inputs.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "ompl_deform/dataset/DataSet.h"

namespace ompl_deform::gp::test {

/** \brief Whole file \p path as bytes (empty if it cannot be read). */
inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/** \brief Overwrite \p path with the bytes \p s (for corrupting files in load tests). */
inline void writeAll(const std::string& path, const std::string& s) {
  std::ofstream(path, std::ios::binary) << s;
}

/** \brief Smooth cost of a raw input row (dim 2: [ts, te, l]; dim 3: [ts, ps, te, pe, l]). */
inline double syntheticCost(const double* x, int dim) {
  const double ts = x[0], te = dim == 2 ? x[1] : x[2], l = dim == 2 ? x[2] : x[4];
  const double ps = dim == 2 ? 0.0 : x[1], pe = dim == 2 ? 0.0 : x[3];
  return (1.2 + std::cos(ts - 1.0) * std::cos(ps)) * (1.1 + std::sin(te + 0.5) * std::cos(pe)) *
             (0.2 + l) +
         0.3 * std::cos(ps - pe);
}

/** \brief \p n rows of random trajectories with the synthetic cost plus Gaussian noise of
    standard deviation \p noise (clamped at 0); every \p zeroEvery-th row gets cost 0. */
inline dataset::DataSet syntheticDataSet(int n, int dim, unsigned seed, int zeroEvery = 0,
                                         double noise = 0.0) {
  dataset::DataSet ds;
  ds.info.object = "synthetic";
  ds.info.dim = dim;
  ds.info.radius = 1.0;
  ds.info.seed = seed;
  ds.info.trajectoriesDrawn = n;
  const int d = ds.inputDim();
  ds.inputs.resize(n, d);
  ds.costs.resize(n);
  ds.trajectoryIds.resize(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> th(0, 2 * M_PI), len(0, 2);
  std::normal_distribution<double> nd;
  for (int i = 0; i < n; ++i) {
    double x[5];
    if (dim == 2) {
      x[0] = th(rng), x[1] = th(rng), x[2] = len(rng);
    } else {
      x[0] = th(rng), x[1] = std::asin(2 * len(rng) / 2 - 1), x[2] = th(rng);
      x[3] = std::asin(2 * len(rng) / 2 - 1), x[4] = len(rng);
    }
    for (int j = 0; j < d; ++j) ds.inputs(i, j) = x[j];
    ds.costs[i] = (zeroEvery > 0 && i % zeroEvery == 0)
                      ? 0.0
                      : std::max(1e-3, syntheticCost(x, dim) + noise * nd(rng));
    ds.trajectoryIds[i] = i / 4;
  }
  return ds;
}

}  // namespace ompl_deform::gp::test
