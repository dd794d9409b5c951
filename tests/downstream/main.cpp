// The hyperbolic metric of the built-in genus-2 surface, through the installed package;
// `genus2 flow.png` also draws the flow's convergence.
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/render/convergence_plot.hpp"

#include <iostream>

int main(int argc, char** argv) {
  using namespace erlangen;
  const Surface surface = build_surface(generate_surface({.kind = SurfaceKind::Genus, .target_faces = 2000, .genus = 2}));
  const Uniformization u = uniformize(surface.mesh, edge_lengths_from_positions(surface.mesh, surface.positions));
  std::cout << "genus " << u.genus << ", " << surface.mesh.face_count() << " faces: flow "
            << (u.flow.converged() ? "converged" : "did not converge") << "\n";
  if (argc > 1) render::write_png(render::convergence_plot({u.flow}, "genus 2"), argv[1]);
  return u.flow.converged() ? 0 : 1;
}
