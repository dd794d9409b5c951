// A finite portion of the universal cover of a closed hyperbolic surface (paper §4.3, Fig. 2
// right): images of the fundamental domain under elements of its Fuchsian group.
#pragma once

#include "erlangen/structure/fuchsian_group.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace erlangen {

// The domain's image under a group element.
struct CoverTile {
  Eigen::Matrix3d map;  // Lorentz matrix acting on the domain's hyperboloid points
  // The generator letters, e.g. "a1 b2^-1": map = eta(first) * eta(second) * ... as matrices
  // (the left-to-right product, not the paper's word convention).
  std::string word;
  int layer = 0;        // word length
};

// Group elements of word length <= layers whose tile is not too small (its image of the domain's
// centre stays within `max_radius` of the Poincaré disk's centre), distinct by where they send the
// centre; tiles[0] is the domain itself.
std::vector<CoverTile> cover_tiles(const FuchsianGroup& group, int layers, double max_radius);

}  // namespace erlangen
