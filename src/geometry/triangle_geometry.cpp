#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

namespace {

// Half-perimeter s and the differences s - side i, with Kahan's parenthesisation on the sides
// sorted decreasingly: every difference is then of two nearby numbers and exact, so needles and
// caps keep full relative precision.
struct HalfPerimeter {
  double s;
  std::array<double, 3> d;  // s - side i, in the caller's order; clamped at 0
};

HalfPerimeter half_perimeter(double a, double b, double c) {
  const std::array<double, 3> side = {a, b, c};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return side[i] > side[j]; });
  const double x = side[order[0]], y = side[order[1]], z = side[order[2]];  // x >= y >= z
  HalfPerimeter h;
  h.s = 0.5 * (x + (y + z));
  h.d[order[0]] = 0.5 * std::max(0.0, z - (x - y));  // (y + z - x) / 2
  h.d[order[1]] = 0.5 * std::max(0.0, z + (x - y));  // (x + z - y) / 2
  h.d[order[2]] = 0.5 * std::max(0.0, x + (y - z));  // (x + y - z) / 2
  return h;
}

// The function of the half-angle formula tan^2(alpha/2) = F(s-b) F(s-c) / (F(s) F(s-a)): the
// identity, sinh or sin.
double half_angle_map(double x, Background background) {
  switch (background) {
    case Background::Euclidean: return x;
    case Background::Hyperbolic: return std::sinh(x);
    case Background::Spherical: return std::sin(x);
  }
  return x;
}

}  // namespace

const char* background_name(Background background) {
  switch (background) {
    case Background::Euclidean: return "euclidean";
    case Background::Hyperbolic: return "hyperbolic";
    case Background::Spherical: return "spherical";
  }
  return "unknown";
}

std::array<double, 3> corner_angles_from_lengths(double a, double b, double c, Background background) {
  // Euclidean angles depend on the ratios only; products of two lengths over- or underflow beyond
  // 2^+-500, so such triangles are first divided by a power of two (exactly).
  if (background == Background::Euclidean) {
    const double m = std::max({a, b, c});
    if (m > 0 && std::isfinite(m) && !(m > 0x1p-500 && m < 0x1p500)) {
      const double unit = std::ldexp(1.0, std::ilogb(m));
      a /= unit, b /= unit, c /= unit;
    }
  }
  const HalfPerimeter h = half_perimeter(a, b, c);
  const double fs = half_angle_map(h.s, background);
  std::array<double, 3> fd;
  for (int i = 0; i < 3; ++i) fd[i] = std::max(0.0, half_angle_map(h.d[i], background));
  std::array<double, 3> angles;
  for (int i = 0; i < 3; ++i)
    angles[i] = 2.0 * std::atan2(std::sqrt(fd[(i + 1) % 3] * fd[(i + 2) % 3]), std::sqrt(std::max(0.0, fs) * fd[i]));
  return angles;
}

double corner_angle_from_lengths(double a, double b, double c, Background background) {
  return corner_angles_from_lengths(a, b, c, background)[0];
}

double triangle_area_from_lengths(double a, double b, double c, Background background) {
  const HalfPerimeter h = half_perimeter(a, b, c);
  switch (background) {
    case Background::Euclidean: {
      const double p = h.s * h.d[0] * h.d[1] * h.d[2];
      return p > 0 ? std::sqrt(p) : 0.0;
    }
    case Background::Hyperbolic: {
      // tan(A/4) = sqrt(tanh(s/2) tanh((s-a)/2) tanh((s-b)/2) tanh((s-c)/2)).
      const double p = std::tanh(h.s / 2) * std::tanh(h.d[0] / 2) * std::tanh(h.d[1] / 2) * std::tanh(h.d[2] / 2);
      return p > 0 ? 4.0 * std::atan(std::sqrt(p)) : 0.0;
    }
    case Background::Spherical: {
      // L'Huilier: tan(E/4) = sqrt(tan(s/2) tan((s-a)/2) tan((s-b)/2) tan((s-c)/2)).
      const double p = std::tan(h.s / 2) * std::tan(h.d[0] / 2) * std::tan(h.d[1] / 2) * std::tan(h.d[2] / 2);
      return p > 0 ? 4.0 * std::atan(std::sqrt(p)) : 0.0;
    }
  }
  return 0.0;
}

bool satisfies_triangle_inequality(double a, double b, double c, Background background) {
  const bool finite = std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
  const bool ok = finite && a > 0 && b > 0 && c > 0 && a < b + c && b < c + a && c < a + b;
  if (background == Background::Spherical) return ok && a + b + c < 2 * std::numbers::pi;
  return ok;
}

}  // namespace erlangen
