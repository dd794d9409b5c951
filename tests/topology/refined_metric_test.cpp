#include "erlangen/topology/refined_metric.hpp"

#include "erlangen/flow/quad_polish.hpp"
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <quadmath.h>
#include <map>
#include <numbers>

namespace erlangen {
namespace {

// The hyperbolic metric of the input carried onto the mesh the basis refined: a hyperbolic
// metric again (angle sum 2 pi at every vertex, new ones included), of area 4 pi (g - 1), with
// the unsplit input edges keeping their lengths.
TEST(RefinedHyperbolicLengths, CarryTheInputsMetricIsometrically) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 2;
  options.target_faces = 3000;
  const Surface s = build_surface(generate_surface(options));
  const EdgeData<double> input_lengths = edge_lengths_from_positions(s.mesh, s.positions);
  const CanonicalBasis basis = canonical_basis(s.mesh, input_lengths);
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok) << basis.reason;
  const HalfedgeMesh& refined = basis.refined.mesh;
  ASSERT_GT(refined.vertex_count(), s.mesh.vertex_count());  // the test needs new vertices
  const Uniformization metric = uniformize(s.mesh, input_lengths);
  ASSERT_TRUE(metric.flow.converged()) << metric.flow.reason;
  // The metric on the mesh's own edges (after flips: straightened onto them).
  ASSERT_EQ(metric.mesh_lengths.size(), metric.mesh.edge_count());
  const EdgeData<double> carried = refined_hyperbolic_lengths(basis.refined, s.mesh, metric.mesh_lengths);

  std::vector<double> angle_sum(std::size_t(refined.vertex_count()), 0.0);
  double area = 0;
  for (Index f = 0; f < refined.face_count(); ++f) {
    const Index h0 = refined.face_halfedge(f), h1 = refined.next(h0), h2 = refined.next(h1);
    const double a = carried[HalfedgeMesh::edge(h0)], b = carried[HalfedgeMesh::edge(h1)],
                 c = carried[HalfedgeMesh::edge(h2)];
    ASSERT_TRUE(a > 0 && b > 0 && c > 0) << "face " << f;
    const std::array<double, 3> angle = corner_angles_from_lengths(a, b, c, Background::Hyperbolic);
    // corner_angles_from_lengths: angle k opposite side k; side a = h0 is opposite tail(h2).
    angle_sum[std::size_t(refined.tail(h2))] += angle[0];
    angle_sum[std::size_t(refined.tail(h0))] += angle[1];
    angle_sum[std::size_t(refined.tail(h1))] += angle[2];
    area += std::numbers::pi - angle[0] - angle[1] - angle[2];
  }
  double worst = 0;
  for (double sum : angle_sum) worst = std::max(worst, std::abs(sum - 2 * std::numbers::pi));
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(area, 4 * std::numbers::pi, 1e-9);

  // Refined edges between two input vertices that are input edges keep the flow's length.
  std::map<std::pair<Index, Index>, Index> input_edge;
  for (Index e = 0; e < s.mesh.edge_count(); ++e) {
    const Index u = s.mesh.tail(2 * e), v = s.mesh.head(2 * e);
    input_edge[{std::min(u, v), std::max(u, v)}] = e;
  }
  int kept = 0;
  for (Index e = 0; e < refined.edge_count(); ++e) {
    const SurfacePoint &p = basis.refined.input_point[refined.tail(2 * e)],
                       &q = basis.refined.input_point[refined.head(2 * e)];
    if (p.input_vertex == kInvalidIndex || q.input_vertex == kInvalidIndex) continue;
    const auto it =
        input_edge.find({std::min(p.input_vertex, q.input_vertex), std::max(p.input_vertex, q.input_vertex)});
    if (it == input_edge.end()) continue;
    EXPECT_NEAR(carried[e], metric.mesh_lengths[it->second], 1e-12 * metric.mesh_lengths[it->second]);
    ++kept;
  }
  EXPECT_GT(kept, s.mesh.edge_count() / 2);
}

// The quadruple-precision version on a metric polished in it: the refined metric keeps the
// polish's curvature at every vertex, the new ones included (the double version rounds a refined
// edge of length l to ~1e-16 / l relative), and agrees with the double refined lengths to their
// own rounding.
TEST(RefinedHyperbolicLengths, QuadrupleCarryThePolishedMetric) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 2;
  options.target_faces = 1500;
  const Surface s = build_surface(generate_surface(options));
  const EdgeData<double> input_lengths = edge_lengths_from_positions(s.mesh, s.positions);
  const CanonicalBasis basis = canonical_basis(s.mesh, input_lengths);
  ASSERT_EQ(basis.status, CanonicalBasisStatus::Ok) << basis.reason;
  ASSERT_GT(basis.refined.mesh.vertex_count(), s.mesh.vertex_count());
  const Uniformization metric = uniformize(s.mesh, input_lengths);
  ASSERT_TRUE(metric.flow.converged()) << metric.flow.reason;
  // The metric on the mesh's own edges (after flips: straightened onto them).
  ASSERT_EQ(metric.mesh_lengths.size(), metric.mesh.edge_count());
  const QuadPolishedMetric polished = polish_hyperbolic_metric(s.mesh, metric.mesh_lengths);
  ASSERT_TRUE(polished.converged) << polished.reason;
  const EdgeData<Quad> quad = refined_hyperbolic_lengths(basis.refined, s.mesh, polished.lengths);
  const EdgeData<double> rounded = refined_hyperbolic_lengths(basis.refined, s.mesh, metric.mesh_lengths);
  const VertexData<Quad> k = hyperbolic_curvature(basis.refined.mesh, quad);
  double worst_k = 0, worst_relative = 0;
  for (Index v = 0; v < k.size(); ++v) worst_k = std::max(worst_k, double(fabsq(k[v])));
  for (Index e = 0; e < quad.size(); ++e)
    worst_relative = std::max(worst_relative, std::abs(double(quad[e]) - rounded[e]) / rounded[e]);
  EXPECT_LT(worst_k, 1e-24);
  // The double refined lengths round to ~1e-16 / l relative (observed 1.5e-14; slivers of the
  // refinement can be 1e-4 long) and the flow moved them by ~1e-14.
  EXPECT_LT(worst_relative, 1e-11);
  std::printf("refined: max |K| %.3g, largest relative difference from the double lengths %.3g\n", worst_k,
              worst_relative);
}

}  // namespace
}  // namespace erlangen
