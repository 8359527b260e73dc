#include "ompl_deform/fem/BlockLdltFactor.h"

#include <Eigen/Cholesky>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <string>

#include "ompl_deform/fem/FemError.h"

namespace ompl_deform::fem {

namespace {

[[noreturn]] void badPattern(const std::string& why) {
  throw FemError("BlockLdltFactor: matrix pattern is not made of full 3x3 node blocks: " + why);
}

// Node columns of the three rows of old node i; checks that they carry the same full blocks.
std::vector<int> nodeColumns(const BlockLdltFactor::RowMatrix& a, int i) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const int len = outer[3 * i + 1] - outer[3 * i];
  if (len % 3 != 0) badPattern("row " + std::to_string(3 * i) + " has a partial block");
  std::vector<int> cols;
  for (int k = outer[3 * i]; k < outer[3 * i + 1]; k += 3) {
    if (inner[k] % 3 != 0 || inner[k + 1] != inner[k] + 1 || inner[k + 2] != inner[k] + 2)
      badPattern("row " + std::to_string(3 * i) + " has a partial block");
    cols.push_back(inner[k] / 3);
  }
  for (int r = 1; r < 3; ++r) {
    const int row = 3 * i + r;
    if (outer[row + 1] - outer[row] != len ||
        !std::equal(inner + outer[row], inner + outer[row + 1], inner + outer[3 * i]))
      badPattern("rows " + std::to_string(3 * i) + " and " + std::to_string(row) + " differ");
  }
  return cols;
}

}  // namespace

void BlockLdltFactor::analyzePattern(const RowMatrix& a) {
  if (a.rows() != a.cols() || a.rows() % 3 != 0 || !a.isCompressed())
    badPattern("need a compressed square matrix of size 3n, got " + std::to_string(a.rows()) +
               " x " + std::to_string(a.cols()));
  ok_ = false;
  nodes_ = static_cast<int>(a.rows() / 3);
  std::vector<std::vector<int>> adj(nodes_);
  std::vector<Eigen::Triplet<double>> graph;
  for (int i = 0; i < nodes_; ++i) {
    adj[i] = nodeColumns(a, i);
    if (!std::binary_search(adj[i].begin(), adj[i].end(), i))
      badPattern("node " + std::to_string(i) + " has no diagonal block");
    for (int j : adj[i]) graph.emplace_back(i, j, 1.0);
  }
  for (int i = 0; i < nodes_; ++i)
    for (int j : adj[i])
      if (!std::binary_search(adj[j].begin(), adj[j].end(), i))
        badPattern("not symmetric at nodes " + std::to_string(i) + ", " + std::to_string(j));

  // Fill-reducing order of the node graph: newToOld_[k] is the k-th node eliminated.
  Eigen::SparseMatrix<double> g(nodes_, nodes_);
  g.setFromTriplets(graph.begin(), graph.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  Eigen::AMDOrdering<int>()(g, perm);
  newToOld_.assign(perm.indices().data(), perm.indices().data() + nodes_);
  std::vector<int> oldToNew(nodes_);
  for (int k = 0; k < nodes_; ++k) oldToNew[newToOld_[k]] = k;

  // Blocks of A below the diagonal, by row in elimination order.
  const int* outer = a.outerIndexPtr();
  stride_.assign(nodes_, 0);
  diagOffset_.assign(nodes_, 0);
  aPtr_.assign(nodes_ + 1, 0);
  aBlocks_.clear();
  for (int k = 0; k < nodes_; ++k) {
    const int old = newToOld_[k];
    stride_[k] = 3 * static_cast<int>(adj[old].size());
    const size_t first = aBlocks_.size();
    for (size_t t = 0; t < adj[old].size(); ++t) {
      const int col = oldToNew[adj[old][t]], offset = outer[3 * old] + 3 * static_cast<int>(t);
      if (col == k)
        diagOffset_[k] = offset;
      else if (col < k)
        aBlocks_.push_back({col, offset});
    }
    std::sort(aBlocks_.begin() + first, aBlocks_.end(),
              [](const ABlock& x, const ABlock& y) { return x.col < y.col; });
    aPtr_[k + 1] = static_cast<int>(aBlocks_.size());
  }

  // Row patterns of L from the elimination tree (as in Davis's LDL symbolic phase).
  std::vector<int> parent(nodes_, -1), flag(nodes_, -1);
  std::vector<std::vector<int>> rows(nodes_);
  for (int k = 0; k < nodes_; ++k) {
    flag[k] = k;
    for (int t = aPtr_[k]; t < aPtr_[k + 1]; ++t)
      for (int i = aBlocks_[t].col; flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        rows[k].push_back(i);
        flag[i] = k;
      }
    std::sort(rows[k].begin(), rows[k].end());
  }
  colPtr_.assign(nodes_ + 1, 0);
  for (const auto& r : rows)
    for (int i : r) ++colPtr_[i + 1];
  for (int i = 0; i < nodes_; ++i) colPtr_[i + 1] += colPtr_[i];
  rowOfL_.assign(colPtr_[nodes_], 0);
  rowPtr_.assign(nodes_ + 1, 0);
  rowCol_.clear();
  rowPos_.clear();
  std::vector<int> next(colPtr_.begin(), colPtr_.end() - 1);
  for (int k = 0; k < nodes_; ++k) {
    for (int i : rows[k]) {
      rowOfL_[next[i]] = k;
      rowCol_.push_back(i);
      rowPos_.push_back(next[i]++);
    }
    rowPtr_[k + 1] = static_cast<int>(rowCol_.size());
  }
  L_.assign(rowOfL_.size(), Eigen::Matrix3d::Zero());
  dInv_.assign(nodes_, Eigen::Matrix3d::Identity());
  work_.assign(nodes_, Eigen::Matrix3d::Zero());
}

bool BlockLdltFactor::factorize(const RowMatrix& a, const std::vector<char>& identityNode) {
  if (a.rows() != 3 * nodes_ || a.cols() != 3 * nodes_ || nodes_ == 0)
    throw FemError("BlockLdltFactor::factorize: matrix size differs from the analysed pattern");
  if (!identityNode.empty() && identityNode.size() != static_cast<size_t>(nodes_))
    throw FemError("BlockLdltFactor::factorize: identityNode needs one flag per node");
  const double* val = a.valuePtr();
  auto block = [&](int offset, int stride) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = val[offset + r * stride + c];
    return m;
  };
  std::vector<char> skipped(nodes_, 0);  // in elimination order
  if (!identityNode.empty())
    for (int k = 0; k < nodes_; ++k) skipped[k] = identityNode[newToOld_[k]] != 0;
  for (int k = 0; k < nodes_; ++k) {
    if (skipped[k]) {
      for (int t = rowPtr_[k]; t < rowPtr_[k + 1]; ++t) L_[rowPos_[t]].setZero();
      dInv_[k].setIdentity();
      continue;
    }
    // Up-looking: W(k, i) = A(k, i) - sum_{j < i} W(k, j) L(i, j)^T, L(k, i) = W(k, i) D_i^-1.
    for (int t = aPtr_[k]; t < aPtr_[k + 1]; ++t)
      work_[aBlocks_[t].col] = block(aBlocks_[t].offset, stride_[k]);
    Eigen::Matrix3d d = block(diagOffset_[k], stride_[k]);
    for (int t = rowPtr_[k]; t < rowPtr_[k + 1]; ++t) {
      const int i = rowCol_[t], p = rowPos_[t];
      if (skipped[i]) {
        L_[p].setZero();
        work_[i].setZero();
        continue;
      }
      const Eigen::Matrix3d w = work_[i];
      work_[i].setZero();
      for (int q = colPtr_[i]; q < p; ++q) work_[rowOfL_[q]].noalias() -= w * L_[q].transpose();
      L_[p].noalias() = w * dInv_[i];
      d.noalias() -= L_[p] * w.transpose();
    }
    const Eigen::LLT<Eigen::Matrix3d> llt(0.5 * (d + d.transpose()));
    if (llt.info() != Eigen::Success || !d.allFinite()) {
      std::fill(work_.begin(), work_.end(), Eigen::Matrix3d::Zero());
      ok_ = false;
      return false;
    }
    dInv_[k] = llt.solve(Eigen::Matrix3d::Identity());
  }
  ok_ = true;
  return true;
}

Eigen::VectorXd BlockLdltFactor::solve(const Eigen::VectorXd& b) const {
  if (!ok_) throw FemError("BlockLdltFactor::solve: no successful factorisation");
  if (b.size() != 3 * nodes_) throw FemError("BlockLdltFactor::solve: right-hand side size");
  Eigen::VectorXd z(b.size());
  for (int k = 0; k < nodes_; ++k) z.segment<3>(3 * k) = b.segment<3>(3 * newToOld_[k]);
  for (int i = 0; i < nodes_; ++i) {
    const Eigen::Vector3d zi = z.segment<3>(3 * i);
    for (int q = colPtr_[i]; q < colPtr_[i + 1]; ++q)
      z.segment<3>(3 * rowOfL_[q]).noalias() -= L_[q] * zi;
  }
  for (int i = 0; i < nodes_; ++i) z.segment<3>(3 * i) = dInv_[i] * z.segment<3>(3 * i).eval();
  for (int i = nodes_ - 1; i >= 0; --i) {
    Eigen::Vector3d zi = z.segment<3>(3 * i);
    for (int q = colPtr_[i]; q < colPtr_[i + 1]; ++q)
      zi.noalias() -= L_[q].transpose() * z.segment<3>(3 * rowOfL_[q]);
    z.segment<3>(3 * i) = zi;
  }
  Eigen::VectorXd x(b.size());
  for (int k = 0; k < nodes_; ++k) x.segment<3>(3 * newToOld_[k]) = z.segment<3>(3 * k);
  return x;
}

}  // namespace ompl_deform::fem
