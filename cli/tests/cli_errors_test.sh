#!/usr/bin/env bash
# End-to-end: every bad input gives exit code 2, exactly one `error: FILE:LINE: ...` line on
# stderr, and no output file. Usage: cli_errors_test.sh TENTS_BINARY
set -u
tents=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

# expect_error NAME EXPECTED_SUBSTRING -- ARGS...
expect_error() {
  local name=$1 expected=$2
  shift 3
  rm -f "$work/out.stm" "$work/out.msh"
  "$tents" "$@" >"$work/stdout" 2>"$work/stderr"
  local code=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$code" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q "^error: " "$work/stderr" ||
     ! grep -qF -- "$expected" "$work/stderr" || [ -e "$work/out.stm" ] || [ -e "$work/out.msh" ]; then
    echo "FAIL $name: exit $code, $lines stderr lines, expected '$expected':"
    sed 's/^/    /' "$work/stderr"
    failures=$((failures + 1))
  else
    passes=$((passes + 1))
  fi
}

sm() {  # writes a native space mesh from the arguments (one line each) to $work/$1
  local file=$1
  shift
  printf '%s\n' "$@" >"$work/$file"
}

sm segment.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 1" "0 1"
sm degenerate.sm "tents-space 1" "dimension 2" "vertices 3" "0 0" "1 0" "2 0" "simplices 1" "0 1 2"
sm duplicate.sm "tents-space 1" "dimension 1" "vertices 4" "0" "1" "1" "2" "simplices 2" "0 1" "2 3"
sm nonmanifold.sm "tents-space 1" "dimension 1" "vertices 4" "0" "1" "2" "3" "simplices 3" "0 1" "1 2" "1 3"
sm range.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 1" "0 5"
sm nan.sm "tents-space 1" "dimension 1" "vertices 2" "0" "nan" "simplices 1" "0 1"
sm inf.sm "tents-space 1" "dimension 1" "vertices 2" "0" "inf" "simplices 1" "0 1"
sm right.sm "tents-space 1" "dimension 2" "vertices 3" "0 0" "1 0" "0 1" "simplices 1" "0 1 2"
sm truncated.sm "tents-space 1" "dimension 1" "vertices 3" "0" "1"
sm garbage.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1.2.3" "simplices 1" "0 1"
sm badslope.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 1" "0 1" "slopes 2" "1" "-1"
printf '1\n2\n3\n' >"$work/three.slopes"
printf '1\n0\n' >"$work/zero.slopes"
printf '$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n$EndElements\n' >"$work/quads.msh"
touch "$work/mesh.xyz"

expect_error degenerate "degenerate" -- pitch "$work/degenerate.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error duplicate "duplicates vertex" -- pitch "$work/duplicate.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error non-manifold "non-manifold" -- pitch "$work/nonmanifold.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error index-out-of-range "out of range" -- pitch "$work/range.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error nan-coordinate "nan.sm:5" -- pitch "$work/nan.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error infinite-coordinate "inf.sm:5" -- pitch "$work/inf.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error non-acute "not acute" -- pitch "$work/right.sm" --mode paper --until 1 --slope 1 -o "$work/out.stm"
expect_error non-acute-hint "right.sm:8: 1 simplex is not acute (the paper's algorithm needs every dihedral angle < 90 degrees; use --mode box (any mesh) or pass --allow-non-acute to try the paper's mode anyway): simplex 0 (line 8, largest angle 90 deg)" -- pitch "$work/right.sm" --mode paper --until 1 --slope 1 -o "$work/out.stm"
expect_error unknown-mode "error: --mode: unknown mode 'boxy'" -- pitch "$work/right.sm" --mode boxy --until 1 --slope 1 -o "$work/out.stm"
expect_error erickson-eps "error: --erickson-eps: '0.75' is not a double in (0, 1/2]" -- pitch "$work/right.sm" --mode erickson --erickson-eps 0.75 --until 1 --slope 1 -o "$work/out.stm"
expect_error hybrid-pulse "hybrid mode needs a field that does not change in time" -- pitch "$work/right.sm" --mode hybrid --field pulse:1,0.5,3 --until 1 -o "$work/out.stm"
expect_error truncated "truncated.sm" -- pitch "$work/truncated.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error garbage-number "garbage.sm:5" -- pitch "$work/garbage.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error wrong-element-type "quads.msh" -- pitch "$work/quads.msh" --until 1 --slope 1 -o "$work/out.stm"
expect_error negative-slope-in-file "badslope.sm" -- pitch "$work/badslope.sm" --until 1 -o "$work/out.stm"
expect_error negative-slope-option "--slope" -- pitch "$work/segment.sm" --until 1 --slope -2 -o "$work/out.stm"
expect_error zero-wave-speed "--wave-speed" -- pitch "$work/segment.sm" --until 1 --wave-speed 0 -o "$work/out.stm"
expect_error slope-file-length "the mesh has 2 vertices" -- pitch "$work/segment.sm" --until 1 --slope-file "$work/three.slopes" -o "$work/out.stm"
expect_error slope-file-zero "zero.slopes:2" -- pitch "$work/segment.sm" --until 1 --slope-file "$work/zero.slopes" -o "$work/out.stm"
expect_error unknown-field "unknown field" -- pitch "$work/segment.sm" --until 1 --field nope:1 -o "$work/out.stm"
expect_error unknown-extension "unknown mesh format" -- pitch "$work/mesh.xyz" --until 1 --slope 1 -o "$work/out.stm"
expect_error missing-file "cannot open" -- pitch "$work/absent.sm" --until 1 --slope 1 -o "$work/out.stm"
expect_error no-field "no cone field" -- pitch "$work/segment.sm" --until 1 -o "$work/out.stm"
expect_error bad-until "--until" -- pitch "$work/segment.sm" --until abc --slope 1 -o "$work/out.stm"
expect_error unknown-option "usage" -- pitch "$work/segment.sm" --until 1 --slope 1 -o "$work/out.stm" --frobnicate
expect_error output-format "unknown" -- pitch "$work/segment.sm" --until 1 --slope 1 -o "$work/out.txt"
# A slab the doubles cannot hold: no vertex of the flat front can rise by one ulp.
sm short.sm "tents-space 1" "dimension 1" "vertices 3" "0" "0.1" "0.2" "simplices 2" "0 1" "1 2"
expect_error slab-tiny-slope "short.sm: the slab from t = 0 to t = 1 cannot be represented in doubles: no vertex of the initial front can rise by one ulp" -- pitch "$work/short.sm" --until 1 --slope 5e-324 -o "$work/out.stm"
expect_error slab-far-start "cannot be represented in doubles" -- pitch "$work/short.sm" --start 1e15 --until 1000000000000002 --slope 1 -o "$work/out.stm"
expect_error slab-huge-negative-start "one ulp is 1.48702e+284" -- pitch "$work/short.sm" --start -1e300 --until 1 --slope 1 -o "$work/out.stm"
# Every error names its file and line: empty files and meshes without simplices.
for ext in sm msh off obj ply; do
  : >"$work/empty.$ext"
  expect_error "empty-$ext" "empty.$ext:1: the file is empty" -- pitch "$work/empty.$ext" --until 1 --slope 1 -o "$work/out.stm"
done
sm nosimplices.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 0"
expect_error no-simplices "nosimplices.sm:6: the mesh has no simplices" -- pitch "$work/nosimplices.sm" --until 1 --slope 1 -o "$work/out.stm"
printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n' >"$work/nofaces.off"
expect_error no-faces-off "nofaces.off:2: the mesh has no faces" -- pitch "$work/nofaces.off" --until 1 --slope 1 -o "$work/out.stm"
# --start and a times section both describe the initial front.
sm times.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 1" "0 1" "times 2" "0" "0"
expect_error start-with-times "times.sm:8: the mesh has a 'times' section" -- pitch "$work/times.sm" --start 0 --until 1 --slope 1 -o "$work/out.stm"
sm late.sm "tents-space 1" "dimension 1" "vertices 2" "0" "1" "simplices 1" "0 1" "times 2" "0" "2"
expect_error time-above-until "late.sm:8: the initial time of vertex 1 lies above the slab end --until 1" -- pitch "$work/late.sm" --until 1 --slope 1 -o "$work/out.stm"
# Headers announcing more than the file holds: refused on their line, in milliseconds.
for count in 1000000000000000000 4294967300 1000000000; do
  printf 'ply\nformat ascii 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n' "$count" >"$work/huge.ply"
  expect_error "ply-vertices-$count" "huge.ply:3: header announces $count vertices, but the rest of the file" -- pitch "$work/huge.ply" --until 1 --slope 1 -o "$work/out.stm"
  printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face %s\nproperty list uchar int vertex_indices\nend_header\n' "$count" >"$work/huge-binary.ply"
  head -c 36 /dev/zero >>"$work/huge-binary.ply"  # the three vertices, no room for a face
  expect_error "ply-binary-faces-$count" "huge-binary.ply:7: header announces $count faces, but the rest of the file (36 bytes) holds at most 0 (at least 1 bytes each)" -- pitch "$work/huge-binary.ply" --until 1 --slope 1 -o "$work/out.stm"
  sm huge.sm "tents-space 1" "dimension 1" "vertices $count" "0" "1" "simplices 1" "0 1"
  expect_error "sm-vertices-$count" "huge.sm:3: header announces $count vertices" -- pitch "$work/huge.sm" --until 1 --slope 1 -o "$work/out.stm"
  printf 'OFF\n3 %s 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' "$count" >"$work/huge.off"
  expect_error "off-faces-$count" "huge.off:2: header announces $count faces" -- pitch "$work/huge.off" --until 1 --slope 1 -o "$work/out.stm"
  printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%s\n1 0 0 0\n$EndNodes\n' "$count" >"$work/huge.msh"
  expect_error "msh-nodes-$count" "huge.msh:5: header announces $count nodes" -- pitch "$work/huge.msh" --until 1 --slope 1 -o "$work/out.stm"
done

# --k is a group size: a negative K is not "no bound", and K is an integer.
printf '%s\n' "tents-spacetime 1" "dimension 1" "vertices 3" "0 0" "1 0" "0.5 0.25" \
  "simplices 1" "0 1 2" >"$work/triangle.stm"
expect_error negative-k "error: --k: '-3' is not a non-negative integer" -- certify "$work/triangle.stm" --slope 1 --k -3
expect_error negative-k-equals "error: --k: '-1' is not a non-negative integer" -- certify "$work/triangle.stm" --slope 1 --k=-1
expect_error fractional-k "error: --k: '1.5' is not a non-negative integer" -- certify "$work/triangle.stm" --slope 1 --k 1.5
expect_error text-k "error: --k: 'two' is not a non-negative integer" -- certify "$work/triangle.stm" --slope 1 --k two
expect_error empty-k "error: --k: '' is not a non-negative integer" -- certify "$work/triangle.stm" --slope 1 --k ""
expect_error huge-k "error: --k: '99999999999999999999' is not" -- certify "$work/triangle.stm" --slope 1 --k 99999999999999999999
expect_error bad-weld "error: --weld: expected on or off" -- certify "$work/triangle.stm" --slope 1 --weld maybe
expect_error certify-truncated "truncated.sm" -- certify "$work/truncated.sm"
expect_error certify-garbage "garbage.sm" -- certify "$work/garbage.sm" --slope 1

# Success paths: exit 0, and the certificate agrees.
"$tents" pitch "$work/segment.sm" --until 1 --slope 1 -o "$work/ok.stm" --quiet --certify &&
  "$tents" certify "$work/ok.stm" --quiet --k 2 --domain-volume 1
code=$?
if [ "$code" -ne 0 ]; then echo "FAIL success-path: exit $code"; failures=$((failures + 1)); else passes=$((passes + 1)); fi
# K = 0 and K = 1 are bounds like any other: the single triangle is one group.
"$tents" certify "$work/triangle.stm" --slope 1 --k 1 --quiet &&
  passes=$((passes + 1)) || { echo "FAIL k-1: exit $?"; failures=$((failures + 1)); }
"$tents" certify "$work/triangle.stm" --slope 1 --k 0 --quiet
code=$?
if [ "$code" -ne 1 ]; then echo "FAIL k-0: exit $code"; failures=$((failures + 1)); else passes=$((passes + 1)); fi
"$tents" --version | grep -q "^tents " && passes=$((passes + 1)) || { echo "FAIL version"; failures=$((failures + 1)); }
"$tents" --help | grep -q "Examples" && passes=$((passes + 1)) || { echo "FAIL help"; failures=$((failures + 1)); }

# The space mesh must be embedded (issue 17): two acute triangles overlapping, apart.
sm overlap.sm "tents-space 1" "dimension 2" "vertices 6" "0 0" "1 0" "0.5 0.8" "0.5 0.3" "1.5 0.3" "1.0 1.1" "simplices 2" "0 1 2" "3 4 5"
expect_error not-embedded "overlap.sm:12: triangles 0 (line 11) and 1 (line 12) overlap without sharing an edge" -- pitch "$work/overlap.sm" --until 1 --slope 1 -o "$work/out.stm"

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
