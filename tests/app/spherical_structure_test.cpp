// `erlangen structure` for genus 0: the built-in sphere, and a disk through its double.
#include "../test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_structure(const fs::path& dir, const std::vector<std::string>& generate) {
  const fs::path mesh = dir / "input.obj";
  std::vector<std::string> args = generate;
  args.insert(args.end(), {"-o", mesh.string(), "-q"});
  EXPECT_EQ(test::run_cli(args).exit_code, 0);
  const auto r = test::run_cli({"structure", mesh.string(), "-o", (dir / "out").string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  return nlohmann::json::parse(in);
}

TEST(SphericalStructure, BuiltInSphere) {
  const fs::path dir = test::temp_dir("structure_sphere");
  const auto j = run_structure(dir, {"generate", "sphere", "--faces", "2000"});
  EXPECT_EQ(j["geometry"], "spherical");
  EXPECT_EQ(j["topology"]["genus"], 0);
  EXPECT_FALSE(j["topology"]["doubled"].get<bool>());
  EXPECT_TRUE(j["flow"]["converged"].get<bool>());
  EXPECT_EQ(j["flow"]["scheme"], "vertex-scaling-fixed");
  // The round sphere maps to itself up to a rotation: chord triangles keep their angles.
  EXPECT_LT(j["conformal_map"]["angle_error"]["max"].get<double>(), 1e-8);
  EXPECT_LT(j["conformal_map"]["max_log_cross_ratio_error"].get<double>(), 1e-9);
  EXPECT_LE(j["conformal_map"]["centroid_norm"].get<double>(), 1e-12);
  EXPECT_EQ(j["atlas"]["kind"], "projective_cube");
  EXPECT_EQ(j["atlas"]["charts"].size(), 6u);
  EXPECT_EQ(j["atlas"]["transitions"].size(), 12u);
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-12);
  long faces = 0;
  for (const auto& chart : j["atlas"]["charts"]) {
    faces += chart["faces"].get<long>();
    EXPECT_EQ(chart["flipped_faces"], 0) << chart["name"];
  }
  EXPECT_EQ(faces, j["topology"]["faces"].get<long>());
  for (const auto& f : j["files"]) EXPECT_TRUE(fs::exists(dir / "out" / f.get<std::string>())) << f;
}

TEST(SphericalStructure, DiskThroughItsDouble) {
  // The double of a disk is a sphere with a reflection symmetry swapping the halves; after
  // centering it is a reflection in a plane through the origin, so the boundary lies on a great
  // circle and the original half covers one hemisphere.
  const fs::path dir = test::temp_dir("structure_disk");
  const auto j = run_structure(dir, {"generate", "disk", "--faces", "1000"});
  EXPECT_EQ(j["geometry"], "spherical");
  EXPECT_TRUE(j["topology"]["doubled"].get<bool>());
  ASSERT_TRUE(j.contains("double"));
  const auto& d = j["double"];
  EXPECT_EQ(d["original_faces"], j["topology"]["faces"]);
  EXPECT_EQ(d["faces"].get<long>(), 2 * j["topology"]["faces"].get<long>());
  ASSERT_EQ(d["boundary_curves"].size(), 1u);
  const auto& curve = d["boundary_curves"][0];
  EXPECT_GT(curve["vertices"].size(), 10u);
  EXPECT_LT(curve["max_distance_from_great_circle"].get<double>(), 1e-9);
  EXPECT_LT(curve["max_mirror_symmetry_error"].get<double>(), 1e-9);
  EXPECT_EQ(curve["original_faces_on_normal_side"], d["original_faces"]);
  EXPECT_LT(j["conformal_map"]["max_log_cross_ratio_error"].get<double>(), 1e-9);
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace erlangen
