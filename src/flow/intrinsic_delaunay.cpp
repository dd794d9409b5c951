#include "erlangen/flow/intrinsic_delaunay.hpp"

#include "erlangen/core/parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace erlangen {

namespace {

// lambda~ of the edge of halfedge h at u.
double scaled_log_length(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u, Index h) {
  return lambda[HalfedgeMesh::edge(h)] + u[mesh.tail(h)] + u[mesh.head(h)];
}

// (x^2 + y^2 - 1) / (x y) for the ratios x, y of a triangle's other two sides to the shared one.
double corner_term(double x, double y) { return x / y + y / x - 1 / (x * y); }

// The two corner terms of edge e's criterion; each is 2 cos of the opposite angle for a valid
// Euclidean (chord) triangle. Ratios e^{(lambda_x - lambda_e)/2} keep it free of overflow.
std::array<double, 2> criterion_terms(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u,
                                      Index e) {
  const Index h = 2 * e, t = 2 * e + 1;
  const double le = scaled_log_length(mesh, lambda, u, h);
  auto ratio = [&](Index g) { return std::exp(0.5 * (scaled_log_length(mesh, lambda, u, g) - le)); };
  return {corner_term(ratio(mesh.next(h)), ratio(mesh.prev(h))), corner_term(ratio(mesh.next(t)), ratio(mesh.prev(t)))};
}

bool flippable(const HalfedgeMesh& mesh, Index e) {
  const Index h = 2 * e, t = 2 * e + 1;
  return !mesh.is_boundary_halfedge(h) && !mesh.is_boundary_halfedge(t) && mesh.face(h) != mesh.face(t);
}

bool violates(const std::array<double, 2>& terms, double tolerance) {
  return terms[0] + terms[1] < -tolerance * (std::abs(terms[0]) + std::abs(terms[1]));
}

// The corner term opposite every halfedge in its face (0 on boundary halfedges), the same as
// criterion_terms' but from the face's three lengths relative to its longest: three exponentials
// a face instead of four an edge, for the scan of every edge at a new u (the flow's most frequent
// call). Overflow cannot occur (the ratios are <= 1); an underflowed ratio gives a non-finite
// term, which the caller replaces by criterion_terms'.
std::vector<double> corner_terms(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u) {
  std::vector<double> terms(2 * std::size_t(mesh.edge_count()), 0.0);
#pragma omp parallel for schedule(static) if (mesh.face_count() >= kMinParallelItems)
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h[3] = {h0, mesh.next(h0), mesh.prev(h0)};
    double half_log[3], l[3];
    for (int i = 0; i < 3; ++i) half_log[i] = 0.5 * scaled_log_length(mesh, lambda, u, h[i]);
    const double top = std::max({half_log[0], half_log[1], half_log[2]});
    for (int i = 0; i < 3; ++i) l[i] = std::exp(half_log[i] - top);
    for (int i = 0; i < 3; ++i) {
      const double a = l[(i + 1) % 3], b = l[(i + 2) % 3];  // the other two sides (next, prev)
      terms[std::size_t(h[i])] = (a * a + b * b - l[i] * l[i]) / (a * b);
    }
  }
  return terms;
}

}  // namespace

double ptolemy_flipped_log_length(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, Index e) {
  // Quadrilateral a -> d -> b -> c of flip_edge: l_cd = (l_bc l_ad + l_ca l_db) / l_ab, as a
  // log-sum-exp so that lengths spanning many orders of magnitude stay exact.
  const Index h = 2 * e, t = 2 * e + 1;
  auto lam = [&](Index g) { return lambda[HalfedgeMesh::edge(g)]; };
  const double x = 0.5 * (lam(mesh.next(h)) + lam(mesh.next(t))), y = 0.5 * (lam(mesh.prev(h)) + lam(mesh.prev(t)));
  const double top = std::max(x, y);
  return 2 * (top + std::log(std::exp(x - top) + std::exp(y - top))) - lambda[e];
}

double delaunay_criterion(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u, Index e) {
  const auto terms = criterion_terms(mesh, lambda, u, e);
  return terms[0] + terms[1];
}

bool is_delaunay(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u, double tolerance) {
  for (Index e = 0; e < mesh.edge_count(); ++e)
    if (flippable(mesh, e) && violates(criterion_terms(mesh, lambda, u, e), tolerance)) return false;
  return true;
}

DelaunayFlips make_delaunay(HalfedgeMesh& mesh, EdgeData<double>& lambda, const Eigen::VectorXd& u, double tolerance,
                            std::vector<EdgeFlip>* log) {
  DelaunayFlips result;
  std::vector<Index> queue;
  std::vector<char> queued(mesh.edge_count(), 0);
  const std::vector<double> corner = corner_terms(mesh, lambda, u);
  for (Index e = mesh.edge_count() - 1; e >= 0; --e) {
    if (!flippable(mesh, e)) continue;
    std::array<double, 2> terms = {corner[std::size_t(2 * e)], corner[std::size_t(2 * e + 1)]};
    if (!std::isfinite(terms[0]) || !std::isfinite(terms[1])) terms = criterion_terms(mesh, lambda, u, e);
    if (violates(terms, tolerance)) queue.push_back(e), queued[e] = 1;
  }
  // Penner's theorem bounds the flips; the budget only guards against a bug turning into a hang.
  const Index budget = 100 * mesh.edge_count() + 1000;
  while (!queue.empty()) {
    const Index e = queue.back();
    queue.pop_back();
    queued[e] = 0;
    if (!flippable(mesh, e) || !violates(criterion_terms(mesh, lambda, u, e), tolerance)) continue;
    if (result.flips >= budget) {
      result.complete = false;
      break;
    }
    const double flipped = ptolemy_flipped_log_length(mesh, lambda, e);
    const EdgeFlip flip{e, mesh.next(2 * e), mesh.prev(2 * e)};
    if (!mesh.flip_edge(e, /*allow_self_folded=*/true)) {
      ++result.unflippable;
      continue;
    }
    lambda[e] = flipped;
    ++result.flips;
    if (log) log->push_back(flip);
    // The quadrilateral's sides are the ones whose criterion changed.
    const Index h = 2 * e, t = 2 * e + 1;
    for (Index g : {mesh.next(h), mesh.prev(h), mesh.next(t), mesh.prev(t)}) {
      const Index side = HalfedgeMesh::edge(g);
      if (!queued[side]) queue.push_back(side), queued[side] = 1;
    }
  }
  return result;
}

}  // namespace erlangen
