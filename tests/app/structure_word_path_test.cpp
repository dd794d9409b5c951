// `erlangen structure --group-path words`: the Fuchsian group and the domain's placement from words
// in a compact domain's side maps (structure/word_group.hpp), forced on a built-in genus-3 surface
// whose direct layout also works (WordGroup.AgreesWithTheDirectLayoutsGroupAtGenusThree compares
// the two groups; from the CLI the traces agreed with a default run's to 3.1e-13, the double
// metric's rounding).
#include "../test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(StructureCommand, TheWordPathMeetsTheTargets) {
  const fs::path dir = test::temp_dir("structure_word_path");
  const fs::path mesh = dir / "genus3.obj";
  ASSERT_EQ(
      test::run_cli({"generate", "genus", "--genus", "3", "--faces", "3000", "-o", mesh.string(), "-q"}).exit_code, 0);
  const test::CliResult words =
      test::run_cli({"structure", mesh.string(), "-o", (dir / "words").string(), "--group-path", "words", "-q"});
  ASSERT_EQ(words.exit_code, 0) << words.err;
  const nlohmann::json w = read_json(dir / "words" / "structure.json");
  EXPECT_EQ(w["layout"]["group_path"], "words");
  EXPECT_TRUE(w["layout"]["word_group"]["ok"].get<bool>());
  // From the metric polished in quad: the targets far below 1e-9 (measured: relation 6.2e-25, sides
  // 5.9e-25, atlases 5.1e-25 / 6.2e-25 through the word placement, geodesic sides 4.1e-25).
  EXPECT_LT(w["relation_residual"].get<double>(), 1e-20);
  EXPECT_LT(w["layout"]["max_side_mismatch"].get<double>(), 1e-20);
  EXPECT_NEAR(w["layout"]["domain_area"].get<double>(), 8 * std::numbers::pi, 1e-9 * 8 * std::numbers::pi);
  for (const auto& atlas : {w["atlas"], w["hyperbolic_atlas"]}) {
    EXPECT_TRUE(atlas["covers_every_face"].get<bool>());
    EXPECT_TRUE(atlas["all_injective"].get<bool>());
    // Placed from the word group's factored per-face elements (atlas.hpp).
    EXPECT_EQ(atlas["placement"], "words");
    EXPECT_LT(atlas["max_transition_residual"].get<double>(), 1e-15);
  }
  // The geodesic domain from the corners' factored frames (geodesic_domain.hpp).
  EXPECT_EQ(w["geodesic_domain"]["placement"], "words");
  EXPECT_LT(w["geodesic_domain"]["max_side_mismatch"].get<double>(), 1e-15);
  EXPECT_NEAR(w["geodesic_domain"]["area"].get<double>(), 8 * std::numbers::pi, 1e-12);
  // The cover's tiles placed from the same factored elements, the 12 neighbours all drawn, and
  // neighbours sharing sides to the double rounding of the drawing (structure/universal_cover.hpp).
  EXPECT_EQ(w["universal_cover"]["placement"], "words");
  EXPECT_GE(w["universal_cover"]["tiles"].get<int>(), 13);
  EXPECT_LT(w["universal_cover"]["max_shared_side_mismatch"].get<double>(), 1e-12);
  for (const auto& g : w["fuchsian_group"]) EXPECT_GT(std::abs(g["trace"].get<double>()), 2.0) << g["name"];
  std::printf("words: relation %.3g, sides %.3g, geodesic sides %.3g, area - 8 pi %.3g, atlas %.3g / %.3g\n",
              w["relation_residual"].get<double>(), w["layout"]["max_side_mismatch"].get<double>(),
              w["geodesic_domain"]["max_side_mismatch"].get<double>(),
              w["geodesic_domain"]["area"].get<double>() - 8 * std::numbers::pi,
              w["atlas"]["max_transition_residual"].get<double>(),
              w["hyperbolic_atlas"]["max_transition_residual"].get<double>());
}

// A built-in genus-4 surface at 2000 faces reaches 11.2, past the double metric's 10: laid out in
// quad, its geodesic domain comes from the layout's quad frames (geodesic_domain.hpp), and with
// --group-path words from the words' placement. On the layout's double corners it had kept
// ~eps e^(2 reach) ~ 1e-6. The two paths give one group up to conjugation, so the geodesic
// polygons have the same angles and the generators the same traces.
TEST(StructureCommand, AFarReachingGeodesicDomainPairsItsSidesOnEitherPath) {
  const fs::path dir = test::temp_dir("structure_far_geodesic");
  const fs::path mesh = dir / "genus4.obj";
  ASSERT_EQ(
      test::run_cli({"generate", "genus", "--genus", "4", "--faces", "2000", "-o", mesh.string(), "-q"}).exit_code, 0);
  nlohmann::json runs[2];
  const char* paths[2] = {"when-needed", "words"};
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / paths[k];
    const test::CliResult r = test::run_cli(
        {"structure", mesh.string(), "-o", out.string(), "--layers", "0", "--group-path", paths[k], "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("geodesic domain"), std::string::npos) << r.err;  // no warning
    runs[k] = read_json(out / "structure.json");
  }
  const nlohmann::json &direct = runs[0], &words = runs[1];
  EXPECT_GT(direct["layout"]["reach"].get<double>(), 10.0);
  EXPECT_EQ(direct["layout"]["lengths_precision"], "quad");
  EXPECT_EQ(direct["layout"]["group_path"], "direct");
  EXPECT_EQ(direct["geodesic_domain"]["placement"], "layout");
  EXPECT_EQ(words["layout"]["group_path"], "words");
  EXPECT_EQ(words["geodesic_domain"]["placement"], "words");
  for (const nlohmann::json& j : runs) {
    // Measured: 9.8e-25 (layout frames, reach 11.2; the group's sides 9.8e-25) and 1.1e-25 (words).
    EXPECT_LT(j["geodesic_domain"]["max_side_mismatch"].get<double>(), 1e-20);
    EXPECT_NEAR(j["geodesic_domain"]["area"].get<double>(), 12 * std::numbers::pi, 1e-12);
  }
  const auto& a = direct["geodesic_domain"]["interior_angles"];
  const auto& b = words["geodesic_domain"]["interior_angles"];
  ASSERT_EQ(a.size(), 16u);
  ASSERT_EQ(b.size(), 16u);
  double angles = 0, traces = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    angles = std::max(angles, std::abs(a[k].get<double>() - b[k].get<double>()));
  for (std::size_t g = 0; g < 8; ++g) {
    const double t = direct["fuchsian_group"][g]["trace"].get<double>(),
                 u = words["fuchsian_group"][g]["trace"].get<double>();
    traces = std::max(traces, std::abs(t - u) / std::abs(t));
  }
  std::printf(
      "genus 4, reach %.2f: geodesic sides %.3g (layout frames) / %.3g (words); angles agree to %.3g, traces to %.3g\n",
      direct["layout"]["reach"].get<double>(), direct["geodesic_domain"]["max_side_mismatch"].get<double>(),
      words["geodesic_domain"]["max_side_mismatch"].get<double>(), angles, traces);
  EXPECT_LT(angles, 1e-13);
  EXPECT_LT(traces, 1e-13);
}

}  // namespace
}  // namespace erlangen
