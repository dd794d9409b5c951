// Euclidean triangles given by their side lengths, in numerically stable forms: angles from the
// half-angle formula (atan2 of square roots, never acos of the cosine law, which loses all
// precision for angles near 0 and pi) and areas from Kahan's ordering of Heron's formula.
#pragma once

#include <array>

namespace erlangen {

// Angles opposite sides a, b, c. Requires a triangle (strict triangle inequality); lengths that
// violate it give the degenerate angles (0 or pi) of the nearest flat triangle.
std::array<double, 3> corner_angles_from_lengths(double a, double b, double c);

// The angle opposite side a.
double corner_angle_from_lengths(double a, double b, double c);

// Area from side lengths (Kahan's stable Heron); 0 for a violated triangle inequality.
double triangle_area_from_lengths(double a, double b, double c);

// True when each length is positive, finite and strictly less than the sum of the other two.
bool satisfies_triangle_inequality(double a, double b, double c);

}  // namespace erlangen
