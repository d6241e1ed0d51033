#!/usr/bin/env bash
# Sets up a fresh machine and passes every test: the release build with all of ctest
# (unit, property, proofs, end-to-end), then the ASan/UBSan build of the C++ tests.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/setup.sh"

release=$(bash "$top/scripts/build.sh" release)
(cd "$release" && ctest --output-on-failure -j 2)

san=$(bash "$top/scripts/build.sh" san)
(cd "$san" && ctest --output-on-failure -j 2 -L 'kernel|meshes|certify|cli')
