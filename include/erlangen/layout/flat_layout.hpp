// Isometric embedding of a topological disk with a flat metric (edge lengths) in the Euclidean
// plane: the developing map of a flat structure (paper §5.2, the Euclidean analogue of §4.2).
// As in hyperbolic_layout.hpp each interior halfedge carries a frame, here a rigid motion of the
// plane as a 3x3 affine matrix [[R, t], [0, 0, 1]] taking the canonical position (tail at the
// origin, head on the positive x axis, face above) to the halfedge's place. A neighbour's frame is
// the parent's times a translation along x and a rotation, so the error grows with the number of
// faces crossed along the breadth-first spanning tree of the faces. The result is re-centred so
// that the vertices' centre of mass is the origin.
#pragma once

#include "erlangen/layout/quad_precision.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace erlangen {

struct FlatLayout {
  std::vector<Eigen::Vector2d> position;  // per disk vertex
  // Per interior halfedge: the frame with tail(h) at the origin and head(h) on the positive x axis,
  // face(h) on the left. Boundary halfedges hold the zero matrix.
  std::vector<Eigen::Matrix3d> halfedge_frame;
  // max over edges of |distance of the placed endpoints - edge length| / edge length
  double max_relative_edge_error = 0;
};

// Lays out every face of `disk` (a topological disk) breadth-first from a central face;
// `length(h)` gives the Euclidean length of the edge of disk halfedge h.
FlatLayout layout_flat_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length);

// The same development in quadruple precision (quad_precision.hpp), for metrics whose edges
// span many orders of magnitude: a conformal map to the sphere squeezes thin parts of a scan
// (cow.off's legs and tail) to edges 1e-11 of the layout's size, which double coordinates of
// order 1 keep only to ~1e-5 relative (max_relative_edge_error was 2.4e-2 on cow.off). Every
// face's third vertex is placed from the two already placed across its edge by the law of
// cosines and Heron's area, with no angles: software quad has no trig, and placing from the
// placed edge keeps the rounding at ~1e-34 of the coordinates per face. Positions only (no
// frames), not re-centred; the root face's first vertex is at the origin.
using QuadPoint2 = Eigen::Matrix<Quad, 2, 1>;
struct QuadFlatLayout {
  std::vector<QuadPoint2> position;  // per disk vertex
  double max_relative_edge_error = 0;  // as in FlatLayout, measured in quad
};
// `length(h)` as above, in quad (a metric polished in quad keeps its last digits).
QuadFlatLayout layout_flat_disk_quad(const HalfedgeMesh& disk, const std::function<Quad(Index)>& length);

// Rigid motions of the plane as 3x3 affine matrices.
Eigen::Matrix3d affine_translation(const Eigen::Vector2d& t);
Eigen::Matrix3d affine_rotation(double theta);
// The inverse of a rigid motion [[R, t], [0, 0, 1]]: [[R^T, -R^T t], [0, 0, 1]].
Eigen::Matrix3d rigid_inverse(const Eigen::Matrix3d& m);

}  // namespace erlangen
