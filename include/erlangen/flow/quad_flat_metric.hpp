// A flat metric's curvature evaluated in quadruple precision, and Newton steps that drive it to
// zero there (the Euclidean vertex-scaling scheme of vertex_scaling.hpp, u in quad).
//
// Why: the developing map of a flat metric closes up around a vertex only to its curvature K_v,
// and the mismatch this leaves is K_v times the distance from v, not relative to the edges it
// lands on. A conformal map to the sphere squeezes thin parts of a scan to edges 1e-11 of the
// layout's size, where the flow's double-precision residual (angle sums of 2 pi carry
// ~1e-15 each) is already ~1e-4 of the edges nearby. Evaluated in quad and polished there, the
// curvature drops to ~1e-30.
//
// The angles are not computed (software quad has no trig): each corner contributes the unit
// complex number cos + i sin of its angle, from the law of cosines and Heron's area, and the
// product around v is exp(i (2 pi - K_v)), whose argument near 1 double's atan2 reads to 1e-16 of
// K_v itself.
#pragma once

#include "erlangen/core/quad.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <vector>

namespace erlangen {

// K_v = 2 pi - angle sum at every vertex of the closed triangulation or disk `mesh` (boundary
// vertices: pi - angle sum), with edge lengths `length` per edge; every triangle must satisfy the
// triangle inequality.
VertexData<double> quad_curvature(const HalfedgeMesh& mesh, const EdgeData<Quad>& length);

struct QuadFlatMetricOptions {
  int max_steps = 3;
  // Stop once max |K| over the free vertices is at most this (radians): quad's rounding of an
  // angle sum of 2 pi is ~1e-33 per corner.
  double tolerance = 1e-28;
};

struct QuadFlatMetric {
  EdgeData<Quad> length;             // per edge: l_e e^{(w_i + w_j) / 2}
  double initial_max_curvature = 0;  // max |K| over the free vertices of the given metric, in quad
  double max_curvature = 0;          // the same after the steps
  double max_correction = 0;         // max |w_v|: how far the given metric was from flat
  int steps = 0;
};

// From the double lengths `lengths` of a metric that is flat to double rounding at every vertex
// but `fixed_vertices` (they keep w = 0: a Dirichlet condition), Newton steps on the quad
// curvature with the double Hessian of vertex_scaling.hpp at the given metric (its solve is
// exact to ~1e-16 relative, and each step multiplies the residual by about that). The lengths
// themselves are taken as exact: rounding them to double perturbs the metric's conformal class
// by 1e-16, far below what the flow resolves.
QuadFlatMetric polish_flat_metric_in_quad(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                          const std::vector<Index>& fixed_vertices,
                                          const QuadFlatMetricOptions& options = {});

}  // namespace erlangen
