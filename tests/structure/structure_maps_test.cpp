// structure_maps.hpp: every mesh a structure's stages ran on maps back onto the input, a double's
// two halves onto the same input faces.
#include "erlangen/structure/structure_maps.hpp"

#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace erlangen {
namespace {

struct Computed {
  Surface surface;
  SurfaceStructure s;
};

Computed structure_of(SurfaceKind kind, long faces) {
  SurfaceOptions options;
  options.kind = kind;
  options.target_faces = faces;
  Computed c{build_surface(generate_surface(options)), {}};
  c.s = surface_structure(c.surface.mesh, edge_lengths_from_positions(c.surface.mesh, c.surface.positions), {},
                          c.surface.positions);
  return c;
}

// Every vertex is an input vertex or added (-1), every face lies in an input face, and each half
// of a double covers every input face (a refinement may split a face on one half only).
void expect_onto_input(const StructureMeshMap& map, const HalfedgeMesh& mesh, const HalfedgeMesh& input, bool doubled) {
  ASSERT_EQ(map.vertex.size(), std::size_t(mesh.vertex_count()));
  ASSERT_EQ(map.face.size(), std::size_t(mesh.face_count()));
  for (Index v : map.vertex) EXPECT_TRUE(v == kInvalidIndex || (v >= 0 && v < input.vertex_count()));
  for (Index f : map.face) EXPECT_TRUE(f >= 0 && f < input.face_count());
  ASSERT_EQ(map.mirror.size(), doubled ? map.face.size() : 0u);
  if (!doubled) return;
  std::vector<int> count(std::size_t(input.face_count()) * 2, 0);
  for (std::size_t f = 0; f < map.face.size(); ++f) ++count[2 * std::size_t(map.face[f]) + std::size_t(map.mirror[f])];
  for (Index f = 0; f < input.face_count(); ++f) {
    EXPECT_GT(count[2 * std::size_t(f)], 0) << f;
    EXPECT_GT(count[2 * std::size_t(f) + 1], 0) << f;
  }
}

TEST(StructureMaps, ClosedAndRefinedMeshesOfAClosedSurface) {
  const Computed c = structure_of(SurfaceKind::Genus, 2000);
  ASSERT_TRUE(c.s.ok()) << c.s.reason;
  const StructureMeshMap closed = closed_mesh_map(c.s);
  expect_onto_input(closed, c.s.closed_mesh(), c.surface.mesh, false);
  const StructureMeshMap refined = refined_mesh_map(c.s);
  const HalfedgeMesh& mesh = structure_basis(c.s)->refined.mesh;
  expect_onto_input(refined, mesh, c.surface.mesh, false);
  // The refinement keeps the input's vertices in place and adds the loops' crossings.
  for (Index v = 0; v < c.surface.mesh.vertex_count(); ++v) EXPECT_EQ(refined.vertex[std::size_t(v)], v);
  EXPECT_GT(std::count(refined.vertex.begin(), refined.vertex.end(), kInvalidIndex), 0);
  const std::vector<Vec3> positions = refined_positions(c.s);
  ASSERT_EQ(positions.size(), std::size_t(mesh.vertex_count()));
  for (Index v = 0; v < c.surface.mesh.vertex_count(); ++v)
    EXPECT_EQ(positions[std::size_t(v)], c.surface.positions[std::size_t(v)]);
  EXPECT_EQ(structure_domain(c.s)->disk.face_count(), mesh.face_count());
}

TEST(StructureMaps, ADoublesHalvesMapOntoTheSameFaces) {
  const Computed annulus = structure_of(SurfaceKind::Annulus, 1000);
  ASSERT_TRUE(annulus.s.ok()) << annulus.s.reason;
  ASSERT_TRUE(annulus.s.doubled);
  expect_onto_input(closed_mesh_map(annulus.s), annulus.s.closed_mesh(), annulus.surface.mesh, true);
  expect_onto_input(refined_mesh_map(annulus.s), structure_basis(annulus.s)->refined.mesh, annulus.surface.mesh, true);

  const Computed disk = structure_of(SurfaceKind::Disk, 1000);
  ASSERT_TRUE(disk.s.ok()) << disk.s.reason;
  expect_onto_input(sphere_mesh_map(disk.s), disk.s.spherical()->drawn_mesh(), disk.surface.mesh, true);
  EXPECT_EQ(structure_basis(disk.s), nullptr);
  EXPECT_THROW(closed_mesh_map(disk.s), std::logic_error);
}

}  // namespace
}  // namespace erlangen
