// The uniformization metric of a surface given by its edge lengths: the background is chosen by
// the Euler characteristic (hyperbolic for chi < 0, flat for chi = 0), and a surface with boundary
// is replaced by its double cover (paper §4; Gu and Yau 2003) so that its boundary becomes
// geodesic. The flow is vertex_scaling_flow with intrinsic Delaunay flips by default, or
// circle_packing_flow (the paper's scheme), ricci_flow.hpp.
#pragma once

#include "erlangen/flow/common_refinement.hpp"
#include "erlangen/flow/conformal_accuracy.hpp"
#include "erlangen/flow/ricci_flow.hpp"
#include "erlangen/flow/straightened_metric.hpp"
#include "erlangen/mesh/surgery.hpp"

#include <optional>
#include <string>

namespace erlangen {

enum class ConformalScheme {
  CirclePacking,       // the paper's: radii with fixed intersection angles fitted to the input
  VertexScaling,       // discrete conformal equivalence, exact for the input, intrinsic Delaunay flips
  VertexScalingFixed,  // the same on the input's fixed triangulation (may fail: degenerate triangles)
};
// "circle-packing", "vertex-scaling", "vertex-scaling-fixed"
const char* conformal_scheme_name(ConformalScheme scheme);
// The inverse; throws InputError naming the unknown name.
ConformalScheme conformal_scheme_from_name(const std::string& name);

// What a metric's edge lengths are.
enum class MetricSource {
  Positions,  // the Euclidean lengths of the vertex positions' edges
  Lengths,    // an intrinsic metric, given as lengths (positions, if any, only place figures)
};
const char* metric_source_name(MetricSource source);  // "positions", "lengths"

struct UniformizationOptions {
  // The CLI's default too: exactly discretely conformal to the surface, always solvable.
  ConformalScheme scheme = ConformalScheme::VertexScaling;
  FlowOptions flow;
};

// How well the double's metric restricts to the original half.
struct DoubleCoverReport {
  int genus = 0;                           // of the double: 2g + b - 1
  Index original_faces = 0;                // faces [0, original_faces) of the double are the input
  double mirror_symmetry_error = 0;        // max relative difference of an edge's two copies
  double boundary_geodesic_curvature = 0;  // max |pi - angle sum| over the input's boundary vertices
};

struct Uniformization {
  Background background = Background::Hyperbolic;
  HalfedgeMesh mesh;               // the closed surface the flow ran on: the input or its double
  EdgeData<double> input_lengths;  // on `mesh`, divided by length_scale
  // The given lengths were divided by this power of two (normalizing_length_scale(): 1 unless
  // their median lies beyond 2^+-32), and every Euclidean length and area here is in its units.
  double length_scale = 1;
  int genus = 0;  // of `mesh`
  std::optional<DoubleCover> double_cover;
  std::optional<DoubleCoverReport> double_report;
  ConformalScheme scheme = ConformalScheme::VertexScaling;
  CirclePacking packing;       // circle-packing scheme only
  FlowResult flow;             // with flips, its lengths live on flow.triangulation
  ConformalAccuracy accuracy;  // of flow's metric against input_lengths, on `mesh`
  // With flips (a converged flow whose triangulation changed): the metric brought back to
  // `mesh`'s own edges by their geodesics (straightened_metric.hpp), and whether that is valid.
  std::optional<StraightenedMetric> straightened;
  // When the straightening is refused: the common refinement of `mesh` and flow.triangulation
  // with the final metric (common_refinement.hpp), on which the rest of the pipeline can run
  // instead (its `valid` says whether it may).
  std::optional<CommonRefinement> refinement;
  // The uniformization metric on `mesh`'s edges: flow.lengths on a fixed triangulation, the
  // straightened lengths after flips. Empty after flips when the flow did not converge or the
  // straightened input is no geodesic triangulation of the metric (straightened->reason); the
  // metric then lives on `refinement` only.
  EdgeData<double> mesh_lengths;
  // The same on the input's own edges (for a double, its original half).
  EdgeData<double> lengths_on_input;

  // Whether the metric lives on `refinement` only: a converged flow whose straightened input was
  // refused and whose common refinement is valid.
  bool uses_common_refinement() const;
  // Whether the structure pipelines can use the metric: a converged flow, and after flips a valid
  // straightening of `mesh`'s edges or (accepts_refinement) a valid common refinement. The reason
  // says why not; for a refused straightening it names the schemes that work on the input's own
  // triangulation.
  Outcome usable_metric(bool accepts_refinement = true) const;
};

// Background for a closed orientable surface with Euler characteristic chi.
Background uniformization_background(int euler_characteristic);

// Never returns an unconverged metric as converged: check `flow.status`.
Uniformization uniformize(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                          const UniformizationOptions& options = {});

}  // namespace erlangen
