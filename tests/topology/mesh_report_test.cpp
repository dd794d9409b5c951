#include "erlangen/topology/mesh_report.hpp"

#include "../test_meshes.hpp"

#include <gtest/gtest.h>

namespace erlangen {
namespace {

TEST(MeshReport, Torus) {
  const MeshReport r = analyze_mesh(test::grid_torus(10, 7));
  EXPECT_EQ(r.vertices, 70);
  EXPECT_EQ(r.edges, 210);
  EXPECT_EQ(r.faces, 140);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_EQ(r.components(), 1);
  EXPECT_EQ(r.genus(), 1);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.boundary_loop_lengths.empty());
}

TEST(MeshReport, SquareBoundaryAndAngles) {
  const MeshReport r = analyze_mesh(test::grid_square(4));
  ASSERT_EQ(r.boundary_loop_lengths.size(), 1u);
  EXPECT_NEAR(r.boundary_loop_lengths[0], 4.0, 1e-12);
  EXPECT_EQ(r.boundary_loop_edges[0], 16);
  EXPECT_EQ(r.genus(), 0);
  EXPECT_NEAR(r.min_angle_degrees, 45.0, 1e-9);
  EXPECT_NEAR(r.max_angle_degrees, 90.0, 1e-9);
  EXPECT_EQ(r.bbox_max, Vec3(1, 1, 0));
}

TEST(MeshReport, DescribesBrokenMeshes) {
  PolygonSoup soup = test::octahedron();
  soup.positions.emplace_back(3, 3, 3);
  soup.positions.emplace_back(4, 4, 4);  // unreferenced
  soup.triangles.push_back({0, 2, 6});   // a fin on edge (0, 2)
  soup.triangles.push_back({0, 2, 4});   // duplicate of face 0
  soup.triangles.push_back({1, 1, 3});   // repeated index
  const MeshReport r = analyze_mesh(soup);
  EXPECT_EQ(r.vertices, 8);
  EXPECT_EQ(r.referenced_vertices, 7);
  EXPECT_FALSE(r.manifold);
  // (0,2) has the fin and the duplicate, (2,4) and (0,4) the duplicate, (1,3) the repeated-index face.
  EXPECT_EQ(r.non_manifold_edges, 4);
  EXPECT_EQ(r.duplicate_faces, 1);
  EXPECT_EQ(r.repeated_index_faces, 1);
  EXPECT_FALSE(r.genus().has_value());
}

TEST(MeshReport, InconsistentOrientationIsStillOrientable) {
  PolygonSoup soup = test::octahedron();
  std::swap(soup.triangles[5][0], soup.triangles[5][1]);
  const MeshReport r = analyze_mesh(soup);
  EXPECT_TRUE(r.orientable);
  EXPECT_FALSE(r.consistently_oriented);
  EXPECT_EQ(r.genus(), 0);
}

}  // namespace
}  // namespace erlangen
