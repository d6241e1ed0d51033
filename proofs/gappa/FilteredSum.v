(* filtered.hpp, operator+ and operator- of Filtered: the bound they compute is sound.

   C++:  v = a.value + b.value;
         error = ((a.error + b.error) + kUnitRoundoff * fabs(v)) * kInflate;
   every operation rounded to nearest binary64.

   Statement (filtered_sum_sound): for doubles a, b and non-negative doubles ea, eb, and
   reals A, B with |A - a| <= ea and |B - b| <= eb,
       |(A + B) - fl(a + b)| <= fl(fl(fl(ea + eb) + fl(u |fl(a + b)|)) * kInflate),
   in Flocq's binary64 model (no overflow). filtered_difference_sound: the same for A - B.
   filtered_sum_no_overflow: (Gappa) with |a|, |b|, ea, eb <= 2^1020 the value and the bound
   stay below 2^1023, so IEEE arithmetic (which overflows at 2^1024) agrees with the model.

   Why the factor is enough: the error term is a sum of three non-negative numbers computed
   with three roundings; each sum of doubles loses at most a factor (1 + u) (no underflow
   loss: such a sum below 2^-1021 is exact), the final product at most (1 + u) and 2^-1075,
   and (1 + u)^3 plus that 2^-1075 stay under 1 + 2^-49 once the sum is above 2^-1021;
   below, every operation of the error term is exact. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Plus_error.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64.
Open Scope R_scope.

(* The computed u |v| covers the rounding of the sum itself. *)
Lemma sum_rounding_covered (a b : R) :
  F a -> F b -> Rabs ((a + b) - rnd (a + b)) <= rnd (kUnitRoundoff * Rabs (rnd (a + b))).
Proof.
  intros Fa Fb.
  destruct (Rle_lt_dec (Rabs (a + b)) (bpow radix2 (53 + -1074))) as [Hs | Hl].
  - rewrite rnd_exact by (apply FLT_format_plus_small; [exact _ | exact Fa | exact Fb | exact Hs]).
    unfold Rminus; rewrite Rplus_opp_r, Rabs_R0.
    apply rnd_nonneg, Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos].
  - assert (Hn : bpow radix2 (-1021) <= Rabs (rnd (a + b))).
    { apply abs_round_ge_generic; auto with typeclass_instances; [fmt_bpow | ].
      apply Rlt_le; exact Hl. }
    rewrite <- Rabs_Ropp; replace (- (a + b - rnd (a + b))) with (rnd (a + b) - (a + b)) by ring.
    eapply Rle_trans; [apply error_half_ulp | apply half_ulp_le_rnd_u; exact Hn].
Qed.

(* The computed error term is at least the exact sum of its three parts. *)
Lemma error_term_covers (ea eb w : R) :
  F ea -> F eb -> F w -> 0 <= ea -> 0 <= eb -> 0 <= w ->
  ea + eb + w <= rnd (rnd (rnd (ea + eb) + w) * kInflate).
Proof.
  intros Fea Feb Fw Ha Hb Hw.
  set (s := rnd (ea + eb)); set (t := rnd (s + w)).
  assert (Fs : F s) by apply rnd_F; assert (Ft : F t) by apply rnd_F.
  assert (Hs0 : 0 <= s) by (apply rnd_nonneg; lra).
  assert (Ht0 : 0 <= t) by (apply rnd_nonneg; lra).
  assert (Hk := kInflate_value); assert (Hu := u_value); assert (He := eta_pos).
  assert (HtE : t <= rnd (t * kInflate)).
  { apply rnd_ge_F; [exact Ft | ]. rewrite Hk, Hu. nra. }
  destruct (Rle_lt_dec (ea + eb + w) (bpow radix2 (53 + -1074))) as [Small | Large].
  - (* every sum exact *)
    assert (Es : s = ea + eb).
    { apply rnd_exact, FLT_format_plus_small; [exact _ | exact Fea | exact Feb | ].
      rewrite Rabs_pos_eq by lra; lra. }
    assert (Et : t = s + w).
    { apply rnd_exact, FLT_format_plus_small; [exact _ | exact Fs | exact Fw | ].
      rewrite Rabs_pos_eq by lra; lra. }
    lra.
  - assert (L1 := rnd_sum_lower ea eb Fea Feb ltac:(lra)); fold s in L1.
    assert (L2 := rnd_sum_lower s w Fs Fw ltac:(lra)); fold t in L2.
    assert (L3 := rnd_lower (t * kInflate) ltac:(rewrite Hk, Hu; nra)).
    set (E := rnd (t * kInflate)) in *.
    (* t is above 2^-1022 = 2^52 eta, so 8 u t covers the final eta / 2 *)
    assert (Hbp : bpow radix2 (53 + -1074) = bpow radix2 53 * kUnderflow)
      by (rewrite <- bpow_below; f_equal).
    assert (H53 : bpow radix2 53 = 9007199254740992) by (simpl; reflexivity).
    rewrite Hbp, H53 in Large. rewrite Hu in L1, L2, L3. rewrite Hk, Hu in L3.
    nra.
Qed.

Theorem filtered_sum_sound (a b ea eb A B : R) :
  F a -> F b -> F ea -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb ->
  Rabs ((A + B) - rnd (a + b))
    <= rnd (rnd (rnd (ea + eb) + rnd (kUnitRoundoff * Rabs (rnd (a + b)))) * kInflate).
Proof.
  intros Fa Fb Fea Feb Ha Hb HA HB.
  assert (Hw := sum_rounding_covered a b Fa Fb).
  set (w := rnd (kUnitRoundoff * Rabs (rnd (a + b)))) in *.
  assert (Fw : F w) by apply rnd_F.
  assert (Hw0 : 0 <= w) by (eapply Rle_trans; [apply Rabs_pos | exact Hw]).
  assert (C := error_term_covers ea eb w Fea Feb Fw Ha Hb Hw0).
  eapply Rle_trans; [ | exact C].
  replace (A + B - rnd (a + b)) with ((A - a) + (B - b) + ((a + b) - rnd (a + b))) by ring.
  eapply Rle_trans; [apply Rabs_triang | ].
  eapply Rle_trans; [apply Rplus_le_compat_r, Rabs_triang | ].
  lra.
Qed.

Theorem filtered_difference_sound (a b ea eb A B : R) :
  F a -> F b -> F ea -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb ->
  Rabs ((A - B) - rnd (a - b))
    <= rnd (rnd (rnd (ea + eb) + rnd (kUnitRoundoff * Rabs (rnd (a - b)))) * kInflate).
Proof.
  intros Fa Fb Fea Feb Ha Hb HA HB.
  assert (Fnb : F (- b)) by (apply generic_format_opp; exact Fb).
  assert (HnB : Rabs (- B - - b) <= eb)
    by (replace (- B - - b) with (- (B - b)) by ring; rewrite Rabs_Ropp; exact HB).
  pose proof (filtered_sum_sound a (- b) ea eb A (- B) Fa Fnb Fea Feb Ha Hb HA HnB) as H.
  unfold Rminus in *; exact H.
Qed.

(* No overflow for inputs up to 2^1020: everything the operation computes stays below 2^1023
   (Gappa, checked by Coq through the gappa tactic). *)
Theorem filtered_sum_no_overflow (a b ea eb : R) :
  F a -> F b -> F ea -> F eb ->
  -bpow radix2 1020 <= a <= bpow radix2 1020 -> -bpow radix2 1020 <= b <= bpow radix2 1020 ->
  0 <= ea <= bpow radix2 1020 -> 0 <= eb <= bpow radix2 1020 ->
  Rabs (rnd (a + b)) <= bpow radix2 1023 /\
  Rabs (rnd (rnd (rnd (ea + eb) + rnd (kUnitRoundoff * Rabs (rnd (a + b))))
             * kInflate)) <= bpow radix2 1023.
Proof.
  intros; unfold kUnitRoundoff, kInflate; gappa.
Qed.
