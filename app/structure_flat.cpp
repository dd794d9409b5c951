// The genus-1 pipeline of `erlangen structure`: canonical basis, flat uniformization metric, the
// fundamental parallelogram laid out in the plane, deck translations and the modulus, the modulus
// again from the holomorphic 1-form, the affine atlas, a 3x3 block of the universal cover.
#include "structure_flat.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/flow/quad_flat_metric.hpp"
#include "erlangen/layout/flat_layout.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/structure/affine_atlas.hpp"
#include "erlangen/structure/flat_lattice.hpp"
#include "erlangen/structure/holomorphic_form.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"
#include "erlangen/topology/refined_metric.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <numbers>
#include <optional>

namespace erlangen::cli {

namespace {

using Clock = std::chrono::steady_clock;

// The targets for paired sides and atlas transitions (relative to |w1|), as at genus >= 2.
constexpr double kFlatTarget = 1e-9;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

nlohmann::json complex_json(std::complex<double> z) { return {z.real(), z.imag()}; }
nlohmann::json matrix_json(const std::array<std::array<long long, 2>, 2>& m) {
  return {{m[0][0], m[0][1]}, {m[1][0], m[1][1]}};
}
nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}
nlohmann::json matrix_json(const std::array<std::array<double, 2>, 2>& m) { return {{m[0][0], m[0][1]}, {m[1][0], m[1][1]}}; }

// A curve of the original half's boundary on the refined double: its halfedges (original half
// on the left), in order.
struct BoundaryCurve {
  std::vector<Index> halfedges;
};

std::vector<BoundaryCurve> original_boundary_curves(const HalfedgeMesh& mesh, const std::vector<char>& original_face) {
  std::vector<Index> outgoing(mesh.vertex_count(), kInvalidIndex);
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    const Index f = mesh.face(h), g = mesh.face(HalfedgeMesh::twin(h));
    if (original_face[f] && !original_face[g]) outgoing[mesh.tail(h)] = h;
  }
  std::vector<char> used(mesh.halfedge_count(), 0);
  std::vector<BoundaryCurve> curves;
  for (Index h0 = 0; h0 < mesh.halfedge_count(); ++h0) {
    if (used[h0] || !original_face[mesh.face(h0)] || original_face[mesh.face(HalfedgeMesh::twin(h0))]) continue;
    BoundaryCurve curve;
    for (Index h = h0; h != kInvalidIndex && !used[h]; h = outgoing[mesh.head(h)]) {
      used[h] = 1;
      curve.halfedges.push_back(h);
    }
    curves.push_back(curve);
  }
  return curves;
}


}  // namespace

int run_flat_structure(const SurfaceWithMetric& input, const FlowFlags& flow_flags, const FlatStructureRequest& request,
                       const GlobalOptions& global) {
  auto progress = [&](const std::string& stage) {
    if (!global.quiet) std::fprintf(stderr, "structure: %s\n", stage.c_str());
  };
  const Clock::time_point start = Clock::now();
  nlohmann::json seconds = request.seconds;
  const std::filesystem::path out(request.output);
  std::filesystem::create_directories(out);

  // The flat metric on the input itself (uniformize() replaces a surface with boundary, an
  // annulus, by its double, a torus), then carried over to the mesh the basis refines: a flow on
  // the refined mesh would see the refinement's asymmetry and bend the double's mirror line.
  progress("Ricci flow (flat)");
  Clock::time_point t = Clock::now();
  UniformizationOptions uniform;
  // Vertex scaling with intrinsic Delaunay flips by default, as at genus >= 2: it always has a
  // solution (dancer.off, where both flows on the input's triangulation have none) and is exactly
  // discretely conformal to the surface, so tau converges to the holomorphic form's under
  // refinement (torus_knot.obj and two midpoint subdivisions, 2.9k, 11.5k, 46k faces: |tau -
  // tau_form| = 0.035, 0.0092, 0.0023), where a poorly fitted circle packing misses it by 26%
  // (torus_knot.obj: 8.95i against 7.10i).
  uniform.scheme = conformal_scheme_from_name(flow_flags.scheme);
  uniform.flow = flow_options(flow_flags, global);
  Uniformization metric = uniformize(input.surface.mesh, input.lengths, uniform);
  end_progress(global);
  seconds["flow"] = since(t);
  require_usable_metric(metric, /*accepts_refinement=*/true);
  const HalfedgeMesh& original = input.surface.mesh;
  const bool doubled = metric.double_cover.has_value();
  // Where straightening the input's edges folds faces, the rest runs on the common refinement of
  // the input and the flipped triangulation, which carries the final metric exactly.
  const CommonRefinement* refinement = uses_common_refinement(metric) ? &*metric.refinement : nullptr;
  const HalfedgeMesh& closed = refinement ? refinement->mesh : metric.mesh;
  const EdgeData<double>& closed_lengths = refinement ? refinement->input_lengths : metric.input_lengths;
  const EdgeData<double>& metric_lengths = refinement ? refinement->lengths : metric.mesh_lengths;
  nlohmann::json files = nlohmann::json::array();
  if (refinement) {
    std::vector<Vec3> positions;
    for (Index v = 0; v < metric.mesh.vertex_count(); ++v)
      positions.push_back(input.surface.positions[std::size_t(doubled ? metric.double_cover->original_vertex[v] : v)]);
    for (const std::string& name :
         write_common_refinement(out, *refinement, common_refinement_positions(*refinement, metric.mesh, positions)))
      files.push_back(name);
  }

  progress("canonical basis");
  t = Clock::now();
  CanonicalBasisOptions basis_options;
  if (request.base_vertex) basis_options.base_vertex = Index(*request.base_vertex);
  const CanonicalBasis basis = canonical_basis(closed, closed_lengths, basis_options);
  if (basis.status != CanonicalBasisStatus::Ok)
    throw SolverError("canonical basis: " + canonical_basis_status_message(basis.status) + ": " + basis.reason);
  const FundamentalDomain domain = fundamental_domain(basis);
  seconds["basis"] = since(t);

  // The holomorphic form needs only the basis and its domain. Its one factorization runs in a
  // second thread beside the stages up to the figures, which are serial; "holomorphic_form" is
  // its own time, overlapping theirs. (Destroyed before basis and domain, the future waits for
  // it even when a later stage throws.)
  progress("holomorphic 1-form (beside the layout, the atlas and the figures)");
  std::future<std::pair<HolomorphicFormModulus, double>> holomorphic_task =
      std::async(std::launch::async, [&basis, &domain]() -> std::pair<HolomorphicFormModulus, double> {
        const Clock::time_point t0 = Clock::now();
        HolomorphicFormModulus form = holomorphic_form_modulus(basis, domain);
        return {std::move(form), since(t0)};
      });

  progress("layout and lattice");
  t = Clock::now();
  // The domain is developed in double first (positions only), and the lattice and atlas computed
  // from it. Where those miss the targets (an atlas missing or folding faces, sides or
  // transitions off by more than 1e-9), or with --quad-precision always, the flat metric is
  // polished in quad, carried to the refined mesh in quad, the domain developed again in quad and
  // lattice and atlas computed from the quad positions (rounded to double only for the output and
  // the figures): dancer.off's flat metric has conformal factors down to e^-38, faces below what
  // double coordinates of order 1 resolve, and its double atlas left 1631 of them in no chart.
  // Departs from genus 0's rule (a double layout missing an edge by more than 1e-10 relative,
  // SphereQuadPrecision): on the built-in torus at 1M faces the double development misses the
  // refinement's shortest edges by 2.1e-10 relative, the flow's own curvature (max |K| 4.7e-15;
  // a long double development gives the same 2.12e-10), while sides and atlas meet their targets
  // by far; that rule would send it through the quad polish and miss the 15 s target threefold.
  const EdgeData<double> flat = refined_flat_lengths(basis.refined, closed, metric_lengths);
  const auto edge_length = [&](Index h) -> double { return flat[HalfedgeMesh::edge(domain.surface_halfedge[h])]; };
  const Index root_face = central_face(domain.disk);
  std::vector<Eigen::Vector2d> position;  // centred at the vertices' centre of mass, in double
  double double_layout_edge_error = 0;
  {
    FlatDevelopment<double> in_double = develop_flat_disk<double>(domain.disk, edge_length, root_face);
    double_layout_edge_error = in_double.max_relative_edge_error;
    position = std::move(in_double.position);
  }
  Eigen::Vector2d double_centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : position) double_centre += p;
  double_centre /= double(std::max<Index>(domain.disk.vertex_count(), 1));
  for (Eigen::Vector2d& p : position) p -= double_centre;
  FlatLattice lattice = flat_lattice(domain, position);
  seconds["layout_and_lattice"] = since(t);
  progress("affine atlas");
  t = Clock::now();
  AffineAtlas atlas = affine_atlas(domain, position, lattice);
  seconds["atlas"] = since(t);
  // Why the double result is not kept (empty: it is).
  auto shortfall = [](const FlatLattice& l, const AffineAtlas& a) -> std::string {
    char text[200] = "";
    if (a.uncovered_faces > 0 || a.folded_faces > 0)
      std::snprintf(text, sizeof text, "%lld faces in no chart, %lld folded", static_cast<long long>(a.uncovered_faces),
                    static_cast<long long>(a.folded_faces));
    else if (!(l.max_side_mismatch <= kFlatTarget))
      std::snprintf(text, sizeof text, "sides mismatch by %.2g", l.max_side_mismatch);
    else if (!(a.max_transition_residual <= kFlatTarget))
      std::snprintf(text, sizeof text, "transitions miss by %.2g", a.max_transition_residual);
    return text;
  };
  const std::string double_shortfall = shortfall(lattice, atlas);
  const bool quad_precision = request.always_quad || !double_shortfall.empty();
  std::optional<QuadFlatMetric> polished;
  double layout_edge_error = double_layout_edge_error;
  if (quad_precision) {
    progress("flat metric, layout and atlas in quadruple precision" +
             (double_shortfall.empty() ? std::string() : " (in double: " + double_shortfall + ")"));
    t = Clock::now();
    // One vertex keeps its scale: the Hessian of a closed surface is singular along constant w,
    // and the curvature there is minus the others' sum (Gauss-Bonnet), so it goes to zero with them.
    polished = polish_flat_metric_in_quad(closed, metric_lengths, {0});
    seconds["quad_polish"] = since(t);
    const EdgeData<Quad> flat_quad = refined_flat_lengths(basis.refined, closed, polished->length);
    QuadFlatLayout in_quad = develop_flat_disk<Quad>(
        domain.disk, [&](Index h) -> Quad { return flat_quad[HalfedgeMesh::edge(domain.surface_halfedge[h])]; }, root_face);
    layout_edge_error = in_quad.max_relative_edge_error;
    QuadPoint2 centre = QuadPoint2::Zero();
    for (const QuadPoint2& p : in_quad.position) centre += p;
    centre /= Quad(std::max<Index>(domain.disk.vertex_count(), 1));
    for (Index v = 0; v < domain.disk.vertex_count(); ++v) {
      QuadPoint2& p = in_quad.position[v];
      p -= centre;
      position[v] = {double(p.x()), double(p.y())};
    }
    lattice = flat_lattice(domain, in_quad.position);
    atlas = affine_atlas(domain, in_quad.position, lattice);
    seconds["quad_layout_and_atlas"] = since(t);
  }
  // An atlas that misses faces or folds is no atlas: refuse, as genus >= 2 does (the faces are
  // of the refined mesh, their input face in brackets).
  if (atlas.uncovered_faces > 0 || atlas.folded_faces > 0) {
    const bool misses = atlas.uncovered_faces > 0;
    const Index face = misses ? atlas.first_uncovered_face : atlas.first_folded_face;
    char message[400];
    std::snprintf(message, sizeof message,
                  "the flat atlas lost precision: %lld faces in no chart and %lld folded in a chart (first: refined face %lld, "
                  "input face %lld), with the domain laid out in %s (double layout edge error %.2g)",
                  static_cast<long long>(atlas.uncovered_faces), static_cast<long long>(atlas.folded_faces),
                  static_cast<long long>(face), static_cast<long long>(basis.refined.input_face[face]),
                  quad_precision ? "quad" : "double", double_layout_edge_error);
    throw SolverError(message);
  }
  for (const auto& [what, value] : {std::pair<const char*, double>{"paired sides mismatch", lattice.max_side_mismatch},
                                    std::pair<const char*, double>{"the atlas's transitions miss", atlas.max_transition_residual}}) {
    if (!(value > kFlatTarget)) continue;
    char warning[200];
    std::snprintf(warning, sizeof warning, "%s by %.2g (relative to |w1|), above the 1e-9 target", what, value);
    print_warnings({warning}, global);
  }

  // The original half of a double: refined faces whose double face is not a mirror one.
  std::vector<char> original_face(basis.refined.mesh.face_count(), 1);
  std::vector<BoundaryCurve> curves;
  if (doubled) {
    for (Index f = 0; f < basis.refined.mesh.face_count(); ++f)
      original_face[f] = !metric.double_cover->face_is_mirror[refinement ? refinement->input_face[std::size_t(basis.refined.input_face[f])]
                                                                         : basis.refined.input_face[f]];
    curves = original_boundary_curves(basis.refined.mesh, original_face);
  }

  progress("universal cover and figures");
  t = Clock::now();
  const std::vector<Index> cycle = boundary_cycle(domain);
  const std::complex<double> w1 = lattice.w1, w2 = lattice.w2;
  auto shift_of = [&](int m, int n) -> Eigen::Vector2d {
    const std::complex<double> z = double(m) * w1 + double(n) * w2;
    return {z.real(), z.imag()};
  };
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (int m = -1; m <= 1; ++m)
    for (int n = -1; n <= 1; ++n)
      for (Index v : cycle) {
        const Eigen::Vector2d p = position[v] + shift_of(m, n);
        x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
        y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
      }
  // A square view (the image is square), so the texture's [0, 1]^2 is the view box.
  const double half = 0.52 * std::max(x_max - x_min, y_max - y_min);
  const double cx = 0.5 * (x_min + x_max), cy = 0.5 * (y_min + y_max);
  render::Scene scene;
  scene.view = {cx - half, cy - half, cx + half, cy + half};
  scene.width = scene.height = 1000;
  int tile = 0;
  for (int m = -1; m <= 1; ++m)
    for (int n = -1; n <= 1; ++n, ++tile) {
      render::Polygon polygon;
      for (Index v : cycle) polygon.points.push_back(position[v] + shift_of(m, n));
      const bool centre = m == 0 && n == 0;
      polygon.style.filled = true;
      polygon.style.fill = centre ? render::Rgb{250, 250, 250} : render::categorical_color(tile % 10);
      polygon.style.opacity = centre ? 1.0 : 0.55;
      polygon.style.stroke = {40, 40, 40};
      polygon.style.stroke_width = centre ? 2.5 : 0.8;
      scene.items.push_back(polygon);
    }
  // The original half's boundary curves (geodesics of the double: straight in every tile).
  for (Index h = 0; h < domain.disk.halfedge_count() && doubled; ++h) {
    if (domain.disk.is_boundary_halfedge(h)) continue;
    const Index sh = domain.surface_halfedge[h];
    const Index f = basis.refined.mesh.face(sh), g = basis.refined.mesh.face(HalfedgeMesh::twin(sh));
    if (!(original_face[f] && !original_face[g])) continue;
    for (int m = -1; m <= 1; ++m)
      for (int n = -1; n <= 1; ++n) {
        render::Polyline segment;
        segment.points = {position[domain.disk.tail(h)] + shift_of(m, n),
                          position[domain.disk.head(h)] + shift_of(m, n)};
        segment.style.stroke = {200, 30, 30};
        segment.style.stroke_width = 2.0;
        scene.items.push_back(segment);
      }
  }
  for (const DomainSide& side : domain.sides) {
    const Index mid = domain.disk.tail(side.halfedges[side.halfedges.size() / 2]);
    render::Text label;
    label.position = position[mid] * 0.85;  // pulled towards the centre of mass (the origin)
    label.text = side.label;
    label.size = 16;
    label.anchor = render::TextAnchor::Middle;
    label.baseline = render::TextBaseline::Middle;
    label.bold = true;
    scene.items.push_back(label);
  }
  render::Text title;
  title.position = {cx - 0.98 * half, cy + 0.96 * half};
  char text[160];
  std::snprintf(text, sizeof text, "flat torus: 3x3 tiles of the universal cover, tau = %.6f + %.6f i",
                lattice.reduced.tau.real(), lattice.reduced.tau.imag());
  title.text = text;
  title.size = 18;
  scene.items.push_back(title);
  render::write_svg(scene, (out / "flat_cover.svg").string());
  render::write_png(scene, (out / "flat_cover.png").string());
  files.push_back("flat_cover.svg");
  files.push_back("flat_cover.png");
  {
    std::vector<Vec3> planar;
    MeshAttributes attributes;
    for (Index v = 0; v < domain.disk.vertex_count(); ++v) {
      const Eigen::Vector2d& p = position[v];
      planar.push_back(Vec3(p.x(), p.y(), 0));
      attributes.texcoords.push_back({(p.x() - scene.view.x_min) / (2 * half), (p.y() - scene.view.y_min) / (2 * half)});
    }
    attributes.texture_image = "flat_cover.png";
    write_obj((out / "domain_flat.obj").string(), planar, domain.disk.triangles(), attributes);
    files.push_back("domain_flat.obj");
  }
  seconds["figures"] = since(t);

  const auto [holomorphic, holomorphic_seconds] = holomorphic_task.get();
  seconds["holomorphic_form"] = holomorphic_seconds;
  // The two moduli are independent discretizations of one conformal class; a gap far above
  // discretization error means the flow's metric is not conformal to the input (a circle packing
  // fitted badly to skinny triangles does this), not that either computation failed.
  const double tau_gap = std::abs(lattice.reduced.tau - holomorphic.reduced.tau) / std::abs(holomorphic.reduced.tau);
  if (tau_gap > 1e-2) {
    // Vertex scaling is discretely conformal to the input to rounding (its cross ratios are kept),
    // so there the gap is between two discretizations of one conformal class (dancer.off: 2e-2; a
    // torus with a sliver in every third face keeps a gap of 9e-2 at four times the faces);
    // advice to switch schemes would send the user in a circle.
    const bool fitted = metric.scheme == ConformalScheme::CirclePacking;
    char warning[400];
    std::snprintf(warning, sizeof warning,
                  "the modulus of the flat metric (%s scheme) and of the holomorphic 1-form differ by %.2g relative; %s",
                  conformal_scheme_name(metric.scheme), tau_gap,
                  fitted ? "the fitted metric is not conformal to the input here, try --scheme vertex-scaling"
                         : "the metric is discretely conformal to the input, so the two discretizations of its conformal class disagree (slivers, or a mesh coarse for its conformal distortion)");
    print_warnings({warning}, global);
  }

  nlohmann::json j;
  j["topology"] = {{"vertices", original.vertex_count()},
                   {"faces", original.face_count()},
                   {"genus", basis.genus},
                   {"boundary_loops", original.boundary_loop_count()},
                   {"doubled", doubled},
                   {"refined_faces", basis.refined.mesh.face_count()}};
  j["geometry"] = background_name(metric.background);
  nlohmann::json flow = uniformization_json(metric, flow_flags);
  flow.erase("history");
  flow.erase("files");
  j["fundamental_group"] = {{"generators", basis.names}, {"relation", relation_string(basis.genus)},
                            {"base_vertex", basis.base_vertex}};
  const auto& M = lattice.reduced.matrix;
  const std::complex<double> reduced_w1 = double(M[1][0]) * w2 + double(M[1][1]) * w1;
  const std::complex<double> reduced_w2 = double(M[0][0]) * w2 + double(M[0][1]) * w1;
  j["lattice"] = {
      {"periods", {complex_json(w1), complex_json(w2)}},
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
      {"holomorphic_form", {{"periods", matrix_json(holomorphic.periods)},
                            {"dirichlet", matrix_json(holomorphic.dirichlet)},
                            {"wedge", matrix_json(holomorphic.wedge)},
                            {"harmonic_residual", holomorphic.harmonic_residual}}}};
  if (polished)
    flow["quad_polish"] = {{"used", true},
                           {"double_shortfall", double_shortfall.empty() ? nlohmann::json(nullptr) : nlohmann::json(double_shortfall)},
                           {"double_layout_edge_error", double_layout_edge_error},
                           {"initial_max_curvature", polished->initial_max_curvature},
                           {"max_curvature", polished->max_curvature},
                           {"max_correction", polished->max_correction},
                           {"steps", polished->steps}};
  else
    flow["quad_polish"] = {{"used", false}, {"double_shortfall", nullptr}, {"double_layout_edge_error", double_layout_edge_error}, {"initial_max_curvature", 0},
                           {"max_curvature", 0}, {"max_correction", 0}, {"steps", 0}};
  j["flow"] = flow;
  j["layout"] = {{"max_relative_edge_error", layout_edge_error},
                 {"lengths_precision", quad_precision ? "quad" : "double"},
                 {"domain_area", metric.flow.total_area},
                 {"lattice_area", std::abs((std::conj(w1) * w2).imag())},
                 {"tiles", 9}};
  nlohmann::json charts = nlohmann::json::array(), transitions = nlohmann::json::array();
  for (const AffineChart& chart : atlas.charts)
    charts.push_back({{"name", chart.name},
                      {"vertices", chart.vertices.size()},
                      {"faces", chart.faces.size()},
                      {"folded_faces", chart.folded_faces.size()}});
  for (const AffineTransition& tr : atlas.transitions)
    transitions.push_back({{"from", tr.from},
                           {"to", tr.to},
                           {"lattice", {tr.lattice[0], tr.lattice[1]}},
                           {"matrix", matrix_json(tr.matrix)},
                           {"shared_vertices", tr.shared_vertices},
                           {"max_residual", tr.max_residual}});
  j["atlas"] = {{"kind", "affine"},
                {"charts", charts},
                {"transitions", transitions},
                {"max_transition_residual", atlas.max_transition_residual},
                {"uncovered_faces", atlas.uncovered_faces},
                {"folded_faces", atlas.folded_faces}};
  if (doubled) {
    // Where the input sits in the double: its faces, and its boundary curves with their flat
    // lengths and geodesic curvature (|pi - angle sum over the original half| at each vertex).
    VertexData<double> angle_sum(basis.refined.mesh, 0.0);
    const HalfedgeMesh& rm = basis.refined.mesh;
    for (Index f = 0; f < rm.face_count(); ++f) {
      if (!original_face[f]) continue;
      const Index h0 = rm.face_halfedge(f), h1 = rm.next(h0), h2 = rm.next(h1);
      const auto& l = flat;
      const auto a = corner_angles_from_lengths(l[HalfedgeMesh::edge(h1)], l[HalfedgeMesh::edge(h2)], l[HalfedgeMesh::edge(h0)]);
      angle_sum[rm.tail(h0)] += a[0], angle_sum[rm.tail(h1)] += a[1], angle_sum[rm.tail(h2)] += a[2];
    }
    nlohmann::json curve_json = nlohmann::json::array();
    for (const BoundaryCurve& curve : curves) {
      double length = 0, curvature = 0;
      nlohmann::json vertices = nlohmann::json::array();
      for (Index h : curve.halfedges) {
        length += flat[HalfedgeMesh::edge(h)];
        const Index v = rm.tail(h);
        curvature = std::max(curvature, std::abs(std::numbers::pi - angle_sum[v]));
        if (v < metric.mesh.vertex_count()) vertices.push_back(metric.double_cover->original_vertex[v]);
      }
      curve_json.push_back({{"length", length},
                            {"closed", rm.head(curve.halfedges.back()) == rm.tail(curve.halfedges.front())},
                            {"max_geodesic_curvature", curvature},
                            {"vertices", vertices}});
    }
    Index refined_original = 0;
    for (char o : original_face) refined_original += o;
    j["double"] = {{"genus", basis.genus},
                   {"faces", closed.face_count()},
                   {"original_faces", metric.double_cover->original_face_count},
                   {"original_half", "faces [0, original_faces) of the double; refined faces by input_face"},
                   {"refined_original_faces", refined_original},
                   {"boundary_curves", curve_json}};
  }
  files.push_back("structure.json");
  j["files"] = files;
  seconds["structure"] = since(start);
  j["seconds"] = seconds;
  write_text_file((out / "structure.json").string(), j.dump(2) + "\n");
  if (!global.quiet)
    std::printf("%s: genus 1 (flat), tau = %.9f + %.9f i, holomorphic form %.9f + %.9f i, side mismatch %.2g, %.2f s\n",
                request.output.c_str(), lattice.reduced.tau.real(), lattice.reduced.tau.imag(),
                holomorphic.reduced.tau.real(), holomorphic.reduced.tau.imag(), lattice.max_side_mismatch, since(start));
  return 0;
}

}  // namespace erlangen::cli
