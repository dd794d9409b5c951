// `erlangen structure` end to end on the built-in genus-2 surface (the main job).
#include "structure_test_support.hpp"
#include "../test_meshes.hpp"
#include "../test_support.hpp"
#include "erlangen/io/write_mesh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <string>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

TEST(StructureCommand, GenusTwoPipeline) {
  const fs::path dir = test::temp_dir("structure");
  const fs::path mesh = dir / "genus2.obj";
  ASSERT_EQ(
      test::run_cli({"generate", "genus", "--genus", "2", "--faces", "20000", "-o", mesh.string(), "-q"}).exit_code, 0);
  const auto r = test::run_cli({"structure", mesh.string(), "-o", (dir / "out").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["geometry"], "hyperbolic");
  EXPECT_EQ(j["topology"]["genus"], 2);
  EXPECT_EQ(j["fundamental_group"]["relation"], "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1");
  EXPECT_EQ(j["fundamental_group"]["generators"], nlohmann::json({"a1", "b1", "a2", "b2"}));
  EXPECT_LT(j["relation_residual"].get<double>(), 1e-9);
  EXPECT_LT(j["layout"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_NEAR(j["layout"]["domain_area"].get<double>(), 4 * std::numbers::pi, 1e-8);
  ASSERT_EQ(j["fuchsian_group"].size(), 4u);
  for (const auto& g : j["fuchsian_group"]) {
    EXPECT_GT(std::abs(g["trace"].get<double>()), 2.0) << g["name"];
    const double c = g["poincare"]["rotation"][0], s = g["poincare"]["rotation"][1];
    EXPECT_NEAR(c * c + s * s, 1.0, 1e-12);
    const double x = g["poincare"]["z0"][0], y = g["poincare"]["z0"][1];
    EXPECT_LT(x * x + y * y, 1.0);
    EXPECT_NEAR(g["translation_length"].get<double>(), 2 * std::acosh(std::abs(g["trace"].get<double>()) / 2), 1e-9);
  }
  // The real projective (Klein) atlas and the hyperbolic atlas it comes from.
  EXPECT_EQ(j["atlas"]["kind"], "klein");
  EXPECT_EQ(j["hyperbolic_atlas"]["kind"], "hyperbolic");
  for (const auto& atlas : {j["atlas"], j["hyperbolic_atlas"]}) {
    EXPECT_TRUE(atlas["covers_every_face"].get<bool>());
    EXPECT_TRUE(atlas["all_injective"].get<bool>());
    EXPECT_LT(atlas["max_transition_residual"].get<double>(), 1e-9);
    ASSERT_EQ(atlas["charts"].size(), 6u);
    EXPECT_GE(atlas["transitions"].size(), 8u);
  }
  EXPECT_EQ(j["atlas"]["transitions"][0]["klein"].size(), 3u);
  EXPECT_EQ(j["hyperbolic_atlas"]["transitions"][0]["su11"].size(), 2u);
  // atlas.json: per chart the faces, vertices and both coordinates, one per vertex.
  std::ifstream atlas_in(dir / "out" / "atlas.json");
  const auto charts = nlohmann::json::parse(atlas_in)["charts"];
  ASSERT_EQ(charts.size(), 6u);
  for (const auto& c : charts) {
    EXPECT_EQ(c["poincare"].size(), c["vertices"].size());
    EXPECT_EQ(c["klein"].size(), c["vertices"].size());
    EXPECT_EQ(c["klein"][0][2].get<double>(), 1.0);
  }
  EXPECT_NEAR(j["geodesic_domain"]["area"].get<double>(), 4 * std::numbers::pi, 1e-8);
  EXPECT_LT(j["geodesic_domain"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_NE(std::find(j["files"].begin(), j["files"].end(), "poincare_geodesic.svg"), j["files"].end());
  for (const char* figure : {"surface.png", "surface.svg"})
    EXPECT_NE(std::find(j["files"].begin(), j["files"].end(), figure), j["files"].end()) << figure;
  EXPECT_GT(fs::file_size(dir / "out" / "surface.png"), 10000u);
  // The loops were shortened in the hyperbolic metric and still verified.
  const auto& shortening = j["fundamental_group"]["hyperbolic_shortening"];
  EXPECT_TRUE(shortening["verified"].get<bool>());
  EXPECT_LE(shortening["total_length_after"].get<double>(), shortening["total_length_before"].get<double>());
  EXPECT_GT(j["layout"]["reach"].get<double>(), 0.0);
  for (const auto& f : j["files"]) EXPECT_TRUE(fs::exists(dir / "out" / f.get<std::string>())) << f;
  // The group read back by `erlangen group` has the same relation residual scale.
  std::ofstream(dir / "group.json") << nlohmann::json({{"fuchsian_group", j["fuchsian_group"]}}).dump();
  const auto g = test::run_cli({"group", (dir / "group.json").string()});
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_LT(nlohmann::json::parse(g.out)["relation_residual"].get<double>(), 1e-8);
}

// --base-vertex is a vertex index of the file: with an unreferenced vertex 0 in front (dropped by
// the surface, which renumbers the rest), file vertex 8 is the surface's vertex 7, and file vertex
// 0 is refused with a one-line message naming the flag.
TEST(StructureCommand, BaseVertexIsAVertexOfTheFile) {
  const fs::path dir = test::temp_dir("structure_base_vertex_file_index");
  const fs::path generated = dir / "generated.obj", mesh = dir / "mesh.obj";
  ASSERT_EQ(
      test::run_cli({"generate", "genus", "--genus", "2", "--faces", "1000", "-o", generated.string(), "-q"}).exit_code,
      0);
  {
    std::ifstream in(generated);
    std::ofstream out(mesh);
    out << "v 9 9 9\n";  // unreferenced: file vertex 0
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("f ", 0) != 0) {
        out << line << "\n";
        continue;
      }
      int a = 0, b = 0, c = 0;
      ASSERT_EQ(std::sscanf(line.c_str(), "f %d %d %d", &a, &b, &c), 3) << line;
      out << "f " << a + 1 << " " << b + 1 << " " << c + 1 << "\n";
    }
  }
  const auto r = test::run_cli(
      {"structure", mesh.string(), "-o", (dir / "out").string(), "-q", "--no-viewer", "--base-vertex", "8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  EXPECT_EQ(nlohmann::json::parse(in)["fundamental_group"]["base_vertex"], 7);
  const auto bad =
      test::run_cli({"structure", mesh.string(), "-o", (dir / "bad").string(), "-q", "--base-vertex", "0"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--base-vertex 0 is not a vertex of the surface"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find('\n'), bad.err.size() - 1) << bad.err;  // one line
}

TEST(StructureCommand, FlippedVertexScalingMetricIsStraightenedOntoTheInput) {
  // The flipping flow's metric lives on another triangulation; the input's edges are carried
  // through the flips and straightened to geodesics, and the structure runs on the input's faces.
  const fs::path dir = test::temp_dir("structure_vertex_scaling");
  const fs::path mesh = dir / "genus2.obj";
  ASSERT_EQ(
      test::run_cli({"generate", "genus", "--genus", "2", "--faces", "2000", "-o", mesh.string(), "-q"}).exit_code, 0);
  const auto flipped =
      test::run_cli({"structure", mesh.string(), "-o", (dir / "a").string(), "--scheme", "vertex-scaling", "-q"});
  ASSERT_EQ(flipped.exit_code, 0) << flipped.err;
  const auto fixed =
      test::run_cli({"structure", mesh.string(), "-o", (dir / "b").string(), "--scheme", "vertex-scaling-fixed", "-q"});
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  std::ifstream in_a(dir / "a" / "structure.json"), in_b(dir / "b" / "structure.json");
  const nlohmann::json a = nlohmann::json::parse(in_a), b = nlohmann::json::parse(in_b);
  EXPECT_LT(a["relation_residual"].get<double>(), 1e-9);
  EXPECT_LT(b["relation_residual"].get<double>(), 1e-9);
  const nlohmann::json& st = a["flow"]["straightening"];
  ASSERT_TRUE(st.is_object());
  EXPECT_TRUE(st["valid"].get<bool>()) << st["reason"];
  EXPECT_GT(st["flips"].get<long long>(), 0);
  EXPECT_EQ(st["invalid_faces"].get<long long>(), 0);
  EXPECT_LT(st["max_curvature_error"].get<double>(), 1e-9);
  EXPECT_NEAR(st["area"].get<double>(), 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  EXPECT_TRUE(b["flow"]["straightening"].is_null());
  std::printf("flips %lld, moved edges %lld, longest path %lld, max |K| %.3g; relation residual %.3g (fixed %.3g)\n",
              st["flips"].get<long long>(), st["moved_edges"].get<long long>(), st["longest_path"].get<long long>(),
              st["max_curvature_error"].get<double>(), a["relation_residual"].get<double>(),
              b["relation_residual"].get<double>());
}

TEST(StructureCommand, SchemesGroupsConvergeToEachOtherUnderRefinement) {
  // Circle packing (fitted to the input's lengths, clamped where it cannot) and vertex scaling
  // (discretely conformal to the input) are two discretizations of one smooth uniformization: on
  // the same mesh they share the canonical basis (it follows the input's lengths), so each
  // generator's translation length, a conjugation invariant, must agree better as the built-in
  // surface is meshed finer. Measured max relative differences: 1.36e-2 (1968 faces), 9.5e-3
  // (7872), 7.2e-3 (31488): slow, as circle packing's fit error does not vanish with h.
  const fs::path dir = test::temp_dir("structure_schemes_refined");
  double previous = 1;
  for (const char* faces : {"2000", "8000", "32000"}) {
    SCOPED_TRACE(std::string("faces ") + faces);
    const fs::path mesh = dir / (std::string("genus2_") + faces + ".obj");
    ASSERT_EQ(
        test::run_cli({"generate", "genus", "--genus", "2", "--faces", faces, "-o", mesh.string(), "-q"}).exit_code, 0);
    std::map<std::string, double> length[2];
    for (int k = 0; k < 2; ++k) {
      const char* scheme = k ? "vertex-scaling" : "circle-packing";
      const fs::path out = dir / (std::string(scheme) + faces);
      const auto r =
          test::run_cli({"structure", mesh.string(), "-o", out.string(), "--scheme", scheme, "--layers", "1", "-q"});
      ASSERT_EQ(r.exit_code, 0) << r.err;
      std::ifstream in(out / "structure.json");
      const nlohmann::json j = nlohmann::json::parse(in);
      for (const auto& g : j["fuchsian_group"])
        length[k][g["name"].get<std::string>()] = g["translation_length"].get<double>();
    }
    ASSERT_EQ(length[0].size(), 4u);
    double worst = 0;
    for (const auto& [name, l] : length[0]) {
      ASSERT_EQ(length[1].count(name), 1u) << name;
      worst = std::max(worst, std::abs(length[1][name] - l) / l);
    }
    std::printf("%s faces: translation lengths differ by %.3g at most (relative)\n", faces, worst);
    EXPECT_LT(worst, previous);
    EXPECT_LT(worst, 0.02);
    previous = worst;
  }
}

// The folded case of StraightenedMetric.FoldedInputFacesAreReportedNotPassedOn: slivers pulled a
// few percent off their long side fold straightened input faces over, so `structure --scheme
// vertex-scaling` runs on the common refinement of the input and the flipped triangulation
// instead of refusing. The first pull whose straightening folds is used (0.02 on the generated
// mesh); a pull that does not fold must not use the refinement.
struct FoldedRun {
  double pull = 0;
  nlohmann::json j;
  fs::path out;
};
std::optional<FoldedRun> structure_on_folded_slivers(const std::string& name, const std::vector<std::string>& flags) {
  const fs::path dir = test::temp_dir(name);
  for (const double pull : {0.02, 0.003, 0.01, 0.03}) {
    const PolygonSoup soup = test::with_slivers(test::genus_soup(2, 600), 3, pull);
    const fs::path mesh = dir / "slivers.obj";
    write_obj(mesh.string(), soup.positions, soup.triangles);
    const fs::path out = dir / "out";
    std::vector<std::string> args = {"structure",      mesh.string(), "-o", out.string(), "--scheme",
                                     "vertex-scaling", "--layers",    "1",  "-q"};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return std::nullopt;
    std::ifstream in(out / "structure.json");
    nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& st = j["flow"]["straightening"];
    EXPECT_TRUE(st.is_object());
    if (!st.is_object()) return std::nullopt;
    if (!st["valid"].get<bool>()) return FoldedRun{pull, std::move(j), out};
    EXPECT_TRUE(j["flow"]["common_refinement"].is_null()) << pull;
  }
  ADD_FAILURE() << "no pull folded a face: the refinement went untested";
  return std::nullopt;
}

TEST(StructureCommand, FoldedStraighteningRunsOnTheCommonRefinement) {
  const std::optional<FoldedRun> run = structure_on_folded_slivers("structure_common_refinement", {});
  ASSERT_TRUE(run);
  const nlohmann::json& j = run->j;
  const nlohmann::json& st = j["flow"]["straightening"];
  EXPECT_GT(st["invalid_faces"].get<long long>(), 0) << st["reason"];
  const nlohmann::json& cr = j["flow"]["common_refinement"];
  ASSERT_TRUE(cr.is_object());
  EXPECT_TRUE(cr["used"].get<bool>()) << cr["reason"];
  EXPECT_GT(cr["crossings"].get<long long>(), 0);
  EXPECT_EQ(cr["vertices"].get<long long>() - cr["edges"].get<long long>() + cr["faces"].get<long long>(), -2);
  EXPECT_LT(cr["max_curvature_error"].get<double>(), 1e-10);
  EXPECT_NEAR(cr["area"].get<double>(), 4 * std::numbers::pi, 1e-10 * 4 * std::numbers::pi);
  EXPECT_EQ(j["topology"]["refined_faces"].get<long long>() >= cr["faces"].get<long long>(), true);
  EXPECT_LT(j["relation_residual"].get<double>(), 1e-9);
  EXPECT_LT(j["layout"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
  EXPECT_LT(j["hyperbolic_atlas"]["max_transition_residual"].get<double>(), 1e-9);
  EXPECT_TRUE(fs::exists(run->out / "common_refinement.obj"));
  std::ifstream faces(run->out / "common_refinement_faces.txt");
  std::string line;
  long long rows = 0;
  while (std::getline(faces, line)) rows += !line.empty() && line[0] != '#';
  EXPECT_EQ(rows, cr["faces"].get<long long>());
  std::printf(
      "slivers at %g: %lld folded faces; refinement %lld faces, %lld crossings; relation residual %.3g, "
      "side mismatch %.3g, atlas %.3g\n",
      run->pull, st["invalid_faces"].get<long long>(), cr["faces"].get<long long>(), cr["crossings"].get<long long>(),
      j["relation_residual"].get<double>(), j["layout"]["max_side_mismatch"].get<double>(),
      j["atlas"]["max_transition_residual"].get<double>());
}

// `--quad-precision always` on the common refinement: the polish must run on the refinement's own
// final lengths (it once took the input's, which the refinement does not have, and crashed), drive
// their residual to quad rounding, and lay out from them.
TEST(StructureCommand, QuadPrecisionOnTheCommonRefinement) {
  const std::optional<FoldedRun> run =
      structure_on_folded_slivers("structure_quad_refinement", {"--quad-precision", "always"});
  ASSERT_TRUE(run);
  const nlohmann::json& j = run->j;
  ASSERT_TRUE(j["flow"]["common_refinement"]["used"].get<bool>());
  const nlohmann::json& polish = j["flow"]["quad_polish"];
  ASSERT_TRUE(polish.is_object());
  EXPECT_TRUE(polish["converged"].get<bool>());
  EXPECT_GT(polish["max_curvature_before"].get<double>(), 1e-17);
  EXPECT_LT(polish["max_curvature_after"].get<double>(), 1e-24);
  EXPECT_LT(polish["max_relative_change"].get<double>(), 1e-8);
  EXPECT_EQ(j["layout"]["lengths_precision"], "quad");
  EXPECT_LT(j["relation_residual"].get<double>(), 1e-9);
  EXPECT_LT(j["layout"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_LT(j["atlas"]["max_transition_residual"].get<double>(), 1e-9);
  EXPECT_NEAR(j["layout"]["domain_area"].get<double>(), 4 * std::numbers::pi, 1e-9 * 4 * std::numbers::pi);
  std::printf("slivers at %g, quad: max |K| %.3g -> %.3g, lengths moved %.3g; relation %.3g, sides %.3g\n", run->pull,
              polish["max_curvature_before"].get<double>(), polish["max_curvature_after"].get<double>(),
              polish["max_relative_change"].get<double>(), j["relation_residual"].get<double>(),
              j["layout"]["max_side_mismatch"].get<double>());
}

// Item 10 of issue 5 on real meshes: every closed genus >= 2 model of ../shared gets the
// invariants of the built-in surface. casting.off is TriesTheWordsBeforeOtherBasePoints's and
// RetriesOtherBasePointsWhenTheDirectPathMisses's. boot.obj (genus 12, reach 32.3, where the direct
// layout's sides mismatch by 1.6e-5) gets its group and its atlas from the word path
// (word_group.hpp, atlas placement "words") at its first base point: relation 6.5e-16, sides
// 8.3e-16, atlases 1.1e-15 / 1.5e-14, geodesic sides 6.3e-16, 13 s user (34 s while five other
// base points were laid out in quad before the words). On feline.off and seahorse.off circle
// packing's Newton steps are blocked on the fixed triangulation (feline: at max |K| 0.52), so they
// run with vertex scaling and its flips (BENCHMARKS.md, "Every shared mesh in the structure
// tests"): feline relation 4.2e-10, sides 8.8e-11, atlases 3.7e-12, 5.3 s user; seahorse (genus
// 8, reach 23.6, quad) relation 5.2e-13, sides 4.1e-13, atlases 1.05e-10, 28 s user, the slowest
// case of this suite.
struct SharedClosedMesh {
  const char* file;
  int genus;
  // Given as --base-vertex when >= 0: 9handles.off's default run takes the words at its first base
  // point (reach 34.7, 10.4 s user); vertex 5718 (reach 24.3) keeps the direct quad path, whose
  // geodesic domain on the layout's frames is checked that far out (sides 2.3e-13), in ~7 s.
  int base_vertex = -1;
  // Given as --scheme when set: explicit where circle packing fails, so the case stays right
  // whichever scheme is the default.
  const char* scheme = nullptr;
};

class StructureOnSharedMeshes : public ::testing::TestWithParam<SharedClosedMesh> {};

// The targets of issue 5 on a structure.json of a genus-g surface.
void expect_hyperbolic_targets(const nlohmann::json& j, int genus) {
  EXPECT_EQ(j["topology"]["genus"], genus);
  ASSERT_EQ(j["fuchsian_group"].size(), std::size_t(2 * genus));
  EXPECT_LT(j["relation_residual"].get<double>(), 1e-9);
  EXPECT_LT(j["layout"]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_NEAR(j["layout"]["domain_area"].get<double>(), 4 * std::numbers::pi * (genus - 1), 1e-8 * genus);
  for (const auto& g : j["fuchsian_group"]) EXPECT_GT(std::abs(g["trace"].get<double>()), 2.0) << g["name"];
  for (const auto& atlas : {j["atlas"], j["hyperbolic_atlas"]}) {
    EXPECT_TRUE(atlas["covers_every_face"].get<bool>());
    EXPECT_TRUE(atlas["all_injective"].get<bool>());
    EXPECT_LT(atlas["max_transition_residual"].get<double>(), 1e-9);
  }
  // The geodesic polygon on the layout's quad frames or the words' placement, as the atlas
  // (geodesic_domain.hpp). On the layout's double corners it had kept ~eps e^(2 reach): genus3
  // 1.8e-7, fertility 4.1, fertility_46k 10.5, 9handles 19.4, casting 5.1.
  const auto& geodesic = j["geodesic_domain"];
  EXPECT_EQ(geodesic["placement"], j["atlas"]["placement"]);
  EXPECT_LT(geodesic["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_NEAR(geodesic["area"].get<double>(), 4 * std::numbers::pi * (genus - 1), 1e-8 * genus);
}

TEST_P(StructureOnSharedMeshes, MeetTheTargets) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const SharedClosedMesh m = GetParam();
  const fs::path dir = test::temp_dir(std::string("structure_shared_") + m.file);
  std::vector<std::string> args = {
      "structure", (test::shared_mesh_dir() / m.file).string(), "-o", (dir / "out").string(), "--layers", "1", "-q"};
  if (m.base_vertex >= 0) args.insert(args.end(), {"--base-vertex", std::to_string(m.base_vertex)});
  if (m.scheme) args.insert(args.end(), {"--scheme", m.scheme});
  const auto r = test::run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const auto j = nlohmann::json::parse(in);
  expect_hyperbolic_targets(j, m.genus);
  // Domains reaching beyond 10 are laid out from the metric polished in quadruple precision.
  if (j["layout"]["reach"].get<double>() > 10) {
    EXPECT_EQ(j["layout"]["lengths_precision"], "quad");
    EXPECT_LT(j["flow"]["quad_polish"]["max_curvature_after"].get<double>(), 1e-24);
  }
}

INSTANTIATE_TEST_SUITE_P(ClosedGenusTwoAndMore, StructureOnSharedMeshes,
                         ::testing::Values(SharedClosedMesh{"3holes.off", 3}, SharedClosedMesh{"amphora.off", 2},
                                           SharedClosedMesh{"cup.off", 2}, SharedClosedMesh{"eight.off", 2},
                                           SharedClosedMesh{"eight_11k.off", 2}, SharedClosedMesh{"fertility.off", 4},
                                           SharedClosedMesh{"fertility_46k.off", 4},
                                           SharedClosedMesh{"9handles.off", 9, 5718}, SharedClosedMesh{"genus2.off", 2},
                                           SharedClosedMesh{"genus3.off", 3}, SharedClosedMesh{"joint.off", 2},
                                           SharedClosedMesh{"triple_torus.off", 3}, SharedClosedMesh{"vase.off", 2},
                                           SharedClosedMesh{"double_torus.obj", 2}, SharedClosedMesh{"boot.obj", 12},
                                           SharedClosedMesh{"feline.off", 2, -1, "vertex-scaling"},
                                           SharedClosedMesh{"seahorse.off", 8, -1, "vertex-scaling"}),
                         [](const ::testing::TestParamInfo<SharedClosedMesh>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
                           return name;
                         });

// casting.off (genus 9): its default base point gives a domain reaching 29 whose sides mismatch
// by 1.1e-8 even from the quadruple-precision metric (frames keep ~eps_quad e^(2 reach) ~ 2e-9).
// The words (word_group.hpp) place that domain before any other base point is tried (measured:
// sides 1.3e-11, relation 1.1e-13, geodesic sides 4.6e-12, atlases 8.0e-12 / 8.3e-12, one
// attempt, ~7.5 s user where the three attempts took 7.5-10).
TEST(StructureCommand, TriesTheWordsBeforeOtherBasePoints) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const fs::path dir = test::temp_dir("structure_words_first");
  const auto r = test::run_cli(
      {"structure", (test::shared_mesh_dir() / "casting.off").string(), "-o", (dir / "out").string(), "--layers", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const auto j = nlohmann::json::parse(in);
  const auto& attempts = j["fundamental_group"]["base_vertex_attempts"];
  ASSERT_EQ(attempts.size(), 1u);
  EXPECT_EQ(attempts[0]["group_path"], "words");
  EXPECT_EQ(r.err.find("trying base vertex"), std::string::npos) << r.err;
  EXPECT_GT(j["layout"]["reach"].get<double>(), 25.0);
  EXPECT_EQ(j["layout"]["group_path"], "words");
  EXPECT_EQ(j["atlas"]["placement"], "words");
  expect_hyperbolic_targets(j, 9);
}

// The same with --group-path direct, which never takes the words: structure then tries other
// central base points and keeps the best, which reaches 20.9 and meets every target (measured:
// sides 2.4e-15, relation 1.3e-14, geodesic sides on the layout's frames of the same order,
// atlases 1.3e-14). Slow: 7.5-16 s in release, three attempts each laid out in quadruple precision.
TEST(StructureCommand, RetriesOtherBasePointsWhenTheDirectPathMisses) {
  if (test::shared_mesh_dir().empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const fs::path dir = test::temp_dir("structure_retry");
  const auto r = test::run_cli({"structure", (test::shared_mesh_dir() / "casting.off").string(), "-o",
                                (dir / "out").string(), "--layers", "0", "--group-path", "direct"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "out" / "structure.json");
  const auto j = nlohmann::json::parse(in);
  const auto& attempts = j["fundamental_group"]["base_vertex_attempts"];
  ASSERT_GE(attempts.size(), 2u);
  EXPECT_GT(attempts[0]["max_side_mismatch"].get<double>(), 1e-9);
  EXPECT_NE(r.err.find("trying base vertex"), std::string::npos) << r.err;
  const double chosen = j["layout"]["max_side_mismatch"].get<double>();
  bool found = false;
  for (const auto& a : attempts)
    found = found || (a["base_vertex"] == j["fundamental_group"]["base_vertex"] &&
                      a["max_side_mismatch"].get<double>() == chosen);
  EXPECT_TRUE(found) << "the chosen base point is one of the attempts";
  expect_hyperbolic_targets(j, 9);
  EXPECT_EQ(j["layout"]["group_path"], "direct");
  for (const auto& a : attempts) EXPECT_EQ(a["group_path"], "direct");
  EXPECT_EQ(j["layout"]["lengths_precision"], "quad");
  const auto& polish = j["flow"]["quad_polish"];
  EXPECT_TRUE(polish["converged"].get<bool>());
  EXPECT_LT(polish["max_curvature_after"].get<double>(), 1e-24);
  EXPECT_LT(polish["max_relative_change"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace erlangen
