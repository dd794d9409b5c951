// Helpers shared by the tests: where the data lives and how to run the CLI.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace erlangen::test {

// tests/data in the source tree.
std::filesystem::path test_data_dir();

// ../shared/data/meshes beside the checkout, or an empty path when it is absent (tests that need
// it call GTEST_SKIP()).
std::filesystem::path shared_mesh_dir();

// A fresh, empty temporary directory for one test.
std::filesystem::path temp_dir(const std::string& name);

// The bytes of the file at `p` ("" when it cannot be read).
std::string slurp(const std::filesystem::path& p);

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs build/erlangen with the given arguments (no shell quoting needed).
CliResult run_cli(const std::vector<std::string>& args);

// Writes the edge lengths of the mesh file `mesh` (from its positions, read as the CLI reads
// them) to `lengths` in the `--lengths` format: the same metric given intrinsically.
void write_lengths_of_mesh(const std::filesystem::path& mesh, const std::filesystem::path& lengths);

}  // namespace erlangen::test
