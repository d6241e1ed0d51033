#!/usr/bin/env bash
# End-to-end: the progress modes of `tents pitch --mode` (issue 11). auto takes the paper's
# mode on an acute mesh and the box rule on any other; every mode's output certifies; a
# stalled front exits 1, leaves no output and names the stuck vertices with their times and
# allowed heights. Usage: cli_modes_test.sh TENTS_BINARY MESH_DATA_DIR
set -u
tents=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passes=$((passes + 1)); else
    echo "FAIL $name"
    failures=$((failures + 1))
  fi
}
field() {  # field REPORT KEY: the JSON value
  /usr/bin/python3 -c 'import json,sys; v=json.load(open(sys.argv[1])).get(sys.argv[2]); print(json.dumps(v))' "$1" "$2"
}

# Rows shifted by half a cell, each cell cut along the same diagonal, flattened: strongly
# obtuse (the paper's mode stalls on it).
/usr/bin/python3 - "$work/flat.off" <<'PY'
import sys
n = 8
pts = [((i + (0.5 if j % 2 else 0.0)) / n, j * 0.25 / n) for j in range(n + 1) for i in range(n + 1)]
tri = []
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i; b = a + 1; c = a + n + 1; d = c + 1
        tri += [(a, b, d), (a, d, c)]
with open(sys.argv[1], "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(pts), len(tri)))
    for x, y in pts: f.write("%r %r 0\n" % (x, y))
    for t in tri: f.write("3 %d %d %d\n" % t)
PY

# auto: box on the obtuse mesh, with its tent bound; paper on the acute hexagon.
"$tents" pitch "$work/flat.off" --until 1 --slope 1 -o "$work/auto.stm" --certify \
  --report "$work/auto.json" -q
check auto-exit [ $? -eq 0 ]
check auto-box [ "$(field "$work/auto.json" mode)" = '"box"' ]
check auto-certified [ "$(field "$work/auto.json" certified)" = true ]
check auto-bound /usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); sys.exit(0 if r["tents"] <= r["tent_bound"] else 1)' "$work/auto.json"
check auto-box-binds [ "$(field "$work/auto.json" apexes_below_rule_ceiling)" = 0 ]
"$tents" pitch "$data/hexagon.off" --until 1 --slope 1 -o "$work/hex.stm" --report "$work/hex.json" -q
check auto-paper [ "$(field "$work/hex.json" mode)" = '"paper"' ]
# An orientation-dependent cone can stall the paper's mode even on an acute mesh: auto boxes.
"$tents" pitch "$data/hexagon.off" --until 1 --field aniso:1,0.3,0.5 -o "$work/aniso.stm" \
  --certify --report "$work/aniso.json" -q
check auto-aniso-exit [ $? -eq 0 ]
check auto-aniso-box [ "$(field "$work/aniso.json" mode)" = '"box"' ]
check auto-aniso-reason [ "$(field "$work/aniso.json" auto_mode_reason)" = '"anisotropic cones"' ]

# Every mode certifies on the obtuse mesh, with a time-independent and a time-dependent field.
for mode in box hybrid erickson ngstents-edge ngstents-vol; do
  "$tents" pitch "$work/flat.off" --mode "$mode" --until 0.5 --slope 2 -o "$work/$mode.msh" \
    --certify --report "$work/$mode.json" -q
  check "$mode-exit" [ $? -eq 0 ]
  check "$mode-certified" [ "$(field "$work/$mode.json" certified)" = true ]
  check "$mode-named" [ "$(field "$work/$mode.json" mode)" = "\"$mode\"" ]
done
"$tents" pitch "$work/flat.off" --mode box --field pulse:1,1/2,10 --until 0.5 -o "$work/pulse.stm" \
  --certify -q
check box-pulse [ $? -eq 0 ]

# The paper's mode on the obtuse mesh stalls: exit 1, no output, the stuck vertices named.
"$tents" pitch "$work/flat.off" --mode paper --allow-non-acute --until 1 --slope 1 \
  -o "$work/stall.stm" 2>"$work/stall.err"
check stall-exit [ $? -eq 1 ]
check stall-no-output [ ! -e "$work/stall.stm" ]
check stall-message grep -q "got stuck before t = 1 in paper mode at base" "$work/stall.err"
check stall-details grep -qE "^  vertex [0-9]+ at t = [0-9.e-]+: the rule allows up to t = 1, causality up to t = [0-9.e-]+$" "$work/stall.err"

echo "cli modes: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
