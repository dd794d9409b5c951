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
