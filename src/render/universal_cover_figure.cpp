#include "erlangen/render/universal_cover_figure.hpp"

#include <algorithm>
#include <complex>
#include <string>

namespace erlangen::render {

Vec2 disk_point(const HyperboloidPoint& p, DiskModel model) {
  if (model == DiskModel::Klein) return Vec2(p.x() / p.z(), p.y() / p.z());
  const std::complex<double> z = hyperboloid_to_poincare(p);
  return Vec2(z.real(), z.imag());
}

Scene universal_cover_figure(const std::vector<CoverTile>& tiles, const FundamentalDomain& domain,
                             const HyperbolicLayout& layout, DiskModel model, const FuchsianGroup& group) {
  Scene scene;
  scene.view = {-1.05, -1.05, 1.05, 1.05};
  scene.width = scene.height = 1000;
  const double pixel = (scene.view.x_max - scene.view.x_min) / scene.width;
  Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  std::size_t drawn = 0;
  for (std::size_t t = tiles.size(); t-- > 0;) {
    Polygon tile;
    Vec2 lo(2, 2), hi(-2, -2);
    for (const std::complex<double>& z : tiles[t].boundary) {
      // Klein: beta(z) = 2 z / (1 + |z|^2).
      const std::complex<double> w = model == DiskModel::Klein ? 2.0 * z / (1.0 + std::norm(z)) : z;
      const Vec2 q(w.real(), w.imag());
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      // Points within a quarter pixel of the last one kept add no ink: a 1M-face domain's
      // boundary has ~10^4 vertices per tile, most of them in tiles a few pixels wide.
      if (tile.points.empty() || (q - tile.points.back()).cwiseAbs().maxCoeff() >= pixel / 4) tile.points.push_back(q);
    }
    // A tile smaller than a pixel (e.g. with --min-tile-size 0) draws nothing but its outline's ink.
    if (t > 0 && (hi - lo).maxCoeff() < pixel) continue;
    tile.style = tile_style(t);
    scene.items.push_back(tile);
    ++drawn;
  }
  // Label the central domain's sides by their generator letters, leaving out a label that would
  // overprint one already placed: a far-reaching domain's sides crowd into its thin arms near the
  // circle, several sides to an arm.
  std::vector<Vec2> placed;
  for (const DomainSide& side : domain.sides) {
    const Index mid = domain.disk.tail(side.halfedges[side.halfedges.size() / 2]);
    Text label;
    label.position = disk_point(layout.hyperboloid[mid], model) * 0.9;
    if (std::any_of(placed.begin(), placed.end(), [&](const Vec2& p) { return (p - label.position).norm() < 0.06; }))
      continue;
    placed.push_back(label.position);
    label.text = side.label;
    label.size = 16;
    label.anchor = TextAnchor::Middle;
    label.baseline = TextBaseline::Middle;
    label.bold = true;
    scene.items.push_back(label);
  }
  Text title;
  title.position = {-1.03, 1.0};
  title.text = std::string(model == DiskModel::Klein ? "Klein" : "Poincaré") + " disk: " + std::to_string(drawn) +
               " tiles of the universal cover, genus " + std::to_string(group.generators.size() / 2);
  title.size = 18;
  scene.items.push_back(title);
  return scene;
}

}  // namespace erlangen::render
