#!/bin/sh
# Pitches small slabs of every kind tents makes (1D, 2D, 3D; uniform, per-vertex and
# anisotropic cones; the 1D split) into OUTDIR and prints one compare.py CASE per line: each
# slab with its stored cones, and with --domain-volume (the space measure the pitch reports)
# and --k (the largest star).
# usage: pitch_cases.sh TENTS SOURCE_DIR OUTDIR
set -eu
tents=$1
src=$2
out=$3
mkdir -p "$out"
data=$src/meshes/data
"$tents" generate a15 --cells 1,1,1 -o "$out/a15.sm" >/dev/null
pitch() {  # NAME SPACE_MESH UNTIL FIELD...
  name=$1 mesh=$2 until=$3
  shift 3
  "$tents" pitch "$mesh" --until "$until" "$@" -o "$out/$name.stm" --report "$out/$name.json" -q
  measure=$(sed -n 's/.*"space_measure": "\([^"]*\)".*/\1/p' "$out/$name.json")
  star=$(sed -n 's/.*"largest_star": \([0-9]*\).*/\1/p' "$out/$name.json")
  echo "$out/$name.stm"
  echo "$out/$name.stm::--domain-volume::$measure::--k::$star"
}
pitch interval-slope1 "$data/interval-10.sm" 1 --slope 1
pitch interval-wave3 "$data/interval-10.sm" 1/2 --wave-speed 3
pitch interval-split "$data/interval-10.sm" 1 --slope 1 --split
pitch interval-ramp "$data/interval-10.sm" 1 --field ramp:1,0.5
pitch interval-box "$data/interval-10.sm" 1 --slope 0.7 --mode box
pitch strip-slope1 "$data/strip-equilateral.sm" 1/2 --slope 1
pitch strip-aniso "$data/strip-equilateral.sm" 1/4 --field aniso:1,0.5,0.3
pitch strip-layered "$data/strip-equilateral.sm" 1/4 --field layered:1,0.5,0.5,0.2
pitch hexagon-wave2 "$data/hexagon.off" 1/2 --wave-speed 2
pitch star-slope1 "$data/icosahedron-star.sm" 1/2 --slope 1
pitch star-aniso "$data/icosahedron-star.sm" 1/4 --field aniso:1,0.7,0.5
pitch a15-slope1 "$out/a15.sm" 0.3 --slope 1
# The stored cones replaced by a stricter and a looser uniform one: verdicts change.
echo "$out/interval-slope1.stm::--slope::1/2"
echo "$out/interval-slope1.stm::--slope::2::--k::1"
echo "$out/strip-slope1.stm::--wave-speed::2"
echo "$out/star-slope1.stm::--slope::0.9"
