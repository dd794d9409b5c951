#!/usr/bin/env bash
# The conformal-scheme table of BENCHMARKS.md (issue 7): every mesh of ../shared/data/meshes and
# the built-in surfaces at ~20k faces, flowed by each scheme; prints markdown rows.
#   bash bench/flow_table.sh [build-dir] [mesh-dir] > rows.md
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
meshes=${2:-/work/shared/data/meshes}
timeout_s=${TIMEOUT:-300}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for kind in torus "genus --genus 2" "genus --genus 3" pants annulus; do
  name=$(echo "$kind" | awk '{print $1 $3}')  # torus, genus2, genus3, ...
  "$build/erlangen" generate $kind --faces 20000 -o "$tmp/builtin_$name.obj" -q
done
echo "| mesh | faces | scheme | result | iterations | seconds | flips | analyses | max log cross-ratio error (compared edges) | fit: clamped edges, max rel. length error |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in "$tmp"/builtin_*.obj "$meshes"/*.off "$meshes"/*.obj "$meshes"/*.ply; do
  [ -e "$f" ] || continue
  for scheme in circle-packing vertex-scaling vertex-scaling-fixed; do
    out="$tmp/out"
    rm -rf "$out"
    timeout "$timeout_s" "$build/erlangen" flow "$f" -o "$out" --scheme "$scheme" --component largest -q \
      >/dev/null 2>"$tmp/err"
    code=$?
    python3 - "$f" "$scheme" "$out/metric.json" "$code" "$tmp/err" <<'PY'
import json, os, sys
path, scheme, metric, code, err = sys.argv[1:]
name = os.path.basename(path)
if not os.path.exists(metric):
    why = "timeout" if code == "124" else open(err).read().strip().splitlines()[-1:] or ["error"]
    print(f"| {name} | | {scheme} | {why if isinstance(why, str) else why[0]} | | | | | | |")
    sys.exit()
j = json.load(open(metric))
result = "converged" if j["converged"] else f"{j['status']}: {j['reason']}"
result = result.replace("|", "/")
a = j.get("conformal_accuracy") or {}
acc = f"{a.get('max_log_cross_ratio_error', 0):.2e} ({a.get('compared_edges', 0)}/{a.get('interior_edges', 0)})"
fit = j.get("fit")
fit = f"{fit['clamped_edges']}, {fit['max_relative_length_error']:.3f}" if fit else "-"
print(f"| {name} | {j['surface']['faces']} | {scheme} | {result} | {j['iterations']} | {j['seconds']:.2f} | "
      f"{j.get('flips', 0)} | {j.get('symbolic_analyses', 0)} | {acc} | {fit} |")
PY
  done
done
