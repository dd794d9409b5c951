// The hyperbolic atlas of a closed hyperbolic surface and the real projective atlas it induces
// (paper §4.4, §5.3). Charts are sets of faces of the refined surface with coordinates on the
// hyperboloid, cut out of the universal cover around the laid-out fundamental domain, 2g + 2 of
// them:
//   - "interior": the faces touching vertices at least two edges from the cut (coordinates =
//     the layout);
//   - "side X" for each side pair X, X^-1 (X = a_i, b_i): the faces touching the vertices within
//     one edge of that seam and farther than base_radius from the base vertex, the part beyond the seam
//     carried across by the side map, so the chart straddles the seam;
//   - "base point": the faces touching the vertices within `base_radius` (>= 2) edges of the base
//     vertex, the 4g corner sectors carried round it by the group elements that close them up.
// Each vertex is a core vertex of some chart and a chart holds the faces touching its core
// (placed by walking across edges and seams), so every face lies in a chart and neighbouring
// charts overlap in whole faces. A face whose vertices would get a second position in a chart
// (the walk came round a loop of the surface) is left out of it; faces no chart holds then get
// extra "patch" charts, each one connected piece walked from an uncovered face (genus >= 3 needs
// them, see hyperbolic_atlas). The real projective atlas has the same charts in the Klein disk,
// homogeneous coordinates (x/t, y/t, 1), and the same Lorentz matrices as transitions (elements
// of SO+(2,1) in PGL(3,R)).
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/structure/group_word.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <string>
#include <vector>

namespace erlangen {

struct AtlasChart {
  std::string name;
  std::vector<Index> faces;                   // faces of the refined surface (= faces of the domain's disk)
  std::vector<GroupWord> face_words;          // per face: the placement, coordinates = origin^-1 eta(word) layout
  std::vector<Index> vertices;                // vertices of the refined surface, ascending
  std::vector<HyperboloidPoint> coordinates;  // per entry of `vertices`
  // Where the chart's coordinates are centred, in the layout's: the layout's frame of the first
  // halfedge of the chart's first face, and the identity for "interior" (which is the layout).
  // Charts other than "interior" lie far from the layout's centre (the base point's corners up to
  // 20 from it at genus 5), where double coordinates would keep only ~1e-16 e^(2d) (hyperboloid,
  // Klein) or ~1e-16 e^d (Poincaré) of hyperbolic accuracy; centred on themselves they keep ~1e-16
  // times their own extent.
  QuadFrame origin = QuadFrame::Identity();
  // Largest hyperbolic distance between the coordinates the chart gives one surface vertex from
  // two different copies of it in the domain (the side pairing's error; 0 without seams).
  double seam_mismatch = 0;
  // Smallest signed area of a face in the chart's Klein coordinates (straight triangles, the
  // same orientation as the geodesic ones); injective = positive for every face: the chart is
  // single-valued by construction (a face whose vertices would get a second position is left
  // out), so this makes it an orientation-preserving local homeomorphism onto its image.
  double min_signed_area = 0;
  bool injective = false;
};

// The map from chart `from`'s coordinates to chart `to`'s on one connected piece of their
// overlap (two charts may overlap in several pieces with different group elements).
struct AtlasTransition {
  int from = 0, to = 0;
  GroupWord word;
  // to.origin^-1 eta(word) from.origin: hyperboloid and homogeneous Klein coordinates. Computed
  // from the two charts' frames of one shared face (a product of two frames) and as a product of
  // generators (which cancels from ~e^(2 reach) per letter at genus >= 5); the one with the
  // smaller residual is kept (see atlas.cpp).
  Eigen::Matrix3d map;
  QuadFrame quad_map;  // the same in quadruple precision (what the residuals use)
  std::size_t shared_faces = 0;
  std::size_t shared_vertices = 0;  // the vertices of the shared faces, every one checked
  // Both on the charts' quadruple-precision coordinates (`coordinates` are their rounding):
  double residual = 0;        // max hyperbolic distance between map * z_from and z_to
  double klein_residual = 0;  // max Euclidean distance of the dehomogenized Klein points
};

struct HyperbolicAtlas {
  std::vector<AtlasChart> charts;
  std::vector<AtlasTransition> transitions;  // from < to
  bool covers_every_face = false;
  // The base-point chart's core: the vertices within this many edges of the base vertex (2, 4 or
  // 8: the smallest with which the 2g + 2 charts cover every face, see hyperbolic_atlas).
  int base_radius = 0;
  // Faces the 2g + 2 charts missed (at base_radius 8), and the "patch" charts appended for them.
  std::size_t uncovered_faces = 0;
  int patches = 0;
  bool all_injective = false;
  double max_transition_residual = 0;
  double max_klein_transition_residual = 0;
  bool word_placement = false;  // placed from a WordPlacement (hyperbolic_atlas)
  // The larger of the two transition residuals.
  double max_residual() const { return std::max(max_transition_residual, max_klein_transition_residual); }
  // Ok when every chart is injective, every face covered and max_residual() <= `max_residual`;
  // otherwise PrecisionLost with "the atlas lost precision: WHAT".
  Outcome outcome(double max_residual) const;
};

struct WordPlacement;  // word_group.hpp

// Precondition: `group` was computed from `domain` and `layout`. `placement`: when the layout
// and group came from word_group() (its WordGroup::placement), every chart is placed from the
// factored per-face elements and compact frames (each step across an edge or seam an O(1)
// product, w_f^-1 w_g or (w_f^-1 T.left)(T.right^-1 w_g), in SU(1,1)), "interior" re-centred
// on the placement's centre face too, and the transitions are checked in the same local
// factors: the layout's own frames keep only ~eps e^(2 reach) in their quotients, too little
// for a domain that needs the word path (its interior chart can fold).
HyperbolicAtlas hyperbolic_atlas(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                                 const FuchsianGroup& group, const WordPlacement* placement = nullptr);

// Homogeneous Klein coordinates (x/t, y/t, 1) of a hyperboloid point.
Eigen::Vector3d klein_homogeneous(const HyperboloidPoint& p);

}  // namespace erlangen
