#!/usr/bin/env bash
# Issue 11, item 5: acute 3D meshes of real size. `tents generate a15` writes an A15 block
# of CELLS (NX,NY,NZ) with (2NX+1)(2NY+1)(2NZ+1) vertices, every tetrahedron acute; `tents
# pitch --mode paper` (which needs every tetrahedron acute) pitches it to UNTIL and the
# result certifies (exit 0, "certified": true, "mode": "paper"). A jittered 3 x 3 x 3 block
# pitched to t = 1 (several tents per vertex) does too.
# Bad generate arguments give exit 2, one `error:` line and no output file.
# Usage: cli_a15_test.sh TENTS_BINARY CELLS UNTIL MIN_VERTICES
set -u
tents=$1
cells=$2
until=$3
min_vertices=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# json_field FILE KEY: the value of "KEY" in a JSON report (a number, true/false or a string).
json_field() {
  /usr/bin/python3 -c 'import json, sys; v = json.load(open(sys.argv[1]))[sys.argv[2]]; print(json.dumps(v))' "$1" "$2"
}

IFS=, read -r nx ny nz <<<"$cells"
expected_vertices=$(((2 * nx + 1) * (2 * ny + 1) * (2 * nz + 1)))
expected_tets=$((46 * nx * ny * nz))

# pitch_certifies NAME MESH VERTICES T MIN_TENTS: paper mode to T, certified, at least
# MIN_TENTS tents.
pitch_certifies() {
  local name=$1 mesh=$2 vertices=$3 end=$4 min_tents=$5
  rm -f "$work/out.stm" "$work/r.json"
  "$tents" pitch "$mesh" --mode paper --until "$end" --slope 1 -o "$work/out.stm" --certify \
    --report "$work/r.json" -q 2>"$work/stderr"
  local code=$?
  if [ "$code" -ne 0 ]; then
    fail "$name: pitch exit $code"
    sed 's/^/    /' "$work/stderr" | head -20
    return
  fi
  [ "$(json_field "$work/r.json" certified)" = "true" ] && pass || fail "$name: not certified"
  [ "$(json_field "$work/r.json" mode)" = '"paper"' ] && pass || fail "$name: mode is not paper"
  [ "$(json_field "$work/r.json" dimension)" = "3" ] && pass || fail "$name: not 3D"
  [ "$(json_field "$work/r.json" space_vertices)" = "$vertices" ] && pass ||
    fail "$name: space_vertices $(json_field "$work/r.json" space_vertices), expected $vertices"
  [ "$(json_field "$work/r.json" tents)" -ge "$min_tents" ] && pass ||
    fail "$name: $(json_field "$work/r.json" tents) tents, fewer than $min_tents"
  [ "$(json_field "$work/r.json" space_measure)" = "\"$((nx * ny * nz))\"" ] && pass ||
    fail "$name: space_measure $(json_field "$work/r.json" space_measure), expected $((nx * ny * nz))"
}

# The block, in both formats.
if "$tents" generate a15 --cells "$cells" -o "$work/block.sm" 2>"$work/stderr" &&
   "$tents" generate a15 --cells "$cells" -o "$work/block.msh" -q 2>>"$work/stderr"; then
  pass
else
  fail "generate a15 --cells $cells"
  cat "$work/stderr"
fi
vertices=$(sed -n 's/^vertices //p' "$work/block.sm")
tets=$(sed -n 's/^simplices //p' "$work/block.sm")
[ "$vertices" = "$expected_vertices" ] && pass || fail "vertices $vertices, expected $expected_vertices"
[ "$tets" = "$expected_tets" ] && pass || fail "tetrahedra $tets, expected $expected_tets"
[ "$vertices" -ge "$min_vertices" ] && pass || fail "only $vertices vertices (< $min_vertices)"
grep -q "$expected_vertices vertices, $expected_tets acute tetrahedra" "$work/stderr" && pass ||
  fail "no summary line"
[ -s "$work/block.msh" ] && [ "$(sed -n '6p' "$work/block.msh")" = "3 1 0 $expected_vertices" ] &&
  pass || fail "the .msh node block"

start=$(date +%s%N)
pitch_certifies "block" "$work/block.sm" "$expected_vertices" "$until" "$expected_vertices"
echo "pitched and certified $vertices vertices to t = $until in $((($(date +%s%N) - start) / 1000000)) ms:" \
  "$(json_field "$work/r.json" tents) tents, pitch $(json_field "$work/r.json" wall_seconds) s"

# Jittered: the same sizes, the same certificate (3 x 3 x 3 keeps it quick), read from Gmsh,
# pitched to t = 1: each vertex more than twice on average (904 tents).
"$tents" generate a15 --cells 3,3,3 --jitter 5 --jitter-steps 48 -o "$work/jittered.sm" 2>"$work/stderr" &&
  pass || fail "generate --jitter"
"$tents" generate a15 --cells 3,3,3 --jitter 5 --jitter-steps 48 -o "$work/jittered.msh" -q &&
  pass || fail "generate --jitter .msh"
grep -q "of 125 interior vertices jittered" "$work/stderr" && pass || fail "no jitter summary"
"$tents" generate a15 --cells 3,3,3 --jitter 5 --jitter-steps 48 -o "$work/again.sm" -q &&
  cmp -s "$work/jittered.sm" "$work/again.sm" && pass || fail "jitter is not deterministic"
"$tents" generate a15 --cells 3,3,3 -o "$work/plain.sm" -q
cmp -s "$work/jittered.sm" "$work/plain.sm" && fail "jitter moved nothing" || pass
nx=3 ny=3 nz=3 pitch_certifies "jittered" "$work/jittered.msh" 343 1 700

# expect_error NAME EXPECTED_SUBSTRING -- ARGS...
expect_error() {
  local name=$1 expected=$2
  shift 3
  rm -f "$work/bad.sm"
  "$tents" "$@" >"$work/stdout" 2>"$work/stderr"
  local code=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [ "$code" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q "^error: " "$work/stderr" ||
     ! grep -qF -- "$expected" "$work/stderr" || [ -e "$work/bad.sm" ] ||
     ls "$work" | grep -q tents-tmp; then
    fail "$name: exit $code, $lines stderr lines, expected '$expected':"
    sed 's/^/    /' "$work/stderr"
  else
    pass
  fi
}
expect_error zero-cells "1..1000" -- generate a15 --cells 0,1,1 -o "$work/bad.sm"
expect_error two-counts "NX,NY,NZ" -- generate a15 --cells 2,2 -o "$work/bad.sm"
expect_error four-counts "NX,NY,NZ" -- generate a15 --cells 2,2,2,2 -o "$work/bad.sm"
expect_error trailing-comma "not a whole number" -- generate a15 --cells 2,2, -o "$work/bad.sm"
expect_error garbage-cells "not a whole number" -- generate a15 --cells 2,x,2 -o "$work/bad.sm"
expect_error huge-cells "1..1000" -- generate a15 --cells 99999999999999999999,1,1 -o "$work/bad.sm"
expect_error too-many-cells "cells a block may have" -- generate a15 --cells 1000,1000,2 -o "$work/bad.sm"
expect_error negative-seed "not a seed" -- generate a15 --cells 1 --jitter -3 -o "$work/bad.sm"
expect_error huge-seed "2^64" -- generate a15 --cells 1 --jitter 99999999999999999999 -o "$work/bad.sm"
expect_error steps "0..256" -- generate a15 --cells 1 --jitter 1 --jitter-steps 300 -o "$work/bad.sm"
expect_error scale "900" -- generate a15 --cells 1 --scale 2000 -o "$work/bad.sm"
expect_error format "unknown space mesh format" -- generate a15 --cells 1 -o "$work/bad.vtu"
expect_error directory "no/such" -- generate a15 --cells 1 -o "$work/no/such/bad.sm"
expect_error no-cells "--cells" -- generate a15 -o "$work/bad.sm"
expect_error no-kind "subcommand is required" -- generate --cells 1 -o "$work/bad.sm"

# A cube of N cells: --cells N.
"$tents" generate a15 --cells 2 -o "$work/cube.sm" -q && [ "$(sed -n 's/^vertices //p' "$work/cube.sm")" = 125 ] &&
  pass || fail "--cells N"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
