// The command line as a user meets it: the bad-input corpus, usage errors, and the outputs.
#include "../test_support.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace erlangen {
namespace {

struct CorpusEntry {
  std::string file;
  int exit_code = 1;
  std::string substring;
};

std::vector<CorpusEntry> read_manifest(const std::string& name) {
  std::ifstream in(test::test_data_dir() / "bad" / name);
  std::vector<CorpusEntry> entries;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    CorpusEntry e;
    std::string code;
    std::getline(fields, e.file, '\t');
    std::getline(fields, code, '\t');
    std::getline(fields, e.substring);
    e.exit_code = std::stoi(code);
    entries.push_back(e);
  }
  return entries;
}

int line_count(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

void expect_clean_failure(const test::CliResult& r, const CorpusEntry& e, const std::string& command) {
  SCOPED_TRACE(command + " " + e.file + "\nstderr: " + r.err);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(line_count(r.err), 1) << "errors are one line";
  EXPECT_NE(r.err.find("erlangen: error: "), std::string::npos);
  EXPECT_NE(r.err.find(e.substring), std::string::npos);
}

TEST(CliBadInput, ReadErrorsAreRefusedByEveryCommand) {
  const auto entries = read_manifest("expected.tsv");
  ASSERT_FALSE(entries.empty());
  for (const CorpusEntry& e : entries) {
    const std::string path = (test::test_data_dir() / "bad" / e.file).string();
    expect_clean_failure(test::run_cli({"check", path}), e, "check");
    expect_clean_failure(test::run_cli({"info", path}), e, "info");
    expect_clean_failure(test::run_cli({"info", "--json", path}), e, "info --json");
  }
}

TEST(CliBadInput, TopologyProblemsAreRefusedOrRepaired) {
  const auto entries = read_manifest("topology_expected.tsv");
  ASSERT_GE(entries.size(), 10u);
  for (const CorpusEntry& e : entries) {
    const std::string path = (test::test_data_dir() / "bad" / e.file).string();
    const test::CliResult check = test::run_cli({"check", path});
    if (e.exit_code == 0) {
      SCOPED_TRACE(e.file + "\nstderr: " + check.err);
      EXPECT_EQ(check.exit_code, 0);
      EXPECT_NE(check.err.find("erlangen: warning: "), std::string::npos);
      EXPECT_NE(check.err.find(e.substring), std::string::npos);
      EXPECT_NE(check.out.find(": ok: "), std::string::npos);
    } else {
      expect_clean_failure(check, e, "check");
    }
    // `info` describes these files instead of refusing them.
    const test::CliResult info = test::run_cli({"info", "--json", path});
    EXPECT_EQ(info.exit_code, 0) << e.file << ": " << info.err;
    EXPECT_TRUE(nlohmann::json::accept(info.out)) << e.file;
  }
}

TEST(CliBadInput, ComponentChoice) {
  const std::string path = (test::test_data_dir() / "bad" / "two_components.obj").string();
  const auto largest = test::run_cli({"check", "--component", "largest", path});
  EXPECT_EQ(largest.exit_code, 0) << largest.err;
  EXPECT_NE(largest.out.find("genus 0 with 0 boundary loops"), std::string::npos) << largest.out;
  const auto second = test::run_cli({"check", "--component", "1", path});
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.out.find("with 1 boundary loop "), std::string::npos) << second.out;
  const auto missing = test::run_cli({"check", "--component", "7", path});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("component 7 does not exist: the mesh has 2 components"), std::string::npos);
  const auto bad = test::run_cli({"check", "--component", "big", path});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err,
            "erlangen: usage error: --component: a component is a number (0 is the largest) or 'largest', not 'big' "
            "(see erlangen --help)\n");
}

TEST(CliUsage, UsageErrorsExitWithTwo) {
  EXPECT_EQ(test::run_cli({}).exit_code, 2);
  EXPECT_EQ(test::run_cli({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(test::run_cli({"info"}).exit_code, 2);
  EXPECT_EQ(test::run_cli({"info", "a.obj", "--no-such-flag"}).exit_code, 2);
  const auto kind = test::run_cli({"generate", "klein-bottle", "-o", "/tmp/x.obj"});
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_NE(kind.err.find("klein-bottle"), std::string::npos);
  EXPECT_EQ(test::run_cli({"generate", "genus", "--genus", "11", "-o", "/tmp/x.obj"}).exit_code, 2);
  // A value outside a generator's range names the option, not the output file (issue 20).
  const auto radius = test::run_cli({"generate", "torus", "--major-radius", "inf", "-o", "/tmp/x.obj"});
  EXPECT_EQ(radius.exit_code, 2);
  EXPECT_EQ(radius.err.rfind("erlangen: usage error: torus radii must satisfy 0 < minor_radius < major_radius", 0), 0u)
      << radius.err;
  EXPECT_EQ(std::count(radius.err.begin(), radius.err.end(), '\n'), 1) << radius.err;
  EXPECT_EQ(test::run_cli({"--help"}).exit_code, 0);
}

TEST(CliUsage, MissingFile) {
  const auto r = test::run_cli({"info", "/nonexistent/mesh.obj"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/mesh.obj: cannot open"), std::string::npos) << r.err;
}

TEST(CliGenerate, EveryKindIsAValidSurfaceWithTheRightTopology) {
  const auto dir = test::temp_dir("cli_generate");
  struct Case {
    std::string kind;
    int genus;
    int boundary_loops;
  };
  for (const Case& c : {Case{"sphere", 0, 0}, Case{"torus", 1, 0}, Case{"genus", 3, 0}, Case{"disk", 0, 1},
                        Case{"annulus", 0, 2}, Case{"pants", 0, 3}}) {
    const std::string path = (dir / (c.kind + ".ply")).string();
    std::vector<std::string> args = {"generate", c.kind, "--faces", "3000", "-o", path};
    if (c.kind == "genus") args.insert(args.end(), {"--genus", "3"});
    const auto gen = test::run_cli(args);
    ASSERT_EQ(gen.exit_code, 0) << c.kind << ": " << gen.err;
    const auto info = test::run_cli({"info", "--json", path});
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto j = nlohmann::json::parse(info.out);
    EXPECT_EQ(j["genus"], c.genus) << c.kind;
    EXPECT_EQ(j["boundary_loops"], c.boundary_loops) << c.kind;
    EXPECT_EQ(j["components"], 1);
    EXPECT_EQ(j["manifold"], true);
    EXPECT_EQ(j["orientable"], true);
    EXPECT_EQ(j["euler_characteristic"], 2 - 2 * c.genus - c.boundary_loops);
    for (const char* key : {"vertices", "edges", "faces", "components", "boundary_loops", "euler_characteristic",
                            "genus", "orientable", "manifold"})
      EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace erlangen
