#!/bin/sh
# Every Theorem of the filter proofs depends on no axiom beyond those of the standard
# library's real numbers (the same set as proofs/check_assumptions.sh allows): an Admitted
# proof or an Axiom it uses shows up in Print Assumptions and fails this check. The Lemmas
# are covered through the Theorems that use them, and no file may say Admitted, admit, Axiom,
# Parameter or Conjecture outside a comment (an unused lemma is checked that way).
# Usage: sh proofs/gappa/check_assumptions.sh   (builds the proofs first; exit 1 on a violation)
set -e
DIR=$(cd "$(dirname "$0")" && pwd)
make -s -C "$DIR" >/dev/null
ALLOWED='^(ClassicalDedekindReals\.sig_forall_dec|ClassicalDedekindReals\.sig_not_dec|FunctionalExtensionality\.functional_extensionality_dep|Classical_Prop\.classic)$'
MODULES=$(sed -n 's/^\([A-Za-z0-9_]*\)\.v$/\1/p' "$DIR/_CoqProject")
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
{
  for m in $MODULES; do echo "From TentsGappa Require $m."; done
  for m in $MODULES; do
    sed -n 's/^\(Theorem\)[[:space:]]\+\([A-Za-z0-9_'"'"']*\).*/\2/p' "$DIR/$m.v" |
      while read -r n; do
        echo "Goal True. idtac \"==NAME TentsGappa.$m.$n\". Abort."
        echo "Print Assumptions TentsGappa.$m.$n."
      done
  done
} >"$TMP/All.v"
coqc -q -R "$DIR" TentsGappa "$TMP/All.v" >"$TMP/out.txt"
/usr/bin/python3 - "$TMP/out.txt" "$ALLOWED" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
allowed = re.compile(sys.argv[2])
bad, count = [], 0
for block in re.split(r"^==NAME ", text, flags=re.M)[1:]:
    name, _, body = block.partition("\n")
    count += 1
    axioms = re.findall(r"^(\S+) :", body.split("Axioms:", 1)[1], flags=re.M) if "Axioms:" in body else []
    extra = [a for a in axioms if not allowed.match(a)]
    if extra:
        bad.append("%s: %s" % (name.strip(), ", ".join(extra)))
if count == 0:
    bad.append("no theorem found")
for b in bad:
    print("assumption not allowed: " + b)
if not bad:
    print("check_assumptions: %d theorems, only the standard reals' axioms" % count)
sys.exit(1 if bad else 0)
PY
# Outside comments (Coq comments nest): no admitted proof, no axiom.
/usr/bin/python3 - "$DIR" $MODULES <<'PY'
import re, sys
bad = []
for m in sys.argv[2:]:
    text = open("%s/%s.v" % (sys.argv[1], m), encoding="utf-8").read()
    while True:
        new = re.sub(r"\(\*(?:(?!\(\*|\*\)).)*\*\)", " ", text, flags=re.S)
        if new == text:
            break
        text = new
    for w in re.findall(r"\b(Admitted|admit|Axiom|Parameter|Conjecture)\b", text):
        bad.append("%s.v: %s" % (m, w))
for b in bad:
    print("not allowed: " + b)
sys.exit(1 if bad else 0)
PY
