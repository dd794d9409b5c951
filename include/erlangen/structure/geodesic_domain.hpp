// The geodesic fundamental domain (paper Fig. 1 right, Figs. 7-8): the hyperbolic 4g-gon whose
// vertices are the lifts of the base point (the laid-out domain's corners) and whose sides are
// the geodesics between consecutive corners. The side maps pair its sides as they pair the
// domain's, so it is a fundamental domain of the same group.
#pragma once

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <string>
#include <vector>

namespace erlangen {

struct GeodesicDomain {
  std::vector<HyperboloidPoint> corners;  // 4g, counter-clockwise; corner k starts side k
  std::vector<std::string> labels;        // per side: the domain side's label
  std::vector<double> interior_angles;    // per corner, in (0, 2π)
  // Gauss-Bonnet for a geodesic polygon: (4g - 2)π - Σ angles; 4π(g - 1) when the corners'
  // angles close up to 2π around the base point.
  double area = 0;
  // max over sides of the hyperbolic distance between the side's endpoints and the partner
  // side's endpoints mapped by the side's generator word (side_map_word).
  double max_side_mismatch = 0;
};

struct WordPlacement;  // word_group.hpp

// Precondition: `group` was computed from `domain` and `layout` (fuchsian_group(), one factored
// side map per side, or word_group() with its `placement`). Both ways measure on quadruple-
// precision frames, never on the layout's double corners, which keep only ~eps e^(2 reach) of
// hyperbolic accuracy (nothing beyond reach ~18):
//   - without `placement`, corner j is seen from corner k as C_k^-1 C_j in the layout's frames and
//     the side maps are applied factored; this keeps ~eps_quad e^(2 reach), like the group's own
//     side mismatch;
//   - with `placement` (the word path's, word_group.hpp), the corners' factored SU(1,1) frames,
//     corner k seen from corner j as (w_j k_j)^-1 (w_k k_k), for reaches beyond that.
// `corners` stay the layout's (double) points, for figures.
GeodesicDomain geodesic_domain(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                               const FuchsianGroup& group, const WordPlacement* placement = nullptr);

}  // namespace erlangen
