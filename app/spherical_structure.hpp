// erlangen structure for a surface of genus 0, or a disk through its double (paper §5.1): the
// conformal map onto the unit sphere, the real projective atlas of six cube charts, the figure and
// the sphere as OBJ (docs/structure.md, "Genus 0").
#pragma once

#include "cli_support.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <optional>

namespace erlangen::cli {

// `quad_precision`'s always: the quad path whatever the double layout's error (SphereQuadPrecision);
// `puncture_vertex`: the vertex of the file sent to the pole (none: the retry over candidates).
struct SphereFlags {
  bool always_quad = false;
  std::optional<long long> puncture_vertex;
};

// `input` is the surface as loaded (closed of genus 0, or with boundary and a genus-0 double);
// `seconds` holds the timings so far, `start` is when the command started. Returns the exit status.
int run_spherical_structure(const SurfaceWithMetric& input, const SurfaceInput& source, const FlowFlags& flags, const SphereFlags& sphere,
                            const std::filesystem::path& out, const GlobalOptions& global, nlohmann::json seconds,
                            std::chrono::steady_clock::time_point start);

}  // namespace erlangen::cli
