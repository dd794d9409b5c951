// erlangen basis: runs the CLI on a built-in genus-2 surface and on a surface with boundary
// (through its double cover), and reads every output back.
#include "../test_support.hpp"

#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace erlangen {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(CliBasis, GenusTwoWritesTheCanonicalBasis) {
  const auto dir = test::temp_dir("cli_basis");
  const std::string mesh = (dir / "genus2.obj").string();
  const auto gen = test::run_cli({"generate", "genus", "--genus", "2", "--faces", "3000", "-o", mesh});
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const auto out = dir / "out";
  const auto run = test::run_cli({"basis", mesh, "-o", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  const nlohmann::json j = read_json(out / "basis.json");
  EXPECT_EQ(j["genus"], 2);
  EXPECT_EQ(j["double_cover"], false);
  EXPECT_EQ(j["fundamental_group"]["relation"], "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1");
  EXPECT_EQ(j["fundamental_group"]["generators"], nlohmann::json({"a1", "b1", "a2", "b2"}));
  EXPECT_EQ(j["fundamental_domain"]["boundary_word"], "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1");
  EXPECT_EQ(j["fundamental_domain"]["euler_characteristic"], 1);
  ASSERT_TRUE(j["base_vertex"].is_number_integer());
  const auto& loops = j["loops"];
  ASSERT_EQ(loops.size(), 4u);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto& vs = loops[i]["vertices"];
    const auto& input = loops[i]["input_vertices"];
    ASSERT_GE(vs.size(), 3u);
    ASSERT_EQ(input.size(), vs.size());
    EXPECT_EQ(vs.front(), vs.back());
    EXPECT_EQ(input.front(), j["base_vertex"]);
  }
  // <ai, bi> = 1, <bi, ai> = -1, all others 0.
  const auto& matrix = j["intersection_matrix"];
  ASSERT_EQ(matrix.size(), 4u);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      int expected = 0;
      if (a % 2 == 0 && b == a + 1) expected = 1;
      if (b % 2 == 0 && a == b + 1) expected = -1;
      EXPECT_EQ(matrix[a][b], expected) << a << " " << b;
    }

  const PolygonSoup loops_mesh = read_mesh((out / "loops.ply").string());
  EXPECT_EQ(Index(loops_mesh.positions.size()), Index(j["refined_mesh"]["vertices"]));
  const Surface closed = build_surface(loops_mesh);
  EXPECT_EQ(closed.mesh.euler_characteristic(), -2);
  const Surface disk = build_surface(read_mesh((out / "fundamental_domain.obj").string()));
  EXPECT_EQ(disk.mesh.euler_characteristic(), 1);
  EXPECT_EQ(disk.mesh.boundary_loop_count(), 1);

  // A chosen base vertex is honoured (in file indices).
  const auto chosen = test::run_cli({"basis", mesh, "--base-vertex", "7", "-o", (dir / "out7").string()});
  ASSERT_EQ(chosen.exit_code, 0) << chosen.err;
  EXPECT_EQ(read_json(dir / "out7" / "basis.json")["base_vertex"], 7);
  const auto bad = test::run_cli({"basis", mesh, "--base-vertex", "100000000", "-o", (dir / "bad").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--base-vertex"), std::string::npos) << bad.err;
}

TEST(CliBasis, SurfaceWithBoundaryUsesTheDoubleCover) {
  const auto dir = test::temp_dir("cli_basis_boundary");
  const std::string mesh = (dir / "pants.ply").string();
  ASSERT_EQ(test::run_cli({"generate", "pants", "--faces", "1500", "-o", mesh}).exit_code, 0);
  const auto run = test::run_cli({"basis", mesh, "-o", (dir / "out").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json j = read_json(dir / "out" / "basis.json");
  EXPECT_EQ(j["double_cover"], true);
  EXPECT_EQ(j["genus"], 2);  // 2 * 0 + 3 - 1
  EXPECT_EQ(j["fundamental_group"]["relation"], "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1");
}

TEST(CliBasis, SphereIsRefused) {
  const auto dir = test::temp_dir("cli_basis_sphere");
  const std::string mesh = (dir / "sphere.obj").string();
  ASSERT_EQ(test::run_cli({"generate", "sphere", "--faces", "500", "-o", mesh}).exit_code, 0);
  const auto run = test::run_cli({"basis", mesh, "-o", (dir / "out").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("sphere"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace erlangen
