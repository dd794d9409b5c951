// The geodesic fundamental domain and its tiling in the Poincaré disk (paper Fig. 1 right,
// Figs. 7-8): each tile the 4g-gon with circle-arc sides orthogonal to the unit circle.
#pragma once

#include "erlangen/render/canvas.hpp"
#include "erlangen/structure/geodesic_domain.hpp"
#include "erlangen/structure/universal_cover.hpp"

#include <vector>

namespace erlangen::render {

// The scene shows [-1.05, 1.05]^2 (the unit circle drawn) at 1000 x 1000 pixels; the cover's
// tiles[0] is the central domain, drawn light with its corners marked. Each tile's corners are
// the cover's precise images of the base point's lifts (tile boundary at cover.corners), not the
// double corners carried by a double matrix, which far out keep nothing.
Scene geodesic_domain_figure(const UniversalCover& cover, const GeodesicDomain& domain, const FuchsianGroup& group);

}  // namespace erlangen::render
