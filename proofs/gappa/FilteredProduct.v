(* filtered.hpp, operator* of Filtered: the bound it computes is sound.

   C++:  v = a.value * b.value;
         propagated = fabs(a.value) * b.error + fabs(b.value) * a.error + a.error * b.error;
         error = (propagated + (kUnitRoundoff * fabs(v) + kProductUnderflow)) * kInflate;
   every operation rounded to nearest binary64 (left to right, as C++ groups them), and
   kProductUnderflow = 8 * kUnderflow = 2^-1071. When a factor is exactly zero with a zero
   bound (and the other finite) the C++ returns an exact 0: filtered_product_zero.

   Statement (filtered_product_sound): for doubles a, b and non-negative doubles ea, eb, and
   reals A, B with |A - a| <= ea and |B - b| <= eb, |A B - fl(a b)| is at most the computed
   error above, in Flocq's binary64 model. filtered_product_no_overflow (Gappa): with |a|,
   |b|, ea, eb <= 2^510 the value and the bound stay below 2^1023.

   Why: A B - a b = a (B - b) + b (A - a) + (A - a)(B - b) is at most |a| eb + |b| ea + ea eb;
   fl(a b) is off by at most fl(u |v|) from 2^-1021 on and by 2^-1075 below. The computed
   terms lose a factor (1 + u) per operation (eight in all, the longest chain five) and up to
   2^-1075 per product (four products): 2^-1071 is eight times 2^-1074 and covers those with
   room, and (1 + u)^5 <= 1 + 2^-49. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64.
Open Scope R_scope.

Definition kProductUnderflow : R := 8 * kUnderflow.

Lemma F_kProductUnderflow : F kProductUnderflow.
Proof.
  unfold kProductUnderflow; replace 8 with (bpow radix2 3) by (simpl; lra).
  apply F_kUnderflow_multiple; lia.
Qed.

Lemma propagated_exact (a b ea eb A B : R) :
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb ->
  Rabs (A * B - a * b) <= Rabs a * eb + Rabs b * ea + ea * eb.
Proof.
  intros HA HB.
  replace (A * B - a * b) with (a * (B - b) + b * (A - a) + (A - a) * (B - b)) by ring.
  assert (H0 : 0 <= Rabs (A - a)) by apply Rabs_pos.
  assert (H1 : 0 <= Rabs (B - b)) by apply Rabs_pos.
  eapply Rle_trans; [apply Rabs_triang | ].
  eapply Rle_trans; [apply Rplus_le_compat_r, Rabs_triang | ].
  rewrite !Rabs_mult.
  assert (Rabs a * Rabs (B - b) <= Rabs a * eb) by (apply Rmult_le_compat_l; [apply Rabs_pos | lra]).
  assert (Rabs b * Rabs (A - a) <= Rabs b * ea) by (apply Rmult_le_compat_l; [apply Rabs_pos | lra]).
  assert (Rabs (A - a) * Rabs (B - b) <= ea * eb) by (apply Rmult_le_compat; lra).
  lra.
Qed.

(* The rounding of the product itself: fl(u |v|) from 2^-1021 on, 2^-1075 below. *)
Lemma product_rounding_covered (x : R) :
  Rabs (x - rnd x) <= rnd (kUnitRoundoff * Rabs (rnd x)) + kUnderflow / 2.
Proof.
  assert (Hw : 0 <= rnd (kUnitRoundoff * Rabs (rnd x)))
    by (apply rnd_nonneg, Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos]).
  rewrite <- Rabs_Ropp; replace (- (x - rnd x)) with (rnd x - x) by ring.
  destruct (Rle_lt_dec (bpow radix2 (-1021)) (Rabs (rnd x))) as [Hn | Hs].
  - assert (H := half_ulp_le_rnd_u _ Hn); assert (H' := error_half_ulp x).
    assert (eta_pos' := eta_pos); lra.
  - eapply Rle_trans; [apply error_half_ulp | ].
    rewrite ulp_FLT_small; [ | exact _ | eapply Rlt_le_trans; [exact Hs | apply bpow_le; lia]].
    unfold kUnderflow; lra.
Qed.

Theorem filtered_product_sound (a b ea eb A B : R) :
  F a -> F b -> F ea -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb ->
  let v := rnd (a * b) in
  let propagated := rnd (rnd (rnd (Rabs a * eb) + rnd (Rabs b * ea)) + rnd (ea * eb)) in
  Rabs (A * B - v)
    <= rnd (rnd (propagated + rnd (rnd (kUnitRoundoff * Rabs v) + kProductUnderflow))
            * kInflate).
Proof.
  intros Fa Fb Fea Feb Ha Hb HA HB v propagated.
  assert (Hu := u_value); assert (Hk := kInflate_value); assert (He := eta_pos).
  assert (Fpu := F_kProductUnderflow).
  assert (X := propagated_exact a b ea eb A B HA HB).
  assert (R := product_rounding_covered (a * b)); fold v in R.
  set (w := rnd (kUnitRoundoff * Rabs v)) in *.
  assert (Fw : F w) by apply rnd_F.
  assert (Hw : 0 <= w) by (apply rnd_nonneg, Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos]).
  assert (Pa : 0 <= Rabs a * eb) by (apply Rmult_le_pos; [apply Rabs_pos | lra]).
  assert (Pb : 0 <= Rabs b * ea) by (apply Rmult_le_pos; [apply Rabs_pos | lra]).
  assert (Pe : 0 <= ea * eb) by (apply Rmult_le_pos; lra).
  set (p1 := rnd (Rabs a * eb)) in *; set (p2 := rnd (Rabs b * ea)) in *;
    set (p3 := rnd (ea * eb)) in *.
  assert (L1 := rnd_lower _ Pa); assert (L2 := rnd_lower _ Pb); assert (L3 := rnd_lower _ Pe).
  fold p1 in L1; fold p2 in L2; fold p3 in L3.
  assert (N1 : 0 <= p1) by (apply rnd_nonneg; lra).
  assert (N2 : 0 <= p2) by (apply rnd_nonneg; lra).
  assert (N3 : 0 <= p3) by (apply rnd_nonneg; lra).
  assert (L4 := rnd_sum_lower p1 p2 (rnd_F _) (rnd_F _) ltac:(lra)).
  set (q := rnd (p1 + p2)) in *.
  assert (Nq : 0 <= q) by (apply rnd_nonneg; lra).
  assert (L5 := rnd_sum_lower q p3 (rnd_F _) (rnd_F _) ltac:(lra)).
  fold propagated in L5.
  assert (NP : 0 <= propagated) by (apply rnd_nonneg; lra).
  assert (Hpu : 0 <= kProductUnderflow) by (unfold kProductUnderflow; lra).
  assert (L6 := rnd_sum_lower w kProductUnderflow Fw Fpu ltac:(lra)).
  set (r := rnd (w + kProductUnderflow)) in *.
  assert (Nr : 0 <= r) by (apply rnd_nonneg; lra).
  assert (L7 := rnd_sum_lower propagated r (rnd_F _) (rnd_F _) ltac:(lra)).
  set (t := rnd (propagated + r)) in *.
  assert (Nt : 0 <= t) by (apply rnd_nonneg; lra).
  assert (Ntk : 0 <= t * kInflate) by (rewrite Hk, Hu; nra).
  assert (L8 := rnd_lower _ Ntk).
  set (E := rnd (t * kInflate)) in *.
  unfold kProductUnderflow in L6.
  rewrite Hu in L1, L2, L3, L4, L5, L6, L7, L8. rewrite Hk, Hu in L8.
  assert (T : Rabs (A * B - v) <= Rabs (A * B - a * b) + Rabs (a * b - v)).
  { replace (A * B - v) with ((A * B - a * b) + (a * b - v)) by ring; apply Rabs_triang. }
  (* the chain, one rounding at a time *)
  assert (C1 : Rabs a * eb + Rabs b * ea + ea * eb
               <= (1 + / 9007199254740992) * (p1 + p2 + p3) + 3 * (kUnderflow / 2)) by lra.
  assert (C2 : (1 + / 9007199254740992) * (p1 + p2 + p3)
               <= (1 + / 9007199254740992) ^ 3 * propagated) by nra.
  assert (C3 : w + 2 * kUnderflow <= (1 + / 9007199254740992) ^ 3 * r - 6 * kUnderflow) by nra.
  assert (C4 : (1 + / 9007199254740992) ^ 3 * (propagated + r)
               <= (1 + / 9007199254740992) ^ 4 * t) by nra.
  assert (C5 : (1 + / 9007199254740992) ^ 4 * t - 6 * kUnderflow <= E) by nra.
  lra.
Qed.

Theorem filtered_product_zero (A B : R) :
  Rabs (A - 0) <= 0 -> Rabs (A * B - 0) <= 0.
Proof.
  intros HA.
  assert (A = 0) by (apply Rabs_le_inv in HA; lra).
  subst; rewrite Rmult_0_l, Rminus_0_r, Rabs_R0; lra.
Qed.

Theorem filtered_product_no_overflow (a b ea eb : R) :
  F a -> F b -> F ea -> F eb ->
  -bpow radix2 510 <= a <= bpow radix2 510 -> -bpow radix2 510 <= b <= bpow radix2 510 ->
  0 <= ea <= bpow radix2 510 -> 0 <= eb <= bpow radix2 510 ->
  Rabs (rnd (a * b)) <= bpow radix2 1023 /\
  Rabs (rnd (rnd (rnd (rnd (rnd (Rabs a * eb) + rnd (Rabs b * ea)) + rnd (ea * eb))
                  + rnd (rnd (kUnitRoundoff * Rabs (rnd (a * b))) + kProductUnderflow))
             * kInflate)) <= bpow radix2 1023.
Proof.
  intros; unfold kUnitRoundoff, kInflate, kProductUnderflow, kUnderflow; gappa.
Qed.
