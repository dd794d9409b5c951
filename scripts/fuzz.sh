#!/usr/bin/env bash
# The fuzz phase of `scripts/run.sh test` (fuzz/README.md): builds the libFuzzer targets with clang
# (build-fuzz/, only the library sources the readers need) and runs each for a fixed time, two at
# a time, from its seed corpus (fuzz/seeds/TARGET and the matching files of tests/data/bad/). Any
# finding fails: a crash, a sanitizer report (ASan, UBSan, a leak), an exception other than
# erlangen::Error, a refusal message that is not one bounded printable line, an input taking more
# than 10 s or 2 GB. Its input is kept in build-fuzz/findings/ and the command to reproduce it is
# printed.
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 35)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-35}
dir=build-fuzz
jobs=$(nproc 2>/dev/null || echo 2)
targets=(obj off ply_ascii ply_binary stl_ascii stl_binary lengths group)

start=$(date +%s)
mkdir -p "$dir"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DERLANGEN_FUZZ=ON \
  -DERLANGEN_BUILD_TESTS=OFF -DERLANGEN_BUILD_BENCHMARKS=OFF > "$dir.configure.log" 2>&1 ||
  { cat "$dir.configure.log"; exit 1; }
cmake --build "$dir" -j "$jobs" --target erlangen_fuzz
built=$(date +%s)

# Per target: the read-only seeds (fuzz/seeds/ and tests/data/bad/ by extension; the binary
# targets frame their input themselves, so the bad files' raw bytes are no seeds for them), and
# the corpus libFuzzer grows (kept between local runs).
declare -A bad_files=([obj]="*.obj" [off]="*.off" [ply_ascii]="*.ply" [stl_ascii]="*.stl" [group]="")
rm -rf "$dir/seeds" "$dir/findings"
mkdir -p "$dir/findings" "$dir/logs"
for t in "${targets[@]}"; do
  mkdir -p "$dir/seeds/$t" "$dir/corpus/$t"
  cp fuzz/seeds/"$t"/* "$dir/seeds/$t/"
  pattern=${bad_files[$t]:-}
  [ -n "$pattern" ] && cp tests/data/bad/$pattern "$dir/seeds/$t/"
done
cp tests/data/eight_group.json "$dir/seeds/group/"

# Inputs of at most 8 KB: the seeds are smaller still, and short inputs keep the executions per
# second high; the size classes (one triangle listed 30,000 times, a polygon with 30,000 corners)
# are tests/mesh/hostile_mesh_test.cpp's, and -timeout catches an input that is slow at 8 KB.
run_target() {  # run_target NAME: exit status 0 when the time ran out without a finding
  local t=$1
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -print_final_stats=1 -artifact_prefix="$dir/findings/$t-" "$dir/corpus/$t" "$dir/seeds/$t" \
    > "$dir/logs/$t.log" 2>&1
}

failed=()
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pids=()
  for t in "${targets[@]:i:2}"; do
    run_target "$t" &
    pids+=("$!:$t")
  done
  for p in "${pids[@]}"; do
    t=${p#*:}
    if wait "${p%%:*}"; then
      echo "fuzz_$t: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/logs/$t.log" | grep -o '[0-9]*$') inputs," \
           "$(grep -o 'cov: [0-9]*' "$dir/logs/$t.log" | tail -1), no finding"
    else
      failed+=("$t")
    fi
  done
done
echo "fuzz phase: build $((built - start)) s, runs $(($(date +%s) - built)) s (${seconds} s a target, two at a time)"

for t in "${failed[@]}"; do
  echo "fuzz_$t: FINDING (log $dir/logs/$t.log):"
  grep -E 'ERROR|fuzz finding|runtime error|SUMMARY|Test unit written' "$dir/logs/$t.log" | head -20
  for f in "$dir"/findings/"$t"-*; do
    [ -e "$f" ] && echo "  reproduce: $dir/fuzz/fuzz_$t $f"
  done
done
[ ${#failed[@]} -eq 0 ]
