#include "erlangen/geometry/edge_length_geometry.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace erlangen {

EdgeData<double> edge_lengths_from_positions(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
  EdgeData<double> lengths(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    lengths[e] = distance(positions[mesh.tail(h)], positions[mesh.head(h)]);
  }
  return lengths;
}

double distance(const Vec3& p, const Vec3& q) {
  const Vec3 d = q - p;
  const double m = d.cwiseAbs().maxCoeff();
  if (m == 0 || (m > 0x1p-500 && m < 0x1p500)) return d.norm();
  const double unit = std::ldexp(1.0, std::ilogb(m));  // a power of two: the division is exact
  return unit * (d / unit).norm();
}

double normalizing_length_scale(const EdgeData<double>& lengths) {
  std::vector<double> sorted;
  sorted.reserve(std::size_t(lengths.size()));
  for (double l : lengths)
    if (l > 0 && std::isfinite(l)) sorted.push_back(l);
  if (sorted.empty()) return 1;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const int k = std::ilogb(sorted[sorted.size() / 2]);
  return std::abs(k) <= 32 ? 1.0 : std::ldexp(1.0, k);
}

HalfedgeData<double> corner_angles(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  HalfedgeData<double> angles(mesh, 0.0);
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    if (mesh.is_boundary_halfedge(h)) continue;
    // The side opposite tail(h) is next(h); the adjacent sides are h and prev(h).
    angles[h] = corner_angle_from_lengths(lengths[HalfedgeMesh::edge(mesh.next(h))], lengths[HalfedgeMesh::edge(h)],
                                          lengths[HalfedgeMesh::edge(mesh.prev(h))]);
  }
  return angles;
}

VertexData<double> vertex_angle_sums(const HalfedgeMesh& mesh, const HalfedgeData<double>& angles) {
  VertexData<double> sums(mesh, 0.0);
  for (Index h = 0; h < mesh.halfedge_count(); ++h)
    if (!mesh.is_boundary_halfedge(h)) sums[mesh.tail(h)] += angles[h];
  return sums;
}

FaceData<double> face_areas(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  FaceData<double> areas(mesh);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h = mesh.face_halfedge(f);
    areas[f] = triangle_area_from_lengths(lengths[HalfedgeMesh::edge(h)], lengths[HalfedgeMesh::edge(mesh.next(h))],
                                          lengths[HalfedgeMesh::edge(mesh.prev(h))]);
  }
  return areas;
}

}  // namespace erlangen
