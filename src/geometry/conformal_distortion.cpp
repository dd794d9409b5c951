#include "erlangen/geometry/conformal_distortion.hpp"

#include "erlangen/geometry/edge_length_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace erlangen {

AngleDistortion corner_angle_distortion(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                        const EdgeData<double>& lengths) {
  const HalfedgeData<double> a = corner_angles(mesh, reference);
  const HalfedgeData<double> b = corner_angles(mesh, lengths);
  AngleDistortion d;
  double sum = 0, sum_squares = 0;
  Index corners = 0;
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    if (mesh.is_boundary_halfedge(h)) continue;
    const double error = std::abs(b[h] - a[h]);
    sum += error;
    sum_squares += error * error;
    d.max = std::max(d.max, error);
    ++corners;
  }
  if (corners > 0) {
    d.mean = sum / corners;
    d.rms = std::sqrt(sum_squares / corners);
  }
  return d;
}

double max_log_cross_ratio_change(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                  const EdgeData<double>& lengths) {
  return max_log_cross_ratio_change(mesh, reference, lengths, std::vector<char>(mesh.edge_count(), 1));
}

double max_log_cross_ratio_change(const HalfedgeMesh& mesh, const EdgeData<double>& reference,
                                  const EdgeData<double>& lengths, const std::vector<char>& compared) {
  // ln lcr of the edge of h: h = i -> j in face ijk, twin = j -> i in face jil.
  auto log_cross_ratio = [&](const EdgeData<double>& l, Index h) {
    const Index t = HalfedgeMesh::twin(h);
    const auto L = [&](Index g) { return std::log(l[HalfedgeMesh::edge(g)]); };
    return L(mesh.next(t)) + L(mesh.next(h)) - L(mesh.prev(t)) - L(mesh.prev(h));
  };
  double worst = 0;
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    if (!compared[e] || mesh.is_boundary_edge(e)) continue;
    const Index h = HalfedgeMesh::edge_halfedge(e);
    worst = std::max(worst, std::abs(log_cross_ratio(lengths, h) - log_cross_ratio(reference, h)));
  }
  return worst;
}

}  // namespace erlangen
