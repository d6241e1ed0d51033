#!/bin/sh
# check_assumptions.sh must fail on a theorem proved with Admitted or with an Axiom, and on an
# admit left in a lemma no theorem uses; and pass on the same files without them.
# Usage: sh proofs/gappa/tests/assumptions_reject.sh   (needs coqc, Flocq)
set -u
DIR=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$DIR/Binary64.v" "$DIR/Makefile" "$DIR/check_assumptions.sh" "$work/"
printf -- '-R . TentsGappa\nBinary64.v\nBad.v\n' >"$work/_CoqProject"
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

cat >"$work/Bad.v" <<'V'
From TentsGappa Require Import Binary64.
Theorem admitted_theorem : 1 = 2.
Proof. Admitted.
Axiom an_axiom : False.
Theorem uses_the_axiom : False. Proof. exact an_axiom. Qed.
Theorem honest : 1 = 1. Proof. reflexivity. Qed.
V
if sh "$work/check_assumptions.sh" >"$work/out" 2>&1; then fail "accepted Admitted and an Axiom"; fi
for name in admitted_theorem uses_the_axiom; do
  grep -q "Bad.$name:" "$work/out" || fail "did not name $name: $(cat "$work/out")"
done
grep -q "Bad.honest:" "$work/out" && fail "blamed the honest theorem"

cat >"$work/Bad.v" <<'V'
From TentsGappa Require Import Binary64.
Lemma unused : 1 = 2. Proof. admit. Admitted.
Theorem honest : 1 = 1. Proof. reflexivity. Qed.
V
if sh "$work/check_assumptions.sh" >"$work/out" 2>&1; then fail "accepted an unused admitted lemma"; fi

cat >"$work/Bad.v" <<'V'
From TentsGappa Require Import Binary64.
(* a comment may say Admitted, admit or Axiom *)
Theorem honest : 1 = 1. Proof. reflexivity. Qed.
V
sh "$work/check_assumptions.sh" >"$work/out" 2>&1 || fail "rejected an honest file: $(cat "$work/out")"

[ "$failures" -eq 0 ] && echo "assumptions_reject: ok"
exit "$failures"
