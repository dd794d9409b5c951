// erlangen structure MESH -o OUT: the whole pipeline for genus >= 2 (paper §4): canonical basis,
// hyperbolic uniformization metric on the refined mesh, the fundamental domain laid out in the
// hyperbolic plane, the Fuchsian group, a finite portion of the universal cover, and the figures.
#include "cli_support.hpp"
#include "commands.hpp"
#include "spherical_structure.hpp"
#include "structure_flat.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/flow/quad_polish.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/hyperbolic/klein.hpp"
#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/render/geodesic_domain_figure.hpp"
#include "erlangen/render/surface_figure.hpp"
#include "erlangen/topology/refined_metric.hpp"
#include "erlangen/render/universal_cover_figure.hpp"
#include "erlangen/structure/atlas.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/structure/geodesic_domain.hpp"
#include "erlangen/structure/universal_cover.hpp"
#include "erlangen/structure/word_group.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"
#include "erlangen/topology/homotopy_basis.hpp"
#include "erlangen/topology/loop_shortening.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <numbers>
#include <optional>
#include <string_view>

namespace erlangen::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

nlohmann::json su11_json(std::complex<double> a, std::complex<double> b) {
  return {{{a.real(), a.imag()}, {b.real(), b.imag()}}, {{b.real(), -b.imag()}, {a.real(), -a.imag()}}};
}

// The summary of one of the two atlases for structure.json; the charts' coordinates go to
// atlas.json. `klein` picks the real projective atlas (homogeneous Klein coordinates).
nlohmann::json atlas_summary_json(const HyperbolicAtlas& atlas, const FuchsianGroup& group, bool klein) {
  nlohmann::json charts = nlohmann::json::array();
  for (const AtlasChart& c : atlas.charts)
    charts.push_back({{"name", c.name}, {"faces", c.faces.size()}, {"vertices", c.vertices.size()},
                      {"injective", c.injective}, {"seam_mismatch", c.seam_mismatch}});
  nlohmann::json transitions = nlohmann::json::array();
  for (const AtlasTransition& t : atlas.transitions) {
    nlohmann::json entry = {{"from", t.from}, {"to", t.to}, {"word", word_string(group, t.word)}};
    if (klein)
      entry["klein"] = matrix_json(t.map);
    else {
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

// Per chart: its faces, its vertices and their coordinates in both disks, in the document
// nlohmann's dump() gave (keys in order, no spaces), written as text directly: at 1M faces it holds
// ~5M numbers in ~1M two- and three-element arrays, whose DOM took ~0.5 s to build, dump and free.
// Numbers in std::to_chars' shortest round-trip form (as the mesh writers), so they read back
// bitwise equal; a whole double keeps its ".0", as in dump().
void append_json_number(std::string& out, double x) {
  if (!std::isfinite(x)) {  // as dump()
    out += "null";
    return;
  }
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
  if (std::string_view(buf, std::size_t(r.ptr - buf)).find_first_of(".e") == std::string_view::npos) out += ".0";
}

// `flush_when_full` hands the text to the file now and then (PiecewiseFile), so that the whole
// document (55 MB at 1M faces, written while the figures' thread draws) is never in memory at once.
template <typename Number, typename Append, typename Flush>
void append_json_array(std::string& out, const std::vector<Number>& values, const Append& append, const Flush& flush_when_full) {
  out += '[';
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) out += ',';
    append(out, values[k]);
    flush_when_full();
  }
  out += ']';
}

void write_atlas_coordinates(const std::string& path, const HyperbolicAtlas& atlas) {
  PiecewiseFile file(path);
  std::string& out = file.text;
  out += "{\"charts\":[";
  const auto flush_when_full = [&file] { file.flush_when_full(); };
  for (std::size_t i = 0; i < atlas.charts.size(); ++i) {
    const AtlasChart& c = atlas.charts[i];
    auto append_index = [](std::string& text, Index v) {
      char buf[16];
      text.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    };
    if (i) out += ',';
    out += "{\"faces\":";
    append_json_array(out, c.faces, append_index, flush_when_full);
    out += ",\"klein\":";
    append_json_array(out, c.coordinates, [](std::string& text, const HyperboloidPoint& p) {
      const Eigen::Vector3d k = klein_homogeneous(p);
      text += '[', append_json_number(text, k.x()), text += ',', append_json_number(text, k.y());
      text += ',', append_json_number(text, k.z()), text += ']';
    }, flush_when_full);
    out += ",\"name\":" + nlohmann::json(c.name).dump();
    // The chart's origin in the layout's coordinates: a transition's matrix is
    // origin_to^-1 eta(word) origin_from.
    out += ",\"origin\":" + matrix_json(c.origin.cast<double>()).dump();
    out += ",\"poincare\":";
    append_json_array(out, c.coordinates, [](std::string& text, const HyperboloidPoint& p) {
      const std::complex<double> z = hyperboloid_to_poincare(p);
      text += '[', append_json_number(text, z.real()), text += ',', append_json_number(text, z.imag()), text += ']';
    }, flush_when_full);
    out += ",\"vertices\":";
    append_json_array(out, c.vertices, append_index, flush_when_full);
    out += '}';
  }
  out += "]}\n";
  file.close();
}

// The target for the Fuchsian group's paired sides (hyperbolic distance), the atlas's transitions
// and the geodesic domain's sides.
constexpr double kSideTarget = 1e-9;

// What the figures of one attempt read: its basis, domain, layout and group (with the words'
// placement when the group came from them), the closed mesh the basis refines with its vertices on
// the input, the universal cover's options and the output folder. Referred to, not copied: they
// outlive the figures' thread.
struct FigureInputs {
  const CanonicalBasis& basis;
  const FundamentalDomain& domain;
  const HyperbolicLayout& layout;
  const FuchsianGroup& group;
  const WordPlacement* placement;  // null unless the group came as words
  double reach;                    // the domain's largest distance from its centre
  const HalfedgeMesh& closed;
  const std::vector<Vec3>& closed_positions;
  CoverOptions cover;
  const std::filesystem::path& out;
};

// The universal cover and every figure and mesh of an attempt: they need its basis, domain, layout
// and group, not its atlas, so they are drawn on a thread beside the atlas that decides whether the
// attempt is used. `seconds` is their own time, overlapping the atlas's.
struct Figures {
  UniversalCover cover;
  GeodesicDomain geodesic;
  std::string geodesic_warning;
  std::vector<std::string> files;
  double seconds = 0;
};

Figures draw_figures(const FigureInputs& in) {
  const Clock::time_point s0 = Clock::now();
  Figures r;
  const CanonicalBasis& basis = in.basis;
  const FundamentalDomain& domain = in.domain;
  const HyperbolicLayout& layout = in.layout;
  const FuchsianGroup& group = in.group;
  r.cover = universal_cover(domain, layout, group, in.placement, in.cover);
  // The outputs below are independent of each other and serial (cairo's drawing, zlib's
  // deflate of five 1000-pixel images, the OBJ text): the surface figure and the two domain
  // meshes are written on a second thread beside the three disk figures,
  // which keeps the machine's second core busy (the stages before are serial too). The future
  // is destroyed before anything it reads, so it is waited for even when the main thread throws.
  std::future<void> beside = std::async(std::launch::async, [&] {
    // The refined vertices placed on the closed mesh by their barycentric coordinates.
    std::vector<Vec3> refined_positions;
    refined_positions.reserve(basis.refined.input_point.size());
    for (const SurfacePoint& p : basis.refined.input_point) {
      const Triangle tri = in.closed.face_vertices(p.face);
      refined_positions.push_back(p.bary[0] * in.closed_positions[std::size_t(tri[0])] +
                                  p.bary[1] * in.closed_positions[std::size_t(tri[1])] +
                                  p.bary[2] * in.closed_positions[std::size_t(tri[2])]);
    }
    const render::Scene figure =
        render::surface_figure(basis.refined.mesh, refined_positions, basis.loops, basis.names, basis.base_vertex);
    render::write_png(figure, (in.out / "surface.png").string());
    // Small: one polygon per visible face, or for large meshes one embedded image.
    render::write_svg(figure, (in.out / "surface.svg").string());
    // The domain as a planar mesh in each disk, textured with that disk's figure (the figure's
    // square [-1.05, 1.05]^2 is the texture's [0, 1]^2).
    for (bool klein : {false, true}) {
      std::vector<Vec3> planar;
      MeshAttributes attributes;
      planar.reserve(std::size_t(domain.disk.vertex_count()));
      attributes.texcoords.reserve(std::size_t(domain.disk.vertex_count()));
      for (Index v = 0; v < domain.disk.vertex_count(); ++v) {
        const HyperboloidPoint& p = layout.hyperboloid[v];
        const double x = klein ? p.x() / p.z() : layout.poincare[v].real();
        const double y = klein ? p.y() / p.z() : layout.poincare[v].imag();
        planar.push_back(Vec3(x, y, 0));
        attributes.texcoords.push_back({(x + 1.05) / 2.1, (y + 1.05) / 2.1});
      }
      attributes.texture_image = klein ? "klein.png" : "poincare.png";
      write_obj((in.out / (klein ? "domain_klein.obj" : "domain_poincare.obj")).string(), planar, domain.disk.triangles(), attributes);
    }
  });
  r.files.push_back("surface.png");
  r.files.push_back("surface.svg");
  // On the words' placement or the layout's quad frames (geodesic_domain.hpp), so it misses
  // only where the group itself does; the group and the atlases do not depend on it, its
  // figure and JSON do.
  r.geodesic = geodesic_domain(domain, layout, group, in.placement);
  if (!(r.geodesic.max_side_mismatch <= kSideTarget)) {
    char warning[300];
    std::snprintf(warning, sizeof warning,
                  "the geodesic domain's paired sides mismatch by %.2g, above the 1e-9 target (placed from the %s at reach %.1f); "
                  "poincare_geodesic.svg is unreliable",
                  r.geodesic.max_side_mismatch, in.placement ? "words" : "layout's frames", in.reach);
    r.geodesic_warning = warning;
  }
  {
    const render::Scene figure = render::geodesic_domain_figure(r.cover, r.geodesic, group);
    render::write_svg(figure, (in.out / "poincare_geodesic.svg").string());
    render::write_png(figure, (in.out / "poincare_geodesic.png").string());
    r.files.push_back("poincare_geodesic.svg");
    r.files.push_back("poincare_geodesic.png");
  }
  for (bool klein : {false, true}) {
    const render::Scene figure =
        render::universal_cover_figure(r.cover.tiles, domain, layout, klein ? render::DiskModel::Klein : render::DiskModel::Poincare, group);
    const std::string stem = klein ? "klein" : "poincare";
    render::write_svg(figure, (in.out / (stem + ".svg")).string());
    render::write_png(figure, (in.out / (stem + ".png")).string());
    r.files.push_back(stem + ".svg");
    r.files.push_back(stem + ".png");
  }
  beside.get();
  for (const char* name : {"domain_poincare.obj", "domain_klein.obj"}) r.files.push_back(name);
  r.seconds = since(s0);
  return r;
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
  app.add_option("--quad-precision", o->quad_precision,
                 "Polish the metric and lay it out in quadruple precision: when-needed (genus >= 2: a "
                 "domain reaching beyond 10; genus 0: a double layout missing 1e-10; genus 1: a double atlas or lattice missing its targets) or always")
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
                 "Universal cover: neither draw nor extend tiles whose drawn size in the Poincaré disk (radius 1) is below this")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app.add_option("-o,--output", o->output, "Output folder")->capture_default_str();
  return [o, &global]() {
    auto progress = [&](const std::string& stage) {
      if (!global.quiet) std::fprintf(stderr, "structure: %s\n", stage.c_str());
    };
    const Clock::time_point start = Clock::now();
    nlohmann::json seconds;
    SurfaceWithMetric input = load_surface_with_metric(o->input, o->flow, global);
    seconds["load"] = since(start);
    const std::filesystem::path out(o->output);
    std::filesystem::create_directories(out);

    // A surface with boundary is replaced by its double.
    HalfedgeMesh closed = input.surface.mesh;
    EdgeData<double> lengths = input.lengths;
    const bool doubled = closed.boundary_loop_count() > 0;
    std::vector<Index> closed_to_input;  // for a double: its vertex -> the input's
    if (doubled) {
      const DoubleCover dc = double_cover(input.surface.mesh);
      closed = dc.mesh;
      closed_to_input = dc.original_vertex;
      lengths = EdgeData<double>(closed);
      for (Index e = 0; e < closed.edge_count(); ++e) lengths[e] = input.lengths[dc.original_edge[e]];
    }
    const int genus = (2 - closed.euler_characteristic()) / 2;
    const bool always_quad = o->quad_precision == "always";
    if (genus == 0)
      return run_spherical_structure(input, o->input, o->flow, {always_quad, o->puncture_vertex}, out, global, seconds, start);
    if (o->puncture_vertex)
      throw InputError(location_prefix(o->input.mesh_path) + "--puncture-vertex applies to genus 0 only, this surface has genus " +
                       std::to_string(genus));
    if (genus == 1)
      return run_flat_structure(input, o->flow, {o->base_vertex, o->output, seconds, always_quad}, global);

    progress("Ricci flow");
    Clock::time_point t = Clock::now();
    UniformizationOptions uniform;
    uniform.scheme = conformal_scheme_from_name(o->flow.scheme);
    uniform.flow = flow_options(o->flow, global);
    // On the closed mesh itself, then carried to each refined one exactly: the refinement's
    // slivers would distort a circle-packing fit and slow Newton down.
    const Uniformization metric = uniformize(closed, lengths, uniform);
    end_progress(global);
    require_usable_metric(metric, /*accepts_refinement=*/true);
    seconds["flow"] = since(t);
    // The closed mesh's vertices on the input (a double shows its two sheets on top of each other).
    std::vector<Vec3> closed_positions;
    for (Index v = 0; v < closed.vertex_count(); ++v)
      closed_positions.push_back(input.surface.positions[std::size_t(doubled ? closed_to_input[std::size_t(v)] : v)]);
    // Where straightening the input's edges folds faces, the rest runs on the common refinement of
    // the input and the flipped triangulation, which carries the final metric exactly.
    EdgeData<double> metric_lengths = metric.mesh_lengths;
    nlohmann::json files = nlohmann::json::array();
    if (uses_common_refinement(metric)) {
      const CommonRefinement& r = *metric.refinement;
      closed_positions = common_refinement_positions(r, closed, closed_positions);
      for (const std::string& name : write_common_refinement(out, r, closed_positions)) files.push_back(name);
      closed = r.mesh;
      lengths = r.input_lengths;
      metric_lengths = r.lengths;
    }

    // Basis, metric on the refined mesh, loops shortened, layout and group for one base point.
    struct Attempt {
      CanonicalBasis basis;
      EdgeData<double> hyperbolic;
      LoopShortening shortening;
      FundamentalDomain domain;
      HyperbolicLayout layout;
      FuchsianGroup group;
      double reach = 0;  // the domain's largest distance from its centre
      bool quad_lengths = false;  // laid out from the metric polished in quadruple precision
      nlohmann::json word_group;  // when the group came as words in a compact domain's side maps
      std::optional<WordPlacement> placement;  // the words' factored placement of the layout, when used
      std::optional<HyperbolicAtlas> atlas;    // once its group meets the side target
    };
    // A curvature residual K moves a vertex at reach d by ~K sinh(d) (quad_polish.hpp): the
    // double metric's K ~ 5e-15 keeps the 1e-9 targets up to d ~ 10, beyond which the domain is
    // laid out again from the metric polished in quadruple precision, computed once when first
    // needed (genus 2 at 100k and 1M faces reaches less and pays nothing).
    constexpr double kDoubleMetricReach = 10;
    std::optional<QuadPolishedMetric> polished;
    // The group and the domain's placement from words in the side maps of a compact domain (the
    // surface cut along short loops), for domains reaching beyond quad's eps e^(2 reach) (boot.obj,
    // 32; word_group.hpp). `refined`: the polished metric on the attempt's refined mesh.
    const bool force_words = o->group_path == "words";
    auto group_from_words = [&](Attempt& a, const EdgeData<Quad>& refined) {
      progress("Fuchsian group as words in the side maps of a compact domain");
      const Clock::time_point s0 = Clock::now();
      WordGroup words = word_group(a.basis.refined.mesh, refined, a.domain);
      seconds["word_group"] = seconds.value("word_group", 0.0) + since(s0);
      if (!global.quiet)
        std::fprintf(stderr, "structure: word group: sides %.2g, relation %.2g (compact domain reach %.1f, words up to %g)\n",
                     words.group.max_side_mismatch, words.group.relation_residual, words.compact_reach, words.max_word_length);
      a.word_group = {{"ok", words.ok}, {"reason", words.reason}, {"compact_base_vertex", words.compact_base_vertex},
                      {"compact_reach", words.compact_reach}, {"crossing_runs", words.crossing_runs},
                      {"max_crossing_mismatch", words.max_crossing_mismatch}, {"max_word_length", words.max_word_length},
                      {"max_side_mismatch", words.group.max_side_mismatch},
                      {"relation_residual", words.group.relation_residual}, {"seconds", words.seconds}};
      if (words.ok && (force_words || words.group.max_side_mismatch < a.group.max_side_mismatch)) {
        a.group = std::move(words.group);
        a.layout = std::move(words.canonical_layout);
        a.placement = std::move(words.placement);
        a.reach = 0;
        for (const HyperboloidPoint& p : a.layout.hyperboloid) a.reach = std::max(a.reach, std::acosh(std::max(1.0, p.z())));
      } else {
        a.word_group["used"] = false;
      }
    };
    auto attempt = [&](std::optional<Index> base_vertex) -> std::unique_ptr<Attempt> {
      auto a = std::make_unique<Attempt>();
      progress("canonical basis");
      Clock::time_point s0 = Clock::now();
      CanonicalBasisOptions basis_options;
      basis_options.base_vertex = base_vertex;
      a->basis = canonical_basis(closed, lengths, basis_options);
      if (a->basis.status != CanonicalBasisStatus::Ok)
        throw SolverError("canonical basis: " + canonical_basis_status_message(a->basis.status) + ": " + a->basis.reason);
      a->hyperbolic = refined_hyperbolic_lengths(a->basis.refined, closed, metric_lengths);
      seconds["basis"] = seconds.value("basis", 0.0) + since(s0);
      // The basis was shortened in the input's metric; in the hyperbolic one its loops can be far
      // longer than needed, and the domain's reach costs the layout ~eps e^(2 reach) (see
      // loop_shortening.hpp). The refined mesh is unchanged, so the metric stays valid.
      progress("shortening the loops in the hyperbolic metric");
      s0 = Clock::now();
      a->shortening = shorten_loops(a->basis, a->hyperbolic);
      a->basis.loops = a->shortening.loops;
      seconds["loop_shortening"] = seconds.value("loop_shortening", 0.0) + since(s0);
      progress("layout and Fuchsian group");
      s0 = Clock::now();
      a->domain = fundamental_domain(a->basis);
      const EdgeData<double>& hyperbolic = a->hyperbolic;
      const FundamentalDomain& domain = a->domain;
      const auto edge_length = [&](Index h) { return hyperbolic[HalfedgeMesh::edge(domain.surface_halfedge[h])]; };
      a->layout = layout_hyperbolic_disk(domain.disk, edge_length);
      a->group = fuchsian_group(domain, a->layout, edge_length);
      auto measure_reach = [&a] {
        a->reach = 0;
        for (const HyperboloidPoint& p : a->layout.hyperboloid) a->reach = std::max(a->reach, std::acosh(std::max(1.0, p.z())));
      };
      measure_reach();
      seconds["layout_and_group"] = seconds.value("layout_and_group", 0.0) + since(s0);
      if (a->reach > kDoubleMetricReach || always_quad || force_words) {
        if (!polished) {
          progress("polishing the metric in quadruple precision");
          polished = polish_hyperbolic_metric(closed, metric_lengths);
          seconds["quad_polish"] = polished->seconds;
          if (!polished->converged)
            print_warnings({"quadruple-precision polish: " + polished->reason + "; the double metric is laid out"}, global);
        }
        if (polished->converged) {
          progress("layout and Fuchsian group from the quadruple-precision metric");
          s0 = Clock::now();
          const EdgeData<Quad> refined = refined_hyperbolic_lengths(a->basis.refined, closed, polished->lengths);
          std::vector<Quad> halfedge_length(std::size_t(domain.disk.halfedge_count()));
          for (Index h = 0; h < domain.disk.halfedge_count(); ++h)
            halfedge_length[std::size_t(h)] = refined[HalfedgeMesh::edge(domain.surface_halfedge[h])];
          a->layout = layout_hyperbolic_disk(domain.disk, halfedge_length);
          a->group = fuchsian_group(domain, a->layout, halfedge_length);
          a->quad_lengths = true;
          measure_reach();
          seconds["quad_layout_and_group"] = seconds.value("quad_layout_and_group", 0.0) + since(s0);
          if (force_words) group_from_words(*a, refined);
        }
      }
      return a;
    };
    // A domain developed in quad that still misses ran out of digits by its reach (quad frames keep
    // ~eps_quad e^(2 reach)): the words keep ~eps_quad e^reach and cost one compact layout (2.8 s on
    // boot.obj), where another base point costs a whole quad relayout (19 s of boot's 37.6 s went to
    // five of them; casting.off's default base point reaches 35, the words place it exactly).
    auto words_when_needed = [&](Attempt& a) {
      if (a.group.max_side_mismatch <= kSideTarget || !a.quad_lengths || !a.word_group.empty() || o->group_path == "direct") return;
      group_from_words(a, refined_hyperbolic_lengths(a.basis.refined, closed, polished->lengths));
    };
    // The atlas of an attempt whose sides meet the target, and whether it is one: charts that fold
    // or miss faces, or transitions that miss, send the run on to another base point like the sides
    // (the words keep the group at any reach, the charts' Klein coordinates only to ~35 from their
    // origins, even in quad).
    auto meets_sides = [&](const Attempt& a) { return a.group.max_side_mismatch <= kSideTarget; };
    auto atlas_residual_of = [](const HyperbolicAtlas& atlas) {
      return std::max(atlas.max_transition_residual, atlas.max_klein_transition_residual);
    };
    auto usable = [&](Attempt& a) {
      if (!meets_sides(a)) return false;
      if (!a.atlas) {
        progress("atlases");
        const Clock::time_point s0 = Clock::now();
        a.atlas = hyperbolic_atlas(a.domain, a.layout, a.group, a.placement ? &*a.placement : nullptr);
        seconds["atlas"] = seconds.value("atlas", 0.0) + since(s0);
      }
      return a.atlas->all_injective && a.atlas->covers_every_face && atlas_residual_of(*a.atlas) <= kSideTarget;
    };
    auto attempt_json = [&atlas_residual_of](const Attempt& a) -> nlohmann::json {
      nlohmann::json j = {{"base_vertex", a.basis.base_vertex}, {"reach", a.reach}, {"max_side_mismatch", a.group.max_side_mismatch},
                          {"quad_lengths", a.quad_lengths}, {"group_path", a.placement ? "words" : "direct"}};
      if (a.atlas)
        j["atlas"] = {{"all_injective", a.atlas->all_injective}, {"covers_every_face", a.atlas->covers_every_face},
                      {"max_transition_residual", atlas_residual_of(*a.atlas)}};
      return j;
    };
    // Every base point: the developed domain, then the words where it misses by reach.
    auto attempt_at = [&](std::optional<Index> base_vertex) {
      std::unique_ptr<Attempt> a = attempt(base_vertex);
      words_when_needed(*a);
      return a;
    };
    // The universal cover and every figure and mesh of an attempt (draw_figures), drawn on a thread
    // beside the atlas that decides whether the attempt is used (redrawn for another attempt when it
    // is not; the files are then overwritten).
    auto figure_inputs = [&](const Attempt& a) -> FigureInputs {
      return {a.basis, a.domain, a.layout, a.group, a.placement ? &*a.placement : nullptr, a.reach,
              closed, closed_positions, {o->layers, o->min_tile_size}, out};
    };
    std::unique_ptr<Attempt> chosen = attempt_at(o->base_vertex ? std::optional<Index>(Index(*o->base_vertex)) : std::nullopt);
    // Declared after `chosen`, so that leaving by an exception waits for the figures before the
    // attempt they read is freed.
    std::future<Figures> figures_beside;  // of `figures_for`, drawn beside its atlas
    const Attempt* figures_for = nullptr;
    auto draw_figures_beside = [&](const Attempt& a) {
      progress("universal cover and figures (beside the atlas)");
      figures_beside = std::async(std::launch::async, draw_figures, figure_inputs(a));
      figures_for = &a;
    };
    auto figures_of = [&](const Attempt& a) -> Figures {
      if (figures_for == &a) {
        figures_for = nullptr;
        return figures_beside.get();
      }
      progress("universal cover and figures");
      return draw_figures(figure_inputs(a));
    };
    // Paired sides that still do not match, or an atlas that is none, mean the layout ran out of
    // digits (domains of high genus reach far into the disk; the reach swings with the base point,
    // 13-25 over five base points of fertility_46k.off). Unless the user chose the base point, try
    // a few other central ones and keep the first usable one, or the best sides.
    nlohmann::json attempts = nlohmann::json::array();
    if (meets_sides(*chosen)) draw_figures_beside(*chosen);
    const bool first_usable = usable(*chosen);
    // The figures read the attempt, which another base point may replace: they are dropped (and
    // drawn again should it stay the chosen one, which then warns or fails).
    if (!first_usable && figures_beside.valid()) {
      figures_beside.wait();
      figures_for = nullptr;
    }
    attempts.push_back(attempt_json(*chosen));
    if (!o->base_vertex && !first_usable) {
      const std::vector<Index> candidates = base_vertex_candidates(closed, lengths, 5);
      for (std::size_t c = 1; c < candidates.size() && !usable(*chosen); ++c) {
        if (!global.quiet)
          std::fprintf(stderr, "structure: side mismatch %.2g%s (reach %.1f); trying base vertex %d\n", chosen->group.max_side_mismatch,
                       meets_sides(*chosen) ? ", the atlas is none" : "", chosen->reach, int(candidates[c]));
        std::unique_ptr<Attempt> next = attempt_at(candidates[c]);
        const bool next_usable = usable(*next);
        attempts.push_back(attempt_json(*next));
        if (next_usable || (!meets_sides(*chosen) && next->group.max_side_mismatch < chosen->group.max_side_mismatch))
          chosen = std::move(next);
      }
    }
    CanonicalBasis& basis = chosen->basis;
    const LoopShortening& shortening = chosen->shortening;
    const FundamentalDomain& domain = chosen->domain;
    const HyperbolicLayout& layout = chosen->layout;
    const FuchsianGroup& group = chosen->group;
    const double reach = chosen->reach;
    if (!(group.max_side_mismatch <= 1e-6)) {
      throw SolverError("the layout lost precision: paired sides of the fundamental domain mismatch by " +
                        std::to_string(group.max_side_mismatch) + " (hyperbolic distance; the domain reaches " +
                        std::to_string(reach) + " from its centre" +
                        (attempts.size() > 1 ? ", the best of " + std::to_string(attempts.size()) + " base points" : std::string()) +
                        "); try a finer mesh or another --base-vertex");
    }
    for (const auto& [what, value] : {std::pair<const char*, double>{"paired sides mismatch", group.max_side_mismatch},
                                      std::pair<const char*, double>{"the relation's residual is", group.relation_residual}}) {
      if (!(value > kSideTarget)) continue;
      char warning[200];
      std::snprintf(warning, sizeof warning, "%s %.2g, above the 1e-9 target", what, value);
      print_warnings({warning}, global);
    }

    if (!chosen->atlas) {
      // Sides between the 1e-9 target and the 1e-6 refusal: the atlas was not needed to choose.
      if (figures_for != chosen.get()) draw_figures_beside(*chosen);
      progress("atlases");
      t = Clock::now();
      chosen->atlas = hyperbolic_atlas(domain, layout, group, chosen->placement ? &*chosen->placement : nullptr);
      seconds["atlas"] = since(t);
    }
    const HyperbolicAtlas& atlas = *chosen->atlas;
    // As for the sides: charts that fold or transitions that miss by more than the side threshold
    // are no atlas (seen at genus 6 with a far-reaching base point), so refuse; between the 1e-9
    // target and that, write it and say so.
    const double atlas_residual = atlas_residual_of(atlas);
    if (!atlas.all_injective || !atlas.covers_every_face || !(atlas_residual <= 1e-6)) {
      throw SolverError("the atlas lost precision: " +
                        std::string(!atlas.covers_every_face ? "its charts miss faces"
                                    : !atlas.all_injective   ? "a chart folds over itself"
                                                             : "transitions miss by " + std::to_string(atlas_residual)) +
                        " (the domain reaches " + std::to_string(reach) + " from its centre); try a finer mesh or another --base-vertex");
    }
    if (atlas_residual > 1e-9) {
      char warning[200];
      std::snprintf(warning, sizeof warning, "the atlas's transitions miss by %.2g, above the 1e-9 target", atlas_residual);
      print_warnings({warning}, global);
    }

    // atlas.json on this thread while the figures' one may still be drawing (55 MB at 1M faces).
    write_atlas_coordinates((out / "atlas.json").string(), atlas);
    Figures figures = figures_of(*chosen);
    seconds["figures"] = figures.seconds;
    if (!figures.geodesic_warning.empty()) print_warnings({figures.geodesic_warning}, global);
    for (const std::string& name : figures.files) files.push_back(name);
    const UniversalCover& cover = figures.cover;
    const std::vector<CoverTile>& tiles = cover.tiles;
    const GeodesicDomain& geodesic = figures.geodesic;

    nlohmann::json j;
    j["topology"] = {{"vertices", input.surface.mesh.vertex_count()},
                     {"faces", input.surface.mesh.face_count()},
                     {"genus", genus},
                     {"boundary_loops", input.surface.mesh.boundary_loop_count()},
                     {"doubled", doubled},
                     {"refined_faces", basis.refined.mesh.face_count()}};
    j["geometry"] = background_name(metric.background);
    nlohmann::json flow = uniformization_json(metric, o->flow);
    flow.erase("history");
    flow.erase("files");
    if (polished)
      flow["quad_polish"] = {{"converged", polished->converged},
                             {"steps", polished->steps},
                             {"max_curvature_before", polished->max_curvature_before},
                             {"max_curvature_after", polished->max_curvature_after},
                             {"max_relative_change", polished->max_relative_change},
                             {"seconds", polished->seconds}};
    j["flow"] = flow;
    j["fundamental_group"] = {{"generators", basis.names}, {"relation", relation_string(genus)},
                              {"base_vertex", basis.base_vertex},
                              {"base_vertex_attempts", attempts},
                              {"hyperbolic_shortening", {{"replaced", shortening.replaced},
                                                         {"passes", shortening.passes},
                                                         {"verified", shortening.verified},
                                                         {"total_length_before", shortening.total_length_before},
                                                         {"total_length_after", shortening.total_length_after}}}};
    nlohmann::json generators = nlohmann::json::array();
    for (std::size_t g = 0; g < group.generators.size(); ++g) {
      // From the quadruple-precision matrix: at genus >= 5 the double one's entries reach 1e10
      // and its determinant, which mobius_from_klein divides by, is noise.
      const Su11Lift lift = su11_lift(group.quad_generators[g]);
      // The paper's form: a = u / s, b = -u z0 / s, so e^{i theta} = a / conj(a), z0 = -b / a.
      const std::complex<double> u = lift.a / std::abs(lift.a), rotation = u * u;
      const std::complex<double> z0 = -lift.b / lift.a;
      generators.push_back({{"name", group.names[g]},
                            {"poincare", {{"rotation", {rotation.real(), rotation.imag()}}, {"z0", {z0.real(), z0.imag()}}}},
                            {"su11", su11_json(lift.a, lift.b)},
                            {"klein", matrix_json(group.generators[g])},
                            {"trace", lift.trace},
                            {"translation_length", lift.translation_length}});
    }
    j["fuchsian_group"] = generators;
    j["relation_residual"] = group.relation_residual;
    j["layout"] = {{"max_side_mismatch", group.max_side_mismatch},
                   {"max_relative_edge_error", layout.max_relative_edge_error},
                   {"domain_area", metric.flow.total_area},
                   {"reach", reach},
                   {"lengths_precision", chosen->quad_lengths ? "quad" : "double"},
                   {"group_path", chosen->word_group.empty() || chosen->word_group.contains("used") ? "direct" : "words"},
                   {"word_group", chosen->word_group.empty() ? nlohmann::json(nullptr) : chosen->word_group},
                   {"tiles", tiles.size()}};
    j["universal_cover"] = {{"tiles", tiles.size()}, {"layers", o->layers}, {"min_tile_size", o->min_tile_size},
                            {"candidates", cover.candidates}, {"shared_sides", cover.shared_sides},
                            {"max_shared_side_mismatch", cover.max_shared_side_mismatch},
                            {"placement", cover.placement}, {"seconds", cover.seconds}};
    j["geodesic_domain"] = {{"area", geodesic.area},
                            {"interior_angles", geodesic.interior_angles},
                            {"max_side_mismatch", geodesic.max_side_mismatch},
                            {"placement", chosen->placement ? "words" : "layout"}};
    // The real projective atlas is `atlas` for every genus (issue 6); for genus >= 2 it is the
    // Klein atlas induced by the hyperbolic one.
    j["atlas"] = atlas_summary_json(atlas, group, true);
    j["hyperbolic_atlas"] = atlas_summary_json(atlas, group, false);
    files.push_back("atlas.json");
    files.push_back("structure.json");
    j["files"] = files;
    j["seconds"] = seconds;
    write_text_file((out / "structure.json").string(), j.dump(2) + "\n");
    if (!global.quiet)
      std::printf("%s: genus %d, relation residual %.2g, side mismatch %.2g, %zu charts (transition residual %.2g), %zu tiles, %.2f s\n",
                  o->output.c_str(), genus, group.relation_residual, group.max_side_mismatch, atlas.charts.size(),
                  atlas.max_transition_residual, tiles.size(), since(start));
    return 0;
  };
}

}  // namespace erlangen::cli
