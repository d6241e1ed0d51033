#!/usr/bin/env bash
# Issue 17, "one number, one cone": a field named with decimals that are not doubles means
# the same cone to pitch and to certify. For each case the mesh pitched with FIELD is
# certified three ways, each of which must say CERTIFIED (exit 0):
#   tents certify OUT FIELD       (the field option, read exactly)
#   tents certify OUT             (the cones stored in the file: the kernel's)
#   tents pitch ... --certify     (the file as written, re-read)
# and where the kernel can hold the cone exactly, the stored cones are that cone.
# Usage: cli_one_cone_test.sh TENTS_BINARY MESH_DIR
set -u
export TENTS_TESTS_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tents=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# An equilateral lattice of 2 x 6 x 6 triangles (acute), like the issue's lat.sm.
/usr/bin/python3 - "$work/lat.sm" <<'PY'
import sys
n = 6
h = "0.8660254037844386"  # about sqrt(3)/2: acute triangles
index, triangles = {}, []
lines = ["tents-space 1", "dimension 2", "vertices %d" % ((n + 1) * (n + 1))]
for j in range(n + 1):
    for i in range(n + 1):
        index[(i, j)] = len(index)
        lines.append("%r %r" % (i + 0.5 * j, j * float(h)))
for j in range(n):
    for i in range(n):
        a, b, c, d = index[(i, j)], index[(i + 1, j)], index[(i, j + 1)], index[(i + 1, j + 1)]
        triangles += [(a, b, c), (b, d, c)]
lines.append("simplices %d" % len(triangles))
lines += ["%d %d %d" % t for t in triangles]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY

# interval-10.sm with a slopes section of decimals that are not doubles, and the same
# slopes as a slope file.
slopes="0.1 0.3 0.7 0.1 1/3 0.9 0.3 0.11 0.7 0.3 0.1"
printf '%s\n' $slopes >"$work/decimal.slopes"
{
  cat "$data/interval-10.sm"
  echo "slopes 11"
  printf '%s\n' $slopes
} >"$work/interval-slopes.sm"

# The cone of every vertex as the file stores it, slope / speed as an exact fraction, one
# line per vertex (.stm, .msh and .vtu as tents writes them).
stored_cones() {  # FILE
  /usr/bin/python3 - "$1" <<'PY'
import os, re, sys
from fractions import Fraction
sys.path.insert(0, os.environ["TENTS_TESTS_DIR"])
from tents_numbers import num, vtu_rows
path = sys.argv[1]
text = open(path).read()
lines = text.splitlines()
def rows(start, count, skip):
    return [num(l.split()[1 if skip else 0]) for l in lines[start:start + count]]
def stm(name):
    for i, l in enumerate(lines):
        w = l.split()
        if len(w) == 2 and w[0] == name:
            return rows(i + 1, int(w[1]), False)
def msh(name):
    for i, l in enumerate(lines):
        if l == "$NodeData" and lines[i + 2] == '"%s"' % name:
            return rows(i + 9, int(lines[i + 8]), True)
def vtu(name):
    r = vtu_rows(text, name)
    return None if r is None else [row[0] for row in r]
if path.endswith(".stm"):
    slopes, speeds = stm("slopes"), None
elif path.endswith(".msh"):
    slopes, speeds = msh("slope"), msh("speed")
else:
    slopes, speeds = vtu("slope"), vtu("speed")
for i, s in enumerate(slopes):
    print(s / (speeds[i] if speeds else 1))
PY
}

# NAME MESH UNTIL "EXTS" [--certify-with OPTION VALUE] FIELD...: the three ways, for each
# output extension. The field certify is given defaults to pitch's own.
three_ways() {
  local name=$1 mesh=$2 until=$3 exts=$4
  shift 4
  local certify_field=()
  if [ "${1:-}" = --certify-with ]; then  # certify with OPTION VALUE instead of FIELD
    certify_field=("$2" "$3")
    shift 3
  else
    certify_field=("$@")
  fi
  for ext in $exts; do
    local out="$work/$name.$ext" code=0
    "$tents" pitch "$mesh" --until "$until" "$@" -o "$out" --quiet 2>"$work/err" || code=$?
    if [ "$code" -ne 0 ]; then
      fail "$name.$ext: pitch exit $code: $(head -1 "$work/err")"; continue
    fi
    code=0
    "$tents" certify "$out" "${certify_field[@]}" >"$work/verdict" 2>&1 || code=$?
    if [ "$code" -eq 0 ] && [ "$(head -1 "$work/verdict")" = CERTIFIED ]; then
      pass
    else
      fail "$name.$ext: certify with ${certify_field[*]}: exit $code, $(head -1 "$work/verdict")"
    fi
    code=0
    "$tents" certify "$out" >"$work/verdict" 2>&1 || code=$?
    if [ "$code" -eq 0 ] && [ "$(head -1 "$work/verdict")" = CERTIFIED ]; then
      pass
    else
      fail "$name.$ext: certify with the stored cones: exit $code, $(head -1 "$work/verdict")"
    fi
    code=0
    "$tents" pitch "$mesh" --until "$until" "$@" -o "$work/$name.again.$ext" --certify --quiet \
      --report "$work/$name.$ext.json" 2>"$work/err" || code=$?
    if [ "$code" -eq 0 ] && grep -q '"certified": true' "$work/$name.$ext.json"; then
      pass
    else
      fail "$name.$ext: pitch --certify: exit $code, $(head -1 "$work/err")"
    fi
    # The same field, the same cones, whether or not pitch certifies.
    if cmp -s "$out" "$work/$name.again.$ext"; then
      pass
    else
      fail "$name.$ext: pitch wrote different meshes with and without --certify"
    fi
  done
}

# NAME FILE EXPECTED: every stored cone (slope / speed) is EXPECTED, exactly.
stored_cone_is() {
  local got
  got=$(stored_cones "$2" | sort -u)
  if [ "$got" = "$3" ]; then pass; else fail "$1: stored cones '$got', expected '$3'"; fi
}

lat=$work/lat.sm
interval=$data/interval-10.sm
strip=$data/strip-equilateral.sm
star=$data/icosahedron-star.sm

# --slope 0.1: the issue's lattice (pitch read 0.1 as the double above 1/10: k = 42, a cycle).
three_ways slope-tenth "$lat" 1 "stm msh vtu" --slope 0.1
for ext in stm msh vtu; do stored_cone_is "slope-tenth.$ext" "$work/slope-tenth.$ext" 1/10; done
three_ways slope-tenth-1d "$interval" 1 "stm msh" --slope 0.1
three_ways slope-tenth-3d "$star" 1 "stm" --slope 0.1
stored_cone_is slope-tenth-3d "$work/slope-tenth-3d.stm" 1/10
# --wave-speed 0.3: the slope 10/3, speed 3 and slope 10 to the kernel.
three_ways wave-speed-0.3 "$strip" 3 "stm msh vtu" --wave-speed 0.3
for ext in stm msh vtu; do stored_cone_is "wave-speed-0.3.$ext" "$work/wave-speed-0.3.$ext" 10/3; done
three_ways wave-speed-0.3-lattice "$lat" 1 "stm" --wave-speed 0.3
# Slopes at the ends of the double range: not doubles, rounded down.
three_ways slope-1e300 "$lat" 3e300 "stm msh" --slope 1e300
three_ways slope-1e-300 "$interval" 3e-300 "stm vtu" --slope 1e-300
# A slope file, and a mesh's slopes section, of decimals that are not doubles.
# certify's --slope-file has one slope per space-time vertex: each vertex gets the decimal
# of the space vertex below it (the writers add vertices in the same order in every format).
"$tents" pitch "$interval" --until 1 --slope-file "$work/decimal.slopes" -o "$work/order.stm" \
  --quiet || fail "slope-file: pitch"
/usr/bin/python3 - "$interval" "$work/order.stm" "$work/spacetime.slopes" $slopes <<'PY'
import os, sys
from fractions import Fraction
sys.path.insert(0, os.environ["TENTS_TESTS_DIR"])
from tents_numbers import num
space, spacetime, out, slopes = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def block(path, name):
    lines = open(path).read().splitlines()
    for i, l in enumerate(lines):
        w = l.split()
        if len(w) == 2 and w[0] == name:
            return lines[i + 1:i + 1 + int(w[1])]
# The kernel's space coordinates: the doubles nearest the file's decimals.
below = {Fraction(float(l.split()[0])): slopes[i] for i, l in enumerate(block(space, "vertices"))}
open(out, "w").write("".join(below[num(l.split()[0])] + "\n"
                             for l in block(spacetime, "vertices")))
PY
three_ways slope-file "$interval" 1 "stm msh vtu" \
  --certify-with --slope-file "$work/spacetime.slopes" --slope-file "$work/decimal.slopes"
three_ways slopes-section "$work/interval-slopes.sm" 1 "stm msh" \
  --certify-with --slope-file "$work/spacetime.slopes"
expected=$(/usr/bin/python3 -c "from fractions import Fraction as F; print('\n'.join(sorted({str(F(s)) for s in '$slopes'.split()})))")
stored_cone_is slopes-section "$work/slopes-section.stm" "$(printf '%s\n' "$expected" | sort -u)"
# layered: S1 + (S2 - S1) s^2 (3 - 2s) exactly. With S2 = 1e-16 doubles gave 1.11e-16 on
# the right (a wider cone); with 1e-17 they gave 0 ("slope 0", refused).
three_ways layered-1e-16 "$interval" 1e-15 "stm msh" --field layered:1,1e-16,0.3,0.1
if stored_cones "$work/layered-1e-16.stm" | /usr/bin/python3 -c '
import sys
from fractions import Fraction as F
cones = [F(l) for l in sys.stdin]
smallest = min(cones)
assert smallest <= F(1, 10**16) and smallest > F(1, 10**16) * (1 - F(1, 2**51)), smallest
'; then pass; else fail "layered-1e-16: the right side is not 1e-16 or just below"; fi
three_ways layered-1e-17 "$interval" 1e-16 "stm vtu" --field layered:1,1e-17,0.3,0.1
# aniso with a thin cone: M formed in doubles was not positive definite; exactly it is.
three_ways aniso-thin "$lat" 1e-8 "stm msh vtu" --field aniso:1,1e-9,0.7
three_ways aniso-tenth "$strip" 0.5 "stm msh" --field aniso:0.1,0.5,0.3
# Time-dependent and transcendental fields: the kernel's cone is the certifier's bound.
three_ways pulse "$interval" 2 "stm msh vtu" --field pulse:1,0.9,20
three_ways pulse-2d "$strip" 1 "stm" --field pulse:1,0.9,20
three_ways sine "$lat" 1 "stm msh vtu" --field sine:0.8,0.3,1
three_ways sine-1d "$interval" 1 "stm" --field sine:0.3,0.7,1.1

# A slope below the smallest positive double is refused up front (exit 2), naming the
# option; pitch writes nothing.
refused() {  # NAME OPTION VALUE
  local code=0
  "$tents" pitch "$lat" --until 1 "$2" "$3" -o "$work/refused.stm" --quiet 2>"$work/err" || code=$?
  if [ "$code" -eq 2 ] && grep -q "^error: $2" "$work/err" &&
     grep -q "smallest positive double" "$work/err" && [ ! -e "$work/refused.stm" ]; then
    pass
  else
    fail "$1: exit $code, $(head -1 "$work/err")"
  fi
}
refused slope-1e-330 --slope 1e-330
refused wave-speed-1e330 --wave-speed 1e330

echo "cli-one-cone: $passes passed, $failures failed"
[ "$failures" -eq 0 ] && [ "$passes" -gt 0 ]
