#include "erlangen/structure/structure_maps.hpp"

#include <stdexcept>

namespace erlangen {

namespace {

// The maps of a mesh that is the input or its double (`cover`).
StructureMeshMap input_or_double_map(const HalfedgeMesh& mesh, const std::optional<DoubleCover>& cover) {
  StructureMeshMap map;
  map.vertex.resize(std::size_t(mesh.vertex_count()));
  map.face.resize(std::size_t(mesh.face_count()));
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    map.vertex[std::size_t(v)] = cover ? cover->original_vertex[std::size_t(v)] : v;
  for (Index f = 0; f < mesh.face_count(); ++f)
    map.face[std::size_t(f)] = cover ? cover->original_face[std::size_t(f)] : f;
  if (cover) map.mirror = cover->face_is_mirror;
  return map;
}

// A refinement of a mapped mesh whose first `kept_vertices` vertices are the mapped mesh's and
// whose face f lies in face `parent_face[f]` of it.
StructureMeshMap refinement_map(const StructureMeshMap& parent, const HalfedgeMesh& refined, Index kept_vertices,
                                const std::vector<Index>& parent_face) {
  StructureMeshMap map;
  map.vertex.assign(std::size_t(refined.vertex_count()), kInvalidIndex);
  for (Index v = 0; v < kept_vertices && v < refined.vertex_count(); ++v)
    map.vertex[std::size_t(v)] = parent.vertex[std::size_t(v)];
  map.face.resize(std::size_t(refined.face_count()));
  if (!parent.mirror.empty()) map.mirror.resize(std::size_t(refined.face_count()));
  for (Index f = 0; f < refined.face_count(); ++f) {
    const Index g = parent_face[std::size_t(f)];
    map.face[std::size_t(f)] = parent.face[std::size_t(g)];
    if (!parent.mirror.empty()) map.mirror[std::size_t(f)] = parent.mirror[std::size_t(g)];
  }
  return map;
}

}  // namespace

StructureMeshMap closed_mesh_map(const SurfaceStructure& s) {
  if (!s.metric) throw std::logic_error("closed_mesh_map: genus >= 1 only");
  const Uniformization& metric = *s.metric;
  StructureMeshMap map = input_or_double_map(metric.mesh, metric.double_cover);
  if (!metric.uses_common_refinement()) return map;
  const CommonRefinement& r = *metric.refinement;
  return refinement_map(map, r.mesh, r.input_vertices, r.input_face);
}

const CanonicalBasis* structure_basis(const SurfaceStructure& s) {
  if (const HyperbolicStructure* h = s.hyperbolic()) return &h->basis;
  if (const FlatStructure* f = s.flat()) return &f->basis;
  return nullptr;
}

const FundamentalDomain* structure_domain(const SurfaceStructure& s) {
  if (const HyperbolicStructure* h = s.hyperbolic()) return &h->domain;
  if (const FlatStructure* f = s.flat()) return &f->domain;
  return nullptr;
}

StructureMeshMap refined_mesh_map(const SurfaceStructure& s) {
  const CanonicalBasis* basis = structure_basis(s);
  if (!basis) throw std::logic_error("refined_mesh_map: genus >= 1 only");
  return refinement_map(closed_mesh_map(s), basis->refined.mesh, s.closed_mesh().vertex_count(),
                        basis->refined.input_face);
}

StructureMeshMap sphere_mesh_map(const SurfaceStructure& s) {
  const SphericalStructure* sphere = s.spherical();
  if (!sphere) throw std::logic_error("sphere_mesh_map: genus 0 only");
  StructureMeshMap map = input_or_double_map(sphere->closed, sphere->double_cover);
  if (!sphere->map.refinement_used) return map;
  const SphereRefinement& r = *sphere->map.refinement;
  return refinement_map(map, r.mesh, sphere->closed.vertex_count(), r.input_face);
}

std::vector<Vec3> refined_positions(const SurfaceStructure& s) {
  const CanonicalBasis* basis = structure_basis(s);
  if (!basis) throw std::logic_error("refined_positions: genus >= 1 only");
  std::vector<Vec3> positions;
  if (s.closed_positions.empty()) return positions;
  const HalfedgeMesh& closed = s.closed_mesh();
  positions.reserve(basis->refined.input_point.size());
  for (const SurfacePoint& p : basis->refined.input_point) {
    const Triangle t = closed.face_vertices(p.face);
    positions.push_back(p.bary[0] * s.closed_positions[std::size_t(t[0])] +
                        p.bary[1] * s.closed_positions[std::size_t(t[1])] +
                        p.bary[2] * s.closed_positions[std::size_t(t[2])]);
  }
  return positions;
}

}  // namespace erlangen
