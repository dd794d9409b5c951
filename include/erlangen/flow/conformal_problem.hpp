// A family of metrics on a fixed triangulation parameterized by one variable u_i per vertex, in
// which the curvature K(u) is the gradient of a convex energy: the common ground of the
// circle-packing scheme (circle_packing.hpp) and of vertex scaling (vertex_scaling.hpp). A scheme
// supplies the edge lengths l(u) and their derivatives; the angles, the curvature and the
// Hessian follow here by the chain rule through the per-face angle derivatives
//   d theta_i / d l_i = F(l_i) / (F(l_j) F(l_k) sin theta_i),
//   d theta_i / d l_j = -d theta_i / d l_i * cos theta_k,
// with F = id (Euclidean) or sinh (hyperbolic), side i opposite vertex i.
#pragma once

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <functional>

namespace erlangen {

class ConformalMetricProblem {
 public:
  ConformalMetricProblem(const HalfedgeMesh& mesh, Background background) : mesh_(&mesh), background_(background) {}
  virtual ~ConformalMetricProblem() = default;

  const HalfedgeMesh& mesh() const { return *mesh_; }
  Background background() const { return background_; }

  // Lengths of every edge at u.
  virtual EdgeData<double> lengths(const Eigen::VectorXd& u) const = 0;
  // d l_e / d u at the tail and at the head of halfedge 2e, given l = lengths(u).
  virtual std::array<double, 2> length_derivatives(const Eigen::VectorXd& u, const EdgeData<double>& l,
                                                   Index e) const = 0;
  // u lies in the scheme's domain and every triangle is valid.
  virtual bool valid(const Eigen::VectorXd& u) const;
  // Schemes whose triangulation follows u (vertex scaling with intrinsic Delaunay flips) change
  // it here to the Delaunay triangulation of the metric at u; the solver calls this before every
  // evaluation at a new u. Returns whether the connectivity changed (the Hessian's pattern may).
  virtual bool adapt_triangulation(const Eigen::VectorXd&) { return false; }
  // Edge flips made by adapt_triangulation so far.
  virtual Index flip_count() const { return 0; }
  // Whether every u is valid and the energy is C^1 and convex on all of R^n (vertex scaling with
  // Delaunay flips): the solver's steps then need no cap, and its line search can bound the
  // energy by the monotone slope instead of trusting a quadrature (ricci_flow.cpp).
  virtual bool convex_everywhere() const { return false; }
  // Without guaranteed existence: what it means that a scale factor collapses during the flow
  // (the condition under which this family has no solution), for the flow's no_solution reason.
  virtual const char* collapse_meaning() const { return "no metric of this family has zero curvature here"; }
  // Whether a global shift of u leaves the curvature unchanged (Euclidean schemes): the solver
  // then pins one vertex.
  bool scale_invariant() const { return background_ == Background::Euclidean; }

  // K_i = 2 pi - angle sum (interior), pi - angle sum (boundary).
  Eigen::VectorXd curvature(const Eigen::VectorXd& u) const;
  double total_area(const Eigen::VectorXd& u) const;
  // dK_i / du_j, full symmetric.
  Eigen::SparseMatrix<double> hessian(const Eigen::VectorXd& u) const;

  // Per face f with vertices v (face order), the symmetric 3x3 block dK_v / du_v.
  using FaceBlockVisitor = std::function<void(Index f, const std::array<Index, 3>& v, const double (&block)[3][3])>;
  void for_each_face_block(const Eigen::VectorXd& u, const FaceBlockVisitor& visit) const;

 protected:
  bool triangles_valid(const EdgeData<double>& l) const;

 private:
  const HalfedgeMesh* mesh_;
  Background background_;
};

}  // namespace erlangen
