// `erlangen group FILE.json`: completes a published Fuchsian group (the paper's (e^{iθ}, z0) form)
// with its SU(1,1) and Klein matrices, traces, translation lengths and the canonical relation's
// residual. Schema: docs/group.md; the reading and the completion are the library's (io/group_json.hpp).
#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/io/group_json.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace erlangen::cli {

Action add_group_command(CLI::App& app, const GlobalOptions& global) {
  auto file = std::make_shared<std::string>();
  app.add_option("file", *file,
                 "JSON: {\"fuchsian_group\": [{\"name\", \"poincare\": {\"rotation\", \"z0\"}}, ...]} or the bare list")
      ->required();
  return [file, &global]() {
    const PaperGroup group = read_paper_group(*file);
    print_warnings(group.warnings, global);
    std::cout << completed_group_json(group, *file).dump(2) << "\n";
    return 0;
  };
}

}  // namespace erlangen::cli
