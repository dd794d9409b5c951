// Klein-model matrices: the conjugation identity M·(β(z), 1)ᵀ ∝ (β(φ(z)), 1)ᵀ, SO⁺(2,1), and the
// paper's closed form and tables (see docs/klein-model.md).
#include "erlangen/hyperbolic/klein.hpp"
#include "paper_tables.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace erlangen::hyperbolic {
namespace {

constexpr double kPi = std::numbers::pi;

PoincarePoint random_point(std::mt19937& rng, double max_radius = 0.95) {
  std::uniform_real_distribution<double> r(0, 1), t(-kPi, kPi);
  return PoincarePoint(std::polar(std::sqrt(r(rng)) * max_radius, t(rng)));
}

PaperMobius random_paper(std::mt19937& rng) {
  std::uniform_real_distribution<double> t(-kPi, kPi);
  return {std::polar(1.0, t(rng)), random_point(rng, 0.9).z};
}

// Largest deviation of M·(β(z),1) from a multiple of (β(φ(z)),1), over sample points.
double conjugation_residual(const Eigen::Matrix3d& m, const Mobius& phi, std::mt19937& rng) {
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const PoincarePoint p = random_point(rng);
    const Eigen::Vector3d image = m * homogeneous(to_klein(p));
    const Eigen::Vector3d expected = homogeneous(to_klein(phi(p)));
    worst = std::max(worst, (image / image(2) - expected).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(Klein, MatrixConjugatesTheMobiusMap) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Mobius phi = Mobius::from_paper(random_paper(rng));
    EXPECT_LT(conjugation_residual(klein_matrix(phi), phi, rng), 1e-13);
  }
}

TEST(Klein, MatrixIsInSO21) {
  std::mt19937 rng(12);
  const Eigen::Matrix3d J = lorentz_form();
  for (int i = 0; i < 200; ++i) {
    const Mobius phi = Mobius::from_paper(random_paper(rng));
    const Eigen::Matrix3d m = klein_matrix(phi);
    const double scale = m.cwiseAbs().maxCoeff();
    EXPECT_NEAR(m.determinant(), 1, 1e-12 * scale * scale * scale);
    EXPECT_LT((m.transpose() * J * m - J).cwiseAbs().maxCoeff(), 1e-13 * scale * scale);
    EXPECT_GE(m(2, 2), 1);
    // Independent of the lift, a homomorphism, and invertible back to the map.
    EXPECT_LT((klein_matrix(phi * Mobius::rotation(2 * kPi)) - m).cwiseAbs().maxCoeff(), 1e-13 * scale);
    const Mobius psi = Mobius::from_paper(random_paper(rng));
    const Eigen::Matrix3d composed = klein_matrix(phi * psi);
    EXPECT_LT((composed - m * klein_matrix(psi)).cwiseAbs().maxCoeff(), 1e-12 * composed.cwiseAbs().maxCoeff());
    EXPECT_LT((klein_matrix(phi.inverse()) - m.inverse()).cwiseAbs().maxCoeff(), 1e-12 * scale * scale);
    EXPECT_TRUE(mobius_from_klein(m).same_map(phi, 1e-10));
    EXPECT_TRUE(mobius_from_klein(-3.0 * m).same_map(phi, 1e-10));
  }
  EXPECT_LT((klein_matrix(Mobius::identity()) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
}

// The paper's τ = (1/λ)·O·T (§5.3) as printed is the Klein matrix of −φ (rotation θ + π), not of
// φ; with the last row of T negated (and 1/(1−|z0|²) for 1/λ) it is exactly klein_matrix(φ).
TEST(Klein, PaperClosedFormIsOffByAHalfTurn) {
  std::mt19937 rng(13);
  const Eigen::Matrix3d half_turn = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  for (int i = 0; i < 200; ++i) {
    const PaperMobius p = random_paper(rng);
    const Mobius phi = Mobius::from_paper(p);
    const Eigen::Matrix3d k = klein_matrix(phi);
    const Eigen::Matrix3d printed = paper_klein_matrix_as_printed(p);
    const double scale = k.cwiseAbs().maxCoeff();
    // As printed: fails the identity for φ ...
    EXPECT_GT(conjugation_residual(printed, phi, rng), 1e-3);
    // ... but satisfies it exactly for −φ, and is in SO⁺(2,1) (det 1, bottom-right > 0).
    const Mobius minus_phi = Mobius::from_paper(-p.rotation, p.z0);
    EXPECT_LT(conjugation_residual(printed, minus_phi, rng), 1e-13);
    EXPECT_LT((printed - half_turn * k).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_NEAR(printed.determinant(), 1, 1e-12 * scale * scale * scale);
    // Not an inverse/transpose slip: none of those fits φ either.
    EXPECT_GT(conjugation_residual(printed.inverse(), phi, rng), 1e-3);
    EXPECT_GT(conjugation_residual(printed.transpose(), phi, rng), 1e-3);
    // Corrected form.
    EXPECT_LT((paper_klein_matrix_corrected(p) - k).cwiseAbs().maxCoeff(), 1e-13 * scale);
  }
}

// The paper's Klein table for the eight model is its printed closed form applied to its Poincaré
// table (so: the Klein matrix of −φ, = diag(−1,−1,1)·klein_matrix(φ)), equal entry by entry to
// the printed digits, with no rescaling.
TEST(Klein, PaperEightModelTableIsThePrintedClosedForm) {
  const Eigen::Matrix3d half_turn = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  for (const auto& g : test::eight_model()) {
    const Eigen::Matrix3d table = test::klein_table_matrix(g);
    const Eigen::Matrix3d k = klein_matrix(Mobius::from_paper(g.poincare));
    const Eigen::Matrix3d printed = paper_klein_matrix_as_printed(g.poincare);
    // Six significant digits: entries up to 28.5 are printed to 1e-4, so ≤ 5e-5 plus the
    // propagated rounding of the Poincaré table (entries of size ~30 amplify 5e-7 by ~100).
    const double rel_printed = (printed - table).cwiseAbs().maxCoeff() / table.cwiseAbs().maxCoeff();
    const double rel_half_turn = (half_turn * k - table).cwiseAbs().maxCoeff() / table.cwiseAbs().maxCoeff();
    const double rel_ours =
        std::min((k - table).cwiseAbs().maxCoeff(), (k + table).cwiseAbs().maxCoeff()) / table.cwiseAbs().maxCoeff();
    std::printf("%s: table vs printed closed form %.2e, vs diag(-1,-1,1)*K %.2e, vs +-K %.2e\n", g.name, rel_printed,
                rel_half_turn, rel_ours);
    EXPECT_LT(rel_printed, 1e-5);
    EXPECT_LT(rel_half_turn, 1e-5);
    EXPECT_GT(rel_ours, 0.5);
    // The table's matrices are in SO⁺(2,1) to their digits.
    EXPECT_NEAR(table.determinant(), 1, 1e-2);
    EXPECT_GT(table(2, 2), 0);
  }
  // So the Klein table is not the same group: its maps (the half-turned generators) break the
  // surface relation badly, while K(φ) of the Poincaré table keeps it (mobius_test.cpp).
  std::vector<Mobius> from_table;
  for (const auto& g : test::eight_model()) from_table.push_back(mobius_from_klein(test::klein_table_matrix(g)));
  const double residual = canonical_relation(from_table).distance_to_identity();
  std::printf("eight model: relation residual of the Klein table's maps %.3e\n", residual);
  EXPECT_GT(residual, 1.0);
}

}  // namespace
}  // namespace erlangen::hyperbolic
