// Quad is GCC's __float128 (IEEE binary128: 113-bit significand, eps 1.9e-34): + - * / are libgcc's
// software floating point, sqrtq, sinhq, atanq, ... come from libquadmath (linked with the library).
//
// Where it is needed: a frame of the hyperbolic layout at distance d from the centre has entries ~e^d,
// and a side map is a quotient of two of them, so it keeps about eps e^(2d) of relative accuracy.
// x87 long double (eps 5e-20) is spent by the reach of genus 5-6 domains (d ~ 18-26); Quad keeps
// ~1e-11 at d = 26. Only products, sums and quotients are done in it: the O(1) local matrices
// (cosh, sin, ...) are evaluated in long double, whose 1e-19 relative error perturbs the metric far
// less than the flow's tolerance. ("Quad" and "quad" in this code always mean this number type; the
// four vertices around a flipped edge are called a quadrilateral.)
#pragma once

#include <Eigen/Core>
#include <quadmath.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace erlangen {

using Quad = __float128;
using QuadFrame = Eigen::Matrix<Quad, 3, 3>;
using QuadPoint = Eigen::Matrix<Quad, 3, 1>;

// sqrt in quadruple precision: the long double root refined by one Newton step (which doubles
// its 64 correct bits).
inline Quad quad_sqrt(Quad x) {
  if (!(x > 0)) return x == 0 ? Quad(0) : Quad(std::numeric_limits<double>::quiet_NaN());
  const Quad s = std::sqrt(static_cast<long double>(x));
  return (s + x / s) / 2;
}

// 1 / sqrt(x) for x > 0 the same way, Newton's step r (3 - x r^2) / 2 needing no division: the
// layouts of genus 0 take a root per face, where quad's software division would cost twice.
inline Quad quad_inverse_sqrt(Quad x) {
  const Quad r = 1 / std::sqrt(static_cast<long double>(x));
  return r * (3 - x * r * r) / 2;
}

}  // namespace erlangen

namespace Eigen {

// What Eigen needs of a scalar type for products and sums (the generic, non-vectorized kernels).
template <>
struct NumTraits<__float128> {
  using Real = __float128;
  using NonInteger = __float128;
  using Literal = __float128;
  using Nested = __float128;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 2,
    AddCost = 8,
    MulCost = 16
  };
  static Real epsilon() { return Real(1.925929944387236e-34); }
  static Real dummy_precision() { return Real(1e-30); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return -highest(); }
  static Real infinity() { return Real(std::numeric_limits<double>::infinity()); }
  static Real quiet_NaN() { return Real(std::numeric_limits<double>::quiet_NaN()); }
  static int digits10() { return 33; }
  static int digits() { return 113; }
};

}  // namespace Eigen

namespace erlangen {

// F^-1 = J F^T J for F in O(2,1), J = diag(1, 1, -1), by sign changes. Exact only on the group,
// to |F^T J F - J| |F|^2: frames handed out by the layout are projected onto it first
// (lorentz_projected); products of them are off by their rounding, eps_quad e^(2d).
inline QuadFrame lorentz_inverse(const QuadFrame& f) {
  QuadFrame g = f.transpose();
  g.block<2, 1>(0, 2) = -g.block<2, 1>(0, 2);
  g.block<1, 2>(2, 0) = -g.block<1, 2>(2, 0);
  return g;
}

// Lorentz translation by d along the x axis, cosh from sinh in quad so that c^2 - s^2 = 1 holds to
// it: a pair rounded each on its own leaves the group by its rounding per face developed.
inline QuadFrame lorentz_translation_x(Quad d) {
  const Quad s = sinhq(d), c = quad_sqrt(1 + s * s);
  QuadFrame m;
  m << c, 0, s, 0, 1, 0, s, 0, c;
  return m;
}

// The same for a long double length, in `Real` (long double or Quad): sinh in long double and
// cosh from it in `Real`, so that c^2 - s^2 = 1 holds to `Real` (a long double pair rounded each
// on its own misses it by 1e-19, and frames that leave SO+(2,1) by that much per face drift off
// the group by ~1e-19 e^(2d), their points off the hyperboloid).
template <typename Real>
Eigen::Matrix<Real, 3, 3> lorentz_translation_x(long double d) {
  static_assert(std::is_same_v<Real, long double> || std::is_same_v<Real, Quad>);
  const Real s = std::sinh(d);
  Real c;
  if constexpr (std::is_same_v<Real, Quad>) c = quad_sqrt(1 + s * s);
  else c = std::sqrt(1 + s * s);
  Eigen::Matrix<Real, 3, 3> m;
  m << c, 0, s, 0, 1, 0, s, 0, c;
  return m;
}

// The frame of SO+(2,1) obtained from f, a frame slightly off the group, by orthonormalising its
// columns in the Minkowski metric <a, b> = a0 b0 + a1 b1 - a2 b2, the time column first: column 2
// (the image of the origin, which carries the frame's vertex) is only rescaled onto the
// hyperboloid, so the vertex keeps its ray (Klein coordinates) to rounding; column 0 loses its
// component along column 2, and column 1 its components along both. The polar factor
// f (3I - J f^T J f) / 2 would be as close to the group but moves the vertex by the defect.
// For f near the group (|f^T J f - J| << 1; far off it a column's norm can change sign). A frame at
// distance d keeps eps e^(2d) of the group afterwards (eps of Real), whatever it had.
template <typename Real>
Eigen::Matrix<Real, 3, 3> lorentz_projected(const Eigen::Matrix<Real, 3, 3>& f) {
  using Column = Eigen::Matrix<Real, 3, 1>;
  auto dot = [](const Column& a, const Column& b) -> Real { return a.x() * b.x() + a.y() * b.y() - a.z() * b.z(); };
  // 1 / sqrt(n): for the layout's n = 1 + O(1e-12) by its series, whose error 5 e^3 / 16 is below
  // eps for |n - 1| < 1e-7 in long double (1e-12 in quad), sparing a root and a division per
  // column on the 3M frames of a 1M-face layout.
  auto inverse_root = [](Real n) -> Real {
    const Real e = n - 1, series_limit = std::is_same_v<Real, Quad> ? Real(1e-12) : Real(1e-7);
    if (e < series_limit && e > -series_limit) return 1 - e / 2 + 3 * e * e / 8;
    if constexpr (std::is_same_v<Real, Quad>) return 1 / quad_sqrt(n);
    else return 1 / std::sqrt(n);
  };
  const Column t = f.col(2) * inverse_root(-dot(f.col(2), f.col(2)));
  Column x = f.col(0) + dot(f.col(0), t) * t;
  x *= inverse_root(dot(x, x));
  Column y = f.col(1) + dot(f.col(1), t) * t - dot(f.col(1), x) * x;
  y *= inverse_root(dot(y, y));
  Eigen::Matrix<Real, 3, 3> p;
  p << x, y, t;
  return p;
}

}  // namespace erlangen
