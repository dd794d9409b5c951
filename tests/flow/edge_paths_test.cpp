// Tracking the input's edges through flips: every tracked path is homotopic rel endpoints to its
// edge, checked by developing it in a metric without cone points, where the developed distance
// of any path in the edge's class is the edge's own length.
#include "erlangen/flow/edge_paths.hpp"

#include "erlangen/flow/uniformization.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace erlangen {
namespace {

double corner(const HalfedgeMesh& m, const EdgeData<double>& l, Index g, Background bg) {
  return corner_angle_from_lengths(l[HalfedgeMesh::edge(m.next(g))], l[HalfedgeMesh::edge(g)],
                                   l[HalfedgeMesh::edge(m.prev(g))], bg);
}

// Flips edges of `mesh` in a fixed pseudo-random order, each only where its quadrilateral is
// convex (the flipped diagonal then lies inside it: an intrinsic flip of the same metric), with
// the new diagonal's length from the law of cosines at the quadrilateral's vertex a. Returns the
// log.
std::vector<EdgeFlip> flip_around(HalfedgeMesh& mesh, EdgeData<double>& l, Background bg, int attempts) {
  std::vector<EdgeFlip> log;
  for (int k = 0; k < attempts; ++k) {
    const Index e = Index((std::int64_t(k) * 7919 + 13) % mesh.edge_count());
    const Index h = 2 * e, t = 2 * e + 1;
    if (mesh.face(h) == mesh.face(t)) continue;
    // Quadrilateral a -> d -> b -> c: angle at a = corner of h plus corner of next(t) (a -> d).
    const double at_a = corner(mesh, l, h, bg) + corner(mesh, l, mesh.next(t), bg);
    const double at_b = corner(mesh, l, t, bg) + corner(mesh, l, mesh.next(h), bg);
    if (at_a >= std::numbers::pi - 1e-3 || at_b >= std::numbers::pi - 1e-3) continue;
    const double ac = l[HalfedgeMesh::edge(mesh.prev(h))], ad = l[HalfedgeMesh::edge(mesh.next(t))];
    // The laws of cosines in haversine form, free of the cancellation of cos near 1.
    const double half = std::sin(0.5 * at_a);
    const double cd = bg == Background::Euclidean
                          ? std::sqrt((ac - ad) * (ac - ad) + 4 * ac * ad * half * half)
                          : 2 * std::asinh(std::sqrt(std::pow(std::sinh(0.5 * (ac - ad)), 2) +
                                                     std::sinh(ac) * std::sinh(ad) * half * half));
    const EdgeFlip flip{e, mesh.next(h), mesh.prev(h)};
    if (!mesh.flip_edge(e)) continue;
    l[e] = cd;
    log.push_back(flip);
  }
  return log;
}

struct Checked {
  double worst = 0;
  std::size_t longest = 0;
  Index moved = 0;
};

Checked check_paths(const HalfedgeMesh& input, const EdgeData<double>& original, const HalfedgeMesh& flipped,
                    const EdgeData<double>& l, const std::vector<EdgeFlip>& log, Background bg) {
  const EdgePaths paths = track_edge_paths(input.edge_count(), log);
  Checked c;
  for (Index e = 0; e < input.edge_count(); ++e) {
    const std::vector<Index>& p = paths.halfedges[std::size_t(e)];
    EXPECT_EQ(flipped.tail(p.front()), input.tail(2 * e));
    EXPECT_EQ(flipped.head(p.back()), input.head(2 * e));
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      EXPECT_EQ(flipped.head(p[k]), flipped.tail(p[k + 1]));
      EXPECT_NE(p[k + 1], HalfedgeMesh::twin(p[k]));  // reduced: no backtracking
    }
    const double developed = developed_path_length(flipped, l, p, bg);
    c.worst = std::max(c.worst, std::abs(developed - original[e]) / original[e]);
    c.longest = std::max(c.longest, p.size());
    c.moved += p.size() > 1;
  }
  return c;
}

TEST(EdgePaths, FlatTorusPathsDevelopToTheOriginalEdges) {
  // The square grid's flat torus: unit sides and sqrt(2) diagonals, zero curvature everywhere.
  const Surface s = build_surface(test::grid_torus(12, 10));
  const HalfedgeMesh& input = s.mesh;
  EdgeData<double> original(input);
  const int m = 10;  // vertex i * m + j
  for (Index e = 0; e < input.edge_count(); ++e) {
    const Index a = input.tail(2 * e), b = input.head(2 * e);
    const int di = std::abs(a / m - b / m), dj = std::abs(a % m - b % m);
    original[e] = di != 0 && dj != 0 ? std::sqrt(2.0) : 1.0;
  }
  HalfedgeMesh flipped = input;
  EdgeData<double> l = original;
  const std::vector<EdgeFlip> log = flip_around(flipped, l, Background::Euclidean, 4000);
  const Checked c = check_paths(input, original, flipped, l, log, Background::Euclidean);
  std::printf("flat torus: %zu flips, %lld of %lld edges moved, longest path %zu, max relative error %.3g\n",
              log.size(), (long long)c.moved, (long long)input.edge_count(), c.longest, c.worst);
  EXPECT_GT(log.size(), 500u);
  EXPECT_GT(c.longest, 3u);
  EXPECT_LT(c.worst, 1e-12);
}

TEST(EdgePaths, HyperbolicGenusTwoPathsDevelopToTheOriginalEdges) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Genus;
  options.genus = 2;
  options.target_faces = 600;
  const Surface s = build_surface(generate_surface(options));
  UniformizationOptions u;
  u.scheme = ConformalScheme::VertexScalingFixed;
  const Uniformization metric = uniformize(s.mesh, edge_lengths_from_positions(s.mesh, s.positions), u);
  ASSERT_TRUE(metric.flow.converged()) << metric.flow.reason;
  HalfedgeMesh flipped = s.mesh;
  EdgeData<double> l = metric.flow.lengths;
  const std::vector<EdgeFlip> log = flip_around(flipped, l, Background::Hyperbolic, 3000);
  const Checked c = check_paths(s.mesh, metric.flow.lengths, flipped, l, log, Background::Hyperbolic);
  std::printf("hyperbolic genus 2: %zu flips, %lld of %lld edges moved, longest path %zu, max relative error %.3g\n",
              log.size(), (long long)c.moved, (long long)s.mesh.edge_count(), c.longest, c.worst);
  EXPECT_GT(log.size(), 300u);
  EXPECT_GT(c.longest, 3u);
  // Rounding compounds through the flip history (each Ptolemy flip reuses lengths made by earlier
  // ones) and the hyperbolic development: observed 2.9e-13 (1515 flips). A path in a wrong
  // homotopy class is off by O(1).
  EXPECT_LT(c.worst, 1e-12);
}

}  // namespace
}  // namespace erlangen
