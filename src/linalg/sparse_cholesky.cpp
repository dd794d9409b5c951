#include "erlangen/linalg/sparse_cholesky.hpp"

#ifdef ERLANGEN_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace erlangen {

struct SparseCholesky::Impl {
#ifdef ERLANGEN_HAVE_CHOLMOD
  // Lower triangle only: the caller assembles only i >= j.
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#endif
  bool analyzed = false;
  bool factorized = false;
};

SparseCholesky::SparseCholesky(FillOrdering ordering) : impl_(std::make_unique<Impl>()) {
#ifdef ERLANGEN_HAVE_CHOLMOD
  // Failures are reported through factorize()'s result, not printed by CHOLMOD.
  impl_->solver.cholmod().print = 0;
  if (ordering == FillOrdering::Amd) {
    impl_->solver.cholmod().nmethods = 1;
    impl_->solver.cholmod().method[0].ordering = CHOLMOD_AMD;
    impl_->solver.cholmod().postorder = 1;
  }
#else
  (void)ordering;  // Eigen's SimplicialLDLT always orders by AMD
#endif
}
SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::analyze(const Eigen::SparseMatrix<double>& matrix) {
  impl_->solver.analyzePattern(matrix);
  impl_->analyzed = true;
}

bool SparseCholesky::analyzed() const { return impl_->analyzed; }
bool SparseCholesky::factorized() const { return impl_->factorized; }

bool SparseCholesky::factorize(const Eigen::SparseMatrix<double>& matrix) {
  if (!impl_->analyzed) analyze(matrix);
  impl_->solver.factorize(matrix);
  impl_->factorized = false;
  if (impl_->solver.info() != Eigen::Success) {
    failure_ = "the matrix is not positive definite (Cholesky factorization failed)";
    return false;
  }
#ifndef ERLANGEN_HAVE_CHOLMOD
  // LDLT succeeds on indefinite matrices: positive definiteness is a positive diagonal D.
  if ((impl_->solver.vectorD().array() <= 0).any()) {
    failure_ = "the matrix is not positive definite (non-positive pivot)";
    return false;
  }
#endif
  failure_.clear();
  impl_->factorized = true;
  return true;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& rhs) const { return impl_->solver.solve(rhs); }
Eigen::MatrixXd SparseCholesky::solve_columns(const Eigen::MatrixXd& rhs) const { return impl_->solver.solve(rhs); }

std::string SparseCholesky::backend() const {
#ifdef ERLANGEN_HAVE_CHOLMOD
  return "cholmod-supernodal";
#else
  return "eigen-simplicial-ldlt";
#endif
}

}  // namespace erlangen
