// Conjugate gradients on a symmetric positive definite system preconditioned by the Cholesky
// factorization of a nearby matrix. Newton's method uses it to reuse one factorization across
// steps: once the Hessian changes little between steps, a few solves with the old factor replace
// a new factorization (an inexact Newton method; the caller sets the forcing term).
#pragma once

#include "erlangen/linalg/sparse_cholesky.hpp"

#include <Eigen/SparseCore>

namespace erlangen {

struct PreconditionedCgResult {
  Eigen::VectorXd x;
  int iterations = 0;
  double relative_residual = 0;  // ||b - A x|| / ||b|| in the 2-norm
  bool converged = false;        // relative_residual <= the requested tolerance
};

// Solves A x = b from x = 0, A given by its lower triangle, until ||b - A x|| <= tolerance ||b||
// or `max_iterations` preconditioner solves, or earlier once the observed rate of convergence
// says `max_iterations` will not be enough. Every iterate x_j satisfies b . x_j > 0 (it is a
// descent direction for the quadratic model when b is minus a gradient), so an unconverged result
// is still a usable step direction.
PreconditionedCgResult preconditioned_cg(const Eigen::SparseMatrix<double>& lower, const SparseCholesky& preconditioner,
                                         const Eigen::VectorXd& b, double tolerance, int max_iterations);

}  // namespace erlangen
