// `erlangen structure` for genus 0: the built-in sphere, a disk through its double, and shared scans
// whose map needs intrinsic Delaunay flips.
#include "../sphere_test_support.hpp"
#include "../test_support.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/write_mesh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <iterator>
#include <sstream>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_structure(const fs::path& dir, const std::vector<std::string>& generate,
                             const std::vector<std::string>& structure_flags = {}) {
  const fs::path mesh = dir / "input.obj";
  std::vector<std::string> args = generate;
  args.insert(args.end(), {"-o", mesh.string(), "-q"});
  EXPECT_EQ(test::run_cli(args).exit_code, 0);
  std::vector<std::string> structure = {"structure", mesh.string(), "-o", (dir / "out").string(), "-q"};
  structure.insert(structure.end(), structure_flags.begin(), structure_flags.end());
  const auto r = test::run_cli(structure);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  return nlohmann::json::parse(in);
}

// The polygons of an SVG written by render::write_svg: their count and the sum of their areas in
// pixels (shoelace), and the radius of its circle (the sphere's rim).
struct SvgPolygons {
  int count = 0;
  double area = 0, rim_radius = 0;
};

SvgPolygons svg_polygons(const fs::path& svg) {
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SvgPolygons result;
  for (std::size_t at = text.find("<polygon points=\""); at != std::string::npos;
       at = text.find("<polygon points=\"", at + 1)) {
    const std::size_t begin = at + 17, end = text.find('"', begin);
    std::istringstream points(text.substr(begin, end - begin));
    std::vector<std::pair<double, double>> p;
    double x, y;
    char comma;
    while (points >> x >> comma >> y) p.emplace_back(x, y);
    double twice = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      twice += p[i].first * p[(i + 1) % p.size()].second - p[i].second * p[(i + 1) % p.size()].first;
    result.area += std::abs(twice) / 2, ++result.count;
  }
  const std::size_t r = text.find(" r=\"");
  if (r != std::string::npos) result.rim_radius = std::stod(text.substr(r + 4));
  return result;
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
  // The round sphere's double layout keeps its edges, so the quad path is not taken (the quad
  // path itself: SphericalUniformization.QuadPathOnTheRoundSphere, SharedCowIsExactInQuad).
  EXPECT_FALSE(j["flow"]["quad_polish"]["used"].get<bool>());
  EXPECT_LE(j["flow"]["quad_polish"]["double_layout_edge_error"].get<double>(), 1e-10);
  EXPECT_EQ(j["conformal_map"]["max_layout_edge_error"], j["flow"]["quad_polish"]["double_layout_edge_error"]);
  // Asked for, the quad path runs on the same sphere (observed max |K| 4.3e-15 -> 2.6e-30).
  const auto q = run_structure(test::temp_dir("structure_sphere_quad"), {"generate", "sphere", "--faces", "2000"},
                               {"--quad-precision", "always"});
  EXPECT_TRUE(q["flow"]["quad_polish"]["used"].get<bool>());
  EXPECT_LE(q["flow"]["quad_polish"]["max_curvature"].get<double>(), 1e-28);
  EXPECT_GE(q["flow"]["quad_polish"]["steps"].get<int>(), 1);
  EXPECT_LT(q["conformal_map"]["max_layout_edge_error"].get<double>(), 1e-24);
  EXPECT_EQ(j["flow"]["puncture_attempts"], 1);
  EXPECT_TRUE(j["flow"]["earlier_punctures_failure"].is_null());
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
  // Below 20000 front faces the figure paints a polygon per front face (about half of them),
  // which tile the rim's disk but for the chords' sagitta (LargeSphereFigureDrawsTheChartRegions).
  const SvgPolygons drawn = svg_polygons(dir / "out" / "sphere.svg");
  EXPECT_GT(drawn.count, j["topology"]["faces"].get<int>() / 3);
  EXPECT_NEAR(drawn.area / (std::numbers::pi * drawn.rim_radius * drawn.rim_radius), 1.0, 1e-2);
}

// Above 20000 front faces the sphere figure draws each chart's region as one outline
// (region_outlines in app/spherical_structure.cpp) instead of a polygon per face: the outlines
// must tile the front of the sphere, whose projection is the rim's disk less a band of about
// the chords' sagitta h^2/8 at the rim (relative area ~h^2/4 for edges of length h: 1.7e-4 at 44k
// faces, h ~ 0.026; observed 1.35e-4 with 6 outlines), as the per-face drawing of a smaller
// sphere does (2000 faces, h ~ 0.12: 3.6e-3; observed 3.06e-3 with 1000 polygons).
TEST(SphericalStructure, LargeSphereFigureDrawsTheChartRegions) {
  const fs::path dir = test::temp_dir("structure_sphere_regions");
  run_structure(dir, {"generate", "sphere", "--faces", "44000"});
  const SvgPolygons large = svg_polygons(dir / "out" / "sphere.svg");
  ASSERT_GT(large.rim_radius, 0);
  EXPECT_LE(large.count, 30);  // 6 charts' visible parts and a few single-face islands on their borders
  EXPECT_NEAR(large.area / (std::numbers::pi * large.rim_radius * large.rim_radius), 1.0, 4e-4);
}

TEST(SphericalStructure, PunctureVertexFlag) {
  // The vertex asked for is the puncture, with no retry; it goes to the pole before centring, so
  // the centred map is the default puncture's up to a rotation (the solution is unique).
  const fs::path dir = test::temp_dir("structure_sphere_puncture");
  const auto chosen = run_structure(dir, {"generate", "sphere", "--faces", "500"}, {"--puncture-vertex", "17"});
  EXPECT_EQ(chosen["flow"]["puncture_vertex"], 17);
  EXPECT_EQ(chosen["flow"]["puncture_attempts"], 1);
  const std::vector<Vec3> a = read_mesh((dir / "out" / "sphere.obj").string()).positions;
  const fs::path default_dir = test::temp_dir("structure_sphere_puncture_default");
  const auto fallback = run_structure(default_dir, {"generate", "sphere", "--faces", "500"});
  EXPECT_NE(fallback["flow"]["puncture_vertex"], 17);
  const std::vector<Vec3> b = read_mesh((default_dir / "out" / "sphere.obj").string()).positions;
  EXPECT_LT(test::fit_orthogonal_map(a, b).max_residual, 1e-9);
  const long vertices = chosen["topology"]["vertices"].get<long>();
  const auto bad = test::run_cli({"structure", (dir / "input.obj").string(), "-o", (dir / "bad").string(), "-q",
                                  "--puncture-vertex", std::to_string(vertices)});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--puncture-vertex " + std::to_string(vertices) + " is not a vertex"), std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.err.find('\n'), bad.err.size() - 1) << bad.err;  // one line
  // Other genera have no puncture: refused before the flow.
  ASSERT_EQ(test::run_cli({"generate", "torus", "--faces", "500", "-o", (dir / "torus.obj").string(), "-q"}).exit_code,
            0);
  const auto torus = test::run_cli(
      {"structure", (dir / "torus.obj").string(), "-o", (dir / "torus").string(), "-q", "--puncture-vertex", "0"});
  EXPECT_NE(torus.exit_code, 0);
  EXPECT_NE(torus.err.find("puncture vertex applies to genus 0 only, this surface has genus 1"), std::string::npos)
      << torus.err;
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

// The image's signed spherical area (Van Oosterom and Strackee per face) and the inverted faces'
// share of it, from sphere.obj.
struct SphereCover {
  double signed_area = 0;
  double inverted_area = 0;
  long inverted_faces = 0;
  double max_radius_error = 0;
};
SphereCover sphere_cover(const fs::path& obj) {
  const PolygonSoup soup = read_mesh(obj.string());
  SphereCover c;
  for (const Vec3& x : soup.positions) c.max_radius_error = std::max(c.max_radius_error, std::abs(x.norm() - 1));
  for (const Triangle& t : soup.triangles) {
    const Vec3 &a = soup.positions[t[0]], &b = soup.positions[t[1]], &d = soup.positions[t[2]];
    const double det = a.dot((b - a).cross(d - a));  // det(a, b, d), without cancelling small faces' digits
    const double area = 2 * std::atan2(det, 1 + a.dot(b) + b.dot(d) + d.dot(a));
    c.signed_area += area;
    if (det <= 0) c.inverted_area -= area, ++c.inverted_faces;
  }
  return c;
}

// cow.off and cheburashka.off block the fixed-triangulation flow (a triangle degenerates); the
// flipping flow converges. Every vertex is exact (T' laid out); the input's faces drawn straight
// between them (sphere.obj) fold a few faces where the map squeezes thin parts (a few edges
// round) far below the input's resolution: observed 6 of 5520 faces on cow.off (82 before the
// quad layout and the orientation test without cancellation), 1 of 13334 on cheburashka.off
// covering 5.7e-6; mean angle errors 0.125 and 0.051 rad. The bounds are those observations with
// a margin of about 2; the image is still a degree-1 cover (signed area 4 pi). The common
// refinement (common_refinement.obj) folds none, and the atlas and figure run on it.
void expect_shared_scan_maps_with_flips(const std::string& name, double max_mean_angle_error,
                                        double max_inverted_share) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty() || !fs::exists(dir / name)) GTEST_SKIP() << "shared meshes absent";
  const fs::path out = test::temp_dir("structure_" + name);
  const auto r =
      test::run_cli({"structure", (dir / name).string(), "-o", out.string(), "-q", "--scheme", "vertex-scaling"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "structure.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["flow"]["scheme"], "vertex-scaling");
  EXPECT_EQ(j["flow"]["flip_policy"], "always");
  EXPECT_GT(j["flow"]["flips"].get<long>(), 100);
  const auto& map = j["conformal_map"];
  EXPECT_LE(map["centroid_norm"].get<double>(), 1e-12);
  const SphereCover cover = sphere_cover(out / "sphere.obj");
  EXPECT_LT(cover.max_radius_error, 1e-14);
  EXPECT_NEAR(cover.signed_area, 4 * std::numbers::pi, 1e-9);
  EXPECT_EQ(cover.inverted_faces, map["straight_inverted_faces"].get<long>());
  EXPECT_GT(cover.inverted_faces, 0);
  EXPECT_LT(cover.inverted_area, max_inverted_share * 4 * std::numbers::pi) << cover.inverted_faces << " faces";
  EXPECT_EQ(map["inverted_faces"], 0);
  EXPECT_EQ(map["drawn_on"], "common_refinement");
  const auto& refinement = j["flow"]["common_refinement"];
  ASSERT_TRUE(refinement.is_object());
  EXPECT_TRUE(refinement["used"].get<bool>());
  EXPECT_EQ(refinement["inverted_pieces"], 0);
  const SphereCover refined = sphere_cover(out / "common_refinement.obj");
  EXPECT_LT(refined.max_radius_error, 1e-14);
  EXPECT_NEAR(refined.signed_area, 4 * std::numbers::pi, 1e-9);
  EXPECT_EQ(j["atlas"]["surface"], "common_refinement");
  long atlas_faces = 0;
  for (const auto& chart : j["atlas"]["charts"]) atlas_faces += chart["faces"].get<long>();
  EXPECT_EQ(atlas_faces, refinement["sphere_faces"].get<long>());
  EXPECT_LT(map["angle_error"]["mean"].get<double>(), max_mean_angle_error);
  EXPECT_GT(map["cross_ratio_edges"].get<long>(), 0);
  EXPECT_LE(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
}

TEST(SphericalStructure, SharedCowNeedsFlips) { expect_shared_scan_maps_with_flips("cow.off", 0.25, 2.2e-5); }

TEST(SphericalStructure, SharedCheburashkaNeedsFlips) {
  expect_shared_scan_maps_with_flips("cheburashka.off", 0.1, 1.2e-5);
}

}  // namespace
}  // namespace erlangen
