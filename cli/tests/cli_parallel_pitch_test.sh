#!/usr/bin/env bash
# Issue 14, both cores for pitching: `tents pitch --threads 2` pitches the serial run's tents
# (lowest-node), only in another order. On 1D, 2D and 3D meshes, uniform and non-uniform
# fields: the canonical tents (canonical_tents.py: sorted, tents named by base and bottom)
# of --threads 1 and --threads 2 are equal, both outputs certify with the same k, groups,
# levels and exact volume, and two --threads 2 runs write the same bytes. Heuristics that
# keep the serial loop say so and write the serial output. `tents bench pitch --threads 2`
# reports the parallel timing and the round structure. Bad --threads: exit 2.
# Usage: cli_parallel_pitch_test.sh TENTS_BINARY MESH_DIR GENERATE_LATTICE_PY
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tents=$1
data=$2
lattice=$3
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

# same NAME MESH UNTIL ARGS...: threads 1 and 2 (twice) pitch the same tents, all certify.
same() {
  local name=$1 mesh=$2 until=$3
  shift 3
  for run in 1 2 2b; do
    local threads=${run%b}
    if ! "$tents" pitch "$mesh" --until "$until" --heuristic lowest-node "$@" --threads "$threads" \
         -o "$work/$name.$run.stm" --tents "$work/$name.$run.tents" \
         --report "$work/$name.$run.json" --certify --quiet; then
      fail "$name: pitch --threads $threads failed"
      return
    fi
  done
  python3 "$here/canonical_tents.py" "$work/$name.1.tents" >"$work/$name.1.canon"
  python3 "$here/canonical_tents.py" "$work/$name.2.tents" >"$work/$name.2.canon"
  if cmp -s "$work/$name.1.canon" "$work/$name.2.canon"; then pass; else fail "$name: other tents"; fi
  if cmp -s "$work/$name.2.stm" "$work/$name.2b.stm"; then pass; else fail "$name: not deterministic"; fi
  if /usr/bin/python3 - "$work/$name.1.json" "$work/$name.2.json" <<'PY'; then pass; else fail "$name: reports differ"; fi
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["certified"] is True and b["certified"] is True, (a, b)
assert a["certificate"] == b["certificate"], (a["certificate"], b["certificate"])
for key in ["tents", "simplices", "k", "levels", "bases_set_aside", "filter_decisions",
            "exact_fallbacks", "min_tent_height"]:
    assert a[key] == b[key], (key, a[key], b[key])
assert a["threads"] == 1 and a["rounds"] is None, a
assert b["threads"] >= 1 and b["rounds"] > 0, b
PY
}

python3 "$lattice" 20 20 "$work/lattice.sm" --spacing 0.05 >/dev/null
same 1d "$data/interval-10.sm" 2 --slope 1
same 1d-sine "$data/interval-10.sm" 1 --field sine:1,0.5,2
same 2d-lattice "$work/lattice.sm" 0.3 --slope 1
same 2d-strip "$data/strip-equilateral.sm" 1 --field sine:1,0.5,1
same 2d-aniso "$data/strip-equilateral.sm" 0.5 --field aniso:1,0.5,0.3
same 3d "$data/icosahedron-star.sm" 1 --slope 1

# lowest-apex keeps the serial loop: a note, the reason in the report, the serial bytes.
"$tents" pitch "$data/strip-equilateral.sm" --until 1 --slope 1 --heuristic lowest-apex \
  -o "$work/apex1.stm" -q
if "$tents" pitch "$data/strip-equilateral.sm" --until 1 --slope 1 --heuristic lowest-apex --threads 2 \
     -o "$work/apex2.stm" --report "$work/apex2.json" 2>"$work/apex2.err"; then pass; else fail "apex exit"; fi
grep -q "^note: --threads 2: pitched serially" "$work/apex2.err" && pass || fail "no serial note"
cmp -s "$work/apex1.stm" "$work/apex2.stm" && pass || fail "lowest-apex --threads 2: other output"
check_json "$work/apex2.json" 'j["threads"] == 1' 'j["rounds"] is None' '"lowest-apex" in j["serial_reason"]'

# bench: the parallel timing and the round structure; without --threads, nulls.
if "$tents" bench pitch "$work/lattice.sm" --until 0.3 --slope 1 --repeat 1 --threads 2 \
     --json "$work/b2.json" >"$work/b2.txt" 2>&1; then pass; else fail "bench --threads 2 exit"; fi
check_json "$work/b2.json" 'j["threads"] >= 1' 'j["parallel_seconds"] > 0' 'j["speedup"] > 0' \
  'j["parallel_same_counts"] is True' 'j["rounds"] > 0' 'j["round_tents"] == j["tents"]' \
  'j["largest_round"] > 1' '1 <= j["round_speedup_bound"] <= j["threads"]' 'j["seconds"] > 0' \
  '"load_average" in j'
grep -q '^speedup ' "$work/b2.txt" && pass || fail "no speedup line in the table"
if "$tents" bench pitch "$work/lattice.sm" --until 0.3 --slope 1 --repeat 1 \
     --json "$work/b1.json" >/dev/null 2>&1; then pass; else fail "bench exit"; fi
check_json "$work/b1.json" 'j["threads"] == 1' 'j["parallel_seconds"] is None' 'j["speedup"] is None'

# Bad --threads: exit 2 with a usage error.
for bad in -1 abc 100000; do
  "$tents" pitch "$data/interval-10.sm" --until 1 --slope 1 --threads "$bad" -o "$work/x.stm" \
    >/dev/null 2>"$work/err.txt"
  [ $? -eq 2 ] && pass || fail "--threads $bad: exit $? ($(cat "$work/err.txt"))"
done

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
