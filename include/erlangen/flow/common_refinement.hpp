// The common refinement of the input triangulation T and the final triangulation T' of a
// flipping vertex-scaling flow, with the final metric on it: what the input's faces
// are in the uniformization metric when straightening its edges folds some of them.
//
// Why nothing folds (Gillespie, Springborn and Crane 2021, "Discrete conformal equivalence of
// polyhedral surfaces", sections 3-4; Springborn 2020 for hyperbolic metrics): a metric in
// Penner coordinates lambda is a decorated ideal hyperbolic surface H, each triangle (its chord
// triangle, sides l = e^{lambda/2}) taken to an ideal triangle by the projective map that sends
// its circumcircle to the Klein disk's circle. Ptolemy flips do not change H and vertex scaling
// changes only the decoration, so T and T' are two ideal triangulations of one H: their edges are
// ideal geodesics, straight in every Klein chart, input edges never cross each other and cross
// T' edges transversally. Inside a T' triangle the map from its ideal triangle to the final
// triangle takes the chord triangle's affine coordinates (1 - t) x_i + t x_j to the point with
// those homogeneous coordinates over the final vertices x (plane points (x, y, 1), or hyperboloid
// points for a hyperbolic metric, whose chord triangle is the one spanned by x_i, x_j, x_k in
// R^{2,1}, with sides 2 sinh(l/2); the circumcircle goes to the triangle's circumscribed conic).
// On a shared edge both triangles' maps agree: a point's parameter t along a T' edge is the
// same from either side (the two Klein charts are glued by the Lorentz map matching the
// decorations, which is linear on the lifts), so the refinement's pieces glue exactly.
//
// Combinatorics: every input edge is tracked through the flip log as its route through T': the
// corner it leaves, the T' edges it crosses in order, the corner it ends in (or the T' edge it
// coincides with). A flip rewrites only the routes through its quadrilateral, and each pass
// through it is decided by where it enters and leaves (a geodesic crosses a diagonal at most
// once), self-folded triangles included. Geometry: each route's sleeve of T' triangles is
// developed in the light cone of R^{2,1} (vertex lifts v with -<v_i, v_j> = l_ij^2 / 2), and the
// input edge is the plane through v_a and v_b: its crossing with T' edge ij is at
// t = n.v_i / (n.v_i - n.v_j), n = v_a x v_b.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/flow/intrinsic_delaunay.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/mesh/polygon_soup.hpp"

#include <string>
#include <vector>

namespace erlangen {

// An input edge followed through T'. It leaves its tail a through the corner of face(start) at
// tail(start), crosses the halfedges `crossed` in order (each a halfedge of the face being left),
// and ends at its head b in the corner of face(end) at tail(end); or it is the T' halfedge
// `coincident` (a -> b), crossing nothing.
struct EdgeRoute {
  Index start = kInvalidIndex;
  std::vector<Index> crossed;
  Index end = kInvalidIndex;
  Index coincident = kInvalidIndex;
};

// The routes of every edge of `input` (halfedge 2e's direction) after `flips`, applied in order
// from `input`. \throw std::logic_error when the log does not replay on `input`.
std::vector<EdgeRoute> track_edge_routes(const HalfedgeMesh& input, const std::vector<EdgeFlip>& flips);

// Where an input edge crosses a T' edge.
struct RefinementCrossing {
  Index input_edge = kInvalidIndex;
  Index final_edge = kInvalidIndex;
  double t = 0;  // along the T' halfedge 2 final_edge, in the final metric's chord coordinates
  double s = 0;  // along the input halfedge 2 input_edge, affine on the input's (Euclidean) edge
};

struct CommonRefinement {
  // The refinement, triangulated (each piece is convex in its T' triangle: fanned from its first
  // corner), with the final metric's exact lengths. Vertices [0, input_vertices) are the input's
  // vertices; vertex input_vertices + k is crossings[k].
  HalfedgeMesh mesh;
  EdgeData<double> lengths;        // the final metric
  EdgeData<double> input_lengths;  // the input's (Euclidean) metric, for the basis's searches
  Index input_vertices = 0;
  std::vector<RefinementCrossing> crossings;
  std::vector<Index> input_face;   // per refinement face: the input face it lies in
  std::vector<Index> final_face;   // per refinement face: the T' face it lies in
  Index pieces = 0;                // polygons of the refinement before the fans
  Index coincident_edges = 0;      // input edges that are T' edges
  Index longest_route = 0;         // most crossings on one input edge
  double max_curvature_error = 0;  // max |2 pi - angle sum| over the refinement's interior vertices
  double area = 0;                 // of the refinement with `lengths`
  // Relative difference of a refinement edge's length measured in its two triangles' frames
  // (final metric: the two T' triangles' maps agreeing on their shared edge; input metric: the
  // two input triangles'); the lengths kept are the means.
  double max_length_mismatch = 0, max_input_length_mismatch = 0;
  double shortest_edge = 0, longest_edge = 0;  // final metric
  bool valid = false;
  std::string reason;  // why not, when not valid
  double tracking_seconds = 0, geometry_seconds = 0;
  Outcome outcome() const;  // Ok when valid, or Failed with "the common refinement failed: REASON"
};

// `input`: the triangulation the flow started from, closed, or a disk whose boundary edges the
// flow never flipped (the punctured sphere of spherical_uniformization.hpp: its boundary edges
// are T' edges, pieces along them have one side, and only interior vertices are flat);
// `triangulation`, `lengths`: its final
// one and metric (flat or hyperbolic, zero curvature), reached by `flips`; `input_lengths`: the
// input's Euclidean edge lengths; `u`: the flow's final
// log scale factors (lambda_final = lambda_input + u_i + u_j + const), used only for the
// crossings' positions s on the input's edges. Valid when every crossing lies inside both its
// edges, every piece lies in one input face, and max |K| <= curvature_tolerance * 2 pi.
CommonRefinement common_refinement(const HalfedgeMesh& input, const HalfedgeMesh& triangulation,
                                   const EdgeData<double>& lengths, Background background,
                                   const std::vector<EdgeFlip>& flips, const EdgeData<double>& input_lengths,
                                   const VertexData<double>& u, double curvature_tolerance = 1e-10);

// The refinement's vertices placed on `input` with its vertex positions: the input's own, then
// each crossing at s along its input edge.
std::vector<Vec3> common_refinement_positions(const CommonRefinement& refinement, const HalfedgeMesh& input,
                                              const std::vector<Vec3>& input_positions);

}  // namespace erlangen
