// Triangles given by their side lengths in the three constant-curvature backgrounds, in
// numerically stable forms: angles from half-angle formulas (atan2 of square roots, never acos of
// the cosine law, which loses all precision for angles near 0 and pi) with Kahan's ordering of
// the half-perimeter differences, and areas from Heron (Euclidean) or L'Huilier's formulas
// (hyperbolic and spherical: never pi minus the angle sum, which cancels for small triangles).
#pragma once

#include <array>

namespace erlangen {

// The model geometry a metric lives in: curvature 0, -1 or +1.
enum class Background { Euclidean, Hyperbolic, Spherical };

const char* background_name(Background background);  // "euclidean", "hyperbolic", "spherical"

// Angles opposite sides a, b, c. Requires a triangle (strict triangle inequality, and for the
// sphere a + b + c < 2 pi); violated inputs give the degenerate angles (0 or pi) of the nearest
// flat triangle.
std::array<double, 3> corner_angles_from_lengths(double a, double b, double c,
                                                 Background background = Background::Euclidean);

// The angle opposite side a.
double corner_angle_from_lengths(double a, double b, double c, Background background = Background::Euclidean);

// Area from side lengths; 0 for a violated triangle inequality.
double triangle_area_from_lengths(double a, double b, double c, Background background = Background::Euclidean);

// True when each length is positive, finite and strictly less than the sum of the other two
// (and, on the sphere, the perimeter is below 2 pi).
bool satisfies_triangle_inequality(double a, double b, double c, Background background = Background::Euclidean);

}  // namespace erlangen
