#!/usr/bin/env bash
# Issue 16: every paper case (meshes/cases/*.case, docs/paper-cases.md) builds with one
# command (scripts/paper_case.sh), certifies with coverage of its domain, and meets the
# paper's claims as docs/paper-cases.md states them: k = 2 in 1D without the split; with the
# split every tent but the first ones on the flat start and the capped ones at T is one
# group (none of those from the zigzag start); k at most the largest star and average degree
# at most 6 in 2D; tent heights that follow element size on the graded cases (exponent of
# height against size above 1/2); the paper's rule on the acute meshes, the box rule on
# Gmsh's. The *-gmsh cases run only when gmsh is given (an empty GMSH_BINARY skips them).
# Usage: paper_cases_test.sh TENTS_BINARY [GMSH_BINARY [CASE]]   (no CASE: every case)
set -u
export TENTS=$1
export GMSH=${2:-}
only=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

for name in $("$root/scripts/paper_case.sh" --list); do
  [ -z "$only" ] || [ "$name" = "$only" ] || continue
  case $name in *-gmsh) [ -n "$GMSH" ] || { echo "skip $name (no gmsh)"; continue; } ;; esac
  if ! "$root/scripts/paper_case.sh" "$name" "$work/$name" >"$work/$name.log" 2>&1; then
    echo "FAIL $name: paper_case.sh failed"
    cat "$work/$name.log"
    failures=$((failures + 1))
    continue
  fi
  if /usr/bin/python3 - "$work/$name/summary.json" "$work/$name/slab.stm" <<'PY'; then
import json, os, sys
s = json.load(open(sys.argv[1]))
name = s["case"]
bad = []
def need(ok, what):
    if not ok:
        bad.append(what)
need(s["certified"] and s["coverage_ok"], "CERTIFIED with coverage of the domain")
need(os.path.getsize(sys.argv[2]) < 8 << 20, "a small .stm (under 8 MiB)")
need(s["mode"] == ("box" if name.endswith("-gmsh") else "paper"),
     "the paper's rule on an acute mesh, box on Gmsh's (mode %s)" % s["mode"])
if s["dimension"] == 1:
    if "split" in name:
        need(s["k"] <= 2, "k <= 2 with the split")
        c = s["coupled_tents"]
        need(c["other"] == 0, "every tent off the flat start and the cap split (%s)" % c)
        need(s["single_group_share"] > 0.98, "98% of the tents one group")
        if "zigzag" in name:
            need(c["first"] == 0, "no coupled first tent from the zigzag start (%s)" % c)
    else:
        need(s["k"] == 2, "k = 2 in 1D (k = %s)" % s["k"])
    need(s["tents"] >= s["lower_bound_tents"], "at least the 1D lower bound of tents")
else:
    need(s["k"] <= s["largest_star"], "k <= the largest star")
    need(s["average_degree"] <= 6, "average degree <= 6 (%s)" % s["average_degree"])
if "graded" in name or name.startswith("fig14"):
    need(s["height_size_exponent"] > 0.5,
         "tent heights follow element size (exponent %s)" % s["height_size_exponent"])
    need(s["tents"] < s["layer_equivalent_tents"], "fewer tents than a layer method")
if s["mode"] == "paper":
    need(s["faces_at_cone"] > 0.1, "faces at the cone on the paper's rule (%s)" % s["faces_at_cone"])
for b in bad:
    print("FAIL %s: %s" % (name, b))
sys.exit(1 if bad else 0)
PY
    passes=$((passes + 1))
    tail -1 "$work/$name.log"
  else
    failures=$((failures + 1))
  fi
done
echo "$passes cases passed, $failures failed"
[ "$failures" -eq 0 ] && [ "$passes" -gt 0 ]
