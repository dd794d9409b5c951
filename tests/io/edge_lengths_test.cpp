#include "erlangen/io/edge_lengths.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace erlangen {
namespace {

// A tetrahedron with an unreferenced vertex 2 in the file: the surface numbers its vertices
// 0, 1, 2, 3 as the file's 0, 1, 3, 4, and rows and files name the file's.
Surface tetrahedron() {
  const std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {9, 9, 9}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<long long, 3>> triangles = {{0, 3, 1}, {0, 1, 4}, {0, 4, 3}, {1, 3, 4}};
  return build_surface(soup_from_arrays("tet", positions, triangles));
}

std::vector<EdgeLengthRow> unit_rows() { return {{0, 1, 1}, {0, 3, 1}, {0, 4, 1}, {1, 3, 1}, {1, 4, 1}, {3, 4, 1}}; }

template <typename Error, typename F>
std::string message_of(F call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(EdgeLengthsFromRows, GiveTheFileReadersLengths) {
  const Surface surface = tetrahedron();
  std::vector<EdgeLengthRow> rows = unit_rows();
  rows[0] = {1, 0, 0.75};  // either order
  const EdgeData<double> from_rows = edge_lengths_from_rows(surface, rows);
  const auto dir = test::temp_dir("edge_lengths_rows");
  std::ofstream(dir / "l.txt") << "1 0 0.75\n0 3 1\n0 4 1\n1 3 1\n1 4 1\n3 4 1\n";
  EXPECT_EQ(from_rows.values, read_edge_lengths((dir / "l.txt").string(), surface).values);
  int three_quarters = 0;
  for (double l : from_rows.values) three_quarters += l == 0.75;
  EXPECT_EQ(three_quarters, 1);
}

TEST(EdgeLengthsFromRows, RefuseWithTheFileReadersMessagesNamingTheRow) {
  const Surface surface = tetrahedron();
  auto refused = [&](std::vector<EdgeLengthRow> rows) {
    return message_of<InputError>([&] { edge_lengths_from_rows(surface, rows); });
  };
  std::vector<EdgeLengthRow> rows = unit_rows();
  rows[3] = {0, 2, 1};  // file vertex 2 is unreferenced: no edge
  EXPECT_EQ(refused(rows), "lengths row 3: (0, 2) is not an edge of the mesh");
  rows = unit_rows();
  rows[2] = {-1, 4, 1};
  EXPECT_EQ(refused(rows), "lengths row 2: (-1, 4) is not an edge of the mesh");
  rows[2] = {0, 5000000000LL, 1};
  EXPECT_EQ(refused(rows), "lengths row 2: (0, 5000000000) is not an edge of the mesh");
  rows = unit_rows();
  rows[5] = {3, 4, -0.5};
  EXPECT_EQ(refused(rows), "lengths row 5: the length of edge (3, 4) must be positive and finite, not -0.5");
  rows = unit_rows();
  rows.push_back({1, 0, 1});
  EXPECT_EQ(refused(rows), "lengths row 6: edge (1, 0) is given twice (first at row 0)");
  rows = unit_rows();
  rows.pop_back();
  EXPECT_EQ(refused(rows), "lengths: 1 of 6 edges have no length, e.g. (4, 3)");
  rows = unit_rows();
  rows[0].length = 5;
  const std::string inequality = message_of<GeometryError>([&] { edge_lengths_from_rows(surface, rows); });
  EXPECT_EQ(inequality.rfind("lengths: face ", 0), 0u) << inequality;
  EXPECT_NE(inequality.find("violate the triangle inequality"), std::string::npos) << inequality;
}

}  // namespace
}  // namespace erlangen
