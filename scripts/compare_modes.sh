#!/usr/bin/env bash
# Compares the progress modes of `tents pitch` (issue 11) on the meshes Gmsh makes from
# meshes/geo/*.geo and on the bundled meshes/data/*.{off,msh,sm}: every mode on every mesh,
# the paper's only where the mesh is acute (elsewhere `--mode paper` refuses it). Each run
# pitches to --until UNTIL with --slope SLOPE and --certify, one after the other (timings on
# an otherwise quiet machine mean something), and prints one Markdown table row per mesh x
# mode from its JSON report: tents per vertex per unit time, k, levels, wall seconds (the
# pitch, without the certificate), certified, the tent bound when the mode proves one. A run
# that fails gets a row saying how (stalled: exit 1; a rule not built yet; timed out).
# Usage: scripts/compare_modes.sh [TENTS_BINARY]    (default build/release/bin/tents)
# Environment: UNTIL (1), SLOPE (1), TIMEOUT seconds per run (600), GMSH (gmsh),
#              MODES (box hybrid erickson ngstents-edge ngstents-vol; paper is added
#              where the mesh is acute), KEEP=DIR to keep meshes, outputs and reports there.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
tents=${1:-$top/build/release/bin/tents}
gmsh=${GMSH:-gmsh}
until=${UNTIL:-1}
slope=${SLOPE:-1}
limit=${TIMEOUT:-600}
read -r -a modes <<<"${MODES:-box hybrid erickson ngstents-edge ngstents-vol}"
[ -x "$tents" ] || { echo "compare_modes: no tents binary at $tents (build release first)" >&2; exit 2; }
command -v "$gmsh" >/dev/null || { echo "compare_modes: gmsh not found (scripts/setup.sh)" >&2; exit 2; }
if [ -n "${KEEP:-}" ]; then
  work=$KEEP
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

# The meshes: NAME PATH, Gmsh's first (dimension from the .geo: a Volume makes it 3D).
meshes=()
for geo in "$top"/meshes/geo/*.geo; do
  name=$(basename "$geo" .geo)
  dim=2
  grep -Eq '^[[:space:]]*(Box|Sphere|Cylinder|Volume)[[:space:]]*\(' "$geo" && dim=3
  if ! HOME=$work "$gmsh" "-$dim" -format msh41 "$geo" -o "$work/$name.msh" >"$work/$name.gmsh.log" 2>&1; then
    echo "compare_modes: gmsh failed on $geo:" >&2
    tail -3 "$work/$name.gmsh.log" >&2
    exit 1
  fi
  meshes+=("$name.geo" "$work/$name.msh")
done
# An acute 3D mesh of a real domain (the paper's mode in 3D): a jittered A15 block.
if "$tents" generate a15 --cells 4,4,4 --jitter 1 -o "$work/a15.sm" -q; then
  meshes+=("a15 4x4x4 jittered" "$work/a15.sm")
fi
# The bundled meshes (strip-equilateral.msh is strip-equilateral.sm in Gmsh's format).
for file in "$top"/meshes/data/*.off "$top"/meshes/data/*.sm; do
  [ -e "$file" ] && meshes+=("$(basename "$file")" "$file")
done

# One run: prints "STATUS|DIM|VERTICES|TPVT|K|LEVELS|SECONDS|CERTIFIED|BOUND".
run() {  # PATH MODE TAG
  local path=$1 mode=$2 tag=$3 code=0
  timeout "$limit" "$tents" pitch "$path" --mode "$mode" --until "$until" --slope "$slope" \
    -o "$work/$tag.stm" --report "$work/$tag.json" --certify --quiet 2>"$work/$tag.err" || code=$?
  if [ "$code" -eq 0 ] || { [ "$code" -eq 1 ] && [ -s "$work/$tag.json" ]; }; then
    # Exit 1 with a report: pitched, but the certificate failed (the row says certified no).
    /usr/bin/python3 - "$work/$tag.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
bound = r.get("tent_bound")
print("|".join(str(x) for x in (
    "ok", r["dimension"], r["space_vertices"], "%.4g" % r["tents_per_vertex_per_unit_time"],
    r["k"], r["levels"], "%.3g" % r["wall_seconds"], "yes" if r.get("certified") else "NO",
    "-" if bound is None else "%.0f" % bound if float(bound).is_integer() else bound)))
PY
    return
  fi
  local why
  if [ "$code" -eq 124 ]; then
    why="timed out after ${limit} s"
  elif grep -q "not built yet" "$work/$tag.err"; then
    why="not built yet"
  elif [ "$code" -eq 1 ] && grep -q "got stuck" "$work/$tag.err"; then
    why="stalled (exit 1)"
  else
    why="exit $code: $(head -1 "$work/$tag.err" | cut -c1-80 | tr '|' '/')"
  fi
  echo "$why|||||||||"
}

# "DIM VERTICES" of a Gmsh 4.1 file (the vertices of its top-dimensional simplices), for the
# rows of a mesh on which no mode got through.
msh_size() {  # MSH
  /usr/bin/python3 - "$1" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
start = lines.index("$Elements") + 1
dims = {1: 1, 2: 2, 4: 3}
by_dim = {}
i = start + 1
for _ in range(int(lines[start].split()[0])):
    _, _, kind, count = map(int, lines[i].split())
    for row in lines[i + 1:i + 1 + count]:
        if kind in dims:
            by_dim.setdefault(dims[kind], set()).update(row.split()[1:])
    i += 1 + count
top = max(by_dim)
print(top, len(by_dim[top]))
PY
}

echo "Progress modes of \`tents pitch\`, --slope $slope --until $until, one run each, sequential."
echo
echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
echo "- load average at the start (other work on the machine slows the seconds): $(cut -d' ' -f1-3 /proc/loadavg)"
echo "- tents: $("$tents" --version 2>/dev/null | head -1), commit $(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown); $("$gmsh" --version 2>&1 | head -1 | sed 's/^/gmsh /')"
echo "- command: scripts/compare_modes.sh${*:+ $*} (UNTIL=$until SLOPE=$slope)"
echo "- tents/v/t: tents per vertex per unit time; seconds: the pitch's wall time (reading the"
echo "  mesh included, the certificate not); paper only on acute meshes."
echo
echo "| mesh | dim | vertices | mode | tents/v/t | k | levels | seconds | certified | tent bound |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for ((i = 0; i < ${#meshes[@]}; i += 2)); do
  name=${meshes[i]}
  path=${meshes[i + 1]}
  tag=$(echo "$name" | tr '.' '_')
  # Acute: `--mode paper` takes the mesh (1D meshes always); otherwise it refuses with exit 2.
  mesh_modes=("${modes[@]}")
  paper=$(run "$path" paper "$tag-paper")
  if ! grep -q "not acute\|non-acute" "$work/$tag-paper.err"; then mesh_modes=(paper "${modes[@]}"); fi
  rows=()
  dim="" vertices=""
  for mode in "${mesh_modes[@]}"; do
    if [ "$mode" = paper ]; then line=$paper; else line=$(run "$path" "$mode" "$tag-$mode"); fi
    IFS='|' read -r status d v rest <<<"$line"
    if [ "$status" = ok ]; then dim=$d vertices=$v; fi
    rows+=("$mode|$line")
  done
  if [ -z "$dim" ] && [ "${path##*.}" = msh ]; then read -r dim vertices < <(msh_size "$path"); fi
  for row in "${rows[@]}"; do
    IFS='|' read -r mode status d v tpvt k levels seconds certified bound <<<"$row"
    if [ "$status" = ok ]; then
      echo "| $name | $d | $v | $mode | $tpvt | $k | $levels | $seconds | $certified | $bound |"
    else
      echo "| $name | ${dim:-?} | ${vertices:-?} | $mode | $status | | | | | |"
    fi
  done
done
