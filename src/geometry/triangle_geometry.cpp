#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

namespace {

// Twice (s - x) for each side x, and 2 s, with Kahan's parenthesisation on the sides sorted
// decreasingly: every difference is then of two nearby numbers and exact, so needles and caps
// keep full relative precision.
struct HalfPerimeterTerms {
  double s;                // 2 s
  std::array<double, 3> d; // 2 (s - side i), in the caller's order
};

HalfPerimeterTerms half_perimeter_terms(double a, double b, double c) {
  std::array<double, 3> side = {a, b, c};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return side[i] > side[j]; });
  const double x = side[order[0]], y = side[order[1]], z = side[order[2]];  // x >= y >= z
  HalfPerimeterTerms t;
  t.s = x + (y + z);
  t.d[order[0]] = std::max(0.0, z - (x - y));  // y + z - x
  t.d[order[1]] = std::max(0.0, z + (x - y));  // x + z - y
  t.d[order[2]] = std::max(0.0, x + (y - z));  // x + y - z
  return t;
}

}  // namespace

std::array<double, 3> corner_angles_from_lengths(double a, double b, double c) {
  // tan(alpha / 2) = sqrt((s - b)(s - c) / (s (s - a))).
  const HalfPerimeterTerms t = half_perimeter_terms(a, b, c);
  std::array<double, 3> angles;
  for (int i = 0; i < 3; ++i)
    angles[i] = 2.0 * std::atan2(std::sqrt(t.d[(i + 1) % 3] * t.d[(i + 2) % 3]), std::sqrt(t.s * t.d[i]));
  return angles;
}

double corner_angle_from_lengths(double a, double b, double c) { return corner_angles_from_lengths(a, b, c)[0]; }

double triangle_area_from_lengths(double a, double b, double c) {
  // Kahan: sort a >= b >= c, then the parenthesisation below is exact up to rounding.
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.0;
}

bool satisfies_triangle_inequality(double a, double b, double c) {
  const bool finite = std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
  return finite && a > 0 && b > 0 && c > 0 && a < b + c && b < c + a && c < a + b;
}

}  // namespace erlangen
