#include "erlangen/topology/mesh_report.hpp"

#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/topology/soup_topology.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace erlangen {

bool is_zero_area(const Vec3& a, const Vec3& b, const Vec3& c, double bbox_diagonal) {
  // Relative to the bounding box, in units of a power of two near its diagonal (an exact division),
  // so that no square over- or underflows at any scale.
  if (!(bbox_diagonal > 0) || !std::isfinite(bbox_diagonal)) return !((b - a).cross(c - a).norm() > 0);
  const double unit = std::ldexp(1.0, std::ilogb(bbox_diagonal));
  const double d = bbox_diagonal / unit;
  return 0.5 * ((b - a) / unit).cross((c - a) / unit).norm() <= 1e-12 * d * d;
}

MeshReport analyze_mesh(const PolygonSoup& soup) {
  MeshReport r;
  const auto& tris = soup.triangles;
  const Index vertex_count = Index(soup.positions.size());
  r.vertices = vertex_count;
  r.faces = Index(tris.size());
  r.polygons = soup.polygon_count;

  std::vector<char> used(vertex_count, 0);
  for (const Triangle& t : tris)
    for (Index v : t) used[v] = 1;
  r.referenced_vertices = Index(std::count(used.begin(), used.end(), 1));
  if (r.referenced_vertices > 0) {
    r.bbox_min = Vec3::Constant(std::numeric_limits<double>::infinity());
    r.bbox_max = -r.bbox_min;
    for (Index v = 0; v < vertex_count; ++v) {
      if (!used[v]) continue;
      r.bbox_min = r.bbox_min.cwiseMin(soup.positions[v]);
      r.bbox_max = r.bbox_max.cwiseMax(soup.positions[v]);
    }
  }
  const double diagonal = distance(r.bbox_min, r.bbox_max);

  const SoupEdges edges = build_soup_edges(tris, vertex_count);
  r.edges = edges.edge_count();
  r.euler_characteristic = int(r.referenced_vertices) - int(r.edges) + int(r.faces);
  for (Index e = 0; e < edges.edge_count(); ++e) r.non_manifold_edges += edges.face_count(e) > 2;
  const std::vector<Index> fans = vertex_fan_counts(tris, edges, vertex_count);
  for (Index f : fans) r.non_manifold_vertices += f > 1;
  r.duplicate_faces = Index(duplicate_faces(tris, edges).size());

  double min_angle = std::numeric_limits<double>::infinity(), max_angle = 0;
  for (const Triangle& t : tris) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++r.repeated_index_faces;
      continue;
    }
    const Vec3 &a = soup.positions[t[0]], &b = soup.positions[t[1]], &c = soup.positions[t[2]];
    if (is_zero_area(a, b, c, diagonal)) {
      ++r.zero_area_faces;
      continue;
    }
    const auto angles = corner_angles_from_lengths(distance(c, b), distance(a, c), distance(b, a));
    for (double angle : angles) min_angle = std::min(min_angle, angle), max_angle = std::max(max_angle, angle);
  }
  if (max_angle > 0) {
    r.min_angle_degrees = min_angle * 180.0 / std::numbers::pi;
    r.max_angle_degrees = max_angle * 180.0 / std::numbers::pi;
  }
  r.manifold = r.non_manifold_edges == 0 && r.non_manifold_vertices == 0 && r.repeated_index_faces == 0;

  const Orientation orientation = orient_faces(tris, edges);
  r.orientable = orientation.orientable;
  r.consistently_oriented = orientation.consistently_oriented && !has_repeated_directed_edge(tris, edges);

  const Components components = face_components(tris, edges);
  r.component_faces = components.face_counts;

  const std::vector<BoundaryLoop> loops = boundary_loops(edges, vertex_count);
  for (const BoundaryLoop& loop : loops) {
    double length = 0;
    for (Index e : loop.edges)
      length += (soup.positions[edges.vertices[e][1]] - soup.positions[edges.vertices[e][0]]).norm();
    r.boundary_loop_lengths.push_back(length);
    r.boundary_loop_edges.push_back(Index(loop.edges.size()));
  }

  if (r.manifold && r.orientable) {
    // Per component: chi = V - E + F and b boundary loops give genus (2 - chi - b) / 2.
    const Index n = r.components();
    std::vector<long> chi(n, 0), loops_in(n, 0);
    std::vector<Index> vertex_component(vertex_count, kInvalidIndex);
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const Index c = components.face_component[t];
      chi[c] += 1;
      for (Index v : tris[t]) vertex_component[v] = c;
    }
    for (Index v = 0; v < vertex_count; ++v)
      if (vertex_component[v] != kInvalidIndex) chi[vertex_component[v]] += 1;
    for (Index e = 0; e < edges.edge_count(); ++e) chi[vertex_component[edges.vertices[e][0]]] -= 1;
    for (const BoundaryLoop& loop : loops) loops_in[vertex_component[edges.vertices[loop.edges[0]][0]]] += 1;
    for (Index c = 0; c < n; ++c) r.component_genus.push_back(int((2 - chi[c] - loops_in[c]) / 2));
  }
  return r;
}

}  // namespace erlangen
