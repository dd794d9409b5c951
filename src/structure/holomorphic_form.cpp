#include "erlangen/structure/holomorphic_form.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {

namespace {

// Half the sum of the cotangents of the two angles opposite each edge: the weights of the
// piecewise-linear Dirichlet energy, which is positive semidefinite whatever their signs. Each
// face writes its own halfedges' cotangents, each edge adds its two: no races.
EdgeData<double> cotangent_weights(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  std::vector<double> half(mesh.halfedge_count(), 0.0);  // 0 on boundary halfedges
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const Index hs[3] = {h0, h1, h2};
    const double l[3] = {lengths[HalfedgeMesh::edge(h0)], lengths[HalfedgeMesh::edge(h1)],
                         lengths[HalfedgeMesh::edge(h2)]};
    const double area = triangle_area_from_lengths(l[0], l[1], l[2]);
    for (int k = 0; k < 3; ++k) {
      const double a = l[k], b = l[(k + 1) % 3], c = l[(k + 2) % 3];
      // cot of the angle opposite side a = (b^2 + c^2 - a^2) / (4 area)
      half[hs[k]] = 0.5 * (b * b + c * c - a * a) / (4 * area);
    }
  }
  EdgeData<double> w(mesh, 0.0);
#pragma omp parallel for schedule(static)
  for (Index e = 0; e < mesh.edge_count(); ++e) w[e] = half[2 * e] + half[2 * e + 1];
  return w;
}

// The value of an edge 1-form on halfedge h (stored for the edge's first halfedge).
double on_halfedge(const EdgeData<double>& form, Index h) {
  const double v = form[HalfedgeMesh::edge(h)];
  return h == HalfedgeMesh::edge_halfedge(HalfedgeMesh::edge(h)) ? v : -v;
}

// The lower triangle of the weighted graph Laplacian with vertex 0 removed (the Dirichlet energy
// is invariant under constants), in compressed columns: column v - 1 holds vertex v's diagonal
// and its neighbours w > v. Written straight into the arrays, a column per vertex in parallel,
// instead of sorting six triplets per edge. Parallel edges between two vertices add up; a loop
// edge (v, v) contributes nothing to the energy and is skipped.
Eigen::SparseMatrix<double> pinned_laplacian_lower(const HalfedgeMesh& mesh, const EdgeData<double>& weight) {
  const Index V = mesh.vertex_count(), n = V - 1;
  // Per vertex its distinct higher neighbours with their summed weights, sorted.
  auto higher_neighbours = [&](Index v, std::vector<std::pair<Index, double>>& out, double& diagonal) {
    out.clear();
    diagonal = 0;
    const Index first = mesh.vertex_halfedge(v);
    Index h = first;
    do {
      const Index w = mesh.head(h);
      if (w != v) {
        diagonal += weight[HalfedgeMesh::edge(h)];
        if (w > v) out.emplace_back(w, weight[HalfedgeMesh::edge(h)]);
      }
      h = mesh.next_outgoing(h);
    } while (h != first);
    std::sort(out.begin(), out.end());
    std::size_t m = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (m > 0 && out[m - 1].first == out[k].first) out[m - 1].second += out[k].second;
      else out[m++] = out[k];
    }
    out.resize(m);
  };
  std::vector<int> count(n + 1, 0);
#pragma omp parallel
  {
    std::vector<std::pair<Index, double>> neighbours;
    double diagonal;
#pragma omp for schedule(static)
    for (Index v = 1; v < V; ++v) {
      higher_neighbours(v, neighbours, diagonal);
      count[v] = 1 + int(neighbours.size());
    }
  }
  Eigen::SparseMatrix<double> lower(n, n);
  int* outer = lower.outerIndexPtr();
  outer[0] = 0;
  for (Index c = 0; c < n; ++c) outer[c + 1] = outer[c] + count[c + 1];
  lower.resizeNonZeros(outer[n]);
  int* inner = lower.innerIndexPtr();
  double* value = lower.valuePtr();
#pragma omp parallel
  {
    std::vector<std::pair<Index, double>> neighbours;
    double diagonal;
#pragma omp for schedule(static)
    for (Index v = 1; v < V; ++v) {
      higher_neighbours(v, neighbours, diagonal);
      int slot = outer[v - 1];
      inner[slot] = int(v - 1), value[slot] = diagonal;
      for (const auto& [w, x] : neighbours) ++slot, inner[slot] = int(w - 1), value[slot] = -x;
    }
  }
  return lower;
}

}  // namespace

HolomorphicFormModulus holomorphic_form_modulus(const CanonicalBasis& basis, const FundamentalDomain& domain) {
  if (basis.genus != 1 || domain.sides.size() != 4)
    throw std::invalid_argument("holomorphic_form_modulus: needs a genus-1 basis, got genus " +
                                std::to_string(basis.genus));
  const HalfedgeMesh& mesh = basis.refined.mesh;
  const HalfedgeMesh& disk = domain.disk;
  const Index V = mesh.vertex_count(), E = mesh.edge_count();

  // Boundary values of two functions on the domain, like the coordinates of the unit square
  // a1: (t, 0), b1: (1, t), a1^-1: (1 - t, 1), b1^-1: (0, 1 - t) with t = k / n along a side; the
  // glued copies of a side vertex then differ by exactly (0, 1) across a1 and (1, 0) across b1,
  // so their differentials are closed forms on the surface with periods (1, 0) and (0, 1). Interior
  // values do not matter (the harmonic correction absorbs them) and are set to 0.
  const char* expected[4] = {"a1", "b1", "a1^-1", "b1^-1"};
  for (int s = 0; s < 4; ++s)
    if (domain.sides[s].label != expected[s])
      throw std::invalid_argument("holomorphic_form_modulus: unexpected side order " + boundary_word(domain));
  std::vector<Eigen::Vector2d> psi(disk.vertex_count(), Eigen::Vector2d::Zero());
  for (int s = 0; s < 4; ++s) {
    const DomainSide& side = domain.sides[s];
    const double n = double(side.halfedges.size());
    for (std::size_t k = 0; k <= side.halfedges.size(); ++k) {
      const Index v = k < side.halfedges.size() ? disk.tail(side.halfedges[k]) : disk.head(side.halfedges.back());
      const double t = double(k) / n;
      psi[v] = s == 0   ? Eigen::Vector2d(t, 0)
               : s == 1 ? Eigen::Vector2d(1, t)
               : s == 2 ? Eigen::Vector2d(1 - t, 1)
                        : Eigen::Vector2d(0, 1 - t);
    }
  }
  std::array<EdgeData<double>, 2> form = {EdgeData<double>(mesh, 0.0), EdgeData<double>(mesh, 0.0)};
  for (Index h = 0; h < disk.halfedge_count(); ++h) {
    if (disk.is_boundary_halfedge(h)) continue;
    const Index sh = domain.surface_halfedge[h];
    if (sh != HalfedgeMesh::edge_halfedge(HalfedgeMesh::edge(sh))) continue;  // each edge once
    const Eigen::Vector2d d = psi[disk.head(h)] - psi[disk.tail(h)];
    for (int i = 0; i < 2; ++i) form[i][HalfedgeMesh::edge(sh)] = d[i];
  }

  // Harmonic representatives: minimize sum_e w_e (w0(e) + f(head) - f(tail))^2 with f(0) = 0,
  // both forms with one factorization and one two-column solve. The right-hand side lives on the
  // edges near the cut, where w0 is nonzero.
  const EdgeData<double> weight = cotangent_weights(mesh, basis.refined.lengths);
  const Eigen::SparseMatrix<double> laplacian = pinned_laplacian_lower(mesh, weight);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(V - 1, 2);
  for (Index e = 0; e < E; ++e) {
    if (form[0][e] == 0 && form[1][e] == 0) continue;
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const Index i = mesh.tail(h), j = mesh.head(h);
    for (int c = 0; c < 2; ++c) {
      if (j > 0) rhs(j - 1, c) -= weight[e] * form[c][e];
      if (i > 0) rhs(i - 1, c) += weight[e] * form[c][e];
    }
  }
  SparseCholesky cholesky(FillOrdering::Amd);  // factorized once
  cholesky.analyze(laplacian);
  if (!cholesky.factorize(laplacian))
    throw SolverError("holomorphic 1-form: the cotangent Laplacian: " + cholesky.failure());
  const Eigen::MatrixXd potential = cholesky.solve_columns(rhs);
  HolomorphicFormModulus result;
  for (int c = 0; c < 2; ++c) {
    auto value = [&](Index v) -> double { return v == 0 ? 0.0 : potential(v - 1, c); };
#pragma omp parallel for schedule(static)
    for (Index e = 0; e < E; ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      form[c][e] += value(mesh.head(h)) - value(mesh.tail(h));
    }
    // Harmonic: the weighted divergence vanishes at every vertex, gathered per vertex.
    double worst = 0, largest = 0;
#pragma omp parallel for schedule(static) reduction(max : worst, largest)
    for (Index v = 0; v < V; ++v) {
      double divergence = 0, scale = 0;
      const Index first = mesh.vertex_halfedge(v);
      Index h = first;
      do {
        const double flux = weight[HalfedgeMesh::edge(h)] * on_halfedge(form[c], h);
        divergence += flux, scale += std::abs(flux);
        h = mesh.next_outgoing(h);
      } while (h != first);
      worst = std::max(worst, std::abs(divergence));
      largest = std::max(largest, scale);
    }
    result.harmonic_residual = std::max(result.harmonic_residual, worst / largest);
  }

  for (int i = 0; i < 2; ++i)
    for (int l = 0; l < 2; ++l) {
      double p = 0;
      for (Index h : basis.loops[l].halfedges) p += on_halfedge(form[i], h);
      result.periods[i][l] = p;
    }
  double g00 = 0, g01 = 0, g11 = 0;
#pragma omp parallel for schedule(static) reduction(+ : g00, g01, g11)
  for (Index e = 0; e < E; ++e) {
    const double w = weight[e], x = form[0][e], y = form[1][e];
    g00 += w * x * x, g01 += w * x * y, g11 += w * y * y;
  }
  result.dirichlet = {{{g00, g01}, {g01, g11}}};
  // Whitney wedge on a face with closed forms: (w(h0) u(h1) - w(h1) u(h0)) / 2; antisymmetric,
  // so only the (0, 1) entry needs a sum.
  double wedge = 0;
#pragma omp parallel for schedule(static) reduction(+ : wedge)
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0);
    wedge += 0.5 * (on_halfedge(form[0], h0) * on_halfedge(form[1], h1) -
                    on_halfedge(form[0], h1) * on_halfedge(form[1], h0));
  }
  result.wedge = {{{0.0, wedge}, {-wedge, 0.0}}};
  // integral(w_j ^ *w1) = <w_j, w1> = alpha W_j1 + beta W_j2, with W = [[0, s], [-s, 0]]:
  // <w1, w1> = beta s, <w2, w1> = -alpha s.
  result.alpha = -result.dirichlet[1][0] / wedge;
  result.beta = result.dirichlet[0][0] / wedge;
  const std::complex<double> i(0, 1);
  result.period_a =
      result.periods[0][0] + i * (result.alpha * result.periods[0][0] + result.beta * result.periods[1][0]);
  result.period_b =
      result.periods[0][1] + i * (result.alpha * result.periods[0][1] + result.beta * result.periods[1][1]);
  result.tau = result.period_b / result.period_a;
  if (result.tau.imag() < 0) result.tau = -result.tau;
  result.reduced = reduce_modulus(result.tau);
  return result;
}

}  // namespace erlangen
