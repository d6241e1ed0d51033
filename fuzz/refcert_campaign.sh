#!/bin/sh
# The differential campaign between `tents certify` and `tents-refcert` (the certifier's
# rules in Coq, extracted; proofs/refcert/README.md): the certifier's fuzz corpus decoded to
# .stm and the .stm reader's fuzz corpus, each with MUTATIONS random mutations
# (proofs/refcert/campaign.py), fed to both; every disagreement is listed and fails the run.
# usage: fuzz/refcert_campaign.sh TENTS TENTS_REFCERT [MUTATIONS [OUTDIR [SEED]]]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
tents=$1
refcert=$2
mutations=${3:-10}
out=${4:-$(mktemp -d)}
seed=${5:-13}
mkdir -p "$out"
python3 "$here/proofs/refcert/campaign.py" "$here" "$out/cases" "$mutations" "$seed" > "$out/cases.list"
echo "refcert campaign: $(wc -l < "$out/cases.list") cases, $mutations mutations per corpus input, seed $seed"
exec python3 "$here/proofs/refcert/compare.py" "$tents" "$refcert" --quiet "@$out/cases.list"
