// Möbius normalization of points on the unit sphere: the Möbius transformation (conformal
// automorphism of the sphere) after which the weighted centre of mass of the points is the
// origin. It exists and is unique up to a rotation when no point carries half of the total weight
// or more (Douady and Earle 1986); centering twice Möbius-equivalent point sets therefore gives
// configurations that differ by a rotation only.
//
// The weights stay with the points (they are the input's masses, e.g. vertex areas of the input
// mesh). The area of the image itself would be no use: the image of a sphere covers the sphere
// once whatever the Möbius map, so its area-weighted centroid is zero up to discretization.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <Eigen/Core>

#include <vector>

namespace erlangen {

// The ball automorphism that sends a (|a| < 1) to the origin, restricted to the unit sphere:
//   T_a(x) = ((1 - |a|^2)(x - a) - |x - a|^2 a) / (1 - 2 a.x + |a|^2 |x|^2).
Vec3 mobius_sphere_map(const Vec3& a, const Vec3& x);

struct MobiusCentering {
  std::vector<Vec3> points;  // the centred points, on the unit sphere
  Vec3 centroid = Vec3::Zero();  // weighted centroid of `points` (|centroid| <= tolerance when converged)
  int iterations = 0;
  bool converged = false;
};

struct MobiusCenteringOptions {
  double tolerance = 1e-12;  // on |centroid| (the sphere's radius is 1, so this is relative)
  int max_iterations = 100;
};

// Newton's method on a: at the current points, T_a moves the centroid c by -2 (I - M) a to first
// order, M = sum w x x^T / sum w, so a = (I - M)^-1 c / 2; steps are capped at |a| = 1/2 and the
// points renormalized after every map. Weights empty means equal weights.
MobiusCentering mobius_center(const std::vector<Vec3>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options = {});

}  // namespace erlangen
