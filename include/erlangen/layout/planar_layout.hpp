// A flat metric on a disk (edge lengths with zero interior curvature) laid out in the plane: its
// developing map, which is single-valued because the disk is simply connected.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <Eigen/Core>

#include <vector>

namespace erlangen {

struct PlanarLayout {
  std::vector<Eigen::Vector2d> positions;  // per vertex
  // max over edges of | |p(head) - p(tail)| / l - 1 |: how much residual curvature and rounding
  // accumulated along the breadth-first development.
  double max_relative_edge_error = 0;
  Index flipped_faces = 0;  // faces laid out clockwise (a degenerate or folded layout)
};

// Faces are placed breadth-first from the face farthest from the boundary (counter-clockwise), each new vertex at the apex of
// its triangle over an edge already placed; the angle comes from the lengths (triangle_geometry).
// Requires a connected mesh.
PlanarLayout layout_planar_disk(const HalfedgeMesh& disk, const EdgeData<double>& lengths);

}  // namespace erlangen
