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
                            double tolerance = 1e-12, std::vector<EdgeFlip>* log = nullptr);

}  // namespace erlangen
