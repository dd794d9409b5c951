// A finite portion of the universal cover of a closed hyperbolic surface (paper §4.3, Fig. 2
// right, Fig. 1b): images of the fundamental domain under elements of its Fuchsian group,
// enumerated by word length in the generators and pruned where they shrink below a drawn size.
//
// A far-reaching domain (reach d from its centre, generators moving the centre by up to ~2d) is
// long and thin and reaches to within e^-d of the circle; its neighbours' centres lie past any
// drawn radius although their sides run through the middle of the picture. So a tile is kept by
// its drawn size, not by where it sends the domain's centre, and its vertices are placed as
// (element . the vertex's frame) multiplied in quadruple-precision SU(1,1): a double Lorentz
// product with the domain's far vertices (entries ~e^d) would keep nothing.
#pragma once

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/structure/group_word.hpp"
#include "erlangen/structure/word_group.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace erlangen {

// The domain's image under a group element.
struct CoverTile {
  QuadSu11 element;  // the group element, as computed (quadruple precision)
  // The same as a Lorentz matrix rounded to double: right for points near the centre only
  // (its entries reach e^d for an element moving the centre by d).
  Eigen::Matrix3d map;
  // The freely reduced word of the element in group_word.hpp's convention: element = eta(word),
  // the first letter acting first, so the letter that led from a tile of the previous layer to
  // this one comes first (word_string() prints it).
  GroupWord word;
  int layer = 0;  // word length
  // The tile's boundary, boundary_cycle(domain)'s vertices carried by the element, in the
  // Poincaré disk (accurate to ~1e-12 in the disk wherever they are drawn).
  std::vector<std::complex<double>> boundary;
};

struct CoverOptions {
  int layers = 3;  // word length
  // Tiles whose drawn size (the larger side of their bounding box in the Poincaré disk, whose
  // radius is 1, over the corners and every 32nd boundary vertex) is below this are neither
  // drawn nor extended by further letters.
  double min_tile_size = 0.01;
};

struct UniversalCover {
  std::vector<CoverTile> tiles;  // tiles[0] is the domain itself
  // Where corner k (the start of side k, a lift of the base point) sits in every tile's boundary.
  std::vector<std::size_t> corners;
  int candidates = 0;  // distinct reduced words examined
  // Pairs of kept tiles adjacent across a side (tile t and tile t . eta(letter)), and the largest
  // distance in the disk between the two copies of a vertex of their shared side.
  int shared_sides = 0;
  double max_shared_side_mismatch = 0;
  std::string placement;  // "words" (the word group's factored placement) or "layout"
  double seconds = 0;
};

// `placement`: the word group's factored per-face elements when the layout came from them (then
// the vertices are placed from those), else null (the layout's quadruple-precision frames).
UniversalCover universal_cover(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                               const FuchsianGroup& group, const WordPlacement* placement,
                               const CoverOptions& options = {});

}  // namespace erlangen
