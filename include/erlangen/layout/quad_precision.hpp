// Quadruple precision for the hyperbolic layout's frames and the Fuchsian group's side maps.
// A frame at hyperbolic distance d from the centre has entries ~e^d, and a side map is a
// quotient of two of them, so it keeps about eps e^(2d) of relative accuracy: x87 long double
// (eps 5e-20) runs out at d ~ 18 (genus 5 built-in surfaces, side mismatch 0.25) and d ~ 26 at
// genus 6 (mismatch 74). GCC's __float128 (113-bit significand, eps 1.9e-34; the arithmetic is
// libgcc's software floating point, no extra library) keeps 1e-11 at d = 26. Only products,
// sums and quotients are done in it: the O(1) local matrices (cosh, sin, ...) are evaluated in
// long double, whose 1e-19 relative error is a perturbation of the metric far below the flow's.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>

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
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 2, AddCost = 8, MulCost = 16 };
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
