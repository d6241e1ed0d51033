(* filtered.hpp, scaled(x, factor) with factor = 2^k, and the shrinking step of
   certain_sign_of_difference; certain_sign.

   C++ (after the fix of this change, `<=` where there was `<`):
         r = {x.value * factor, x.error * factor};
         value_rounded = x.value != 0 && fabs(r.value) <= kSmallestNormal;
         error_rounded = x.error != 0 && r.error <= kSmallestNormal;
         if (value_rounded || error_rounded) r.error = (r.error + kScaledUnderflow) * kInflate;
   with kSmallestNormal = 2^-1022 and kScaledUnderflow = 2^-1072.

   Statements, for a double x, a non-negative double e and a real X with |X - x| <= e:
   - scaled_sound_unflagged: when neither flag is raised, |X 2^k - fl(x 2^k)| <= fl(e 2^k);
   - scaled_sound_flagged: always (so in particular when a flag is raised)
       |X 2^k - fl(x 2^k)| <= fl(fl(fl(e 2^k) + 2^-1072) * kInflate);
   - scaled_strict_test_unsound: with the former test (`<` instead of `<=`) neither flag is
     raised for x = 1 - 2^-53, e = 0, k = -1022, yet fl(x 2^-1022) = 2^-1022 is off by
     2^-1075 from the exact x 2^-1022: the bound 0 was wrong (the tie rounds up onto the
     smallest normal number). certain_sign_of_difference(Filtered(0x1p-1022), 0,
     Filtered(1 - 0x1p-53), -1022) returned 0 there, the exact sign being +1;
   - shrink_sound: the far shrink of certain_sign_of_difference (by > 1022 binades) bounds
     X 2^-by by the scaled bound of fl(fl(|x| + e) kInflate) 2^-1022 around 0;
   - certain_sign_sound: value > bound gives a positive exact value, and so on.

   Why: x 2^k is exact unless it falls below 2^-1022 (Flocq's mult_bpow_exact_FLT), and a
   result at most 2^-1022 in magnitude is off by at most 2^-1075 (half the smallest ulp).
   The flags test the rounded results, so they must include 2^-1022 itself: below it
   everything rounds to at most 2^-1022. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Plus_error.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64 FilteredSum.
Open Scope R_scope.

Definition kSmallestNormal : R := bpow radix2 (-1022).
Definition kScaledUnderflow : R := bpow radix2 (-1072).

Lemma F_kSmallestNormal : F kSmallestNormal.
Proof. unfold kSmallestNormal; fmt_bpow. Qed.

(* Rounding x 2^k: exact from 2^-1022 on, within 2^-1075 below. *)
Lemma scale_error (x : R) (k : Z) :
  F x -> Rabs (x * bpow radix2 k - rnd (x * bpow radix2 k)) <= kUnderflow / 2.
Proof.
  intros Fx.
  destruct (Rle_lt_dec kSmallestNormal (Rabs (x * bpow radix2 k))) as [Hn | Hs].
  - rewrite rnd_exact by (apply scale_exact; auto).
    unfold Rminus; rewrite Rplus_opp_r, Rabs_R0; generalize eta_pos; lra.
  - assert (Hr : Rabs (rnd (x * bpow radix2 k)) <= kSmallestNormal).
    { apply abs_round_le_generic; auto with typeclass_instances.
      exact F_kSmallestNormal. lra. }
    rewrite <- Rabs_Ropp.
    replace (- (x * bpow radix2 k - rnd (x * bpow radix2 k)))
      with (rnd (x * bpow radix2 k) - x * bpow radix2 k) by ring.
    eapply Rle_trans; [apply error_half_ulp | ].
    rewrite ulp_FLT_small; [ | exact _ | ].
    + unfold kUnderflow; lra.
    + eapply Rle_lt_trans; [exact Hr | apply bpow_lt; lia].
Qed.

(* A result above 2^-1022 in magnitude comes from an exact product. *)
Lemma unflagged_exact (x : R) (k : Z) :
  F x -> (x = 0 \/ kSmallestNormal < Rabs (rnd (x * bpow radix2 k))) ->
  rnd (x * bpow radix2 k) = x * bpow radix2 k.
Proof.
  intros Fx [Z | Hn].
  - subst; rewrite Rmult_0_l; apply rnd_exact, generic_format_0.
  - apply rnd_exact, scale_exact; auto.
    destruct (Rle_lt_dec kSmallestNormal (Rabs (x * bpow radix2 k))) as [h | h];
      [exact h | exfalso].
    assert (Rabs (rnd (x * bpow radix2 k)) <= kSmallestNormal).
    { apply abs_round_le_generic; auto with typeclass_instances.
      exact F_kSmallestNormal. lra. }
    lra.
Qed.

Lemma scaled_input (X x e : R) (k : Z) :
  Rabs (X - x) <= e -> Rabs (X * bpow radix2 k - x * bpow radix2 k) <= e * bpow radix2 k.
Proof.
  intros H.
  replace (X * bpow radix2 k - x * bpow radix2 k) with ((X - x) * bpow radix2 k) by ring.
  rewrite Rabs_mult, (Rabs_pos_eq (bpow radix2 k)) by apply bpow_ge_0.
  apply Rmult_le_compat_r; [apply bpow_ge_0 | exact H].
Qed.

Theorem scaled_sound_unflagged (x e X : R) (k : Z) :
  F x -> F e -> 0 <= e -> Rabs (X - x) <= e ->
  let f := bpow radix2 k in
  ~ ((x <> 0 /\ Rabs (rnd (x * f)) <= kSmallestNormal) \/
     (e <> 0 /\ rnd (e * f) <= kSmallestNormal)) ->
  Rabs (X * f - rnd (x * f)) <= rnd (e * f).
Proof.
  intros Fx Fe He HX f Hnot.
  assert (Vx : x = 0 \/ kSmallestNormal < Rabs (rnd (x * f))).
  { destruct (Req_dec x 0) as [Z | Nz]; [left; exact Z | right].
    destruct (Rle_lt_dec (Rabs (rnd (x * f))) kSmallestNormal) as [h | h]; [ | exact h].
    exfalso; apply Hnot; left; split; assumption. }
  assert (Ve : e = 0 \/ kSmallestNormal < Rabs (rnd (e * f))).
  { destruct (Req_dec e 0) as [Z | Nz]; [left; exact Z | right].
    assert (0 <= rnd (e * f)) by (apply rnd_nonneg, Rmult_le_pos; [lra | apply bpow_ge_0]).
    rewrite Rabs_pos_eq by lra.
    destruct (Rle_lt_dec (rnd (e * f)) kSmallestNormal) as [h | h]; [ | exact h].
    exfalso; apply Hnot; right; split; assumption. }
  unfold f; rewrite (unflagged_exact x k Fx Vx), (unflagged_exact e k Fe Ve).
  apply scaled_input; exact HX.
Qed.

Theorem scaled_sound_flagged (x e X : R) (k : Z) :
  F x -> F e -> 0 <= e -> Rabs (X - x) <= e ->
  let f := bpow radix2 k in
  Rabs (X * f - rnd (x * f)) <= rnd (rnd (rnd (e * f) + kScaledUnderflow) * kInflate).
Proof.
  intros Fx Fe He HX f.
  assert (Hu := u_value); assert (Hk := kInflate_value); assert (Eta := eta_pos).
  assert (D1 := scaled_input X x e k HX).
  assert (D2 := scale_error x k Fx).
  assert (D3 := scale_error e k Fe).
  fold f in D1, D2, D3.
  assert (Hef : 0 <= e * f) by (apply Rmult_le_pos; [lra | apply bpow_ge_0]).
  set (re := rnd (e * f)) in *.
  assert (Nre : 0 <= re) by (apply rnd_nonneg; lra).
  assert (Near : Rabs (X * f - rnd (x * f)) <= re + kUnderflow).
  { replace (X * f - rnd (x * f)) with ((X * f - x * f) + (x * f - rnd (x * f))) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    apply Rabs_le_inv in D3; lra. }
  eapply Rle_trans; [exact Near | ].
  assert (Hs : kScaledUnderflow = 4 * kUnderflow).
  { unfold kScaledUnderflow, kUnderflow.
    replace (-1072)%Z with (2 + -1074)%Z by reflexivity; rewrite bpow_plus; simpl; lra. }
  assert (Fs : F kScaledUnderflow) by (unfold kScaledUnderflow; fmt_bpow).
  assert (Fre : F re) by apply rnd_F.
  set (t := rnd (re + kScaledUnderflow)).
  assert (Nt : 0 <= t) by (apply rnd_nonneg; lra).
  assert (HtE : t <= rnd (t * kInflate)).
  { apply rnd_ge_F; [apply rnd_F | ]. rewrite Hk, Hu. nra. }
  destruct (Rle_lt_dec (re + kScaledUnderflow) (bpow radix2 (53 + -1074))) as [Small | Large].
  - assert (Et : t = re + kScaledUnderflow).
    { apply rnd_exact, FLT_format_plus_small; [exact _ | exact Fre | exact Fs | ].
      rewrite Rabs_pos_eq by lra; exact Small. }
    lra.
  - assert (L1 := rnd_sum_lower re kScaledUnderflow Fre Fs ltac:(lra)); fold t in L1.
    assert (L2 := rnd_lower (t * kInflate) ltac:(rewrite Hk, Hu; nra)).
    set (E := rnd (t * kInflate)) in *.
    rewrite Hs, Hu in L1. rewrite Hk, Hu in L2.
    nra.
Qed.

(* The former flag test (`<`) misses the tie that rounds up onto 2^-1022. *)
Theorem scaled_strict_test_unsound :
  let x := 1 - bpow radix2 (-53) in
  let f := bpow radix2 (-1022) in
  F x /\ x <> 0 /\ ~ (Rabs (rnd (x * f)) < kSmallestNormal) /\
  rnd (0 * f) = 0 /\ Rabs (x * f - rnd (x * f)) = kUnderflow / 2.
Proof.
  intros x f.
  assert (R : rnd (x * f) = bpow radix2 (-1022)) by (unfold x, f; gappa).
  assert (Hx : F x) by (unfold x; gappa).
  assert (Hu : bpow radix2 (-53) = / 9007199254740992) by (simpl bpow; f_equal).
  assert (Eta := eta_pos).
  repeat split.
  - exact Hx.
  - unfold x; rewrite Hu; lra.
  - rewrite R; unfold kSmallestNormal; rewrite Rabs_pos_eq by apply bpow_ge_0; lra.
  - rewrite Rmult_0_l; apply rnd_exact, generic_format_0.
  - rewrite R; unfold x, f.
    replace ((1 - bpow radix2 (-53)) * bpow radix2 (-1022) - bpow radix2 (-1022))
      with (- (bpow radix2 (-53) * bpow radix2 (-1022))) by ring.
    rewrite Rabs_Ropp, <- bpow_plus, Rabs_pos_eq by apply bpow_ge_0.
    unfold kUnderflow; replace (-1074)%Z with (1 + (-53 + -1022))%Z by reflexivity.
    rewrite (bpow_plus radix2 1); simpl (bpow radix2 1); simpl (IZR (Zaux.radix_val radix2)).
    lra.
Qed.

(* certain_sign_of_difference, shrinking x by more than 1022 binades: the value becomes 0
   and the bound that of fl(fl(|x| + e) kInflate) scaled by 2^-1022, flagged or not. *)
Theorem shrink_sound (x e X : R) (by_ : Z) :
  F x -> F e -> 0 <= e -> Rabs (X - x) <= e -> (1022 < by_)%Z ->
  let m := rnd (rnd (Rabs x + e) * kInflate) in
  let f := bpow radix2 (-1022) in
  ((m = 0 \/ kSmallestNormal < rnd (m * f)) ->
   Rabs (X * bpow radix2 (- by_) - rnd (0 * f)) <= rnd (m * f)) /\
  Rabs (X * bpow radix2 (- by_) - rnd (0 * f)) <= rnd (rnd (rnd (m * f) + kScaledUnderflow) * kInflate).
Proof.
  intros Fx Fe He HX Hby m f.
  assert (Fa : F (Rabs x)) by (apply generic_format_abs; exact Fx).
  assert (Cm := error_term_covers (Rabs x) e 0 Fa Fe (generic_format_0 _ _)
                  (Rabs_pos x) He (Rle_refl 0)).
  rewrite !Rplus_0_r, (rnd_exact (rnd (Rabs x + e))) in Cm by apply rnd_F.
  fold m in Cm.
  assert (Fm : F m) by apply rnd_F.
  (* X' = X 2^(1022 - by) is within m of 0, and X' 2^-1022 = X 2^-by *)
  set (X' := X * bpow radix2 (1022 - by_)).
  assert (HX' : Rabs (X' - 0) <= m).
  { unfold X'; rewrite Rminus_0_r, Rabs_mult, (Rabs_pos_eq (bpow _ _)) by apply bpow_ge_0.
    assert (bpow radix2 (1022 - by_) <= 1)
      by (replace 1 with (bpow radix2 0) by reflexivity; apply bpow_le; lia).
    assert (Rabs X <= Rabs x + e).
    { replace X with ((X - x) + x) by ring.
      eapply Rle_trans; [apply Rabs_triang | lra]. }
    assert (0 <= Rabs X) by apply Rabs_pos.
    nra. }
  assert (E : X * bpow radix2 (- by_) = X' * f).
  { unfold X', f; rewrite Rmult_assoc, <- bpow_plus; f_equal; f_equal; lia. }
  rewrite E.
  assert (Nm : 0 <= m) by (eapply Rle_trans; [apply Rabs_pos | exact HX']).
  split.
  - intros [Z | Nf].
    + (* m = 0: X' = 0 *)
      assert (X' = 0) by (rewrite Z in HX'; apply Rabs_le_inv in HX'; lra).
      rewrite H, Z, !Rmult_0_l, rnd_exact by apply generic_format_0.
      rewrite Rminus_0_r, Rabs_R0; lra.
    + apply (scaled_sound_unflagged 0 m X' (-1022)); auto.
      * apply generic_format_0.
      * intros [[A _] | [_ B]]; [apply A; reflexivity | fold f in B; lra].
  - apply (scaled_sound_flagged 0 m X' (-1022)); auto; apply generic_format_0.
Qed.

Theorem certain_sign_sound (X v e : R) :
  Rabs (X - v) <= e ->
  (v > e -> X > 0) /\ (- v > e -> X < 0) /\ (v = 0 -> e = 0 -> X = 0).
Proof.
  intros H; apply Rabs_le_inv in H; repeat split; intros; subst; lra.
Qed.
