#include "erlangen/flow/quad_flat_metric.hpp"

#include "erlangen/flow/vertex_scaling.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

namespace {

// sqrt((a + b + c)(-a + b + c)(a - b + c)(a + b - c)) = 4 area, in Kahan's order (accurate for
// needles too).
Quad four_areas(Quad a, Quad b, Quad c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const Quad p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? p * quad_inverse_sqrt(p) : Quad(0);
}

// e^x for |x| < 1e-4 by Taylor to x^6 (remainder below 1e-32), else long double's exp, whose
// 1e-19 is only reached by corrections no polish of a converged metric makes.
Quad quad_exp(Quad x) {
  if (x > Quad(1e-4) || x < Quad(-1e-4)) return std::exp(static_cast<long double>(x));
  static const Quad inverse[7] = {1, 1, Quad(1) / 2, Quad(1) / 3, Quad(1) / 4, Quad(1) / 5, Quad(1) / 6};
  Quad sum = 1;
  for (int k = 6; k >= 1; --k) sum = 1 + x * inverse[k] * sum;  // Horner: 1 + x (1 + x/2 (1 + x/3 (...)))
  return sum;
}

double max_free(const VertexData<double>& k, const std::vector<char>& fixed) {
  double worst = 0;
  for (Index v = 0; v < k.size(); ++v)
    if (!fixed[v]) worst = std::max(worst, std::abs(k[v]));
  return worst;
}

}  // namespace

VertexData<double> quad_curvature(const HalfedgeMesh& mesh, const EdgeData<Quad>& length) {
  // The corner at tail(h) of face f, opposite next(h), as the complex number
  // (b^2 + c^2 - a^2) + i 4 area = 2 b c e^{i angle}: its positive scale does not change the
  // argument of the product, so no division is needed per corner.
  FaceData<Quad> four_area(mesh);
  EdgeData<Quad> square(mesh);
#pragma omp parallel for schedule(static)
  for (Index e = 0; e < mesh.edge_count(); ++e) square[e] = length[e] * length[e];
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h = mesh.face_halfedge(f);
    four_area[f] = four_areas(length[HalfedgeMesh::edge(h)], length[HalfedgeMesh::edge(mesh.next(h))],
                              length[HalfedgeMesh::edge(mesh.prev(h))]);
  }
  VertexData<double> k(mesh);
#pragma omp parallel for schedule(dynamic, 4096)
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    Quad re = 1, im = 0;
    const Index first = mesh.vertex_halfedge(v);
    Index h = first;
    do {
      if (!mesh.is_boundary_halfedge(h)) {
        const Quad a2 = square[HalfedgeMesh::edge(mesh.next(h))], b2 = square[HalfedgeMesh::edge(h)],
                   c2 = square[HalfedgeMesh::edge(mesh.prev(h))];
        const Quad x = b2 + c2 - a2, y = four_area[mesh.face(h)];
        const Quad r = re * x - im * y;
        im = re * y + im * x;
        re = r;
      }
      h = mesh.next_outgoing(h);
    } while (h != first);
    // The product is |.| exp(i (2 pi - K)) inside, |.| exp(i (pi - K)) = -|.| exp(-i K) on the
    // boundary; scaled to order 1 in quad before rounding (|.| can leave double's range).
    const Quad sign = mesh.is_boundary_vertex(v) ? -1 : 1;
    const Quad size = std::max(re > 0 ? re : -re, im > 0 ? im : -im);
    k[v] = size > 0 ? -std::atan2(double(sign * im / size), double(sign * re / size)) : 0.0;
  }
  return k;
}

QuadFlatMetric polish_flat_metric_in_quad(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                          const std::vector<Index>& fixed_vertices,
                                          const QuadFlatMetricOptions& options) {
  QuadFlatMetric result;
  result.length = EdgeData<Quad>(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) result.length[e] = lengths[e];
  std::vector<char> fixed(mesh.vertex_count(), 0);
  for (Index v : fixed_vertices) fixed[v] = 1;
  VertexData<double> k = quad_curvature(mesh, result.length);
  result.initial_max_curvature = result.max_curvature = max_free(k, fixed);
  if (result.max_curvature <= options.tolerance || options.max_steps <= 0) return result;

  // The Hessian dK/du over the free vertices at the given metric (u = 0), factorized once.
  std::vector<Index> free_index(mesh.vertex_count(), kInvalidIndex);
  Index free_count = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (!fixed[v]) free_index[v] = free_count++;
  if (free_count == 0) return result;
  const VertexScalingProblem problem(mesh, lengths, Background::Euclidean);
  std::vector<Eigen::Triplet<double>> lower;
  lower.reserve(6 * std::size_t(mesh.face_count()));
  problem.for_each_face_block(Eigen::VectorXd::Zero(mesh.vertex_count()),
                              [&](Index, const std::array<Index, 3>& v, const double(&b)[3][3]) {
                                for (int r = 0; r < 3; ++r)
                                  for (int c = 0; c < 3; ++c) {
                                    const Index i = free_index[v[r]], j = free_index[v[c]];
                                    if (i != kInvalidIndex && j != kInvalidIndex && i >= j)
                                      lower.emplace_back(i, j, b[r][c]);
                                  }
                              });
  Eigen::SparseMatrix<double> H(free_count, free_count);
  H.setFromTriplets(lower.begin(), lower.end());
  // AMD: one factorization (sparse_cholesky.hpp). Not positive definite would mean a degenerate
  // metric; the residual is then reported unpolished (steps = 0).
  SparseCholesky cholesky(FillOrdering::Amd);
  cholesky.analyze(H);
  if (!cholesky.factorize(H)) return result;

  std::vector<Quad> w(mesh.vertex_count(), Quad(0));
  for (int step = 0; step < options.max_steps && result.max_curvature > options.tolerance; ++step) {
    Eigen::VectorXd rhs(free_count);
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      if (!fixed[v]) rhs[free_index[v]] = -k[v];
    const Eigen::VectorXd delta = cholesky.solve(rhs);
    std::vector<Quad> candidate = w;
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      if (!fixed[v]) candidate[v] += delta[free_index[v]];
    EdgeData<Quad> length(mesh);
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      length[e] = Quad(lengths[e]) * quad_exp((candidate[mesh.tail(h)] + candidate[mesh.head(h)]) / 2);
    }
    const VertexData<double> k_candidate = quad_curvature(mesh, length);
    const double error = max_free(k_candidate, fixed);
    if (!(error < result.max_curvature)) break;  // kept only when it lowers the residual
    w = std::move(candidate);
    result.length = std::move(length);
    k = k_candidate;
    result.max_curvature = error;
    ++result.steps;
  }
  for (const Quad& x : w) result.max_correction = std::max(result.max_correction, std::abs(double(x)));
  return result;
}

}  // namespace erlangen
