#include "erlangen/flow/quad_polish.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/flow/vertex_scaling.hpp"
#include "erlangen/geometry/quad_triangle_geometry.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"

#include <quadmath.h>

#include <algorithm>

namespace erlangen {

namespace {

const Quad kPi = 4 * atanq(Quad(1));

double max_abs(const VertexData<Quad>& k) {
  Quad m = 0;
  for (Index v = 0; v < k.size(); ++v) m = std::max(m, fabsq(k[v]));
  return double(m);
}

// The vertex scaling lambda~_ij = lambda_ij + w_i + w_j of `base`: sinh(l~/2) = e^((w_i+w_j)/2) sinh(l/2).
EdgeData<Quad> scaled(const HalfedgeMesh& mesh, const EdgeData<Quad>& base, const std::vector<Quad>& w) {
  EdgeData<Quad> l(mesh, Quad(0));
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const Quad half = (w[std::size_t(mesh.tail(h))] + w[std::size_t(mesh.head(h))]) / 2;
    l[e] = 2 * asinhq(expq(half) * sinhq(base[e] / 2));
  }
  return l;
}

}  // namespace

VertexData<Quad> hyperbolic_curvature(const HalfedgeMesh& mesh, const EdgeData<Quad>& lengths) {
  VertexData<Quad> k(mesh, Quad(0));
  for (Index v = 0; v < mesh.vertex_count(); ++v) k[v] = mesh.is_boundary_vertex(v) ? kPi : 2 * kPi;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    // Corner k is opposite side k: side h0 is opposite tail(h2), h1 opposite tail(h0), h2 opposite tail(h1).
    const std::array<QuadCorner, 3> corner = hyperbolic_corners(
        lengths[HalfedgeMesh::edge(h0)], lengths[HalfedgeMesh::edge(h1)], lengths[HalfedgeMesh::edge(h2)]);
    k[mesh.tail(h2)] -= corner[0].angle;
    k[mesh.tail(h0)] -= corner[1].angle;
    k[mesh.tail(h1)] -= corner[2].angle;
  }
  return k;
}

QuadPolishedMetric polish_hyperbolic_metric(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                            const QuadPolishOptions& options) {
  const Stopwatch clock;
  QuadPolishedMetric result;
  const Index V = mesh.vertex_count();
  EdgeData<Quad> base(mesh, Quad(0));
  for (Index e = 0; e < mesh.edge_count(); ++e) base[e] = lengths[e];
  result.lengths = base;
  VertexData<Quad> k = hyperbolic_curvature(mesh, base);
  result.max_curvature_before = result.max_curvature_after = max_abs(k);
  auto finish = [&]() -> QuadPolishedMetric {
    result.converged = result.max_curvature_after <= options.tolerance;
    if (!result.converged && result.reason.empty())
      result.reason = "max |K| " + std::to_string(result.max_curvature_after) + " after " +
                      std::to_string(result.steps) + " quadruple-precision Newton steps";
    for (Index e = 0; e < mesh.edge_count(); ++e)
      result.max_relative_change =
          std::max(result.max_relative_change, double(fabsq(result.lengths[e] - base[e]) / base[e]));
    result.seconds = clock.seconds();
    return result;
  };
  if (result.max_curvature_before <= options.tolerance) return finish();
  // dK/dw at w = 0 in double: the Hessian of the (strictly convex) hyperbolic vertex-scaling energy.
  const VertexScalingProblem problem(mesh, lengths, Background::Hyperbolic);
  const Eigen::SparseMatrix<double> hessian = problem.hessian(Eigen::VectorXd::Zero(V));
  SparseCholesky cholesky(FillOrdering::Amd);
  cholesky.analyze(hessian);
  if (!cholesky.factorize(hessian)) {
    result.reason = "the vertex-scaling Hessian is not positive definite: " + cholesky.failure();
    return finish();
  }
  std::vector<Quad> w(std::size_t(V), Quad(0));
  for (int step = 0; step < options.max_steps && result.max_curvature_after > options.tolerance; ++step) {
    Eigen::VectorXd rhs(V);
    for (Index v = 0; v < V; ++v) rhs[v] = double(k[v]);
    const Eigen::VectorXd dw = cholesky.solve(rhs);
    std::vector<Quad> next = w;
    for (Index v = 0; v < V; ++v) next[std::size_t(v)] -= dw[v];
    const EdgeData<Quad> l = scaled(mesh, base, next);
    const VertexData<Quad> kn = hyperbolic_curvature(mesh, l);
    const double m = max_abs(kn);
    if (!(m < result.max_curvature_after)) break;  // rounding level of the quadruple evaluation
    w = std::move(next), k = kn, result.lengths = l, result.max_curvature_after = m, ++result.steps;
  }
  return finish();
}

Outcome QuadPolishedMetric::outcome() const {
  return converged ? Outcome::success()
                   : Outcome::failure(Status::NotConverged, "quadruple-precision polish: " + reason);
}

}  // namespace erlangen
