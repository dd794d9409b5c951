// A discrete conformal map of a closed genus-0 surface onto the unit sphere (paper §5.1 needs the
// spherical structure; the paper cites a heat-flow method, Erlangen uses discrete conformal
// equivalence instead because it is exact and reuses the convex flow of ricci_flow.hpp).
//
// Method (as in Springborn, Schröder and Pinkall 2008, for their maps to the sphere): remove one vertex p,
// the puncture, and compute a flat metric on the remaining disk in the vertex-scaling class of the
// input (lambda~_ij = lambda_ij + u_i + u_j, lambda = 2 ln l) with the Dirichlet condition
//   u_i = -lambda_pi + const on the link of p,
// lay it out in the plane and map it back by inverse stereographic projection, p going to the
// pole. Why this boundary condition: stereographic projection is a Möbius map of space, which
// scales every chord by the product of its endpoints' factors; for the unit sphere and the plane
// through its equator, |sigma(z) - sigma(w)| = s(z) s(w) |z - w| / 2 and |sigma(z) - pole| = s(z),
// s(z) = 2 / sqrt(1 + |z|^2). So the chord lengths of the image are in the input's conformal class
// on every edge, the edges at p included, exactly when e^(u_i / 2) l_pi is the same for every
// link vertex i. The Dirichlet energy is strictly convex in the interior u (no vertex pinned), so
// Newton converges to the unique solution when one exists on this fixed triangulation; a triangle
// degenerating on the way is reported (no intrinsic flips yet, see vertex_scaling.hpp).
//
// The image is then Möbius-normalized (mobius_centering.hpp) with the input's vertex areas as
// masses, which leaves it unique up to a rotation and independent of the puncture.
#pragma once

#include "erlangen/flow/ricci_flow.hpp"
#include "erlangen/geometry/conformal_distortion.hpp"
#include "erlangen/geometry/mobius_centering.hpp"

#include <optional>
#include <string>
#include <vector>

namespace erlangen {

struct SphericalUniformizationOptions {
  FlowOptions flow;  // its fixed_vertices are set here (the puncture's link)
  // The vertex sent to the pole before centering; none means choose_puncture_vertex(). Any
  // vertex with a solution gives the same centred map up to a rotation.
  std::optional<Index> puncture_vertex;
  MobiusCenteringOptions centering;
  // The input's vertex positions, when the lengths are theirs: the flow then starts from the
  // input inverted in a sphere centred at the puncture, u_i = -2 ln |x_i - x_p|, a Möbius image of
  // the input and so a valid metric whatever the shape (and the exact answer for an inscribed
  // input). Empty (a metric given by its lengths alone): the same with the intrinsic geodesic
  // distance from p (fast_marching_distance), which is exact across p's star, so the inverted
  // faces there are Möbius images too, and smooth beyond it, so the faces farther out keep their
  // shapes nearly. Where it still turns a near-degenerate face inside out, the interior is pulled
  // towards the input metric (SphericalUniformization::start_blend); when no blend is valid the
  // flow reports the invalid start.
  // (Edge-path distances, used before, jitter by up to an edge length between neighbours; on the
  // built-in sphere at 2000 faces they gave a start that violates the triangle inequality.)
  std::vector<Vec3> positions;
};

struct SphericalUniformization {
  Index puncture_vertex = 0;
  Index link_vertices = 0;   // the Dirichlet boundary of the punctured disk
  // Without positions: the weight t of the fast-marching inversion in the flow's start (1 when it
  // was valid as it is, less when it had to be pulled towards the input metric; see the .cpp).
  double start_blend = 1;
  FlowResult flow;           // on the punctured disk (its vertices: every vertex but the puncture, in order)
  double max_layout_edge_error = 0;  // of the planar development, relative
  Index flipped_layout_faces = 0;
  std::vector<Vec3> positions;      // per vertex, on the unit sphere, centred
  EdgeData<double> image_lengths;   // chord lengths of `positions`
  Vec3 centroid = Vec3::Zero();     // input-vertex-area weighted centroid of `positions`
  int centering_iterations = 0;
  bool centered = false;
  AngleDistortion angle_distortion;       // input corners vs the image's (chord) triangles
  double max_log_cross_ratio_error = 0;   // 0 up to rounding: the image is in the input's conformal class
  std::string reason;  // why it failed, when it did
  bool converged() const { return flow.converged() && centered && flipped_layout_faces == 0; }
};

// \throw TopologyError unless `mesh` is closed with Euler characteristic 2;
// std::invalid_argument for a puncture vertex out of range. Never returns an unconverged map as
// converged: check converged() and `reason`.
SphericalUniformization uniformize_sphere(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                          const SphericalUniformizationOptions& options = {});

// The puncture most likely to have a solution on this fixed triangulation. A face ijk of the
// image lays out clockwise in the plane exactly when its circumcircle on the sphere contains the
// puncture p, which for small faces happens only when an edge ij of p's link is not Delaunay
// (angle at p + angle at k > pi); conformal maps nearly keep angles, so the candidate (all
// vertices when empty) whose link edges have the largest Delaunay margin in the input is taken.
// A doubled surface passes its boundary vertices, which keeps the mirror symmetry exact.
Index choose_puncture_vertex(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                             const std::vector<Index>& candidates = {});

// Vertex areas: a third of the area of every incident face.
std::vector<double> vertex_areas(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

}  // namespace erlangen
