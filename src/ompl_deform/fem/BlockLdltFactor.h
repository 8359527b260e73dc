#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace ompl_deform::fem {

/** \brief Sparse L D L^T factorisation of a symmetric positive definite matrix made of 3x3 node
    blocks (one block row and column per mesh node), with L unit lower block-triangular and D
    block diagonal.

    Written by hand because Eigen's sparse Cholesky (SimplicialLDLT) works entry by entry and a
    supernodal one would need CHOLMOD: on FEM matrices, fixed-size 3x3 kernels on a symbolic
    pattern analysed once (approximate minimum degree on the node graph, Eigen::AMDOrdering)
    factorise faster, read the values straight from the row-major matrix (no copy, no
    permuted copy), and skip nodes whose rows and columns are identity (Dirichlet nodes), which
    contact makes common. analyzePattern() once per pattern, then factorize() per matrix. */
class BlockLdltFactor {
 public:
  /** \brief Row-major sparse matrix whose pattern consists of full 3x3 node blocks. */
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  /** \brief Order the node graph of \p a and build the symbolic factor. Throws FemError if the
      pattern is not square, not symmetric or not made of full 3x3 node blocks. */
  void analyzePattern(const RowMatrix& a);
  /** \brief Numeric factorisation of \p a (the pattern given to analyzePattern()). Nodes with
      \p identityNode[i] != 0 must have identity diagonal blocks and zero off-diagonal blocks
      in \p a; they are skipped. Returns false if a pivot block is not positive definite. */
  bool factorize(const RowMatrix& a, const std::vector<char>& identityNode = {});
  /** \brief Solve A x = b with the last successful factorisation. */
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /** \brief True once factorize() succeeded and no later call failed. */
  bool ok() const { return ok_; }
  /** \brief Number of 3x3 blocks stored in L (below the diagonal). */
  int blocksInL() const { return static_cast<int>(rowOfL_.size()); }
  /** \brief Number of node blocks (matrix size / 3). */
  int nodes() const { return nodes_; }

 private:
  // A's block (k, i), i < k in elimination order: i and the value index of its (0, 0) entry.
  struct ABlock {
    int col;
    int offset;
  };
  int nodes_ = 0;
  std::vector<int> newToOld_;
  std::vector<int> stride_;      // per k: value distance between the block's rows
  std::vector<int> diagOffset_;  // per k: value index of A(k, k)
  std::vector<int> aPtr_;        // per k: its range in aBlocks_
  std::vector<ABlock> aBlocks_;
  std::vector<int> colPtr_, rowOfL_;           // L by block columns
  std::vector<int> rowPtr_, rowCol_, rowPos_;  // L by block rows: column and L index, ascending
  std::vector<Eigen::Matrix3d> L_, dInv_, work_;
  bool ok_ = false;
};

}  // namespace ompl_deform::fem
