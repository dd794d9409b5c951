#!/usr/bin/env bash
# Set-up and the two jobs of README.md, for a fresh Debian 12 machine.
#   bash scripts/run.sh demo   install what is missing, build, run the main job into out/
#   bash scripts/run.sh test   install what is missing, build, run the whole test suite (also
#                              under AddressSanitizer + UndefinedBehaviorSanitizer), then fuzz
#                              every reader for a fixed time (scripts/fuzz.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

job=${1:-demo}
jobs=$(nproc 2>/dev/null || echo 2)

# Debian packages the build needs; the README's dependency section says why each is here.
packages=(cmake g++ make pkg-config libeigen3-dev libsuitesparse-dev libopenblas-dev libcli11-dev
          nlohmann-json3-dev libcgal-dev libgmp-dev libmpfr-dev libcairo2-dev fonts-dejavu-core
          libgtest-dev libbenchmark-dev pybind11-dev python3-dev python3-numpy python3-pytest
          python3-distributed chromium nodejs clang libclang-rt-14-dev)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake args...]
  local dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" > "$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; exit 1; }
  cmake --build "$dir" -j "$jobs"
}

# Each phase's wall time, printed when it ends (CI's budget is in BENCHMARKS.md, "CI time").
phase_start=$(date +%s)
phase() {
  local now; now=$(date +%s)
  echo "run.sh: $1 took $((now - phase_start)) s" >&2
  phase_start=$now
}

install_missing
phase "set-up (packages)"
mkdir -p build

case "$job" in
  demo)
    build build -DERLANGEN_BUILD_TESTS=OFF -DERLANGEN_BUILD_BENCHMARKS=OFF
    mkdir -p out
    # The main job on the built-in default surface (genus 2): the whole pipeline.
    ./build/erlangen generate genus --genus 2 --faces 20000 -o out/genus2.obj
    ./build/erlangen info out/genus2.obj --json > out/info.json
    ./build/erlangen flow out/genus2.obj --compare -o out/flow
    ./build/erlangen structure out/genus2.obj -o out
    echo "wrote out/: genus2.obj, info.json, structure.json, viewer.html (open it in a browser), poincare.svg/.png, klein.svg/.png,"
    echo "            domain_poincare.obj, domain_klein.obj, flow/ (metric.json, lengths.txt, convergence.svg/.png)"
    ;;
  test)
    # Explicit: a tree first built by `demo` has the tests and benchmarks off in its cache.
    build build -DERLANGEN_BUILD_TESTS=ON -DERLANGEN_BUILD_BENCHMARKS=ON
    phase "release build"
    (cd build && ctest --output-on-failure -j "$jobs")
    phase "release tests"
    # The same suite under AddressSanitizer + UndefinedBehaviorSanitizer, at -O1 with line tables
    # (-g1: enough for the sanitizers' stack traces, and cheaper to compile and link than full
    # debug info of the Eigen and CGAL templates; this build is half of CI's time: BENCHMARKS.md
    # "CI time").
    mkdir -p build-sanitize
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DERLANGEN_SANITIZE=ON \
      -DERLANGEN_BUILD_BENCHMARKS=OFF -DERLANGEN_BUILD_PYTHON=OFF > build-sanitize.configure.log 2>&1 ||
      { cat build-sanitize.configure.log; exit 1; }
    cmake --build build-sanitize -j "$jobs"
    phase "sanitizer build"
    # Under the sanitizers: the unit and CLI tests, and of the real-mesh runs (each of which the
    # release build above ran) the representative subset labelled sanitize-subset (tests/CMakeLists.txt).
    (cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
      LSAN_OPTIONS="suppressions=$PWD/../tests/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --output-on-failure -j "$jobs" -L 'unit|cli|sanitize-subset')
    phase "sanitizer tests"
    # The Python module's suite (python/tests) on the module in build/python; the system
    # interpreter, whose NumPy, pytest and Dask are Debian's. pytest fails when it collects nothing.
    PYTHONPATH=build/python PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -m pytest -p no:cacheprovider -q python/tests
    phase "python tests"
    # libFuzzer on every reader (clang, ASan + UBSan), 35 s a target, two at a time: a finding fails
    # (scripts/fuzz.sh; the phase's time is in BENCHMARKS.md "Fuzzing in CI").
    bash scripts/fuzz.sh 35
    phase "fuzzing"
    ;;
  *)
    echo "usage: bash scripts/run.sh demo|test" >&2
    exit 2
    ;;
esac
