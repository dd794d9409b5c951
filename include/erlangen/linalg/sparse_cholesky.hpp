// Sparse Cholesky factorization of symmetric positive definite matrices for repeated solves with
// one sparsity pattern (Newton's method): the symbolic analysis (fill-reducing ordering, supernode
// structure) is done once by analyze() and reused by every factorize(). Backed by CHOLMOD's
// supernodal LLᵀ when Erlangen is built with SuiteSparse, else by Eigen's SimplicialLDLT.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>

namespace erlangen {

// The fill-reducing ordering of the symbolic analysis. CHOLMOD's default tries AMD and, when its
// fill is large, METIS too, keeping the better: right for Newton's many factorizations of one
// pattern. A matrix factorized once is cheaper with AMD alone: METIS's analysis costs more than
// its smaller fill saves in one factorization.
enum class FillOrdering { Best, Amd };

class SparseCholesky {
 public:
  explicit SparseCholesky(FillOrdering ordering = FillOrdering::Best);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  // Symbolic analysis of the lower triangle's pattern of `matrix` (values are ignored).
  void analyze(const Eigen::SparseMatrix<double>& matrix);
  bool analyzed() const;
  // Symbolic analysis of a changed pattern of the same size with the last analysis's
  // fill-reducing ordering: after a few edge flips that ordering is still good, and finding it is
  // most of an analysis's cost. A plain analyze() when nothing was analyzed yet.
  void reanalyze_keeping_ordering(const Eigen::SparseMatrix<double>& matrix);
  // A numeric factorization is at hand (the last factorize() succeeded).
  bool factorized() const;

  // Numeric factorization with the analyzed pattern. Returns false when the matrix is not
  // (numerically) positive definite; `failure()` then says why.
  bool factorize(const Eigen::SparseMatrix<double>& matrix);

  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;
  // Every column at once (one pass over the factor).
  Eigen::MatrixXd solve_columns(const Eigen::MatrixXd& rhs) const;

  // "cholmod-supernodal" or "eigen-simplicial-ldlt".
  std::string backend() const;
  const std::string& failure() const { return failure_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string failure_;
};

}  // namespace erlangen
