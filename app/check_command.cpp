#include "cli_support.hpp"
#include "commands.hpp"

#include <cstdio>
#include <memory>

namespace erlangen::cli {

Action add_check_command(CLI::App& app, const GlobalOptions& global) {
  auto input = std::make_shared<SurfaceInput>();
  add_surface_input_flags(app, *input);
  return [input, &global]() {
    const Surface surface = load_surface(*input, global);
    const HalfedgeMesh& m = surface.mesh;
    const int b = m.boundary_loop_count();
    const int genus = (2 - m.euler_characteristic() - b) / 2;
    if (!global.quiet)
      std::printf(
          "%s: ok: orientable manifold surface of genus %d with %d boundary loop%s (%d vertices, %d edges, %d faces)\n",
          input->mesh_path.c_str(), genus, b, b == 1 ? "" : "s", m.vertex_count(), m.edge_count(), m.face_count());
    return 0;
  };
}

}  // namespace erlangen::cli
