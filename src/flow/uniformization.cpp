#include "erlangen/flow/uniformization.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erlangen {

const char* conformal_scheme_name(ConformalScheme scheme) {
  switch (scheme) {
    case ConformalScheme::CirclePacking: return "circle-packing";
    case ConformalScheme::VertexScaling: return "vertex-scaling";
    case ConformalScheme::VertexScalingFixed: return "vertex-scaling-fixed";
  }
  return "unknown";
}

ConformalScheme conformal_scheme_from_name(const std::string& name) {
  for (ConformalScheme s :
       {ConformalScheme::CirclePacking, ConformalScheme::VertexScaling, ConformalScheme::VertexScalingFixed})
    if (name == conformal_scheme_name(s)) return s;
  throw InputError("unknown conformal scheme '" + name + "' (circle-packing, vertex-scaling, vertex-scaling-fixed)");
}

Background uniformization_background(int euler_characteristic) {
  if (euler_characteristic < 0) return Background::Hyperbolic;
  if (euler_characteristic == 0) return Background::Euclidean;
  return Background::Spherical;
}

Uniformization uniformize(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                          const UniformizationOptions& options) {
  Uniformization result;
  if (mesh.boundary_loop_count() > 0) {
    result.double_cover = double_cover(mesh);
    result.mesh = result.double_cover->mesh;
    result.input_lengths = EdgeData<double>(result.mesh);
    for (Index e = 0; e < result.mesh.edge_count(); ++e)
      result.input_lengths[e] = lengths[result.double_cover->original_edge[e]];
  } else {
    result.mesh = mesh;
    result.input_lengths = lengths;
  }
  result.length_scale = normalizing_length_scale(result.input_lengths);
  if (result.length_scale != 1)
    for (double& l : result.input_lengths) l /= result.length_scale;
  const int chi = result.mesh.euler_characteristic();
  result.genus = (2 - chi) / 2;
  result.background = uniformization_background(chi);
  result.scheme = options.scheme;
  if (options.scheme == ConformalScheme::CirclePacking) {
    result.packing = fit_circle_packing(result.mesh, result.input_lengths);
    result.flow = circle_packing_flow(result.mesh, result.packing, result.background, options.flow);
  } else {
    result.flow = vertex_scaling_flow(result.mesh, result.input_lengths, result.background, options.flow,
                                      options.scheme == ConformalScheme::VertexScaling);
  }
  if (result.flow.status == FlowStatus::NoSolution && result.background == Background::Spherical)
    // The flow itself has no spherical metrics: a genus-0 surface's constant-curvature metrics
    // form the Möbius group's orbit, so no length is canonical without a normalization, which
    // the map to the sphere makes (spherical_uniformization.hpp, Möbius-centred).
    result.flow.reason =
        "genus 0: the flow has no spherical metric; run `erlangen structure`, which maps the surface "
        "conformally onto the unit sphere (sphere.obj, structure.json)";
  if (result.flow.lengths.size() == result.mesh.edge_count())
    result.accuracy = conformal_accuracy(
        result.mesh,
        result.flow.triangulation ? delaunay_class_lengths(result.mesh, result.input_lengths) : result.input_lengths,
        result.flow.triangulation ? *result.flow.triangulation : result.mesh, result.flow.lengths, result.background);
  if (!result.flow.triangulation) {
    result.mesh_lengths = result.flow.lengths;
  } else if (result.flow.converged() && result.background != Background::Spherical) {
    result.straightened = straighten_input_edges(result.mesh, *result.flow.triangulation, result.flow.lengths,
                                                 result.background, result.flow.flip_log);
    if (result.straightened->valid) result.mesh_lengths = result.straightened->lengths;
    else
      result.refinement =
          common_refinement(result.mesh, *result.flow.triangulation, result.flow.lengths, result.background,
                            result.flow.flip_log, result.input_lengths, result.flow.u);
  }
  if (result.mesh_lengths.size() == 0) return result;

  result.lengths_on_input = EdgeData<double>(mesh, 0.0);
  if (!result.double_cover) {
    result.lengths_on_input = result.mesh_lengths;
    return result;
  }
  // Restrict to the original half: edges of faces [0, F) of the double; compare with the mirror.
  const DoubleCover& dc = *result.double_cover;
  DoubleCoverReport report;
  report.genus = result.genus;
  report.original_faces = dc.original_face_count;
  std::vector<double> mirror(mesh.edge_count(), -1.0);
  for (Index f = 0; f < result.mesh.face_count(); ++f) {
    Index h = result.mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = result.mesh.next(h)) {
      const Index e = HalfedgeMesh::edge(h), o = dc.original_edge[e];
      if (!dc.face_is_mirror[f]) result.lengths_on_input[o] = result.mesh_lengths[e];
      else mirror[o] = result.mesh_lengths[e];
    }
  }
  for (Index o = 0; o < mesh.edge_count(); ++o)
    report.mirror_symmetry_error = std::max(
        report.mirror_symmetry_error, std::abs(mirror[o] - result.lengths_on_input[o]) / result.lengths_on_input[o]);
  if (result.background != Background::Spherical) {
    // Angles in the background's geometry on the original half.
    VertexData<double> sums(mesh, 0.0);
    for (Index f = 0; f < mesh.face_count(); ++f) {
      const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
      const auto& l = result.lengths_on_input;
      const auto a = corner_angles_from_lengths(l[HalfedgeMesh::edge(h1)], l[HalfedgeMesh::edge(h2)],
                                                l[HalfedgeMesh::edge(h0)], result.background);
      sums[mesh.tail(h0)] += a[0], sums[mesh.tail(h1)] += a[1], sums[mesh.tail(h2)] += a[2];
    }
    for (Index v = 0; v < mesh.vertex_count(); ++v)
      if (mesh.is_boundary_vertex(v))
        report.boundary_geodesic_curvature =
            std::max(report.boundary_geodesic_curvature, std::abs(std::numbers::pi - sums[v]));
  }
  result.double_report = report;
  return result;
}

const char* metric_source_name(MetricSource s) { return s == MetricSource::Lengths ? "lengths" : "positions"; }

bool Uniformization::uses_common_refinement() const {
  return flow.converged() && mesh_lengths.size() != mesh.edge_count() && refinement && refinement->valid;
}

Outcome Uniformization::usable_metric(bool accepts_refinement) const {
  if (!flow.converged()) return flow.outcome();
  if (accepts_refinement && uses_common_refinement()) return Outcome::success();
  if (mesh_lengths.size() == mesh.edge_count()) return Outcome::success();
  return Outcome::failure(
      Status::Failed,
      "the vertex-scaling flow flipped " + std::to_string(flow.flips) + " edges and " +
          (straightened ? straightened->reason : std::string("the input's edges were not straightened")) +
          (refinement && !refinement->valid ? "; the common refinement failed too: " + refinement->reason
                                            : std::string()) +
          "; use the scheme vertex-scaling-fixed or circle-packing");
}

}  // namespace erlangen
