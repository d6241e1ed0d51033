#!/usr/bin/env bash
# Sets up a fresh machine and runs the main job on a bundled mesh: pitch tents on an acute
# 2D mesh up to t = 1 with wave speed 2, certify the result independently, and write the
# slab for ParaView (demo-out/slab.vtu) with the reports beside it.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/setup.sh"
release=$(bash "$top/scripts/build.sh" release)
tents="$release/bin/tents"
out="$top/demo-out"
mkdir -p "$out"
mesh="$top/meshes/data/strip-equilateral.sm"
"$tents" pitch "$mesh" --until 1 --wave-speed 2 -o "$out/slab.stm" --report "$out/pitch.json" --certify
"$tents" pitch "$mesh" --until 1 --wave-speed 2 -o "$out/slab.vtu" --quiet
"$tents" certify "$out/slab.stm" --wave-speed 2 --k 6 --report "$out/certificate.json" --order "$out/order.txt"
echo "demo: wrote $out/slab.vtu (open in ParaView), $out/pitch.json, $out/certificate.json, $out/order.txt"
