#include "erlangen/geometry/quad_triangle_geometry.hpp"

#include <quadmath.h>

#include <algorithm>
#include <array>

namespace erlangen {

QuadCorner hyperbolic_corner(Quad a, Quad b, Quad c) {
  // Half-perimeter differences of the sorted sides x >= y >= z, each of two nearby numbers.
  const std::array<Quad, 3> side = {a, b, c};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return side[i] > side[j]; });
  const Quad x = side[order[0]], y = side[order[1]], z = side[order[2]];
  const Quad zero = 0;
  const Quad s = (x + (y + z)) / 2;
  std::array<Quad, 3> d;
  d[order[0]] = std::max(zero, z - (x - y)) / 2;
  d[order[1]] = std::max(zero, z + (x - y)) / 2;
  d[order[2]] = std::max(zero, x + (y - z)) / 2;
  // tan^2(alpha / 2) = sinh(s - b) sinh(s - c) / (sinh(s) sinh(s - a)) = p / q.
  const Quad p = sinhq(d[1]) * sinhq(d[2]), q = sinhq(s) * sinhq(d[0]);
  QuadCorner corner;
  if (!(p + q > 0)) return corner;
  corner.angle = 2 * atan2q(sqrtq(p), sqrtq(q));
  corner.cos = (q - p) / (q + p);
  corner.sin = 2 * sqrtq(p * q) / (q + p);
  return corner;
}

}  // namespace erlangen
