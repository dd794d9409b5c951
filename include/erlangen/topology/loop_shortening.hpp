// Shortening a canonical basis in another metric than the one it was built in, e.g. the
// hyperbolic uniformization metric after the flow. canonical_basis() shortens its loops in the
// input's Euclidean metric; in the hyperbolic metric those loops can still be far from shortest
// (the conformal factor varies by orders of magnitude over a chain of handles), and long loops
// make a fundamental domain that reaches far into the hyperbolic plane, where the layout and the
// group lose digits (about eps e^(2d) at distance d). The same move as the builder's final pass
// is used: the other 2g - 1 loops leave an annulus that the loop crosses from a corner on one
// boundary to a corner on the other, and any simple path between those corners gives the same
// polygonal schema, so the shortest such path may replace the loop. Alternating over the two
// loops of a handle removes twists (Euclid's algorithm on the pair). No edge is split: the paths
// run on the refined mesh as it is, so a metric computed on it stays valid.
#pragma once

#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/topology/canonical_basis.hpp"

#include <vector>

namespace erlangen {

struct LoopShorteningOptions {
  int max_passes = 8;  // rounds over all 2g loops; stops earlier when a round shortens none
};

struct LoopShortening {
  // The loops, each replaced when a shorter path was found, in basis order and direction.
  // SurfaceLoop::length stays in the basis' own metric (refined.lengths).
  std::vector<SurfaceLoop> loops;
  int replaced = 0;  // loop replacements accepted over all passes
  int passes = 0;
  // Sum of the loop lengths in the given metric, before and after.
  double total_length_before = 0;
  double total_length_after = 0;
  // False when the shortened system failed the independent checks (basis_check.hpp); `loops`
  // then holds the basis' own loops unchanged.
  bool verified = true;
};

// `lengths`: a metric on basis.refined.mesh (positive edge lengths). Precondition: basis.status == Ok.
LoopShortening shorten_loops(const CanonicalBasis& basis, const EdgeData<double>& lengths,
                             const LoopShorteningOptions& options = {});

}  // namespace erlangen
