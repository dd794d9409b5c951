#include "erlangen/mesh/surface_builder.hpp"

#include "erlangen/core/error.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

namespace erlangen {
namespace {

// The error message of build_surface, or "" when it succeeds.
std::string error_of(const PolygonSoup& soup, const SurfaceBuildOptions& options = {}) {
  try {
    build_surface(soup, options);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.what();
  }
  return "";
}

void set_lines(PolygonSoup& soup) {
  soup.triangle_polygon.clear();
  soup.triangle_line.clear();
  for (Index t = 0; t < Index(soup.triangles.size()); ++t) {
    soup.triangle_polygon.push_back(t);
    soup.triangle_line.push_back(10 + t);
  }
}

PolygonSoup two_octahedra(double gap) {
  PolygonSoup two = test::octahedron();
  for (Index v = 0; v < 6; ++v) two.positions.push_back(two.positions[v] + Vec3(gap, 0, 0));
  for (Index t = 0; t < 8; ++t) {
    Triangle f = two.triangles[t];
    for (Index& v : f) v += 6;
    two.triangles.push_back(f);
  }
  set_lines(two);
  return two;
}

TEST(BuildSurface, AcceptsAGoodSurface) {
  const Surface s = build_surface(test::grid_torus(6, 5));
  EXPECT_EQ(s.mesh.euler_characteristic(), 0);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.positions.size(), 30u);
}

TEST(BuildSurface, RepeatedVertexNamesFaceAndLine) {
  PolygonSoup soup = test::octahedron();
  soup.triangles[3] = {3, 3, 4};
  EXPECT_EQ(error_of(soup), "octahedron:4: face 3 repeats vertex 3 (degenerate face)");
}

TEST(BuildSurface, DuplicateFace) {
  PolygonSoup soup = test::octahedron();
  soup.triangles.push_back({4, 0, 2});
  set_lines(soup);
  EXPECT_EQ(error_of(soup), "octahedron:18: face 8 duplicates face 0 (line 10) (1 duplicate faces in all)");
}

TEST(BuildSurface, NonManifoldEdge) {
  PolygonSoup soup = test::octahedron();
  soup.positions.emplace_back(2, 2, 2);
  soup.triangles.push_back({0, 2, 6});
  set_lines(soup);
  const std::string e = error_of(soup);
  EXPECT_NE(e.find("non-manifold edge (0, 2) is shared by 3 faces: 0 (line 10), 4 (line 14), 8 (line 18)"),
            std::string::npos)
      << e;
}

TEST(BuildSurface, PinchedVertex) {
  // A torus with two far-apart vertices merged: one component, two fans at the merged vertex.
  PolygonSoup soup = test::grid_torus(8, 6);
  for (Triangle& t : soup.triangles)
    for (Index& v : t)
      if (v == 27) v = 0;
  const std::string e = error_of(soup);
  EXPECT_NE(e.find("non-manifold vertex 0: its faces form 2 separate fans"), std::string::npos) << e;
}

TEST(BuildSurface, PiecesTouchingAtAVertexAreTwoComponents) {
  PolygonSoup soup = two_octahedra(2.0);
  for (Triangle& t : soup.triangles)
    for (Index& v : t)
      if (v == 7) v = 0;  // vertex 7 = (-1,0,0) + (2,0,0) = (1,0,0), the same point as vertex 0
  EXPECT_NE(error_of(soup).find("2 connected components (faces: 8, 8)"), std::string::npos);
  SurfaceBuildOptions second;
  second.component = 1;
  const Surface s = build_surface(soup, second);
  EXPECT_EQ(s.mesh.euler_characteristic(), 2);
}

TEST(BuildSurface, SeveralComponentsNeedAChoice) {
  PolygonSoup soup = two_octahedra(5.0);
  soup.triangles.pop_back();  // make component sizes differ: 8 and 7 faces (open)
  soup.triangle_line.pop_back();
  soup.triangle_polygon.pop_back();
  const std::string e = error_of(soup);
  // The library names its option; the CLI and the Python module pass their own spelling.
  EXPECT_NE(e.find("the mesh has 2 connected components (faces: 8, 7); choose one with the component option: a number "
                   "(0 is the largest) or 'largest'"),
            std::string::npos)
      << e;
  SurfaceBuildOptions largest;
  largest.largest_component = true;
  const Surface s = build_surface(soup, largest);
  EXPECT_EQ(s.mesh.face_count(), 8);
  EXPECT_EQ(s.mesh.boundary_loop_count(), 0);
  ASSERT_EQ(s.warnings.size(), 1u);
  SurfaceBuildOptions second;
  second.component = 1;
  EXPECT_EQ(build_surface(soup, second).mesh.boundary_loop_count(), 1);
  SurfaceBuildOptions missing;
  missing.component = 2;
  EXPECT_NE(error_of(soup, missing).find("component 2 does not exist"), std::string::npos);
}

TEST(BuildSurface, MoebiusStripIsNotOrientable) {
  // A strip of 5 quads whose ends are glued with a half twist.
  PolygonSoup soup;
  soup.source = "moebius";
  const int n = 5;
  for (int i = 0; i < n; ++i)
    for (int s : {-1, 1}) {
      const double u = 2 * std::numbers::pi * i / n;
      const double w = 0.3 * s;
      soup.positions.emplace_back((1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u),
                                  w * std::sin(u / 2));
    }
  for (int i = 0; i < n; ++i) {
    Index a = 2 * i, b = 2 * i + 1, c = 2 * ((i + 1) % n), d = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(c, d);
    soup.triangles.push_back({a, c, d});
    soup.triangles.push_back({a, d, b});
  }
  set_lines(soup);
  const std::string e = error_of(soup);
  EXPECT_NE(e.find("lies on a non-orientable surface"), std::string::npos) << e;
}

TEST(BuildSurface, ReorientsAnInconsistentSurfaceWithAWarning) {
  PolygonSoup soup = test::octahedron();
  std::swap(soup.triangles[2][1], soup.triangles[2][2]);
  const Surface s = build_surface(soup);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("re-oriented 1 of 8 faces"), std::string::npos);
  EXPECT_EQ(s.mesh.face_vertices(0), soup.triangles[0]);  // the majority orientation is kept
}

TEST(BuildSurface, DropsUnreferencedVerticesWithAWarning) {
  PolygonSoup soup = test::octahedron();
  soup.positions.insert(soup.positions.begin(), Vec3(9, 9, 9));
  for (Triangle& t : soup.triangles)
    for (Index& v : t) ++v;
  const Surface s = build_surface(soup);
  EXPECT_EQ(s.mesh.vertex_count(), 6);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("dropped 1 unreferenced vertices"), std::string::npos);
  EXPECT_EQ(s.input_vertex[0], 1);
  EXPECT_EQ(s.positions[0], Vec3(1, 0, 0));
}

TEST(BuildSurface, ZeroAreaFace) {
  PolygonSoup soup = test::octahedron();
  soup.positions[4] = Vec3(0.5, 0.5, 0);  // on the segment between vertices 0 and 2: face 0 is flat
  const std::string e = error_of(soup);
  EXPECT_EQ(e, "octahedron:1: face 0 has zero area (its vertices are collinear or coincide)");
  SurfaceBuildOptions lenient;
  lenient.reject_degenerate_faces = false;
  EXPECT_EQ(error_of(soup, lenient), "");
}

TEST(BuildSurface, EmptyMesh) {
  PolygonSoup soup;
  soup.source = "empty";
  EXPECT_EQ(error_of(soup), "empty: the mesh has no faces");
}

TEST(ComponentChoice, ParsesFlags) {
  EXPECT_TRUE(component_choice_from_string("largest").largest_component);
  EXPECT_EQ(component_choice_from_string("3").component, 3);
  EXPECT_THROW(component_choice_from_string("x"), std::invalid_argument);
  EXPECT_THROW(component_choice_from_string("-1"), std::invalid_argument);
}

}  // namespace
}  // namespace erlangen
