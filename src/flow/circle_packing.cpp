#include "erlangen/flow/circle_packing.hpp"

#include "erlangen/core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

CirclePacking fit_circle_packing(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  // An edge is reproduced exactly iff g_i^2 + g_j^2 <= l^2 <= (g_i + g_j)^2. Small Phi is the safe
  // side: as g_i -> 0 the angle sum at i tends to d pi - 2 sum Phi over its d edges, so a zero
  // curvature solution needs sum Phi < (d - 2) pi / 2 at every vertex (mean Phi < 60 degrees at
  // degree 6, < 30 at degree 3); radii near l / sqrt(3) (Phi = 60) would sit on that limit. So
  // start from the mean tangent radius (l_ij + l_ik - l_jk) / 2 of each corner (Phi = 0 where it
  // fits) and grow radii just enough that the circles of every edge overlap (g_i + g_j >= l).
  CirclePacking fit;
  fit.radius = VertexData<double>(mesh, 0.0);
  VertexData<double> corners(mesh, 0.0);
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    if (mesh.is_boundary_halfedge(h)) continue;
    const double r = 0.5 * (lengths[HalfedgeMesh::edge(h)] + lengths[HalfedgeMesh::edge(mesh.prev(h))] -
                            lengths[HalfedgeMesh::edge(mesh.next(h))]);
    fit.radius[mesh.tail(h)] += r;
    corners[mesh.tail(h)] += 1;
  }
  for (Index v = 0; v < mesh.vertex_count(); ++v) fit.radius[v] /= corners[v];
  // Jacobi sweeps (every edge sees the same radii), so the result does not depend on the edge
  // order and a mirror-symmetric mesh (a double cover) gets mirror-symmetric radii.
  for (int sweep = 0; sweep < 20; ++sweep) {
    VertexData<double> grow(mesh, 0.0);
    bool changed = false;
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      const Index a = mesh.tail(h), b = mesh.head(h);
      const double deficit = lengths[e] * (1 + 1e-9) - fit.radius[a] - fit.radius[b];
      if (deficit <= 0) continue;
      grow[a] = std::max(grow[a], 0.5 * deficit), grow[b] = std::max(grow[b], 0.5 * deficit);
      changed = true;
    }
    if (!changed) break;
    for (Index v = 0; v < mesh.vertex_count(); ++v) fit.radius[v] += grow[v];
  }

  fit.phi = EdgeData<double>(mesh, 0.0);
  double sum_error = 0;
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double gi = fit.radius[mesh.tail(h)], gj = fit.radius[mesh.head(h)], l = lengths[e];
    const double cos_phi = (l * l - gi * gi - gj * gj) / (2 * gi * gj);
    const double clamped = std::clamp(cos_phi, 0.0, 1.0);
    if (clamped != cos_phi) ++fit.clamped_edges;
    fit.phi[e] = std::acos(clamped);
  }
  // Thurston's condition at each interior vertex (see above): sum Phi < (d - 2) pi / 2, with a
  // margin. Where the fit breaks it (typically at degree-3 and degree-4 vertices) the vertex's
  // angles are scaled down by a factor f_v; an edge takes the smaller factor of its ends, which
  // only lowers sums elsewhere and does not depend on the order of the vertices.
  VertexData<double> factor(mesh, 1.0);
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.is_boundary_vertex(v)) continue;
    const double limit = 0.75 * (mesh.degree(v) - 2) * std::numbers::pi / 2;
    double sum = 0;
    Index h = mesh.vertex_halfedge(v);
    do {
      sum += fit.phi[HalfedgeMesh::edge(h)];
      h = mesh.next_outgoing(h);
    } while (h != mesh.vertex_halfedge(v));
    if (sum <= limit) continue;
    factor[v] = limit / sum;
    ++fit.reduced_vertices;
  }
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    fit.phi[e] *= std::min(factor[mesh.tail(h)], factor[mesh.head(h)]);
  }
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const double gi = fit.radius[mesh.tail(h)], gj = fit.radius[mesh.head(h)], l = lengths[e];
    const double error = std::abs(circle_packing_length(gi, gj, fit.phi[e], Background::Euclidean) - l) / l;
    fit.max_relative_length_error = std::max(fit.max_relative_length_error, error);
    sum_error += error;
  }
  fit.mean_relative_length_error = mesh.edge_count() ? sum_error / mesh.edge_count() : 0;
  return fit;
}

double circle_packing_length(double gi, double gj, double phi, Background background) {
  const double s = std::sin(0.5 * phi);
  switch (background) {
    case Background::Euclidean: {
      const double sum = gi + gj;
      return std::sqrt(std::max(0.0, sum * sum - 4 * gi * gj * s * s));
    }
    case Background::Hyperbolic: {
      const double half = std::sinh(0.5 * (gi + gj));
      const double q = half * half - std::sinh(gi) * std::sinh(gj) * s * s;
      return 2 * std::asinh(std::sqrt(std::max(0.0, q)));
    }
    case Background::Spherical: {
      // cos l = cos gi cos gj - sin gi sin gj cos phi; sin^2(l/2) = sin^2((gi+gj)/2) - sin gi sin gj sin^2(phi/2).
      const double half = std::sin(0.5 * (gi + gj));
      const double q = half * half - std::sin(gi) * std::sin(gj) * s * s;
      return 2 * std::asin(std::sqrt(std::clamp(q, 0.0, 1.0)));
    }
  }
  return 0;
}

double circle_packing_length_derivative(double gi, double gj, double phi, double length, Background background) {
  const double c = std::cos(phi);
  switch (background) {
    case Background::Euclidean:
      // l dl = (gi + gj cos phi) dgi, dgi = gi du.
      return gi * (gi + gj * c) / length;
    case Background::Hyperbolic:
      // sinh l dl = (sinh gi cosh gj + cosh gi sinh gj cos phi) dgi, dgi = sinh gi du.
      return std::sinh(gi) * (std::sinh(gi) * std::cosh(gj) + std::cosh(gi) * std::sinh(gj) * c) / std::sinh(length);
    case Background::Spherical:
      // sin l dl = (sin gi cos gj + cos gi sin gj cos phi) dgi, dgi = sin gi du (u = ln tan(g/2)).
      return std::sin(gi) * (std::sin(gi) * std::cos(gj) + std::cos(gi) * std::sin(gj) * c) / std::sin(length);
  }
  return 0;
}

double radius_from_u(double u, Background background) {
  switch (background) {
    case Background::Euclidean: return std::exp(u);
    case Background::Hyperbolic: return 2 * std::atanh(std::exp(u));
    case Background::Spherical: return 2 * std::atan(std::exp(u));
  }
  return 0;
}

double u_from_radius(double radius, Background background) {
  switch (background) {
    case Background::Euclidean: return std::log(radius);
    case Background::Hyperbolic: return std::log(std::tanh(0.5 * radius));
    case Background::Spherical: return std::log(std::tan(0.5 * radius));
  }
  return 0;
}

CirclePackingProblem::CirclePackingProblem(const HalfedgeMesh& mesh, const EdgeData<double>& phi, Background background)
    : ConformalMetricProblem(mesh, background), phi_(phi) {}

bool CirclePackingProblem::valid(const Eigen::VectorXd& u) const {
  if (!u.allFinite()) return false;
  if (background() == Background::Hyperbolic) return (u.array() < 0).all();
  return true;
}

EdgeData<double> CirclePackingProblem::lengths(const Eigen::VectorXd& u) const {
  const HalfedgeMesh& m = mesh();
  std::vector<double> radius(m.vertex_count());
  for (Index v = 0; v < m.vertex_count(); ++v) radius[v] = radius_from_u(u[v], background());
  EdgeData<double> l(m);
#pragma omp parallel for schedule(static) if (m.edge_count() >= kMinParallelItems)
  for (Index e = 0; e < m.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    l[e] = circle_packing_length(radius[m.tail(h)], radius[m.head(h)], phi_[e], background());
  }
  return l;
}

std::array<double, 2> CirclePackingProblem::length_derivatives(const Eigen::VectorXd& u, const EdgeData<double>& l,
                                                               Index e) const {
  const HalfedgeMesh& m = mesh();
  const Index h = HalfedgeMesh::edge_halfedge(e);
  const double gi = radius_from_u(u[m.tail(h)], background()), gj = radius_from_u(u[m.head(h)], background());
  return {circle_packing_length_derivative(gi, gj, phi_[e], l[e], background()),
          circle_packing_length_derivative(gj, gi, phi_[e], l[e], background())};
}

Eigen::VectorXd circle_packing_initial_u(const HalfedgeMesh& mesh, const CirclePacking& packing, Background background,
                                         double target_area) {
  Eigen::VectorXd euclidean_u(mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v) euclidean_u[v] = std::log(packing.radius[v]);
  if (background == Background::Euclidean || target_area <= 0) return euclidean_u;
  const CirclePackingProblem flat(mesh, packing.phi, Background::Euclidean);
  const double scale = std::sqrt(target_area / flat.total_area(euclidean_u));
  Eigen::VectorXd u(mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v) u[v] = u_from_radius(scale * packing.radius[v], background);
  return u;
}

}  // namespace erlangen
