// Genus 0, or a disk through its double (paper §5.1): the conformal map onto the unit sphere
// (spherical_uniformization.hpp) and the real projective atlas of six cube charts; for a double,
// where its boundary curves lie.
#include "structure_stages.hpp"

#include "erlangen/core/stopwatch.hpp"

#include <Eigen/Dense>

namespace erlangen::detail {

namespace {

// The boundary curves of a doubled surface (as double vertices), the great circle each lies on,
// and how well the map keeps the double's mirror symmetry across it.
std::vector<SphereBoundaryCurve> sphere_boundary_curves(const HalfedgeMesh& surface, const HalfedgeMesh& closed, const DoubleCover& dc,
                                                        const std::vector<Vec3>& x) {
  std::vector<SphereBoundaryCurve> curves;
  for (Index b = 0; b < surface.boundary_loop_count(); ++b) {
    SphereBoundaryCurve c;
    const Index first = surface.boundary_loop_halfedge(b);
    Index h = first;
    do {
      c.vertices.push_back(surface.tail(h));
      h = surface.next(h);
    } while (h != first);
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (Index v : c.vertices) moment += x[std::size_t(v)] * x[std::size_t(v)].transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moment);
    Vec3 normal = eigen.eigenvectors().col(0);
    // Oriented towards the original half.
    double side = 0;
    for (Index f = 0; f < dc.original_face_count; ++f)
      for (Index v : closed.face_vertices(f)) side += normal.dot(x[std::size_t(v)]);
    if (side < 0) normal = -normal;
    c.plane_normal = normal;
    for (Index v : c.vertices) c.max_distance_from_great_circle = std::max(c.max_distance_from_great_circle, std::abs(normal.dot(x[std::size_t(v)])));
    for (Index f = 0; f < dc.original_face_count; ++f) {
      const Triangle tri = closed.face_vertices(f);
      c.original_faces_on_normal_side += normal.dot(x[std::size_t(tri[0])] + x[std::size_t(tri[1])] + x[std::size_t(tri[2])]) > 0;
    }
    // Mirror symmetry: the reflection in that plane should swap each vertex with its copy.
    const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
    for (Index w = surface.vertex_count(); w < closed.vertex_count(); ++w)
      c.max_mirror_symmetry_error = std::max(
          c.max_mirror_symmetry_error, (reflection * x[std::size_t(dc.original_vertex[std::size_t(w)])] - x[std::size_t(w)]).norm());
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace

void spherical_structure(SurfaceStructure& result, const HalfedgeMesh& surface, const EdgeData<double>& input_lengths,
                         std::span<const Vec3> positions, const StructureOptions& options) {
  const StageLog log(result, options);
  SphericalStructure& s = result.geometry.emplace<SphericalStructure>();
  EdgeData<double> lengths = input_lengths;
  SphericalUniformizationOptions sphere;
  if (options.quad_precision == QuadPrecision::Always) sphere.quad_precision = SphereQuadPrecision::Always;
  sphere.flow = options.flow;
  // A chosen scheme chooses the flip policy; without one the fixed triangulation is tried first.
  if (options.scheme) sphere.flips = *options.scheme == ConformalScheme::VertexScaling ? SphereFlipPolicy::Always : SphereFlipPolicy::Never;
  s.flip_policy = sphere.flips;
  if (result.doubled) {
    s.double_cover = double_cover(surface);
    s.closed = s.double_cover->mesh;
    lengths = EdgeData<double>(s.closed);
    for (Index e = 0; e < s.closed.edge_count(); ++e) lengths[e] = input_lengths[s.double_cover->original_edge[std::size_t(e)]];
    // A boundary vertex as the puncture keeps the double's mirror symmetry exact (double vertex
    // v is input vertex v, surgery.hpp).
    std::vector<Index> boundary;
    for (Index v = 0; v < surface.vertex_count(); ++v)
      if (surface.is_boundary_vertex(v)) boundary.push_back(v);
    sphere.puncture_vertex = choose_puncture_vertex(s.closed, lengths, boundary);
  } else {
    s.closed = surface;
  }
  // The double's vertex v is the surface's vertex v (surgery.hpp).
  if (options.puncture_vertex) sphere.puncture_vertex = *options.puncture_vertex;
  if (!positions.empty() && result.metric_source == MetricSource::Positions) {
    sphere.positions.resize(std::size_t(s.closed.vertex_count()));
    for (Index v = 0; v < s.closed.vertex_count(); ++v)
      sphere.positions[std::size_t(v)] = positions[std::size_t(result.doubled ? s.double_cover->original_vertex[std::size_t(v)] : v)];
  }
  log.stage("conformal map to the sphere");
  const Stopwatch clock;
  s.map = uniformize_sphere(s.closed, lengths, sphere);
  log.add_seconds("spherical_map", clock.seconds());
  log.add_seconds("spherical_map_quad", s.map.quad_seconds);
  require(s.map.outcome());
  if (s.map.refinement && !s.map.refinement_used) {
    char warning[400];
    std::snprintf(warning, sizeof warning, "the common refinement failed (%s); the input's faces are drawn straight, %lld of them inverted",
                  s.map.refinement->disk.reason.c_str(), static_cast<long long>(s.map.straight_inverted_faces));
    log.warn(warning);
  }

  // After flips whose straight drawing folds, the atlas runs on the common refinement, where
  // every input edge is drawn along its true curve (SphereRefinement); its first vertices are the
  // input's, so the boundary curves keep their indices.
  log.stage("projective atlas");
  const Stopwatch atlas_clock;
  s.atlas = projective_cube_atlas(s.drawn_mesh(), s.drawn_positions());
  log.add_seconds("atlas", atlas_clock.seconds());
  if (result.doubled) s.boundary_curves = sphere_boundary_curves(surface, s.closed, *s.double_cover, s.map.positions);
}

}  // namespace erlangen::detail
