#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "Synthetic.h"
#include "ompl_deform/gp/NeighborIndex.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

using namespace ompl_deform::gp;

TEST(NeighborIndex, KdTreeEqualsBruteForce) {
  for (int dim : {2, 3}) {
    const auto ds = test::syntheticDataSet(2000, dim, 21);
    TrajectorySeKernel k(dim);
    Eigen::VectorXd p(4);
    p << -0.4, 0.2, -0.1, 0.0;
    k.setLogParams(p);
    NeighborIndex index(k.neighborPoints(TrajectoryFeatures::embed(ds.inputs, dim)));
    const auto q = test::syntheticDataSet(200, dim, 22);
    const RowMatrix qp = k.neighborPoints(TrajectoryFeatures::embed(q.inputs, dim));
    for (int t = 0; t < qp.rows(); ++t) {
      int a[50], b[50];
      double da[50], db[50];
      ASSERT_EQ(index.knn(qp.row(t).data(), 50, a, da), 50);
      ASSERT_EQ(index.bruteForce(qp.row(t).data(), 50, b, db), 50);
      for (int i = 0; i < 50; ++i) {
        EXPECT_EQ(a[i], b[i]) << "query " << t << " rank " << i;
        EXPECT_DOUBLE_EQ(da[i], db[i]);
      }
    }
  }
}

TEST(NeighborIndex, ChordalNeighborsAreTheKernelsHighestRanked) {
  const auto ds = test::syntheticDataSet(500, 3, 5);
  TrajectorySeKernel k(3);
  Eigen::VectorXd p(4);
  p << 0.3, -0.5, 0.2, 0.0;
  k.setLogParams(p);
  const Eigen::MatrixXd f = TrajectoryFeatures::embed(ds.inputs, 3);
  NeighborIndex index(k.neighborPoints(f));
  const auto q = test::syntheticDataSet(20, 3, 6);
  const Eigen::MatrixXd fq = TrajectoryFeatures::embed(q.inputs, 3);
  for (int t = 0; t < fq.rows(); ++t) {
    std::vector<double> kv(f.rows());
    for (int i = 0; i < f.rows(); ++i) kv[i] = k.eval(f.row(i), fq.row(t));
    std::vector<int> order(f.rows());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return kv[a] > kv[b]; });
    const RowMatrix qp = k.neighborPoints(fq.row(t));
    int idx[25];
    double d2[25];
    index.knn(qp.data(), 25, idx, d2);
    for (int i = 0; i < 25; ++i) EXPECT_EQ(idx[i], order[i]);
  }
}

namespace {
/* Reference k nearest by a full sort on (squared distance, index), computed here. */
std::vector<std::pair<double, int>> sortedNeighbors(const RowMatrix& pts, const double* q, int k) {
  std::vector<std::pair<double, int>> all;
  for (int i = 0; i < pts.rows(); ++i) {
    double s = 0;
    for (int j = 0; j < pts.cols(); ++j) s += (pts(i, j) - q[j]) * (pts(i, j) - q[j]);
    all.emplace_back(s, i);
  }
  std::sort(all.begin(), all.end());
  all.resize(std::min<size_t>(k, all.size()));
  return all;
}
}  // namespace

TEST(NeighborIndex, AnyDimensionSizeAndTiesEqualAFullSort) {
  // Dimensions with and without a specialised search, fewer points than a leaf holds, k
  // above n, and exact ties (points repeated on a coarse grid, queries on the grid).
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(0, 3);
  std::normal_distribution<double> nd;
  for (int d : {1, 3, 5, 7, 12}) {
    for (int n : {1, 20, 700}) {
      for (bool ties : {false, true}) {
        RowMatrix pts(n, d);
        for (int i = 0; i < pts.size(); ++i) pts.data()[i] = ties ? grid(rng) : nd(rng);
        NeighborIndex index(pts);
        for (int t = 0; t < 30; ++t) {
          std::vector<double> q(d);
          for (double& v : q) v = ties ? grid(rng) : nd(rng);
          for (int k : {1, 7, 50, n + 3}) {
            const auto truth = sortedNeighbors(pts, q.data(), k);
            std::vector<int> idx(k);
            std::vector<double> d2(k);
            ASSERT_EQ(index.knn(q.data(), k, idx.data(), d2.data()),
                      static_cast<int>(truth.size()));
            for (size_t i = 0; i < truth.size(); ++i) {
              EXPECT_EQ(idx[i], truth[i].second) << "d " << d << " n " << n << " k " << k;
              EXPECT_EQ(d2[i], truth[i].first);
            }
          }
        }
      }
    }
  }
}
