#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "Synthetic.h"
#include "ompl_deform/gp/NeighbourIndex.h"
#include "ompl_deform/gp/TrajectoryFeatures.h"
#include "ompl_deform/gp/TrajectorySeKernel.h"

using namespace ompl_deform::gp;

TEST(NeighbourIndex, KdTreeEqualsBruteForce) {
  for (int dim : {2, 3}) {
    const auto ds = test::syntheticDataSet(2000, dim, 21);
    TrajectorySeKernel k(dim);
    Eigen::VectorXd p(4);
    p << -0.4, 0.2, -0.1, 0.0;
    k.setLogParams(p);
    NeighbourIndex index(k.neighbourPoints(TrajectoryFeatures::embed(ds.inputs, dim)));
    const auto q = test::syntheticDataSet(200, dim, 22);
    const RowMatrix qp = k.neighbourPoints(TrajectoryFeatures::embed(q.inputs, dim));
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

TEST(NeighbourIndex, ChordalNeighboursAreTheKernelsHighestRanked) {
  const auto ds = test::syntheticDataSet(500, 3, 5);
  TrajectorySeKernel k(3);
  Eigen::VectorXd p(4);
  p << 0.3, -0.5, 0.2, 0.0;
  k.setLogParams(p);
  const Eigen::MatrixXd f = TrajectoryFeatures::embed(ds.inputs, 3);
  NeighbourIndex index(k.neighbourPoints(f));
  const auto q = test::syntheticDataSet(20, 3, 6);
  const Eigen::MatrixXd fq = TrajectoryFeatures::embed(q.inputs, 3);
  for (int t = 0; t < fq.rows(); ++t) {
    std::vector<double> kv(f.rows());
    for (int i = 0; i < f.rows(); ++i) kv[i] = k.eval(f.row(i), fq.row(t));
    std::vector<int> order(f.rows());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return kv[a] > kv[b]; });
    const RowMatrix qp = k.neighbourPoints(fq.row(t));
    int idx[25];
    double d2[25];
    index.knn(qp.data(), 25, idx, d2);
    for (int i = 0; i < 25; ++i) EXPECT_EQ(idx[i], order[i]);
  }
}
