#include "erlangen/linalg/preconditioned_cg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace erlangen {
namespace {

// The lower triangle of a 2D grid Laplacian plus `shift` times a varying diagonal: symmetric
// positive definite, with the pattern of a mesh Hessian.
Eigen::SparseMatrix<double> grid_matrix(int n, double shift, double wobble) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = id(i, j);
      double diagonal = shift * (1 + wobble * std::sin(0.37 * a));
      if (i + 1 < n) t.emplace_back(id(i + 1, j), a, -1.0), diagonal += 1;
      if (j + 1 < n) t.emplace_back(id(i, j + 1), a, -1.0), diagonal += 1;
      if (i > 0) diagonal += 1;
      if (j > 0) diagonal += 1;
      t.emplace_back(a, a, diagonal);
    }
  Eigen::SparseMatrix<double> lower(n * n, n * n);
  lower.setFromTriplets(t.begin(), t.end());
  return lower;
}

Eigen::VectorXd right_hand_side(Eigen::Index size) {
  Eigen::VectorXd b(size);
  for (Eigen::Index i = 0; i < size; ++i) b[i] = std::cos(1.3 * double(i)) + 0.1;
  return b;
}

TEST(PreconditionedCg, TheExactFactorSolvesInOneIteration) {
  const Eigen::SparseMatrix<double> A = grid_matrix(30, 0.5, 0.3);
  SparseCholesky factor;
  ASSERT_TRUE(factor.factorize(A));
  const Eigen::VectorXd b = right_hand_side(A.rows());
  const PreconditionedCgResult r = preconditioned_cg(A, factor, b, 1e-12, 10);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT((A.selfadjointView<Eigen::Lower>() * r.x - b).norm(), 1e-12 * b.norm());
}

TEST(PreconditionedCg, ANearbyFactorReachesTheDirectSolution) {
  // Factor of the matrix with a 20% different diagonal shift, solving the other.
  const Eigen::SparseMatrix<double> A = grid_matrix(40, 0.5, 0.3), nearby = grid_matrix(40, 0.6, 0.2);
  SparseCholesky exact, old;
  ASSERT_TRUE(exact.factorize(A));
  ASSERT_TRUE(old.factorize(nearby));
  const Eigen::VectorXd b = right_hand_side(A.rows());
  const PreconditionedCgResult r = preconditioned_cg(A, old, b, 1e-10, 30);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 1);
  EXPECT_LE(r.relative_residual, 1e-10);
  // The recurrence's residual is the true one.
  EXPECT_LT((A.selfadjointView<Eigen::Lower>() * r.x - b).norm(), 2e-10 * b.norm());
  const Eigen::VectorXd direct = exact.solve(b);
  EXPECT_LT((r.x - direct).norm(), 1e-8 * direct.norm());
}

TEST(PreconditionedCg, StopsEarlyWhenTheBudgetCannotBeMetAndStillDescends) {
  // A poor preconditioner (factor of a much stiffer matrix) and a tight tolerance: the observed
  // rate says 3 iterations will not do, so it stops before the budget, unconverged, with an
  // iterate that is still a descent direction (b . x = x . A x > 0).
  const Eigen::SparseMatrix<double> A = grid_matrix(40, 0.01, 0.0), stiff = grid_matrix(40, 5.0, 0.9);
  SparseCholesky old;
  ASSERT_TRUE(old.factorize(stiff));
  const Eigen::VectorXd b = right_hand_side(A.rows());
  const PreconditionedCgResult r = preconditioned_cg(A, old, b, 1e-14, 3);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.relative_residual, 1e-14);
  EXPECT_EQ(r.iterations, 2);  // judged after 2, not run to the budget
  EXPECT_GT(b.dot(r.x), 0);
  const PreconditionedCgResult longer = preconditioned_cg(A, old, b, 1e-14, 400);
  EXPECT_TRUE(longer.converged);
  EXPECT_GT(longer.iterations, 3);
}

TEST(PreconditionedCg, ZeroRightHandSideAndMissingFactor) {
  const Eigen::SparseMatrix<double> A = grid_matrix(5, 1.0, 0.0);
  SparseCholesky factor;
  EXPECT_THROW(preconditioned_cg(A, factor, right_hand_side(A.rows()), 1e-8, 5), std::logic_error);
  ASSERT_TRUE(factor.factorize(A));
  const PreconditionedCgResult r = preconditioned_cg(A, factor, Eigen::VectorXd::Zero(A.rows()), 1e-8, 5);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.x.norm(), 0);
}

}  // namespace
}  // namespace erlangen
