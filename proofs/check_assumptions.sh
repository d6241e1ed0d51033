#!/bin/sh
# Checks that every lemma, theorem and definition of the Coq proofs depends on no axiom
# beyond the standard library's real numbers: an `Admitted` proof, an `Axiom` or a
# `Parameter` shows up in `Print Assumptions` and fails this check.
# Every name comes from `Print Module` of each file of _CoqProject, so a new lemma is
# checked without being listed anywhere.
# Usage: sh proofs/check_assumptions.sh   (builds the proofs first; exit 1 on a violation)
set -e
DIR=$(cd "$(dirname "$0")" && pwd)
make -s -C "$DIR" >/dev/null

# The axioms of Coq.Reals (the classical Dedekind construction) and what the standard
# library's own developments of the reals use (Ratan needs classic).
ALLOWED='^(ClassicalDedekindReals\.sig_forall_dec|ClassicalDedekindReals\.sig_not_dec|FunctionalExtensionality\.functional_extensionality_dep|Classical_Prop\.classic)$'

MODULES=$(sed -n 's/^\([A-Za-z0-9_]*\)\.v$/\1/p' "$DIR/_CoqProject")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM

{
  for m in $MODULES; do echo "Require Tents.$m."; done
  for m in $MODULES; do echo "Print Module Tents.$m."; done
} >"$TMP/Modules.v"
coqc -q -R "$DIR" Tents "$TMP/Modules.v" >"$TMP/modules.txt"

# Print Module lists a module's items one per line at five spaces of indentation.
awk '
  /^Module$/ { getline; mod = $1; next }
  /^     (Parameter|Definition|Inductive|Record|Fixpoint) / {
    name = $2; sub(/[ :].*$/, "", name)
    if (name != "" && mod != "") print mod "." name
  }' "$TMP/modules.txt" | sort -u >"$TMP/names.txt"

{
  for m in $MODULES; do echo "Require Tents.$m."; done
  while read -r n; do
    echo "Goal True. idtac \"== Tents.$n\". Abort."
    echo "Print Assumptions Tents.$n."
  done <"$TMP/names.txt"
} >"$TMP/Assumptions.v"
coqc -q -R "$DIR" Tents "$TMP/Assumptions.v" >"$TMP/assumptions.txt"

checked=$(wc -l <"$TMP/names.txt")
bad=$(awk -v allowed="$ALLOWED" '
  /^== / { name = substr($0, 4); next }
  /^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)+ :/ || /^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)+$/ {
    ax = $1
    if (ax !~ allowed) print name ": " ax
  }' "$TMP/assumptions.txt")
for m in $MODULES; do
  if ! grep -q "^$m\\." "$TMP/names.txt"; then
    echo "check_assumptions: no names found in $m: the Print Module parser is broken" >&2
    exit 1
  fi
done
if [ -n "$bad" ]; then
  echo "check_assumptions: axioms beyond the standard reals:" >&2
  echo "$bad" >&2
  exit 1
fi
if grep -n -E '^[^(]*\b(Admitted|admit|Axiom|Conjecture|Hypotheses?[[:space:]]+[A-Za-z_]+[[:space:]]*:[[:space:]]*False)\b' "$DIR"/*.v; then
  echo "check_assumptions: Admitted/admit/Axiom in the sources" >&2
  exit 1
fi
echo "check_assumptions: $checked names in $(echo $MODULES | wc -w) files, no axiom beyond the standard reals"
