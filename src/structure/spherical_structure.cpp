// Genus 0, or a disk through its double (paper §5.1): the conformal map onto the unit sphere
// (spherical_uniformization.hpp) and the real projective atlas of six cube charts; for a double,
// where its boundary curves lie.
#include "structure_stages.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/core/stopwatch.hpp"

#include <Eigen/Dense>

namespace erlangen::detail {

namespace {

// The boundary curves of a doubled surface (as double vertices), the great circle each lies on,
// and how well the map keeps the double's mirror symmetry across it.
std::vector<SphereBoundaryCurve> sphere_boundary_curves(const HalfedgeMesh& surface, const HalfedgeMesh& closed,
                                                        const DoubleCover& dc, const std::vector<Vec3>& x) {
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
    for (Index v : c.vertices)
      c.max_distance_from_great_circle =
          std::max(c.max_distance_from_great_circle, std::abs(normal.dot(x[std::size_t(v)])));
    for (Index f = 0; f < dc.original_face_count; ++f) {
      const Triangle tri = closed.face_vertices(f);
      c.original_faces_on_normal_side +=
          normal.dot(x[std::size_t(tri[0])] + x[std::size_t(tri[1])] + x[std::size_t(tri[2])]) > 0;
    }
    // Mirror symmetry: the reflection in that plane should swap each vertex with its copy.
    const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
    for (Index w = surface.vertex_count(); w < closed.vertex_count(); ++w)
      c.max_mirror_symmetry_error =
          std::max(c.max_mirror_symmetry_error,
                   (reflection * x[std::size_t(dc.original_vertex[std::size_t(w)])] - x[std::size_t(w)]).norm());
    curves.push_back(std::move(c));
  }
  return curves;
}

// A mesh too coarse for the map to the sphere: the punctured disk needs vertices off the
// puncture's star, and the cube charts faces smaller than a hemisphere (a tetrahedron has neither).
constexpr Index kMinVertices = 12;

struct Subdivided {
  HalfedgeMesh mesh;
  EdgeData<double> lengths;
  std::vector<Vec3> positions;     // empty without positions
  std::vector<Index> face_origin;  // per face: the face it lies in
};

// The 1-to-4 midpoint subdivision with its metric: every triangle into four, the new vertices at
// the edges' midpoints (after the mesh's own, whose indices stay). The midpoint triangle of a flat
// triangle has half its sides, so the piecewise flat surface, and the lengths, are exact.
Subdivided subdivide_at_midpoints(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                  const std::vector<Vec3>& positions) {
  const Index n = mesh.vertex_count();
  Subdivided out;
  if (!positions.empty()) {
    out.positions = positions;
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      out.positions.push_back(0.5 * (positions[std::size_t(mesh.tail(h))] + positions[std::size_t(mesh.head(h))]));
    }
  }
  // Face f's triangles 4f + k: the corner at its k-th vertex, then the midpoint triangle. A
  // halfedge's first half is corner 0 of triangle 4f + k, its second half corner 2 of 4f + k + 1;
  // the glued halves cross (a twin's first half is glued to this one's second), which also keeps
  // two edges between the same vertices apart (a single triangle's double).
  std::vector<Triangle> triangles;
  std::vector<double> corner_length;
  std::vector<Index> twin(std::size_t(12 * mesh.face_count()), kInvalidIndex);
  const auto slot = [&](Index h) {  // (face, position of h in it)
    const Index f = mesh.face(h), h0 = mesh.face_halfedge(f);
    return std::pair{f, h == h0 ? 0 : h == mesh.next(h0) ? 1 : 2};
  };
  const auto first_half = [](Index f, int k) { return 3 * (4 * f + k); };
  const auto second_half = [](Index f, int k) { return 3 * (4 * f + (k + 1) % 3) + 2; };
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h[3] = {mesh.face_halfedge(f), mesh.next(mesh.face_halfedge(f)),
                        mesh.next(mesh.next(mesh.face_halfedge(f)))};
    Index v[3], m[3];
    double l[3];
    for (int k = 0; k < 3; ++k)
      v[k] = mesh.tail(h[k]), m[k] = n + HalfedgeMesh::edge(h[k]), l[k] = lengths[HalfedgeMesh::edge(h[k])];
    for (int k = 0; k < 3; ++k) {
      triangles.push_back({v[k], m[k], m[(k + 2) % 3]});
      // v_k -> m_k (half of side k), m_k -> m_{k-1} (the midline, half of side k+1), m_{k-1} -> v_k
      corner_length.insert(corner_length.end(), {l[k] / 2, l[(k + 1) % 3] / 2, l[(k + 2) % 3] / 2});
      out.face_origin.push_back(f);
    }
    triangles.push_back({m[0], m[1], m[2]});
    corner_length.insert(corner_length.end(), {l[2] / 2, l[0] / 2, l[1] / 2});
    out.face_origin.push_back(f);
    // Inner corners: triangle k's corner 1 (m_k -> m_{k-1}) against the midpoint triangle's.
    const Index inner = 3 * (4 * f + 3);
    for (int k = 0; k < 3; ++k) {
      const Index corner = 3 * (4 * f + k) + 1, partner = inner + (k + 2) % 3;  // m_{k-1} -> m_k
      twin[std::size_t(corner)] = partner, twin[std::size_t(partner)] = corner;
    }
    for (int k = 0; k < 3; ++k) {
      const auto [g, j] = slot(HalfedgeMesh::twin(h[k]));
      twin[std::size_t(first_half(f, k))] = second_half(g, j);
      twin[std::size_t(second_half(f, k))] = first_half(g, j);
    }
  }
  out.mesh = HalfedgeMesh::from_glued_corners(triangles, n + mesh.edge_count(), twin);
  out.lengths = EdgeData<double>(out.mesh);
  for (Index t = 0; t < out.mesh.face_count(); ++t) {
    Index e = out.mesh.face_halfedge(t);
    for (int i = 0; i < 3; ++i, e = out.mesh.next(e)) {
      const int k = out.mesh.tail(e) == triangles[std::size_t(t)][0]   ? 0
                    : out.mesh.tail(e) == triangles[std::size_t(t)][1] ? 1
                                                                       : 2;
      out.lengths[HalfedgeMesh::edge(e)] = corner_length[std::size_t(3 * t + k)];
    }
  }
  return out;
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
  if (options.scheme)
    sphere.flips =
        *options.scheme == ConformalScheme::VertexScaling ? SphereFlipPolicy::Always : SphereFlipPolicy::Never;
  s.flip_policy = sphere.flips;
  if (result.doubled) {
    s.double_cover = double_cover(surface);
    s.closed = s.double_cover->mesh;
    lengths = EdgeData<double>(s.closed);
    for (Index e = 0; e < s.closed.edge_count(); ++e)
      lengths[e] = input_lengths[s.double_cover->original_edge[std::size_t(e)]];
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
      sphere.positions[std::size_t(v)] =
          positions[std::size_t(result.doubled ? s.double_cover->original_vertex[std::size_t(v)] : v)];
  }
  // A coarse mesh (a tetrahedron, a single triangle's double) is subdivided until it is not; its
  // own vertices keep their indices, so the puncture, the boundary curves and the outputs' first
  // vertices stay the input's.
  // (Not a double: subdividing one glues faces with the same three vertices, which the punctured
  // disk's construction from vertex triples does not take.)
  const HalfedgeMesh unsubdivided = s.closed.vertex_count() < kMinVertices ? s.closed : HalfedgeMesh();
  while (s.closed.vertex_count() < kMinVertices && !result.doubled) {
    Subdivided finer = subdivide_at_midpoints(s.closed, lengths, sphere.positions);
    for (Index& origin : finer.face_origin)
      origin = s.face_origin.empty() ? origin : s.face_origin[std::size_t(origin)];
    s.closed = std::move(finer.mesh);
    lengths = std::move(finer.lengths);
    sphere.positions = std::move(finer.positions);
    s.face_origin = std::move(finer.face_origin);
    ++s.subdivisions;
  }
  if (s.closed.vertex_count() < kMinVertices)
    fail(Status::InvalidInput,
         "the surface's double has " + std::to_string(s.closed.vertex_count()) +
             " vertices, too few for the map to the sphere (it needs vertices off the puncture's star, " +
             std::to_string(kMinVertices) + " in all); subdivide the mesh");
  log.stage("conformal map to the sphere");
  const Stopwatch clock;
  try {
    s.map = uniformize_sphere(s.closed, lengths, sphere);
  } catch (const TopologyError& e) {
    // The punctured disk is built from vertex triples: a double with two edges between the same
    // vertices (an interior edge of the input joining two boundary vertices) has none.
    if (!result.doubled) throw;
    for (Index h = 0; h < surface.halfedge_count(); h += 2)
      if (!surface.is_boundary_edge(HalfedgeMesh::edge(h)) && surface.is_boundary_vertex(surface.tail(h)) &&
          surface.is_boundary_vertex(surface.head(h)))
        fail(Status::InvalidInput,
             std::string("the map to the sphere cannot run on this surface's double (") + e.what() +
                 "): the input's interior edge (" + std::to_string(surface.tail(h)) + ", " +
                 std::to_string(surface.head(h)) +
                 ") joins two boundary vertices, so the double has two edges between them; split such "
                 "edges (subdivide the mesh)");
    throw;
  }
  log.add_seconds("spherical_map", clock.seconds());
  log.add_seconds("spherical_map_quad", s.map.quad_seconds);
  require(s.map.outcome());
  if (s.map.refinement && !s.map.refinement_used) {
    char warning[400];
    std::snprintf(warning, sizeof warning,
                  "the common refinement failed (%s); the input's faces are drawn straight, %lld of them inverted",
                  s.map.refinement->disk.reason.c_str(), static_cast<long long>(s.map.straight_inverted_faces));
    log.warn(warning);
  }

  // After flips whose straight drawing folds, the atlas runs on the common refinement, where
  // every input edge is drawn along its true curve (SphereRefinement); its first vertices are the
  // input's, so the boundary curves keep their indices.
  log.stage("projective atlas");
  const Stopwatch atlas_clock;
  try {
    s.atlas = projective_cube_atlas(s.drawn_mesh(), s.drawn_positions());
  } catch (const GeometryError& e) {
    // A face of the image wider than every chart's hemisphere: the result says so with its status,
    // like every other stage (surface_structure.hpp), rather than as an exception.
    fail(Status::Failed, std::string("the projective atlas: ") + e.what());
  }
  log.add_seconds("atlas", atlas_clock.seconds());
  if (result.doubled)
    s.boundary_curves =
        sphere_boundary_curves(surface, s.subdivisions ? unsubdivided : s.closed, *s.double_cover, s.map.positions);
}

}  // namespace erlangen::detail
