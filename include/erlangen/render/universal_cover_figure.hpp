// The figure of the universal cover's tiles in the Poincaré or the Klein disk (paper Fig. 2
// right, Fig. 1b): tiles coloured, the central domain light with its sides labelled.
#pragma once

#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/structure/universal_cover.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <vector>

namespace erlangen::render {

enum class DiskModel { Poincare, Klein };

// A hyperboloid point drawn in the model's unit disk.
Vec2 disk_point(const HyperboloidPoint& p, DiskModel model);

// The scene shows [-1.05, 1.05]^2 (the unit circle drawn) at 1000 x 1000 pixels.
Scene universal_cover_figure(const std::vector<CoverTile>& tiles, const FundamentalDomain& domain,
                             const HyperbolicLayout& layout, DiskModel model, const FuchsianGroup& group);

}  // namespace erlangen::render
