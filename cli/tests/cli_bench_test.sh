#!/usr/bin/env bash
# Issue 14: `tents bench pitch` and `tents bench certify` on bundled meshes. The JSON (to a
# file and to stdout) holds every documented key; the pitchers pitched (tents > 0: the
# kernel, its Pitcher with double decisions, and the double reference on isotropic cones,
# null on anisotropic ones); the certifier saw simplices and reports the process peak; bad
# input exits 2 with one `error:` line.
# Usage: cli_bench_test.sh TENTS_BINARY MESH_DIR
set -u
tents=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# check_json FILE PYTHON_CONDITION...: each condition on the parsed object `j` must hold.
check_json() {
  local file=$1
  shift
  if /usr/bin/python3 - "$file" "$@" <<'PY'; then pass; else fail "$file: $*"; fi
import json, sys
j = json.load(open(sys.argv[1]))
bad = [c for c in sys.argv[2:] if not eval(c, {"j": j})]
if bad:
    print("  failed:", bad, "in", json.dumps(j))
sys.exit(1 if bad else 0)
PY
}

pitch_keys='all(k in j for k in ["tents", "simplices", "seconds", "ns_per_tent", "tents_per_second", "decisions", "decisions_per_tent", "exact_share", "double_tents", "double_seconds", "double_ns_per_tent", "exact_over_double", "reference_tents", "reference_seconds", "reference_ns_per_tent", "exact_over_reference", "cpu_seconds", "double_cpu_seconds", "reference_cpu_seconds", "exact_over_double_cpu", "exact_over_reference_cpu", "mode", "heuristic"])'

# 2D, to a file, with the human table on stdout.
if "$tents" bench pitch "$data/strip-equilateral.sm" --until 1 --slope 1 --repeat 2 \
  --json "$work/p2.json" >"$work/table.txt" 2>"$work/err.txt"; then pass; else fail "bench pitch 2D exit"; fi
check_json "$work/p2.json" "$pitch_keys" 'j["tents"] > 0' 'j["double_tents"] > 0' \
  'j["reference_tents"] > 0' 'j["double_completed"] is True' 'j["reference_completed"] is True' \
  'j["seconds"] > 0' 'j["double_seconds"] > 0' 'j["cpu_seconds"] > 0' \
  '0 <= j["exact_share"] <= 1' \
  'j["decisions_per_tent"] > 0' 'j["repeat"] == 2' 'j["mode"] == "paper"' \
  'j["heuristic"] == "lowest-node"'
grep -q '^ns_per_tent ' "$work/table.txt" && pass || fail "no ns_per_tent line in the table"
grep -q '^exact_over_double ' "$work/table.txt" && pass || fail "no exact_over_double line"

# 1D, --json - : stdout is JSON only (the table goes to stderr).
if "$tents" bench pitch "$data/interval-10.sm" --until 2 --wave-speed 2 --repeat 1 --json - \
  >"$work/p1.json" 2>"$work/err1.txt"; then pass; else fail "bench pitch 1D exit"; fi
check_json "$work/p1.json" "$pitch_keys" 'j["tents"] > 0' 'j["double_tents"] > 0' \
  'j["reference_tents"] > 0' 'j["dimension"] == 1'
grep -q '^tents ' "$work/err1.txt" && pass || fail "--json -: no table on stderr"

# Anisotropic cones: the exact kernel and its double-decision twin run, the isotropic
# reference does not.
if "$tents" bench pitch "$data/strip-equilateral.sm" --until 0.5 --field aniso:1,0.5,0 \
  --repeat 1 --json "$work/pa.json" >/dev/null 2>&1; then pass; else fail "bench pitch aniso exit"; fi
check_json "$work/pa.json" "$pitch_keys" 'j["tents"] > 0' 'j["double_tents"] > 0' \
  'j["reference_seconds"] is None'

# bench certify on what pitch writes.
"$tents" pitch "$data/strip-equilateral.sm" --until 1 --slope 1 -o "$work/slab.stm" -q
if "$tents" bench certify "$work/slab.stm" --repeat 2 --json "$work/c.json" >/dev/null; then
  pass
else
  fail "bench certify exit"
fi
check_json "$work/c.json" \
  'all(k in j for k in ["certified", "simplices", "seconds", "simplices_per_second", "peak_bytes", "read_seconds", "cpu_seconds"])' \
  'j["certified"] is True' 'j["simplices"] > 0' 'j["peak_bytes"] > 0' 'j["seconds"] > 0'

# Bad input: exit 2, one error line naming the culprit (FILE:LINE for a bad file).
printf 'tents-space 1\ndimension 2\nvertices x\n' >"$work/bad.sm"
expect_bad() {
  local pattern=$1
  shift
  "$tents" "$@" >"$work/out.txt" 2>"$work/err.txt"
  local code=$?
  if [ "$code" -eq 2 ] && grep -q "^error: .*$pattern" "$work/err.txt" &&
    [ "$(grep -c '^error:' "$work/err.txt")" -eq 1 ]; then
    pass
  else
    fail "expected exit 2 and 'error: ...$pattern' from: $* (got $code: $(cat "$work/err.txt"))"
  fi
}
expect_bad "bad.sm:3: " bench pitch "$work/bad.sm" --until 1 --slope 1
expect_bad "missing.sm" bench pitch "$work/missing.sm" --until 1
expect_bad "--until" bench pitch "$data/strip-equilateral.sm" --until abc
expect_bad "--heuristic" bench pitch "$data/strip-equilateral.sm" --until 1 --heuristic foo
expect_bad "--mode" bench pitch "$data/strip-equilateral.sm" --until 1 --mode foo
expect_bad "usage" bench pitch "$data/strip-equilateral.sm" --until 1 --repeat 0
expect_bad "cannot write" bench pitch "$data/strip-equilateral.sm" --until 1 --json "$work/no/x.json"
expect_bad "bad.sm" bench certify "$work/bad.sm"
expect_bad "usage" bench

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
