#include "erlangen/geometry/edge_length_geometry.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"

namespace erlangen {

EdgeData<double> edge_lengths_from_positions(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
  EdgeData<double> lengths(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    lengths[e] = (positions[mesh.head(h)] - positions[mesh.tail(h)]).norm();
  }
  return lengths;
}

HalfedgeData<double> corner_angles(const HalfedgeMesh& mesh, const EdgeData<double>& lengths) {
  HalfedgeData<double> angles(mesh, 0.0);
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    if (mesh.is_boundary_halfedge(h)) continue;
    // The side opposite tail(h) is next(h); the adjacent sides are h and prev(h).
    angles[h] = corner_angle_from_lengths(lengths[HalfedgeMesh::edge(mesh.next(h))],
                                          lengths[HalfedgeMesh::edge(h)],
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
    areas[f] = triangle_area_from_lengths(lengths[HalfedgeMesh::edge(h)],
                                          lengths[HalfedgeMesh::edge(mesh.next(h))],
                                          lengths[HalfedgeMesh::edge(mesh.prev(h))]);
  }
  return areas;
}

}  // namespace erlangen
