// Pieces every subcommand shares: reading a surface with the standard flags, and printing
// warnings the same way everywhere.
#pragma once

#include "commands.hpp"

#include "erlangen/flow/uniformization.hpp"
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
Surface load_surface(const SurfaceInput& input, const GlobalOptions& global, bool reject_degenerate_faces = true);

// Flags of every command that runs the Ricci flow.
struct FlowFlags {
  std::string scheme = "vertex-scaling";
  bool scheme_given = false;  // --scheme was on the command line (not the default)
  std::string method = "newton";
  double tolerance = 1e-10;
  int max_iterations = 0;
  std::string lengths_path;  // --lengths FILE: the metric instead of the positions
};
void add_flow_flags(CLI::App& command, FlowFlags& flags);
// The library options, with a progress line on a terminal unless --quiet.
FlowOptions flow_options(const FlowFlags& flags, const GlobalOptions& global);
// Ends the progress line (if one was drawn).
void end_progress(const GlobalOptions& global);

struct SurfaceWithMetric {
  Surface surface;
  EdgeData<double> lengths;  // from --lengths, else from the positions
};
SurfaceWithMetric load_surface_with_metric(const SurfaceInput& input, const FlowFlags& flags,
                                           const GlobalOptions& global);

// What the lengths are: the positions' (no --lengths) or given.
MetricSource metric_source(const FlowFlags& flags);

}  // namespace erlangen::cli
