// Isometric embedding of a topological disk with a hyperbolic metric (edge lengths) in the
// hyperbolic plane (paper §4.2). The paper intersects Euclidean images of hyperbolic circles in
// the Poincaré disk, which loses precision as points approach the ideal boundary. Here each face
// carries a frame, a Lorentz matrix in SO+(2,1) taking the face's canonical position (first
// vertex at the origin, second on the positive x axis) to its place on the hyperboloid
// {X : <X, X> = -1, t > 0}, <X, Y> = x x' + y y' - t t'. A neighbour's frame is the parent's times
// a translation and a rotation computed at the origin, where they are exact to rounding, so the
// error grows with the number of faces crossed, not with the distance from the origin as
// frames rebuilt from far-away coordinates would. The result is re-centred so that its centre of
// mass is the origin. Poincaré coordinates are z = (x + i y) / (1 + t); Klein ones (x, y) / t.
#pragma once

#include "erlangen/core/quad.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"

#include <Eigen/Core>

#include <complex>
#include <functional>
#include <vector>

namespace erlangen {

using HyperboloidPoint = Eigen::Vector3d;  // (x, y, t)

double minkowski_dot(const HyperboloidPoint& a, const HyperboloidPoint& b);
std::complex<double> hyperboloid_to_poincare(const HyperboloidPoint& p);
HyperboloidPoint poincare_to_hyperboloid(std::complex<double> z);
// Hyperbolic distance (hyperbolic::distance on the Poincaré images).
double hyperbolic_distance(const HyperboloidPoint& a, const HyperboloidPoint& b);

struct HyperbolicLayout {
  std::vector<HyperboloidPoint> hyperboloid;   // per disk vertex
  std::vector<std::complex<double>> poincare;  // per disk vertex
  // Per interior halfedge h: the frame with tail(h) at the origin and head(h) on the positive x
  // axis, face(h) on the left (upper half plane). Kept in quadruple precision: side maps are
  // quotients of two frames whose entries grow like e^d with the distance d from the centre
  // (core/quad.hpp). On SO+(2,1) to their rounding, eps e^(2d) (lorentz_projected after a
  // long double development), so that lorentz_inverse inverts them.
  std::vector<QuadFrame> halfedge_frame;
  // max over edges of |distance of the placed endpoints - edge length| / edge length
  double max_relative_edge_error = 0;
};

// Lays out every face of `disk` (which must be simply connected: a disk) breadth-first from a
// central face; `length(h)` gives the hyperbolic length of the edge of disk halfedge h.
HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::function<double(Index)>& length);
// The same from quadruple-precision lengths (per disk halfedge, a boundary one its twin's), e.g.
// of a metric polished in it (quad_polish.hpp), developed entirely in quadruple precision: the
// double lengths' angles (~1e-16) move a vertex at reach d by ~1e-16 sinh(d), and the long double
// turns of the other overload by ~1e-19 sinh(d).
HyperbolicLayout layout_hyperbolic_disk(const HalfedgeMesh& disk, const std::vector<Quad>& halfedge_length);

// Each vertex of `disk` at the origin of one frame of a halfedge leaving it: for a boundary vertex
// the one along the boundary (the side the Fuchsian group's side maps are checked on), so that
// copies of one surface vertex on paired sides match to the side mismatch. Frames of different
// halfedges at one vertex disagree by the development's error (max_relative_edge_error), far
// more than paired sides do far out, and taking any of them would open the atlas's seams.
std::vector<QuadPoint> vertex_positions(const HalfedgeMesh& disk, const std::vector<QuadFrame>& halfedge_frame);

// Lorentz translation by d along the x axis and rotation by theta about the origin.
Eigen::Matrix3d lorentz_translation_x(double d);
Eigen::Matrix3d lorentz_rotation(double theta);
// F^{-1} = J F^T J for F in O(2,1), J = diag(1, 1, -1).
Eigen::Matrix3d lorentz_inverse(const Eigen::Matrix3d& f);

}  // namespace erlangen
