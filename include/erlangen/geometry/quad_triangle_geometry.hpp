// Hyperbolic triangles from their side lengths in quadruple precision (Quad, core/quad.hpp;
// the transcendental functions from GCC's libquadmath), for the metric polish and the layouts of
// domains that reach far from their centre: there an angle error delta moves a vertex by about
// delta sinh(reach), so the double angles of triangle_geometry.hpp (delta ~ 1e-16) are off by
// 1e-7 at reach 21. The same half-angle formula with Kahan's ordering of the half-perimeter
// differences as there.
#pragma once

#include "erlangen/core/quad.hpp"

#include <array>

namespace erlangen {

struct QuadCorner {
  Quad angle = 0;
  Quad cos = 1;  // of the angle, from the half-angle formula (no trigonometric call)
  Quad sin = 0;
};

// The corner opposite side a of the hyperbolic triangle with sides a, b, c. Requires a triangle
// (strict triangle inequality); a violated one gives the degenerate angle 0 or pi. Without
// `with_angle` only cos and sin are computed (angle left 0), saving the atan2.
QuadCorner hyperbolic_corner(Quad a, Quad b, Quad c, bool with_angle = true);

// All three corners, opposite a, b and c: the four sinh of the half-perimeter and its differences
// shared (libquadmath's functions are software, ~1 us each: this is what the polish costs).
std::array<QuadCorner, 3> hyperbolic_corners(Quad a, Quad b, Quad c);

// The cos and sin of the corner opposite side a of a triangle with double sides, for the long
// double layouts' turns: the same half-angle formula on double sinh values (relative error
// ~1e-16, as the double angle of triangle_geometry.hpp had) with the quotient in long double. No
// atan2 and no cos and sin of the angle: those would be most of the layout's cost.
struct ExtendedCorner {
  long double cos = 1;
  long double sin = 0;
};
ExtendedCorner hyperbolic_corner_cos_sin(double a, double b, double c);

}  // namespace erlangen
