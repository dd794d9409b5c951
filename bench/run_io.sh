#!/usr/bin/env bash
# Reproduces the IO rows of BENCHMARKS.md: read + validate a 1M-face OBJ and PLY.
#   bash bench/run_io.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
# As the CLI does for itself (app/main.cpp): transparent huge pages for malloc's large chunks.
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$build/bench/bench_io" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
tmp=$(mktemp -d)
"$build/erlangen" generate genus --genus 2 --faces 1000000 -o "$tmp/g2.obj" -q
"$build/erlangen" generate genus --genus 2 --faces 1000000 -o "$tmp/g2.ply" -q
for f in "$tmp/g2.obj" "$tmp/g2.ply"; do
  /usr/bin/time -f "erlangen check $(basename "$f"): %e s wall, %M KB peak resident" "$build/erlangen" check "$f" -q
done
rm -rf "$tmp"
