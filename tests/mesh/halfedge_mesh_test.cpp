#include "erlangen/mesh/halfedge_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace erlangen {
namespace {

HalfedgeMesh make(const PolygonSoup& soup) {
  return HalfedgeMesh::from_triangles(soup.triangles, Index(soup.positions.size()));
}

// Faces as sets of vertex triples up to rotation, to compare connectivity.
std::multiset<Triangle> canonical_faces(const HalfedgeMesh& mesh) {
  std::multiset<Triangle> faces;
  for (Triangle t : mesh.triangles()) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    faces.insert(t);
  }
  return faces;
}

TEST(HalfedgeMesh, OctahedronCountsAndNavigation) {
  const HalfedgeMesh mesh = make(test::octahedron());
  mesh.check_invariants();
  EXPECT_EQ(mesh.vertex_count(), 6);
  EXPECT_EQ(mesh.edge_count(), 12);
  EXPECT_EQ(mesh.face_count(), 8);
  EXPECT_EQ(mesh.euler_characteristic(), 2);
  EXPECT_EQ(mesh.boundary_loop_count(), 0);
  for (Index v = 0; v < 6; ++v) {
    EXPECT_EQ(mesh.degree(v), 4);
    EXPECT_FALSE(mesh.is_boundary_vertex(v));
  }
  for (Index h = 0; h < mesh.halfedge_count(); ++h) {
    EXPECT_EQ(HalfedgeMesh::twin(HalfedgeMesh::twin(h)), h);
    EXPECT_EQ(mesh.head(h), mesh.tail(HalfedgeMesh::twin(h)));
    EXPECT_EQ(mesh.prev_outgoing(mesh.next_outgoing(h)), h);
  }
  EXPECT_EQ(canonical_faces(mesh).size(), 8u);
}

TEST(HalfedgeMesh, FacesKeepTheirOrientation) {
  const PolygonSoup soup = test::octahedron();
  const HalfedgeMesh mesh = make(soup);
  for (Index f = 0; f < mesh.face_count(); ++f) EXPECT_EQ(mesh.face_vertices(f), soup.triangles[f]);
}

TEST(HalfedgeMesh, SquareHasOneBoundaryLoop) {
  const int n = 6;
  const HalfedgeMesh mesh = make(test::grid_square(n));
  mesh.check_invariants();
  EXPECT_EQ(mesh.euler_characteristic(), 1);
  ASSERT_EQ(mesh.boundary_loop_count(), 1);
  Index loop_length = 0;
  const Index start = mesh.boundary_loop_halfedge(0);
  Index h = start;
  do {
    EXPECT_TRUE(mesh.is_boundary_halfedge(h));
    ++loop_length;
    h = mesh.next(h);
  } while (h != start);
  EXPECT_EQ(loop_length, 4 * n);
  Index boundary_vertices = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) boundary_vertices += mesh.is_boundary_vertex(v);
  EXPECT_EQ(boundary_vertices, 4 * n);
  // The corner vertex (0, 0) has two faces: degree counts both boundary edges and the diagonal.
  EXPECT_EQ(mesh.degree(0), 3);
}

TEST(HalfedgeMesh, RefusesNonManifoldInput) {
  // Three triangles on one edge.
  std::vector<Triangle> fin = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  EXPECT_THROW(HalfedgeMesh::from_triangles(fin, 5), TopologyError);
  // Two fans at vertex 0 (two triangles touching at a vertex only).
  std::vector<Triangle> bowtie = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_THROW(HalfedgeMesh::from_triangles(bowtie, 5), TopologyError);
  // A vertex no face uses.
  std::vector<Triangle> one = {{0, 1, 2}};
  EXPECT_THROW(HalfedgeMesh::from_triangles(one, 4), TopologyError);
}

TEST(HalfedgeMesh, FlipPreservesInvariantsAndTwoFlipsRestore) {
  HalfedgeMesh mesh = make(test::grid_torus(8, 6));
  const auto original = canonical_faces(mesh);
  for (Index e = 0; e < mesh.edge_count(); e += 3) {
    ASSERT_TRUE(mesh.flip_edge(e));
    mesh.check_invariants();
    ASSERT_TRUE(mesh.flip_edge(e));
  }
  EXPECT_EQ(canonical_faces(mesh), original);
  // A single flip changes exactly the two faces of the edge.
  ASSERT_TRUE(mesh.flip_edge(0));
  mesh.check_invariants();
  EXPECT_EQ(mesh.euler_characteristic(), 0);
  const Index h = HalfedgeMesh::edge_halfedge(0);
  EXPECT_NE(mesh.tail(h), mesh.head(h));
}

TEST(HalfedgeMesh, FlipRefusesBoundaryEdges) {
  HalfedgeMesh mesh = make(test::grid_square(3));
  for (Index e = 0; e < mesh.edge_count(); ++e)
    if (mesh.is_boundary_edge(e)) EXPECT_FALSE(mesh.flip_edge(e));
}

TEST(HalfedgeMesh, SplitInteriorAndBoundaryEdges) {
  HalfedgeMesh mesh = make(test::grid_square(3));
  const Index v = mesh.vertex_count(), e = mesh.edge_count(), f = mesh.face_count();
  Index interior = 0, boundary = 0;
  for (Index i = 0; i < mesh.edge_count(); ++i) (mesh.is_boundary_edge(i) ? boundary : interior) = i;
  const Index m = mesh.split_edge(interior);
  mesh.check_invariants();
  EXPECT_EQ(m, v);
  EXPECT_EQ(mesh.vertex_count(), v + 1);
  EXPECT_EQ(mesh.edge_count(), e + 3);
  EXPECT_EQ(mesh.face_count(), f + 2);
  EXPECT_EQ(mesh.degree(m), 4);
  EXPECT_FALSE(mesh.is_boundary_vertex(m));
  const Index b = mesh.split_edge(boundary);
  mesh.check_invariants();
  EXPECT_EQ(mesh.edge_count(), e + 5);
  EXPECT_EQ(mesh.face_count(), f + 3);
  EXPECT_TRUE(mesh.is_boundary_vertex(b));
  EXPECT_EQ(mesh.degree(b), 3);
  EXPECT_EQ(mesh.euler_characteristic(), 1);
  EXPECT_EQ(mesh.boundary_loop_count(), 1);
}

TEST(HalfedgeMesh, RepeatedSplitsAndFlipsOnATorus) {
  HalfedgeMesh mesh = make(test::grid_torus(6, 5));
  for (int round = 0; round < 30; ++round) {
    mesh.split_edge((round * 7) % mesh.edge_count());
    mesh.flip_edge((round * 13) % mesh.edge_count());
    mesh.check_invariants();
  }
  EXPECT_EQ(mesh.euler_characteristic(), 0);
}

}  // namespace
}  // namespace erlangen
