#!/usr/bin/env bash
# Issue 16, the measured claims of docs/paper-cases.md that are not a case:
#  - default_heuristic_per_dimension: `tents pitch` without --heuristic uses face-angle in
#    1D and 2D and lowest-apex in 3D (the report says which ran); an explicit --heuristic
#    still wins.
#  - section5_tents_per_vertex: on the uniform interval of 1,025 vertices (h = 1/1024,
#    slope 1, T = 1) the default pitches at most 512.5 tents per vertex per unit time, the
#    optimum 1 / (2 s h) = 512 plus the cap; lowest-node pitches 768.2 (it sweeps from
#    vertex 0 and then leapfrogs at two thirds of the optimum height).
#  - split_k_from_zigzag: with --split from a zigzag initial front (odd vertices at half
#    their spacing), the certifier finds k = 2 and the only tents left as a group of two are
#    capped at T with both neighbours already there (none on the start): 99.9% of the tents
#    are one group each on 257 vertices. From the flat start face-angle also leaves the
#    first tents coupled.
# Usage: section5_1d_test.sh TENTS_BINARY
set -u
tents=$1
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
gen="/usr/bin/python3 $here/../generate.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
check() {  # NAME PYTHON_CONDITION JSON
  if /usr/bin/python3 -c "import json, sys; j = json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$3"; then
    passes=$((passes + 1))
  else
    echo "FAIL $1: $2 ($(tr -d '\n' <"$3" | head -c 600))"
    failures=$((failures + 1))
  fi
}
pitch() {  # MESH REPORT ARGS...
  local mesh=$1 report=$2
  shift 2
  "$tents" pitch "$mesh" -o "$work/out.stm" --report "$report" -q "$@" ||
    { echo "FAIL: tents pitch $mesh $*"; failures=$((failures + 1)); }
}

# default_heuristic_per_dimension
$gen interval 1024 "$work/u1024.sm"
pitch "$work/u1024.sm" "$work/1d.json" --until 1 --slope 1
check default_1d 'j["heuristic"] == "face-angle"' "$work/1d.json"
pitch "$root/meshes/data/strip-equilateral.sm" "$work/2d.json" --until 1 --slope 1
check default_2d 'j["heuristic"] == "face-angle"' "$work/2d.json"
"$tents" generate a15 --cells 1,1,1 -o "$work/a15.sm" >/dev/null
pitch "$work/a15.sm" "$work/3d.json" --until 1 --slope 1
check default_3d 'j["heuristic"] == "lowest-apex"' "$work/3d.json"
pitch "$work/a15.sm" "$work/3d-explicit.json" --until 1 --slope 1 --heuristic face-angle
check explicit_3d 'j["heuristic"] == "face-angle"' "$work/3d-explicit.json"

# section5_tents_per_vertex
# At least 512 tents at each of the 1,025 vertices; the default adds one (the cap) at about
# half of them.
check section5_default '1025 * 512 <= j["tents"] <= 1025 * 512 + 513' "$work/1d.json"
pitch "$work/u1024.sm" "$work/1d-node.json" --until 1 --slope 1 --heuristic lowest-node
check section5_lowest_node 'j["heuristic"] == "lowest-node" and j["tents"] == 787456' "$work/1d-node.json"

# split_k_from_zigzag
$gen interval 256 "$work/z256.sm" --zigzag 1/2
"$tents" pitch "$work/z256.sm" --until 1 --slope 1 --split -o "$work/z.stm" --tents "$work/z.tents" \
  --report "$work/z.json" -q
"$tents" certify "$work/z.stm" --domain "$work/z256.sm" --t1 1 --k 2 --report "$work/zc.json" -q ||
  { echo "FAIL split_k_from_zigzag: not CERTIFIED"; failures=$((failures + 1)); }
check split_certified_k2 'j["certified"] and j["coverage_ok"] and j["k"] == 2' "$work/zc.json"
/usr/bin/python3 - "$work/z.stm" "$work/z.tents" "$work/coupled.json" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().split("\n")
pos = 0
points, simplices = [], []
while pos < len(lines):
    w = lines[pos].split()
    pos += 1
    if w and w[0] in ("vertices", "simplices"):
        rows = [r.split() for r in lines[pos:pos + int(w[1])]]
        pos += int(w[1])
        if w[0] == "vertices":
            points = [(float.fromhex(r[0]) if "x" in r[0] else float(r[0])) for r in rows]
        else:
            simplices = [[int(x) for x in r] for r in rows]
coupled, capped, tents = 0, 0, 0
for line in open(sys.argv[2]):
    w = line.split()
    tents += 1
    first, count = int(w[w.index("simplices") + 1]), int(w[w.index("simplices") + 2])
    if count != 2:
        continue
    # Not split: a triangle on the vertical edge over the base (two vertices at one x).
    if any(len({points[v] for v in simplices[k]}) == 2 for k in range(first, first + count)):
        coupled += 1
        capped += 1 if w[w.index("top") + 1] == "1" else 0
json.dump({"tents": tents, "coupled": coupled, "capped": capped}, open(sys.argv[3], "w"))
PY
check split_only_capped_coupled 'j["coupled"] == j["capped"] and j["coupled"] <= 127' "$work/coupled.json"
check split_share 'j["coupled"] / j["tents"] < 1e-3 * 4' "$work/coupled.json"

echo "$passes checks passed, $failures failed"
[ "$failures" -eq 0 ]
