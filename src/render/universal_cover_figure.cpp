#include "erlangen/render/universal_cover_figure.hpp"

#include <string>

namespace erlangen::render {

namespace {


}  // namespace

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
  Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  const std::vector<Index> cycle = boundary_cycle(domain);
  for (std::size_t t = tiles.size(); t-- > 0;) {
    Polygon tile;
    for (Index v : cycle) tile.points.push_back(disk_point(tiles[t].map * layout.hyperboloid[v], model));
    tile.style = tile_style(t);
    scene.items.push_back(tile);
  }
  // Label the central domain's sides by their generator letters.
  for (const DomainSide& side : domain.sides) {
    const Index mid = domain.disk.tail(side.halfedges[side.halfedges.size() / 2]);
    Text label;
    label.position = disk_point(layout.hyperboloid[mid], model) * 0.9;
    label.text = side.label;
    label.size = 16;
    label.anchor = TextAnchor::Middle;
    label.baseline = TextBaseline::Middle;
    label.bold = true;
    scene.items.push_back(label);
  }
  Text title;
  title.position = {-1.03, 1.0};
  title.text = std::string(model == DiskModel::Klein ? "Klein" : "Poincaré") + " disk: " + std::to_string(tiles.size()) +
               " tiles of the universal cover, genus " + std::to_string(group.generators.size() / 2);
  title.size = 18;
  scene.items.push_back(title);
  return scene;
}

}  // namespace erlangen::render
