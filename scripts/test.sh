#!/usr/bin/env bash
# Sets up a fresh machine and passes every test:
#  1. the release build with all of ctest (unit, property, proofs, end-to-end, fuzz replays);
#  2. the ASan/UBSan build of the C++ unit and end-to-end tests;
#  3. the libFuzzer build (clang), each fuzzer for 30 seconds on its corpus.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/setup.sh"

release=$(bash "$top/scripts/build.sh" release)
(cd "$release" && ctest --output-on-failure -j 2)

san=$(bash "$top/scripts/build.sh" san)
(cd "$san" && ctest --output-on-failure -j 2 -L 'kernel|meshes|certify|cli')

if [ -f "$top/fuzz/CMakeLists.txt" ]; then
  fuzz=$(bash "$top/scripts/build.sh" fuzz)
  (cd "$fuzz" && ctest --output-on-failure -j 2 -L fuzz-smoke)
fi
