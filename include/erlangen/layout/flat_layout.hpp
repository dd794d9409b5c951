// Isometric embedding of a topological disk with a flat metric (edge lengths) in the Euclidean
// plane: the developing map of a flat structure (paper §5.2, the Euclidean analogue of §4.2).
// As in hyperbolic_layout.hpp each interior halfedge carries a frame, here a rigid motion of the
// plane as a 3x3 affine matrix [[R, t], [0, 0, 1]] taking the canonical position (tail at the
// origin, head on the positive x axis, face above) to the halfedge's place. A neighbour's frame is
// the parent's times a translation along x and a rotation, so the error grows with the number of
// faces crossed along the breadth-first spanning tree of the faces. The result is re-centred so
// that the vertices' centre of mass is the origin.
#pragma once

#include "erlangen/core/quad.hpp"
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

// The development by positions only (no frames), in the working precision Real (double, long
// double or Quad from core/quad.hpp), for metrics whose edges span many orders of
// magnitude: a conformal map to the sphere squeezes thin parts of a scan (legs, tails) to edges
// 1e-11 of the layout's size, which double coordinates of order 1 keep only to ~1e-5 relative,
// and the flat metric of a torus with thin parts (conformal factors down to e^-38) does the
// same. Every face's third vertex is placed from
// the two already placed across its edge by the law of cosines and Heron's area, with no angles:
// software quad has no trig, and placing from the placed edge keeps the rounding at ~eps of the
// coordinates per face. Not re-centred; the root face's first vertex is at the origin and its
// first halfedge along the positive x axis. In double it is the cheap check of whether double
// suffices (no Matrix3d per halfedge, which layout_flat_disk stores).
template <typename Real>
using PlanarPoint = Eigen::Matrix<Real, 2, 1>;
template <typename Real>
struct FlatDevelopment {
  std::vector<PlanarPoint<Real>> position;  // per disk vertex
  // As in FlatLayout, measured in Real as |d^2 - l^2| / 2 l^2 (|d - l| / l to first order).
  double max_relative_edge_error = 0;
};
// `length(h)` as for layout_flat_disk, in Real (a metric polished in quad keeps its last digits).
// Instantiated for double, long double and Quad.
template <typename Real>
FlatDevelopment<Real> develop_flat_disk(const HalfedgeMesh& disk, const std::function<Real(Index)>& length,
                                        Index root_face);

using QuadPoint2 = PlanarPoint<Quad>;
using QuadFlatLayout = FlatDevelopment<Quad>;
// develop_flat_disk in quad from central_face(disk).
QuadFlatLayout layout_flat_disk_quad(const HalfedgeMesh& disk, const std::function<Quad(Index)>& length);

// Rigid motions of the plane as 3x3 affine matrices.
Eigen::Matrix3d affine_translation(const Eigen::Vector2d& t);
Eigen::Matrix3d affine_rotation(double theta);
// The inverse of a rigid motion [[R, t], [0, 0, 1]]: [[R^T, -R^T t], [0, 0, 1]].
Eigen::Matrix3d rigid_inverse(const Eigen::Matrix3d& m);

}  // namespace erlangen
