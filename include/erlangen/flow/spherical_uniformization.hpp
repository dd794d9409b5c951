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
// Newton converges to the unique solution when one exists on this fixed triangulation.
//
// On scanned meshes a triangle can degenerate on the way (no solution on the fixed
// triangulation). The flow then runs with intrinsic Delaunay flips of the disk's interior edges
// (vertex_scaling.hpp; Gillespie, Springborn and Crane 2021), where the energy is convex on all of
// R^n; the link edges are the disk's boundary and never flip, so the condition above still makes
// the edges at p and the link exact. Every vertex keeps its place whatever the flips: the final
// intrinsic triangulation T' (a flat disk) is laid out, which places every input vertex, and the
// input's faces are drawn between those points. The image is then in the input's class in the
// sense of Gillespie et al. (same decorated hyperbolic structure), not by vertex scaling of the
// input's own edges: an input edge that T' flipped away is not a straight segment of the flat
// metric, so its chord is not e^{(u_i + u_j)/2} l_ij. The cross ratios are therefore compared
// only on input edges whose two triangles are triangles of T' (or at p), and the angle distortion
// of the input's corners measures the rest. Drawn straight between their exact vertices, a few
// input faces can fold where the map squeezes a thin part far below the input's resolution; the
// input is then drawn as its common refinement with T' instead (SphereRefinement), every input
// edge along its true curve, and nothing folds.
//
// The image is then Möbius-normalized (mobius_centering.hpp) with the input's vertex areas as
// masses, which leaves it unique up to a rotation and independent of the puncture.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/flow/common_refinement.hpp"
#include "erlangen/flow/ricci_flow.hpp"
#include "erlangen/geometry/conformal_distortion.hpp"
#include "erlangen/geometry/mobius_centering.hpp"

#include <optional>
#include <string>
#include <vector>

namespace erlangen {

// When the flow on the punctured disk flips edges (see above).
enum class SphereFlipPolicy {
  Never,        // the fixed triangulation only; a blocked flow is reported
  // The fixed triangulation first, and the flipping flow from where it stopped when that one
  // fails: within 30 Newton steps, or as soon as two steps in a row are cut below a quarter of
  // their first trial (a triangle degenerating ahead).
  WhenBlocked,
  Always,       // the flipping flow from the start
};
const char* sphere_flip_policy_name(SphereFlipPolicy policy);  // "never", "when-blocked", "always"

// When the flat metric is polished and laid out in quadruple precision (quad_flat_metric.hpp).
enum class SphereQuadPrecision {
  // When the double layout of T' misses an edge length by more than max_double_layout_error
  // (relative; a tenth of the atlas target): scans whose thin parts the map squeezes to 1e-11 of
  // the sphere. A round sphere meets it in double, and is spared the quad path's cost.
  WhenNeeded,
  Always,
};

struct SphericalUniformizationOptions {
  FlowOptions flow;  // its fixed_vertices are set here (the puncture's link)
  // WhenBlocked: on meshes where the fixed flow converges (most) it is exact on every edge, and
  // it costs nothing more (see BENCHMARKS.md, genus 0, for the numbers behind this default).
  SphereFlipPolicy flips = SphereFlipPolicy::WhenBlocked;
  // The vertex sent to the pole before centering; none means choose_puncture_vertex(). Any
  // vertex with a solution gives the same centred map up to a rotation.
  std::optional<Index> puncture_vertex;
  // Without puncture_vertex: the punctures tried in turn until the flow converges at one (every
  // retry flips from the start, see uniformize_sphere). Empty: the three of largest Delaunay
  // margin, best first (choose_puncture_vertex's ranking). A caller who knows a better first
  // choice, or a test forcing the retry, puts it first.
  std::vector<Index> puncture_candidates;
  SphereQuadPrecision quad_precision = SphereQuadPrecision::WhenNeeded;
  double max_double_layout_error = 1e-10;
  MobiusCenteringOptions centering;
  // After flips, when the input's faces drawn straight fold: draw the common refinement instead
  // (SphereRefinement). Off: the straight drawing only, its folds reported.
  bool refine_when_folded = true;
  // The input's vertex positions, when the lengths are theirs: the flow then starts from the
  // input inverted in a sphere centred at the puncture, u_i = -2 ln |x_i - x_p|, a Möbius image of
  // the input and so a valid metric whatever the shape (and the exact answer for an inscribed
  // input). Empty (a metric given by its lengths alone): the same with the intrinsic geodesic
  // distance from p (fast_marching_distance), which is exact across p's star, so the inverted
  // faces there are Möbius images too, and smooth beyond it, so the faces farther out keep their
  // shapes nearly. Where it still turns a near-degenerate face inside out, the interior is pulled
  // towards the input metric (SphericalUniformization::start_blend); when no blend is valid the
  // flow reports the invalid start.
  // (Edge-path distances jitter by up to an edge length between neighbours, enough for a start
  // that violates the triangle inequality.)
  std::vector<Vec3> positions;
};

// The input drawn exactly on the sphere after flips: the common refinement (common_refinement.hpp)
// of the punctured disk and T', each piece a flat triangle inside a T' triangle, so its vertices
// (input vertices, and crossings at t along T' edges) are placed by interpolating T''s own planar
// layout (no second development, and in quad when T' was laid out in quad), then projected and
// centred by the same maps as the input's vertices. The puncture's star is a star of both
// triangulations (its link edges never flip) and joins the refinement as it is, its faces the
// input's chord triangles, exact since every edge at p and on the link is.
struct SphereRefinement {
  CommonRefinement disk;  // of the punctured disk (its vertex and face indices), final flat metric
  // The closed refinement of the sphere: vertices [0, V) are the input's (the puncture included),
  // V + k is disk.crossings[k]; faces: the disk refinement's, then the star of the puncture.
  HalfedgeMesh mesh;
  std::vector<Vec3> positions;    // on the unit sphere, with SphericalUniformization::positions' map
  std::vector<Index> input_face;  // per face of `mesh`: the input face it lies in
  std::vector<Index> final_face;  // per face: its T' face of the disk, kInvalidIndex in the star
  Index inverted_pieces = 0;      // faces of `mesh` facing the centre (the test of inverted_faces)
  // Pieces near the pole split in the plane because their chord triangle faced the centre (see
  // the .cpp), and the rounds of splitting; `mesh` is the result, every new vertex on its
  // edge's true curve.
  Index subdivided_pieces = 0;
  int subdivision_rounds = 0;
  double seconds = 0;  // tracking, geometry, placement and orientation test
};

struct SphericalUniformization {
  Index puncture_vertex = 0;
  // Without a given puncture, the flow is retried at the next two vertices by margin when it
  // fails at the first, or converges with faces of the drawn sphere facing its centre (with flips;
  // see the .cpp): the punctures tried, and why the earlier ones failed (empty when the first
  // worked). When every attempt leaves inverted faces, the map with the fewest is kept (the first
  // of them on a tie); earlier_punctures_failure lists every attempt but the last.
  int puncture_attempts = 1;
  std::string earlier_punctures_failure;
  Index link_vertices = 0;  // the Dirichlet boundary of the punctured disk
  // Without positions: the weight t of the fast-marching inversion in the flow's start (1 when it
  // was valid as it is, less when it had to be pulled towards the input metric; see the .cpp).
  double start_blend = 1;
  FlowResult flow;  // on the punctured disk (its vertices: every vertex but the puncture, in order)
  // The flow that gave `flow` flipped edges (flow.flips of them, flow.triangulation is T').
  bool delaunay_flips = false;
  // WhenBlocked, when the fixed flow failed first: why (empty otherwise).
  std::string fixed_flow_failure;
  // The double layout's relative edge error, and whether it called for the quad path.
  double double_layout_edge_error = 0;
  bool quad_precision = false;
  // With the quad path (quad_flat_metric.hpp): max |K| of the flow's metric evaluated there,
  // after the Newton steps taken there, and their largest log-scale correction.
  double flat_curvature_in_quad = 0;
  double polished_flat_curvature = 0;
  double quad_polish_correction = 0;
  int quad_polish_steps = 0;
  // Wall time from the converged flow to the image's chord lengths: the quad polish, layout,
  // projection and centring (the centring's iteration is in double).
  double quad_seconds = 0;
  double max_layout_edge_error = 0;  // of the planar development of T' used (quad or double), relative
  // Input faces of the disk laid out clockwise in the plane, and input faces whose chord triangle
  // faces the sphere's centre (det(x_a, x_b, x_c) <= 0). Without flips either is a failure; with
  // flips the input's faces are drawn straight between exact vertex positions and may fold where
  // the map is far from conformal at the input's resolution: reported, not a failure (see .cpp).
  Index flipped_layout_faces = 0;
  // The drawn surface's inverted faces: the refinement's pieces when `refinement` is used, else
  // the input's faces drawn straight (straight_inverted_faces).
  Index inverted_faces = 0;
  Index straight_inverted_faces = 0;
  // Built when the flow flipped and the straight drawing folds (flipped_layout_faces or
  // straight_inverted_faces > 0), with the option on; used when valid (refinement_used).
  std::optional<SphereRefinement> refinement;
  bool refinement_used = false;
  std::vector<Vec3> positions;     // per vertex, on the unit sphere, centred
  EdgeData<double> image_lengths;  // chord lengths of `positions`
  Vec3 centroid = Vec3::Zero();    // input-vertex-area weighted centroid of `positions`
  int centering_iterations = 0;
  bool centered = false;
  AngleDistortion angle_distortion;  // input corners vs the image's (chord) triangles
  // Over the input's edges whose two triangles are triangles of T' (or at p): 0 up to rounding,
  // the image is in the input's conformal class there (with flips: the class of its intrinsic
  // Delaunay triangulation, intrinsic_delaunay.hpp). Every edge without flips.
  double max_log_cross_ratio_error = 0;
  Index cross_ratio_edges = 0;  // the edges compared
  std::string reason;           // why it failed, when it did
  bool converged() const {
    return flow.converged() && centered && (delaunay_flips || (flipped_layout_faces == 0 && inverted_faces == 0));
  }
  // Ok when converged(); otherwise "the map to the sphere failed: REASON" (NoSolution when the
  // flow found none, NotConverged otherwise).
  Outcome outcome() const;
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
