#include "erlangen/mesh/surgery.hpp"

#include "erlangen/core/error.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <set>

namespace erlangen {
namespace {

HalfedgeMesh make(const PolygonSoup& soup) {
  return HalfedgeMesh::from_triangles(soup.triangles, Index(soup.positions.size()));
}

// Marks the grid-torus edges of the meridian i = 0 (and the longitude j = 0 if asked).
EdgeData<char> torus_cut(const HalfedgeMesh& mesh, int m, bool longitude) {
  EdgeData<char> cut(mesh, 0);
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    const Index a = mesh.tail(h), b = mesh.head(h);
    const int ia = a / m, ib = b / m, ja = a % m, jb = b % m;
    if (ia == 0 && ib == 0) cut[e] = 1;               // along v at u = 0
    if (longitude && ja == 0 && jb == 0) cut[e] = 1;  // along u at v = 0
  }
  return cut;
}

void expect_faces_map_back(const HalfedgeMesh& original, const CutMesh& cut) {
  ASSERT_EQ(cut.mesh.face_count(), original.face_count());
  for (Index f = 0; f < original.face_count(); ++f) {
    const Triangle a = original.face_vertices(f), b = cut.mesh.face_vertices(f);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(cut.original_vertex[b[k]], a[k]);
  }
  for (Index h = 0; h < cut.mesh.halfedge_count(); ++h) {
    const Index o = cut.original_halfedge[h];
    ASSERT_NE(o, kInvalidIndex);
    EXPECT_EQ(original.tail(o), cut.original_vertex[cut.mesh.tail(h)]);
    EXPECT_EQ(original.head(o), cut.original_vertex[cut.mesh.head(h)]);
  }
}

TEST(CutAlongEdges, TorusAlongAMeridianIsACylinder) {
  const int n = 8, m = 6;
  const HalfedgeMesh torus = make(test::grid_torus(n, m));
  const CutMesh cut = cut_along_edges(torus, torus_cut(torus, m, false));
  cut.mesh.check_invariants();
  EXPECT_EQ(cut.mesh.euler_characteristic(), 0);
  EXPECT_EQ(cut.mesh.boundary_loop_count(), 2);
  EXPECT_EQ(cut.mesh.vertex_count(), n * m + m);
  expect_faces_map_back(torus, cut);
}

TEST(CutAlongEdges, TorusAlongBothLoopsIsADisk) {
  const int n = 8, m = 6;
  const HalfedgeMesh torus = make(test::grid_torus(n, m));
  const CutMesh cut = cut_along_edges(torus, torus_cut(torus, m, true));
  cut.mesh.check_invariants();
  EXPECT_EQ(cut.mesh.euler_characteristic(), 1);
  EXPECT_EQ(cut.mesh.boundary_loop_count(), 1);
  // The base vertex 0 is where the loops cross: four copies of it in the disk.
  Index copies = 0;
  for (Index v : cut.original_vertex) copies += v == 0;
  EXPECT_EQ(copies, 4);
  expect_faces_map_back(torus, cut);
}

TEST(CutAlongEdges, NothingMarkedIsACopy) {
  const HalfedgeMesh torus = make(test::grid_torus(5, 4));
  const CutMesh cut = cut_along_edges(torus, EdgeData<char>(torus, 0));
  EXPECT_EQ(cut.mesh.vertex_count(), torus.vertex_count());
  EXPECT_EQ(cut.mesh.edge_count(), torus.edge_count());
  expect_faces_map_back(torus, cut);
}

TEST(DoubleCover, SquareDoublesToASphere) {
  const int n = 5;
  const HalfedgeMesh square = make(test::grid_square(n));
  const DoubleCover doubled = double_cover(square);
  doubled.mesh.check_invariants();
  EXPECT_EQ(doubled.mesh.boundary_loop_count(), 0);
  EXPECT_EQ(doubled.mesh.euler_characteristic(), 2);
  EXPECT_EQ(doubled.mesh.vertex_count(), 2 * square.vertex_count() - 4 * n);
  EXPECT_EQ(doubled.original_face_count, square.face_count());
  for (Index f = 0; f < doubled.mesh.face_count(); ++f) {
    const Triangle t = doubled.mesh.face_vertices(f), o = square.face_vertices(doubled.original_face[f]);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(doubled.original_vertex[t[k]], o[doubled.face_is_mirror[f] ? (3 - k) % 3 : k]);
  }
  // Every edge maps to the input edge with the same (original) endpoints; each interior input
  // edge has two copies, each boundary edge one.
  std::vector<int> copies(square.edge_count(), 0);
  for (Index e = 0; e < doubled.mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e), o = HalfedgeMesh::edge_halfedge(doubled.original_edge[e]);
    const std::set<Index> a = {doubled.original_vertex[doubled.mesh.tail(h)],
                               doubled.original_vertex[doubled.mesh.head(h)]};
    const std::set<Index> b = {square.tail(o), square.head(o)};
    EXPECT_EQ(a, b);
    ++copies[doubled.original_edge[e]];
  }
  for (Index e = 0; e < square.edge_count(); ++e) EXPECT_EQ(copies[e], square.is_boundary_edge(e) ? 1 : 2);
}

TEST(DoubleCover, AnnulusDoublesToATorus) {
  // Cut the torus along a meridian: a cylinder (annulus) with two boundary loops.
  const int n = 8, m = 6;
  const HalfedgeMesh torus = make(test::grid_torus(n, m));
  EdgeData<char> cut(torus, 0);
  for (Index e = 0; e < torus.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    if (torus.tail(h) / m == 0 && torus.head(h) / m == 0) cut[e] = 1;
  }
  const CutMesh annulus = cut_along_edges(torus, cut);
  const DoubleCover doubled = double_cover(annulus.mesh);
  EXPECT_EQ(doubled.mesh.euler_characteristic(), 0);
  EXPECT_EQ(doubled.mesh.boundary_loop_count(), 0);
}

TEST(DoubleCover, RefusesAClosedSurface) { EXPECT_THROW(double_cover(make(test::octahedron())), TopologyError); }

TEST(ConnectedComponents, CountsSeparatePieces) {
  PolygonSoup two = test::octahedron();
  const Index shift = Index(two.positions.size());
  for (Index v = 0; v < shift; ++v) two.positions.push_back(two.positions[v] + Vec3(5, 0, 0));
  for (Index t = 0; t < 8; ++t) {
    Triangle f = two.triangles[t];
    for (Index& v : f) v += shift;
    two.triangles.push_back(f);
  }
  const HalfedgeMesh mesh = make(two);
  Index count = 0;
  const FaceData<Index> label = connected_components(mesh, &count);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(label[0], 0);
  EXPECT_EQ(label[8], 1);
}

}  // namespace
}  // namespace erlangen
