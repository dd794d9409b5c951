// The Tutte chord under the canonical basis: an embedding, and a path that stays inside.
#include "../../src/topology/tutte_chord.hpp"
#include "test_meshes.hpp"

#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>

#include <set>

namespace erlangen {
namespace {

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

TEST(TutteChord, EmbeddingOfASquareGridIsValidAndFillsTheDisk) {
  const Surface s = build_surface(test::grid_square(12));
  const HalfedgeMesh& m = s.mesh;
  const auto unit = [](Index) { return 1.0; };
  const detail::DiskEmbedding e = detail::tutte_embedding(m, 0, unit);
  ASSERT_EQ(e.failure, "");
  double area = 0;
  for (Index f = 0; f < m.face_count(); ++f) {
    const Triangle t = m.face_vertices(f);
    const double a = signed_area(e.position[t[0]], e.position[t[1]], e.position[t[2]]);
    EXPECT_GT(a, 0.0) << "face " << f;
    area += a;
  }
  // The faces tile the inscribed polygon of the 48 boundary vertices on the unit circle.
  EXPECT_NEAR(area, 0.5 * 48 * std::sin(2 * M_PI / 48), 1e-12);
  for (Index v = 0; v < m.vertex_count(); ++v)
    if (m.is_boundary_vertex(v)) EXPECT_NEAR(e.position[v].norm(), 1.0, 1e-14);
    else EXPECT_LT(e.position[v].norm(), 1.0);
}

TEST(TutteChord, PathJoinsOppositeCornersThroughTheInterior) {
  const int n = 12;
  const Surface s = build_surface(test::grid_square(n));
  const HalfedgeMesh& m = s.mesh;
  const Index from = 0, to = Index((n + 1) * (n + 1) - 1);  // corners (0, 0) and (1, 1)
  const detail::ChordPath path = detail::tutte_chord_path(m, {from}, to, [](Index) { return 1.0; });
  ASSERT_EQ(path.failure, "");
  ASSERT_FALSE(path.halfedges.empty());
  EXPECT_EQ(m.tail(path.halfedges.front()), from);
  EXPECT_EQ(m.head(path.halfedges.back()), to);
  std::set<Index> seen{from};
  for (std::size_t k = 0; k < path.halfedges.size(); ++k) {
    if (k > 0) EXPECT_EQ(m.tail(path.halfedges[k]), m.head(path.halfedges[k - 1]));
    const Index v = m.head(path.halfedges[k]);
    EXPECT_TRUE(seen.insert(v).second) << "vertex " << v << " visited twice";
    if (v != to) EXPECT_FALSE(m.is_boundary_vertex(v)) << "vertex " << v << " is on the boundary";
  }
  // The diagonal of the grid crosses about n cells; the path keeps near it (at most two
  // vertices per cell it crosses).
  EXPECT_LE(path.halfedges.size(), std::size_t(2 * n + 2));
}

TEST(TutteChord, RefusesAnEndInsideTheDisk) {
  const Surface s = build_surface(test::grid_square(4));
  const detail::ChordPath path = detail::tutte_chord_path(s.mesh, {0}, 12, [](Index) { return 1.0; });
  EXPECT_TRUE(path.halfedges.empty());
  EXPECT_NE(path.failure.find("not on the boundary"), std::string::npos);
}

}  // namespace
}  // namespace erlangen
