#!/usr/bin/env bash
# The conformal-scheme table of BENCHMARKS.md (issue 7): every mesh of ../shared/data/meshes and
# the built-in surfaces at ~20k faces, flowed by each scheme; prints markdown rows.
#   bash bench/flow_table.sh [build-dir] [mesh-dir] > rows.md
# Env: TIMEOUT (s per run, default 300), SCHEMES (default: all three), GENUS0=0 to skip the
# genus-0 meshes, BUILTIN=0 to skip the built-in surfaces. `erlangen flow` has no genus-0 target (it refuses and points to `structure`), so
# a genus-0 mesh gets one row from `erlangen structure` instead (its map to the sphere, default
# flip policy: the fixed triangulation first, flips when that is blocked); its seconds are the
# spherical map's, its accuracy the laid-out cross ratios of structure.json's conformal_map.
# "user s" is the whole command's user CPU time (/usr/bin/time): on a shared machine it is the
# comparable number; "flow s" is the flow's own wall-clock time.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
meshes=${2:-/work/shared/data/meshes}
timeout_s=${TIMEOUT:-300}
schemes=${SCHEMES:-circle-packing vertex-scaling vertex-scaling-fixed}
genus0=${GENUS0:-1}
builtin=${BUILTIN:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for kind in torus "genus --genus 2" "genus --genus 3" pants annulus; do
  [ "$builtin" = 1 ] || break
  name=$(echo "$kind" | awk '{print $1 $3}')  # torus, genus2, genus3, ...
  "$build/erlangen" generate $kind --faces 20000 -o "$tmp/builtin_$name.obj" -q
done
echo "| mesh | faces | scheme | result | iterations | flow s | user s | flips | analyses | max log cross-ratio error (compared edges) | fit: clamped edges, max rel. length error |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for f in "$tmp"/builtin_*.obj "$meshes"/*.off "$meshes"/*.obj "$meshes"/*.ply; do
  [ -e "$f" ] || continue
  for scheme in $schemes; do
    out="$tmp/out"
    rm -rf "$out"
    /usr/bin/time -f "%U" -o "$tmp/user" timeout "$timeout_s" "$build/erlangen" flow "$f" -o "$out" --scheme "$scheme" \
      --component largest -q >/dev/null 2>"$tmp/err"
    code=$?
    python3 - "$f" "$scheme" "$out/metric.json" "$code" "$tmp/err" "$tmp/user" <<'PY'
import json, os, sys
path, scheme, metric, code, err, user = sys.argv[1:]
name = os.path.basename(path)
user = (open(user).read().split() or ["?"])[-1]
if not os.path.exists(metric):
    why = "timeout" if code == "124" else (open(err).read().strip().splitlines()[-1:] or ["error"])[0]
    print(f"| {name} | | {scheme} | {why} | | | {user} | | | | |")
    sys.exit()
j = json.load(open(metric))
if j["surface"]["genus"] == 0:
    sys.exit(3)  # the caller runs `structure` once for this mesh
result = "converged" if j["converged"] else f"{j['status']}: {j['reason']}"
result = result.replace("|", "/")
a = j.get("conformal_accuracy") or {}
acc = f"{a.get('max_log_cross_ratio_error', 0):.2e} ({a.get('compared_edges', 0)}/{a.get('interior_edges', 0)})"
fit = j.get("fit")
fit = f"{fit['clamped_edges']}, {fit['max_relative_length_error']:.3f}" if fit else "-"
print(f"| {name} | {j['surface']['faces']} | {scheme} | {result} | {j['iterations']} | {j['seconds']:.2f} | {user} | "
      f"{j.get('flips', 0)} | {j.get('symbolic_analyses', 0)} | {acc} | {fit} |")
PY
    [ $? -eq 3 ] || continue
    if [ "$genus0" != 1 ]; then
      echo "| $(basename "$f") | | structure (sphere) | genus 0: not run (GENUS0=0); \`erlangen flow\` has no genus-0 target | | | | | | | |"
      break
    fi
    rm -rf "$out"
    /usr/bin/time -f "%U" -o "$tmp/user" timeout "$timeout_s" "$build/erlangen" structure "$f" -o "$out" \
      --component largest -q >/dev/null 2>"$tmp/err"
    code=$?
    python3 - "$f" "$out/structure.json" "$code" "$tmp/err" "$tmp/user" <<'PY'
import json, os, sys
path, structure, code, err, user = sys.argv[1:]
name = os.path.basename(path)
user = (open(user).read().split() or ["?"])[-1]
scheme = "structure (sphere)"
if not os.path.exists(structure):
    why = "timeout" if code == "124" else (open(err).read().strip().splitlines()[-1:] or ["error"])[0]
    print(f"| {name} | | {scheme} | {why.replace('|', '/')} | | | {user} | | | | |")
    sys.exit()
j = json.load(open(structure))
fl, cm = j["flow"], j["conformal_map"]
result = ("converged" if fl["converged"] else f"{fl['status']}: {fl['reason']}").replace("|", "/")
result += f", {fl['scheme']} ({fl['flip_policy']})"
acc = f"{cm['max_log_cross_ratio_error']:.2e} ({cm['cross_ratio_edges']}/{cm['interior_edges']})"
print(f"| {name} | {j['topology']['faces']} | {scheme} | {result} | {fl['iterations']} | "
      f"{j['seconds']['spherical_map']:.2f} | {user} | {fl['flips']} | {fl['symbolic_analyses']} | {acc} | - |")
PY
    break  # one structure row per genus-0 mesh
  done
done
