// A hyperbolic metric polished to quadruple precision. A domain laid out to reach d from its
// centre turns a curvature residual K into a displacement of about K sinh(d): with double lengths
// the flow's metric keeps max |K| ~ 5e-15 (and the refined mesh's ~3e-14), which at d = 21 is a
// side mismatch of ~1e-6 whatever the layout's arithmetic: the metric itself, not its
// development, is then what the sides miss by. So the lengths are
// corrected in quadruple precision by Newton steps whose residual, the curvature, is evaluated
// in it (quad_triangle_geometry.hpp) and whose linear system is solved in double: the correction
// is ~1e-14 relative and needs only a few correct digits (iterative refinement).
//
// Departure from the flow: the correction is a hyperbolic vertex scaling of the flow's lengths
// (lambda = 2 ln sinh(l/2), lambda~ = lambda + w_i + w_j; vertex_scaling.hpp) whatever scheme
// produced them, so one routine serves circle packing, vertex scaling and straightened metrics
// alike. It moves the lengths by ~1e-14 relative, the flow's own accuracy, far below the
// discretization's conformal error, and makes one factorization of its own Hessian.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/core/quad.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"

#include <string>

namespace erlangen {

struct QuadPolishOptions {
  int max_steps = 3;
  double tolerance = 1e-26;  // stop once max |K| (radians) is below this
};

struct QuadPolishedMetric {
  EdgeData<Quad> lengths;           // hyperbolic, on the given mesh's edges
  bool converged = false;           // max |K| reached the tolerance
  std::string reason;               // when not
  int steps = 0;                    // Newton steps kept
  double max_curvature_before = 0;  // max |K| of the double lengths, evaluated in quadruple precision
  double max_curvature_after = 0;
  double max_relative_change = 0;  // max over edges of |l_quad - l_double| / l_double
  double seconds = 0;
  Outcome outcome() const;  // Ok when converged, or NotConverged with "quadruple-precision polish: REASON"
};

// K_v = 2 pi - angle sum (pi - angle sum at boundary vertices), in quadruple precision.
VertexData<Quad> hyperbolic_curvature(const HalfedgeMesh& mesh, const EdgeData<Quad>& lengths);

// Polishes hyperbolic `lengths` (a converged flow's, max |K| ~ 1e-14) to max |K| <= tolerance.
// Never reports an unconverged polish as converged: check `converged`.
QuadPolishedMetric polish_hyperbolic_metric(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                            const QuadPolishOptions& options = {});

}  // namespace erlangen
