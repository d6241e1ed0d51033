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

# Logical names: refcert/RefCert.v is the module Tents.refcert.RefCert.
MODULES=$(sed -n 's#^\(\([A-Za-z0-9_]*/\)*[A-Za-z0-9_]*\)\.v$#\1#p' "$DIR/_CoqProject" | tr / .)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM

{
  for m in $MODULES; do echo "Require Tents.$m."; done
  for m in $MODULES; do
    echo "Goal True. idtac \"==MODULE $m\". Abort."
    echo "Print Module Tents.$m."
  done
} >"$TMP/Modules.v"
coqc -q -R "$DIR" Tents "$TMP/Modules.v" >"$TMP/modules.txt"

# Print Module prints a module's items (one per line, or all on one line when short);
# every item starts with its keyword, which no identifier or term can contain.
/usr/bin/python3 - "$TMP/modules.txt" >"$TMP/names.txt" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
names = set()
for block in re.split(r"^==MODULE ", text, flags=re.M)[1:]:
    module, _, body = block.partition("\n")
    for name in re.findall(r"(?:^|\s)(?:Parameter|Definition|Inductive|CoInductive|Record|Fixpoint|CoFixpoint|Axiom)\s+([A-Za-z_][A-Za-z0-9_']*)", body):
        names.add(module.strip() + "." + name)
print("\n".join(sorted(names)))
PY

# One term that mentions every name: its assumptions are the union of theirs, so one
# traversal decides the common case; the per-name listing below only names the culprits.
{
  for m in $MODULES; do echo "Require Tents.$m."; done
  echo "Definition every_name : True."
  echo "Proof."
  while read -r n; do echo "  pose proof (@Tents.$n) as _."; done <"$TMP/names.txt"
  echo "  exact I."
  echo "Defined."
  echo "Print Assumptions every_name."
} >"$TMP/Union.v"
coqc -q -R "$DIR" Tents "$TMP/Union.v" >"$TMP/union.txt"

per_name() {
  {
    for m in $MODULES; do echo "Require Tents.$m."; done
    while read -r n; do
      echo "Goal True. idtac \"== Tents.$n\". Abort."
      echo "Print Assumptions Tents.$n."
    done <"$TMP/names.txt"
  } >"$TMP/Assumptions.v"
  coqc -q -R "$DIR" Tents "$TMP/Assumptions.v" >"$TMP/assumptions.txt"
}

checked=$(wc -l <"$TMP/names.txt")
axioms_of() {
  awk -v allowed="$ALLOWED" '
    /^== / { name = substr($0, 4); next }
    /^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)+ :/ || /^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)+$/ {
      if ($1 !~ allowed) print (name == "" ? "" : name ": ") $1
    }' "$1"
}
bad=$(axioms_of "$TMP/union.txt")
if [ -n "$bad" ]; then
  per_name
  bad=$(axioms_of "$TMP/assumptions.txt")
fi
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
# Belt and braces for names Print Module does not list (nested modules): the sources
# themselves, comments (nested, as Coq's) and strings removed.
# Every source of _CoqProject (refcert/ too) and every other .v beside them.
SOURCES=$(cd "$DIR" && ls *.v $(sed -n 's/^\(.*\.v\)$/\1/p' _CoqProject) refcert/Extract.v 2>/dev/null | sort -u)
if ! (cd "$DIR" && /usr/bin/python3 - $SOURCES) <<'PY'
import re, sys
bad = 0
for path in sys.argv[1:]:
    text = open(path, encoding="utf-8").read()
    out, depth, i = [], 0, 0
    while i < len(text):
        if text.startswith("(*", i):
            depth, i = depth + 1, i + 2
        elif depth and text.startswith("*)", i):
            depth, i = depth - 1, i + 2
        elif not depth and text[i] == '"':
            j = text.find('"', i + 1)
            i = len(text) if j < 0 else j + 1
        else:
            out.append(text[i] if not depth or text[i] == "\n" else " ")
            i += 1
    for n, line in enumerate("".join(out).splitlines(), 1):
        if re.search(r"\b(Admitted|admit|Axiom|Axioms|Conjecture|Parameter|Parameters)\b", line):
            print(f"{path}:{n}: {line.strip()}")
            bad = 1
sys.exit(bad)
PY
then
  echo "check_assumptions: Admitted/admit/Axiom/Parameter in the sources" >&2
  exit 1
fi
echo "check_assumptions: $checked names in $(echo $MODULES | wc -w) files, no axiom beyond the standard reals"
