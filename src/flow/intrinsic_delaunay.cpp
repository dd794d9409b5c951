#include "erlangen/flow/intrinsic_delaunay.hpp"

#include "erlangen/core/parallel.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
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
std::array<double, 2> criterion_terms(const HalfedgeMesh& mesh, const EdgeData<double>& lambda,
                                      const Eigen::VectorXd& u, Index e) {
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

double geodesic_flipped_log_length(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, Index e) {
  // Quadrilateral a -> d -> b -> c: the corners at a of (a, b, c) and (b, a, d) add up to the angle
  // between a -> c and a -> d. Lengths relative to l_ab keep the law of cosines free of overflow.
  const Index h = 2 * e, t = 2 * e + 1;
  auto rel = [&](Index g) { return std::exp(0.5 * (lambda[HalfedgeMesh::edge(g)] - lambda[e])); };
  const double bc = rel(mesh.next(h)), ca = rel(mesh.prev(h)), ad = rel(mesh.next(t)), db = rel(mesh.prev(t));
  const double angle = corner_angle_from_lengths(bc, 1, ca) + corner_angle_from_lengths(db, 1, ad);
  const double cd2 = ca * ca + ad * ad - 2 * ca * ad * std::cos(angle);
  return lambda[e] + std::log(cd2);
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
                            std::vector<EdgeFlip>* log, FlipLength length) {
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
    // Geodesic diagonals are lengths of the metric at u = 0 (the only place they are asked for).
    const double flipped = length == FlipLength::Ptolemy ? ptolemy_flipped_log_length(mesh, lambda, e)
                                                         : geodesic_flipped_log_length(mesh, lambda, e);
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

DelaunayClass delaunay_class_log_lengths(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, double tolerance) {
  DelaunayClass result{lambda, 0, true};
  for (Index f = 0; f < mesh.face_count() && result.valid; ++f) {
    const Index h0 = mesh.face_halfedge(f);
    auto l = [&](Index g) { return std::exp(0.5 * lambda[HalfedgeMesh::edge(g)]); };
    result.valid = satisfies_triangle_inequality(l(h0), l(mesh.next(h0)), l(mesh.prev(h0)));
  }
  if (!result.valid) return result;
  HalfedgeMesh t = mesh;
  std::vector<EdgeFlip> flips;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mesh.vertex_count());
  make_delaunay(t, result.log_lengths, zero, tolerance, &flips, FlipLength::GeodesicDiagonal);
  result.geodesic_flips = Index(flips.size());
  // Back from D to T: flipping edge k again in the k-th triangulation restores the (k-1)-th's
  // diagonal (the quadrilateral's sides are the same), now with its length in D's class.
  for (auto it = flips.rbegin(); it != flips.rend(); ++it) {
    const double back = ptolemy_flipped_log_length(t, result.log_lengths, it->edge);
    if (!t.flip_edge(it->edge, /*allow_self_folded=*/true))
      throw std::logic_error("delaunay_class_log_lengths: a Delaunay flip cannot be undone");
    result.log_lengths[it->edge] = back;
  }
  return result;
}

EdgeData<double> delaunay_class_lengths(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  EdgeData<double> lambda(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) lambda[e] = 2 * std::log(lengths[e]);
  EdgeData<double> result = delaunay_class_log_lengths(mesh, lambda).log_lengths;
  for (Index e = 0; e < mesh.edge_count(); ++e) result[e] = std::exp(0.5 * result[e]);
  return result;
}

}  // namespace erlangen
