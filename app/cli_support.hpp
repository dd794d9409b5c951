// Pieces every subcommand shares: reading a surface with the standard flags, and printing
// warnings the same way everywhere.
#pragma once

#include "commands.hpp"

#include "erlangen/mesh/polygon_soup.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <string>
#include <vector>

namespace erlangen::cli {

// "erlangen: warning: ..." on stderr unless --quiet.
void print_warnings(const std::vector<std::string>& warnings, const GlobalOptions& global);

// Flags shared by every command that needs a valid surface.
struct SurfaceInput {
  std::string mesh_path;
  std::string component;  // "", "largest" or a number
};
void add_surface_input_flags(CLI::App& command, SurfaceInput& input);

// Reads and validates the surface (warnings printed); throws erlangen::Error with a located
// message when the file is not a usable surface.
Surface load_surface(const SurfaceInput& input, const GlobalOptions& global);

}  // namespace erlangen::cli
