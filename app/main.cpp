// erlangen: the command-line tool. Exit status 0 on success, 1 when the input cannot be used (with
// a one-line message naming the problem and where), 2 for usage errors (the command line only), 3
// for an internal error.
#include "commands.hpp"

#include "erlangen/core/error.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <new>

int main(int argc, char** argv) {
  // Large meshes allocate a few hundred MB of arrays that are touched once; on virtual machines
  // the first-touch page faults can cost as much as the work. glibc's malloc backs its large
  // chunks with transparent huge pages when GLIBC_TUNABLES asks for it, and a tunable is read at
  // start-up only: re-execute once with it set, unless the user set GLIBC_TUNABLES (or the
  // re-execution fails: then run as is). The same re-execution gives OpenBLAS (read at load time
  // too) one thread unless the user chose: its idle threads spin beside the OpenMP loops, and
  // CHOLMOD's supernodes on mesh Laplacians are small, so its threads gain little on a quiet
  // machine and lose much on a busy one.
  if (!std::getenv("GLIBC_TUNABLES") && !std::getenv("ERLANGEN_NO_REEXEC")) {
    ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
    const bool set_blas_threads = !std::getenv("OPENBLAS_NUM_THREADS");
    if (set_blas_threads) ::setenv("OPENBLAS_NUM_THREADS", "1", 1);
    ::execv("/proc/self/exe", argv);
    ::unsetenv("GLIBC_TUNABLES");
    if (set_blas_threads) ::unsetenv("OPENBLAS_NUM_THREADS");
  }
  using namespace erlangen;
  CLI::App app{"Erlangen: uniformization metrics, fundamental groups and geometric structures of surfaces"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "erlangen 0.1.0");
  cli::GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "Print no warnings or progress");

  std::map<CLI::App*, cli::Action> actions;
  auto add = [&](const char* name, const char* help, auto adder) {
    CLI::App* sub = app.add_subcommand(name, help);
    sub->add_flag("-q,--quiet", global.quiet, "Print no warnings or progress");
    actions[sub] = adder(*sub, global);
  };
  add("info", "Report counts, topology and quality of a mesh file", cli::add_info_command);
  add("check", "Validate a mesh as a surface the algorithms can use", cli::add_check_command);
  add("flow", "Compute the uniformization metric by discrete Ricci flow (metric.json, lengths.txt)",
      cli::add_flow_command);
  add("basis", "Compute a canonical fundamental-group basis (basis.json, loops.ply, fundamental_domain.obj)",
      cli::add_basis_command);
  add("group", "Complete a Fuchsian group given as (e^{i theta}, z0): SU(1,1), Klein matrices, relation",
      cli::add_group_command);
  add("structure", "The whole pipeline for any genus: metric, basis, domain, group or lattice, cover, atlas, figures",
      cli::add_structure_command);
  add("generate", "Write a built-in surface (sphere, torus, genus, disk, annulus, pants)", cli::add_generate_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "erlangen: usage error: " << e.what() << " (see erlangen --help)\n";
    return 2;
  }

  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const cli::UsageError& e) {
    std::cerr << "erlangen: usage error: " << e.what() << " (see erlangen --help)\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "erlangen: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "erlangen: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    // A bug, not the input's or the command line's fault.
    std::cerr << "erlangen: internal error: " << e.what() << " (please report it)\n";
    return 3;
  }
  return 2;
}
