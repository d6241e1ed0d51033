#!/usr/bin/env bash
# Issue 16: `tents render` draws a 1D slab (one polygon per triangle, the non-causal
# interior edges dashed, as many as the certifier counts), a 2D slab (one line per edge),
# and a space mesh (non-acute elements marked); each SVG is well-formed with a viewBox,
# axes, a legend and a scale (check_svg.py). PNG goes through rsvg-convert, and without it
# is a clear error; bad input exits 2 with one `error:` line.
# Usage: cli_render_test.sh TENTS_BINARY MESH_DIR
set -u
tents=$1
data=$2
checker=$(dirname "$0")/check_svg.py
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
check() { if /usr/bin/python3 "$checker" "$@"; then pass; else fail "check_svg $1"; fi; }
# expect_error CODE WHAT COMMAND...: exit CODE and an `error:` line on stderr.
expect_error() {
  local code=$1 what=$2
  shift 2
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  if [ "$got" -eq "$code" ] && grep -q '^error: ' "$work/err.txt"; then
    pass
  else
    fail "$what: exit $got, stderr: $(head -c 300 "$work/err.txt")"
  fi
}
count_of() {  # count_of FILE.stm simplices|vertices
  awk -v key="$2" '$1 == key { print $2; exit }' "$1"
}
noncausal_of() {  # the certifier's count of non-causal interior faces
  "$tents" certify "$1" -q --report "$work/report.json" >/dev/null 2>&1
  /usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["noncausal_faces"])' \
    "$work/report.json"
}

# 1D: a polygon per triangle, dashed edges = the certifier's non-causal faces (> 0: the
# vertical edges inside each tent).
"$tents" pitch "$data/interval-10.sm" --until 1 --slope 1 -o "$work/one.stm" -q || fail "pitch 1D"
if "$tents" render "$work/one.stm" -o "$work/one.svg" -q; then pass; else fail "render 1D"; fi
simplices=$(count_of "$work/one.stm" simplices)
noncausal=$(noncausal_of "$work/one.stm")
check "$work/one.svg" "count('simplices', 'polygon') == $simplices" \
  "count('noncausal', 'line') == $noncausal" "$noncausal > 0" \
  "classes('colour-ramp') == 1 or count('legend', 'rect') >= 3" "'non-causal' in text()" \
  "'t (time)' in text() and 'x (space)' in text()"
for by in time tent group; do
  if "$tents" render "$work/one.stm" --color-by $by -o "$work/one-$by.svg" -q; then pass; else fail "render 1D --color-by $by"; fi
  check "$work/one-$by.svg" "count('simplices', 'polygon') == $simplices"
done
# The split tents (k = 1): every interior edge the certifier finds causal is drawn plain.
"$tents" pitch "$data/interval-10.sm" --until 1 --slope 1 --split -o "$work/split.stm" -q || fail "pitch --split"
"$tents" render "$work/split.stm" -o "$work/split.svg" -q || fail "render split"
check "$work/split.svg" "count('noncausal', 'line') == $(noncausal_of "$work/split.stm")"
# Too many triangles for --max-elements: every s-th level only, and the caption says so.
"$tents" render "$work/one.stm" --max-elements 40 -o "$work/few.svg" -q || fail "render --max-elements"
check "$work/few.svg" "0 < count('simplices', 'polygon') <= 40" "'drawn: every' in text()" \
  "0 < count('noncausal', 'line') < $noncausal"
# A .msh slab with the field given on the command line, as certify takes it.
"$tents" pitch "$data/interval-10.sm" --until 0.5 --wave-speed 2 -o "$work/one.msh" -q || fail "pitch .msh"
"$tents" render "$work/one.msh" --wave-speed 2 -o "$work/msh.svg" -q || fail "render .msh"
check "$work/msh.svg" "count('simplices', 'polygon') > 0" "count('noncausal', 'line') > 0"

# 2D: one line per distinct edge of the tetrahedra.
"$tents" pitch "$data/strip-equilateral.sm" --until 0.5 --slope 1 -o "$work/two.stm" -q || fail "pitch 2D"
"$tents" render "$work/two.stm" -o "$work/two.svg" -q || fail "render 2D"
edges=$(/usr/bin/python3 - "$work/two.stm" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
i = next(k for k, l in enumerate(lines) if l.startswith("simplices "))
edges = set()
for l in lines[i + 1:i + 1 + int(lines[i].split()[1])]:
    v = sorted(int(x) for x in l.split())
    edges |= {(v[a], v[b]) for a in range(4) for b in range(a + 1, 4)}
print(len(edges))
PY
)
check "$work/two.svg" "count('edges', 'line') == $edges" "$edges > 0" "'oblique' in text()"
# Fronts: each is a graph over the domain, one triangle per space triangle.
space_triangles=$(awk '$1 == "simplices" { print $2; exit }' "$data/strip-equilateral.sm")
"$tents" render "$work/two.stm" --fronts 3 -o "$work/fronts.svg" -q || fail "render --fronts"
check "$work/fronts.svg" "count('fronts', 'polygon') == 3 * $space_triangles" \
  "count('edges', 'line') == 0" "'3 fronts' in text()"
expect_error 2 "--fronts in 1D" "$tents" render "$work/one.stm" --fronts 2 -o "$work/x.svg"
expect_error 2 "--fronts over --max-elements" "$tents" render "$work/two.stm" --fronts 3 \
  --max-elements 10 -o "$work/x.svg"
"$tents" render "$work/two.stm" --color-by time --max-elements 100 -o "$work/two-few.svg" -q || fail "render 2D few"
check "$work/two-few.svg" "0 < count('edges', 'line') <= 100" "'drawn:' in text()"

# A space mesh: a square cut into two right triangles and an equilateral one (acute).
cat >"$work/mixed.sm" <<'SM'
tents-space 1
dimension 2
vertices 5
0 0
1 0
1 1
0 1
0.5 -0.8660254037844386
simplices 3
0 1 2
0 2 3
0 4 1
SM
"$tents" render "$work/mixed.sm" -o "$work/mixed.svg" -q || fail "render space mesh"
check "$work/mixed.svg" "count('elements', 'polygon') == 3" "classes('non-acute') == 2" \
  "classes('acute') == 1" "'non-acute: 2' in text()"
"$tents" render "$data/strip-equilateral.msh" --space -o "$work/strip.svg" -q || fail "render --space .msh"
check "$work/strip.svg" "classes('non-acute') == 0" "count('elements', 'polygon') > 0"

# PNG through rsvg-convert when it is installed; without it on PATH, a clear error.
if command -v rsvg-convert >/dev/null; then
  if "$tents" render "$work/one.stm" -o "$work/one.png" -q &&
    [ "$(head -c 8 "$work/one.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; then
    pass
  else
    fail "render .png"
  fi
  ls "$work" | grep -q tents-tmp && fail "temporary files left behind"
fi
expect_error 2 "png without rsvg-convert" env PATH=/nonexistent "$tents" render "$work/one.stm" -o "$work/x.png"
grep -q 'rsvg-convert' "$work/err.txt" && pass || fail "the PNG error names rsvg-convert"

# Bad input: exit 2, one `error:` line, no picture.
printf 'tents-spacetime 1\ndimension 1\nvertices 2\n0 0\nbanana 1\n' >"$work/bad.stm"
expect_error 2 "garbage slab" "$tents" render "$work/bad.stm" -o "$work/bad.svg"
grep -q "bad.stm:5" "$work/err.txt" && pass || fail "error names FILE:LINE"
[ -e "$work/bad.svg" ] && fail "a picture of bad input"
expect_error 2 "missing file" "$tents" render "$work/none.stm" -o "$work/x.svg"
expect_error 2 "bad --color-by" "$tents" render "$work/one.stm" --color-by colour -o "$work/x.svg"
expect_error 2 "bad extension" "$tents" render "$work/one.stm" -o "$work/x.pdf"
expect_error 2 "tent colours in 2D" "$tents" render "$work/two.stm" --color-by tent -o "$work/x.svg"
expect_error 2 "bad --width" "$tents" render "$work/one.stm" --width 12 -o "$work/x.svg"
expect_error 2 "no directory" "$tents" render "$work/one.stm" -o "$work/no/such/x.svg"
expect_error 2 "space mesh too large" "$tents" render "$work/mixed.sm" --max-elements 2 -o "$work/x.svg"
expect_error 2 "a space .msh without --space" "$tents" render "$data/strip-equilateral.msh" -o "$work/x.svg"
grep -q -- '--space' "$work/err.txt" && pass || fail "the error suggests --space"
expect_error 2 "field for a space mesh" "$tents" render "$work/mixed.sm" --slope 1 -o "$work/x.svg"
"$tents" pitch "$data/icosahedron-star.sm" --until 0.2 --slope 1 -o "$work/three.stm" -q --mode box || fail "pitch 3D"
expect_error 2 "3D x TIME" "$tents" render "$work/three.stm" -o "$work/x.svg"
ls "$work" | grep -q '^x\.' && fail "a picture left by a failed render"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
