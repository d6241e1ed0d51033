#!/bin/sh
# check_assumptions.sh must fail on an Admitted proof, an Axiom, and a lemma that uses one,
# and name each of them; and pass on the same file without them.
# Usage: sh proofs/tests/check_rejects.sh
set -u
DIR=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$DIR/Model.v" "$DIR/Makefile" "$DIR/check_assumptions.sh" "$work/"
printf -- '-R . Tents\nModel.v\nBad.v\n' >"$work/_CoqProject"
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

cat >"$work/Bad.v" <<'V'
Require Import Tents.Model.
Lemma admitted_lemma : 1 = 2.
Proof. Admitted.
Axiom an_axiom : False.
Lemma uses_the_axiom : False. Proof. exact an_axiom. Qed.
Lemma honest : 1 = 1. Proof. reflexivity. Qed.
V
if sh "$work/check_assumptions.sh" >"$work/out" 2>&1; then
  fail "accepted an Admitted proof and an Axiom"
fi
for name in admitted_lemma an_axiom uses_the_axiom; do
  grep -q "Tents.Bad.$name:" "$work/out" || fail "did not name $name: $(cat "$work/out")"
done
grep -q "Tents.Bad.honest:" "$work/out" && fail "blamed the honest lemma"

cat >"$work/Bad.v" <<'V'
Require Import Tents.Model.
(* a comment may say Admitted or Axiom *)
Lemma honest : 1 = 1. Proof. reflexivity. Qed.
V
sh "$work/check_assumptions.sh" >"$work/out" 2>&1 || fail "rejected an honest file: $(cat "$work/out")"

[ "$failures" -eq 0 ] && echo "check_rejects: ok"
exit "$failures"
