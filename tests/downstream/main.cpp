// The whole job on the built-in genus-2 surface through the installed package: surface_structure()
// and its Fuchsian group's relation; `genus2 OUT` also writes what `erlangen structure` writes.
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/render/structure_outputs.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace erlangen;
  const Surface surface =
      build_surface(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 2000, .genus = 2}));
  const SurfaceStructure s = surface_structure(
      surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions), {}, surface.positions);
  if (!s.ok()) return std::cerr << status_name(s.status) << ": " << s.reason << "\n", 1;
  const double residual = s.hyperbolic()->group.relation_residual;
  std::cout << "genus " << s.genus << ", relation residual " << residual << "\n";
  if (argc > 1) render::write_structure_outputs(s, argv[1]);
  return residual < 1e-9 ? 0 : 1;
}
