// When a loop over mesh elements is worth an OpenMP team.
#pragma once

#include <cstdint>

namespace erlangen {

// Below this many items (faces, edges) a loop of the flow runs serially: its work (~0.1 us an
// item) is then shorter than starting and joining a team, and libgomp's waiting threads spin
// between the flow's thousands of small regions. On a loaded machine that spinning starves
// everything else, most of all on a small mesh with many line-search evaluations (BENCHMARKS.md,
// genus 0).
inline constexpr std::int32_t kMinParallelItems = 20000;

}  // namespace erlangen
