// Pieces every subcommand shares: reading a surface with the standard flags, and printing
// warnings the same way everywhere.
#pragma once

#include "commands.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/mesh/polygon_soup.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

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
Surface load_surface(const SurfaceInput& input, const GlobalOptions& global,
                     bool reject_degenerate_faces = true);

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

// metric.json (docs/metric.md).
nlohmann::json flow_summary_json(const FlowResult& flow);
nlohmann::json uniformization_json(const Uniformization& u, const FlowFlags& flags);
// flow.common_refinement (docs/metric.md); `used`: the pipeline ran on it.
nlohmann::json common_refinement_json(const CommonRefinement& r, bool used);

// The metric the structure pipelines can use, u.mesh_lengths: a converged flow, and after flips a
// valid straightening of the input's edges, or (accepts_refinement) a valid common refinement. \throw SolverError saying why not (for a failed
// straightening naming the schemes that work on the input's own triangulation).
void require_usable_metric(const Uniformization& u, bool accepts_refinement = false);
// Whether the metric lives on u.refinement (the straightening was refused, the refinement valid).
bool uses_common_refinement(const Uniformization& u);
// The refinement's vertices on the closed mesh (crossings at s along their input edge).
std::vector<Vec3> common_refinement_positions(const CommonRefinement& r, const HalfedgeMesh& closed,
                                              const std::vector<Vec3>& closed_positions);
// common_refinement.obj (3D positions) and common_refinement_faces.txt (per face: input face,
// final face); returns the files' names.
std::vector<std::string> write_common_refinement(const std::filesystem::path& folder, const CommonRefinement& r,
                                                 const std::vector<Vec3>& positions);

}  // namespace erlangen::cli
