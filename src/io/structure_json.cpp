#include "erlangen/io/structure_json.hpp"

#include "erlangen/hyperbolic/klein.hpp"
#include "erlangen/io/metric_json.hpp"
#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/io/write_mesh.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace erlangen {

namespace {

nlohmann::json complex_json(std::complex<double> z) { return {z.real(), z.imag()}; }
nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}
template <typename T>
nlohmann::json matrix_json(const std::array<std::array<T, 2>, 2>& m) {
  return {{m[0][0], m[0][1]}, {m[1][0], m[1][1]}};
}

nlohmann::json su11_json(std::complex<double> a, std::complex<double> b) {
  return {{{a.real(), a.imag()}, {b.real(), b.imag()}}, {{b.real(), -b.imag()}, {a.real(), -a.imag()}}};
}

nlohmann::json topology_json(const SurfaceStructure& s, const CanonicalBasis* basis) {
  nlohmann::json t = {{"vertices", s.vertices},
                      {"faces", s.faces},
                      {"genus", s.genus},
                      {"boundary_loops", s.boundary_loops},
                      {"doubled", s.doubled}};
  if (basis) t["refined_faces"] = basis->refined.mesh.face_count();
  return t;
}

nlohmann::json metric_flow_json(const SurfaceStructure& s) {
  nlohmann::json flow = uniformization_json(*s.metric, s.tolerance, s.metric_source);
  flow.erase("history");
  flow.erase("files");
  flow["length_scale"] = s.length_scale * s.metric->length_scale;
  return flow;
}

// The summary of one of the two atlases; the charts' coordinates go to atlas.json. `klein` picks
// the real projective atlas (homogeneous Klein coordinates).
nlohmann::json atlas_summary_json(const HyperbolicAtlas& atlas, const FuchsianGroup& group, bool klein) {
  nlohmann::json charts = nlohmann::json::array();
  for (const AtlasChart& c : atlas.charts)
    charts.push_back({{"name", c.name},
                      {"faces", c.faces.size()},
                      {"vertices", c.vertices.size()},
                      {"injective", c.injective},
                      {"seam_mismatch", c.seam_mismatch}});
  nlohmann::json transitions = nlohmann::json::array();
  for (const AtlasTransition& t : atlas.transitions) {
    nlohmann::json entry = {{"from", t.from}, {"to", t.to}, {"word", word_string(group, t.word)}};
    if (klein) {
      entry["klein"] = matrix_json(t.map);
    } else {
      const Su11Lift lift = su11_lift(t.quad_map);
      entry["su11"] = su11_json(lift.a, lift.b);
    }
    entry["shared_faces"] = t.shared_faces;
    entry["shared_vertices"] = t.shared_vertices;
    entry["residual"] = klein ? t.klein_residual : t.residual;
    transitions.push_back(entry);
  }
  return {{"kind", klein ? "klein" : "hyperbolic"},
          {"charts", charts},
          {"transitions", transitions},
          {"covers_every_face", atlas.covers_every_face},
          {"uncovered_faces", atlas.uncovered_faces},
          {"base_radius", atlas.base_radius},
          {"patches", atlas.patches},
          {"all_injective", atlas.all_injective},
          {"placement", atlas.word_placement ? "words" : "layout"},
          {"max_transition_residual", klein ? atlas.max_klein_transition_residual : atlas.max_transition_residual}};
}

void hyperbolic_json(nlohmann::json& j, const SurfaceStructure& s, const HyperbolicStructure& h) {
  j["topology"] = topology_json(s, &h.basis);
  j["geometry"] = background_name(s.metric->background);
  nlohmann::json flow = metric_flow_json(s);
  if (h.quad_polish)
    flow["quad_polish"] = {{"converged", h.quad_polish->converged},
                           {"steps", h.quad_polish->steps},
                           {"max_curvature_before", h.quad_polish->max_curvature_before},
                           {"max_curvature_after", h.quad_polish->max_curvature_after},
                           {"max_relative_change", h.quad_polish->max_relative_change},
                           {"seconds", h.quad_polish->seconds}};
  j["flow"] = flow;
  nlohmann::json attempts = nlohmann::json::array();
  for (const BaseVertexAttempt& a : h.attempts) {
    nlohmann::json entry = {{"base_vertex", a.base_vertex},
                            {"reach", a.reach},
                            {"max_side_mismatch", a.max_side_mismatch},
                            {"quad_lengths", a.quad_lengths},
                            {"group_path", a.words ? "words" : "direct"}};
    if (a.atlas_built)
      entry["atlas"] = {{"all_injective", a.atlas_all_injective},
                        {"covers_every_face", a.atlas_covers_every_face},
                        {"max_transition_residual", a.atlas_max_residual}};
    attempts.push_back(entry);
  }
  const LoopShortening& shortening = h.shortening;
  j["fundamental_group"] = {{"generators", h.basis.names},
                            {"relation", relation_string(s.genus)},
                            {"base_vertex", h.basis.base_vertex},
                            {"base_vertex_attempts", attempts},
                            {"hyperbolic_shortening",
                             {{"replaced", shortening.replaced},
                              {"passes", shortening.passes},
                              {"verified", shortening.verified},
                              {"total_length_before", shortening.total_length_before},
                              {"total_length_after", shortening.total_length_after}}}};
  const FuchsianGroup& group = h.group;
  nlohmann::json generators = nlohmann::json::array();
  for (std::size_t g = 0; g < group.generators.size(); ++g) {
    // From the quadruple-precision matrix: at genus >= 5 the double one's entries reach 1e10 and
    // its determinant, which mobius_from_klein divides by, is noise.
    const Su11Lift lift = su11_lift(group.quad_generators[g]);
    // The paper's form: a = u / s, b = -u z0 / s, so e^{i theta} = a / conj(a), z0 = -b / a.
    const std::complex<double> u = lift.a / std::abs(lift.a), rotation = u * u;
    const std::complex<double> z0 = -lift.b / lift.a;
    generators.push_back({{"name", group.names[g]},
                          {"poincare", {{"rotation", complex_json(rotation)}, {"z0", complex_json(z0)}}},
                          {"su11", su11_json(lift.a, lift.b)},
                          {"klein", matrix_json(group.generators[g])},
                          {"trace", lift.trace},
                          {"translation_length", lift.translation_length}});
  }
  j["fuchsian_group"] = generators;
  j["relation_residual"] = group.relation_residual;
  nlohmann::json word_group = nullptr;
  if (h.word_group) {
    const WordGroupReport& w = *h.word_group;
    word_group = {{"ok", w.outcome.ok()},
                  {"reason", w.outcome.ok() ? std::string() : w.outcome.reason},
                  {"compact_base_vertex", w.compact_base_vertex},
                  {"compact_reach", w.compact_reach},
                  {"crossing_runs", w.crossing_runs},
                  {"max_crossing_mismatch", w.max_crossing_mismatch},
                  {"max_word_length", w.max_word_length},
                  {"max_side_mismatch", w.max_side_mismatch},
                  {"relation_residual", w.relation_residual},
                  {"seconds", w.seconds}};
    if (!w.used) word_group["used"] = false;
  }
  const std::vector<CoverTile>& tiles = h.cover.tiles;
  j["layout"] = {{"max_side_mismatch", group.max_side_mismatch},
                 {"max_relative_edge_error", h.layout.max_relative_edge_error},
                 {"domain_area", s.metric->flow.total_area},
                 {"reach", h.reach},
                 {"lengths_precision", h.quad_lengths ? "quad" : "double"},
                 {"group_path", h.word_group && h.word_group->used ? "words" : "direct"},
                 {"word_group", word_group},
                 {"tiles", tiles.size()}};
  j["universal_cover"] = {{"tiles", tiles.size()},
                          {"layers", h.cover_options.layers},
                          {"min_tile_size", h.cover_options.min_tile_size},
                          {"candidates", h.cover.candidates},
                          {"shared_sides", h.cover.shared_sides},
                          {"max_shared_side_mismatch", h.cover.max_shared_side_mismatch},
                          {"placement", h.cover.placement},
                          {"seconds", h.cover.seconds}};
  j["geodesic_domain"] = {{"area", h.geodesic.area},
                          {"interior_angles", h.geodesic.interior_angles},
                          {"max_side_mismatch", h.geodesic.max_side_mismatch},
                          {"placement", h.placement ? "words" : "layout"}};
  // The real projective atlas is `atlas` for every genus; for genus >= 2 it is the Klein atlas
  // induced by the hyperbolic one.
  j["atlas"] = atlas_summary_json(h.atlas, group, true);
  j["hyperbolic_atlas"] = atlas_summary_json(h.atlas, group, false);
}

void flat_json(nlohmann::json& j, const SurfaceStructure& s, const FlatStructure& f) {
  const Uniformization& metric = *s.metric;
  j["topology"] = topology_json(s, &f.basis);
  j["geometry"] = background_name(metric.background);
  nlohmann::json flow = metric_flow_json(s);
  j["fundamental_group"] = {{"generators", f.basis.names},
                            {"relation", relation_string(f.basis.genus)},
                            {"base_vertex", f.basis.base_vertex}};
  const FlatLattice& lattice = f.lattice;
  const HolomorphicFormModulus& holomorphic = f.holomorphic;
  const std::complex<double> w1 = lattice.w1, w2 = lattice.w2;
  const auto& M = lattice.reduced.matrix;
  const std::complex<double> reduced_w1 = double(M[1][0]) * w2 + double(M[1][1]) * w1;
  const std::complex<double> reduced_w2 = double(M[0][0]) * w2 + double(M[0][1]) * w1;
  j["lattice"] = {{"periods", {complex_json(w1), complex_json(w2)}},
                  {"w2_negated", lattice.w2_negated},
                  {"tau_unreduced", complex_json(lattice.tau)},
                  {"tau", complex_json(lattice.reduced.tau)},
                  {"sl2z", matrix_json(lattice.reduced.matrix)},
                  {"reduced_periods", {complex_json(reduced_w1), complex_json(reduced_w2)}},
                  {"tau_holomorphic_form", complex_json(holomorphic.reduced.tau)},
                  {"tau_holomorphic_form_unreduced", complex_json(holomorphic.tau)},
                  {"sl2z_holomorphic_form", matrix_json(holomorphic.reduced.matrix)},
                  {"tau_difference", std::abs(lattice.reduced.tau - holomorphic.reduced.tau)},
                  {"max_side_mismatch", lattice.max_side_mismatch},
                  {"max_rotation_error", lattice.max_rotation_error},
                  {"holomorphic_form",
                   {{"periods", matrix_json(holomorphic.periods)},
                    {"dirichlet", matrix_json(holomorphic.dirichlet)},
                    {"wedge", matrix_json(holomorphic.wedge)},
                    {"harmonic_residual", holomorphic.harmonic_residual}}}};
  if (f.quad_polish)
    flow["quad_polish"] = {
        {"used", true},
        {"double_shortfall", f.double_shortfall.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.double_shortfall)},
        {"double_layout_edge_error", f.double_layout_edge_error},
        {"initial_max_curvature", f.quad_polish->initial_max_curvature},
        {"max_curvature", f.quad_polish->max_curvature},
        {"max_correction", f.quad_polish->max_correction},
        {"steps", f.quad_polish->steps}};
  else
    flow["quad_polish"] = {{"used", false},
                           {"double_shortfall", nullptr},
                           {"double_layout_edge_error", f.double_layout_edge_error},
                           {"initial_max_curvature", 0},
                           {"max_curvature", 0},
                           {"max_correction", 0},
                           {"steps", 0}};
  j["flow"] = flow;
  j["layout"] = {{"max_relative_edge_error", f.layout_edge_error},
                 {"lengths_precision", f.quad_precision ? "quad" : "double"},
                 {"domain_area", metric.flow.total_area},
                 {"lattice_area", std::abs((std::conj(w1) * w2).imag())},
                 {"tiles", 9}};
  nlohmann::json charts = nlohmann::json::array(), transitions = nlohmann::json::array();
  for (const AffineChart& chart : f.atlas.charts)
    charts.push_back({{"name", chart.name},
                      {"vertices", chart.vertices.size()},
                      {"faces", chart.faces.size()},
                      {"folded_faces", chart.folded_faces.size()}});
  for (const AffineTransition& tr : f.atlas.transitions)
    transitions.push_back({{"from", tr.from},
                           {"to", tr.to},
                           {"lattice", {tr.lattice[0], tr.lattice[1]}},
                           {"matrix", matrix_json(tr.matrix)},
                           {"shared_vertices", tr.shared_vertices},
                           {"max_residual", tr.max_residual}});
  j["atlas"] = {{"kind", "affine"},
                {"charts", charts},
                {"transitions", transitions},
                {"max_transition_residual", f.atlas.max_transition_residual},
                {"uncovered_faces", f.atlas.uncovered_faces},
                {"folded_faces", f.atlas.folded_faces}};
  if (s.doubled) {
    // Where the input sits in the double: its faces, and its boundary curves with their flat
    // lengths and geodesic curvature.
    nlohmann::json curves = nlohmann::json::array();
    for (const FlatBoundaryCurve& curve : f.boundary_curves)
      curves.push_back({{"length", curve.length},
                        {"closed", curve.closed},
                        {"max_geodesic_curvature", curve.max_geodesic_curvature},
                        {"vertices", curve.vertices}});
    Index refined_original = 0;
    for (char o : f.original_face) refined_original += o;
    j["double"] = {{"genus", f.basis.genus},
                   {"faces", s.closed_mesh().face_count()},
                   {"original_faces", metric.double_cover->original_face_count},
                   {"original_half", "faces [0, original_faces) of the double; refined faces by input_face"},
                   {"refined_original_faces", refined_original},
                   {"boundary_curves", curves}};
  }
}

void spherical_json(nlohmann::json& j, const SurfaceStructure& s, const SphericalStructure& sp) {
  const SphericalUniformization& map = sp.map;
  const bool refined = map.refinement_used;
  j["topology"] = topology_json(s, nullptr);
  j["geometry"] = "spherical";
  nlohmann::json flow = flow_summary_json(map.flow);
  flow.erase("history");
  flow["scheme"] =
      conformal_scheme_name(map.delaunay_flips ? ConformalScheme::VertexScaling : ConformalScheme::VertexScalingFixed);
  flow["flip_policy"] = sphere_flip_policy_name(sp.flip_policy);
  flow["fixed_flow_failure"] =
      map.fixed_flow_failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(map.fixed_flow_failure);
  flow["tolerance"] = s.tolerance;
  flow["metric_source"] = metric_source_name(s.metric_source);
  flow["length_scale"] = s.length_scale;
  flow["subdivisions"] = sp.subdivisions;
  flow["puncture_vertex"] = map.puncture_vertex;
  flow["puncture_attempts"] = map.puncture_attempts;
  flow["earlier_punctures_failure"] =
      map.earlier_punctures_failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(map.earlier_punctures_failure);
  flow["link_vertices"] = map.link_vertices;
  flow["start_blend"] = map.start_blend;
  flow["quad_polish"] = {{"used", map.quad_precision},
                         {"double_layout_edge_error", map.double_layout_edge_error},
                         {"initial_max_curvature", map.flat_curvature_in_quad},
                         {"max_curvature", map.polished_flat_curvature},
                         {"max_correction", map.quad_polish_correction},
                         {"steps", map.quad_polish_steps}};
  if (map.refinement) {
    nlohmann::json r = common_refinement_json(map.refinement->disk, map.refinement_used);
    // The closed refinement (the disk's and the puncture's star), which the atlas and figure use.
    r["sphere_vertices"] = map.refinement->mesh.vertex_count();
    r["sphere_faces"] = map.refinement->mesh.face_count();
    r["inverted_pieces"] = map.refinement->inverted_pieces;
    r["subdivided_pieces"] = map.refinement->subdivided_pieces;
    r["subdivision_rounds"] = map.refinement->subdivision_rounds;
    r["seconds"] = map.refinement->seconds;
    flow["common_refinement"] = r;
  } else {
    flow["common_refinement"] = nullptr;  // not needed: no flips, or the straight drawing folds nowhere
  }
  j["flow"] = flow;
  j["conformal_map"] = {
      {"angle_error",
       {{"mean", map.angle_distortion.mean}, {"max", map.angle_distortion.max}, {"rms", map.angle_distortion.rms}}},
      {"max_log_cross_ratio_error", map.max_log_cross_ratio_error},
      {"cross_ratio_edges", map.cross_ratio_edges},
      {"interior_edges", sp.closed.edge_count()},
      {"inverted_faces", map.inverted_faces},
      {"straight_inverted_faces", map.straight_inverted_faces},
      {"drawn_on", refined ? "common_refinement" : "input"},
      {"centroid", vec_json(map.centroid)},
      {"centroid_norm", map.centroid.norm()},
      {"centering_iterations", map.centering_iterations},
      {"max_layout_edge_error", map.max_layout_edge_error}};
  nlohmann::json charts = nlohmann::json::array();
  for (const CubeChart& chart : sp.atlas.charts)
    charts.push_back({{"name", chart.name},
                      {"axis", vec_json(chart.axis)},
                      {"projection", matrix_json(chart.projection)},
                      {"faces", chart.faces.size()},
                      {"vertices", chart.vertex_count},
                      {"flipped_faces", chart.flipped_faces}});
  nlohmann::json transitions = nlohmann::json::array();
  for (const ChartTransition& transition : sp.atlas.transitions)
    transitions.push_back({{"from", sp.atlas.charts[transition.from].name},
                           {"to", sp.atlas.charts[transition.to].name},
                           {"matrix", matrix_json(transition.matrix)},
                           {"shared_vertices", transition.shared_vertices},
                           {"max_residual", transition.max_residual}});
  j["atlas"] = {{"kind", "projective_cube"},
                {"surface", refined ? "common_refinement" : "input"},
                {"charts", charts},
                {"transitions", transitions},
                {"max_transition_residual", sp.atlas.max_transition_residual}};
  if (s.doubled) {
    nlohmann::json curves = nlohmann::json::array();
    for (const SphereBoundaryCurve& c : sp.boundary_curves)
      curves.push_back({{"vertices", c.vertices},
                        {"plane_normal", vec_json(c.plane_normal)},
                        {"max_distance_from_great_circle", c.max_distance_from_great_circle},
                        {"original_faces_on_normal_side", c.original_faces_on_normal_side},
                        {"max_mirror_symmetry_error", c.max_mirror_symmetry_error}});
    j["double"] = {{"genus", 0},
                   {"vertices", sp.double_cover->mesh.vertex_count()},
                   {"faces", sp.double_cover->mesh.face_count()},
                   {"original_faces", sp.double_cover->original_face_count},
                   {"original_face_range", {0, sp.double_cover->original_face_count}},
                   {"boundary_curves", curves}};
  }
}

// A number in std::to_chars' shortest round-trip form (as the mesh writers), so it reads back
// bitwise equal; a whole double keeps its ".0" and a non-finite one is null, as nlohmann's dump().
void append_json_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
  if (std::string_view(buf, std::size_t(r.ptr - buf)).find_first_of(".e") == std::string_view::npos) out += ".0";
}

void append_index(std::string& out, Index v) {
  char buf[16];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// `flush_when_full` hands the text to the file now and then (PiecewiseFile).
template <typename Value, typename Append>
void append_json_array(PiecewiseFile& file, const std::vector<Value>& values, const Append& append) {
  file.text += '[';
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) file.text += ',';
    append(file.text, values[k]);
    file.flush_when_full();
  }
  file.text += ']';
}

}  // namespace

nlohmann::json structure_json(const SurfaceStructure& s, const std::vector<std::string>& files,
                              const std::map<std::string, double>& seconds) {
  nlohmann::json j;
  nlohmann::json times(seconds);
  if (const HyperbolicStructure* h = s.hyperbolic()) {
    hyperbolic_json(j, s, *h);
  } else if (const FlatStructure* f = s.flat()) {
    flat_json(j, s, *f);
  } else if (const SphericalStructure* sp = s.spherical()) {
    spherical_json(j, s, *sp);
    times["refinement"] = sp->map.refinement ? nlohmann::json(sp->map.refinement->seconds) : nlohmann::json(nullptr);
  }
  j["files"] = files;
  j["seconds"] = times;
  return j;
}

// Per chart: its faces, its vertices and their coordinates in both disks, in the document
// nlohmann's dump() gives (keys in order, no spaces), written as text directly: it holds a few
// numbers per face in small arrays, whose DOM would cost more to build, dump and free than the
// writing itself.
void write_atlas_json(const std::string& path, const HyperbolicAtlas& atlas) {
  PiecewiseFile file(path);
  file.text += "{\"charts\":[";
  for (std::size_t i = 0; i < atlas.charts.size(); ++i) {
    const AtlasChart& c = atlas.charts[i];
    if (i) file.text += ',';
    file.text += "{\"faces\":";
    append_json_array(file, c.faces, append_index);
    file.text += ",\"klein\":";
    append_json_array(file, c.coordinates, [](std::string& text, const HyperboloidPoint& p) {
      const Eigen::Vector3d k = klein_homogeneous(p);
      text += '[', append_json_number(text, k.x()), text += ',', append_json_number(text, k.y());
      text += ',', append_json_number(text, k.z()), text += ']';
    });
    file.text += ",\"name\":" + nlohmann::json(c.name).dump();
    // The chart's origin in the layout's coordinates: a transition's matrix is
    // origin_to^-1 eta(word) origin_from.
    file.text += ",\"origin\":" + matrix_json(c.origin.cast<double>()).dump();
    file.text += ",\"poincare\":";
    append_json_array(file, c.coordinates, [](std::string& text, const HyperboloidPoint& p) {
      const std::complex<double> z = hyperboloid_to_poincare(p);
      text += '[', append_json_number(text, z.real()), text += ',', append_json_number(text, z.imag()), text += ']';
    });
    file.text += ",\"vertices\":";
    append_json_array(file, c.vertices, append_index);
    file.text += '}';
  }
  file.text += "]}\n";
  file.close();
}

std::vector<std::string> write_common_refinement(const std::filesystem::path& folder, const CommonRefinement& r,
                                                 const std::vector<Vec3>& positions) {
  write_obj((folder / "common_refinement.obj").string(), positions, r.mesh.triangles());
  PiecewiseFile faces((folder / "common_refinement_faces.txt").string());
  faces.text +=
      "# per face of common_refinement.obj: the input face (of the closed mesh the flow ran on) and the final "
      "triangulation's face it lies in\n";
  for (Index f = 0; f < r.mesh.face_count(); ++f) {
    faces.text +=
        std::to_string(r.input_face[std::size_t(f)]) + ' ' + std::to_string(r.final_face[std::size_t(f)]) + '\n';
    faces.flush_when_full();
  }
  faces.close();
  return {"common_refinement.obj", "common_refinement_faces.txt"};
}

}  // namespace erlangen
