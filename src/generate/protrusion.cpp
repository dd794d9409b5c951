#include "erlangen/generate/protrusion.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace erlangen {

PolygonSoup with_protrusion(const PolygonSoup& surface, Index vertex, double length_over_radius) {
  if (vertex < 0 || std::size_t(vertex) >= surface.positions.size())
    throw std::invalid_argument("with_protrusion: vertex out of range");
  if (!(length_over_radius > 0)) throw std::invalid_argument("with_protrusion: length_over_radius must be positive");
  // The star of `vertex`: its faces (v, a, b) give the link edges a -> b.
  std::unordered_map<Index, Index> next;
  PolygonSoup result;
  result.positions = surface.positions;
  Vec3 normal = Vec3::Zero();
  for (const Triangle& t : surface.triangles) {
    int at = -1;
    for (int k = 0; k < 3; ++k)
      if (t[k] == vertex) at = k;
    if (at < 0) {
      result.triangles.push_back(t);
      continue;
    }
    const Index a = t[(at + 1) % 3], b = t[(at + 2) % 3];
    if (!next.emplace(a, b).second) throw std::invalid_argument("with_protrusion: the vertex's star is not a fan");
    normal +=
        (surface.positions[a] - surface.positions[vertex]).cross(surface.positions[b] - surface.positions[vertex]);
  }
  if (next.size() < 3) throw std::invalid_argument("with_protrusion: the vertex has fewer than three faces");
  std::vector<Index> link = {next.begin()->first};
  while (link.size() <= next.size()) {
    const auto found = next.find(link.back());
    if (found == next.end()) throw std::invalid_argument("with_protrusion: the vertex is on the boundary");
    if (found->second == link.front()) break;
    link.push_back(found->second);
  }
  if (link.size() != next.size()) throw std::invalid_argument("with_protrusion: the vertex's star is not one fan");
  normal.normalize();
  const std::size_t m = link.size();
  Vec3 centre = Vec3::Zero();
  for (Index a : link) centre += surface.positions[a];
  centre /= double(m);
  double radius = 0, side = 0;
  for (std::size_t i = 0; i < m; ++i) {
    radius += (surface.positions[link[i]] - centre).norm() / double(m);
    side += (surface.positions[link[(i + 1) % m]] - surface.positions[link[i]]).norm() / double(m);
  }
  const int rings = std::max(1, int(std::ceil(length_over_radius * radius / side)));
  // Ring k is the link moved by k sides along the normal; the original vertex becomes the cone's tip.
  std::vector<Index> below = link;
  for (int k = 1; k <= rings; ++k) {
    std::vector<Index> ring(m);
    for (std::size_t i = 0; i < m; ++i) {
      ring[i] = Index(result.positions.size());
      result.positions.push_back(surface.positions[link[i]] + double(k) * side * normal);
    }
    // The link edge a -> b was the removed face's, so the walls use it in that direction.
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      result.triangles.push_back({below[i], below[j], ring[j]});
      result.triangles.push_back({below[i], ring[j], ring[i]});
    }
    below = std::move(ring);
  }
  result.positions[std::size_t(vertex)] = centre + (double(rings) * side + 0.5 * radius) * normal;
  for (std::size_t i = 0; i < m; ++i) result.triangles.push_back({below[i], below[(i + 1) % m], vertex});
  result.triangle_polygon.resize(result.triangles.size());
  for (std::size_t t = 0; t < result.triangles.size(); ++t) result.triangle_polygon[t] = Index(t);
  result.triangle_line.assign(result.triangles.size(), 0);
  result.polygon_count = Index(result.triangles.size());
  result.source = surface.source + " with a protrusion of length/radius " + std::to_string(length_over_radius);
  return result;
}

}  // namespace erlangen
