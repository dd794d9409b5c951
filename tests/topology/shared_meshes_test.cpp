// `info` on every real mesh in ../shared/data/meshes, against the table in its README (computed
// there independently of Erlangen). Skips when the folder is absent.
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/topology/mesh_report.hpp"
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace erlangen {
namespace {

struct TableRow {
  std::string file;
  std::vector<std::string> cells;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" `"), b = s.find_last_not_of(" `");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

long number(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ','), s.end());
  return std::stol(s);
}

// Rows of the "Checks per file" table.
std::vector<TableRow> checks_table(const std::filesystem::path& readme) {
  std::ifstream in(readme);
  std::string line;
  bool inside = false;
  std::vector<TableRow> rows;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) inside = line.find("Checks per file") != std::string::npos;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(trim(cell));
    rows.push_back({cells[0], cells});
  }
  return rows;
}

TEST(SharedMeshes, InfoMatchesTheReadmeTable) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const auto rows = checks_table(dir / "README.md");
  ASSERT_GE(rows.size(), 50u);
  for (const TableRow& row : rows) {
    SCOPED_TRACE(row.file);
    // | file | bytes | V | E | F | components | chi | boundary loops | genus | manifold | oriented |
    // duplicate faces | degenerate (repeated / zero area) | min angle |
    const auto& c = row.cells;
    ASSERT_EQ(c.size(), 14u);
    const PolygonSoup soup = read_mesh((dir / row.file).string());
    const MeshReport r = analyze_mesh(soup);
    EXPECT_EQ(r.vertices, number(c[2]));
    EXPECT_EQ(r.edges, number(c[3]));
    EXPECT_EQ(r.polygons, number(c[4]));
    EXPECT_EQ(r.components(), number(c[5]));
    EXPECT_EQ(r.euler_characteristic, number(c[6]));
    EXPECT_EQ(Index(r.boundary_loop_lengths.size()), number(c[7]));
    if (c[8].rfind("n/a", 0) == 0) {
      EXPECT_FALSE(r.genus().has_value());
    } else {
      ASSERT_TRUE(r.genus().has_value());
      EXPECT_EQ(*r.genus(), number(c[8]));
    }
    EXPECT_EQ(r.manifold, c[9] == "yes");
    EXPECT_EQ(r.consistently_oriented, c[10] == "yes");
    EXPECT_EQ(r.duplicate_faces, number(c[11]));
    const auto slash = c[12].find('/');
    EXPECT_EQ(r.repeated_index_faces, number(c[12].substr(0, slash)));
    EXPECT_EQ(r.zero_area_faces, number(c[12].substr(slash + 1)));
    // The table prints three significant digits.
    const double min_angle = std::stod(c[13]);
    EXPECT_NEAR(r.min_angle_degrees, min_angle, 0.006 * min_angle + 1e-9);
  }
}

}  // namespace
}  // namespace erlangen
