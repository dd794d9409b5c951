// One function per subcommand: each adds its flags to the CLI11 app and maps them onto the
// library's options structs; the work itself is in the library.
#pragma once

#include <CLI/App.hpp>

#include <functional>
#include <stdexcept>

namespace erlangen::cli {

struct GlobalOptions {
  bool quiet = false;
};

// A command line that cannot be carried out as written (an option out of range): exit status 2.
// Exceptions of other types from the library are never reported as usage errors.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A subcommand's action; returns the process exit status.
using Action = std::function<int()>;

Action add_info_command(CLI::App& app, const GlobalOptions& global);
Action add_check_command(CLI::App& app, const GlobalOptions& global);
Action add_generate_command(CLI::App& app, const GlobalOptions& global);
Action add_flow_command(CLI::App& app, const GlobalOptions& global);
Action add_basis_command(CLI::App& app, const GlobalOptions& global);
Action add_group_command(CLI::App& app, const GlobalOptions& global);
Action add_structure_command(CLI::App& app, const GlobalOptions& global);

}  // namespace erlangen::cli
