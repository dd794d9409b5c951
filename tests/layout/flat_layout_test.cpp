// The flat layouts against a planar mesh's own vertices (its lengths are flat, so the layout is
// the mesh up to a rigid motion), and the quad layout on edges spanning many orders of magnitude.
#include "erlangen/layout/flat_layout.hpp"

#include "erlangen/layout/face_walk.hpp"
#include "erlangen/mesh/surgery.hpp"

#include "../test_meshes.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace erlangen {
namespace {

// A planar disk whose edges shrink geometrically, as a conformal map shrinks a thin tube: the
// strip [0, depth] x [0, 1] on a grid of square cells of side 1/8 under (x, y) -> e^-x (cos y, sin y),
// so the cells at x = depth are e^-depth times those at x = 0 and keep their shape.
Surface exponential_strip(double depth) {
  PolygonSoup soup;
  soup.source = "exponential_strip";
  const int nx = int(std::lround(8 * depth)), ny = 8;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double x = depth * i / nx, y = double(j) / ny;
      soup.positions.emplace_back(std::exp(-x) * std::cos(y), std::exp(-x) * std::sin(y), 0.0);
    }
  auto id = [&](int i, int j) { return Index(i * (ny + 1) + j); };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  test::number_faces(soup);
  SurfaceBuildOptions options;
  options.reject_degenerate_faces = false;  // areas down to 1e-42: below the builder's threshold, not zero
  return build_surface(soup, options);
}

// The lengths of the planar mesh in quad, from its (double) vertices: a flat metric to quad's
// rounding (double lengths are flat only to ~1e-16, which the layout cannot beat).
EdgeData<Quad> quad_lengths(const Surface& s) {
  EdgeData<Quad> l(s.mesh);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const Eigen::Matrix<Quad, 3, 1> d =
        (s.positions[s.mesh.tail(h)].cast<Quad>() - s.positions[s.mesh.head(h)].cast<Quad>());
    l[e] = quad_sqrt(d.squaredNorm());
  }
  return l;
}

TEST(FlatLayoutQuad, KeepsEdgesSpanningTwentyOrdersOfMagnitude) {
  // Cells from 1/8 down to e^-46 / 8 = 1e-21: double coordinates of order 1 cannot hold the small
  // edges (the double layout's relative error there is O(1)), quad keeps them.
  const Surface s = exponential_strip(46.0);
  const EdgeData<Quad> lengths = quad_lengths(s);
  double shortest = 1;
  for (Quad l : lengths) shortest = std::min(shortest, double(l));
  ASSERT_LT(shortest, 1e-20);
  const FlatLayout plain = layout_flat_disk(s.mesh, [&](Index h) { return double(lengths[HalfedgeMesh::edge(h)]); });
  const QuadFlatLayout quad = layout_flat_disk_quad(s.mesh, [&](Index h) { return lengths[HalfedgeMesh::edge(h)]; });
  EXPECT_GT(plain.max_relative_edge_error, 1e-3);  // observed 16
  EXPECT_LT(quad.max_relative_edge_error, 1e-28);  // observed 5.3e-32
  // No face folds, the smallest included.
  for (Index f = 0; f < s.mesh.face_count(); ++f) {
    const Triangle t = s.mesh.face_vertices(f);
    const QuadPoint2 ab = quad.position[t[1]] - quad.position[t[0]], ac = quad.position[t[2]] - quad.position[t[0]];
    EXPECT_GT(double(ab.x() * ac.y() - ab.y() * ac.x()), 0.0) << f;
  }
}

TEST(FlatLayoutQuad, AgreesWithTheDoubleLayoutOnAnOrdinaryDisk) {
  const Surface s = exponential_strip(3.0);
  const EdgeData<Quad> lengths = quad_lengths(s);
  const FlatLayout plain = layout_flat_disk(s.mesh, [&](Index h) { return double(lengths[HalfedgeMesh::edge(h)]); });
  const QuadFlatLayout quad = layout_flat_disk_quad(s.mesh, [&](Index h) { return lengths[HalfedgeMesh::edge(h)]; });
  EXPECT_LT(plain.max_relative_edge_error, 1e-13);  // observed 1.6e-14
  EXPECT_LT(quad.max_relative_edge_error, 1e-30);   // observed 5.8e-33
}

TEST(FaceWalk, EntersEveryFaceOnceFromAFaceEnteredBefore) {
  const Surface s = exponential_strip(2.0);
  const Index root = central_face(s.mesh);
  std::vector<int> entered(s.mesh.face_count(), 0);
  entered[root] = 1;
  Index visits = 0;
  for_each_face_breadth_first(s.mesh, root, [&](Index from, Index into) {
    ++visits;
    EXPECT_EQ(into, HalfedgeMesh::twin(from));
    EXPECT_EQ(entered[s.mesh.face(from)], 1) << "entered from a face not yet entered";
    ++entered[s.mesh.face(into)];
  });
  EXPECT_EQ(visits, s.mesh.face_count() - 1);
  for (Index f = 0; f < s.mesh.face_count(); ++f) EXPECT_EQ(entered[f], 1) << f;
}

TEST(FlatDevelopment, PositionsOnlyMatchTheFramedLayout) {
  // The same spanning tree and root: after layout_flat_disk's re-centring the positions of the
  // frame-free development (double and long double) are the framed layout's, to rounding.
  const Surface s = exponential_strip(3.0);
  const EdgeData<Quad> lengths = quad_lengths(s);
  const std::function<double(Index)> length = [&](Index h) { return double(lengths[HalfedgeMesh::edge(h)]); };
  const FlatLayout framed = layout_flat_disk(s.mesh, length);
  const FlatDevelopment<double> plain = develop_flat_disk<double>(s.mesh, length, central_face(s.mesh));
  const FlatDevelopment<long double> extended = develop_flat_disk<long double>(
      s.mesh, [&](Index h) { return static_cast<long double>(lengths[HalfedgeMesh::edge(h)]); }, central_face(s.mesh));
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  PlanarPoint<long double> extended_centre = PlanarPoint<long double>::Zero();
  for (Index v = 0; v < s.mesh.vertex_count(); ++v)
    centre += plain.position[v], extended_centre += extended.position[v];
  centre /= double(s.mesh.vertex_count());
  extended_centre /= static_cast<long double>(s.mesh.vertex_count());
  double worst = 0, worst_extended = 0;
  for (Index v = 0; v < s.mesh.vertex_count(); ++v) {
    worst = std::max(worst, (plain.position[v] - centre - framed.position[v]).norm());
    const PlanarPoint<long double> q = extended.position[v] - extended_centre;
    worst_extended =
        std::max(worst_extended, (Eigen::Vector2d(double(q.x()), double(q.y())) - framed.position[v]).norm());
  }
  EXPECT_LT(worst, 3e-14);  // observed 7.8e-15 and 7.7e-15: the framed layout's own rounding
  EXPECT_LT(worst_extended, 3e-14);
  EXPECT_LT(plain.max_relative_edge_error, 1e-13);     // observed 1.4e-14
  EXPECT_LT(extended.max_relative_edge_error, 1e-16);  // observed 8.3e-18
  std::printf(
      "positions-only development: %.3g (double), %.3g (long double) from the framed layout; edge errors %.3g, %.3g\n",
      worst, worst_extended, plain.max_relative_edge_error, extended.max_relative_edge_error);
}

}  // namespace
}  // namespace erlangen
