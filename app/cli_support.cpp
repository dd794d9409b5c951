#include "cli_support.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/write_mesh.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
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
  const PolygonSoup soup = read_mesh(input.mesh_path);
  print_warnings(soup.warnings, global);
  SurfaceBuildOptions options;
  if (!input.component.empty()) options = component_choice_from_string(input.component);
  options.reject_degenerate_faces = reject_degenerate_faces;
  Surface surface = build_surface(soup, options);
  print_warnings(surface.warnings, global);
  return surface;
}

void add_flow_flags(CLI::App& command, FlowFlags& flags) {
  command.add_option("--scheme", flags.scheme,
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
  command.add_option("--lengths", flags.lengths_path,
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

nlohmann::json flow_summary_json(const FlowResult& flow) {
  nlohmann::json j;
  j["method"] = flow_method_name(flow.method);
  j["converged"] = flow.converged();
  j["status"] = flow_status_name(flow.status);
  j["reason"] = flow.reason;
  j["iterations"] = flow.iterations;
  j["max_curvature_error"] = flow.max_curvature_error;
  j["total_area"] = flow.total_area;
  j["seconds"] = flow.seconds;
  if (!flow.linear_solver.empty()) j["linear_solver"] = flow.linear_solver;
  j["flips"] = flow.flips;
  j["input_delaunay_flips"] = flow.input_delaunay_flips;
  j["symbolic_analyses"] = flow.symbolic_analyses;
  j["factorizations"] = flow.factorizations;
  j["cg_iterations"] = flow.cg_iterations;
  nlohmann::json history = nlohmann::json::array();
  for (const FlowIterate& it : flow.history)
    history.push_back({{"iteration", it.iteration},
                       {"max_curvature_error", it.max_curvature_error},
                       {"energy", it.energy},
                       {"step", it.step},
                       {"seconds", it.seconds}});
  j["history"] = std::move(history);
  return j;
}

nlohmann::json common_refinement_json(const CommonRefinement& r, bool used) {
  return {{"used", used},
          {"valid", r.valid},
          {"reason", r.reason},
          {"vertices", r.mesh.vertex_count()},
          {"edges", r.mesh.edge_count()},
          {"faces", r.mesh.face_count()},
          {"crossings", r.crossings.size()},
          {"pieces", r.pieces},
          {"coincident_edges", r.coincident_edges},
          {"longest_route", r.longest_route},
          {"max_curvature_error", r.max_curvature_error},
          {"area", r.area},
          {"max_length_mismatch", r.max_length_mismatch},
          {"max_input_length_mismatch", r.max_input_length_mismatch},
          {"shortest_edge", r.shortest_edge},
          {"longest_edge", r.longest_edge},
          {"tracking_seconds", r.tracking_seconds},
          {"geometry_seconds", r.geometry_seconds}};
}

nlohmann::json uniformization_json(const Uniformization& u, const FlowFlags& flags) {
  nlohmann::json j = flow_summary_json(u.flow);
  j["geometry"] = background_name(u.background);
  j["scheme"] = conformal_scheme_name(u.scheme);
  j["tolerance"] = flags.tolerance;
  j["metric_source"] = flags.lengths_path.empty() ? "positions" : "lengths";
  const double chi = u.mesh.euler_characteristic();
  if (u.background == Background::Hyperbolic) j["expected_area"] = -2 * std::numbers::pi * chi;
  j["surface"] = {{"vertices", u.mesh.vertex_count()},
                  {"edges", u.mesh.edge_count()},
                  {"faces", u.mesh.face_count()},
                  {"genus", u.genus},
                  {"euler_characteristic", int(chi)}};
  if (u.scheme == ConformalScheme::CirclePacking)
    j["fit"] = {{"max_relative_length_error", u.packing.max_relative_length_error},
                {"mean_relative_length_error", u.packing.mean_relative_length_error},
                {"clamped_edges", u.packing.clamped_edges},
                {"reduced_vertices", u.packing.reduced_vertices}};
  else
    j["fit"] = nullptr;  // vertex scaling starts from the input metric itself
  if (u.straightened) {
    const StraightenedMetric& s = *u.straightened;
    j["straightening"] = {{"valid", s.valid},
                          {"reason", s.reason},
                          {"flips", s.flips},
                          {"moved_edges", s.moved_edges},
                          {"longest_path", s.longest_path},
                          {"max_curvature_error", s.max_curvature_error},
                          {"area", s.area},
                          {"invalid_faces", s.invalid_faces.size()},
                          {"tracking_seconds", s.tracking_seconds},
                          {"straightening_seconds", s.straightening_seconds}};
  } else {
    j["straightening"] = nullptr;  // no flips (or no converged metric to straighten)
  }
  if (u.refinement) {
    j["common_refinement"] = common_refinement_json(*u.refinement, uses_common_refinement(u));
  } else {
    j["common_refinement"] = nullptr;  // not needed: no flips, or the straightened input is valid
  }
  j["conformal_accuracy"] = {{"max_log_cross_ratio_error", u.accuracy.max_log_cross_ratio_error},
                             {"mean_log_cross_ratio_error", u.accuracy.mean_log_cross_ratio_error},
                             {"compared_edges", u.accuracy.compared_edges},
                             {"interior_edges", u.accuracy.interior_edges}};
  if (u.double_report) {
    const DoubleCoverReport& d = *u.double_report;
    j["double_cover"] = {{"genus", d.genus},
                         {"original_faces", d.original_faces},
                         {"mirror_symmetry_error", d.mirror_symmetry_error},
                         {"boundary_geodesic_curvature", d.boundary_geodesic_curvature}};
  } else {
    j["double_cover"] = nullptr;
  }
  j["files"] = nlohmann::json::array();
  return j;
}

bool uses_common_refinement(const Uniformization& u) {
  return u.flow.converged() && u.mesh_lengths.size() != u.mesh.edge_count() && u.refinement && u.refinement->valid;
}

void require_usable_metric(const Uniformization& u, bool accepts_refinement) {
  const FlowResult& flow = u.flow;
  if (!flow.converged())
    throw SolverError("the flow did not converge (" + std::string(flow_status_name(flow.status)) + "): " + flow.reason);
  if (accepts_refinement && uses_common_refinement(u)) return;
  if (u.mesh_lengths.size() != u.mesh.edge_count())
    throw SolverError("the vertex-scaling flow flipped " + std::to_string(flow.flips) + " edges and " +
                      (u.straightened ? u.straightened->reason : std::string("the input's edges were not straightened")) +
                      (u.refinement && !u.refinement->valid ? "; the common refinement failed too: " + u.refinement->reason
                                                            : std::string()) +
                      "; use --scheme vertex-scaling-fixed or circle-packing");
}

std::vector<Vec3> common_refinement_positions(const CommonRefinement& r, const HalfedgeMesh& closed,
                                              const std::vector<Vec3>& closed_positions) {
  std::vector<Vec3> positions(closed_positions.begin(), closed_positions.begin() + r.input_vertices);
  for (const RefinementCrossing& x : r.crossings)
    positions.push_back((1 - x.s) * closed_positions[std::size_t(closed.tail(2 * x.input_edge))] +
                        x.s * closed_positions[std::size_t(closed.head(2 * x.input_edge))]);
  return positions;
}

std::vector<std::string> write_common_refinement(const std::filesystem::path& folder, const CommonRefinement& r,
                                                 const std::vector<Vec3>& positions) {
  write_obj((folder / "common_refinement.obj").string(), positions, r.mesh.triangles());
  PiecewiseFile faces((folder / "common_refinement_faces.txt").string());
  faces.text += "# per face of common_refinement.obj: the input face (of the closed mesh the flow ran on) and the final "
                "triangulation's face it lies in\n";
  for (Index f = 0; f < r.mesh.face_count(); ++f) {
    faces.text += std::to_string(r.input_face[std::size_t(f)]) + ' ' + std::to_string(r.final_face[std::size_t(f)]) + '\n';
    faces.flush_when_full();
  }
  faces.close();
  return {"common_refinement.obj", "common_refinement_faces.txt"};
}

}  // namespace erlangen::cli
