// The three genus-specific pipelines behind surface_structure() and what they share: how a stage
// reports progress, times itself, warns, and fails. Internal to src/structure/.
#pragma once

#include "erlangen/structure/surface_structure.hpp"

#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace erlangen::detail {

// Thrown by a stage that cannot go on; surface_structure() turns it into the result's status.
struct StageFailure {
  Outcome outcome;
};
[[noreturn]] inline void fail(Status status, std::string reason) { throw StageFailure{{status, std::move(reason)}}; }
inline void require(const Outcome& outcome) {
  if (!outcome.ok()) throw StageFailure{outcome};
}

// A target as the messages write it: 1e-9, not 1e-09.
inline std::string target_text(double target) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0e", target);
  std::string t = text;
  for (const char* zero : {"e-0", "e+0"})
    if (const auto at = t.find(zero); at != std::string::npos) t.erase(at + 2, 1);
  return t;
}

// Progress, timings and warnings of one run.
class StageLog {
 public:
  StageLog(SurfaceStructure& result, const StructureOptions& options) : result_(result), options_(options) {}
  void stage(std::string_view name, double fraction = -1) const {
    if (options_.progress) options_.progress(name, fraction);
  }
  void add_seconds(const std::string& key, double seconds) const { result_.seconds[key] += seconds; }
  void warn(std::string warning) const { result_.warnings.push_back(std::move(warning)); }

 private:
  SurfaceStructure& result_;
  const StructureOptions& options_;
};

// Each fills result.geometry (and result.metric at genus >= 1) as it goes, so that a failure
// keeps what was computed. Genus >= 1 runs after uniformize_for_structure().
void spherical_structure(SurfaceStructure& result, const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                         std::span<const Vec3> positions, const StructureOptions& options);
void flat_structure(SurfaceStructure& result, const StructureOptions& options);
void hyperbolic_structure(SurfaceStructure& result, const StructureOptions& options);

// genus >= 1: the flow on the input (uniformize() doubles a surface with boundary), accepted when
// its metric is usable on the input or on the common refinement; sets result.metric and
// result.closed_positions.
void uniformize_for_structure(SurfaceStructure& result, const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                              std::span<const Vec3> positions, const StructureOptions& options);

}  // namespace erlangen::detail
