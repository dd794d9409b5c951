#include "cli_support.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/io/read_surface.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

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

Surface load_surface(const SurfaceInput& input, const GlobalOptions& global, bool reject_degenerate_faces) {
  SurfaceBuildOptions options;
  if (!input.component.empty()) {
    try {
      options = component_choice_from_string(input.component);
    } catch (const std::invalid_argument& e) {  // --component's value
      throw UsageError(std::string("--component: ") + e.what());
    }
  }
  options.component_choice_hint = "--component N (0 is the largest) or --component largest";
  options.reject_degenerate_faces = reject_degenerate_faces;
  Surface surface = read_surface(input.mesh_path, options,
                                 [&global](const std::vector<std::string>& w) { print_warnings(w, global); });
  print_warnings(surface.warnings, global);
  return surface;
}

void add_flow_flags(CLI::App& command, FlowFlags& flags) {
  command
      .add_option("--scheme", flags.scheme,
                  "vertex-scaling (exactly discretely conformal, with intrinsic Delaunay flips), circle-packing "
                  "(the paper's) or vertex-scaling-fixed (vertex scaling on the input triangulation, no flips)")
      ->check(CLI::IsMember({"circle-packing", "vertex-scaling", "vertex-scaling-fixed"}))
      ->each([&flags](const std::string&) { flags.scheme_given = true; })
      ->capture_default_str();
  command.add_option("--method", flags.method, "newton or gradient (the paper's eq. 5)")
      ->check(CLI::IsMember({"newton", "gradient"}))
      ->capture_default_str();
  command.add_option("--tolerance", flags.tolerance, "Converged when max |K_i| <= T * 2 pi")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--max-iterations", flags.max_iterations, "0: 100 for Newton, 200000 for gradient descent")
      ->check(CLI::NonNegativeNumber);
  command.add_option(
      "--lengths", flags.lengths_path,
      "Edge lengths 'i j length' per line (0-based vertex indices): the metric instead of the positions");
}

namespace {
bool progress_drawn = false;
}

FlowOptions flow_options(const FlowFlags& flags, const GlobalOptions& global) {
  FlowOptions options;
  options.method = flags.method == "gradient" ? FlowMethod::Gradient : FlowMethod::Newton;
  options.tolerance = flags.tolerance;
  options.max_iterations = flags.max_iterations;
  if (!global.quiet && ::isatty(STDERR_FILENO)) {
    const std::string method = flags.method;
    options.on_iteration = [method, last = -1.0](const FlowIterate& it) mutable {
      // Gradient descent takes many cheap steps: redraw about every 0.2 s only.
      if (it.iteration > 0 && it.seconds - last < 0.2 && method == "gradient") return;
      last = it.seconds;
      std::fprintf(stderr, "\rflow (%s): iteration %d, max |K| %.3e, %.1f s   ", method.c_str(), it.iteration,
                   it.max_curvature_error, it.seconds);
      std::fflush(stderr);
      progress_drawn = true;
    };
  }
  return options;
}

void end_progress(const GlobalOptions&) {
  if (progress_drawn) std::fprintf(stderr, "\n");
  progress_drawn = false;
}

SurfaceWithMetric load_surface_with_metric(const SurfaceInput& input, const FlowFlags& flags,
                                           const GlobalOptions& global) {
  // With --lengths the positions are ignored, so flat faces in them are no error.
  SurfaceWithMetric result{load_surface(input, global, flags.lengths_path.empty()), {}};
  result.lengths = flags.lengths_path.empty()
                       ? edge_lengths_from_positions(result.surface.mesh, result.surface.positions)
                       : read_edge_lengths(flags.lengths_path, result.surface);
  return result;
}

MetricSource metric_source(const FlowFlags& flags) {
  return flags.lengths_path.empty() ? MetricSource::Positions : MetricSource::Lengths;
}

}  // namespace erlangen::cli
