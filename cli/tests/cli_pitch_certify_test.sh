#!/usr/bin/env bash
# End-to-end: the kernel's output for 1D, 2D and 3D x TIME certifies, with k equal to the
# largest star and the exact volume equal to the domain measure times the slab height; and
# the certificate of the written file, read back exactly, agrees with the in-process one.
# Usage: cli_pitch_certify_test.sh TENTS_BINARY MESH_DIR
set -u
tents=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

check() {  # NAME MESH UNTIL FIELD... : pitch, certify in process and from the file, compare
  local name=$1 mesh=$2 until=$3
  shift 3
  for ext in stm msh vtu; do
    if [ "$ext" != stm ] && [ "$name" = 3d ]; then continue; fi
    if ! "$tents" pitch "$data/$mesh" --until "$until" "$@" -o "$work/$name.$ext" \
         --report "$work/$name.$ext.json" --certify --quiet; then
      echo "FAIL $name.$ext: pitch --certify failed"; failures=$((failures + 1)); continue
    fi
    /usr/bin/python3 - "$work/$name.$ext.json" <<'PY' || { echo "FAIL $name.$ext: report"; failures=$((failures + 1)); continue; }
import json, sys
from fractions import Fraction
r = json.load(open(sys.argv[1]))
c = r["certificate"]
assert r["certified"] is True, r
assert c["k"] == r["largest_star"], (c["k"], r["largest_star"])
assert c["groups"] == r["tents"], (c["groups"], r["tents"])
assert Fraction(c["total_volume"]) == Fraction(r["space_measure"]) * Fraction(r["until"]), c
PY
    passes=$((passes + 1))
  done
  # The .stm file alone (its stored exact slopes) certifies with the same k and volume.
  local measure
  measure=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['space_measure'])" "$work/$name.stm.json")
  if "$tents" certify "$work/$name.stm" --quiet --k "$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['largest_star'])" "$work/$name.stm.json")" \
       --domain-volume "$measure"; then
    passes=$((passes + 1))
  else
    echo "FAIL $name: certify of the .stm file"; failures=$((failures + 1))
  fi
}

check 1d interval-10.sm 1 --slope 1
check 1d-ramp interval-10.sm 1 --field ramp:1.5,-1
check 2d strip-equilateral.sm 1 --wave-speed 2
check 2d-sine strip-equilateral.sm 1 --field sine:0.8,0.3,1
check 2d-aniso strip-equilateral.sm 1 --field aniso:1,0.5,0.3
check 3d icosahedron-star.sm 2 --slope 1

echo "cli-certify: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
