// Intrinsic Euclidean geometry of a mesh given only its edge lengths, kept apart from vertex
// positions (geometry-central's EdgeLengthGeometry) so every later stage runs on an abstract
// metric: corner angles, angle sums, face areas.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

// |p(head) - p(tail)| per edge.
EdgeData<double> edge_lengths_from_positions(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions);

// Angle at tail(h) inside face(h), for every interior halfedge h (0 for boundary halfedges).
HalfedgeData<double> corner_angles(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

// Sum of the corner angles at each vertex.
VertexData<double> vertex_angle_sums(const HalfedgeMesh& mesh, const HalfedgeData<double>& angles);

FaceData<double> face_areas(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

}  // namespace erlangen
