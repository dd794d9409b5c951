#include "erlangen/linalg/sparse_cholesky.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace erlangen {
namespace {

// The lower triangle of an n x n grid Laplacian plus a varying diagonal, and with `diagonals`
// also one diagonal of every grid square (what an edge flip adds to a mesh Hessian's pattern).
Eigen::SparseMatrix<double> grid_matrix(int n, bool diagonals) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = id(i, j);
      t.emplace_back(a, a, 4.5 + 0.3 * std::sin(0.37 * a));
      if (i + 1 < n) t.emplace_back(id(i + 1, j), a, -1.0);
      if (j + 1 < n) t.emplace_back(id(i, j + 1), a, -1.0);
      if (diagonals && i + 1 < n && j + 1 < n) t.emplace_back(id(i + 1, j + 1), a, -0.2);
    }
  Eigen::SparseMatrix<double> lower(n * n, n * n);
  lower.setFromTriplets(t.begin(), t.end());
  return lower;
}

TEST(SparseCholesky, ReanalysisKeepingTheOrderingFactorsAGrownPattern) {
  const Eigen::SparseMatrix<double> before = grid_matrix(40, false), after = grid_matrix(40, true);
  Eigen::VectorXd b(after.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = std::cos(1.3 * double(i)) + 0.1;
  SparseCholesky kept;
  ASSERT_TRUE(kept.factorize(before));
  kept.reanalyze_keeping_ordering(after);
  EXPECT_FALSE(kept.factorized());  // the analysis replaced the factor
  ASSERT_TRUE(kept.factorize(after));
  SparseCholesky fresh;
  ASSERT_TRUE(fresh.factorize(after));
  const Eigen::VectorXd x = kept.solve(b), y = fresh.solve(b);
  const Eigen::SparseMatrix<double> full = after.selfadjointView<Eigen::Lower>();
  EXPECT_LT((full * x - b).norm() / b.norm(), 1e-14);
  EXPECT_LT((x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff(), 1e-13);
}

}  // namespace
}  // namespace erlangen
