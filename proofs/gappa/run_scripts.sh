#!/bin/sh
# Runs every plain Gappa script (*.g) of this directory; fails if Gappa cannot prove one.
# (The proofs in .v files are compiled by `make`; a .g script is the fallback form for a
# constant whose proof needs Gappa hints the Coq tactic does not take.)
# Usage: sh proofs/gappa/run_scripts.sh
DIR=$(cd "$(dirname "$0")" && pwd)
status=0
count=0
for f in "$DIR"/*.g; do
  [ -e "$f" ] || continue
  count=$((count + 1))
  if ! gappa "$f"; then
    echo "run_scripts: gappa did not prove $(basename "$f")"
    status=1
  fi
done
echo "run_scripts: $count Gappa scripts"
exit "$status"
