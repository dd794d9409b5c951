// The cover figures with tiles at the circle (structure/universal_cover.hpp): a far tile's
// corners lie within 1e-16 of it, round onto it, and sit closer to each other than the orthogonal
// circle through them can be computed in double; the figures must still be finite (boot.obj's
// geodesic figure, drawn from such corners of its central domain, wrote NaN label positions).
#include "erlangen/render/geodesic_domain_figure.hpp"
#include "erlangen/render/universal_cover_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace erlangen {
namespace {

UniversalCover cover_with_a_tile_at_the_circle() {
  UniversalCover cover;
  cover.corners = {0, 1, 2, 3, 4, 5, 6, 7};
  CoverTile centre, far;
  for (int k = 0; k < 8; ++k) {
    // The central tile with an arm: its corners 4-7 at the circle 1e-9 apart (boot.obj's arms).
    centre.boundary.push_back(k < 4 ? std::polar(0.6, k * std::numbers::pi / 4)
                                    : std::polar(1 - 1e-15, 2.0 + 1e-9 * k));
    // A tile at the circle: its corners 1e-9 apart along it, at 1 - 1e-17 (rounding to 1) and
    // 1 - 1e-13; one side spanning a right angle (an arc across the picture).
    far.boundary.push_back(
        std::polar(k % 2 ? 1 - 1e-17 : 1 - 1e-13, k < 7 ? 0.3 + 1e-9 * k : 0.3 + std::numbers::pi / 2));
  }
  cover.tiles = {centre, far};
  return cover;
}

TEST(UniversalCoverFigure, TilesAtTheCircleDrawFinitely) {
  const UniversalCover cover = cover_with_a_tile_at_the_circle();
  FuchsianGroup group;
  group.generators.assign(4, Eigen::Matrix3d::Identity());
  GeodesicDomain geodesic;
  geodesic.labels = {"a1", "b1", "a1^-1", "b1^-1", "a2", "b2", "a2^-1", "b2^-1"};
  const render::Scene straight = render::geodesic_domain_figure(cover, geodesic, group);
  EXPECT_NO_THROW(render::to_svg(straight));
  const FundamentalDomain domain;  // no sides: no labels
  const HyperbolicLayout layout;
  for (render::DiskModel model : {render::DiskModel::Poincare, render::DiskModel::Klein}) {
    const render::Scene scene = render::universal_cover_figure(cover.tiles, domain, layout, model, group);
    EXPECT_NO_THROW(render::to_svg(scene));
    // Both tiles drawn (the far one spans a right angle of the circle); its seven corners
    // within 1e-8 of each other are one point of the outline.
    std::size_t polygons = 0, far_points = 0;
    for (const render::Item& item : scene.items)
      if (const auto* polygon = std::get_if<render::Polygon>(&item)) {
        if (++polygons == 1) far_points = polygon->points.size();
      }
    EXPECT_EQ(polygons, 2u);
    EXPECT_EQ(far_points, 2u);
  }
}

}  // namespace
}  // namespace erlangen
