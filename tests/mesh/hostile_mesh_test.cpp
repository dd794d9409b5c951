// Hostile inputs found by mutation fuzzing (issue 20): every check is O(n log n) in the file's
// size and every refusal is one short line naming the problem and where.
#include "erlangen/core/error.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace erlangen {
namespace {

std::string refusal(const PolygonSoup& soup) {
  try {
    build_surface(soup);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// One triangle listed 30,000 times: comparing the faces around an edge pairwise held 4.5e8 pairs.
TEST(HostileMesh, OneTriangleListedManyTimes) {
  PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  soup.triangles.assign(30000, Triangle{0, 1, 2});
  EXPECT_EQ(analyze_mesh(soup).duplicate_faces, 29999);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("face 1 duplicates face 0 (29999 duplicate faces in all)"), std::string::npos) << message;
}

// One edge shared by 100,000 faces: a quadratic sort at its vertices, and a message listing every face.
TEST(HostileMesh, OneEdgeSharedByManyFaces) {
  PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  for (int i = 0; i < 100000; ++i) {
    soup.positions.push_back(Vec3(std::cos(i), std::sin(i), 1e-3 * i));
    soup.triangles.push_back({0, 1, Index(i + 2)});
  }
  const MeshReport report = analyze_mesh(soup);
  EXPECT_EQ(report.non_manifold_edges, 1);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("non-manifold edge (0, 1) is shared by 100000 faces: 0, 1, 2, 3 and 99996 more"), std::string::npos)
      << message.substr(0, 300);
  EXPECT_LT(message.size(), 200u);
}

// A polygon with 30,000 corners, fan-triangulated: refused for its first sliver, in one line.
TEST(HostileMesh, APolygonWithManyCorners) {
  const std::filesystem::path file = test::temp_dir("hostile_polygon") / "polygon.obj";
  {
    std::ofstream out(file);
    const int n = 30000;
    for (int i = 0; i < n; ++i) out << "v " << std::cos(2 * std::numbers::pi * i / n) << ' ' << std::sin(2 * std::numbers::pi * i / n) << " 0\n";
    out << 'f';
    for (int i = 1; i <= n; ++i) out << ' ' << i;
    out << '\n';
  }
  const PolygonSoup soup = read_mesh(file.string());
  EXPECT_EQ(soup.triangles.size(), 29998u);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("polygon.obj:30001: face 0 has zero area"), std::string::npos) << message;
}

}  // namespace
}  // namespace erlangen
