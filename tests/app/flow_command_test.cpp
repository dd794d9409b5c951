// `erlangen flow` end to end: outputs, intrinsic input, double covers and clean failures.
#include "../test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace erlangen {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::map<std::pair<int, int>, double> read_lengths(const fs::path& p) {
  std::ifstream in(p);
  std::map<std::pair<int, int>, double> result;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    int i, j;
    double l;
    s >> i >> j >> l;
    result[{i, j}] = l;
  }
  return result;
}

fs::path generate(const fs::path& dir, const std::string& kind, const std::string& faces,
                  const std::string& genus = "") {
  const fs::path path = dir / (kind + genus + ".obj");
  std::vector<std::string> args = {"generate", kind, "--faces", faces, "-o", path.string(), "-q"};
  if (!genus.empty()) args.insert(args.end(), {"--genus", genus});
  EXPECT_EQ(test::run_cli(args).exit_code, 0);
  return path;
}

TEST(FlowCommand, HyperbolicMetricOfAGenusTwoSurface) {
  const fs::path dir = test::temp_dir("flow_genus2");
  const fs::path mesh = generate(dir, "genus", "1200", "2");
  const auto r = test::run_cli({"flow", mesh.string(), "-o", (dir / "out").string(), "--compare"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = read_json(dir / "out" / "metric.json");
  EXPECT_EQ(j["geometry"], "hyperbolic");
  EXPECT_EQ(j["scheme"], "vertex-scaling");  // the default (issue 7)
  EXPECT_EQ(j["method"], "newton");
  EXPECT_EQ(j["converged"], true);
  EXPECT_LE(j["max_curvature_error"].get<double>(), 1e-10 * 2 * std::numbers::pi);
  EXPECT_NEAR(j["total_area"].get<double>(), 4 * std::numbers::pi, 1e-7);
  EXPECT_EQ(j["double_cover"], nullptr);
  ASSERT_TRUE(j["history"].is_array());
  EXPECT_EQ(j["history"].size(), j["iterations"].get<std::size_t>() + 1);
  for (const char* key : {"iteration", "max_curvature_error", "energy", "step", "seconds"})
    EXPECT_TRUE(j["history"][0].contains(key)) << key;
  EXPECT_TRUE(j["comparison"].contains("newton"));
  EXPECT_TRUE(j["comparison"].contains("gradient"));
  for (const char* file : {"lengths.txt", "convergence.svg", "convergence.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  EXPECT_GT(read_lengths(dir / "out" / "lengths.txt").size(), 1700u);
}

TEST(FlowCommand, SchemesReportFlipsAnalysesAndConformalAccuracy) {
  const fs::path dir = test::temp_dir("flow_schemes");
  const fs::path mesh = generate(dir, "genus", "800", "2");
  std::map<std::string, nlohmann::json> runs;
  for (const std::string scheme : {"circle-packing", "vertex-scaling", "vertex-scaling-fixed"}) {
    const fs::path out = dir / scheme;
    const auto r = test::run_cli({"flow", mesh.string(), "-o", out.string(), "--scheme", scheme, "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    runs[scheme] = read_json(out / "metric.json");
    const auto& j = runs[scheme];
    EXPECT_EQ(j["scheme"], scheme);
    EXPECT_EQ(j["converged"], true);
    EXPECT_NEAR(j["total_area"].get<double>(), 4 * std::numbers::pi, 1e-7);
    EXPECT_EQ(j["conformal_accuracy"]["interior_edges"], j["surface"]["edges"]);
    // lengths.txt on the input's edges for every scheme: after flips the straightened ones.
    EXPECT_TRUE(fs::exists(out / "lengths.txt"));
    EXPECT_EQ(j["straightening"].is_null(), j["flips"].get<long>() == 0);
    if (j["flips"].get<long>() > 0) {
      EXPECT_TRUE(j["straightening"]["valid"].get<bool>()) << j["straightening"]["reason"];
      EXPECT_LT(j["straightening"]["max_curvature_error"].get<double>(), 1e-9);
    }
  }
  const auto& cp = runs["circle-packing"];
  const auto& vs = runs["vertex-scaling"];
  const auto& fixed = runs["vertex-scaling-fixed"];
  EXPECT_EQ(cp["flips"], 0);
  EXPECT_EQ(cp["symbolic_analyses"], 1);
  EXPECT_EQ(fixed["flips"], 0);
  EXPECT_EQ(fixed["symbolic_analyses"], 1);
  // Circle packing changes the cross ratios (its fit), vertex scaling keeps them to rounding.
  EXPECT_EQ(cp["conformal_accuracy"]["compared_edges"], cp["surface"]["edges"]);
  EXPECT_GT(cp["conformal_accuracy"]["max_log_cross_ratio_error"].get<double>(), 1e-3);
  EXPECT_EQ(fixed["conformal_accuracy"]["compared_edges"], fixed["surface"]["edges"]);
  EXPECT_LT(fixed["conformal_accuracy"]["max_log_cross_ratio_error"].get<double>(), 1e-10);
  EXPECT_GT(vs["conformal_accuracy"]["compared_edges"].get<long>(), 0);
  EXPECT_LT(vs["conformal_accuracy"]["max_log_cross_ratio_error"].get<double>(), 1e-10);
  EXPECT_GE(vs["symbolic_analyses"].get<int>(), 1);
}

TEST(FlowCommand, LengthsInputGivesTheSameMetricAsPositions) {
  const fs::path dir = test::temp_dir("flow_lengths");
  const fs::path mesh = generate(dir, "genus", "1500", "2");
  ASSERT_EQ(test::run_cli({"flow", mesh.string(), "-o", (dir / "a").string(), "-q"}).exit_code, 0);
  // The input's own Euclidean lengths, from the positions, in the --lengths format.
  {
    std::ifstream in(mesh);
    std::vector<std::array<double, 3>> p;
    std::map<std::pair<int, int>, double> lengths;
    std::string tag;
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream s(line);
      s >> tag;
      if (tag == "v") {
        std::array<double, 3> x;
        s >> x[0] >> x[1] >> x[2];
        p.push_back(x);
      } else if (tag == "f") {
        int f[3];
        s >> f[0] >> f[1] >> f[2];
        for (int k = 0; k < 3; ++k) {
          int a = f[k] - 1, b = f[(k + 1) % 3] - 1;
          if (a > b) std::swap(a, b);
          lengths[{a, b}] = std::hypot(p[a][0] - p[b][0], p[a][1] - p[b][1], p[a][2] - p[b][2]);
        }
      }
    }
    std::ofstream out(dir / "input_lengths.txt");
    out.precision(17);
    for (const auto& [e, l] : lengths) out << e.first << " " << e.second << " " << l << "\n";
  }
  const auto r = test::run_cli(
      {"flow", mesh.string(), "--lengths", (dir / "input_lengths.txt").string(), "-o", (dir / "b").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json(dir / "b" / "metric.json")["metric_source"], "lengths");
  const auto a = read_lengths(dir / "a" / "lengths.txt"), b = read_lengths(dir / "b" / "lengths.txt");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [e, l] : a) EXPECT_NEAR(b.at(e), l, 1e-9 * l);
}

TEST(FlowCommand, BadLengthsFilesAreRefusedWithTheirLine) {
  const fs::path dir = test::temp_dir("flow_bad_lengths");
  const fs::path mesh = dir / "tet.off";
  std::ofstream(mesh) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"0 1 1\n0 2 1\n0 3 1\n1 2 1\n1 3 1\n", "1 of 6 edges have no length"},  // only 5 lines
      {"0 1 1\n0 2 1\n0 3 1\n1 2 1\n1 3 1\n2 3 -1\n", "lengths.txt:6: the length of edge (2, 3) must be positive"},
      {"0 1 1\n0 2 1\n0 3 1\n1 2 1\n1 3 1\n2 3 x\n", "lengths.txt:6: bad length 'x'"},
      {"0 1 1\n0 1 1\n", "lengths.txt:2: edge (0, 1) is given twice (first at line 1)"},
      {"0 7 1\n", "lengths.txt:1: (0, 7) is not an edge of the mesh"},
      {"0 1 1\n0 2 1\n0 3 1\n1 2 5\n1 3 1\n2 3 1\n", "violate the triangle inequality"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "lengths.txt") << c.text;
    const auto r =
        test::run_cli({"flow", mesh.string(), "--lengths", (dir / "lengths.txt").string(), "-o", (dir / "o").string()});
    EXPECT_EQ(r.exit_code, 1) << c.text;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(FlowCommand, UnconvergedRunsFailAndWriteNoMetric) {
  const fs::path dir = test::temp_dir("flow_unconverged");
  const fs::path mesh = generate(dir, "genus", "1500", "2");
  const auto r = test::run_cli({"flow", mesh.string(), "--max-iterations", "1", "-o", (dir / "o").string(), "-q"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("did not converge (max_iterations)"), std::string::npos) << r.err;
  const auto j = read_json(dir / "o" / "metric.json");
  EXPECT_EQ(j["converged"], false);
  EXPECT_EQ(j["status"], "max_iterations");
  EXPECT_FALSE(fs::exists(dir / "o" / "lengths.txt"));
}

TEST(FlowCommand, AnOutputThatCannotBeWrittenIsAnError) {
  // metric.json in the way as a folder: the write fails, and the run says so and fails, rather
  // than exiting 0 without its document.
  const fs::path dir = test::temp_dir("flow_unwritable");
  const fs::path mesh = generate(dir, "torus", "1000");
  fs::create_directories(dir / "o" / "metric.json");
  const auto r = test::run_cli({"flow", mesh.string(), "-o", (dir / "o").string(), "-q"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find((dir / "o" / "metric.json").string() + ": cannot write (Is a directory)"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(FlowCommand, SurfacesWithBoundaryFlowThroughTheirDouble) {
  const fs::path dir = test::temp_dir("flow_double");
  struct Case {
    std::string kind, geometry;
    int genus;
  };
  for (const Case& c : {Case{"annulus", "euclidean", 1}, Case{"pants", "hyperbolic", 2}}) {
    SCOPED_TRACE(c.kind);
    const fs::path mesh = generate(dir, c.kind, "2000");
    const auto r = test::run_cli({"flow", mesh.string(), "-o", (dir / c.kind).string(), "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = read_json(dir / c.kind / "metric.json");
    EXPECT_EQ(j["geometry"], c.geometry);
    ASSERT_TRUE(j["double_cover"].is_object());
    EXPECT_EQ(j["double_cover"]["genus"], c.genus);
    // The double is mirror-symmetric and the original boundary is geodesic.
    EXPECT_LT(j["double_cover"]["mirror_symmetry_error"].get<double>(), 1e-9);
    EXPECT_LT(j["double_cover"]["boundary_geodesic_curvature"].get<double>(), 1e-8);
    if (c.geometry == "hyperbolic")
      EXPECT_NEAR(j["total_area"].get<double>(), 4 * std::numbers::pi * (c.genus - 1), 1e-7);
  }
}

TEST(FlowCommand, GenusZeroPointsToTheStructureCommand) {
  const fs::path dir = test::temp_dir("flow_sphere");
  const fs::path mesh = generate(dir, "sphere", "1000");
  const auto r = test::run_cli({"flow", mesh.string(), "-o", (dir / "o").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("genus 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("erlangen structure"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace erlangen
