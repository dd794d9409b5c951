#include "erlangen/flow/vertex_scaling.hpp"

#include "erlangen/core/parallel.hpp"

#include <cmath>

namespace erlangen {

namespace {

// lambda = 2 ln l (Euclidean), 2 ln sinh(l/2) (hyperbolic), 2 ln sin(l/2) (spherical).
double log_length(double l, Background bg) {
  switch (bg) {
    case Background::Euclidean: return 2 * std::log(l);
    case Background::Hyperbolic: return 2 * std::log(std::sinh(0.5 * l));
    case Background::Spherical: return 2 * std::log(std::sin(0.5 * l));
  }
  return 0;
}

double length_from_log(double lambda, Background bg) {
  switch (bg) {
    case Background::Euclidean: return std::exp(0.5 * lambda);
    case Background::Hyperbolic: return 2 * std::asinh(std::exp(0.5 * lambda));
    case Background::Spherical: return 2 * std::asin(std::min(1.0, std::exp(0.5 * lambda)));
  }
  return 0;
}

}  // namespace

VertexScalingProblem::VertexScalingProblem(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                           Background background, bool delaunay_flips)
    : ConformalMetricProblem(triangulation_, background),
      triangulation_(mesh),
      lambda_(mesh),
      delaunay_flips_(delaunay_flips) {
  for (Index e = 0; e < mesh.edge_count(); ++e) lambda_[e] = log_length(lengths[e], background);
  if (!delaunay_flips) return;
  // The class of the piecewise flat surface, not of its triangulation (intrinsic_delaunay.hpp).
  // Hyperbolic starts share the Euclidean input's lambda up to a constant (a uniform scaling,
  // under which the Delaunay triangulation and the geodesic diagonals' lambda keep their form).
  DelaunayClass surface_class = delaunay_class_log_lengths(triangulation_, lambda_);
  if (!surface_class.valid) return;
  lambda_ = std::move(surface_class.log_lengths);
  input_delaunay_flips_ = surface_class.geodesic_flips;
}

EdgeData<double> VertexScalingProblem::lengths(const Eigen::VectorXd& u) const {
  const HalfedgeMesh& m = mesh();
  EdgeData<double> l(m);
#pragma omp parallel for schedule(static) if (m.edge_count() >= kMinParallelItems)
  for (Index e = 0; e < m.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    l[e] = length_from_log(lambda_[e] + u[m.tail(h)] + u[m.head(h)], background());
  }
  return l;
}

std::array<double, 2> VertexScalingProblem::length_derivatives(const Eigen::VectorXd&, const EdgeData<double>& l,
                                                               Index e) const {
  // lambda~ = lambda + u_i + u_j: Euclidean l = e^{lambda/2} gives dl/du_i = l/2; hyperbolic
  // sinh(l/2) = e^{lambda/2} gives dl/du_i = tanh(l/2); spherical sin(l/2) gives tan(l/2).
  double d = 0;
  switch (background()) {
    case Background::Euclidean: d = 0.5 * l[e]; break;
    case Background::Hyperbolic: d = std::tanh(0.5 * l[e]); break;
    case Background::Spherical: d = std::tan(0.5 * l[e]); break;
  }
  return {d, d};
}

bool VertexScalingProblem::valid(const Eigen::VectorXd& u) const {
  return u.allFinite() && flips_complete_ && triangles_valid(lengths(u));
}

bool VertexScalingProblem::adapt_triangulation(const Eigen::VectorXd& u) {
  if (!delaunay_flips_ || !u.allFinite()) return false;
  const DelaunayFlips done = make_delaunay(triangulation_, lambda_, u, 1e-12, &flip_log_);
  flips_ += done.flips;
  flips_complete_ = done.complete;
  return done.flips > 0;
}

EdgeData<double> hyperbolic_lengths_in_conformal_class(const HalfedgeMesh& mesh, const EdgeData<double>& euclidean,
                                                       double target_area) {
  double area = 0;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    area += triangle_area_from_lengths(euclidean[HalfedgeMesh::edge(h0)], euclidean[HalfedgeMesh::edge(h1)],
                                       euclidean[HalfedgeMesh::edge(h2)]);
  }
  // Equal lambda means sinh(l_h / 2) = s l: small triangles get l_h ~ 2 s l, hence ~4 s^2 times
  // their Euclidean area, so s = sqrt(target / 4 A) gives hyperbolic area target_area up to the
  // relative O(face area) of hyperbolic trigonometry. (Scaling to Euclidean area target_area
  // would start at 4x the area: the flow's u then has to fall by ln 2 everywhere, and since the
  // area goes as e^{2u}, Newton's steps approach a lower u only part way each.)
  const double s = 0.5 * std::sqrt(target_area / area);
  EdgeData<double> hyperbolic(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) hyperbolic[e] = 2 * std::asinh(s * euclidean[e]);
  return hyperbolic;
}

}  // namespace erlangen
