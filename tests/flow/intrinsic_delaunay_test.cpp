#include "erlangen/flow/intrinsic_delaunay.hpp"

#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace erlangen {
namespace {

// The quadrilateral i, j, k, l as two triangles (i, j, k) and (j, i, l) sharing the diagonal ij.
struct Quad {
  HalfedgeMesh mesh;
  Index diagonal = 0;  // edge ij
};

Quad two_triangles() {
  PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0)};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}};
  test::number_faces(soup);
  Quad q{build_surface(soup).mesh, 0};
  for (Index e = 0; e < q.mesh.edge_count(); ++e)
    if (!q.mesh.is_boundary_edge(e)) q.diagonal = e;
  return q;
}

// lambda on the quad's edges from a distance between vertices; F = id or sinh(d/2).
template <typename Distance>
EdgeData<double> log_lengths(const HalfedgeMesh& m, const Distance& d, bool hyperbolic) {
  EdgeData<double> lambda(m);
  for (Index e = 0; e < m.edge_count(); ++e) {
    const double l = d(m.tail(2 * e), m.head(2 * e));
    lambda[e] = 2 * std::log(hyperbolic ? std::sinh(0.5 * l) : l);
  }
  return lambda;
}

// Points on the hyperboloid from Klein coordinates; hyperbolic distance cosh d = -<p, q>.
struct Hyperboloid {
  double x, y, t;
};
Hyperboloid from_klein(double x, double y) {
  const double s = 1 / std::sqrt(1 - x * x - y * y);
  return {s * x, s * y, s};
}
double hyperbolic_distance(const Hyperboloid& p, const Hyperboloid& q) {
  return std::acosh(std::max(1.0, p.t * q.t - p.x * q.x - p.y * q.y));
}

TEST(IntrinsicDelaunay, PtolemyCommutesWithVertexScaling) {
  // Flipping at u = 0 and scaling gives the same lambda as scaling and then flipping.
  const Quad q = two_triangles();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    EdgeData<double> lambda(q.mesh);
    for (double& x : lambda.values) x = uniform(rng);
    Eigen::VectorXd u(4);
    for (int v = 0; v < 4; ++v) u[v] = uniform(rng);
    EdgeData<double> scaled(q.mesh);
    for (Index e = 0; e < q.mesh.edge_count(); ++e)
      scaled[e] = lambda[e] + u[q.mesh.tail(2 * e)] + u[q.mesh.head(2 * e)];
    const double flipped = ptolemy_flipped_log_length(q.mesh, lambda, q.diagonal);
    const double flipped_scaled = ptolemy_flipped_log_length(q.mesh, scaled, q.diagonal);
    const Index h = 2 * q.diagonal;
    const Index c = q.mesh.tail(q.mesh.prev(h)), d = q.mesh.tail(q.mesh.prev(h + 1));  // the opposite vertices
    EXPECT_NEAR(flipped + u[c] + u[d], flipped_scaled, 1e-13 * (1 + std::abs(flipped_scaled)));
  }
}

TEST(IntrinsicDelaunay, CyclicQuadrilateralsSatisfyPtolemyAndLieOnTheCriterionBoundary) {
  const Quad q = two_triangles();
  const HalfedgeMesh& m = q.mesh;
  const Index h = 2 * q.diagonal;
  const Index i = m.tail(h), j = m.head(h), k = m.tail(m.prev(h)), l = m.tail(m.prev(h + 1));
  // Vertex angles on a circle: i and j, with k on one arc and l on the other.
  std::array<double, 4> phi;
  phi[i] = 0.3, phi[k] = 1.4, phi[j] = 2.9, phi[l] = 4.6;
  for (bool hyperbolic : {false, true}) {
    SCOPED_TRACE(hyperbolic ? "hyperbolic" : "euclidean");
    // Euclidean: the unit circle. Hyperbolic: the circle of radius 1.3 (hyperbolic law of cosines
    // about its centre).
    auto distance = [&](Index a, Index b) {
      if (!hyperbolic) return std::hypot(std::cos(phi[a]) - std::cos(phi[b]), std::sin(phi[a]) - std::sin(phi[b]));
      const double rho = 1.3;
      return std::acosh(std::cosh(rho) * std::cosh(rho) - std::sinh(rho) * std::sinh(rho) * std::cos(phi[a] - phi[b]));
    };
    const EdgeData<double> lambda = log_lengths(m, distance, hyperbolic);
    const double other_diagonal = distance(k, l);
    const double expected = 2 * std::log(hyperbolic ? std::sinh(0.5 * other_diagonal) : other_diagonal);
    EXPECT_NEAR(ptolemy_flipped_log_length(m, lambda, q.diagonal), expected, 1e-13);
    EXPECT_NEAR(delaunay_criterion(m, lambda, Eigen::VectorXd::Zero(4), q.diagonal), 0.0, 1e-13);
    // Moving l inward (inside the circle) makes ij non-Delaunay; outward keeps it Delaunay.
    for (double radius : {0.8, 1.2}) {
      auto moved = [&](Index a, Index b) {
        if (a != l && b != l) return distance(a, b);
        const Index o = a == l ? b : a;
        if (!hyperbolic)
          return std::hypot(std::cos(phi[o]) - radius * std::cos(phi[l]), std::sin(phi[o]) - radius * std::sin(phi[l]));
        const double rho = 1.3, r = 1.3 * radius;
        return std::acosh(std::cosh(rho) * std::cosh(r) - std::sinh(rho) * std::sinh(r) * std::cos(phi[o] - phi[l]));
      };
      const double c = delaunay_criterion(m, log_lengths(m, moved, hyperbolic), Eigen::VectorXd::Zero(4), q.diagonal);
      if (radius < 1) EXPECT_LT(c, -1e-3);
      else EXPECT_GT(c, 1e-3);
    }
  }
}

TEST(IntrinsicDelaunay, HyperbolicCriterionAgreesWithTheEmptyCircleAngleCriterion) {
  // theta_k + theta_l <= the four angles at i and j (the hyperbolic empty-circumcircle
  // condition: the circumcentre splits each triangle into isosceles ones) against the chord
  // criterion in sinh(l/2), on random convex and non-convex quadrilaterals in the Klein disk.
  const Quad q = two_triangles();
  const HalfedgeMesh& m = q.mesh;
  const Index h = 2 * q.diagonal;
  const Index i = m.tail(h), j = m.head(h), k = m.tail(m.prev(h)), l = m.tail(m.prev(h + 1));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-0.9, 0.9);
  int compared = 0, agreed = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<Hyperboloid, 4> p;
    p[i] = from_klein(-0.6, 0.0), p[j] = from_klein(0.6, 0.0);
    const double xk = coord(rng), yk = 0.05 + 0.85 * std::abs(coord(rng)), xl = coord(rng),
                 yl = -0.05 - 0.85 * std::abs(coord(rng));
    if (xk * xk + yk * yk > 0.95 || xl * xl + yl * yl > 0.95) continue;
    p[k] = from_klein(xk, yk), p[l] = from_klein(xl, yl);
    auto d = [&](Index a, Index b) { return hyperbolic_distance(p[a], p[b]); };
    const auto t1 = corner_angles_from_lengths(d(j, k), d(k, i), d(i, j), Background::Hyperbolic);  // at i, j, k
    const auto t2 = corner_angles_from_lengths(d(i, l), d(l, j), d(j, i), Background::Hyperbolic);  // at j, i, l
    const double angle_criterion = t1[0] + t1[1] + t2[0] + t2[1] - t1[2] - t2[2];
    const double chord_criterion = delaunay_criterion(m, log_lengths(m, d, true), Eigen::VectorXd::Zero(4), q.diagonal);
    if (std::abs(angle_criterion) < 1e-6) continue;
    ++compared;
    agreed += (angle_criterion > 0) == (chord_criterion > 0);
  }
  EXPECT_GT(compared, 1000);
  EXPECT_EQ(agreed, compared);
}

TEST(IntrinsicDelaunay, FlipsASliverTorusToDelaunay) {
  // A torus grid with every other quad's diagonal pulled far over: long obtuse triangles.
  PolygonSoup soup = test::grid_torus(16, 8);
  for (Index v = 0; v < Index(soup.positions.size()); v += 3) soup.positions[v] *= 1.15;
  const Surface s = build_surface(soup);
  const HalfedgeMesh& input = s.mesh;
  const EdgeData<double> lengths = edge_lengths_from_positions(input, s.positions);
  HalfedgeMesh mesh = input;
  EdgeData<double> lambda(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e) lambda[e] = 2 * std::log(lengths[e]);
  Eigen::VectorXd u(mesh.vertex_count());
  for (Index v = 0; v < u.size(); ++v) u[v] = 1.5 * std::sin(1.7 * v);  // far from the input metric
  ASSERT_FALSE(is_delaunay(mesh, lambda, u));
  const DelaunayFlips done = make_delaunay(mesh, lambda, u);
  EXPECT_TRUE(done.complete);
  EXPECT_GT(done.flips, 10);
  EXPECT_EQ(done.unflippable, 0);
  EXPECT_TRUE(is_delaunay(mesh, lambda, u));
  mesh.check_invariants();
  Index self_folded = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) self_folded += mesh.degree(v) == 1;
  std::printf("%lld flips, %lld degree-1 vertices\n", (long long)done.flips, (long long)self_folded);
  // The Delaunay triangles are valid and their opposite angles sum to at most pi.
  EdgeData<double> l(mesh);
  for (Index e = 0; e < mesh.edge_count(); ++e)
    l[e] = std::exp(0.5 * (lambda[e] + u[mesh.tail(2 * e)] + u[mesh.head(2 * e)]));
  auto opposite_angle = [&](Index h) {
    const auto a = corner_angles_from_lengths(l[HalfedgeMesh::edge(mesh.next(h))], l[HalfedgeMesh::edge(mesh.prev(h))],
                                              l[HalfedgeMesh::edge(h)], Background::Euclidean);
    return a[2];  // opposite side h
  };
  double worst = -std::numbers::pi;
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = 2 * e;
    ASSERT_TRUE(satisfies_triangle_inequality(l[e], l[HalfedgeMesh::edge(mesh.next(h))],
                                              l[HalfedgeMesh::edge(mesh.prev(h))], Background::Euclidean));
    worst = std::max(worst, opposite_angle(h) + opposite_angle(h + 1) - std::numbers::pi);
  }
  EXPECT_LE(worst, 1e-10);
  // Delaunay already: nothing more to flip.
  EXPECT_EQ(make_delaunay(mesh, lambda, u).flips, 0);
}

TEST(IntrinsicDelaunay, GeodesicFlipIsTheOtherDiagonalWherePtolemyIsNot) {
  // The quadrilateral (0,0), (1,0), (0.5,1), (0.5,-1): the geodesic diagonal joins the last two,
  // length 2; Ptolemy's is (1.25 + 1.25) / 1 = 2.5, the diagonal of another surface.
  const Quad q = two_triangles();
  const Vec3 p[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0)};
  const EdgeData<double> lambda = log_lengths(
      q.mesh, [&](Index a, Index b) { return (p[a] - p[b]).norm(); }, false);
  EXPECT_NEAR(geodesic_flipped_log_length(q.mesh, lambda, q.diagonal), 2 * std::log(2.0), 1e-14);
  EXPECT_NEAR(ptolemy_flipped_log_length(q.mesh, lambda, q.diagonal), 2 * std::log(2.5), 1e-14);
  // On a circle both are the chord.
  const double phi[4] = {0.3, 2.9, 1.4, 4.6};  // i, j on the circle, k on one arc, l on the other
  const EdgeData<double> cyclic = log_lengths(
      q.mesh,
      [&](Index a, Index b) {
        return std::hypot(std::cos(phi[a]) - std::cos(phi[b]), std::sin(phi[a]) - std::sin(phi[b]));
      },
      false);
  const double chord =
      2 * std::log(std::hypot(std::cos(phi[2]) - std::cos(phi[3]), std::sin(phi[2]) - std::sin(phi[3])));
  EXPECT_NEAR(geodesic_flipped_log_length(q.mesh, cyclic, q.diagonal), chord, 1e-13);
  EXPECT_NEAR(ptolemy_flipped_log_length(q.mesh, cyclic, q.diagonal), chord, 1e-13);
}

// A torus of revolution with every vertex moved off the grid: many edges are not Delaunay.
Surface jittered_torus() {
  PolygonSoup soup = test::grid_torus(18, 9);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06);
  for (Vec3& x : soup.positions) x += Vec3(jitter(rng), jitter(rng), jitter(rng));
  return build_surface(soup);
}

TEST(IntrinsicDelaunay, SurfaceClassOfADelaunayInputIsItsOwn) {
  const Surface s = build_surface(test::grid_torus(12, 12, 1.0, 0.45));
  const EdgeData<double> l = edge_lengths_from_positions(s.mesh, s.positions);
  EdgeData<double> lambda(s.mesh);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) lambda[e] = 2 * std::log(l[e]);
  HalfedgeMesh t = s.mesh;
  EdgeData<double> flipped = lambda;
  make_delaunay(t, flipped, Eigen::VectorXd::Zero(s.mesh.vertex_count()));  // ties (cyclic quadrilaterals) aside
  const DelaunayClass c = delaunay_class_log_lengths(t, flipped);
  ASSERT_TRUE(c.valid);
  EXPECT_EQ(c.geodesic_flips, 0);
  for (Index e = 0; e < t.edge_count(); ++e) EXPECT_EQ(c.log_lengths[e], flipped[e]);
}

TEST(IntrinsicDelaunay, SurfaceClassFlipsByPtolemyToTheGeodesicDelaunayTriangulation) {
  // lambda* on the input's edges: Ptolemy flips from it at u = 0 reach the intrinsic Delaunay
  // triangulation of the surface itself, the one geodesic flips reach, with the same lengths
  // (compared as sorted lists: the two flip sequences may order the edge indices differently).
  const Surface s = jittered_torus();
  const EdgeData<double> l = edge_lengths_from_positions(s.mesh, s.positions);
  EdgeData<double> lambda(s.mesh);
  for (Index e = 0; e < s.mesh.edge_count(); ++e) lambda[e] = 2 * std::log(l[e]);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.mesh.vertex_count());
  ASSERT_FALSE(is_delaunay(s.mesh, lambda, zero));
  const DelaunayClass c = delaunay_class_log_lengths(s.mesh, lambda);
  ASSERT_TRUE(c.valid);
  EXPECT_GT(c.geodesic_flips, 20);
  Index changed = 0;
  for (Index e = 0; e < s.mesh.edge_count(); ++e) changed += c.log_lengths[e] != lambda[e];
  EXPECT_GT(changed, 0);
  EXPECT_LE(changed, c.geodesic_flips);

  HalfedgeMesh geodesic = s.mesh, ptolemy = s.mesh;
  EdgeData<double> geodesic_lambda = lambda, ptolemy_lambda = c.log_lengths;
  make_delaunay(geodesic, geodesic_lambda, zero, 1e-12, nullptr, FlipLength::GeodesicDiagonal);
  make_delaunay(ptolemy, ptolemy_lambda, zero);
  EXPECT_TRUE(is_delaunay(ptolemy, ptolemy_lambda, zero));
  std::vector<double> a = geodesic_lambda.values, b = ptolemy_lambda.values;
  std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  EXPECT_LT(worst, 1e-12);
  // Geodesic flips keep the surface: its area. Ptolemy flips from the input's own lambda do not.
  auto area = [](const HalfedgeMesh& m, const EdgeData<double>& lam) {
    double total = 0;
    for (Index f = 0; f < m.face_count(); ++f) {
      const Index h = m.face_halfedge(f);
      auto len = [&](Index g) { return std::exp(0.5 * lam[HalfedgeMesh::edge(g)]); };
      total += triangle_area_from_lengths(len(h), len(m.next(h)), len(m.prev(h)));
    }
    return total;
  };
  EXPECT_NEAR(area(ptolemy, ptolemy_lambda), area(s.mesh, lambda), 1e-12 * area(s.mesh, lambda));
  HalfedgeMesh own = s.mesh;
  EdgeData<double> own_lambda = lambda;
  make_delaunay(own, own_lambda, zero);
  EXPECT_GT(std::abs(area(own, own_lambda) - area(s.mesh, lambda)), 1e-6 * area(s.mesh, lambda));
  std::printf("%lld geodesic flips, %lld edges re-decorated, sorted lengths within %.3g\n", (long long)c.geodesic_flips,
              (long long)changed, worst);
}

}  // namespace
}  // namespace erlangen
