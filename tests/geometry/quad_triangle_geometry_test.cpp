#include "erlangen/geometry/quad_triangle_geometry.hpp"

#include <gtest/gtest.h>

#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace erlangen {
namespace {

// The long double turn of the layouts against closed forms and against the quadruple-precision
// corner: the double sinh values it starts from allow a few 1e-16 of error, no more.
TEST(HyperbolicCornerCosSin, MatchesTheEquilateralClosedForm) {
  for (double a : {1e-3, 0.1, 1.0, 3.0}) {
    // Hyperbolic law of cosines with three equal sides: cos alpha = cosh a / (cosh a + 1).
    const long double expected = std::cosh(static_cast<long double>(a)) / (std::cosh(static_cast<long double>(a)) + 1);
    const ExtendedCorner c = hyperbolic_corner_cos_sin(a, a, a);
    EXPECT_NEAR(double(c.cos), double(expected), 4e-16) << a;
    EXPECT_NEAR(double(c.sin), double(std::sqrt(1 - expected * expected)), 4e-16) << a;
  }
}

TEST(HyperbolicCornerCosSin, AgreesWithTheQuadCornerToDoubleRounding) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-3, 0.5);
  double worst_cos = 0, worst_sin_relative = 0;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const double b = std::pow(10.0, exponent(rng)), c = std::pow(10.0, exponent(rng));
    const double a =
        std::abs(b - c) + std::uniform_real_distribution<double>(0.0, 1.0)(rng) * (b + c - std::abs(b - c));
    if (!(a > std::abs(b - c) && a < b + c)) continue;
    const QuadCorner q = hyperbolic_corner(a, b, c, false);
    const ExtendedCorner e = hyperbolic_corner_cos_sin(a, b, c);
    worst_cos = std::max(worst_cos, double(fabsq(Quad(e.cos) - q.cos)));
    worst_sin_relative = std::max(worst_sin_relative, double(fabsq(Quad(e.sin) - q.sin) / q.sin));
    ++checked;
  }
  EXPECT_GT(checked, 15000);
  EXPECT_LT(worst_cos, 1e-15);
  // The sine keeps relative precision, down to needles (the half-angle formula does not cancel).
  EXPECT_LT(worst_sin_relative, 1e-15);
  std::printf("%d triangles: cos within %.3g, sin within %.3g relative\n", checked, worst_cos, worst_sin_relative);
}

TEST(HyperbolicCornerCosSin, DegenerateTrianglesGiveZeroOrStraightCorners) {
  const ExtendedCorner straight = hyperbolic_corner_cos_sin(2.0, 1.5, 0.5);  // a = b + c: the corner is pi
  EXPECT_EQ(straight.cos, -1.0L);
  EXPECT_EQ(straight.sin, 0.0L);
  const ExtendedCorner flat = hyperbolic_corner_cos_sin(0.5, 1.5, 2.0);  // opposite the short side: 0
  EXPECT_EQ(flat.cos, 1.0L);
  EXPECT_EQ(flat.sin, 0.0L);
}

}  // namespace
}  // namespace erlangen
