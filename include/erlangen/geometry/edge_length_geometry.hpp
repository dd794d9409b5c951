// Intrinsic Euclidean geometry of a mesh given only its edge lengths, kept apart from vertex
// positions (geometry-central's EdgeLengthGeometry) so every later stage runs on an abstract
// metric: corner angles, angle sums, face areas.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

// |p(head) - p(tail)| per edge, without overflow or underflow at any finite scale.
EdgeData<double> edge_lengths_from_positions(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions);
// |q - p| without overflow or underflow (the plain norm where its square is representable).
double distance(const Vec3& p, const Vec3& q);

// A uniformization does not depend on the mesh's scale, but a computation with squares and
// products of lengths overflows or underflows far from 1. The power of two 2^k nearest the median
// edge length when that lies outside [2^-32, 2^32], else 1: dividing lengths and positions by it is
// exact, brings them near 1, and leaves every mesh of ordinary size as it is. Euclidean lengths,
// areas and periods computed from the divided lengths are in units of this scale.
double normalizing_length_scale(const EdgeData<double>& lengths);

// Angle at tail(h) inside face(h), for every interior halfedge h (0 for boundary halfedges).
HalfedgeData<double> corner_angles(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

// Sum of the corner angles at each vertex.
VertexData<double> vertex_angle_sums(const HalfedgeMesh& mesh, const HalfedgeData<double>& angles);

FaceData<double> face_areas(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

}  // namespace erlangen
