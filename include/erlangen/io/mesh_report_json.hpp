// The `info --json` document (docs/info.md) of a MeshReport: what `erlangen info MESH --json`
// prints and what the Python module's info() returns.
#pragma once

#include "erlangen/topology/mesh_report.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace erlangen {

// `source` is the document's "source" (the path given, or a name for a mesh held in memory).
nlohmann::json mesh_report_json(const MeshReport& report, const std::string& source);

}  // namespace erlangen
