// What `erlangen info` reports about a mesh file: counts, topology and quality, computed on the raw
// triangles so that it describes broken meshes too (non-manifold, several components).
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <optional>
#include <vector>

namespace erlangen {

struct MeshReport {
  Index vertices = 0;  // in the file, referenced or not
  Index referenced_vertices = 0;
  Index edges = 0;                     // undirected, unique
  Index faces = 0;                     // triangles after fan triangulation
  Index polygons = 0;                  // faces as stored in the file
  std::vector<Index> component_faces;  // faces per component (edge-connected), largest first
  std::vector<double> boundary_loop_lengths;
  std::vector<Index> boundary_loop_edges;
  int euler_characteristic = 0;  // referenced vertices - edges + faces
  // Genus of each component when the mesh is a manifold and orientable, else empty.
  std::vector<int> component_genus;
  bool manifold = true;
  bool orientable = true;
  bool consistently_oriented = true;
  Index non_manifold_edges = 0;     // edges with more than two faces
  Index non_manifold_vertices = 0;  // vertices whose faces form more than one fan
  Index duplicate_faces = 0;
  Index repeated_index_faces = 0;                       // a triangle using one vertex twice
  Index zero_area_faces = 0;                            // area <= 1e-12 * (bounding-box diagonal)^2
  double min_angle_degrees = 0, max_angle_degrees = 0;  // over non-degenerate triangles
  Vec3 bbox_min = Vec3::Zero(), bbox_max = Vec3::Zero();

  Index components() const { return Index(component_faces.size()); }
  // The genus of a single-component orientable manifold.
  std::optional<int> genus() const {
    if (component_genus.size() == 1) return component_genus[0];
    return std::nullopt;
  }
};

MeshReport analyze_mesh(const PolygonSoup& soup);

// Zero-area test shared by `info` and the surface builder: area <= 1e-12 * scale^2, where
// scale is the bounding-box diagonal (the same rule as ../shared/data/meshes/README.md).
bool is_zero_area(const Vec3& a, const Vec3& b, const Vec3& c, double bbox_diagonal);

}  // namespace erlangen
