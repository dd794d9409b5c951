// `erlangen structure` for genus 0: the built-in sphere, and a disk through its double.
#include "../sphere_test_support.hpp"
#include "../test_support.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/write_mesh.hpp"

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

TEST(SphericalStructure, LengthsGiveTheMapOfThePositions) {
  // The egg's metric given intrinsically (--lengths, no positions used) must give the map of the
  // run from positions: the same conformal class, so the same centred image up to a rotation, and
  // the same distortion. Only the flow's start differs (inversion about the puncture by 3D
  // distance against by fast-marching distance).
  const fs::path dir = test::temp_dir("structure_sphere_lengths");
  const test::SphereInput egg = test::egg(2000);
  write_obj((dir / "egg.obj").string(), egg.surface.positions, egg.surface.mesh.triangles());
  test::write_lengths_of_mesh(dir / "egg.obj", dir / "egg_lengths.txt");
  auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"structure", (dir / "egg.obj").string(), "-o", (dir / name).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(dir / name / "structure.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json from_positions = run("positions", {});
  const nlohmann::json from_lengths = run("lengths", {"--lengths", (dir / "egg_lengths.txt").string()});
  EXPECT_EQ(from_positions["flow"]["metric_source"], "positions");
  EXPECT_EQ(from_lengths["flow"]["metric_source"], "lengths");
  ASSERT_TRUE(from_lengths["flow"]["converged"].get<bool>());
  const std::vector<Vec3> a = read_mesh((dir / "positions" / "sphere.obj").string()).positions;
  const std::vector<Vec3> b = read_mesh((dir / "lengths" / "sphere.obj").string()).positions;
  ASSERT_EQ(a.size(), b.size());
  const test::OrthogonalFit fit = test::fit_orthogonal_map(a, b);
  EXPECT_LT(fit.max_residual, 1e-11);  // observed 5e-15 (3 and 4 Newton steps)
  EXPECT_NEAR(fit.map.determinant(), 1.0, 1e-12);
  for (const char* key : {"mean", "max", "rms"}) {
    const double x = from_positions["conformal_map"]["angle_error"][key].get<double>();
    const double y = from_lengths["conformal_map"]["angle_error"][key].get<double>();
    EXPECT_NEAR(y, x, 1e-9 * x) << key;
  }
  EXPECT_GT(from_lengths["conformal_map"]["angle_error"]["mean"].get<double>(), 1e-4);  // an egg, not a sphere
  EXPECT_LT(from_lengths["conformal_map"]["max_log_cross_ratio_error"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace erlangen
