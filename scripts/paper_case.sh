#!/usr/bin/env bash
# Builds one paper case end to end (docs/paper-cases.md): generates the space mesh (the
# project's generators, or Gmsh for the *-gmsh cases), pitches it to T with the case's cone
# field, certifies the slab with coverage of the domain and K = the largest star, and writes
# OUTDIR/summary.json (tents, k, levels, tents per vertex per unit time, faces at the cone,
# average degree, grading). OUTDIR also keeps space mesh, slab.stm, tents.txt, pitch.json,
# certificate.json. Exit 0 when the slab is CERTIFIED, 1 when not, 2 on bad usage.
# Usage: scripts/paper_case.sh NAME OUTDIR      (scripts/paper_case.sh --list: the names)
# Environment: TENTS (the tents program; default build/release/bin/tents, then PATH),
# GMSH (default gmsh on PATH).
set -eu
CASE_ROOT=$(cd "$(dirname "$0")/.." && pwd)
cases_dir=$CASE_ROOT/meshes/cases

if [ "${1:-}" = "--list" ]; then
  for f in "$cases_dir"/*.case; do basename "$f" .case; done
  exit 0
fi
if [ $# -ne 2 ]; then
  echo "usage: scripts/paper_case.sh NAME OUTDIR   (--list for the names)" >&2
  exit 2
fi
name=$1
out=$2
if [ ! -f "$cases_dir/$name.case" ]; then
  echo "error: no case '$name' (scripts/paper_case.sh --list)" >&2
  exit 2
fi
tents=${TENTS:-}
if [ -z "$tents" ]; then
  if [ -x "$CASE_ROOT/build/release/bin/tents" ]; then
    tents=$CASE_ROOT/build/release/bin/tents
  else
    tents=$(command -v tents || true)
  fi
fi
if [ -z "$tents" ] || [ ! -x "$tents" ]; then
  echo "error: no tents program (build it, or set TENTS)" >&2
  exit 2
fi
gmsh=${GMSH:-$(command -v gmsh || true)}
mkdir -p "$out"
out=$(cd "$out" && pwd)

# shellcheck disable=SC2034  # used by the .case files
CASE_GENERATE="/usr/bin/python3 $cases_dir/generate.py"
case_gmsh() {  # DIMENSION GEO OUT.msh (Gmsh keeps its option files in $HOME: point it here)
  if [ -z "$gmsh" ]; then
    echo "error: case $name needs gmsh (scripts/setup.sh installs it)" >&2
    exit 2
  fi
  HOME=$out "$gmsh" "-$1" -format msh41 "$2" -o "$3" >"$out/gmsh.log" 2>&1
}
CASE_PITCH=()
CASE_GMSH=0
# shellcheck source=/dev/null
. "$cases_dir/$name.case"
case_mesh "$out"

"$tents" pitch "$CASE_SPACE" --until "$CASE_UNTIL" "${CASE_FIELD[@]}" "${CASE_PITCH[@]}" \
  -o "$out/slab.stm" --report "$out/pitch.json" --tents "$out/tents.txt" -q
star=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["largest_star"])' \
  "$out/pitch.json")
# Gmsh writes 17-digit decimals: the kernel pitched on their nearest doubles, and so must the
# coverage check (docs/certificate.md).
numbers=()
if [ "$CASE_GMSH" = 1 ]; then numbers=(--numbers double); fi
status=0
"$tents" certify "$out/slab.stm" --domain "$CASE_SPACE" --t1 "$CASE_UNTIL" --k "$star" \
  "${numbers[@]}" --report "$out/certificate.json" -q || status=$?
/usr/bin/python3 "$cases_dir/summarize.py" "$name" "$CASE_SPACE" "$out/pitch.json" \
  "$out/certificate.json" "$out/slab.stm" "$out/tents.txt" "$out/summary.json"
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def f(x, spec):
    return "-" if x is None else format(x, spec)
print("%s: %s, %d tents, k = %s (largest star %s), %s levels, %s tents/vertex/unit time, "
      "faces at the cone %s, split %s" % (
      s["case"], "CERTIFIED" if s["certified"] and s["coverage_ok"] else "NOT CERTIFIED",
      s["tents"], s["k"], s["largest_star"], s["levels"],
      f(s["tents_per_vertex_per_unit_time"], ".2f"), f(s["faces_at_cone"], ".3f"),
      f(s["split_share"], ".4f")))
PY
if [ "$status" -ne 0 ]; then exit 1; fi
