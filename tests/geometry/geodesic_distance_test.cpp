// Fast-marching distance against distances known in closed form: the Euclidean distance on a
// planar grid, the great-circle distance on the round sphere.
#include "erlangen/geometry/geodesic_distance.hpp"

#include "../sphere_test_support.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erlangen {
namespace {

TEST(FastMarchingDistance, PlanarGridIsNearlyEuclidean) {
  const Surface s = build_surface(test::grid_square(40));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  const Index centre = 20 * 41 + 20;
  const std::vector<double> d = fast_marching_distance(s.mesh, lengths, centre);
  double worst = 0, worst_edge_path = 0;
  for (Index v = 0; v < s.mesh.vertex_count(); ++v) {
    const double exact = (s.positions[v] - s.positions[centre]).norm();
    if (v == centre) {
      EXPECT_EQ(d[v], 0.0);
      continue;
    }
    worst = std::max(worst, std::abs(d[v] - exact) / exact);
    // The edge graph's distance is |dx| + |dy| - (sqrt 2 - 1) min(|dx|, |dy|) on this grid.
    const double dx = std::abs(s.positions[v].x() - s.positions[centre].x()),
                 dy = std::abs(s.positions[v].y() - s.positions[centre].y());
    worst_edge_path = std::max(worst_edge_path, (dx + dy - (std::sqrt(2.0) - 1) * std::min(dx, dy)) / exact - 1);
  }
  // Flat and convex, every vertex seen from the centre: exact (observed 7e-16), where the edge
  // graph is 16% long.
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst_edge_path, 0.15);
}

TEST(FastMarchingDistance, RoundSphereIsNearlyGreatCircle) {
  const test::SphereInput in = test::ellipsoid(5000);
  const Index source = 0;
  const std::vector<double> d = fast_marching_distance(in.surface.mesh, in.lengths, source);
  const Vec3 x0 = in.surface.positions[source];
  double worst = 0;
  for (Index v = 0; v < in.surface.mesh.vertex_count(); ++v) {
    const double exact = std::acos(std::clamp(in.surface.positions[v].dot(x0), -1.0, 1.0));
    if (v != source) worst = std::max(worst, std::abs(d[v] - exact) / exact);
  }
  // Observed 1.2%: fast marching's own error and the inscribed polyhedron's geodesics against the sphere's.
  EXPECT_LT(worst, 0.02);
  // 1-Lipschitz along every edge, as a distance must be.
  for (Index e = 0; e < in.surface.mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    EXPECT_LE(std::abs(d[in.surface.mesh.head(h)] - d[in.surface.mesh.tail(h)]), in.lengths[e] * (1 + 1e-12));
  }
}

TEST(FastMarchingDistance, RefusesASourceOutOfRange) {
  const Surface s = build_surface(test::octahedron());
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  EXPECT_THROW(fast_marching_distance(s.mesh, lengths, 6), std::invalid_argument);
}

}  // namespace
}  // namespace erlangen
