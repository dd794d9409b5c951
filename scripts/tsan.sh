#!/usr/bin/env bash
# ThreadSanitizer over the code that runs threads (not part of `scripts/run.sh test`: a third
# instrumented build of the whole library; its last result is in BENCHMARKS.md "ThreadSanitizer").
#   bash scripts/tsan.sh [GTEST_FILTER]
# Threads in Erlangen: std::async beside the main thread (the figures beside atlas.json in
# render/structure_outputs.cpp and render/structure_figures.cpp, the universal cover and geodesic
# domain beside the atlas in structure/hyperbolic_structure.cpp, the holomorphic form beside the
# flat layout in structure/flat_structure.cpp) and OpenMP loops (flow/, structure/holomorphic_form.cpp;
# most only from core/parallel.hpp's kMinParallelItems items on, the others always). clang with
# LLVM's OpenMP runtime (libomp) and its Archer tool, which tells ThreadSanitizer about OpenMP's
# barriers and reductions: GCC's libgomp is not instrumented, so every parallel loop would be
# reported as a race. Needs clang, libclang-rt-14-dev and libomp-14-dev (Debian 12).
set -euo pipefail
cd "$(dirname "$0")/.."

dir=build-tsan
jobs=$(nproc 2>/dev/null || echo 2)
# The tests that start threads: every genus through the library and through the CLI (the figure
# thread), the flat structure's holomorphic form, and the loops without a size threshold.
filter=${1:-"SurfaceStructure.*:FlatStructure.GridTorus*:FlatStructure.TorusOfRevolution*:StructureCommand.GenusTwoPipeline:StructureCommand.FoldedStraighteningRunsOnTheCommonRefinement:StraightenedMetric.*:CommonRefinement.*:QuadFlatMetric.*:HolomorphicForm*"}

# clang finds no quadmath.h of its own (core/quad.hpp): GCC's, alone in a folder, since GCC's
# whole include folder holds intrinsics headers clang cannot read.
mkdir -p "$dir/quadmath"
ln -sf "$(gcc -print-file-name=include)/quadmath.h" "$(gcc -print-file-name=include)/quadmath_weak.h" "$dir/quadmath/"
flags="-fsanitize=thread -fno-omit-frame-pointer -isystem $PWD/$dir/quadmath"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread \
  -DERLANGEN_BUILD_BENCHMARKS=OFF > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
cmake --build "$dir" -j "$jobs" --target erlangen_cli erlangen_tests

archer=$(clang++ -print-file-name=libarcher.so)
[ -f "$archer" ] || archer=/usr/lib/llvm-14/lib/libarcher.so
# halt_on_error: the first race fails the run (exit 66), in the test runner and in the CLI it starts.
cd "$dir/tests"
OMP_TOOL_LIBRARIES=$archer OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=1 ERLANGEN_NO_REEXEC=1 \
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/../../tests/tsan.supp" \
  ./erlangen_tests --gtest_filter="$filter"
