#!/bin/sh
# check_constants.py must fail, naming the constant, when a C++ filter constant differs from
# the proved one (either side changed alone), when a header gains a constant without a proof,
# when a listed proof is not run by the tests, and when a required header is missing; and it
# must pass on an unchanged copy.
# Usage: sh proofs/gappa/tests/check_rejects.sh
set -u
DIR=$(cd "$(dirname "$0")/.." && pwd)
ROOT=$(cd "$DIR/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# A copy of what the checker reads: the headers of constants.txt, the proof directory.
fresh() {
  rm -rf "$work/root"
  mkdir -p "$work/root/proofs/gappa" "$work/root/kernel/include/tents/number"
  cp "$DIR"/*.v "$DIR/_CoqProject" "$DIR/constants.txt" "$DIR/check_constants.py" \
    "$work/root/proofs/gappa/"
  for g in "$DIR"/*.g; do [ -f "$g" ] && cp "$g" "$work/root/proofs/gappa/"; done
  for h in $(sed 's/#.*//' "$DIR/constants.txt" | awk 'NF == 3 { print $2 }' | sort -u); do
    mkdir -p "$(dirname "$work/root/$h")"
    cp "$ROOT/$h" "$work/root/$h"
  done
  if [ -f "$ROOT/kernel/include/tents/predicates/filter_constants.hpp" ]; then
    mkdir -p "$work/root/kernel/include/tents/predicates"
    cp "$ROOT/kernel/include/tents/predicates/filter_constants.hpp" \
      "$work/root/kernel/include/tents/predicates/"
  fi
}
check() { /usr/bin/python3 "$work/root/proofs/gappa/check_constants.py" --root "$work/root" "$@" \
  >"$work/out" 2>&1; }
hpp="$work/root/kernel/include/tents/number/filtered.hpp"
fo="$work/root/verify/certify/src/fast_orientation.hpp"
# On a fresh copy, `sed -i EDIT FILE` must change FILE (else the test itself is wrong), and
# the checker must then fail and name NAME. Usage: rejects FILE EDIT NAME WHAT
rejects() {
  fresh
  cp "$1" "$work/before"
  sed -i "$2" "$1"
  cmp -s "$1" "$work/before" && fail "the test's edit for $4 did not apply"
  if check; then fail "accepted $4"; fi
  grep -q -- "$3" "$work/out" || fail "did not name $3: $(cat "$work/out")"
}

fresh
check || fail "rejected the unchanged sources: $(cat "$work/out")"
# A constant listed as UNPROVED passes but is named on every run.
if grep -q ' UNPROVED' "$DIR/constants.txt"; then
  grep -q 'NOT PROVED' "$work/out" || fail "did not name the unproved constants: $(cat "$work/out")"
fi

# The C++ constant changed alone (a larger inflation: 1 + 2^-48).
rejects "$hpp" 's/kInflate = 1.0 + 0x1p-49;/kInflate = 1.0 + 0x1p-48;/' kInflate \
  "kInflate = 1 + 2^-48 against the proved 1 + 2^-49"

# The same constant written differently but equal is fine (the values are compared).
fresh
sed -i 's/kUnitRoundoff = 0x1p-53;/kUnitRoundoff = 1.1102230246251565e-16;/' "$hpp"
check || fail "rejected an equal decimal spelling of 2^-53: $(cat "$work/out")"

# The proof changed alone.
rejects "$work/root/proofs/gappa/FilteredScaled.v" \
  's/Definition kScaledUnderflow : R := bpow radix2 (-1072)./Definition kScaledUnderflow : R := bpow radix2 (-1073)./' \
  kScaledUnderflow "a proof of 2^-1073 for kScaledUnderflow = 2^-1072"

# A derived constant whose C++ expression rounds is compared by the value C++ computes.
rejects "$hpp" 's/kProductUnderflow = 8 \* kUnderflow;/kProductUnderflow = 8 * kUnderflow \/ 3;/' \
  kProductUnderflow "kProductUnderflow = 8 kUnderflow / 3"

# A new constant of the filter with no proof.
rejects "$hpp" 's/^inline constexpr double kUnderflow = 0x1p-1074;/&\ninline constexpr double kNewSlack = 0x1p-60;/' \
  "kNewSlack has no proof" "a constant without a proof"

# A listed proof that the tests do not run.
rejects "$work/root/proofs/gappa/_CoqProject" '/FilteredScaled.v/d' "not run by the proof tests" \
  "a proof missing from _CoqProject"

# A header the build requires (the semi-static constants) that is missing.
fresh
if check --require kernel/include/tents/predicates/no_such_constants.hpp \
  --scan kernel/include/tents/predicates/no_such_constants.hpp; then
  fail "accepted a missing required header"
fi

# A semi-static constant in a new predicates header: unlisted it fails, listed with its
# proof (Orient2.v proves 2^-48) it passes, with another value it fails.
fresh
sc="$work/root/kernel/include/tents/predicates/filter_constants.hpp"
mkdir -p "$(dirname "$sc")"
printf '#pragma once\nnamespace tents {\ninline constexpr double kOrient2Scaled = 0x1p-48;\n}\n' >"$sc"
if check; then fail "accepted an unlisted semi-static constant"; fi
grep -q "kOrient2Scaled has no proof" "$work/out" || fail "did not name kOrient2Scaled: $(cat "$work/out")"
echo "kOrient2Scaled kernel/include/tents/predicates/filter_constants.hpp proofs/gappa/Orient2.v" \
  >>"$work/root/proofs/gappa/constants.txt"
check || fail "rejected kOrient2Scaled listed with its proof: $(cat "$work/out")"
sed -i 's/0x1p-48/0x1p-47/' "$sc"
if check; then fail "accepted kOrient2Scaled = 2^-47 against the proved 2^-48"; fi

# The certifier's orientation filter (verify/certify/src/fast_orientation.hpp, scanned
# although outside the kernel's headers): a changed bound fails, and so does a new constant.
rejects "$fo" 's/kOrientationFilterBound = 0x1p-49;/kOrientationFilterBound = 0x1p-48;/' \
  kOrientationFilterBound "kOrientationFilterBound = 2^-48 against the proved 2^-49"
rejects "$fo" 's/^inline constexpr double kOrientationFilterBound = 0x1p-49;/&\ninline constexpr double kOrientationSlack = 0x1p-60;/' \
  "kOrientationSlack has no proof" "an unlisted constant in fast_orientation.hpp"

[ "$failures" -eq 0 ] && echo "check_rejects: ok"
exit "$failures"
