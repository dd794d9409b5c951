// `erlangen structure` for genus 1 (paper §5.2): the flat structure of a torus, or of the double
// of an annulus. structure_command.cpp dispatches here once it knows the genus.
#pragma once

#include "cli_support.hpp"
#include "commands.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace erlangen::cli {

struct FlatStructureRequest {
  std::optional<long long> base_vertex;
  std::string output;             // folder
  nlohmann::json seconds;         // stages timed so far (load)
  bool always_quad = false;       // --quad-precision always: polish and lay out in quad whatever the double error
};

// Writes OUT/structure.json (docs/structure.md, genus 1) and the figures; returns the exit status.
int run_flat_structure(const SurfaceWithMetric& input, const FlowFlags& flow, const FlatStructureRequest& request,
                       const GlobalOptions& global);

}  // namespace erlangen::cli
