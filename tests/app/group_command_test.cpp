// `erlangen group` end to end on the paper's eight-model table, and its input errors.
#include "../test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(GroupCommand, PaperEightModel) {
  const auto r = test::run_cli({"group", (test::test_data_dir() / "eight_group.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // the table's rotations are unit length to their digits: no warning
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["fuchsian_group"].size(), 4u);
  for (const auto& g : j["fuchsian_group"]) {
    EXPECT_GT(std::abs(g["trace"].get<double>()), 2) << g["name"];
    EXPECT_TRUE(g["hyperbolic"].get<bool>());
    EXPECT_NEAR(g["translation_length"].get<double>(), 2 * std::acosh(std::abs(g["trace"].get<double>()) / 2), 1e-12);
    ASSERT_EQ(g["su11"].size(), 2u);
    ASSERT_EQ(g["klein"].size(), 3u);
    // det of the SU(1,1) matrix is 1.
    const double a2 = std::pow(g["su11"][0][0][0].get<double>(), 2) + std::pow(g["su11"][0][0][1].get<double>(), 2);
    const double b2 = std::pow(g["su11"][0][1][0].get<double>(), 2) + std::pow(g["su11"][0][1][1].get<double>(), 2);
    EXPECT_NEAR(a2 - b2, 1, 1e-12);
    EXPECT_GT(g["klein"][2][2].get<double>(), 0);
  }
  // 9.97e-4 with the paper's word convention (see tests/hyperbolic/mobius_test.cpp: the printed
  // digits alone would allow less; the published group carried this error).
  const double residual = j["relation_residual"].get<double>();
  std::printf("eight model relation residual: %.3e\n", residual);
  EXPECT_LT(residual, 2e-3);
  EXPECT_EQ(j["relation"], "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1");
}

TEST(GroupCommand, BareListRenormalizationAndNonCanonicalNames) {
  const fs::path dir = test::temp_dir("group_cli");
  const fs::path p = write(dir, "g.json",
                           R"([{"name": "x", "poincare": {"rotation": [0.0, 2.0], "z0": [0.5, 0.0]}},
                               {"poincare": {"rotation": [1.0, 0.0], "z0": [0.0, 0.0]}}])");
  const auto r = test::run_cli({"group", p.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[0].poincare.rotation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("renormalized"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["fuchsian_group"][0]["poincare"]["rotation"][1].get<double>(), 1, 1e-15);
  EXPECT_TRUE(j["relation_residual"].is_null());
  EXPECT_TRUE(j["relation_note"].is_string());
  EXPECT_FALSE(j["fuchsian_group"][1]["hyperbolic"].get<bool>());  // the identity
  EXPECT_EQ(test::run_cli({"group", p.string(), "-q"}).err, "");
}

TEST(GroupCommand, BadInputNamesThePlace) {
  const fs::path dir = test::temp_dir("group_cli_bad");
  struct Case {
    std::string text, where;
  };
  const std::vector<Case> cases = {
      {R"({"fuchsian_group": [{"name": "a1", "poincare": {"rotation": [1, 0], "z0": [0.9, 0.9]}}]})",
       "fuchsian_group[0].poincare.z0"},
      {R"({"fuchsian_group": [{"name": "a1", "poincare": {"rotation": [0, 0], "z0": [0.1, 0]}}]})",
       "fuchsian_group[0].poincare.rotation"},
      {R"({"fuchsian_group": [{"name": "a1", "poincare": {"rotation": [1, 0], "z0": [0.1, 0]}},
                              {"name": "b1", "poincare": {"rotation": [1, 0]}}]})",
       "fuchsian_group[1].poincare.z0"},
      {R"({"fuchsian_group": [{"name": "a1", "poincare": {"rotation": [1, "x"], "z0": [0.1, 0]}}]})",
       "fuchsian_group[0].poincare.rotation"},
      {R"({"generators": []})", "fuchsian_group"},
      {R"({"fuchsian_group": [)", "not valid JSON"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path p = write(dir, "bad" + std::to_string(i) + ".json", cases[i].text);
    const auto r = test::run_cli({"group", p.string()});
    EXPECT_EQ(r.exit_code, 1) << cases[i].text;
    EXPECT_NE(r.err.find(cases[i].where), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  }
  EXPECT_EQ(test::run_cli({"group", (dir / "missing.json").string()}).exit_code, 1);
}

// Hostile groups (issue 20): a z0 as near the circle as docs/group.md allows, a number beyond
// double's range, a relation whose product no double can hold, an oversized file. None is a usage
// error or an internal one.
TEST(GroupCommand, HostileGroupsGetTrueMessages) {
  const fs::path dir = test::temp_dir("group_hostile");
  const auto generator = [](const std::string& name, double x, double y = 0) {
    char text[200];
    std::snprintf(text, sizeof text, R"({"name": "%s", "poincare": {"rotation": [1, 0], "z0": [%.17g, %.17g]}})",
                  name.c_str(), x, y);
    return std::string(text);
  };
  // |z0| = 1 - 1e-16: inside the disk, so a valid map; its trace is 2 / sqrt(1 - |z0|^2).
  auto r = test::run_cli({"group", write(dir, "edge.json", "[" + generator("a1", 1 - 1e-16) + "]").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double z0 = 1 - 1e-16;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["fuchsian_group"][0]["trace"].get<double>(),
              2 / std::sqrt((1 - z0) * (1 + z0)), 1e-6 * 1e8);
  r = test::run_cli(
      {"group",
       write(dir, "big.json", R"([{"name": "a1", "poincare": {"rotation": [1, 0], "z0": [1e400, 0]}}])").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("big.json: not valid JSON: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1e400"), std::string::npos) << r.err;
  // 1000 generators far out along different axes: the relation's product overflows; reported,
  // not a failure.
  std::string many = "[";
  for (int i = 0; i < 1000; ++i)
    many += (i ? "," : "") + generator((i % 2 ? "b" : "a") + std::to_string(i / 2 + 1), 0.999 * std::cos(0.7 * i),
                                       0.999 * std::sin(0.7 * i));
  r = test::run_cli({"group", write(dir, "many.json", many + "]").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["relation_residual"].is_null());
  EXPECT_NE(j["relation_note"].get<std::string>().find("cannot be evaluated in double precision"), std::string::npos);
  EXPECT_LT(r.err.size(), 200u);
  // Oversized: refused by its size, before a parse that would hold ~50 times as much.
  std::string huge(9u << 20, ' ');
  huge[0] = '[';
  huge.back() = ']';
  r = test::run_cli({"group", write(dir, "huge.json", huge).string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a group file is at most 8 MB"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace erlangen
