// When a loop over mesh elements is worth an OpenMP team.
#pragma once

#include <cstdint>

namespace erlangen {

// Below this many items (faces, edges) a loop of the flow runs serially: its work (~0.1 us an
// item) is then shorter than starting and joining a team, and libgomp's waiting threads spin
// between the flow's thousands of small regions. On a loaded machine that spinning starves
// everything else: cow.off's map to the sphere (5.5k faces, thousands of line-search
// evaluations) took 50 s wall, 8.1 s user, against 4.5 s and 0.5 s with OMP_WAIT_POLICY=passive
// (load ~12 on 2 cores, BENCHMARKS.md, genus 0).
inline constexpr std::int32_t kMinParallelItems = 20000;

}  // namespace erlangen
