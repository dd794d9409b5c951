// Discrete variational Ricci flow (Jin, Luo and Gu, "Computing surface hyperbolic structure and
// real projective structure", §3; Chow and Luo 2003) on a family of conformal metrics
// (conformal_problem.hpp): u changes until every vertex curvature is zero. The curvature K is the
// gradient of a convex energy (strictly, up to the global scale in the Euclidean case), so the
// flow du/dt = -K (paper eq. 5) is gradient descent and Newton's method finds the same unique
// minimizer quadratically.
//
// Newton's steps use a line search that keeps every triangle valid and the energy decreasing. The
// energy itself, f(u) = integral of K . du (paper §3.3), is evaluated as a path integral along
// each step with Gauss-Legendre quadrature rather than through Lobachevsky functions; K is smooth
// along the segment, so the two-point rule is accurate far below the acceptance thresholds.
#pragma once

#include "erlangen/flow/circle_packing.hpp"
#include "erlangen/flow/vertex_scaling.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "erlangen/core/status.hpp"

#include "erlangen/linalg/sparse_cholesky.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace erlangen {

enum class FlowMethod { Newton, Gradient };
const char* flow_method_name(FlowMethod method);  // "newton", "gradient"

enum class FlowStatus {
  Converged,
  MaxIterations,        // the iteration limit was reached first
  TimeLimit,            // the time limit was reached first
  LineSearchFailed,     // no step along the search direction decreased the energy
  NotPositiveDefinite,  // the Newton system could not be factorized
  NoSolution,           // no metric of this background exists on this surface (Gauss-Bonnet)
};
const char* flow_status_name(FlowStatus status);

// One row of the convergence history.
struct FlowIterate {
  int iteration = 0;
  double max_curvature_error = 0;  // max_i |K_i|, radians
  double energy = 0;               // f(u) - f(u_0)
  double step = 0;                 // accepted step length t (Newton: fraction of the full step)
  double seconds = 0;              // since the start of the flow
};

struct FlowOptions {
  FlowMethod method = FlowMethod::Newton;
  // Converged when max_i |K_i| <= tolerance * 2 pi.
  double tolerance = 1e-10;
  // 0 means the method's default: 100 Newton steps, 200000 gradient steps.
  int max_iterations = 0;
  // Wall-clock limit in seconds; 0 means none.
  double max_seconds = 0;
  // Gradient descent's time step; 0 means 1 / (Gershgorin bound of the Hessian's largest
  // eigenvalue at the start), which keeps explicit Euler stable.
  double gradient_step = 0;
  // Newton steps taken after convergence, each kept only when it lowers max |K|: they bring the
  // curvature from the tolerance down to rounding level at the cost of one factorization, which
  // the layout needs (the residual curvature accumulates in the developing map).
  int polish_steps = 1;
  // Newton's linear systems after the first: conjugate gradients preconditioned by the last
  // factorization, up to this many iterations, before a new factorization is made (inexact
  // Newton, see ricci_flow.cpp). 0: factorize at every step (plain Newton, as in the paper).
  int reuse_cg_iterations = 8;
  // Newton's fill-reducing ordering. AMD: the inexact Newton factorizes two or three times, and
  // METIS's analysis (which FillOrdering::Best adds on large meshes) costs more than its smaller
  // fill saves in so few factorizations (BENCHMARKS.md, the structure table).
  FillOrdering fill_ordering = FillOrdering::Amd;
  // Newton: stop with LineSearchFailed after `blocked_step_limit` consecutive steps shorter than
  // `blocked_step_fraction` of the full Newton step, or (when `blocked_cut_fraction` > 0) that the
  // line search cut below that fraction of their first trial (the full step capped where the
  // energy is not convex everywhere): on a fixed triangulation, a triangle about to degenerate in
  // the step's direction. A caller with a fallback (the map to the sphere's flipping flow) gives
  // up sooner.
  int blocked_step_limit = 8;
  double blocked_step_fraction = 1e-4;
  double blocked_cut_fraction = 0;
  // Dirichlet boundary condition: these vertices keep their initial u and only the others are
  // driven to zero curvature (the energy stays strictly convex in the free variables, so no
  // vertex is pinned and no Gauss-Bonnet condition applies). Used by the map to the sphere,
  // which solves for a flat metric on a punctured sphere (spherical_uniformization.hpp).
  std::vector<Index> fixed_vertices;
  // Called after every iteration (progress display).
  std::function<void(const FlowIterate&)> on_iteration;
  // Called after every iteration with the problem (its triangulation adapted to u) and u: a test
  // hook, e.g. to check that the Delaunay condition holds after every accepted step.
  std::function<void(const ConformalMetricProblem&, const Eigen::VectorXd&)> on_state;
};

// Where a flow's wall time went (Newton), in seconds; the rest of FlowResult::seconds is vector
// arithmetic, validity checks and bookkeeping. `triangulation` is the Delaunay scans and flips
// of a flipping problem (timed apart from the evaluation that triggered them).
struct FlowTimings {
  double triangulation = 0;
  double curvature = 0;          // curvature and energy-slope evaluations
  double hessian = 0;            // assembly
  double symbolic_analysis = 0;  // fill-reducing ordering and supernodal structure
  double numeric_factorization = 0;
  double solves = 0;  // triangular solves and preconditioned conjugate gradients
  FlowTimings& operator+=(const FlowTimings& o) {
    triangulation += o.triangulation, curvature += o.curvature, hessian += o.hessian;
    symbolic_analysis += o.symbolic_analysis, numeric_factorization += o.numeric_factorization, solves += o.solves;
    return *this;
  }
};

struct FlowResult {
  FlowStatus status = FlowStatus::MaxIterations;
  std::string reason;  // human-readable: why it stopped
  Background background = Background::Hyperbolic;
  FlowMethod method = FlowMethod::Newton;
  VertexData<double> u;
  VertexData<double> radius;
  EdgeData<double> lengths;      // the uniformization metric
  VertexData<double> curvature;  // at the final iterate (also at fixed vertices)
  std::vector<FlowIterate> history;
  double max_curvature_error = 0;  // over the free vertices
  double total_area = 0;           // in the background's geometry
  double seconds = 0;
  int iterations = 0;
  std::string linear_solver;  // Newton: the Cholesky backend
  // Vertex scaling with intrinsic Delaunay flips: the flips made, and the triangulation `lengths`
  // and `curvature` live on when it differs from the input's (edge indices kept, connectivity not).
  Index flips = 0;
  // The geodesic flips that take the input to its intrinsic Delaunay triangulation, which fix the
  // surface's conformal class before the flow (intrinsic_delaunay.hpp); the flow's first flips
  // make them again, by Ptolemy, in that class.
  Index input_delaunay_flips = 0;
  std::optional<HalfedgeMesh> triangulation;
  // Those flips in order, from the input to `triangulation` (edge_paths.hpp replays them).
  std::vector<EdgeFlip> flip_log;
  // Symbolic analyses of the Hessian's pattern (Newton): 1 on a fixed triangulation, one more
  // each time flips changed the pattern.
  int symbolic_analyses = 0;
  // Newton: numeric factorizations of the Hessian, and the conjugate-gradient iterations that
  // reused one instead (FlowOptions::reuse_cg_iterations).
  int factorizations = 0;
  int cg_iterations = 0;
  FlowTimings timings;
  bool converged() const { return status == FlowStatus::Converged; }
  // Ok when converged; otherwise "the flow did not converge (STATUS): REASON" (NoSolution for
  // FlowStatus::NoSolution, NotConverged for the rest).
  Outcome outcome() const;
};

// Runs the flow of `problem` from `initial_u` to zero curvature. Never returns an unconverged
// metric as converged: check `status`. Non-const: a problem may flip its triangulation.
FlowResult ricci_flow(ConformalMetricProblem& problem, const Eigen::VectorXd& initial_u, const FlowOptions& options);

// The circle-packing scheme (paper §3): from `initial_u` (empty: circle_packing_initial_u).
FlowResult circle_packing_flow(const HalfedgeMesh& mesh, const CirclePacking& packing, Background background,
                               const FlowOptions& options, const Eigen::VectorXd& initial_u = {});

// The vertex-scaling scheme (vertex_scaling.hpp) from the Euclidean input lengths, with intrinsic
// Delaunay flips unless `delaunay_flips` is false (the fixed triangulation, for comparison).
FlowResult vertex_scaling_flow(const HalfedgeMesh& mesh, const EdgeData<double>& euclidean_lengths,
                               Background background, const FlowOptions& options, bool delaunay_flips = true);

}  // namespace erlangen
