// group's JSON reader in process (io/group_json.hpp): what fuzz_group found, and the bounds every
// refusal keeps. The CLI's end-to-end runs are tests/app/group_command_test.cpp.
#include "erlangen/core/error.hpp"
#include "erlangen/io/group_json.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace erlangen {
namespace {

std::string refusal(const std::string& text, const std::string& source = "g.json") {
  try {
    paper_group_from_json(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool printable(const std::string& s) {
  return std::none_of(s.begin(), s.end(), [](char c) { return (unsigned char)c < 0x20 || c == 0x7f; });
}

// fuzz_group's finding: a DEL byte in an object key came back raw in nlohmann's "last read"
// quote (it escapes bytes below 0x20 only).
TEST(GroupJson, ControlBytesInTheInputAreNotEchoed) {
  const std::string path = (test::test_data_dir() / "bad" / "group_control_byte.json").string();
  try {
    read_paper_group(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": not valid JSON: [json.exception.parse_error.101] parse error at line 3, column 0", 0),
              0u)
        << message;
    EXPECT_TRUE(printable(message)) << message;
    EXPECT_LT(message.size(), path.size() + 320) << message;
  }
}

// A syntax error after a 100 KB token quotes the token's last 40 bytes only.
TEST(GroupJson, ALongTokenIsQuotedShort) {
  const std::string message = refusal("[\"" + std::string(100000, 'x') + "\x01\"]");
  EXPECT_EQ(message.rfind("g.json: not valid JSON: ", 0), 0u) << message;
  EXPECT_NE(message.find("last read: '..."), std::string::npos) << message;
  EXPECT_TRUE(printable(message)) << message;
  EXPECT_LT(message.size(), 330u) << message;
  // A short one is quoted whole (the number beyond double's range names itself).
  EXPECT_NE(refusal(R"([{"poincare": {"rotation": [1, 0], "z0": [1e400, 0]}}])").find("'1e400'"), std::string::npos);
}

// Every structural refusal names the JSON path (docs/group.md, docs/input-errors.md).
TEST(GroupJson, StructuralRefusalsNameThePath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"a": 1})", R"(g.json: (top level): expected a list or an object with "fuchsian_group")"},
      {R"({"fuchsian_group": 3})", "g.json: fuchsian_group: expected a list of generators"},
      {"[]", "g.json: (top level): no generators"},
      {"[3]", R"(g.json: [0]: expected an object with "poincare")"},
      {R"([{"name": 1, "poincare": {}}])", "g.json: [0].name: expected a string"},
      {"[{}]", R"(g.json: [0].poincare: missing: expected {"rotation": [cos, sin], "z0": [x, y]})"},
      {R"([{"poincare": {"z0": [0, 0]}}])", "g.json: [0].poincare.rotation: missing"},
      {R"([{"poincare": {"rotation": [1, 0]}}])", "g.json: [0].poincare.z0: missing"},
      {R"([{"poincare": {"rotation": [1, 0, 0], "z0": [0, 0]}}])",
       "g.json: [0].poincare.rotation: expected [x, y], two numbers"},
      {R"([{"poincare": {"rotation": [1, 0], "z0": [0.6, 0.8]}}])",
       "g.json: [0].poincare.z0: |z0| = 1.000000, must be < 1 (inside the disk)"},
      {R"([{"poincare": {"rotation": [1e-4, 0], "z0": [0, 0]}}])",
       "g.json: [0].poincare.rotation: |rotation| = 0.000100, must be e^{i theta} (unit length)"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(refusal(text), message) << text;
  EXPECT_EQ(refusal(std::string(kMaxGroupFileBytes + 1, ' ')),
            "g.json: the file holds 8388609 bytes; a group file is at most 8 MB (some 80,000 generators)");
}

// The reader's result completes without an exception, names kept, the relation only for a1, b1.
TEST(GroupJson, AcceptedGroupsComplete) {
  const PaperGroup group = paper_group_from_json(
      R"({"fuchsian_group": [{"name": "a1", "poincare": {"rotation": [0, 2], "z0": [0.5, 0]}},
                             {"name": "b1", "poincare": {"rotation": [1, 0], "z0": [0, 0.5]}}]})",
      "g.json");
  ASSERT_EQ(group.generators.size(), 2u);
  ASSERT_EQ(group.warnings.size(), 1u);
  EXPECT_EQ(group.warnings[0], "g.json: fuchsian_group[0].poincare.rotation: |rotation| = 2, renormalized to 1");
  const nlohmann::ordered_json doc = completed_group_json(group, "g.json");
  EXPECT_EQ(doc["fuchsian_group"][0]["name"], "a1");
  EXPECT_EQ(doc["relation"], "a1 b1 a1^-1 b1^-1");
  EXPECT_TRUE(doc["relation_residual"].is_number());
}

}  // namespace
}  // namespace erlangen
