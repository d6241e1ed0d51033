#!/bin/sh
# Prints `Print Assumptions` for every main theorem of the Coq proofs (the table of
# README.md), so that the output recorded there can be regenerated.
# check_assumptions.sh checks every name of every file; this lists the main ones.
# Usage: sh proofs/print_assumptions.sh [--summary]   (builds the proofs first)
#   --summary: one line per theorem, "name: axioms" (the form in README.md)
set -e
DIR=$(cd "$(dirname "$0")" && pwd)
make -s -C "$DIR" >/dev/null

THEOREMS="
ApexFormula.apex_formula_1d
ApexFormula.causal_window_1d
ApexFormula.apex1_largest_causal
ApexFormula.causal1_convex
ApexFormula.grad_unique
ApexFormula.apex_formula_2d
ApexFormula.causal_window_2d
ApexFormula.apex_is_largest_causal
ApexFormula.causal2_convex
ApexFormula.affine_sq_convex
ApexFormula.causal_all_vertices
Lemma1_Validity.foot_strictly_inside
Lemma1_Validity.apex_above_base
Lemma1_Validity.apex_height_min_weight
Lemma1_Validity.apex_height_min_height
Lemma1_Validity.apex_height_paper_form
Lemma1_Validity.tent_volume
Lemma1_Validity.tent_volume_lower_bound
Lemma1_Validity.tent_apex_above_base
Lemma1_Validity.apex_above_base_1d
Lemma2_ConeSatisfaction.lemma2_corrected
Lemma2_ConeSatisfaction.apex_is_largest
Lemma2_ConeSatisfaction.lemma2_corrected_2d
Lemma2_ConeSatisfaction.apex2_is_largest
Lemma2_ConeSatisfaction.lemma2_tent_2d
Lemma2_ConeSatisfaction.counterexample_hypotheses
Lemma2_ConeSatisfaction.counterexample_violates
Lemma2_ConeSatisfaction.paper_lemma2_false
Lemma2_ConeSatisfaction.counterexample_alpha_hypotheses
Lemma3_KBound.tent_size
Lemma3_KBound.tent_simplices_from_star
Lemma3_KBound.tent_size_le_kmax
Lemma3_KBound.handshake
Lemma3_KBound.euler_edge_bound
Lemma3_KBound.average_degree_lt_6
Lemma3_KBound.some_vertex_degree_le_5
Theorem1_Termination.run_length_bound
Theorem1_Termination.no_infinite_run
Theorem1_Termination.run_length_bound_up
CertifierOrder.levels_go_up
CertifierOrder.level_lt_n
CertifierOrder.level_is_longest_path
CertifierOrder.order_perm
CertifierOrder.order_is_topological
CertifierOrder.order_nodup
"

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT INT TERM
F="$TMP/PrintAssumptions.v"
{
  for m in $(sed -n 's/^\([A-Za-z0-9_]*\)\.v$/\1/p' "$DIR/_CoqProject"); do
    echo "Require Tents.$m."
  done
  for t in $THEOREMS; do
    echo "Goal True. idtac \"== Tents.$t\". Abort."
    echo "Print Assumptions Tents.$t."
  done
} > "$F"
if [ "$1" = "--summary" ]; then
  coqc -q -R "$DIR" Tents "$F" | awk '
    /^== /{ if (name != "") print name ":" ax; name = substr($0, 4); ax = "" }
    /Closed under the global context/{ ax = " Closed under the global context" }
    /^[A-Za-z_]+\.[A-Za-z_]+( :|$)/{ ax = ax " " $1 }
    END{ print name ":" ax }'
else
  coqc -q -R "$DIR" Tents "$F"
fi
