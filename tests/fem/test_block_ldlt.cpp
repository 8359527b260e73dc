// BlockLdltFactor against dense Eigen solves and Eigen's scalar sparse factorisation; the
// rotated stiffness assembly against blockdiag(R) K blockdiag(R)^T.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <random>

#include "FemTestUtil.h"
#include "ompl_deform/fem/BlockLdltFactor.h"
#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {
namespace {

// Implicit-step-like SPD matrix on the pattern of a box mesh: stiffness with random element
// rotations plus a lumped mass.
FemModel::SparseMatrix stepMatrix(const FemModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd;
  RotationState rot = model.identityRotations();
  for (auto& q : rot.rotations)
    q = Eigen::Quaterniond(nd(rng), nd(rng), nd(rng), nd(rng)).normalized();
  FemModel::SparseMatrix a = model.stiffnessPattern();
  model.assembleStiffness(rot, a);
  a *= 1e-4;
  for (int r = 0; r < a.rows(); ++r) a.coeffRef(r, r) += model.lumpedMass()[r];
  return a;
}

// Identity rows and columns for the nodes flagged in \p node.
void makeIdentity(FemModel::SparseMatrix& a, const std::vector<char>& node) {
  for (int r = 0; r < a.rows(); ++r)
    for (FemModel::SparseMatrix::InnerIterator it(a, r); it; ++it)
      if (node[r / 3] || node[it.col() / 3]) it.valueRef() = it.col() == r ? 1.0 : 0.0;
}

FemModelConstPtr boxModel() {
  return std::make_shared<FemModel>(test::bar(1, 0.4, 0.3, {5, 3, 2}), test::material(1e5, 0.3));
}

TEST(BlockLdlt, SolvesLikeDenseLdltWithAndWithoutIdentityNodes) {
  const auto model = boxModel();
  FemModel::SparseMatrix a = stepMatrix(*model, 1);
  const int n = static_cast<int>(a.rows());
  std::vector<char> node(n / 3, 0);
  std::mt19937 rng(2);
  for (int k = 0; k < n / 12; ++k) node[rng() % node.size()] = 1;
  BlockLdltFactor f;
  f.analyzePattern(a);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  for (bool identity : {false, true}) {
    if (identity) makeIdentity(a, node);
    ASSERT_TRUE(f.factorize(a, identity ? node : std::vector<char>{}));
    const Eigen::MatrixXd dense(a);
    const Eigen::VectorXd expected = dense.ldlt().solve(b);
    EXPECT_LT((f.solve(b) - expected).norm(), 1e-10 * expected.norm()) << identity;
  }
}

TEST(BlockLdlt, FillMatchesEigensScalarAmdFactor) {
  // Same ordering method on the node graph: the block factor should not fill more than the
  // scalar one (a wrong permutation direction would fill far more).
  const auto model = boxModel();
  const FemModel::SparseMatrix a = stepMatrix(*model, 3);
  BlockLdltFactor f;
  f.analyzePattern(a);
  const Eigen::SparseMatrix<double> colMajor(a);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(colMajor);
  const double scalarBlocks = ldlt.matrixL().nestedExpression().nonZeros() / 9.0;
  EXPECT_LT(f.blocksInL(), 1.25 * scalarBlocks);
  EXPECT_EQ(f.nodes(), a.rows() / 3);
}

TEST(BlockLdlt, IndefiniteMatrixIsReportedAndSolveRefuses) {
  const auto model = boxModel();
  FemModel::SparseMatrix a = stepMatrix(*model, 4);
  for (int r = 9; r < 12; ++r) a.coeffRef(r, r) = -a.coeff(r, r);
  BlockLdltFactor f;
  f.analyzePattern(a);
  EXPECT_FALSE(f.factorize(a));
  EXPECT_FALSE(f.ok());
  EXPECT_THROW(f.solve(Eigen::VectorXd::Ones(a.rows())), FemError);
}

TEST(BlockLdlt, RejectsPatternsWithoutFullNodeBlocks) {
  BlockLdltFactor f;
  BlockLdltFactor::RowMatrix scalar(6, 6);
  for (int i = 0; i < 6; ++i) scalar.insert(i, i) = 1;
  scalar.makeCompressed();
  try {
    f.analyzePattern(scalar);
    FAIL() << "expected FemError";
  } catch (const FemError& e) {
    EXPECT_NE(std::string(e.what()).find("3x3 node blocks"), std::string::npos) << e.what();
  }
  BlockLdltFactor::RowMatrix odd(4, 4);
  odd.makeCompressed();
  EXPECT_THROW(f.analyzePattern(odd), FemError);
}

TEST(Assembly, UniformRotationGivesRotatedLinearStiffness) {
  const auto model = boxModel();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  RotationState rot = model->identityRotations();
  FemModel::SparseMatrix k0 = model->stiffnessPattern(), kr = model->stiffnessPattern();
  model->assembleStiffness(rot, k0);
  for (auto& q : rot.rotations) q = Eigen::Quaterniond(R);
  model->assembleStiffness(rot, kr);
  const int n = static_cast<int>(k0.rows());
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n / 3; ++i) p.block<3, 3>(3 * i, 3 * i) = R;
  const Eigen::MatrixXd expected = p * Eigen::MatrixXd(k0) * p.transpose();
  EXPECT_LT((Eigen::MatrixXd(kr) - expected).norm(), 1e-12 * expected.norm());
  // The unrotated matrix equals the element matrices V B^T C B summed (a second code path).
  const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
  Eigen::VectorXd kv = Eigen::VectorXd::Zero(n);
  model->addStiffnessProduct(v, model->identityRotations(), -1.0, kv);
  EXPECT_LT((k0 * v - kv).norm(), 1e-12 * kv.norm());
}

}  // namespace
}  // namespace ompl_deform::fem
