#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy at the root) on the sources of kernel/ and verify/; prints
# the warnings and exits 1 if there are any. Needs a configured build (compile_commands.json).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build/release}
files=$(cd "$top" && git ls-files 'kernel/src/*.cpp' 'verify/certify/src/*.cpp' 'verify/support/src/*.cpp')
out=$(cd "$top" && printf '%s\n' $files | xargs -P 2 -n 4 clang-tidy -p "$build" --quiet 2>/dev/null || true)
warnings=$(printf '%s\n' "$out" | grep -c 'warning:' || true)
printf '%s\n' "$out" | grep -A3 'warning:' || true
echo "clang-tidy: $warnings warnings"
[ "$warnings" -eq 0 ]
