#!/usr/bin/env bash
# Configures and builds one flavour: release (default), debug-san (ASan + UBSan) or fuzz
# (clang, libFuzzer). Usage: scripts/build.sh [release|san|fuzz] [extra cmake args...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
flavour=${1:-release}
shift || true
jobs=${JOBS:-2}
case "$flavour" in
  release)
    dir="$top/build/release"
    cmake -S "$top" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTENTS_WERROR=ON "$@" >/dev/null ;;
  san)
    dir="$top/build/san"
    cmake -S "$top" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTENTS_SANITIZE=ON \
      -DTENTS_BUILD_BENCH=OFF -DTENTS_BUILD_PROPERTIES=OFF -DTENTS_BUILD_FUZZ_REPLAY=OFF \
      -DTENTS_WERROR=ON "$@" >/dev/null ;;
  fuzz)
    dir="$top/build/fuzz"
    CC=clang CXX=clang++ cmake -S "$top" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DTENTS_BUILD_FUZZ=ON -DTENTS_BUILD_TESTS=OFF -DTENTS_BUILD_BENCH=OFF "$@" >/dev/null ;;
  *)
    echo "usage: scripts/build.sh [release|san|fuzz]" >&2
    exit 2 ;;
esac
cmake --build "$dir" -j "$jobs" >&2  # the log on stderr; stdout names the build folder
echo "$dir"
