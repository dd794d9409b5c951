#include "erlangen/linalg/sparse_cholesky.hpp"

#ifdef ERLANGEN_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>

#include <vector>
#else
#include <Eigen/SparseCholesky>
#endif

namespace erlangen {

#ifdef ERLANGEN_HAVE_CHOLMOD
namespace {

// Eigen's wrapper with one addition: an analysis with a given ordering (cholmod_analyze_p).
class SupernodalLlt : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  void analyze_with_current_ordering(const Eigen::SparseMatrix<double>& matrix) {
    const int* current = static_cast<const int*>(m_cholmodFactor->Perm);
    std::vector<int> ordering(current, current + m_cholmodFactor->n);
    cholmod_common& common = cholmod();  // (m_cholmod is private in the derived class)
    cholmod_free_factor(&m_cholmodFactor, &common);
    cholmod_sparse a = Eigen::viewAsCholmod(matrix.selfadjointView<Eigen::Lower>());
    const int methods = common.nmethods;
    const int first_ordering = common.method[0].ordering;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_GIVEN;
    m_cholmodFactor = cholmod_analyze_p(&a, ordering.data(), nullptr, 0, &common);
    common.nmethods = methods;
    common.method[0].ordering = first_ordering;
    this->m_isInitialized = true;
    m_info = Eigen::Success;
    m_analysisIsOk = true;
    m_factorizationIsOk = false;
  }
};

}  // namespace
#endif

struct SparseCholesky::Impl {
#ifdef ERLANGEN_HAVE_CHOLMOD
  // Lower triangle only: the caller assembles only i >= j.
  SupernodalLlt solver;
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
  impl_->factorized = false;  // the analysis freed the factor
}

void SparseCholesky::reanalyze_keeping_ordering(const Eigen::SparseMatrix<double>& matrix) {
#ifdef ERLANGEN_HAVE_CHOLMOD
  if (impl_->analyzed && impl_->solver.rows() == matrix.rows()) {
    impl_->solver.analyze_with_current_ordering(matrix);
    impl_->factorized = false;
    return;
  }
#endif
  // (Eigen's SimplicialLDLT has no given-ordering analysis: it orders afresh.)
  analyze(matrix);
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
