// Intrinsic Delaunay triangulations of metrics in logarithmic lengths lambda (Penner
// coordinates), the state of the vertex-scaling flow with flips (Gillespie, Springborn and Crane
// 2021, "Discrete conformal equivalence of polyhedral surfaces"; Springborn 2020, "Ideal
// hyperbolic polyhedra and discrete uniformization", for hyperbolic metrics).
//
// With l = e^{lambda/2} the Euclidean length, sinh(l/2) (hyperbolic) or sin(l/2) (spherical),
// an edge of the quadrilateral i k j l (diagonal ij, opposite vertices k, l) is flipped by
// Ptolemy's relation l_kl l_ij = l_ik l_jl + l_il l_jk. It holds for cyclic quadrilaterals in all
// three geometries: sinh(l/2) is half the Minkowski chord between the points on the hyperboloid,
// and points of a hyperbolic circle lie in one spacelike plane, where that chord is Euclidean
// (likewise sin(l/2) on the sphere). Vertex scaling multiplies l_ij by e^{(u_i + u_j)/2}, under
// which both sides scale alike, so a flip can be applied to lambda at u = 0.
//
// Delaunay criterion in these coordinates (Penner's, as used by Gillespie et al. 2021):
//   (l_ik^2 + l_jk^2 - l_ij^2) / (l_ik l_jk) + (l_il^2 + l_jl^2 - l_ij^2) / (l_il l_jl) >= 0,
// defined whether or not the triangles satisfy the triangle inequality. For Euclidean triangles it
// is cos(theta_k) + cos(theta_l) >= 0, the angle criterion theta_k + theta_l <= pi; for hyperbolic
// triangles it is the chord triangles' criterion, which the tests check agrees in sign with the
// hyperbolic empty-circle criterion theta_k + theta_l <= (the four angles at i and j) and vanishes
// exactly for cyclic quadrilaterals. A triangulation that satisfies it everywhere satisfies the
// triangle inequalities, and flipping violating edges terminates (Penner's convex hull).
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <Eigen/Core>

#include <vector>

namespace erlangen {

// lambda of the new diagonal of edge e's quadrilateral (flip_edge's orientation) by Ptolemy.
double ptolemy_flipped_log_length(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, Index e);

// lambda of the new diagonal as the geodesic of the Euclidean metric l = e^{lambda/2}: the
// distance between the two opposite corners of the quadrilateral developed in the plane (law of
// cosines across the old diagonal). It changes the metric's discrete conformal class unless the
// quadrilateral is cyclic, where it equals Ptolemy's. Requires valid Euclidean triangles.
double geodesic_flipped_log_length(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, Index e);

// How make_delaunay gives a flipped edge its length: Ptolemy (stays in the conformal class, the
// flow's flips) or the geodesic diagonal (stays on the same piecewise flat surface).
enum class FlipLength { Ptolemy, GeodesicDiagonal };

// The left side of the Delaunay criterion for interior edge e of the metric lambda_ij + u_i + u_j,
// in units where it is 2 cos(theta_k) + ... for valid Euclidean triangles: >= 0 means Delaunay.
double delaunay_criterion(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u, Index e);

// Whether every flippable interior edge satisfies the criterion up to the relative tolerance.
bool is_delaunay(const HalfedgeMesh& mesh, const EdgeData<double>& lambda, const Eigen::VectorXd& u,
                 double tolerance = 1e-12);

struct DelaunayFlips {
  Index flips = 0;
  // Non-Delaunay edges that flip_edge refused (it flips into self-folded triangles; it refuses
  // only what cannot be flipped at all): the metric at u is then left non-Delaunay.
  Index unflippable = 0;
  bool complete = true;  // false when the flip budget ran out (it should not: Penner)
};

// One flip of edge e as flip_edge makes it, by the halfedges that identify its quadrilateral
// a -> d -> b -> c before the flip: next = next(2e) (b -> c) and prev = prev(2e) (c -> a). Both
// keep their indices, so the log of flips alone replays the triangulation's history
// (edge_paths.hpp tracks the input's edges through it).
struct EdgeFlip {
  Index edge = kInvalidIndex;
  Index next = kInvalidIndex;
  Index prev = kInvalidIndex;
};

// Flips non-Delaunay edges of `mesh` (a queue of candidates, each re-checked when taken) until the
// metric at u is Delaunay, updating lambda by Ptolemy. Quadrilaterals within the relative
// tolerance of cyclic are left alone, so ties cannot make flips cycle. Every flip made is appended
// to `log` when given.
DelaunayFlips make_delaunay(HalfedgeMesh& mesh, EdgeData<double>& lambda, const Eigen::VectorXd& u,
                            double tolerance = 1e-12, std::vector<EdgeFlip>* log = nullptr,
                            FlipLength length = FlipLength::Ptolemy);

// The discrete conformal class of a piecewise flat surface, in Penner coordinates on its own
// triangulation T. Ptolemy flips of T at u = 0 would stay in T's class, which for a non-Delaunay
// T is not the surface's: Gillespie, Springborn and Crane 2021 define the class of a piecewise
// flat surface as that of its intrinsic Delaunay triangulation D, which geodesic flips reach
// without changing the surface. Undoing those flips in reverse order by Ptolemy expresses D's
// class on T's edges: lambda*, the Penner coordinates of the ideal geodesics of D's decorated
// ideal surface homotopic to T's edges (lambda* = lambda on every edge the flips never touched).
// A flow started from (T, lambda*) reaches the surface's class, and since every flip it makes is
// a Ptolemy flip, edge routes and the common refinement stay exact (common_refinement.hpp).
// Departure from GSC 2021: their map from the input is projective on D's triangles; here it is
// projective on the chord triangles of (T, lambda*), which differ from the input's own triangles
// next to the flipped edges (same vertices, same class, another interpolation between them).
struct DelaunayClass {
  EdgeData<double> log_lengths;  // lambda* on T's edges
  Index geodesic_flips = 0;      // flips from T to D (0 for an intrinsically Delaunay input)
  bool valid = true;             // false when a triangle of lambda is not Euclidean: log_lengths is lambda
};
DelaunayClass delaunay_class_log_lengths(const HalfedgeMesh& mesh, const EdgeData<double>& lambda,
                                         double tolerance = 1e-12);

// The same for Euclidean lengths, as the lengths e^{lambda*/2} of the chord triangles: what a
// flipping flow's result is discretely conformal to on T's edges (conformal_accuracy.hpp).
EdgeData<double> delaunay_class_lengths(const HalfedgeMesh& mesh, const EdgeData<double>& lengths);

}  // namespace erlangen
