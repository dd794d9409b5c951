// erlangen structure MESH -o OUT: the flags as StructureOptions, surface_structure() (the library's
// whole pipeline for every genus), and its result as files (write_structure_outputs) and one line.
#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/core/stopwatch.hpp"
#include "erlangen/render/structure_outputs.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace erlangen::cli {

namespace {

// The line printed on success.
void print_summary(const std::string& out, const SurfaceStructure& s, double seconds) {
  if (const HyperbolicStructure* h = s.hyperbolic()) {
    std::printf(
        "%s: genus %d, relation residual %.2g, side mismatch %.2g, %zu charts (transition residual %.2g), %zu tiles, "
        "%.2f s\n",
        out.c_str(), s.genus, h->group.relation_residual, h->group.max_side_mismatch, h->atlas.charts.size(),
        h->atlas.max_transition_residual, h->cover.tiles.size(), seconds);
  } else if (const FlatStructure* f = s.flat()) {
    std::printf("%s: genus 1 (flat), tau = %.9f + %.9f i, holomorphic form %.9f + %.9f i, side mismatch %.2g, %.2f s\n",
                out.c_str(), f->lattice.reduced.tau.real(), f->lattice.reduced.tau.imag(),
                f->holomorphic.reduced.tau.real(), f->holomorphic.reduced.tau.imag(), f->lattice.max_side_mismatch,
                seconds);
  } else if (const SphericalStructure* sp = s.spherical()) {
    const SphericalUniformization& map = sp->map;
    std::printf(
        "%s: genus 0%s, spherical, %lld flips, %lld inverted faces%s, angle error mean %.3g max %.3g rad, cross-ratio "
        "error "
        "%.2g, atlas residual %.2g, %.2f s\n",
        out.c_str(), s.doubled ? " (double)" : "", static_cast<long long>(map.flow.flips),
        static_cast<long long>(map.inverted_faces), map.refinement_used ? " (common refinement)" : "",
        map.angle_distortion.mean, map.angle_distortion.max, map.max_log_cross_ratio_error,
        sp->atlas.max_transition_residual, seconds);
  }
}

}  // namespace

Action add_structure_command(CLI::App& app, const GlobalOptions& global) {
  struct Options {
    SurfaceInput input;
    FlowFlags flow;
    std::optional<long long> base_vertex;
    std::optional<long long> puncture_vertex;
    std::string quad_precision = "when-needed";
    std::string group_path = "when-needed";
    int layers = 3;
    double min_tile_size = 0.01;
    bool no_viewer = false;
    std::string output = "out";
  };
  auto o = std::make_shared<Options>();
  add_surface_input_flags(app, o->input);
  add_flow_flags(app, o->flow);
  app.add_option("--base-vertex", o->base_vertex, "Base point of the basis: a vertex index of the file")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--puncture-vertex", o->puncture_vertex,
                 "Genus 0: the vertex sent to the pole (a vertex index of the file; default: the best of "
                 "three by Delaunay margin, retried in turn when the flow fails)")
      ->check(CLI::NonNegativeNumber);
  app.add_option(
         "--quad-precision", o->quad_precision,
         "Polish the metric and lay it out in quadruple precision: when-needed (genus >= 2: a "
         "domain reaching beyond 10; genus 0: a double layout missing 1e-10; genus 1: a double atlas or lattice "
         "missing its targets) or always")
      ->check(CLI::IsMember({"when-needed", "always"}))
      ->capture_default_str();
  app.add_option("--group-path", o->group_path,
                 "Genus >= 2: the Fuchsian group from the developed domain, and when that misses the 1e-9 side "
                 "target beyond reach 10 from words in a compact domain's side maps, before other base points are "
                 "tried (when-needed); from the words always (words; with the quadruple-precision metric); or from "
                 "the developed domain only, other base points tried when it misses (direct)")
      ->check(CLI::IsMember({"when-needed", "words", "direct"}))
      ->capture_default_str();
  app.add_option("--layers", o->layers, "Universal cover: group elements up to this word length")
      ->check(CLI::Range(0, 6))
      ->capture_default_str();
  app.add_option("--min-tile-size", o->min_tile_size,
                 "Universal cover: neither draw nor extend tiles whose drawn size in the Poincaré disk (radius 1) is "
                 "below this")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app.add_flag("--no-viewer", o->no_viewer, "Do not write viewer.html (the interactive page, docs/viewer.md)");
  app.add_option("-o,--output", o->output, "Output folder")->capture_default_str();
  return [o, &global]() {
    const Stopwatch started;
    const SurfaceWithMetric input = load_surface_with_metric(o->input, o->flow, global);
    const double load_seconds = started.seconds();
    const Surface& surface = input.surface;

    StructureOptions options;
    if (o->flow.scheme_given) options.scheme = conformal_scheme_from_name(o->flow.scheme);
    options.flow = flow_options(o->flow, global);
    options.metric_source = metric_source(o->flow);
    // A vertex of the file, which the surface may have renumbered (unreferenced vertices dropped).
    auto surface_vertex = [&](const char* flag, long long file_index) {
      const auto& file_vertex = surface.input_vertex;
      const auto found = std::find(file_vertex.begin(), file_vertex.end(), Index(file_index));
      if (found == file_vertex.end())
        throw InputError(location_prefix(o->input.mesh_path) + flag + " " + std::to_string(file_index) +
                         " is not a vertex of the surface (it has " + std::to_string(surface.mesh.vertex_count()) +
                         " vertices)");
      return Index(found - file_vertex.begin());
    };
    if (o->base_vertex) options.base_vertex = surface_vertex("--base-vertex", *o->base_vertex);
    if (o->puncture_vertex) options.puncture_vertex = surface_vertex("--puncture-vertex", *o->puncture_vertex);
    options.quad_precision = quad_precision_from_name(o->quad_precision);
    options.group_path = group_path_from_name(o->group_path);
    options.cover = {o->layers, o->min_tile_size};
    options.progress = [&global](std::string_view stage, double) {
      end_progress(global);
      if (!global.quiet) std::fprintf(stderr, "structure: %.*s\n", int(stage.size()), stage.data());
    };

    SurfaceStructure s;
    try {
      s = surface_structure(surface.mesh, input.lengths, options, surface.positions);
    } catch (const InputError& e) {
      throw InputError(location_prefix(o->input.mesh_path) + e.what());
    }
    end_progress(global);
    print_warnings(s.warnings, global);
    if (!s.ok()) throw SolverError(location_prefix(o->input.mesh_path) + s.reason);

    render::StructureOutputOptions outputs;
    outputs.seconds["load"] = load_seconds;
    outputs.started = started;
    outputs.viewer = !o->no_viewer;
    outputs.input_positions = surface.positions;
    write_structure_outputs(s, o->output, outputs);
    if (!global.quiet) print_summary(o->output, s, started.seconds());
    return 0;
  };
}

}  // namespace erlangen::cli
