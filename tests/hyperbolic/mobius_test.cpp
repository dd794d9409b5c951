// Invariants of the Poincaré-disk primitives and of SU(1,1) Möbius maps.
#include "erlangen/hyperbolic/mobius.hpp"
#include "paper_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace erlangen::hyperbolic {
namespace {

constexpr double kPi = std::numbers::pi;

PoincarePoint random_point(std::mt19937& rng, double max_radius = 0.95) {
  std::uniform_real_distribution<double> r(0, max_radius), t(-kPi, kPi);
  return PoincarePoint(std::polar(std::sqrt(r(rng) / max_radius) * max_radius, t(rng)));
}

Mobius random_mobius(std::mt19937& rng) {
  std::uniform_real_distribution<double> t(-kPi, kPi);
  return Mobius::from_paper(std::polar(1.0, t(rng)), random_point(rng, 0.9).z);
}

TEST(Poincare, KleinConversionMatchesPaperFormulaAndRoundTrips) {
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) {
    const PoincarePoint p = random_point(rng, 0.999);
    const KleinPoint k = to_klein(p);
    EXPECT_LT(std::abs(k.k), 1.0);
    EXPECT_NEAR(std::abs(k.k - 2.0 * p.z / (1.0 + std::norm(p.z))), 0, 1e-15);
    // The paper's β⁻¹ (eq. 1), (1 − √(1−|k|²))/|k|² · k, against the stable form used.
    const double n = std::norm(k.k);
    const Complex paper_inverse = (1 - std::sqrt(1 - n)) / n * k.k;
    EXPECT_NEAR(std::abs(to_poincare(k).z - paper_inverse), 0, 1e-9);
    EXPECT_NEAR(std::abs(to_poincare(k).z - p.z), 0, 1e-12);
  }
  EXPECT_EQ(to_poincare(KleinPoint(0, 0)).z, Complex(0, 0));  // the paper's form is 0/0 here
}

TEST(Poincare, DistanceFormulas) {
  std::mt19937 rng(2);
  for (int i = 0; i < 200; ++i) {
    const PoincarePoint p = random_point(rng), q = random_point(rng);
    const double d = distance(p, q);
    const double atanh_form = 2 * std::atanh(std::abs(p.z - q.z) / std::abs(1.0 - std::conj(q.z) * p.z));
    const double acosh_form = std::acosh(1 + 2 * std::norm(p.z - q.z) / ((1 - std::norm(p.z)) * (1 - std::norm(q.z))));
    EXPECT_NEAR(d, atanh_form, 1e-12 * (1 + d));
    EXPECT_NEAR(d, acosh_form, 1e-9 * (1 + d));
    EXPECT_NEAR(d, distance(q, p), 1e-12 * (1 + d));
    EXPECT_NEAR(distance(to_klein(p), to_klein(q)), d, 1e-11 * (1 + d));
  }
  // Radial: d(0, r) = 2 atanh r, and point_at_distance inverts it, also far out.
  for (double d : {0.0, 0.1, 1.0, 5.0, 20.0, 30.0}) {
    const PoincarePoint p = point_at_distance(d, 0.7);
    EXPECT_NEAR(std::arg(p.z == Complex(0, 0) ? std::polar(1.0, 0.7) : p.z), 0.7, 1e-15);
    // For the stored r = |p| (1 − r is exact in floating point for r ≥ 1/2) the distance is
    // log((1+r)/(1−r)) to rounding; against d itself the limit is the representation of r:
    // a relative error eps in r is an absolute error ~2 eps/(1 − r) in d (6e-4 at d = 30).
    const double r = std::abs(p.z);
    EXPECT_NEAR(distance(PoincarePoint(0, 0), p), std::log((1 + r) / (1 - r)), 1e-14 * (1 + d)) << d;
    EXPECT_NEAR(distance(PoincarePoint(0, 0), p), d, 1e-14 * (1 + d) + 4e-16 / (1 - r)) << d;
  }
  // Near the ideal boundary the naive atanh form loses all digits; the stable one does not.
  const PoincarePoint far1 = point_at_distance(30, 0), far2 = point_at_distance(30, 1e-3);
  const double exact = std::acosh(
      1 + 2 * std::norm(far1.z - far2.z) /
              ((1 - std::abs(far1.z)) * (1 + std::abs(far1.z)) * (1 - std::abs(far2.z)) * (1 + std::abs(far2.z))));
  EXPECT_NEAR(distance(far1, far2), exact, 1e-9 * exact);
}

TEST(Poincare, GeodesicIsOrthogonalCircleThroughBothPoints) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const PoincarePoint p = random_point(rng), q = random_point(rng);
    const GeodesicArc arc = geodesic_arc(p, q);
    const Geodesic& g = arc.geodesic;
    EXPECT_NEAR(std::abs(g.ideal_start), 1, 1e-12);
    EXPECT_NEAR(std::abs(g.ideal_end), 1, 1e-12);
    ASSERT_FALSE(g.is_diameter);
    EXPECT_NEAR(std::norm(g.center), g.radius * g.radius + 1, 1e-9 * std::norm(g.center));  // orthogonal
    EXPECT_NEAR(std::abs(p.z - g.center), g.radius, 1e-9 * g.radius);
    EXPECT_NEAR(std::abs(q.z - g.center), g.radius, 1e-9 * g.radius);
    EXPECT_NEAR(std::abs(g.ideal_start - g.center), g.radius, 1e-9 * g.radius);
    EXPECT_LT(std::abs(arc.sweep), kPi);
    EXPECT_NEAR(std::abs(arc.euclidean_point(0) - p.z), 0, 1e-9);
    EXPECT_NEAR(std::abs(arc.euclidean_point(1) - q.z), 0, 1e-9);
    // The drawn arc stays in the disk, and the hyperbolic midpoint is on it and halfway.
    for (double s : {0.25, 0.5, 0.75}) EXPECT_LT(std::abs(arc.euclidean_point(s)), 1);
    const PoincarePoint m = geodesic_point(p, q, 0.5);
    EXPECT_NEAR(std::abs(m.z - g.center), g.radius, 1e-9 * g.radius);
    EXPECT_NEAR(distance(p, m), distance(m, q), 1e-9);
    // Along the polyline the distances add up: it is the geodesic.
    const auto line = arc.polyline(8);
    double length = 0;
    for (std::size_t k = 1; k < line.size(); ++k)
      length += distance(PoincarePoint(line[k - 1]), PoincarePoint(line[k]));
    EXPECT_NEAR(length, distance(p, q), 1e-9);
  }
  // Two points 35 from the origin on opposite sides (corners of casting.off's domain on the word
  // path): |(q - p) / (1 - conj(p) q)| rounds to 1, where 2 atanh of it was infinite and the
  // polyline NaN. The midpoint is the origin, to what the inputs hold: a point 35 out lies within
  // ~11 ulps of the circle, so its own position is known to ~0.1 (hyperbolic).
  const PoincarePoint far_east = point_at_distance(35, 0), far_west = point_at_distance(35, kPi);
  const auto far_line = geodesic_arc(far_east, far_west).polyline(32);
  for (const Complex& z : far_line) EXPECT_TRUE(std::isfinite(z.real()) && std::isfinite(z.imag()));
  const PoincarePoint middle = geodesic_point(far_east, far_west, 0.5);
  std::printf("far geodesic: midpoint %.3g from the origin\n", distance(middle, PoincarePoint(0, 0)));
  EXPECT_LT(distance(middle, PoincarePoint(0, 0)), 0.2);
  const GeodesicArc diameter = geodesic_arc(PoincarePoint(-0.3, -0.3), PoincarePoint(0.5, 0.5));
  EXPECT_TRUE(diameter.geodesic.is_diameter);
  EXPECT_NEAR(std::abs(diameter.geodesic.ideal_end - std::polar(1.0, kPi / 4)), 0, 1e-12);
  EXPECT_NEAR(std::abs(diameter.euclidean_point(0.5) - Complex(0.1, 0.1)), 0, 1e-15);
}

TEST(Mobius, IsSU11AndPreservesDistances) {
  std::mt19937 rng(4);
  for (int i = 0; i < 100; ++i) {
    const Mobius m = random_mobius(rng);
    EXPECT_NEAR(m.det(), 1, 1e-13);
    const auto mat = m.matrix();
    EXPECT_EQ(mat[1][0], std::conj(mat[0][1]));
    EXPECT_EQ(mat[1][1], std::conj(mat[0][0]));
    for (int k = 0; k < 10; ++k) {
      const PoincarePoint p = random_point(rng), q = random_point(rng);
      EXPECT_LT(std::abs(m(p).z), 1);
      const double d = distance(p, q);
      EXPECT_NEAR(distance(m(p), m(q)), d, 1e-9 * (1 + d));
    }
  }
  EXPECT_THROW(Mobius(Complex(1, 0), Complex(2, 0)), std::invalid_argument);
  // Normalization divides by √det.
  const Mobius scaled(Complex(3, 1), Complex(1, -2));
  EXPECT_NEAR(scaled.det(), 1, 1e-15);
  EXPECT_NEAR(
      std::abs(scaled.apply(0.3) - (Complex(3, 1) * 0.3 + Complex(1, -2)) / (Complex(1, 2) * 0.3 + Complex(3, -1))), 0,
      1e-15);
}

TEST(Mobius, CompositionAndInverseActOnPoints) {
  std::mt19937 rng(5);
  for (int i = 0; i < 100; ++i) {
    const Mobius f = random_mobius(rng), g = random_mobius(rng);
    const PoincarePoint p = random_point(rng);
    EXPECT_NEAR(std::abs((f * g)(p).z - f(g(p)).z), 0, 1e-12);
    EXPECT_NEAR(std::abs(f.inverse()(f(p)).z - p.z), 0, 1e-12);
    EXPECT_LT((f * f.inverse()).distance_to_identity(), 1e-13);
    EXPECT_NEAR((f * g).det(), 1, 1e-12);
    EXPECT_TRUE(f.same_map(f * Mobius::identity()));
    EXPECT_FALSE(f.same_map(g, 1e-6));
  }
  // A 2π rotation is −I: the same map.
  EXPECT_LT(Mobius::rotation(2 * kPi).distance_to_identity(), 1e-15);
}

TEST(Mobius, PaperFormRoundTrip) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> t(-kPi, kPi);
  for (int i = 0; i < 100; ++i) {
    const Complex rotation = std::polar(1.0, t(rng));
    const Complex z0 = random_point(rng).z;
    const Mobius m = Mobius::from_paper(rotation, z0);
    for (int k = 0; k < 5; ++k) {
      const Complex z = random_point(rng).z;
      const Complex paper = rotation * (z - z0) / (1.0 - std::conj(z0) * z);
      EXPECT_NEAR(std::abs(m.apply(z) - paper), 0, 1e-12);
    }
    EXPECT_NEAR(std::abs(m.apply(z0)), 0, 1e-14);  // a z0 + b cancels terms of size |z0|/√(1−|z0|²) ≤ 2.1
    const PaperMobius back = m.to_paper();
    EXPECT_NEAR(std::abs(back.rotation - rotation), 0, 1e-13);
    EXPECT_NEAR(std::abs(back.z0 - z0), 0, 1e-13);
    // And back from −M (the other lift): the same paper form.
    const PaperMobius other = (m * Mobius::rotation(2 * kPi)).to_paper();
    EXPECT_NEAR(std::abs(other.rotation - rotation), 0, 1e-13);
    EXPECT_NEAR(std::abs(other.z0 - z0), 0, 1e-13);
  }
  EXPECT_THROW(Mobius::from_paper(Complex(1, 0), Complex(1, 0)), std::invalid_argument);
}

TEST(Mobius, TwoPointMapping) {
  std::mt19937 rng(7);
  for (int i = 0; i < 100; ++i) {
    const PoincarePoint p = random_point(rng), q = random_point(rng);
    const Mobius target = random_mobius(rng);
    const PoincarePoint p2 = target(p), q2 = target(q);
    EXPECT_LT(Mobius::mapping_mismatch(p, q, p2, q2), 1e-9);
    const Mobius m = Mobius::mapping(p, q, p2, q2);
    EXPECT_NEAR(std::abs(m(p).z - p2.z), 0, 1e-10);
    EXPECT_NEAR(std::abs(m(q).z - q2.z), 0, 1e-10);
    EXPECT_TRUE(m.same_map(target, 1e-8));  // unique
    // §4.3's μ: z0 to 0, z1 to the positive real axis.
    const Mobius mu = Mobius::normalizing(p, q);
    EXPECT_NEAR(std::abs(mu(p).z), 0, 1e-14);
    EXPECT_GT(mu(q).z.real(), 0);
    EXPECT_NEAR(mu(q).z.imag(), 0, 1e-12);
    // The paper's printed ψ1 = μ1 ∘ μ0⁻¹ does not take p to p2 (its μ's map the points to 0).
    const Mobius printed = Mobius::normalizing(p2, q2) * Mobius::normalizing(p, q).inverse();
    EXPECT_GT(std::abs(printed(p).z - p2.z), 1e-6);
  }
}

TEST(Mobius, TraceTranslationLengthAndAxis) {
  std::mt19937 rng(8);
  for (int i = 0; i < 100; ++i) {
    // Translation by L along the real axis, conjugated somewhere.
    std::uniform_real_distribution<double> len(0.1, 6);
    const double L = len(rng);
    const Mobius translation(Complex(std::cosh(L / 2), 0), Complex(std::sinh(L / 2), 0));
    EXPECT_NEAR(translation.apply(0).real(), std::tanh(L / 2), 1e-15);
    const Mobius c = random_mobius(rng);
    const Mobius m = c * translation * c.inverse();
    EXPECT_NEAR(std::abs(m.trace()), 2 * std::cosh(L / 2), 1e-9 * std::cosh(L / 2));
    EXPECT_TRUE(m.is_hyperbolic());
    EXPECT_NEAR(m.translation_length(), L, 1e-9);
    const auto ends = m.axis_endpoints();
    ASSERT_TRUE(ends);
    EXPECT_NEAR(std::abs(ends->first - c.apply(-1)), 0, 1e-8);  // repelling
    EXPECT_NEAR(std::abs(ends->second - c.apply(1)), 0, 1e-8);  // attracting
    EXPECT_NEAR(std::abs(m.apply(ends->second) - ends->second), 0, 1e-8);
    // Every point on the axis moves by exactly L.
    const PoincarePoint on_axis = c(PoincarePoint(0.3, 0));
    EXPECT_NEAR(distance(on_axis, m(on_axis)), L, 1e-8);
  }
  EXPECT_TRUE(Mobius::rotation(1.0).is_elliptic());
  EXPECT_FALSE(Mobius::rotation(1.0).axis_endpoints());
  EXPECT_EQ(Mobius::rotation(1.0).translation_length(), 0);
}

TEST(Mobius, WordConventionFirstLetterActsFirst) {
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    const Mobius g1 = random_mobius(rng), g2 = random_mobius(rng), g3 = random_mobius(rng);
    const PoincarePoint p = random_point(rng);
    // η(γ1 γ2) = η(γ2) ∘ η(γ1): apply η(γ1) first.
    EXPECT_NEAR(std::abs(word_product({g1, g2})(p).z - g2(g1(p)).z), 0, 1e-12);
    EXPECT_NEAR(std::abs(word_product({g1, g2, g3})(p).z - g3(g2(g1(p))).z), 0, 1e-12);
    EXPECT_GT(std::abs(word_product({g1, g2})(p).z - g1(g2(p)).z), 1e-9);
    EXPECT_LT(word_product({}).distance_to_identity(), 1e-15);
  }
}

// The paper's eight-model generators satisfy the canonical relation with its word convention only:
// residual 9.97e-4 (measured), against ~1e4 with left-to-right composition. The printed six digits
// do not explain all of it: the smallest change of the 16 printed numbers that makes the relation
// exact (Gauss–Newton, minimal norm) changes them by up to 4.0e-6 (L2 norm > 4e-6), more than the
// rounding half-unit 5e-7 allows (L2 ≤ 2e-6), so the published group itself carried a relation
// error of this size. Bound: 2e-3.
TEST(Mobius, PaperEightModelRelation) {
  std::vector<Mobius> g;
  for (const auto& gen : test::eight_model()) g.push_back(Mobius::from_paper(gen.poincare));
  const double residual = canonical_relation(g).distance_to_identity();
  std::printf("eight model: relation residual (paper convention) %.3e\n", residual);
  EXPECT_LT(residual, 2e-3);
  std::vector<Mobius> word;
  for (std::size_t i = 0; i < g.size(); i += 2)
    word.insert(word.end(), {g[i], g[i + 1], g[i].inverse(), g[i + 1].inverse()});
  const std::vector<Mobius> reversed(word.rbegin(), word.rend());
  const double other = word_product(reversed).distance_to_identity();
  std::printf("eight model: relation residual (left-to-right composition) %.3e\n", other);
  EXPECT_GT(other, 1.0);
  for (const Mobius& m : g) EXPECT_TRUE(m.is_hyperbolic());
}

}  // namespace
}  // namespace erlangen::hyperbolic
