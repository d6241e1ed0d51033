#!/usr/bin/env bash
# End-to-end: the kernel's output for 1D, 2D and 3D x TIME certifies, with k equal to the
# largest star and the exact volume equal to the domain measure times the slab height; and
# the certificate of the written file, read back exactly, agrees with the in-process one.
# Then `tents certify` alone: --numbers double rounds like strtod (subnormal ties), and
# outputs written through a symbolic link keep the link.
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

# --numbers double rounds each number as strtod does, subnormals included. x = 3 * 2^-1075
# is a tie between 2^-1074 and 2^-1073 and goes to the even 2^-1073: then (0,0), (x,1),
# (2^-1072,2) are collinear and the triangle has zero volume. Read exactly it is not.
/usr/bin/python3 - "$work/tie.stm" <<'PY'
import sys
x = str(3 * 5**1075) + "e-1075"   # exactly 3 * 2^-1075
x2 = str(5**1072) + "e-1072"      # exactly 2^-1072
open(sys.argv[1], "w").write("tents-spacetime 1\ndimension 1\nvertices 3\n0 0\n%s 1\n%s 2\n"
                             "simplices 1\n0 1 2\n" % (x, x2))
PY
"$tents" certify "$work/tie.stm" --slope 1 --numbers double --report "$work/tie-double.json" >"$work/tie.out"
code=$?
if [ "$code" -eq 1 ] && grep -q '"zero_volume": 1' "$work/tie-double.json"; then
  passes=$((passes + 1))
else
  echo "FAIL subnormal tie: --numbers double gave exit $code:"; sed 's/^/    /' "$work/tie.out"
  failures=$((failures + 1))
fi
if "$tents" certify "$work/tie.stm" --slope 1 --quiet; then
  passes=$((passes + 1))
else
  echo "FAIL subnormal tie: read exactly, the triangle should certify"; failures=$((failures + 1))
fi

# Outputs written through a symbolic link: the link stays a link and the file it names
# (existing or not yet) gets the content. -o (each format), --report, --tents, --order.
mkdir -p "$work/real"
through_link() {  # NAME LINK TARGET (as the link names it)
  local name=$1 link=$2 target=$3 resolved=$3
  case $target in /*) ;; *) resolved="$(dirname "$link")/$target" ;; esac
  if [ -L "$link" ] && [ -s "$resolved" ] &&
     [ "$(readlink "$link")" = "$target" ] && ! ls "$work" "$work/real" | grep -q tents-tmp; then
    passes=$((passes + 1))
  else
    echo "FAIL symlink $name: $(ls -l "$link" 2>&1)"; failures=$((failures + 1))
  fi
}
for ext in stm msh vtu; do
  echo old >"$work/real/slab.$ext"
  ln -s "real/slab.$ext" "$work/link.$ext"  # an existing target
  ln -s "real/new-report-$ext.json" "$work/report-$ext.json"  # a target not there yet
  ln -s "real/tents-$ext.txt" "$work/tents-$ext.txt"
  "$tents" pitch "$data/interval-10.sm" --until 1 --slope 1 -o "$work/link.$ext" --quiet \
    --report "$work/report-$ext.json" --tents "$work/tents-$ext.txt" --certify ||
    { echo "FAIL symlink $ext: pitch failed"; failures=$((failures + 1)); }
  through_link "-o .$ext" "$work/link.$ext" "real/slab.$ext"
  through_link "--report ($ext)" "$work/report-$ext.json" "real/new-report-$ext.json"
  through_link "--tents ($ext)" "$work/tents-$ext.txt" "real/tents-$ext.txt"
  if ! grep -q "^old$" "$work/real/slab.$ext" && "$tents" certify "$work/link.$ext" --quiet; then
    passes=$((passes + 1))
  else
    echo "FAIL symlink $ext: the target does not hold the new mesh"; failures=$((failures + 1))
  fi
done
echo old >"$work/real/order.txt"
ln -s "$work/real/order.txt" "$work/order.txt"  # an absolute link
ln -s "real/certificate.json" "$work/certificate.json"
"$tents" certify "$work/link.stm" --quiet --order "$work/order.txt" --report "$work/certificate.json"
through_link "--order" "$work/order.txt" "$work/real/order.txt"
through_link "certify --report" "$work/certificate.json" "real/certificate.json"
if grep -q "^# simplex group level" "$work/real/order.txt"; then
  passes=$((passes + 1))
else
  echo "FAIL symlink --order: the target does not hold the order"; failures=$((failures + 1))
fi

echo "cli-certify: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
