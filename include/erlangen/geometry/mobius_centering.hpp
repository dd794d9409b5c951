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

#include "erlangen/core/quad.hpp"
#include "erlangen/mesh/polygon_soup.hpp"

#include <Eigen/Core>

#include <vector>

namespace erlangen {

// The ball automorphism that sends a (|a| < 1) to the origin, restricted to the unit sphere:
//   T_a(x) = ((1 - |a|^2)(x - a) - |x - a|^2 a) / (1 - 2 a.x + |a|^2 |x|^2).
Vec3 mobius_sphere_map(const Vec3& a, const Vec3& x);

// Möbius maps of the sphere as Lorentz matrices of R^{3,1} acting on the light cone: x on the
// sphere is the null vector (x, 1), and B maps x to the spatial part of B (x, 1) over its time
// part. Composing them is a matrix product, so a sequence of maps is applied to the points once.
using MobiusBoost = Eigen::Matrix<Quad, 4, 4>;
// T_a as a boost: the one taking the hyperboloid point over a (in the Poincaré ball) to the
// origin, [[I + 2 a a^T / (1 - |a|^2), -2 a / (1 - |a|^2)], [-2 a^T / (1 - |a|^2), (1 + |a|^2) / (1 - |a|^2)]],
// exact in quad from a double a (rational in a).
MobiusBoost mobius_sphere_boost(const Vec3& a);
QuadPoint apply_mobius_boost(const MobiusBoost& map, const QuadPoint& x);

struct MobiusCentering {
  std::vector<Vec3> points;  // the centred points, on the unit sphere (quad_points rounded)
  // The same in quadruple precision: a conformal image can squeeze parts of a surface to 1e-11
  // of the sphere, where double coordinates keep only ~1e-5 of the edges (core/quad.hpp).
  std::vector<QuadPoint> quad_points;
  MobiusBoost map = MobiusBoost::Identity();  // the points' map: quad_points = map (input)
  Vec3 centroid = Vec3::Zero();               // weighted centroid of `points` (|centroid| <= tolerance when converged)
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
// The iteration runs on the points rounded to double (the centroid needs no more), composing the
// maps in quad; the composed map is applied to the given points at the end and the centroid
// checked again on the result.
MobiusCentering mobius_center(const std::vector<QuadPoint>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options = {});
MobiusCentering mobius_center(const std::vector<Vec3>& points, const std::vector<double>& weights,
                              const MobiusCenteringOptions& options = {});

}  // namespace erlangen
