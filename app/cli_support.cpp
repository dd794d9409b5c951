#include "cli_support.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <iostream>

namespace erlangen::cli {

void print_warnings(const std::vector<std::string>& warnings, const GlobalOptions& global) {
  if (global.quiet) return;
  for (const std::string& w : warnings) std::cerr << "erlangen: warning: " << w << "\n";
}

void add_surface_input_flags(CLI::App& command, SurfaceInput& input) {
  command.add_option("mesh", input.mesh_path, "Mesh file (.obj, .off, .ply, .stl)")->required();
  command.add_option("--component", input.component,
                     "Use one connected component of a mesh with several: N (0 is the largest) or 'largest'");
}

Surface load_surface(const SurfaceInput& input, const GlobalOptions& global) {
  const PolygonSoup soup = read_mesh(input.mesh_path);
  print_warnings(soup.warnings, global);
  SurfaceBuildOptions options;
  if (!input.component.empty()) options = component_choice_from_string(input.component);
  Surface surface = build_surface(soup, options);
  print_warnings(surface.warnings, global);
  return surface;
}

}  // namespace erlangen::cli
