// Discrete conformal equivalence by vertex scaling (Luo 2004; Springborn, Schröder and Pinkall
// 2008 for Euclidean metrics; Bobenko, Pinkall and Springborn 2015 for hyperbolic ones): in
// logarithmic lengths lambda = 2 ln l (Euclidean) or lambda = 2 ln sinh(l/2) (hyperbolic), a
// conformal change is lambda~_ij = lambda_ij + u_i + u_j. Unlike the circle-packing scheme it
// needs no fit: the input metric itself is the starting point, so the result is exactly
// discretely conformal to the input.
//
// On a fixed triangulation a triangle can degenerate on the way, which the flow reports (line
// search failure) instead of passing on a bad metric. With intrinsic Delaunay flips
// (intrinsic_delaunay.hpp; Gillespie, Springborn and Crane 2021, Springborn 2020 for hyperbolic
// metrics) the state is a triangulation T with lambda at u = 0 on T's edges; at every evaluated u,
// T is flipped to the Delaunay triangulation of the metric at u, lambda updated by Ptolemy. The
// curvature is then continuous (at a flip the quadrilateral is cyclic and both diagonals give the
// same triangles' angle sums), the energy C^1 and convex everywhere, and every Delaunay
// triangulation satisfies the triangle inequalities: a zero-curvature metric always exists.
#pragma once

#include "erlangen/flow/conformal_problem.hpp"
#include "erlangen/flow/intrinsic_delaunay.hpp"

namespace erlangen {

class VertexScalingProblem : public ConformalMetricProblem {
 public:
  // `lengths` are the background's own lengths at u = 0 on `mesh`, which is copied: with
  // `delaunay_flips` the problem's own triangulation (mesh()) changes with u, and the flow runs in
  // the class of the surface's intrinsic Delaunay triangulation (delaunay_class_log_lengths; its
  // Penner coordinates replace lambda on the input's non-Delaunay edges).
  VertexScalingProblem(const HalfedgeMesh& mesh, const EdgeData<double>& lengths, Background background,
                       bool delaunay_flips = false);
  VertexScalingProblem(const VertexScalingProblem&) = delete;  // the base points at triangulation_
  VertexScalingProblem& operator=(const VertexScalingProblem&) = delete;

  EdgeData<double> lengths(const Eigen::VectorXd& u) const override;
  std::array<double, 2> length_derivatives(const Eigen::VectorXd& u, const EdgeData<double>& l, Index e) const override;
  bool valid(const Eigen::VectorXd& u) const override;
  bool adapt_triangulation(const Eigen::VectorXd& u) override;
  Index flip_count() const override { return flips_; }
  bool convex_everywhere() const override { return delaunay_flips_; }
  const char* collapse_meaning() const override {
    return "the fixed triangulation has no metric of zero curvature in this conformal class (a triangle degenerates; "
           "intrinsic Delaunay flips remove the limit)";
  }

  bool delaunay_flips() const { return delaunay_flips_; }
  // Geodesic flips from the input to its intrinsic Delaunay triangulation at u = 0, which fixed
  // the class (0 without flips or for a Delaunay input).
  Index input_delaunay_flips() const { return input_delaunay_flips_; }
  // Logarithmic lengths at u = 0 on the current triangulation mesh().
  const EdgeData<double>& log_lengths() const { return lambda_; }
  // Every flip made so far, in order (line-search trials included: their flips are kept), from
  // the triangulation given to the constructor to mesh().
  const std::vector<EdgeFlip>& flip_log() const { return flip_log_; }

 private:
  HalfedgeMesh triangulation_;
  EdgeData<double> lambda_;  // logarithmic lengths at u = 0
  bool delaunay_flips_ = false;
  Index flips_ = 0;
  Index input_delaunay_flips_ = 0;
  std::vector<EdgeFlip> flip_log_;
  bool flips_complete_ = true;  // the last adapt_triangulation reached a Delaunay triangulation
};

// Hyperbolic lengths in the discrete conformal class of Euclidean lengths (equal logarithmic
// lengths, lambda = 2 ln(s l) = 2 ln sinh(l_h / 2)), scaled by s so that their hyperbolic area is
// `target_area` (to O(face area), vertex_scaling.cpp): the flow's start, at the size Gauss-Bonnet
// asks for.
EdgeData<double> hyperbolic_lengths_in_conformal_class(const HalfedgeMesh& mesh, const EdgeData<double>& euclidean,
                                                       double target_area);

}  // namespace erlangen
