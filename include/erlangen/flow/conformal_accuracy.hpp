// How far a uniformization metric is from discretely conformal to the input, measured the same way
// for every scheme: two metrics on one triangulation are discretely conformal (vertex scaling;
// Springborn, Schroder and Pinkall 2008) exactly when every interior edge has the same length
// cross ratio
//   c_ij = F(l_jk) F(l_il) / (F(l_ki) F(l_lj))   over the triangles ijk and jil,
// with F(l) = l (Euclidean), sinh(l/2) (hyperbolic), the invariant of lambda_ij + u_i + u_j. The
// circle-packing scheme changes the cross ratios (its fit and the clamped angles); vertex scaling
// keeps them to rounding on the edges whose two triangles survive the flips (with flips, those of
// the surface's class: the input's own cross ratios differ next to its non-Delaunay edges,
// intrinsic_delaunay.hpp). Edges in flipped
// regions have no counterpart in the final triangulation and are not compared (the common
// refinement, common_refinement.hpp, relates them to the input instead).
#pragma once

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

namespace erlangen {

struct ConformalAccuracy {
  // Over the compared edges: |ln(c_final / c_input)|.
  double max_log_cross_ratio_error = 0;
  double mean_log_cross_ratio_error = 0;
  Index compared_edges = 0;  // interior edges whose two triangles are the input's
  Index interior_edges = 0;
};

// `input_lengths` are Euclidean on `input`: its own lengths for a fixed triangulation, its
// intrinsic Delaunay class (delaunay_class_lengths) for a flow with flips, which runs in that class; `final_lengths` in
// `background` on `final_mesh`, which is `input` or a flipped copy of it (same edge indices, flip_edge keeps them).
ConformalAccuracy conformal_accuracy(const HalfedgeMesh& input, const EdgeData<double>& input_lengths,
                                     const HalfedgeMesh& final_mesh, const EdgeData<double>& final_lengths,
                                     Background background);

}  // namespace erlangen
