#include "erlangen/geometry/triangle_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

TEST(TriangleGeometry, RightTriangle) {
  const auto a = corner_angles_from_lengths(3, 4, 5);
  EXPECT_NEAR(a[2], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(a[0], std::atan2(3.0, 4.0), 1e-15);
  EXPECT_NEAR(a[0] + a[1] + a[2], std::numbers::pi, 1e-15);
  EXPECT_NEAR(triangle_area_from_lengths(3, 4, 5), 6.0, 1e-14);
}

TEST(TriangleGeometry, NeedleKeepsRelativePrecision) {
  // Isosceles needle with apex angle 2 * asin(eps / 2): acos of the cosine law would return 0 or
  // lose half the digits; the half-angle form keeps full relative precision.
  const double eps = 1e-9;
  const double apex = corner_angle_from_lengths(eps, 1.0, 1.0);
  EXPECT_NEAR(apex / (2 * std::asin(eps / 2)), 1.0, 1e-12);
  EXPECT_NEAR(triangle_area_from_lengths(1.0, 1.0, eps) / (0.5 * eps * std::sqrt(1 - eps * eps / 4)), 1.0, 1e-12);
}

TEST(TriangleGeometry, FlatAndInvalid) {
  EXPECT_DOUBLE_EQ(corner_angle_from_lengths(2, 1, 1), std::numbers::pi);
  EXPECT_DOUBLE_EQ(triangle_area_from_lengths(1, 1, 3), 0.0);
  EXPECT_TRUE(satisfies_triangle_inequality(1, 1, 1.5));
  EXPECT_FALSE(satisfies_triangle_inequality(1, 1, 2));
  EXPECT_FALSE(satisfies_triangle_inequality(1, 1, std::nan("")));
  EXPECT_FALSE(satisfies_triangle_inequality(-1, 1, 1));
}

}  // namespace
}  // namespace erlangen

namespace erlangen {
namespace {

// Hyperbolic and spherical laws checked against the cosine laws at well-conditioned angles, and
// areas against the angle defect/excess.
TEST(TriangleGeometry, HyperbolicAgreesWithCosineLaw) {
  const double a = 0.9, b = 1.3, c = 1.7;
  const auto angles = corner_angles_from_lengths(a, b, c, Background::Hyperbolic);
  const double cos_alpha = (std::cosh(b) * std::cosh(c) - std::cosh(a)) / (std::sinh(b) * std::sinh(c));
  EXPECT_NEAR(angles[0], std::acos(cos_alpha), 1e-13);
  const double cos_gamma = (std::cosh(a) * std::cosh(b) - std::cosh(c)) / (std::sinh(a) * std::sinh(b));
  EXPECT_NEAR(angles[2], std::acos(cos_gamma), 1e-13);
  const double defect = std::numbers::pi - (angles[0] + angles[1] + angles[2]);
  EXPECT_NEAR(triangle_area_from_lengths(a, b, c, Background::Hyperbolic), defect, 1e-13);
}

TEST(TriangleGeometry, SphericalAgreesWithCosineLaw) {
  const double a = 0.5, b = 0.8, c = 1.1;
  const auto angles = corner_angles_from_lengths(a, b, c, Background::Spherical);
  const double cos_alpha = (std::cos(a) - std::cos(b) * std::cos(c)) / (std::sin(b) * std::sin(c));
  EXPECT_NEAR(angles[0], std::acos(cos_alpha), 1e-13);
  const double excess = angles[0] + angles[1] + angles[2] - std::numbers::pi;
  EXPECT_NEAR(triangle_area_from_lengths(a, b, c, Background::Spherical), excess, 1e-13);
  // The octant triangle: three right angles, area pi/2.
  const double q = std::numbers::pi / 2;
  for (double angle : corner_angles_from_lengths(q, q, q, Background::Spherical)) EXPECT_NEAR(angle, q, 1e-14);
  EXPECT_NEAR(triangle_area_from_lengths(q, q, q, Background::Spherical), q, 1e-14);
}

TEST(TriangleGeometry, SmallTrianglesAreNearlyEuclideanWithFullPrecision) {
  // At scale eps the hyperbolic area is eps^2 * A_euclidean (1 + O(eps^2)); pi minus the angle sum
  // would lose every digit here, L'Huilier's form keeps them.
  const double eps = 1e-7;
  const double e = triangle_area_from_lengths(3 * eps, 4 * eps, 5 * eps);
  const double h = triangle_area_from_lengths(3 * eps, 4 * eps, 5 * eps, Background::Hyperbolic);
  const double s = triangle_area_from_lengths(3 * eps, 4 * eps, 5 * eps, Background::Spherical);
  EXPECT_NEAR(e, 6 * eps * eps, 1e-15 * e);
  EXPECT_NEAR(h / e, 1.0, 1e-12);
  EXPECT_NEAR(s / e, 1.0, 1e-12);
  EXPECT_LT(h, e);
  EXPECT_GT(s, e);
}

}  // namespace
}  // namespace erlangen
