// The Fuchsian group of a far-reaching canonical domain without developing it.
//
// A canonical domain of high genus is long and thin (reach ~30 at genus 12), and developing it
// face by face costs ~eps e^(2 reach) even in quadruple precision, above the 1e-9 side target.
// The group needs no such development. The surface cut along a short loop system (the greedy homotopy
// basis through a central vertex, homotopy_basis.hpp) is a compact disk reaching about the
// surface's diameter; it is laid out in quadruple precision, and crossing its cut is one of a few
// precise SU(1,1) maps. Every face of the canonical domain is then (a word in those maps) ·
// (its place in the compact layout), the words read off a breadth-first walk of the canonical
// domain from its most central face, and each side map of the canonical domain is
// T_X = w(face of X) · crossing · w(face of X^-1)^-1 (fuchsian_group.hpp: T_X carries side X^-1
// onto X). The words are multiplied as SU(1,1) matrices in quadruple precision: their entries
// grow like e^(d / 2) at distance d, so a product that cancels back to O(1) keeps ~eps e^d
// (Lorentz matrices, quadratic in them, keep only eps e^(2d)).
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <optional>
#include <string>
#include <vector>

namespace erlangen {

struct QuadComplex {
  Quad re = 0, im = 0;
};

// [[a, b], [conj b, conj a]] with |a|^2 - |b|^2 = 1, acting on the Poincaré disk as
// z -> (a z + b) / (conj b z + conj a).
struct QuadSu11 {
  QuadComplex a{1, 0}, b{0, 0};
};

QuadSu11 operator*(const QuadSu11& x, const QuadSu11& y);
QuadSu11 inverse(const QuadSu11& x);
// The lift of a Lorentz matrix in SO+(2,1) (su11_lift's formulas, here kept in quad; Re a >= 0),
// and back (klein.hpp's matrix).
QuadSu11 su11_from_lorentz(const QuadFrame& m);
QuadFrame lorentz_from_su11(const QuadSu11& x);
// How far x moves the origin and the points at distance 0.5 on the two axes (max hyperbolic
// distance): 0 for the identity (either sign of the lift).
double displacement(const QuadSu11& x);

// Where the word path puts each face of the canonical domain, in factors that are each O(1) or
// one word's element: the canonical frame of halfedge x is lorentz(face_element[face x] .
// su11(compact_frame[x])), but a product of two such frames far out cancels from e^(2 reach)
// (Lorentz) where w_f^-1 w_g in SU(1,1) cancels from e^(reach) only. The atlas places its charts
// from these (hyperbolic_atlas).
struct WordPlacement {
  std::vector<QuadSu11> face_element;    // per face of the canonical domain
  std::vector<QuadFrame> compact_frame;  // per halfedge of the canonical domain (zero on the boundary)
  // Per side of the canonical domain, T_X = side_left[X] . side_right[X]^-1, each factor one
  // face's element (times a crossing): w_f^-1 T w_g is formed as (w_f^-1 left)(right^-1 w_g).
  std::vector<QuadSu11> side_left, side_right;
  Index centre_face = 0;  // the face the placement is centred on (its element's image of the origin)
};

struct WordGroupOptions {
  std::optional<Index> compact_base_vertex;  // of the surface; none: default_base_vertex()
  bool layout = true;                        // also place the canonical domain (canonical_layout)
};

struct WordGroup {
  bool ok = false;
  std::string reason;       // when not
  Outcome outcome() const;  // Ok, or Failed with "word group: REASON"
  Index compact_base_vertex = kInvalidIndex;
  double compact_reach = 0;  // the compact domain's largest distance from its centre
  int compact_faces = 0;
  int crossing_runs = 0;             // maximal runs of the compact cut (each with its partner)
  double max_crossing_mismatch = 0;  // how well each run's one map glues all its edges
  double max_word_length = 0;        // longest word (crossings) of a canonical domain face
  double canonical_reach = 0;  // the canonical domain's reach from its centre of mass, as placed (there at the origin)
  // Per face of the canonical domain (= of the surface): its word's matrix, carrying the
  // compact layout's copy of the face to the canonical domain's.
  std::vector<QuadSu11> face_element;
  // Per side of the canonical domain (its order), T_X as SU(1,1).
  std::vector<QuadSu11> side_maps;
  // The group in fuchsian_group()'s form: names, generators (eta(a_i) = T_{a_i^-1},
  // eta(b_i) = T_{b_i}), quad_generators, side_maps, max_side_mismatch (measured in the frame
  // of each glued pair) and relation_residual (the canonical word in SU(1,1), at the corners).
  // factored_side_maps holds {T_X, identity}.
  FuchsianGroup group;
  // The canonical domain placed face by face as (word) . (compact frame), in the coordinates of
  // the side maps; hyperboloid/poincare rounded to double (fine for figures, not for far
  // comparisons: compare frames). Its max_relative_edge_error is the compact layout's.
  HyperbolicLayout canonical_layout;
  WordPlacement placement;  // the same placement, factored (with `layout`)
  double seconds = 0;
};

// `surface`: the refined mesh the canonical basis lives on (CanonicalBasis::refined.mesh) with
// its hyperbolic lengths in quadruple precision (a polished metric: a curvature residual K moves
// the group at reach d by ~K e^d); `domain`: fundamental_domain() of the basis on it.
WordGroup word_group(const HalfedgeMesh& surface, const EdgeData<Quad>& lengths, const FundamentalDomain& domain,
                     const WordGroupOptions& options = {});

}  // namespace erlangen
