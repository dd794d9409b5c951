#include "erlangen/render/geodesic_domain_figure.hpp"

#include "erlangen/hyperbolic/poincare.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace erlangen::render {

Scene geodesic_domain_figure(const UniversalCover& cover, const GeodesicDomain& domain, const FuchsianGroup& group) {
  const std::vector<CoverTile>& tiles = cover.tiles;
  Scene scene;
  scene.view = {-1.05, -1.05, 1.05, 1.05};
  scene.width = scene.height = 1000;
  Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  const std::size_t n = cover.corners.size();
  const double pixel = (scene.view.x_max - scene.view.x_min) / scene.width;
  auto corner = [&](std::size_t t, std::size_t k) -> hyperbolic::PoincarePoint {
    // A far tile's corner may lie within 1e-16 of the circle and round onto it; pulled in by a
    // sub-pixel 1e-12 the arcs through it stay finite.
    const std::complex<double> z = tiles[t].boundary[cover.corners[k % n]];
    return hyperbolic::PoincarePoint(std::abs(z) < 1 - 1e-12 ? z : z * ((1 - 1e-12) / std::abs(z)));
  };
  // Samples uniform in hyperbolic length near the centre; towards the circle (where that
  // crowds them at the ends and its Möbius maps divide by 1 - |z|^2) uniform along the circle arc.
  auto arc_points = [](const hyperbolic::PoincarePoint& p,
                       const hyperbolic::PoincarePoint& q) -> std::vector<std::complex<double>> {
    // Corners within 1e-6 (a two-thousandth of a pixel) are joined by their chord: the circle
    // through two nearby points at the rim (radius ~ their distance) is not defined in double,
    // sqrt(|c|^2 - 1) cancels to noise or below 0.
    if (std::abs(p.z - q.z) < 1e-6) return {p.z, q.z};
    const hyperbolic::GeodesicArc arc = hyperbolic::geodesic_arc(p, q);
    if (!arc.geodesic.is_diameter && !std::isfinite(arc.geodesic.radius)) return {p.z, q.z};
    if (std::max(std::abs(p.z), std::abs(q.z)) < 0.999) return arc.polyline(32);
    std::vector<std::complex<double>> points;
    for (int i = 0; i <= 32; ++i) points.push_back(arc.euclidean_point(i / 32.0));
    return points;
  };
  for (std::size_t t = tiles.size(); t-- > 0;) {
    // A filled region bounded by arcs: each geodesic side sampled finely enough (32 pieces,
    // uniform in hyperbolic length) that the chords are below a pixel even for the central tile.
    Polygon tile;
    for (std::size_t k = 0; k < n; ++k) {
      const hyperbolic::PoincarePoint p = corner(t, k), q = corner(t, k + 1);
      const std::vector<std::complex<double>> arc = arc_points(p, q);
      for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
        // As universal_cover_figure: points within a quarter pixel of the last one kept add no ink.
        const Vec2 point(arc[i].real(), arc[i].imag());
        if (tile.points.empty() || (point - tile.points.back()).cwiseAbs().maxCoeff() >= pixel / 4)
          tile.points.push_back(point);
      }
    }
    tile.style = tile_style(t);
    scene.items.push_back(tile);
  }
  for (std::size_t k = 0; k < n; ++k) {
    Circle dot;
    const std::complex<double> z = corner(0, k).z;
    dot.center = Vec2(z.real(), z.imag());
    dot.radius = 0.008;
    dot.style.filled = true;
    dot.style.fill = {200, 30, 30};
    dot.style.stroke_width = 0;
    scene.items.emplace_back(std::move(dot));
  }
  std::vector<Vec2> placed;
  // Each side of the central domain labelled at its hyperbolic midpoint, pulled towards the
  // centre so the label sits inside.
  for (std::size_t k = 0; k < n; ++k) {
    const hyperbolic::PoincarePoint p = corner(0, k), q = corner(0, k + 1);
    const std::vector<std::complex<double>> side = arc_points(p, q);
    const std::complex<double> mid = side.size() == 2 ? (side[0] + side[1]) / 2.0 : side[side.size() / 2];
    const Vec2 at = Vec2(mid.real(), mid.imag()) * 0.88;
    // As universal_cover_figure: a label that would overprint one already placed is left out
    // (a far-reaching domain's corners crowd into its arms).
    if (std::any_of(placed.begin(), placed.end(), [&](const Vec2& l) { return (l - at).norm() < 0.06; })) continue;
    placed.push_back(at);
    Text label;
    label.position = at;
    label.text = domain.labels[k];
    label.size = 16;
    label.anchor = TextAnchor::Middle;
    label.baseline = TextBaseline::Middle;
    label.bold = true;
    scene.items.emplace_back(std::move(label));
  }
  Text title;
  title.position = {-1.03, 1.0};
  title.text = "Geodesic fundamental domain (" + std::to_string(n) + "-gon) and " + std::to_string(tiles.size()) +
               " tiles, genus " + std::to_string(group.generators.size() / 2);
  title.size = 18;
  scene.items.push_back(title);
  return scene;
}

}  // namespace erlangen::render
