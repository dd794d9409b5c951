#include "erlangen/linalg/preconditioned_cg.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {

PreconditionedCgResult preconditioned_cg(const Eigen::SparseMatrix<double>& lower, const SparseCholesky& preconditioner,
                                         const Eigen::VectorXd& b, double tolerance, int max_iterations) {
  if (!preconditioner.factorized()) throw std::logic_error("preconditioned_cg: the preconditioner is not factorized");
  PreconditionedCgResult result;
  result.x = Eigen::VectorXd::Zero(b.size());
  const double b_norm = b.norm();
  if (b_norm == 0) {
    result.converged = true;
    return result;
  }
  const auto A = lower.selfadjointView<Eigen::Lower>();
  Eigen::VectorXd r = b;
  Eigen::VectorXd z = preconditioner.solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  result.relative_residual = 1;
  while (result.iterations < max_iterations) {
    const Eigen::VectorXd Ap = A * p;
    const double pAp = p.dot(Ap);
    // A positive definite A gives pAp > 0; anything else means A is not, so stop at the
    // last iterate (still a descent direction).
    if (!(pAp > 0)) break;
    const double alpha = rz / pAp;
    result.x += alpha * p;
    r -= alpha * Ap;
    ++result.iterations;
    result.relative_residual = r.norm() / b_norm;
    if (result.relative_residual <= tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations == max_iterations) break;
    // Give up early when the rate so far says the tolerance is out of reach within the budget
    // (the caller then factorizes instead of wasting the remaining solves). The rate is judged
    // once a quarter of the budget is spent: conjugate gradients speed up as they go.
    if (result.iterations >= std::max(2, max_iterations / 4) &&
        result.iterations * std::log(tolerance) / std::log(result.relative_residual) > max_iterations)
      break;
    z = preconditioner.solve(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return result;
}

}  // namespace erlangen
