// The quad curvature against closed forms, and the polish on a metric perturbed off flatness.
#include "erlangen/flow/quad_flat_metric.hpp"

#include "../test_meshes.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace erlangen {
namespace {

TEST(QuadCurvature, OctahedronHasAngleDefectTwoPiOverThree) {
  // Each vertex of the regular octahedron has four equilateral corners: K = 2 pi - 4 pi / 3.
  const Surface s = build_surface(test::octahedron());
  const EdgeData<Quad> l(s.mesh, Quad(1));
  const VertexData<double> k = quad_curvature(s.mesh, l);
  for (double x : k) EXPECT_NEAR(x, 2 * std::numbers::pi / 3, 1e-15);
}

TEST(QuadCurvature, PlanarGridIsFlatToQuadRounding) {
  // The grid square's lengths in quad from its double vertices: interior K = 0, the corners of the
  // square pi - pi / 2 = pi / 2, other boundary vertices 0.
  const Surface s = build_surface(test::grid_square(6));
  EdgeData<Quad> l(s.mesh);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    l[e] =
        quad_sqrt((s.positions[s.mesh.tail(h)].cast<Quad>() - s.positions[s.mesh.head(h)].cast<Quad>()).squaredNorm());
  }
  const VertexData<double> k = quad_curvature(s.mesh, l);
  double interior = 0;
  for (Index v = 0; v < s.mesh.vertex_count(); ++v) {
    const Vec3& p = s.positions[v];
    const bool corner = (p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1);
    if (corner) EXPECT_NEAR(k[v], std::numbers::pi / 2, 1e-15);
    else interior = std::max(interior, std::abs(k[v]));
  }
  EXPECT_LT(interior, 1e-30);
}

TEST(QuadFlatMetric, PolishDrivesAPerturbedFlatMetricToQuadRounding) {
  // A flat grid's lengths scaled by e^{(w_i + w_j)/2} with w ~ 1e-9 at the interior vertices: the
  // boundary fixed (w = 0 there), the polish must find the flat metric again, K <= 1e-28 and the
  // correction -w.
  const Surface s = build_surface(test::grid_square(8));
  const HalfedgeMesh& m = s.mesh;
  std::vector<double> w(m.vertex_count(), 0.0);
  std::vector<Index> boundary;
  for (Index v = 0; v < m.vertex_count(); ++v)
    if (m.is_boundary_vertex(v)) boundary.push_back(v);
    else w[v] = 1e-9 * std::sin(3.0 * v);
  EdgeData<double> l = edge_lengths_from_positions(m, s.positions);
  for (Index e = 0; e < m.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    l[e] *= std::exp((w[m.tail(h)] + w[m.head(h)]) / 2);
  }
  const QuadFlatMetric metric = polish_flat_metric_in_quad(m, l, boundary);
  EXPECT_GT(metric.initial_max_curvature, 1e-10);
  EXPECT_LE(metric.max_curvature, 1e-28);
  EXPECT_GE(metric.steps, 2);  // from 1e-9 the first step leaves ~1e-18 (quadratic term)
  double largest = 0;
  for (double x : w) largest = std::max(largest, std::abs(x));
  // The flat metric with these boundary lengths is the grid's up to the double rounding of l.
  EXPECT_NEAR(metric.max_correction, largest, 1e-14);
}

}  // namespace
}  // namespace erlangen
