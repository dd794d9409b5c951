// Genus 1 (paper §5.2): canonical basis, the flat metric carried to the refined mesh, the
// fundamental parallelogram laid out in the plane, deck translations and the modulus, the modulus
// again from the holomorphic 1-form, the affine atlas; in quadruple precision where double
// coordinates miss the targets.
#include "structure_stages.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/layout/flat_layout.hpp"
#include "erlangen/topology/refined_metric.hpp"

#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>

namespace erlangen::detail {

namespace {

// The original half's boundary curves on the refined double: halfedges with an original face on
// their left and a mirror face on their right, chained head to tail.
std::vector<FlatBoundaryCurve> original_boundary_curves(const HalfedgeMesh& mesh,
                                                        const std::vector<char>& original_face) {
  std::vector<Index> outgoing(std::size_t(mesh.vertex_count()), kInvalidIndex);
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    const Index f = mesh.face(h), g = mesh.face(HalfedgeMesh::twin(h));
    if (original_face[std::size_t(f)] && !original_face[std::size_t(g)]) outgoing[std::size_t(mesh.tail(h))] = h;
  }
  std::vector<char> used(std::size_t(mesh.halfedge_count()), 0);
  std::vector<FlatBoundaryCurve> curves;
  for (Index h0 = 0; h0 < mesh.halfedge_count(); ++h0) {
    if (used[std::size_t(h0)] || !original_face[std::size_t(mesh.face(h0))] ||
        original_face[std::size_t(mesh.face(HalfedgeMesh::twin(h0)))])
      continue;
    FlatBoundaryCurve curve;
    for (Index h = h0; h != kInvalidIndex && !used[std::size_t(h)]; h = outgoing[std::size_t(mesh.head(h))]) {
      used[std::size_t(h)] = 1;
      curve.halfedges.push_back(h);
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

// Positions centred at their centre of mass.
template <typename Point>
void centre(std::vector<Point>& points) {
  Point sum = Point::Zero();
  for (const Point& p : points) sum += p;
  sum /= typename Point::Scalar(std::max<std::size_t>(points.size(), 1));
  for (Point& p : points) p -= sum;
}

// Why a double result is not kept (empty: it is).
std::string shortfall(const FlatLattice& l, const AffineAtlas& a, double target) {
  char text[200] = "";
  if (a.uncovered_faces > 0 || a.folded_faces > 0)
    std::snprintf(text, sizeof text, "%lld faces in no chart, %lld folded", static_cast<long long>(a.uncovered_faces),
                  static_cast<long long>(a.folded_faces));
  else if (!(l.max_side_mismatch <= target))
    std::snprintf(text, sizeof text, "sides mismatch by %.2g", l.max_side_mismatch);
  else if (!(a.max_transition_residual <= target))
    std::snprintf(text, sizeof text, "transitions miss by %.2g", a.max_transition_residual);
  return text;
}

}  // namespace

void flat_structure(SurfaceStructure& result, const StructureOptions& options) {
  const StageLog log(result, options);
  const Uniformization& metric = *result.metric;
  const HalfedgeMesh& closed = result.closed_mesh();
  const EdgeData<double>& metric_lengths = result.closed_metric_lengths();
  const CommonRefinement* refinement = metric.uses_common_refinement() ? &*metric.refinement : nullptr;
  FlatStructure& s = result.geometry.emplace<FlatStructure>();

  log.stage("canonical basis");
  Stopwatch clock;
  CanonicalBasisOptions basis_options;
  basis_options.base_vertex = options.base_vertex;
  s.basis = canonical_basis(closed, result.closed_input_lengths(), basis_options);
  require(s.basis.outcome());
  s.domain = fundamental_domain(s.basis);
  log.add_seconds("basis", clock.seconds());
  const CanonicalBasis& basis = s.basis;
  const FundamentalDomain& domain = s.domain;

  // The holomorphic form needs only the basis and its domain. Its one factorization runs in a
  // second thread beside the layout and the atlas; "holomorphic_form" is its own time. (Declared
  // after what it reads, the future waits for it even when a later stage throws.)
  log.stage("holomorphic 1-form (beside the layout and the atlas)");
  std::future<std::pair<HolomorphicFormModulus, double>> holomorphic_task =
      std::async(std::launch::async, [&basis, &domain]() -> std::pair<HolomorphicFormModulus, double> {
        const Stopwatch form_clock;
        HolomorphicFormModulus form = holomorphic_form_modulus(basis, domain);
        return {std::move(form), form_clock.seconds()};
      });

  log.stage("layout and lattice");
  clock.restart();
  // The domain is developed in double first, and the lattice and atlas computed from it. Where
  // those miss the targets (an atlas missing or folding faces, sides or transitions off by more
  // than the target), or with QuadPrecision::Always, the flat metric is polished in quad, carried
  // to the refined mesh in quad, the domain developed again in quad and lattice and atlas computed
  // from the quad positions (rounded to double only for the output): conformal factors down to
  // e^-38 (scans with protrusions) leave faces below what double coordinates of order 1 resolve.
  // Departs from genus 0's rule (a double layout missing an edge by more than 1e-10 relative,
  // SphereQuadPrecision): a fine torus misses its shortest refined edges by ~2e-10 relative, the
  // flow's own curvature, while its sides and atlas meet their targets by far.
  const EdgeData<double> flat = refined_flat_lengths(basis.refined, closed, metric_lengths);
  const auto edge_length = [&](Index h) -> double { return flat[HalfedgeMesh::edge(domain.surface_halfedge[h])]; };
  const Index root_face = central_face(domain.disk);
  {
    FlatDevelopment<double> in_double = develop_flat_disk<double>(domain.disk, edge_length, root_face);
    s.double_layout_edge_error = in_double.max_relative_edge_error;
    s.position = std::move(in_double.position);
  }
  centre(s.position);
  s.lattice = flat_lattice(domain, s.position);
  log.add_seconds("layout_and_lattice", clock.seconds());
  log.stage("affine atlas");
  clock.restart();
  s.atlas = affine_atlas(domain, s.position, s.lattice);
  log.add_seconds("atlas", clock.seconds());
  s.double_shortfall = shortfall(s.lattice, s.atlas, options.side_target);
  s.quad_precision = options.quad_precision == QuadPrecision::Always || !s.double_shortfall.empty();
  s.layout_edge_error = s.double_layout_edge_error;
  if (s.quad_precision) {
    log.stage("flat metric, layout and atlas in quadruple precision" +
              (s.double_shortfall.empty() ? std::string() : " (in double: " + s.double_shortfall + ")"));
    clock.restart();
    // One vertex keeps its scale: the Hessian of a closed surface is singular along constant w,
    // and the curvature there is minus the others' sum (Gauss-Bonnet), so it goes to zero with them.
    s.quad_polish = polish_flat_metric_in_quad(closed, metric_lengths, {0});
    log.add_seconds("quad_polish", clock.seconds());
    const EdgeData<Quad> flat_quad = refined_flat_lengths(basis.refined, closed, s.quad_polish->length);
    s.quad_polish->length = {};
    QuadFlatLayout in_quad = develop_flat_disk<Quad>(
        domain.disk, [&](Index h) -> Quad { return flat_quad[HalfedgeMesh::edge(domain.surface_halfedge[h])]; },
        root_face);
    s.layout_edge_error = in_quad.max_relative_edge_error;
    centre(in_quad.position);
    for (Index v = 0; v < domain.disk.vertex_count(); ++v)
      s.position[std::size_t(v)] = {double(in_quad.position[v].x()), double(in_quad.position[v].y())};
    s.lattice = flat_lattice(domain, in_quad.position);
    s.atlas = affine_atlas(domain, in_quad.position, s.lattice);
    log.add_seconds("quad_layout_and_atlas", clock.seconds());
  }
  // An atlas that misses faces or folds is no atlas: refuse, as genus >= 2 does (the faces are of
  // the refined mesh, their input face in brackets).
  if (!s.atlas.outcome().ok()) {
    const Index face = s.atlas.uncovered_faces > 0 ? s.atlas.first_uncovered_face : s.atlas.first_folded_face;
    char message[400];
    std::snprintf(
        message, sizeof message,
        "the flat atlas lost precision: %lld faces in no chart and %lld folded in a chart (first: refined face %lld, "
        "input face %lld), with the domain laid out in %s (double layout edge error %.2g)",
        static_cast<long long>(s.atlas.uncovered_faces), static_cast<long long>(s.atlas.folded_faces),
        static_cast<long long>(face), static_cast<long long>(basis.refined.input_face[std::size_t(face)]),
        s.quad_precision ? "quad" : "double", s.double_layout_edge_error);
    holomorphic_task.wait();
    fail(Status::PrecisionLost, message);
  }
  for (const auto& [what, value] :
       {std::pair<const char*, double>{"paired sides mismatch", s.lattice.max_side_mismatch},
        std::pair<const char*, double>{"the atlas's transitions miss", s.atlas.max_transition_residual}}) {
    if (!(value > options.side_target)) continue;
    char warning[200];
    std::snprintf(warning, sizeof warning, "%s by %.2g (relative to |w1|), above the %s target", what, value,
                  target_text(options.side_target).c_str());
    log.warn(warning);
  }

  // Where the input sits in a double: its faces on the refined mesh, and its boundary curves
  // with their flat lengths and geodesic curvature.
  if (result.doubled) {
    const HalfedgeMesh& rm = basis.refined.mesh;
    s.original_face.assign(std::size_t(rm.face_count()), 1);
    for (Index f = 0; f < rm.face_count(); ++f) {
      const Index closed_face = basis.refined.input_face[std::size_t(f)];
      s.original_face[std::size_t(f)] = !metric.double_cover->face_is_mirror[std::size_t(
          refinement ? refinement->input_face[std::size_t(closed_face)] : closed_face)];
    }
    s.boundary_curves = original_boundary_curves(rm, s.original_face);
    VertexData<double> angle_sum(rm, 0.0);
    for (Index f = 0; f < rm.face_count(); ++f) {
      if (!s.original_face[std::size_t(f)]) continue;
      const Index h0 = rm.face_halfedge(f), h1 = rm.next(h0), h2 = rm.next(h1);
      const auto a = corner_angles_from_lengths(flat[HalfedgeMesh::edge(h1)], flat[HalfedgeMesh::edge(h2)],
                                                flat[HalfedgeMesh::edge(h0)]);
      angle_sum[rm.tail(h0)] += a[0], angle_sum[rm.tail(h1)] += a[1], angle_sum[rm.tail(h2)] += a[2];
    }
    for (FlatBoundaryCurve& curve : s.boundary_curves) {
      for (Index h : curve.halfedges) {
        curve.length += flat[HalfedgeMesh::edge(h)];
        const Index v = rm.tail(h);
        curve.max_geodesic_curvature =
            std::max(curve.max_geodesic_curvature, std::abs(std::numbers::pi - angle_sum[v]));
        if (v < metric.mesh.vertex_count())
          curve.vertices.push_back(metric.double_cover->original_vertex[std::size_t(v)]);
      }
      curve.closed = rm.head(curve.halfedges.back()) == rm.tail(curve.halfedges.front());
    }
  }

  auto [holomorphic, holomorphic_seconds] = holomorphic_task.get();
  s.holomorphic = std::move(holomorphic);
  log.add_seconds("holomorphic_form", holomorphic_seconds);
  // The two moduli are independent discretizations of one conformal class; a gap far above
  // discretization error means the flow's metric is not conformal to the input (a circle packing
  // fitted badly to skinny triangles does this), not that either computation failed.
  s.tau_gap = std::abs(s.lattice.reduced.tau - s.holomorphic.reduced.tau) / std::abs(s.holomorphic.reduced.tau);
  if (s.tau_gap > options.modulus_gap_warning) {
    // Vertex scaling is discretely conformal to the input to rounding (its cross ratios are kept),
    // so there the gap is between two discretizations of one conformal class (slivers, or a mesh
    // coarse for its conformal distortion); advice to switch schemes would send the user in a circle.
    const bool fitted = metric.scheme == ConformalScheme::CirclePacking;
    char warning[400];
    std::snprintf(
        warning, sizeof warning,
        "the modulus of the flat metric (%s scheme) and of the holomorphic 1-form differ by %.2g relative; %s",
        conformal_scheme_name(metric.scheme), s.tau_gap,
        fitted ? "the fitted metric is not conformal to the input here, try the scheme vertex-scaling"
               : "the metric is discretely conformal to the input, so the two discretizations of its conformal class "
                 "disagree (slivers, or a mesh coarse for its conformal distortion)");
    log.warn(warning);
  }
}

}  // namespace erlangen::detail
