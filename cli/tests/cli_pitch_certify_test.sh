#!/usr/bin/env bash
# End-to-end: the kernel's output for 1D, 2D and 3D x TIME certifies, with k equal to the
# largest star and the exact volume equal to the domain measure times the slab height; every
# output format stores each vertex's cone exactly (slopes read back equal the kernel's
# doubles), so `tents certify OUT` with the stored cones agrees with `pitch --certify`.
# Then `tents certify` alone: --numbers double rounds like strtod (subnormal ties), welding
# is on for every format, and outputs written through a symbolic link keep the link.
# Usage: cli_pitch_certify_test.sh TENTS_BINARY MESH_DIR
set -u
export TENTS_TESTS_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tents=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

check() {  # NAME MESH UNTIL FIELD... : pitch --certify, then certify the file alone, compare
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
    # The file alone, with the cones it stores, certifies with the same figures.
    local k measure
    k=$(json_field "$work/$name.$ext.json" largest_star)
    measure=$(json_field "$work/$name.$ext.json" space_measure)
    if "$tents" certify "$work/$name.$ext" --quiet --k "$k" --domain-volume "$measure" \
         --report "$work/$name.$ext.certify.json" &&
       same_certificate "$work/$name.$ext.json" "$work/$name.$ext.certify.json"; then
      passes=$((passes + 1))
    else
      echo "FAIL $name.$ext: certify of the file with its stored cones"; failures=$((failures + 1))
    fi
  done
}

json_field() {  # FILE KEY
  /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"
}

same_certificate() {  # PITCH_REPORT CERTIFY_REPORT
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
from fractions import Fraction
p = json.load(open(sys.argv[1]))["certificate"]
c = json.load(open(sys.argv[2]))
assert c["certified"] is True and c["k_ok"] is True and c["volume_ok"] is True, c
assert (c["k"], c["groups"], c["levels"]) == (p["k"], p["groups"], p["levels"]), (c, p)
assert Fraction(c["total_volume"]["exact"]) == Fraction(p["total_volume"]), (c, p)
PY
}

# The cone of every vertex as the file stores it (slope / speed, and the metric when there
# is one), exactly, for .stm, .msh and .vtu as tents writes them.
stored_cones() {  # FILE -> one line per vertex: "SLOPE_FRACTION [METRIC_FRACTIONS...]"
  /usr/bin/python3 - "$1" <<'PY'
import os, re, sys
from fractions import Fraction
sys.path.insert(0, os.environ["TENTS_TESTS_DIR"])
from tents_numbers import num, vtu_rows
path = sys.argv[1]
text = open(path).read()
def section(lines, start, count, skip_tag):
    rows = []
    for line in lines[start:start + count]:
        parts = line.split()
        rows.append([num(x) for x in (parts[1:] if skip_tag else parts)])
    return rows
if path.endswith(".stm"):
    lines = text.splitlines()
    def block(name):
        for i, line in enumerate(lines):
            w = line.split()
            if len(w) == 2 and w[0] == name:
                return section(lines, i + 1, int(w[1]), False)
        return None
    slopes, speeds, metrics = block("slopes"), None, block("metrics")
elif path.endswith(".msh"):
    lines = text.splitlines()
    def block(name):
        for i, line in enumerate(lines):
            if line == "$NodeData" and lines[i + 2] == '"%s"' % name:
                count = int(lines[i + 8])
                return section(lines, i + 9, count, True)
        return None
    slopes, speeds, metrics = block("slope"), block("speed"), block("metric")
else:
    def block(name):
        return vtu_rows(text, name)
    slopes, speeds, metrics = block("slope"), block("speed"), block("metric")
for i, s in enumerate(slopes):
    cone = s[0] / (speeds[i][0] if speeds else 1)
    print(" ".join(str(x) for x in [cone] + (metrics[i] if metrics else [])))
PY
}

# Every vertex's stored cone equals the kernel's cone exactly: the given slope / speed.
check_stored_cones() {  # NAME EXPECTED_LINE FIELD...
  local name=$1 expected=$2
  shift 2
  for ext in stm msh vtu; do
    if ! "$tents" pitch "$data/strip-equilateral.sm" --until 0.5 "$@" -o "$work/$name.$ext" \
         --certify --quiet; then
      echo "FAIL $name.$ext: pitch --certify failed"; failures=$((failures + 1)); continue
    fi
    local got
    got=$(stored_cones "$work/$name.$ext" | sort -u)
    if [ "$got" = "$expected" ]; then
      passes=$((passes + 1))
    else
      echo "FAIL $name.$ext: stored cones '$got', expected '$expected'"; failures=$((failures + 1))
    fi
  done
}

check 1d interval-10.sm 1 --slope 1
check 1d-ramp interval-10.sm 1 --field ramp:1.5,-1
check 2d strip-equilateral.sm 1 --wave-speed 2
check 2d-sine strip-equilateral.sm 1 --field sine:0.8,0.3,1
check 2d-aniso strip-equilateral.sm 1 --field aniso:1,0.5,0.3
check 3d icosahedron-star.sm 2 --slope 1
check 2d-third strip-equilateral.sm 1 --wave-speed 3
check 1d-tenth interval-10.sm 1 --slope 0.1

# The stored cone of every vertex, exactly: 1/10 (the cone --slope 0.1 names: speed 10,
# slope 1); 1/3 (not a double: .msh and .vtu store slope 1 and speed 3); 1/2 (a double:
# slope 0.5).
check_stored_cones tenth "1/10" --slope 0.1
check_stored_cones third "1/3" --wave-speed 3
check_stored_cones half "1/2" --wave-speed 2
# Anisotropic cones: .msh and .vtu store the same slopes and metrics as the exact .stm.
for ext in stm msh vtu; do
  "$tents" pitch "$data/strip-equilateral.sm" --until 0.5 --field aniso:1,0.5,0.3 --quiet \
    -o "$work/aniso.$ext" || { echo "FAIL aniso.$ext: pitch failed"; failures=$((failures + 1)); }
  stored_cones "$work/aniso.$ext" >"$work/aniso.$ext.cones"
done
for ext in msh vtu; do
  if [ "$(wc -l <"$work/aniso.stm.cones")" -gt 0 ] && [ "$(awk '{print NF}' "$work/aniso.stm.cones" | sort -u)" = 4 ] &&
     cmp -s "$work/aniso.stm.cones" "$work/aniso.$ext.cones"; then
    passes=$((passes + 1))
  else
    echo "FAIL aniso.$ext: stored cones differ from the .stm file's"; failures=$((failures + 1))
  fi
done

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

# Welding is on by default for every format (here .stm): a soup of two triangles that repeat
# the points of their shared face is certified as the mesh it spells, with that face
# interior. `--weld auto` is the same as on; `--weld off` leaves the soup, whose two copies of
# the shared face are then a crack: NOT CERTIFIED (exit 1).
printf '%s\n' "tents-spacetime 1" "dimension 1" "vertices 6" "0 0" "1 0" "0.5 0.25" \
  "0 0" "0.5 0.25" "0 0.5" "simplices 2" "0 1 2" "3 4 5" >"$work/soup.stm"
weld_check() {  # EXPECTED_EXIT EXPECTED_WELDED EXPECTED_INTERIOR ARGS...
  local code=$1 welded=$2 interior=$3 status=0
  shift 3
  "$tents" certify "$work/soup.stm" --slope 1 --quiet --report "$work/soup.json" "$@" || status=$?
  if [ "$status" -eq "$code" ] &&
     grep -q "\"welded_points\": $welded," "$work/soup.json" &&
     grep -q "\"interior_faces\": $interior," "$work/soup.json"; then
    passes=$((passes + 1))
  else
    echo "FAIL weld $*: expected $welded welded points, $interior interior faces:"
    sed 's/^/    /' "$work/soup.json"; failures=$((failures + 1))
  fi
}
weld_check 0 2 1
weld_check 0 2 1 --weld auto
weld_check 0 2 1 --weld on
weld_check 1 0 0 --weld off
if grep -q '"cracked_faces": 1,' "$work/soup.json"; then
  passes=$((passes + 1))
else
  echo "FAIL weld off: the repeated face is not reported as a crack"; failures=$((failures + 1))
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

# Number styles and VTU encodings (formats.md): every one certifies; the styles spell the
# same doubles (the simplices and tents sections are identical); a bad style is exit 2.
for variant in "stm --numbers hex" "stm --numbers decimal" "msh --numbers hex" \
               "vtu --vtu-encoding ascii" "vtu --vtu-encoding ascii --numbers hex"; do
  set -- $variant
  ext=$1
  shift
  out="$work/style-$ext-$(echo "$*" | tr -c 'a-z' '_').$ext"
  if "$tents" pitch "$data/strip-equilateral.sm" --until 0.5 --wave-speed 3 -o "$out" "$@" \
       --quiet && "$tents" certify "$out" --quiet; then
    passes=$((passes + 1))
  else
    echo "FAIL $variant: pitch or certify failed"; failures=$((failures + 1))
  fi
done
if grep -q '0x1\.' "$work/style-stm-__numbers_hex_.stm" &&
   ! grep -q '0x' "$work/style-stm-__numbers_decimal_.stm" &&
   diff <(sed -n '/^simplices/,$p' "$work/style-stm-__numbers_hex_.stm") \
        <(sed -n '/^simplices/,$p' "$work/style-stm-__numbers_decimal_.stm") >/dev/null; then
  passes=$((passes + 1))
else
  echo "FAIL --numbers: hex and decimal .stm differ beyond the spelling of numbers"
  failures=$((failures + 1))
fi
for bad in "--numbers octal" "--vtu-encoding raw"; do
  set -- $bad
  "$tents" pitch "$data/strip-equilateral.sm" --until 0.5 --slope 1 -o "$work/bad.stm" "$@" \
    --quiet 2>"$work/bad.err"
  if [ $? -eq 2 ] && grep -q "^error: $1" "$work/bad.err" && [ ! -e "$work/bad.stm" ]; then
    passes=$((passes + 1))
  else
    echo "FAIL $bad: expected exit 2 and one error line"; failures=$((failures + 1))
  fi
done

echo "cli-certify: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
