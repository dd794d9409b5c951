#include "erlangen/mesh/surface_builder.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/topology/mesh_report.hpp"
#include "erlangen/topology/soup_topology.hpp"

#include <charconv>
#include <limits>
#include <stdexcept>

namespace erlangen {

namespace {

// "FILE:LINE: face N" for triangle t, using the file's own face numbering.
std::string at_face(const PolygonSoup& soup, Index t) {
  const long line = t < Index(soup.triangle_line.size()) ? soup.triangle_line[t] : 0;
  const Index polygon = t < Index(soup.triangle_polygon.size()) ? soup.triangle_polygon[t] : t;
  return location_prefix(soup.source, line) + "face " + std::to_string(polygon);
}

// The first few faces at edge e, "and N more" for the rest: a message stays one readable line.
std::string face_list(const PolygonSoup& soup, const SoupEdges& edges, Index e) {
  constexpr Index kListed = 4;
  std::string s;
  const Index begin = edges.corner_offsets[e], end = edges.corner_offsets[e + 1];
  for (Index i = begin; i < end; ++i) {
    if (i - begin == kListed) return s + " and " + std::to_string(end - i) + " more";
    const Index t = edges.corners[i] / 3;
    if (!s.empty()) s += ", ";
    s += std::to_string(soup.triangle_polygon.empty() ? t : soup.triangle_polygon[t]);
    if (!soup.triangle_line.empty() && soup.triangle_line[t] > 0)
      s += " (line " + std::to_string(soup.triangle_line[t]) + ")";
  }
  return s;
}

std::string edge_text(const SoupEdges& edges, Index e) {
  return "(" + std::to_string(edges.vertices[e][0]) + ", " + std::to_string(edges.vertices[e][1]) + ")";
}

}  // namespace

SurfaceBuildOptions component_choice_from_string(const std::string& text) {
  SurfaceBuildOptions options;
  if (text == "largest") {
    options.largest_component = true;
    return options;
  }
  Index value = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < 0)
    throw std::invalid_argument("a component is a number (0 is the largest) or 'largest', not '" + text + "'");
  options.component = value;
  return options;
}

Surface build_surface(const PolygonSoup& soup, const SurfaceBuildOptions& options) {
  const Index vertex_count = Index(soup.positions.size());
  const std::string file = location_prefix(soup.source);
  if (soup.triangles.empty()) throw TopologyError(file + "the mesh has no faces");

  for (Index t = 0; t < Index(soup.triangles.size()); ++t) {
    const Triangle& f = soup.triangles[t];
    for (Index v : f)
      if (v < 0 || v >= vertex_count)
        throw TopologyError(at_face(soup, t) + " uses vertex " + std::to_string(v) + ", but the mesh has " +
                            std::to_string(vertex_count) + " vertices");
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) {
      const Index v = (f[0] == f[1] || f[0] == f[2]) ? f[0] : f[1];
      throw TopologyError(at_face(soup, t) + " repeats vertex " + std::to_string(v) + " (degenerate face)");
    }
  }
  const SoupEdges all_edges = build_soup_edges(soup.triangles, vertex_count);
  if (const auto duplicates = duplicate_faces(soup.triangles, all_edges); !duplicates.empty())
    throw TopologyError(at_face(soup, duplicates[0][1]) + " duplicates " + soup.describe_triangle(duplicates[0][0]) +
                        " (" + std::to_string(duplicates.size()) + " duplicate faces in all)");

  for (Index e = 0; e < all_edges.edge_count(); ++e)
    if (all_edges.face_count(e) > 2)
      throw TopologyError(file + "non-manifold edge " + edge_text(all_edges, e) + " is shared by " +
                          std::to_string(all_edges.face_count(e)) + " faces: " + face_list(soup, all_edges, e));

  // Components, then the chosen one.
  Surface surface;
  surface.source = soup.source;
  const Components components = face_components(soup.triangles, all_edges);
  const Index component_count = Index(components.face_counts.size());
  Index keep = 0;
  if (component_count > 1) {
    if (!options.component && !options.largest_component) {
      std::string sizes;
      for (Index c = 0; c < component_count && c < 10; ++c)
        sizes += (c ? ", " : "") + std::to_string(components.face_counts[c]);
      if (component_count > 10) sizes += ", ...";
      throw TopologyError(file + "the mesh has " + std::to_string(component_count) + " connected components (faces: " +
                          sizes + "); choose one with " + options.component_choice_hint);
    }
    keep = options.component.value_or(0);
    if (keep >= component_count)
      throw TopologyError(file + "component " + std::to_string(keep) + " does not exist: the mesh has " +
                          std::to_string(component_count) + " components (0.." + std::to_string(component_count - 1) +
                          ")");
    surface.warnings.push_back(file + "kept component " + std::to_string(keep) + " (" +
                               std::to_string(components.face_counts[keep]) + " faces) of " +
                               std::to_string(component_count));
  } else if (options.component && *options.component != 0) {
    throw TopologyError(file + "component " + std::to_string(*options.component) +
                        " does not exist: the mesh has one component (0)");
  }

  std::vector<Triangle> triangles;
  for (Index t = 0; t < Index(soup.triangles.size()); ++t) {
    if (components.face_component[t] != keep) continue;
    triangles.push_back(soup.triangles[t]);
    surface.input_triangle.push_back(t);
  }

  // With one component the edge table is already at hand.
  const SoupEdges edges = component_count == 1 ? all_edges : build_soup_edges(triangles, vertex_count);
  const Orientation orientation = orient_faces(triangles, edges);
  if (!orientation.orientable) {
    const Index c = edges.corners[edges.corner_offsets[orientation.conflict_edge]];
    throw TopologyError(at_face(soup, surface.input_triangle[c / 3]) +
                        " lies on a non-orientable surface (no consistent orientation exists across edge " +
                        edge_text(edges, orientation.conflict_edge) + ")");
  }
  if (orientation.flip_count > 0) {
    for (std::size_t t = 0; t < triangles.size(); ++t)
      if (orientation.flip[t]) std::swap(triangles[t][1], triangles[t][2]);
    surface.warnings.push_back(file + "re-oriented " + std::to_string(orientation.flip_count) + " of " +
                               std::to_string(triangles.size()) +
                               " faces to match their neighbours (the surface was inconsistently oriented)");
  }

  const std::vector<Index> fans = vertex_fan_counts(triangles, edges, vertex_count);
  for (Index v = 0; v < vertex_count; ++v)
    if (fans[v] > 1)
      throw TopologyError(file + "non-manifold vertex " + std::to_string(v) + ": its faces form " +
                          std::to_string(fans[v]) + " separate fans (the surface is pinched there)");

  // Compact the vertex numbering to the referenced vertices.
  std::vector<Index> new_index(vertex_count, kInvalidIndex);
  for (Triangle& f : triangles)
    for (Index& v : f) {
      if (new_index[v] == kInvalidIndex) {
        new_index[v] = Index(surface.input_vertex.size());
        surface.input_vertex.push_back(v);
      }
      v = new_index[v];
    }
  // Keep the file's vertex order: renumber by increasing input index.
  {
    std::vector<Index> sorted = surface.input_vertex;
    std::sort(sorted.begin(), sorted.end());
    std::vector<Index> order(vertex_count, kInvalidIndex);
    for (Index i = 0; i < Index(sorted.size()); ++i) order[sorted[i]] = i;
    for (Triangle& f : triangles)
      for (Index& v : f) v = order[surface.input_vertex[v]];
    surface.input_vertex = std::move(sorted);
  }
  const Index unreferenced = vertex_count - Index(surface.input_vertex.size());
  if (unreferenced > 0 && component_count == 1)
    surface.warnings.push_back(file + "dropped " + std::to_string(unreferenced) + " unreferenced vertices");
  surface.positions.reserve(surface.input_vertex.size());
  for (Index v : surface.input_vertex) surface.positions.push_back(soup.positions[v]);

  if (options.reject_degenerate_faces) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3& p : surface.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double diagonal = distance(lo, hi);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const Triangle& f = triangles[t];
      if (is_zero_area(surface.positions[f[0]], surface.positions[f[1]], surface.positions[f[2]], diagonal))
        throw GeometryError(at_face(soup, surface.input_triangle[t]) +
                            " has zero area (its vertices are collinear or coincide)");
    }
  }

  // The edge table already pairs the corners. Renumbering vertices keeps corner numbers;
  // reversing face t = (a, b, c) into (a, c, b) moves its corner k to 2 - k.
  const Index corner_count = 3 * Index(triangles.size());
  const std::vector<Index> twin = manifold_corner_twins(edges, corner_count);
  auto oriented_corner = [&](Index c) { return orientation.flip[c / 3] ? 3 * (c / 3) + 2 - c % 3 : c; };
  std::vector<Index> oriented_twin(corner_count, kInvalidIndex);
  for (Index c = 0; c < corner_count; ++c)
    if (twin[c] != kInvalidIndex) oriented_twin[oriented_corner(c)] = oriented_corner(twin[c]);
  surface.mesh = HalfedgeMesh::from_glued_corners(triangles, Index(surface.input_vertex.size()), oriented_twin);
  return surface;
}

}  // namespace erlangen
