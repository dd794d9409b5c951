// Where the meshes a SurfaceStructure's stages ran on lie on the mesh it was computed for (the
// `mesh` given to surface_structure()): a surface with boundary is doubled, a folded straightening
// is replaced by the common refinement, the canonical basis refines the closed mesh by edge
// splits, and the map to the sphere may be drawn on a common refinement. Clients that report in
// the input's numbering (the Python module) compose these maps with the surface builder's
// (Surface::input_vertex, Surface::input_triangle).
#pragma once

#include "erlangen/structure/surface_structure.hpp"

#include <vector>

namespace erlangen {

struct StructureMeshMap {
  // Per vertex: the vertex of the input mesh it is (a double's mirror copy: the vertex it
  // copies), or kInvalidIndex for a vertex a stage added (an edge crossing or split).
  std::vector<Index> vertex;
  std::vector<Index> face;   // per face: the face of the input mesh it lies in
  std::vector<char> mirror;  // per face: 1 on a double's mirror half; empty when not doubled
};

// Genus >= 1: of closed_mesh() (the input, its double, or their common refinement with the
// flipped triangulation).
StructureMeshMap closed_mesh_map(const SurfaceStructure& s);
// Genus >= 1: of the canonical basis' refined mesh, whose faces are the fundamental domain's
// (FundamentalDomain::disk face f is refined face f; its vertices map by surface_vertex).
StructureMeshMap refined_mesh_map(const SurfaceStructure& s);
// Genus 0: of the mesh the map to the sphere is drawn on (SphericalStructure::drawn_mesh()).
StructureMeshMap sphere_mesh_map(const SurfaceStructure& s);

// Genus >= 1, computed with positions: the refined mesh's vertices placed on the input surface
// by their barycentric coordinates in the closed mesh's faces (as the figures place them); empty
// without positions.
std::vector<Vec3> refined_positions(const SurfaceStructure& s);

// Genus >= 1: the canonical basis the structure was built on (null at genus 0 or before the basis).
const CanonicalBasis* structure_basis(const SurfaceStructure& s);
// Genus >= 1: the fundamental domain (null at genus 0).
const FundamentalDomain* structure_domain(const SurfaceStructure& s);

}  // namespace erlangen
