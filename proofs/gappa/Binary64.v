(* The model every proof of this directory shares: IEEE 754 binary64, round to nearest even,
   each operation rounded on its own (the project compiles with -ffp-contract=off: no FMA).

   Flocq's format FLT_exp (-1074) 53 is the set of binary64 numbers with gradual underflow
   and no upper exponent bound: it agrees with IEEE arithmetic as long as nothing overflows,
   which the statements of the other files bound separately (each states the ranges for which
   no intermediate result reaches 2^1024).

   The constants below are those of kernel/include/tents/number/filtered.hpp, under the same
   names; check_constants.py reads the right-hand sides of these Definitions and compares
   them with the C++ literals (constants.txt says which file holds which constant).

   Here: the rounding-error facts the filter's bounds rest on, proved from Flocq's lemmas:
   - rnd_sum_error: a sum of two doubles is off by at most u |fl(a + b)| (no underflow term:
     a sum that would fall below 2^-1021 is exact);
   - rnd_error: any rounding is off by at most u |fl(x)| + 2^-1075;
   - half_ulp_le_rnd_u: from 2^-1021 on, half an ulp of v is at most fl(u |v|), so the
     computed u |v| covers the rounding error of the operation that produced v. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Plus_error Mult_error.
Open Scope R_scope.

Notation binary64 := (FLT_exp (-1074) 53).
Notation F := (generic_format radix2 binary64).
Notation rnd := (round radix2 binary64 ZnearestE).

Global Instance binary64_precision : Prec_gt_0 53.
Proof. reflexivity. Qed.

(* 2^e is a double from 2^-1074 on. *)
Ltac fmt_bpow := apply generic_format_FLT_bpow; [exact _ | lia].

(* filtered.hpp, filtered_detail *)
Definition kUnitRoundoff : R := bpow radix2 (-53).
Definition kUnderflow : R := bpow radix2 (-1074).
Definition kInflate : R := 1 + bpow radix2 (-49).

Lemma u_value : kUnitRoundoff = / 9007199254740992.
Proof. unfold kUnitRoundoff; simpl bpow; f_equal. Qed.

Lemma kInflate_value : kInflate = 1 + 16 * kUnitRoundoff.
Proof.
  unfold kInflate, kUnitRoundoff.
  replace (-49)%Z with (4 + -53)%Z by reflexivity.
  rewrite bpow_plus; simpl; lra.
Qed.

Lemma eta_pos : 0 < kUnderflow.
Proof. apply bpow_gt_0. Qed.

Lemma bpow_below (k : Z) : bpow radix2 (k - 1074) = bpow radix2 k * kUnderflow.
Proof. unfold kUnderflow; rewrite <- bpow_plus; f_equal; lia. Qed.

Lemma F_kUnderflow_multiple (k : Z) : (0 <= k)%Z -> F (bpow radix2 k * kUnderflow).
Proof. intros; rewrite <- bpow_below; fmt_bpow. Qed.

Lemma rnd_F (x : R) : F (rnd x).
Proof. apply generic_format_round; auto with typeclass_instances. Qed.

Lemma rnd_exact (x : R) : F x -> rnd x = x.
Proof. apply round_generic; auto with typeclass_instances. Qed.

Lemma rnd_monotone (x y : R) : x <= y -> rnd x <= rnd y.
Proof. apply round_le; auto with typeclass_instances. Qed.

Lemma rnd_nonneg (x : R) : 0 <= x -> 0 <= rnd x.
Proof.
  intros H; apply round_ge_generic; auto with typeclass_instances; apply generic_format_0.
Qed.

Lemma rnd_ge_F (x y : R) : F x -> x <= y -> x <= rnd y.
Proof. intros; apply round_ge_generic; auto with typeclass_instances. Qed.

(* From 2^-1022 on, half an ulp is at most u times the magnitude. *)
Lemma half_ulp_normal (v : R) :
  bpow radix2 (-1022) <= Rabs v -> /2 * ulp radix2 binary64 v <= kUnitRoundoff * Rabs v.
Proof.
  intros Hv.
  assert (H := ulp_FLT_le radix2 (-1074) 53 v).
  replace (-1074 + 53 - 1)%Z with (-1022)%Z in H by reflexivity.
  specialize (H Hv).
  replace (1 - 53)%Z with (1 + -53)%Z in H by reflexivity.
  rewrite bpow_plus in H; simpl (bpow radix2 1) in H.
  unfold kUnitRoundoff; simpl (IZR (Zaux.radix_val radix2)) in H. lra.
Qed.

Lemma error_half_ulp (x : R) :
  Rabs (rnd x - x) <= /2 * ulp radix2 binary64 (rnd x).
Proof. apply error_le_half_ulp_round; auto with typeclass_instances. Qed.

Theorem rnd_sum_error (a b : R) :
  F a -> F b -> Rabs (rnd (a + b) - (a + b)) <= kUnitRoundoff * Rabs (rnd (a + b)).
Proof.
  intros Fa Fb.
  destruct (Rle_lt_dec (Rabs (a + b)) (bpow radix2 (53 + -1074))) as [Hs | Hl].
  - rewrite rnd_exact by (apply FLT_format_plus_small; [exact _ | exact Fa | exact Fb | exact Hs]).
    unfold Rminus; rewrite Rplus_opp_r, Rabs_R0.
    apply Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos].
  - assert (Hn : bpow radix2 (-1022) <= Rabs (rnd (a + b))).
    { apply abs_round_ge_generic; auto with typeclass_instances.
      fmt_bpow.
      apply Rle_trans with (2 := Rlt_le _ _ Hl); apply bpow_le; lia. }
    eapply Rle_trans; [apply error_half_ulp | apply half_ulp_normal; exact Hn].
Qed.

Theorem rnd_error (x : R) :
  Rabs (rnd x - x) <= kUnitRoundoff * Rabs (rnd x) + kUnderflow / 2.
Proof.
  assert (Hu : 0 <= kUnitRoundoff * Rabs (rnd x))
    by (apply Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos]).
  destruct (Rle_lt_dec (bpow radix2 (-1022)) (Rabs (rnd x))) as [Hn | Hs].
  - eapply Rle_trans; [apply error_half_ulp | ].
    assert (H := half_ulp_normal _ Hn); assert (H' := eta_pos); lra.
  - eapply Rle_trans; [apply error_half_ulp | ].
    rewrite ulp_FLT_small; [ | exact _ | eapply Rlt_trans; [exact Hs | apply bpow_lt; lia]].
    unfold kUnderflow; lra.
Qed.

(* The two directions used for non-negative quantities (error terms). *)
Corollary rnd_sum_lower (a b : R) :
  F a -> F b -> 0 <= a + b -> a + b <= (1 + kUnitRoundoff) * rnd (a + b).
Proof.
  intros Fa Fb Hp.
  assert (H := rnd_sum_error a b Fa Fb).
  assert (Hr := rnd_nonneg _ Hp).
  rewrite (Rabs_pos_eq (rnd (a + b))) in H by exact Hr.
  apply Rabs_le_inv in H; lra.
Qed.

Corollary rnd_lower (x : R) :
  0 <= x -> x <= (1 + kUnitRoundoff) * rnd x + kUnderflow / 2.
Proof.
  intros Hp.
  assert (H := rnd_error x).
  rewrite (Rabs_pos_eq (rnd x)) in H by (apply rnd_nonneg; exact Hp).
  apply Rabs_le_inv in H; lra.
Qed.

(* The computed u |v| covers half an ulp of v once |v| >= 2^-1021 (below, the tie
   u |v| = 2^-1075 may round to 0). *)
Theorem half_ulp_le_rnd_u (v : R) :
  bpow radix2 (-1021) <= Rabs v -> /2 * ulp radix2 binary64 v <= rnd (kUnitRoundoff * Rabs v).
Proof.
  intros Hv.
  assert (Nz : v <> 0).
  { intros Z; rewrite Z, Rabs_R0 in Hv; generalize (bpow_gt_0 radix2 (-1021)); lra. }
  assert (Hm : bpow radix2 (mag radix2 v - 1) <= Rabs v) by (apply bpow_mag_le; exact Nz).
  assert (He : (-1020 <= mag radix2 v)%Z).
  { destruct (Z_le_gt_dec (-1020) (mag radix2 v)) as [h | h]; [exact h | exfalso].
    assert (Hlt := bpow_mag_gt radix2 v).
    assert (bpow radix2 (mag radix2 v) <= bpow radix2 (-1021)) by (apply bpow_le; lia).
    lra. }
  rewrite ulp_neq_0 by exact Nz.
  unfold cexp, FLT_exp; rewrite Z.max_l by lia.
  replace (/2 * bpow radix2 (mag radix2 v - 53))
    with (bpow radix2 (mag radix2 v - 54)).
  2: { replace (mag radix2 v - 53)%Z with (1 + (mag radix2 v - 54))%Z by ring.
       rewrite bpow_plus; simpl; lra. }
  apply rnd_ge_F; [fmt_bpow | ].
  replace (mag radix2 v - 54)%Z with (-53 + (mag radix2 v - 1))%Z by ring.
  rewrite bpow_plus; unfold kUnitRoundoff.
  apply Rmult_le_compat_l; [apply bpow_ge_0 | exact Hm].
Qed.

(* x 2^k is exact unless it falls below the normal range. *)
Theorem scale_exact (x : R) (k : Z) :
  F x -> bpow radix2 (-1022) <= Rabs (x * bpow radix2 k) -> F (x * bpow radix2 k).
Proof.
  intros Fx H.
  assert (Nz : x <> 0).
  { intros Z; rewrite Z, Rmult_0_l, Rabs_R0 in H; generalize (bpow_gt_0 radix2 (-1022)); lra. }
  apply mult_bpow_exact_FLT; auto.
  assert (Hlt := bpow_mag_gt radix2 (x * bpow radix2 k)).
  rewrite mag_mult_bpow in Hlt by exact Nz.
  destruct (Z_le_gt_dec (-1074 + 53 - mag radix2 x) k) as [h | h]; [exact h | exfalso].
  assert (bpow radix2 (mag radix2 x + k) <= bpow radix2 (-1022)) by (apply bpow_le; lia).
  lra.
Qed.
