// Circle-packing metrics (Thurston; Chow and Luo 2003; Jin, Luo and Gu, "Computing surface
// hyperbolic structure and real projective structure", §3.1): a circle of radius gamma_i at every
// vertex and an intersection angle Phi_ij in [0, pi/2] at every edge (0: tangent circles, pi/2:
// orthogonal ones). The lengths follow from the cosine law of the background,
//   Euclidean:  l^2     = g_i^2 + g_j^2 + 2 g_i g_j cos Phi                       (paper eq. 2)
//   hyperbolic: cosh l  = cosh g_i cosh g_j + sinh g_i sinh g_j cos Phi
// A discrete conformal map keeps Phi and changes only the radii.
//
// Departures from the paper: (1) the paper writes only the Euclidean law (eq. 2) although its
// flow is hyperbolic; Erlangen uses each background's own law during the flow, so the flowed
// triangles are true hyperbolic triangles. (2) Phi is fitted to the input with the Euclidean law,
// because the input metric is Euclidean: Phi then captures the input's conformal structure and
// does not depend on the input's scale (the paper's least-squares fit leaves this open).
#pragma once

#include "erlangen/flow/conformal_problem.hpp"

namespace erlangen {

struct CirclePacking {
  EdgeData<double> phi;       // intersection angles, in [0, pi/2]
  VertexData<double> radius;  // Euclidean radii fitted to the input, in the input's length unit
  // How far the fitted Euclidean circle-packing lengths are from the input lengths: Phi must be
  // clamped to [0, pi/2] where the radii cannot reproduce an edge (obtuse and sliver triangles).
  double max_relative_length_error = 0;
  double mean_relative_length_error = 0;
  Index clamped_edges = 0;
  // Vertices whose Phi were scaled down to meet Thurston's vertex condition (a zero-curvature
  // solution cannot exist otherwise).
  Index reduced_vertices = 0;
};

// Radii: the mean tangent radius of each vertex's corners, grown until the circles of every edge
// overlap (small Phi: see the .cpp for why); then Phi from the Euclidean cosine law, clamped to
// [0, pi/2].
CirclePacking fit_circle_packing(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

// The length of an edge between circles of radii gi, gj meeting at angle phi, written without
// cancellation: l^2 = (gi + gj)^2 - 4 gi gj sin^2(phi/2) and
// sinh^2(l/2) = sinh^2((gi + gj)/2) - sinh gi sinh gj sin^2(phi/2).
double circle_packing_length(double gi, double gj, double phi, Background background);

// d l / d u_i for the flow variable u_i of the circle at i (see radius_from_u).
double circle_packing_length_derivative(double gi, double gj, double phi, double length, Background background);

// The flow variables: u = ln gamma (Euclidean) and u = ln tanh(gamma / 2) (hyperbolic, paper
// §3.3; u < 0), under which the flow is du/dt = -K and K is the gradient of a convex energy.
double radius_from_u(double u, Background background);
double u_from_radius(double radius, Background background);

// Circle-packing metrics with fixed Phi as functions of u.
class CirclePackingProblem : public ConformalMetricProblem {
 public:
  CirclePackingProblem(const HalfedgeMesh& mesh, const EdgeData<double>& phi, Background background);
  EdgeData<double> lengths(const Eigen::VectorXd& u) const override;
  std::array<double, 2> length_derivatives(const Eigen::VectorXd& u, const EdgeData<double>& l, Index e) const override;
  // Hyperbolic: u < 0. Triangles are always valid for Phi in [0, pi/2] (Thurston).
  bool valid(const Eigen::VectorXd& u) const override;
  const char* collapse_meaning() const override {
    return "no circle pattern with the fitted intersection angles has zero curvature (Thurston's condition fails)";
  }

 private:
  EdgeData<double> phi_;
};

// The fitted radii as a start for the flow; in the hyperbolic case scaled so that the Euclidean
// area of the fitted metric equals `target_area` (a start of the right size).
Eigen::VectorXd circle_packing_initial_u(const HalfedgeMesh& mesh, const CirclePacking& packing, Background background,
                                         double target_area);

}  // namespace erlangen
