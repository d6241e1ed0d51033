#!/bin/sh
# Prints `Print Assumptions` for every main theorem of the Coq proofs (the table of
# README.md), so that the output recorded there can be regenerated.
# check_assumptions.sh checks every name of every file; this lists the main ones.
# Usage: sh proofs/print_assumptions.sh [--summary | --update-readme]   (builds the proofs first)
#   --summary: one line per theorem, "name: axioms" (the form in README.md)
#   --update-readme: writes that summary between the assumptions markers of README.md
set -e
DIR=$(cd "$(dirname "$0")" && pwd)
make -s -C "$DIR" >/dev/null

THEOREMS="
ApexFormula.apex_formula_1d ApexFormula.causal_window_1d ApexFormula.apex1_largest_causal
ApexFormula.causal1_convex ApexFormula.grad_unique ApexFormula.apex_formula_2d
ApexFormula.causal_window_2d ApexFormula.apex_is_largest_causal ApexFormula.causal2_convex
ApexFormula.affine_sq_convex ApexFormula.causal_all_vertices
Lemma1_Validity.foot_strictly_inside Lemma1_Validity.apex_above_base
Lemma1_Validity.apex_height_min_weight Lemma1_Validity.apex_height_min_height
Lemma1_Validity.apex_height_paper_form Lemma1_Validity.tent_volume
Lemma1_Validity.tent_volume_lower_bound Lemma1_Validity.tent_apex_above_base
Lemma1_Validity.apex_above_base_1d
Lemma1_Global.eps1d_pos Lemma1_Global.lemma1_global_1d Lemma1_Global.tent_area_1d
Lemma1_Global.lemma2_1d Lemma1_Global.eps_global_pos Lemma1_Global.lemma1_global_2d
Lemma1_Global.lemma12_global_2d Lemma1_Global.eps2d_pos Lemma1_Global.lemma12_mesh_2d
Lemma1_Global.tent_volume_2d Lemma1_Global.eps2d_tri1_ge
Lemma2_ConeSatisfaction.lemma2_corrected Lemma2_ConeSatisfaction.apex_is_largest
Lemma2_ConeSatisfaction.lemma2_corrected_2d Lemma2_ConeSatisfaction.apex2_is_largest
Lemma2_ConeSatisfaction.lemma2_tent_2d Lemma2_ConeSatisfaction.counterexample_hypotheses
Lemma2_ConeSatisfaction.counterexample_violates Lemma2_ConeSatisfaction.paper_lemma2_false
Lemma2_ConeSatisfaction.counterexample_alpha_hypotheses
Lemma2_Lipschitz.paper_apex1_slope_bound Lemma2_Lipschitz.paper_apex1_violation
Lemma2_Lipschitz.paper_apex1_tight_on_counterexample Lemma2_Lipschitz.paper_apex2_violation
Lemma2_Lipschitz.lowered_apex1_causal Lemma2_Lipschitz.lowered_apex1_largest
Lemma2_Lipschitz.lowering1_bound Lemma2_Lipschitz.lowered_apex2_causal
Lemma2_Lipschitz.lowered_apex2_is_corrected Lemma2_Lipschitz.lowering2_binding
Lemma2_Lipschitz.td_apex_causal Lemma2_Lipschitz.td_condition_sharp
Lemma2_Lipschitz.td2_condition_not_sufficient Lemma2_Lipschitz.td2_apex_causal

Lemma3_KSatisfaction.lemma3_k_satisfaction
Lemma3_KSatisfaction.outside_causal_or_lateral
Lemma3_KSatisfaction.lateral_boundary
Lemma3_KSatisfaction.tent_size
Lemma3_KSatisfaction.star_le_kmax
Lemma3_KSatisfaction.k_lower_bound
Lemma3_KSatisfaction.shared_face_causal
Lemma3_KSatisfaction.coupled_same_tent
Lemma3_KSatisfaction.adjacent_coupled
Lemma3_KSatisfaction.tent_is_coupled
Lemma3_KSatisfaction.coupled_iff_same_tent
Lemma3_KSatisfaction.star_le_degree_2d
Lemma3_KSatisfaction.lemma3_as_stated_2d
Lemma3_KSatisfaction.star_le_degree_1d
Lemma3_KSatisfaction.lemma3_as_stated_1d
Lemma3_KSatisfaction.degree_k_fails
Lemma3_KSatisfaction.paper_k_fails_3d
Lemma3_KSatisfaction.icosa_k
Lemma3_KSatisfaction.octa_k
Lemma4_Degree.star_double_count Lemma4_Degree.star_boundary_count
Lemma4_Degree.star_size_interior Lemma4_Degree.star_size_boundary
Lemma4_Degree.tent_size_interior Lemma4_Degree.tent_size_boundary
Lemma4_Degree.tent_size_le_max_deg Lemma4_Degree.lemma4_1d Lemma4_Degree.one_d_k_is_two
Lemma4_Degree.handshake Lemma4_Degree.faces_edges_count Lemma4_Degree.three_F_le_two_E
Lemma4_Degree.average_degree_lt_6 Lemma4_Degree.degree_sum_le_6V_minus_12
Lemma4_Degree.some_vertex_degree_le_5
Theorem1_Termination.run_length_bound Theorem1_Termination.no_infinite_run
Theorem1_Termination.run_length_bound_up
Theorem1_Verification.lowest_is_legal Theorem1_Verification.legal_base_exists
Theorem1_Verification.every_run_bounded Theorem1_Verification.every_run_good
Theorem1_Verification.stuck_means_done Theorem1_Verification.theorem1_terminates
Theorem1_Verification.theorem1_1d Theorem1_Verification.theorem1_1d_up
Theorem1_Verification.theorem1_2d Theorem1_Verification.theorem1_2d_up
Theorem1_Verification.example_path3_tight

Theorem1_Main.theorem1_as_stated_1d
Theorem1_Main.theorem1_as_stated_2d
Theorem1_Main.theorem1_path3
BoxCorner.convex_box_corner BoxCorner.convex_box_le_1 BoxCorner.convex_linear
BoxCorner.qform_convex BoxCorner.max_load_convex BoxCorner.box_causal_local
BoxRule.B1_box_causal BoxRule.B2_inv_kept BoxRule.B2_ceiling BoxRule.B3_progress
BoxRule.B3_apex_causal BoxRule.box_run_length BoxRule.box_run_good
BoxRule.theorem_B_reaches_T BoxRule.rt_theorem_B BoxRule.paper_rule_stalls_right_triangle
CoverageLine.balance_test CoverageLine.bottoms_eq_tops CoverageLine.depth_inside
CoverageLine.line_single_cover CoverageLine.segments_disjoint CoverageLine.segments_cover
Coverage1D.adjacent_same_depth Coverage1D.chain_same_depth Coverage1D.coverage_1d_domain
Coverage1D.coverage_1d Coverage1D.coverage_1d_bottoms Coverage1D.coverage_1d_no_volume
Coverage1D.triangle_area_by_sections Coverage1D.double_rejected
CertifierOrder.levels_go_up CertifierOrder.level_lt_n CertifierOrder.level_is_longest_path
CertifierOrder.order_perm CertifierOrder.order_is_topological CertifierOrder.order_nodup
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
summary() {
  coqc -q -R "$DIR" Tents "$F" | awk '
    function flush() { if (name != "") print name ":" (ax == "" ? " (none)" : ax) }
    /^== /{ flush(); name = substr($0, 4); ax = "" }
    /Closed under the global context/{ ax = " Closed under the global context" }
    /^[A-Za-z_]+\.[A-Za-z_]+( :|$)/{ a = $1; sub(/^.*\./, "", a); ax = ax " " a }
    END{ flush() }'
}
case "${1:-}" in
  --summary) summary ;;
  --update-readme)
    summary >"$TMP/summary.txt"
    README="$DIR/README.md"
    grep -q '^<!-- assumptions:begin -->$' "$README" || { echo "no assumptions markers in $README" >&2; exit 1; }
    awk -v summary="$TMP/summary.txt" '
      /^<!-- assumptions:begin -->$/ {
        print; print "```"; while ((getline line < summary) > 0) print line; print "```"; skip = 1; next }
      /^<!-- assumptions:end -->$/ { skip = 0 }
      !skip { print }' "$README" >"$TMP/README.md"
    cp "$TMP/README.md" "$README"
    echo "updated $README" ;;
  *) coqc -q -R "$DIR" Tents "$F" ;;
esac
