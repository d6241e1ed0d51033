#!/usr/bin/env bash
# Remakes the pictures of docs/gallery (docs/render.md) from the bundled meshes.
# Usage: docs/gallery/make_gallery.sh TENTS_BINARY [PNG_DIR]
# With PNG_DIR, each SVG is also rendered by headless Chromium (Debian package chromium)
# to PNG_DIR/NAME.png, the way a browser shows it: look at those before committing.
set -eu
tents=$1
png_dir=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1D x TIME: slope 1/2 on the left, 2 on the right (a smooth layer at x = 0.5).
"$tents" pitch "$root/meshes/data/interval-10.sm" --until 1 --field layered:0.5,2,0.5,0.2 \
  -o "$work/layered.stm" -q
"$tents" render "$work/layered.stm" --title "1D x TIME on interval-10: slope 1/2 for x < 0.4, 2 for x > 0.6" \
  -o "$here/slab-1d-layered.svg" -q
# The same interval with the tents split along their causal diagonal, by group.
"$tents" pitch "$root/meshes/data/interval-10.sm" --until 1 --slope 1 --split -o "$work/split.stm" -q
"$tents" render "$work/split.stm" --color-by group \
  --title "1D x TIME: tents split along the causal diagonal, by group" -o "$here/slab-1d-split.svg" -q
# 2D x TIME on the equilateral strip, coloured by time.
"$tents" pitch "$root/meshes/data/strip-equilateral.sm" --until 1 --slope 1 -o "$work/strip.stm" -q
"$tents" render "$work/strip.stm" --color-by time \
  --title "2D x TIME: tents on the equilateral strip, slope 1" -o "$here/slab-2d-strip.svg" -q
# The same slab as five successive fronts, by level.
"$tents" render "$work/strip.stm" --fronts 5 \
  --title "2D x TIME: five successive fronts on the equilateral strip" \
  -o "$here/slab-2d-fronts.svg" -q
# A Gmsh mesh with non-acute triangles (the paper's mode refuses it; --mode box takes it).
HOME=$work gmsh -2 -format msh41 "$root/meshes/geo/l_shape_graded.geo" -o "$work/l_shape.msh" \
  >"$work/gmsh.log" 2>&1
"$tents" render "$work/l_shape.msh" --space \
  --title "Space mesh: the graded L-shape (Gmsh), non-acute triangles marked" \
  -o "$here/mesh-l-shape.svg" -q

if [ -n "$png_dir" ]; then
  mkdir -p "$png_dir"
  for svg in "$here"/*.svg; do
    name=$(basename "$svg" .svg)
    chromium --headless --disable-gpu --no-sandbox --screenshot="$png_dir/$name.png" \
      --window-size=1000,760 "file://$svg" >/dev/null 2>&1
  done
fi
ls -l "$here"/*.svg
