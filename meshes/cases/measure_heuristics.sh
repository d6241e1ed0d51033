#!/usr/bin/env bash
# Tents (and wall time) of every heuristic on uniform and graded 1D, 2D and 3D meshes, slope
# 1: the measurement behind the per-dimension default (docs/paper-cases.md). One table row
# per mesh and heuristic: "mesh heuristic tents levels k tents_per_vertex_per_unit_time
# wall_seconds". Timings are of one run on a shared machine: compare counts, not seconds.
# Usage: measure_heuristics.sh TENTS_BINARY [WORK_DIR]  (gmsh on PATH for the Gmsh meshes)
set -eu
tents=$1
work=${2:-$(mktemp -d)}
mkdir -p "$work"
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gen="/usr/bin/python3 $here/generate.py"

$gen interval 1024 "$work/1d-uniform.sm"
$gen interval 1024 "$work/1d-graded.sm" --grading 8
/usr/bin/python3 "$root/meshes/generate_lattice.py" 65 65 "$work/2d-uniform.sm" --spacing 1/64
$gen sector 41 24 "$work/2d-graded.sm" --spacing 1/16
$gen annulus 64 24 "$work/2d-annulus.sm"
$gen holes 33 29 "$work/2d-holes.sm" --hole 9,9,3 --hole 20,16,4
"$tents" generate a15 --cells 4,4,4 -o "$work/3d-uniform.sm" >/dev/null
if command -v gmsh >/dev/null; then
  HOME=$work gmsh -2 -format msh41 "$root/meshes/geo/l_shape_graded.geo" -o "$work/2d-gmsh-graded.msh" >/dev/null 2>&1
  HOME=$work gmsh -2 -format msh41 "$root/meshes/geo/square_with_holes.geo" -o "$work/2d-gmsh-holes.msh" >/dev/null 2>&1
  HOME=$work gmsh -3 -format msh41 "$root/meshes/geo/ball.geo" -o "$work/3d-gmsh-ball.msh" >/dev/null 2>&1
fi

until_for() {  # MESH: T (the A15 block's cells are 4 units wide: a longer slab)
  case $1 in 3d-uniform*) echo 4 ;; *) echo 1 ;; esac
}

printf '%-16s %-12s %9s %7s %3s %10s %8s\n' mesh heuristic tents levels k per_v_t seconds
for mesh in ${MESHES:-1d-uniform.sm 1d-graded.sm 2d-uniform.sm 2d-graded.sm 2d-annulus.sm 2d-holes.sm 2d-gmsh-holes.msh 2d-gmsh-graded.msh 3d-uniform.sm 3d-gmsh-ball.msh}; do
  [ -f "$work/$mesh" ] || continue
  for heuristic in lowest-node lowest-apex face-angle max-volume; do
    report="$work/${mesh%.*}-$heuristic.json"
    "$tents" pitch "$work/$mesh" --until "$(until_for "$mesh")" --slope 1 --heuristic "$heuristic" \
      -o "$work/out.stm" --report "$report" -q || true
    /usr/bin/python3 - "$report" "${mesh%.*}" "$heuristic" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("%-16s %-12s %9d %7d %3d %10.2f %8.3f" % (sys.argv[2], sys.argv[3], r["tents"], r["levels"],
      r["k"], r["tents_per_vertex_per_unit_time"], r["wall_seconds"]))
PY
  done
done
rm -f "$work/out.stm"
