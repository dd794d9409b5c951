// Discrete conformal equivalence by vertex scaling (Luo 2004; Springborn, Schröder and Pinkall
// 2008 for Euclidean metrics; Bobenko, Pinkall and Springborn 2015 for hyperbolic ones): in
// logarithmic lengths lambda = 2 ln l (Euclidean) or lambda = 2 ln sinh(l/2) (hyperbolic), a
// conformal change is lambda~_ij = lambda_ij + u_i + u_j. Unlike the circle-packing scheme it
// needs no fit: the input metric itself is the starting point, so the result is exactly
// discretely conformal to the input.
//
// This is the fixed-triangulation version: without intrinsic Delaunay flips a triangle can
// degenerate on the way, which the flow reports (line search failure) instead of passing on a bad
// metric; the flips of Gillespie, Springborn and Crane 2021 are the next step.
#pragma once

#include "erlangen/flow/conformal_problem.hpp"

namespace erlangen {

class VertexScalingProblem : public ConformalMetricProblem {
 public:
  // `lengths` are the background's own lengths at u = 0.
  VertexScalingProblem(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, Background background);

  EdgeData<double> lengths(const Eigen::VectorXd& u) const override;
  std::array<double, 2> length_derivatives(const Eigen::VectorXd& u, const EdgeData<double>& l, Index e) const override;
  bool valid(const Eigen::VectorXd& u) const override;

 private:
  EdgeData<double> lambda_;  // logarithmic lengths at u = 0
};

// Hyperbolic lengths in the discrete conformal class of Euclidean lengths (equal logarithmic
// lengths, lambda = 2 ln(s l) = 2 ln sinh(l_h / 2)) after scaling by s so that the Euclidean
// area becomes `target_area`: a start of the right size for the hyperbolic flow.
EdgeData<double> hyperbolic_lengths_in_conformal_class(const HalfedgeMesh& mesh, const EdgeData<double>& euclidean,
                                                       double target_area);

}  // namespace erlangen
