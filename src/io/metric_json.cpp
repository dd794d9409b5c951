#include "erlangen/io/metric_json.hpp"

#include <numbers>

namespace erlangen {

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
  const FlowTimings& t = flow.timings;
  j["timings"] = {{"triangulation", t.triangulation},
                  {"curvature", t.curvature},
                  {"hessian", t.hessian},
                  {"symbolic_analysis", t.symbolic_analysis},
                  {"numeric_factorization", t.numeric_factorization},
                  {"solves", t.solves}};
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

nlohmann::json uniformization_json(const Uniformization& u, double tolerance, MetricSource source) {
  nlohmann::json j = flow_summary_json(u.flow);
  j["geometry"] = background_name(u.background);
  j["scheme"] = conformal_scheme_name(u.scheme);
  j["length_scale"] = u.length_scale;
  j["tolerance"] = tolerance;
  j["metric_source"] = metric_source_name(source);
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
  else j["fit"] = nullptr;  // vertex scaling starts from the input metric itself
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
    j["common_refinement"] = common_refinement_json(*u.refinement, u.uses_common_refinement());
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

}  // namespace erlangen
