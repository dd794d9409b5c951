// Every file of the bad-input corpus must be rejected by read_mesh with a one-line InputError
// that contains the manifest's substring (which includes the file:line location).
#include "erlangen/core/error.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace erlangen {
namespace {

struct ManifestEntry {
  std::string file;
  int exit_code = 0;
  std::string substring;
};

std::vector<ManifestEntry> read_manifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<ManifestEntry> entries;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto tab1 = line.find('\t');
    const auto tab2 = tab1 == std::string::npos ? std::string::npos : line.find('\t', tab1 + 1);
    if (tab2 == std::string::npos) {
      ADD_FAILURE() << "malformed manifest line: " << line;
      continue;
    }
    entries.push_back({line.substr(0, tab1), std::stoi(line.substr(tab1 + 1, tab2 - tab1 - 1)), line.substr(tab2 + 1)});
  }
  return entries;
}

TEST(BadInput, EveryManifestFileFailsWithItsMessage) {
  const auto dir = test::test_data_dir() / "bad";
  const auto entries = read_manifest(dir / "expected.tsv");
  ASSERT_GE(entries.size(), 19u);
  for (const ManifestEntry& e : entries) {
    SCOPED_TRACE(e.file);
    EXPECT_EQ(e.exit_code, 1);
    EXPECT_TRUE(std::filesystem::exists(dir / e.file));
    EXPECT_FALSE(e.substring.empty());
    try {
      read_mesh((dir / e.file).string());
      ADD_FAILURE() << e.file << " was read without an error";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(e.substring), std::string::npos) << "message: " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "message: " << message;
      EXPECT_LE(message.size(), 300u) << "message: " << message;  // names and tokens from the file are cut
    }
  }
}

}  // namespace
}  // namespace erlangen
