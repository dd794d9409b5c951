#!/usr/bin/env bash
# The current table of BENCHMARKS.md (issue 21): the whole `structure` job per input against one
# CHOLMOD factorization of its Hessian's pattern, one process per input (peak memory its own).
#   bash bench/structure_table.sh [build-dir] [input ...]
# Inputs: mesh files or builtin:KIND:FACES[:GENUS]; default: every shared genus-0 mesh and the
# built-in sphere, torus and genus-2 surfaces at 100k and 1M faces.
# The CLI's set-up is applied: glibc malloc on transparent huge pages, one OpenBLAS thread.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
meshes=${MESHES:-../shared/data/meshes}
inputs=("$@")
if [ ${#inputs[@]} -eq 0 ]; then
  for m in spot.obj cow.off cheburashka.off max_planck.off bunny_closed.obj gargoyle.obj falcon_statue.obj \
           horse.ply nefertiti.obj venus.off armadillo.obj igea.off; do
    [ -e "$meshes/$m" ] && inputs+=("$meshes/$m")
  done
  for f in 100000 1000000; do inputs+=("builtin:sphere:$f" "builtin:torus:$f" "builtin:genus:$f:2"); done
fi
echo "| input | faces (closed) | genus | factorization | job | job / factorization | load | stages s (× factorization) | peak |"
echo "|---|---:|---:|---:|---:|---:|---:|---|---:|"
for input in "${inputs[@]}"; do
  GLIBC_TUNABLES=glibc.malloc.hugetlb=1 OPENBLAS_NUM_THREADS=1 "$build/bench/bench_structure" "$input" ||
    echo "| $input | failed (exit $?) |"
done
