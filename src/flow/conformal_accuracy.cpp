#include "erlangen/flow/conformal_accuracy.hpp"

#include <algorithm>
#include <cmath>

namespace erlangen {

namespace {

// ln c_ij for edge e, with ln F of each side.
template <typename LogF>
double log_cross_ratio(const HalfedgeMesh& m, Index e, const LogF& log_f) {
  const Index h = 2 * e, t = 2 * e + 1;
  return log_f(m.next(h)) + log_f(m.next(t)) - log_f(m.prev(h)) - log_f(m.prev(t));
}

// Both triangles of e consist of the same halfedges, with the same tails, in both meshes.
bool same_triangles(const HalfedgeMesh& a, const HalfedgeMesh& b, Index e) {
  for (Index h : {2 * e, 2 * e + 1}) {
    if (a.next(h) != b.next(h) || a.prev(h) != b.prev(h)) return false;
    for (Index g : {h, a.next(h), a.prev(h)})
      if (a.tail(g) != b.tail(g)) return false;
  }
  return true;
}

}  // namespace

ConformalAccuracy conformal_accuracy(const HalfedgeMesh& input, const EdgeData<double>& input_lengths,
                                     const HalfedgeMesh& final_mesh, const EdgeData<double>& final_lengths,
                                     Background background) {
  auto log_input = [&](Index h) { return std::log(input_lengths[HalfedgeMesh::edge(h)]); };
  auto log_final = [&](Index h) {
    const double l = final_lengths[HalfedgeMesh::edge(h)];
    switch (background) {
      case Background::Hyperbolic: return std::log(std::sinh(0.5 * l));
      case Background::Spherical: return std::log(std::sin(0.5 * l));
      case Background::Euclidean: break;
    }
    return std::log(l);
  };
  ConformalAccuracy result;
  double sum = 0;
  for (Index e = 0; e < input.edge_count(); ++e) {
    if (input.is_boundary_edge(e) || input.face(2 * e) == input.face(2 * e + 1)) continue;
    ++result.interior_edges;
    if (!same_triangles(input, final_mesh, e)) continue;
    const double error = std::abs(log_cross_ratio(final_mesh, e, log_final) - log_cross_ratio(input, e, log_input));
    result.max_log_cross_ratio_error = std::max(result.max_log_cross_ratio_error, error);
    sum += error;
    ++result.compared_edges;
  }
  if (result.compared_edges > 0) result.mean_log_cross_ratio_error = sum / double(result.compared_edges);
  return result;
}

}  // namespace erlangen
