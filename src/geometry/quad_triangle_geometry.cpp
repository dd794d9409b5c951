#include "erlangen/geometry/quad_triangle_geometry.hpp"

#include <quadmath.h>

#include <algorithm>
#include <cmath>

namespace erlangen {

namespace {

// The half-perimeter s and its differences s - a, s - b, s - c of sides a, b, c, each difference
// formed from the sorted sides x >= y >= z as a difference of two nearby numbers (Kahan's order).
template <typename Real>
std::array<Real, 4> half_perimeter_differences(Real a, Real b, Real c) {
  const std::array<Real, 3> side = {a, b, c};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return side[i] > side[j]; });
  const Real x = side[order[0]], y = side[order[1]], z = side[order[2]];
  const Real zero = 0;
  std::array<Real, 4> d;
  d[order[0]] = std::max(zero, z - (x - y)) / 2;
  d[order[1]] = std::max(zero, z + (x - y)) / 2;
  d[order[2]] = std::max(zero, x + (y - z)) / 2;
  d[3] = (x + (y + z)) / 2;
  return d;
}

// Corners i in `which` of the triangle a, b, c (the others left at their defaults).
std::array<QuadCorner, 3> corners_of(Quad a, Quad b, Quad c, const std::array<bool, 3>& which, bool with_angle) {
  const std::array<Quad, 4> d = half_perimeter_differences(a, b, c);
  const Quad fs = sinhq(d[3]);
  const std::array<Quad, 3> fd = {sinhq(d[0]), sinhq(d[1]), sinhq(d[2])};
  std::array<QuadCorner, 3> corners;
  for (int i = 0; i < 3; ++i) {
    if (!which[i]) continue;
    // tan^2(alpha_i / 2) = sinh(s - b) sinh(s - c) / (sinh(s) sinh(s - a)) = p / q.
    const Quad p = fd[(i + 1) % 3] * fd[(i + 2) % 3], q = fs * fd[i];
    if (!(p + q > 0)) continue;  // degenerate: angle 0
    if (with_angle) corners[i].angle = 2 * atan2q(sqrtq(p), sqrtq(q));
    corners[i].cos = (q - p) / (q + p);
    corners[i].sin = 2 * sqrtq(p * q) / (q + p);
  }
  return corners;
}

}  // namespace

std::array<QuadCorner, 3> hyperbolic_corners(Quad a, Quad b, Quad c) {
  return corners_of(a, b, c, {true, true, true}, true);
}

QuadCorner hyperbolic_corner(Quad a, Quad b, Quad c, bool with_angle) {
  return corners_of(a, b, c, {true, false, false}, with_angle)[0];
}

ExtendedCorner hyperbolic_corner_cos_sin(double a, double b, double c) {
  const std::array<double, 4> d = half_perimeter_differences(a, b, c);
  const long double p = static_cast<long double>(std::sinh(d[1])) * std::sinh(d[2]);
  const long double q = static_cast<long double>(std::sinh(d[3])) * std::sinh(d[0]);
  if (!(p + q > 0)) return {};  // degenerate: angle 0
  return {(q - p) / (q + p), 2 * std::sqrt(p * q) / (q + p)};
}

}  // namespace erlangen
