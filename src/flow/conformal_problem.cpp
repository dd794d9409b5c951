#include "erlangen/flow/conformal_problem.hpp"

#include "erlangen/core/parallel.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace erlangen {

bool ConformalMetricProblem::triangles_valid(const EdgeData<double>& l) const {
  const HalfedgeMesh& m = *mesh_;
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    if (!satisfies_triangle_inequality(l[HalfedgeMesh::edge(h0)], l[HalfedgeMesh::edge(h1)], l[HalfedgeMesh::edge(h2)],
                                       background_))
      return false;
  }
  return true;
}

bool ConformalMetricProblem::valid(const Eigen::VectorXd& u) const {
  return u.allFinite() && triangles_valid(lengths(u));
}

Eigen::VectorXd ConformalMetricProblem::curvature(const Eigen::VectorXd& u) const {
  const HalfedgeMesh& m = *mesh_;
  const EdgeData<double> l = lengths(u);
  // The angles in parallel (the costly part), then a serial scatter to the vertices.
  std::vector<std::array<double, 3>> angles(m.face_count());
#pragma omp parallel for schedule(static) if (m.face_count() >= kMinParallelItems)
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    // Side k is opposite vertex k = tail(h_k): it is edge(h_{k+1}).
    angles[f] = corner_angles_from_lengths(l[HalfedgeMesh::edge(h1)], l[HalfedgeMesh::edge(h2)],
                                           l[HalfedgeMesh::edge(h0)], background_);
  }
  Eigen::VectorXd k(m.vertex_count());
  for (Index v = 0; v < m.vertex_count(); ++v) k[v] = m.is_boundary_vertex(v) ? std::numbers::pi : 2 * std::numbers::pi;
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    k[m.tail(h0)] -= angles[f][0];
    k[m.tail(h1)] -= angles[f][1];
    k[m.tail(h2)] -= angles[f][2];
  }
  // The low parts of pi and 2 pi, added once the angle sum is off (then exactly): double(2 pi)
  // is 2.4e-16 short of 2 pi, so a flow driving this K to zero left a true K of +2.4e-16 at every
  // vertex, a bias that the layout sums over the domain (n vertices: n 2.4e-16 of total
  // curvature, felt in the paired sides' mismatch at large n).
  constexpr double kPiLow = 1.2246467991473532e-16;  // pi - double(pi)
  for (Index v = 0; v < m.vertex_count(); ++v) k[v] += m.is_boundary_vertex(v) ? kPiLow : 2 * kPiLow;
  return k;
}

double ConformalMetricProblem::total_area(const Eigen::VectorXd& u) const {
  const HalfedgeMesh& m = *mesh_;
  const EdgeData<double> l = lengths(u);
  double area = 0;
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    area += triangle_area_from_lengths(l[HalfedgeMesh::edge(h0)], l[HalfedgeMesh::edge(h1)], l[HalfedgeMesh::edge(h2)],
                                       background_);
  }
  return area;
}

void ConformalMetricProblem::for_each_face_block(const Eigen::VectorXd& u, const FaceBlockVisitor& visit) const {
  const HalfedgeMesh& m = *mesh_;
  const Background bg = background_;
  const EdgeData<double> l = lengths(u);
  std::vector<std::array<double, 2>> dl(m.edge_count());
#pragma omp parallel for schedule(static) if (m.edge_count() >= kMinParallelItems)
  for (Index e = 0; e < m.edge_count(); ++e) dl[e] = length_derivatives(u, l, e);
  // Blocks in parallel into a buffer, then visited in face order (the visitor accumulates).
  struct Block {
    double b[3][3];
  };
  std::vector<Block> blocks(m.face_count());
  auto F = [bg](double x) {
    return bg == Background::Hyperbolic ? std::sinh(x) : bg == Background::Spherical ? std::sin(x) : x;
  };
#pragma omp parallel for schedule(static) if (m.face_count() >= kMinParallelItems)
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h[3] = {m.face_halfedge(f), m.next(m.face_halfedge(f)), m.prev(m.face_halfedge(f))};
    std::array<double, 3> side;
    for (int k = 0; k < 3; ++k) side[k] = l[HalfedgeMesh::edge(h[(k + 1) % 3])];
    const auto theta = corner_angles_from_lengths(side[0], side[1], side[2], bg);
    // The denominator F(l_j) F(l_k) sin theta_i is the same for every i (sine law).
    const double A = F(side[1]) * F(side[2]) * std::sin(theta[0]);
    double D[3][3];
    for (int i = 0; i < 3; ++i) {
      D[i][i] = F(side[i]) / A;
      for (int j = 0; j < 3; ++j)
        if (j != i) D[i][j] = -D[i][i] * std::cos(theta[3 - i - j]);
    }
    // dl_s/du: side s is halfedge h[s+1], which runs from local vertex s+1 to s+2.
    double L[3][3] = {};
    for (int s = 0; s < 3; ++s) {
      const Index he = h[(s + 1) % 3];
      const auto& d = dl[HalfedgeMesh::edge(he)];
      const bool forward = (he & 1) == 0;  // halfedge 2e runs tail -> head of edge e
      L[s][(s + 1) % 3] = forward ? d[0] : d[1];
      L[s][(s + 2) % 3] = forward ? d[1] : d[0];
    }
    // dK_i/du_j = -dtheta_i/du_j, symmetrized against rounding.
    double J[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J[i][j] = -(D[i][0] * L[0][j] + D[i][1] * L[1][j] + D[i][2] * L[2][j]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) blocks[f].b[i][j] = 0.5 * (J[i][j] + J[j][i]);
  }
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f);
    visit(f, {m.tail(h0), m.tail(m.next(h0)), m.tail(m.prev(h0))}, blocks[f].b);
  }
}

Eigen::SparseMatrix<double> ConformalMetricProblem::hessian(const Eigen::VectorXd& u) const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * mesh_->face_count());
  for_each_face_block(u, [&](Index, const std::array<Index, 3>& v, const double(&b)[3][3]) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) triplets.emplace_back(v[i], v[j], b[i][j]);
  });
  Eigen::SparseMatrix<double> H(mesh_->vertex_count(), mesh_->vertex_count());
  H.setFromTriplets(triplets.begin(), triplets.end());
  return H;
}

}  // namespace erlangen
