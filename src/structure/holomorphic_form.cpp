#include "erlangen/structure/holomorphic_form.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/linalg/sparse_cholesky.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {

namespace {

// Half the sum of the cotangents of the two angles opposite each edge: the weights of the
// piecewise-linear Dirichlet energy, which is positive semidefinite whatever their signs.
EdgeData<double> cotangent_weights(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  EdgeData<double> w(mesh, 0.0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const double l[3] = {lengths[HalfedgeMesh::edge(h0)], lengths[HalfedgeMesh::edge(h1)], lengths[HalfedgeMesh::edge(h2)]};
    const double area = triangle_area_from_lengths(l[0], l[1], l[2]);
    const Index hs[3] = {h0, h1, h2};
    for (int k = 0; k < 3; ++k) {
      const double a = l[k], b = l[(k + 1) % 3], c = l[(k + 2) % 3];
      // cot of the angle opposite side a = (b^2 + c^2 - a^2) / (4 area)
      w[HalfedgeMesh::edge(hs[k])] += 0.5 * (b * b + c * c - a * a) / (4 * area);
    }
  }
  return w;
}

// The value of an edge 1-form on halfedge h (stored for the edge's first halfedge).
double on_halfedge(const EdgeData<double>& form, Index h) {
  const double v = form[HalfedgeMesh::edge(h)];
  return h == HalfedgeMesh::edge_halfedge(HalfedgeMesh::edge(h)) ? v : -v;
}

}  // namespace

HolomorphicFormModulus holomorphic_form_modulus(const CanonicalBasis& basis, const FundamentalDomain& domain) {
  if (basis.genus != 1 || domain.sides.size() != 4)
    throw std::invalid_argument("holomorphic_form_modulus: needs a genus-1 basis, got genus " + std::to_string(basis.genus));
  const HalfedgeMesh& mesh = basis.refined.mesh;
  const HalfedgeMesh& disk = domain.disk;
  const Index V = mesh.vertex_count();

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
      psi[v] = s == 0 ? Eigen::Vector2d(t, 0) : s == 1 ? Eigen::Vector2d(1, t) : s == 2 ? Eigen::Vector2d(1 - t, 1)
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

  // Harmonic representatives: minimize sum_e w_e (w0(e) + f(head) - f(tail))^2 with f(0) = 0.
  const EdgeData<double> weight = cotangent_weights(mesh, basis.refined.lengths);
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(V - 1, 2);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const Index i = mesh.tail(h), j = mesh.head(h);
    const double w = weight[e];
    for (int c = 0; c < 2; ++c) {
      if (j > 0) rhs(j - 1, c) -= w * form[c][e];
      if (i > 0) rhs(i - 1, c) += w * form[c][e];
    }
    if (i > 0) triplets.emplace_back(i - 1, i - 1, w);
    if (j > 0) triplets.emplace_back(j - 1, j - 1, w);
    if (i > 0 && j > 0) triplets.emplace_back(i - 1, j - 1, -w), triplets.emplace_back(j - 1, i - 1, -w);
  }
  Eigen::SparseMatrix<double> laplacian(V - 1, V - 1);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  SparseCholesky cholesky;
  cholesky.analyze(laplacian);
  if (!cholesky.factorize(laplacian)) throw SolverError("holomorphic 1-form: the cotangent Laplacian: " + cholesky.failure());
  HolomorphicFormModulus result;
  for (int c = 0; c < 2; ++c) {
    const Eigen::VectorXd f = cholesky.solve(rhs.col(c));
    auto value = [&](Index v) { return v == 0 ? 0.0 : f[v - 1]; };
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      form[c][e] += value(mesh.head(h)) - value(mesh.tail(h));
    }
    // Harmonic: the weighted divergence vanishes at every vertex.
    std::vector<double> divergence(V, 0.0), scale(V, 0.0);
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      const double flux = weight[e] * form[c][e];
      divergence[mesh.tail(h)] += flux, divergence[mesh.head(h)] -= flux;
      scale[mesh.tail(h)] += std::abs(flux), scale[mesh.head(h)] += std::abs(flux);
    }
    const double largest = *std::max_element(scale.begin(), scale.end());
    for (Index v = 0; v < V; ++v) result.harmonic_residual = std::max(result.harmonic_residual, std::abs(divergence[v]) / largest);
  }

  for (int i = 0; i < 2; ++i)
    for (int l = 0; l < 2; ++l) {
      double p = 0;
      for (Index h : basis.loops[l].halfedges) p += on_halfedge(form[i], h);
      result.periods[i][l] = p;
    }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      double g = 0;
      for (Index e = 0; e < mesh.edge_count(); ++e) g += weight[e] * form[i][e] * form[j][e];
      result.dirichlet[i][j] = g;
      // Whitney wedge on a face with closed forms: (w(h0) u(h1) - w(h1) u(h0)) / 2.
      double s = 0;
      for (Index f = 0; f < mesh.face_count(); ++f) {
        const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0);
        s += 0.5 * (on_halfedge(form[i], h0) * on_halfedge(form[j], h1) - on_halfedge(form[i], h1) * on_halfedge(form[j], h0));
      }
      result.wedge[i][j] = s;
    }
  // integral(w_j ^ *w1) = <w_j, w1> = alpha W_j1 + beta W_j2.
  Eigen::Matrix2d W;
  W << result.wedge[0][0], result.wedge[0][1], result.wedge[1][0], result.wedge[1][1];
  const Eigen::Vector2d ab = W.fullPivLu().solve(Eigen::Vector2d(result.dirichlet[0][0], result.dirichlet[1][0]));
  result.alpha = ab.x(), result.beta = ab.y();
  const std::complex<double> i(0, 1);
  result.period_a = result.periods[0][0] + i * (result.alpha * result.periods[0][0] + result.beta * result.periods[1][0]);
  result.period_b = result.periods[0][1] + i * (result.alpha * result.periods[0][1] + result.beta * result.periods[1][1]);
  result.tau = result.period_b / result.period_a;
  if (result.tau.imag() < 0) result.tau = -result.tau;
  result.reduced = reduce_modulus(result.tau);
  return result;
}

}  // namespace erlangen
