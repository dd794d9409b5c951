// The uniformization metric of a flipping flow brought back to the input triangulation: each
// input edge gets the length of the geodesic in its homotopy class rel endpoints (edge_paths.hpp),
// the input's vertices being exactly where they were. When these geodesics form a geodesic
// triangulation of the final metric (no face folded over), the input with these lengths is that
// same flat or hyperbolic metric, and the rest of the pipeline (basis, layout, group, atlases)
// runs on the input's faces as for a fixed-triangulation flow. This is checked, never assumed:
// every input face must be a positively oriented geodesic triangle (developed along its edges'
// paths) satisfying the triangle inequality, and every vertex's angle sum be 2 pi.
// Where it fails, the input's faces are not straight in the final metric and only the common
// refinement of the input and the final triangulation describes them (common_refinement.hpp):
// these lengths are then reported unusable.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/flow/edge_paths.hpp"

#include <string>
#include <vector>

namespace erlangen {

struct StraightenedMetric {
  EdgeData<double> lengths;        // on the input's edges
  Index flips = 0;                 // flips replayed
  Index moved_edges = 0;           // input edges whose path is no longer the edge itself
  Index longest_path = 0;          // most final-triangulation edges on one input edge's path
  double max_curvature_error = 0;  // max |K| (radians) of the input with `lengths`
  double area = 0;                 // of the input's triangles with `lengths`
  // Input faces whose geodesic triangle is folded over (negatively oriented in the developed
  // plane) or violates the triangle inequality.
  std::vector<Index> invalid_faces;
  bool valid = false;  // no invalid face and max |K| <= the tolerance
  std::string reason;  // why not, when not valid
  double tracking_seconds = 0, straightening_seconds = 0;
  Outcome outcome() const;  // Ok when valid, or Failed with REASON
};

// `input`: the triangulation the flow started from; `triangulation` and `lengths`: its final
// one and metric (flat or hyperbolic, zero curvature), reached by `flips`. Valid when
// max |K| <= curvature_tolerance * 2 pi.
StraightenedMetric straighten_input_edges(const HalfedgeMesh& input, const HalfedgeMesh& triangulation,
                                          const EdgeData<double>& lengths, Background background,
                                          const std::vector<EdgeFlip>& flips, double curvature_tolerance = 1e-10);

}  // namespace erlangen
