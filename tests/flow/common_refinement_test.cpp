// The common refinement of the input and the flipped triangulation of the vertex-scaling flow:
// its pieces tile both the input's faces (in the input metric, from the crossings' positions on
// the input edges) and the final triangulation's faces (in the final metric), and carry the final
// metric without curvature, including where straightening folds input faces.
#include "erlangen/flow/common_refinement.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "structure_test_support.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

struct Tiling {
  double input_area_error = 0;  // max over input faces: |sum of pieces - face| / face, input metric
  double final_area_error = 0;  // max over T' faces, final metric
  Index empty_input_faces = 0, empty_final_faces = 0;
};

// Areas of the refinement's triangles in both metrics, summed per input face and per T' face.
Tiling check_tiling(const Surface& s, const Uniformization& u, const CommonRefinement& r) {
  const HalfedgeMesh& in = u.mesh;
  const HalfedgeMesh& fin = *u.flow.triangulation;
  // Refinement vertices' positions on the input surface: vertices, then crossings at s along
  // their input edge (every refinement vertex lies on an input edge or is an input vertex).
  std::vector<Eigen::Vector3d> position(std::size_t(r.mesh.vertex_count()));
  for (Index v = 0; v < r.input_vertices; ++v) position[std::size_t(v)] = s.positions[std::size_t(v)];
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    const RefinementCrossing& x = r.crossings[k];
    const Eigen::Vector3d a = s.positions[std::size_t(in.tail(2 * x.input_edge))],
                          b = s.positions[std::size_t(in.head(2 * x.input_edge))];
    position[std::size_t(r.input_vertices) + k] = (1 - x.s) * a + x.s * b;
  }
  std::vector<double> input_area(std::size_t(in.face_count()), 0), final_area(std::size_t(fin.face_count()), 0);
  for (Index f = 0; f < r.mesh.face_count(); ++f) {
    const Triangle t = r.mesh.face_vertices(f);
    const Eigen::Vector3d& p0 = position[std::size_t(t[0])];
    input_area[std::size_t(r.input_face[std::size_t(f)])] +=
        0.5 * (position[std::size_t(t[1])] - p0).cross(position[std::size_t(t[2])] - p0).norm();
    const Index h0 = r.mesh.face_halfedge(f), h1 = r.mesh.next(h0), h2 = r.mesh.next(h1);
    final_area[std::size_t(r.final_face[std::size_t(f)])] +=
        triangle_area_from_lengths(r.lengths[HalfedgeMesh::edge(h0)], r.lengths[HalfedgeMesh::edge(h1)],
                                   r.lengths[HalfedgeMesh::edge(h2)], u.background);
  }
  Tiling tiling;
  for (Index f = 0; f < in.face_count(); ++f) {
    const Triangle t = in.face_vertices(f);
    const Eigen::Vector3d& p0 = s.positions[std::size_t(t[0])];
    const double area = 0.5 * (s.positions[std::size_t(t[1])] - p0).cross(s.positions[std::size_t(t[2])] - p0).norm();
    tiling.empty_input_faces += input_area[std::size_t(f)] == 0;
    tiling.input_area_error = std::max(tiling.input_area_error, std::abs(input_area[std::size_t(f)] - area) / area);
  }
  for (Index f = 0; f < fin.face_count(); ++f) {
    const Index h0 = fin.face_halfedge(f), h1 = fin.next(h0), h2 = fin.next(h1);
    const auto& l = u.flow.lengths;
    const double area = triangle_area_from_lengths(l[HalfedgeMesh::edge(h0)], l[HalfedgeMesh::edge(h1)],
                                                   l[HalfedgeMesh::edge(h2)], u.background);
    tiling.empty_final_faces += final_area[std::size_t(f)] == 0;
    tiling.final_area_error = std::max(tiling.final_area_error, std::abs(final_area[std::size_t(f)] - area) / area);
  }
  return tiling;
}

void expect_refinement(const Surface& s, const Uniformization& u, const CommonRefinement& r, const char* name) {
  ASSERT_TRUE(r.valid) << r.reason;
  r.mesh.check_invariants();
  // The same surface: Euler characteristic, every input vertex kept, one crossing per vertex more.
  EXPECT_EQ(r.mesh.euler_characteristic(), u.mesh.euler_characteristic());
  EXPECT_EQ(r.mesh.vertex_count(), u.mesh.vertex_count() + Index(r.crossings.size()));
  EXPECT_GT(r.crossings.size(), 0u);
  EXPECT_GT(r.coincident_edges, 0);
  for (const RefinementCrossing& x : r.crossings) {
    EXPECT_GT(x.t, 0);
    EXPECT_LT(x.t, 1);
    EXPECT_GT(x.s, 0);
    EXPECT_LT(x.s, 1);
  }
  EXPECT_LT(r.max_curvature_error, 1e-10);
  // Adjacent T' triangles' maps agree on their shared edge: a sub-segment measured from either side.
  EXPECT_LT(r.max_length_mismatch, 1e-12);
  EXPECT_LT(r.max_input_length_mismatch, 1e-12);
  // Gauss-Bonnet on the refinement: the flow's total area (flat) or -2 pi chi (hyperbolic).
  const double area =
      u.background == Background::Euclidean ? u.flow.total_area : -2 * std::numbers::pi * u.mesh.euler_characteristic();
  EXPECT_NEAR(r.area, area, 1e-11 * area);
  const Tiling tiling = check_tiling(s, u, r);
  EXPECT_EQ(tiling.empty_input_faces, 0);
  EXPECT_EQ(tiling.empty_final_faces, 0);
  EXPECT_LT(tiling.input_area_error, 1e-11);  // observed 4.4e-13 (3D areas of slivers)
  EXPECT_LT(tiling.final_area_error, 1e-12);  // observed 1.1e-15
  std::printf(
      "%s: %lld flips, %zu crossings (longest route %lld), %lld pieces, %lld triangles, %lld of %lld input edges "
      "kept; max |K| %.3g, area error %.3g, side mismatch %.3g / %.3g; tiling errors: input %.3g, final %.3g; %.3f s + "
      "%.3f s\n",
      name, (long long)u.flow.flips, r.crossings.size(), (long long)r.longest_route, (long long)r.pieces,
      (long long)r.mesh.face_count(), (long long)r.coincident_edges, (long long)u.mesh.edge_count(),
      r.max_curvature_error, r.area / area - 1, r.max_length_mismatch, r.max_input_length_mismatch,
      tiling.input_area_error, tiling.final_area_error, r.tracking_seconds, r.geometry_seconds);
}

Uniformization flip_and_flow(const Surface& s) {
  UniformizationOptions options;
  options.scheme = ConformalScheme::VertexScaling;
  return uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), options);
}

TEST(CommonRefinement, SliverTorusTilesBothTriangulations) {
  const Surface s = build_surface(test::with_slivers(test::grid_torus(14, 8), 3, 0.02));
  const Uniformization u = flip_and_flow(s);
  ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
  ASSERT_TRUE(u.flow.triangulation.has_value());
  const CommonRefinement r = common_refinement(u.mesh, *u.flow.triangulation, u.flow.lengths, u.background,
                                               u.flow.flip_log, u.input_lengths, u.flow.u);
  expect_refinement(s, u, r, "torus with slivers");
}

TEST(CommonRefinement, FoldedGenusTwoTilesBothTriangulations) {
  // The straightening's folded case (StraightenedMetric.FoldedInputFacesAreReportedNotPassedOn):
  // the refinement exists whether or not straightened faces fold.
  int folded = 0;
  for (const double pull : {0.003, 0.02}) {
    const Surface s = build_surface(test::with_slivers(test::genus_soup(2, 600), 3, pull));
    const Uniformization u = flip_and_flow(s);
    ASSERT_TRUE(u.flow.converged()) << u.flow.reason;
    ASSERT_TRUE(u.flow.triangulation.has_value());
    folded += u.straightened && !u.straightened->invalid_faces.empty();
    const CommonRefinement r = common_refinement(u.mesh, *u.flow.triangulation, u.flow.lengths, u.background,
                                                 u.flow.flip_log, u.input_lengths, u.flow.u);
    expect_refinement(s, u, r, pull < 0.01 ? "genus 2, slivers at 0.003" : "genus 2, slivers at 0.02");
  }
  std::printf("straightening folded %d of the 2\n", folded);
}

}  // namespace
}  // namespace erlangen
