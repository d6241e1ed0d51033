(* double_word.hpp, scaled(x, factor) with factor = 2^k (as on main, with the `<=` tests).

   C++:
         r = {x.hi * factor, x.lo * factor, x.error * factor};
         rounded = (x.hi != 0 && fabs(r.hi) <= kSmallestNormal) ||
                   (x.lo != 0 && fabs(r.lo) <= kSmallestNormal) ||
                   (x.error != 0 && r.error <= kSmallestNormal);
         if (rounded) r = {r.hi, 0, ((r.error + fabs(r.lo)) + 0x1p-1072) * kInflate};
   with kSmallestNormal = 2^-1022 (defined below, the local constexpr of scaled()),
   0x1p-1072 = FilteredScaled.v's kScaledUnderflow and kInflate = 1 + 2^-46 (DoubleWord.v's,
   double_word_detail::kInflate).

   Statement (dw_scaled_sound): for doubles hi, lo, a non-negative double e, a real X with
   |X - (hi + lo)| <= e and any integer k (f = 2^k), with rh = fl(hi f), rl = fl(lo f),
   re = fl(e f):
   - when `rounded` is false, |X f - (rh + rl)| <= re (the returned triple (rh, rl, re));
   - when `rounded` is true, |X f - (rh + 0)| <= fl(fl(fl(re + |rl|) + 2^-1072) kInflate)
     (the returned triple (rh, 0, that bound)); dw_scaled_rounded_bound proves this bound for
     every input, flag or not.
   Why: x 2^k is exact from 2^-1022 on (Binary64.v, scale_exact), and otherwise off by at most
   2^-1075 (FilteredScaled.v, scale_error); the unflagged case has all three products exact,
   the flagged one loses at most 3 * 2^-1075 < 2^-1072, and kInflate covers the three
   roundings of the bound.

   Model: Binary64.v's (Flocq's FLT binary64, unbounded exponent, round to nearest even).
   Overflow is outside the model: the C++ branch `if (!isfinite(r.hi) || !isfinite(r.lo))
   r.error = HUGE_VAL` (no sign certain) is not modelled. The theorem holds for every integer
   k, in particular for the normal powers of two k in [-1022, 1023] that callers pass.

   Example dw_scaled_tie_example: x = (1 - 2^-53, 0, 0), k = -1022, the tie that the former
   strict test missed: the flag fires, the exact error is 2^-1075, the bound is >= 2^-1072.

   Verdict: holds as stated (stronger than needed: any k; the flagged bound holds always). *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64 FilteredSum FilteredScaled DoubleWord.
Open Scope R_scope.

Definition kSmallestNormal : R := bpow radix2 (-1022).

Lemma kSmallestNormal_same : kSmallestNormal = FilteredScaled.kSmallestNormal.
Proof. reflexivity. Qed.

Lemma dw_scaled_rounded_bound (hi lo e X : R) (k : Z) :
  F hi -> F lo -> F e -> 0 <= e -> Rabs (X - (hi + lo)) <= e ->
  let f := bpow radix2 k in
  let rh := rnd (hi * f) in let rl := rnd (lo * f) in let re := rnd (e * f) in
  Rabs (X * f - (rh + 0))
    <= rnd (rnd (rnd (re + Rabs rl) + kScaledUnderflow) * DoubleWord.kInflate).
Proof.
  intros Fhi Flo Fe He HX f rh rl re.
  assert (Hu := u_value); assert (Hk := kInflate_dw_value); assert (Eta := eta_pos).
  assert (D0 := scaled_input X (hi + lo) e k HX).
  assert (Dh := scale_error hi k Fhi).
  assert (Dl := scale_error lo k Flo).
  assert (De := scale_error e k Fe).
  fold f in D0, Dh, Dl, De. fold rh in Dh. fold rl in Dl. fold re in De.
  apply Rabs_le_inv in Dh. apply Rabs_le_inv in Dl. apply Rabs_le_inv in De.
  assert (Hef : 0 <= e * f) by (apply Rmult_le_pos; [lra | apply bpow_ge_0]).
  assert (Nre : 0 <= re) by (apply rnd_nonneg; lra).
  assert (Nrl : 0 <= Rabs rl) by apply Rabs_pos.
  assert (Hlof : Rabs (lo * f) <= Rabs rl + kUnderflow / 2).
  { replace (lo * f) with (rl + (lo * f - rl)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    apply Rplus_le_compat_l; apply Rabs_le; lra. }
  assert (Near : Rabs (X * f - (rh + 0)) <= (re + Rabs rl) + 3 * (kUnderflow / 2)).
  { replace (X * f - (rh + 0))
      with ((X * f - (hi + lo) * f) + (hi * f - rh) + lo * f) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r, Rabs_triang | ].
    assert (Rabs (hi * f - rh) <= kUnderflow / 2) by (apply Rabs_le; lra).
    lra. }
  eapply Rle_trans; [exact Near | ].
  assert (Hs : kScaledUnderflow = 4 * kUnderflow).
  { unfold kScaledUnderflow, kUnderflow.
    replace (-1072)%Z with (2 + -1074)%Z by reflexivity; rewrite bpow_plus; simpl; lra. }
  assert (Fs : F kScaledUnderflow) by (unfold kScaledUnderflow; fmt_bpow).
  assert (Fre : F re) by apply rnd_F.
  assert (Frl : F (Rabs rl)) by (apply generic_format_abs, rnd_F).
  assert (L1 := rnd_sum_lower re (Rabs rl) Fre Frl ltac:(lra)).
  set (t1 := rnd (re + Rabs rl)) in *.
  assert (N1 : 0 <= t1) by (apply rnd_nonneg; lra).
  assert (F1 : F t1) by apply rnd_F.
  assert (L2 := rnd_sum_lower t1 kScaledUnderflow F1 Fs ltac:(lra)).
  set (t2 := rnd (t1 + kScaledUnderflow)) in *.
  assert (N2 : 0 <= t2) by (apply rnd_nonneg; lra).
  assert (L3 := rnd_lower (t2 * DoubleWord.kInflate) ltac:(rewrite Hk, Hu; nra)).
  set (E := rnd (t2 * DoubleWord.kInflate)) in *.
  rewrite Hu in L1, L2, L3. rewrite Hk, Hu in L3. rewrite Hs in L2.
  lra.
Qed.

Theorem dw_scaled_sound (hi lo e X : R) (k : Z) :
  F hi -> F lo -> F e -> 0 <= e -> Rabs (X - (hi + lo)) <= e ->
  let f := bpow radix2 k in
  let rh := rnd (hi * f) in let rl := rnd (lo * f) in let re := rnd (e * f) in
  let rounded := (hi <> 0 /\ Rabs rh <= kSmallestNormal) \/
                 (lo <> 0 /\ Rabs rl <= kSmallestNormal) \/
                 (e <> 0 /\ re <= kSmallestNormal) in
  (~ rounded -> Rabs (X * f - (rh + rl)) <= re) /\
  (rounded -> Rabs (X * f - (rh + 0))
                <= rnd (rnd (rnd (re + Rabs rl) + kScaledUnderflow) * DoubleWord.kInflate)).
Proof.
  intros Fhi Flo Fe He HX f rh rl re rounded.
  split.
  - intros Hnot.
    assert (Vh : hi = 0 \/ FilteredScaled.kSmallestNormal < Rabs (rnd (hi * f))).
    { destruct (Req_dec hi 0) as [Z | Nz]; [left; exact Z | right].
      destruct (Rle_lt_dec (Rabs rh) kSmallestNormal) as [h | h]; [ | exact h].
      exfalso; apply Hnot; left; split; assumption. }
    assert (Vl : lo = 0 \/ FilteredScaled.kSmallestNormal < Rabs (rnd (lo * f))).
    { destruct (Req_dec lo 0) as [Z | Nz]; [left; exact Z | right].
      destruct (Rle_lt_dec (Rabs rl) kSmallestNormal) as [h | h]; [ | exact h].
      exfalso; apply Hnot; right; left; split; assumption. }
    assert (Ve : e = 0 \/ FilteredScaled.kSmallestNormal < Rabs (rnd (e * f))).
    { destruct (Req_dec e 0) as [Z | Nz]; [left; exact Z | right].
      assert (0 <= re) by (apply rnd_nonneg, Rmult_le_pos; [lra | apply bpow_ge_0]).
      fold re; rewrite Rabs_pos_eq by lra.
      destruct (Rle_lt_dec re kSmallestNormal) as [h | h]; [ | exact h].
      exfalso; apply Hnot; right; right; split; assumption. }
    unfold rh, rl, re, f.
    rewrite (unflagged_exact hi k Fhi Vh), (unflagged_exact lo k Flo Vl),
            (unflagged_exact e k Fe Ve).
    replace (hi * bpow radix2 k + lo * bpow radix2 k) with ((hi + lo) * bpow radix2 k)
      by ring.
    apply scaled_input; exact HX.
  - intros _. apply dw_scaled_rounded_bound; assumption.
Qed.

(* The tie of DoubleWord.v's dw_scaled_strict_test_unsound: x = (1 - 2^-53, 0, 0), k = -1022.
   The `<=` test fires (fl(x 2^-1022) = 2^-1022), and the bound returned, at least 2^-1072,
   covers the exact error 2^-1075 that the former strict test reported as 0. *)
Example dw_scaled_tie_example :
  let hi := 1 - bpow radix2 (-53) in
  let f := bpow radix2 (-1022) in
  let B := rnd (rnd (rnd (rnd (0 * f) + Rabs (rnd (0 * f))) + kScaledUnderflow)
                * DoubleWord.kInflate) in
  F hi /\ (hi <> 0 /\ Rabs (rnd (hi * f)) <= kSmallestNormal) /\
  Rabs (hi * f - (rnd (hi * f) + 0)) = kUnderflow / 2 /\
  Rabs (hi * f - (rnd (hi * f) + 0)) <= B /\ kScaledUnderflow <= B.
Proof.
  intros hi f B.
  destruct (scaled_strict_test_unsound) as [Fh [Nz [_ [_ Err]]]].
  fold hi f in Fh, Nz, Err.
  assert (R : rnd (hi * f) = bpow radix2 (-1022)) by (unfold hi, f; gappa).
  assert (Hk := kInflate_dw_value); assert (Hu := u_value).
  assert (Fs : F kScaledUnderflow) by (unfold kScaledUnderflow; fmt_bpow).
  assert (Ps : 0 < kScaledUnderflow) by apply bpow_gt_0.
  assert (Z0 : rnd (0 * f) = 0) by (rewrite Rmult_0_l; apply rnd_exact, generic_format_0).
  assert (LB : kScaledUnderflow <= B).
  { unfold B; rewrite Z0, Rabs_R0, Rplus_0_r, (rnd_exact 0) by apply generic_format_0.
    rewrite Rplus_0_l, (rnd_exact kScaledUnderflow) by exact Fs.
    apply rnd_ge_F; [exact Fs | rewrite Hk, Hu; nra]. }
  assert (Sound := proj2 (dw_scaled_sound hi 0 0 hi (-1022) Fh (generic_format_0 _ _)
                            (generic_format_0 _ _) (Rle_refl 0)
                            ltac:(rewrite Rplus_0_r, Rminus_diag_eq, Rabs_R0 by reflexivity; lra))).
  fold f in Sound.
  assert (Fl : hi <> 0 /\ Rabs (rnd (hi * f)) <= kSmallestNormal).
  { split; [exact Nz | rewrite R; unfold kSmallestNormal;
                       rewrite Rabs_pos_eq by apply bpow_ge_0; lra]. }
  rewrite Rplus_0_r.
  split; [exact Fh | split; [exact Fl | split; [exact Err | split; [ | exact LB]]]].
  rewrite <- (Rplus_0_r (rnd (hi * f))).
  apply Sound; left; exact Fl.
Qed.
