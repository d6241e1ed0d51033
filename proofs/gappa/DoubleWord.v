(* double_word.hpp: the double-word second filter (DoubleWord: hi + lo with an absolute bound
   error, |exact - (hi + lo)| <= error). Model as in Binary64.v: Flocq's binary64 (FLT_exp (-1074) 53, round to nearest even, no
   overflow), each C++ operation one rounding, in the order C++ groups it.

   Header claims (double_word.hpp): two_sum is error-free for any doubles (Knuth, Moller);
   two_product (Veltkamp's split with kSplitter = 2^27 + 1, then Dekker) is error-free when
   |a b| lies in [2^-900, 2^900] and |a|, |b| in [2^-1000, 2^990]; the bounds of operator+
   and operator* are sound, with kTiny = 2^-1060 covering underflow and kInflate = 1 + 2^-46
   the roundings of the bound itself.

   Coq statements:
   - two_sum_exact: for doubles a, b, fl(a + b) + two_sum_lo a b = a + b (Flocq's
     TwoSum_correct; two_sum_lo is the C++ two_sum's low part, operation for operation).
   - two_product_exact: for doubles a, b with 2^-969 <= |a b|, a b = fl(a b) + dekker_lo a b
     (Flocq's Dekker, with Veltkamp's split; split_hi/split_lo/dekker_lo transcribe the C++
     split and two_product; kSplitter = 2^27 + 1 is Flocq's 2^(53 - div2 53) + 1).
   - dw_sum_sound: for doubles ah, al, bh, bl, non-negative doubles ea, eb and reals A, B with
     |A - (ah + al)| <= ea, |B - (bh + bl)| <= eb, the result hi + lo of operator+ (two_sum,
     t = fl(al + bl), e = fl(low + t), two_sum again) satisfies
     |(A + B) - (hi + lo)| <= dw_sum_bound, the C++ bound expression, including its branch on
     a.lo != 0 || b.lo != 0. dw_difference_sound: the same for operator- (a + (-b)).
   - dw_product_sound: same hypotheses and 2^-900 <= |fl(ah bh)| (the C++ test on |p|; its
     other range tests are not needed in the model): the result hi + lo of operator*
     (two_product, c1 = fl(ah bl), c2 = fl(al bh), c = fl(c1 + c2), e = fl(low + c),
     two_sum) satisfies |A B - (hi + lo)| <= dw_product_bound, the C++ expression
     ((rounding + dropped) + (propagated + kTiny)) * kInflate.
   - dw_product_crude_sound: the out-of-range branch, for any doubles: |A B - (0 + 0)| <=
     fl(fl(fl(magnitude(a) magnitude(b)) + kTiny) kInflate).
   - dw_product_zero: an exactly zero factor (0, 0, 0) makes the exact product 0.
   - dw_renormalised: the low part of two_sum(s, e) is at most u |hi|, the invariant
     certain_sign relies on; dw_certain_sign_sound: with |lo| <= u |hi| and
     |X - (hi + lo)| <= err < fl(|hi| / 2), X has the sign of hi (the exact zero answer is
     immediate: hi = lo = err = 0 forces X = 0).
   - dw_scaled_strict_test_unsound: SOUNDNESS GAP in double_word.hpp's former scaled() (now
     fixed with `<=`, proved in DoubleWordScaled.v, dw_scaled_sound): its tests
     `fabs(r.hi) < kSmallestNormal`, `fabs(r.lo) < kSmallestNormal` were strict, the bug
     FilteredScaled.v found in filtered.hpp (fixed there with `<=`). For x = (1 - 2^-53, 0, 0)
     and factor 2^-1022 no test fires, the result is (2^-1022, 0, 0) with bound 0, yet the
     exact x 2^-1022 is 2^-1075 away. certain_sign_of_difference(DoubleWord(0x1p-1022), 0,
     DoubleWord(1 - 0x1p-53), -1022) then computes 2^-1022 - 2^-1022 = 0 with bound 0 and
     answers 0, the exact sign being +1 (argued, not formalised beyond scaled()).
   Not proved here: scaled() (see DoubleWordScaled.v, where kSmallestNormal is proved) and
   certain_sign_of_difference of double_word.hpp; no overflow range theorem.

   Verdict: holds as stated, in the model (no overflow; the C++ sends infinities and NaN to
   "no sign certain", not modelled). Flocq's Dekker theorem needs only |a b| >= 2^-969 in this
   model (no upper exponent): the C++ range test is stronger than needed for exactness; its
   upper limits matter only for IEEE overflow, which the model does not have. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Pff.Pff2Flocq.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64 FilteredSum.
Open Scope R_scope.

(* double_word.hpp, double_word_detail (kUnitRoundoff = 2^-53 is Binary64.v's) *)
Definition kTiny : R := bpow radix2 (-1060).
Definition kInflate : R := 1 + bpow radix2 (-46).
Definition kSplitter : R := bpow radix2 (27) + 1.

Definition two_sum_lo (a b : R) : R :=
  let s := rnd (a + b) in let bb := rnd (s - a) in rnd (rnd (a - rnd (s - bb)) + rnd (b - bb)).

Lemma choice_sym_E : forall x, negb (Z.even x) = negb (negb (Z.even (- (x + 1)))).
Proof. intros x; rewrite Z.even_opp, Z.even_add; destruct (Z.even x); reflexivity. Qed.

Theorem two_sum_exact (a b : R) : F a -> F b -> rnd (a + b) + two_sum_lo a b = a + b.
Proof.
  intros Fa Fb. exact (TwoSum_correct (-1074) 53 (fun z => negb (Z.even z)) ltac:(lia) ltac:(lia) choice_sym_E a b Fa Fb).
Qed.

Definition split_hi (a : R) : R := let c := rnd (kSplitter * a) in rnd (c - rnd (c - a)).
Definition split_lo (a : R) : R := rnd (a - split_hi a).
Definition dekker_lo (a b : R) : R :=
  rnd (rnd (rnd (rnd (rnd (split_hi a * split_hi b) - rnd (a * b)) + rnd (split_hi a * split_lo b))
           + rnd (split_lo a * split_hi b)) + rnd (split_lo a * split_lo b)).

Lemma split_hi_flocq (a : R) :
  split_hi a = rnd (rnd (a - rnd (a * (bpow radix2 27 + 1))) + rnd (a * (bpow radix2 27 + 1))).
Proof.
  unfold split_hi, kSplitter; rewrite (Rmult_comm _ a).
  set (c := rnd (a * (bpow radix2 27 + 1))).
  replace (c - a) with (- (a - c)) by ring. rewrite round_NE_opp.
  f_equal; ring.
Qed.

Theorem two_product_exact (a b : R) : F a -> F b ->
  bpow radix2 (-969) <= Rabs (a * b) -> a * b = rnd (a * b) + dekker_lo a b.
Proof.
  intros Fa Fb H.
  pose proof (Dekker radix2 (-1074) 53 (fun z => negb (Z.even z)) ltac:(lia) ltac:(lia) a b Fa Fb (or_introl eq_refl)) as [D _].
  unfold dekker_lo, split_lo.
  set (P := rnd (a * b)); set (hh := rnd (split_hi a * split_hi b)).
  replace (hh - P) with (- P + hh) by ring.
  unfold hh, P; rewrite !split_hi_flocq.
  apply D. right. exact H.
Qed.

(* ---- The sum, operator+ ---- *)

Lemma kTiny_value : kTiny = 16384 * kUnderflow.
Proof.
  unfold kTiny, kUnderflow; replace (-1060)%Z with (14 + -1074)%Z by reflexivity.
  rewrite bpow_plus; simpl (bpow radix2 14); lra.
Qed.

Lemma kInflate_dw_value : kInflate = 1 + 128 * kUnitRoundoff.
Proof.
  unfold kInflate, kUnitRoundoff.
  replace (-46)%Z with (7 + -53)%Z by reflexivity.
  rewrite bpow_plus; simpl; lra.
Qed.

Lemma F_kTiny : F kTiny.
Proof. unfold kTiny; fmt_bpow. Qed.

Lemma F_abs (x : R) : F x -> F (Rabs x).
Proof. apply generic_format_abs. Qed.

(* The computed bound of the sum covers its exact parts: ea + eb + u (p + q). *)
Lemma sum_bound_covers (ea eb p q : R) :
  F ea -> F eb -> F p -> F q -> 0 <= ea -> 0 <= eb -> 0 <= p -> 0 <= q ->
  ea + eb + kUnitRoundoff * (p + q)
    <= rnd (rnd (rnd (ea + eb) + rnd (rnd (kUnitRoundoff * rnd (p + q)) + kTiny)) * kInflate).
Proof.
  intros Fea Feb Fp Fq Ha Hb Hp Hq.
  assert (Hu := u_value); assert (He := eta_pos); assert (Ht := kTiny_value);
    assert (Hk := kInflate_dw_value).
  assert (Hu0 : 0 < kUnitRoundoff) by (rewrite Hu; lra).
  set (s1 := rnd (ea + eb)); set (y1 := rnd (p + q)); set (y2 := rnd (kUnitRoundoff * y1));
    set (y3 := rnd (y2 + kTiny)); set (s2 := rnd (s1 + y3)); set (E := rnd (s2 * kInflate)).
  assert (L1 := rnd_sum_lower ea eb Fea Feb ltac:(lra)); fold s1 in L1.
  assert (L2 := rnd_sum_lower p q Fp Fq ltac:(lra)); fold y1 in L2.
  assert (y10 : 0 <= y1) by (apply rnd_nonneg; lra).
  assert (s10 : 0 <= s1) by (apply rnd_nonneg; lra).
  assert (L3 := rnd_lower (kUnitRoundoff * y1) ltac:(nra)); fold y2 in L3.
  assert (y20 : 0 <= y2) by (apply rnd_nonneg; nra).
  assert (L4 := rnd_sum_lower y2 kTiny (rnd_F _) F_kTiny ltac:(rewrite Ht; lra)); fold y3 in L4.
  assert (y3T : kTiny <= y3) by (apply rnd_ge_F; [exact F_kTiny | lra]).
  assert (L5 := rnd_sum_lower s1 y3 (rnd_F _) (rnd_F _) ltac:(lra)); fold s2 in L5.
  assert (s2T : y3 <= s2) by (apply rnd_ge_F; [apply rnd_F | lra]).
  assert (L6 := rnd_lower (s2 * kInflate) ltac:(rewrite Hk; nra)); fold E in L6.
  assert (M : kUnitRoundoff * (p + q) <= kUnitRoundoff * ((1 + kUnitRoundoff) * y1))
    by (apply Rmult_le_compat_l; lra).
  rewrite Hk in L6. rewrite Ht in L4, y3T. rewrite Hu in *. lra.
Qed.

(* The C++ bound: (a.error + b.error), plus u (|t| + |e|) + kTiny when a low part is nonzero,
   times kInflate. *)
Definition dw_sum_bound (al bl ea eb t e : R) : R :=
  let b0 := rnd (ea + eb) in
  let b1 := rnd (b0 + rnd (rnd (kUnitRoundoff * rnd (Rabs t + Rabs e)) + kTiny)) in
  rnd ((if Req_EM_T al 0 then if Req_EM_T bl 0 then b0 else b1 else b1) * kInflate).

Theorem dw_sum_sound (ah al ea bh bl eb A B : R) :
  F ah -> F al -> F ea -> F bh -> F bl -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - (ah + al)) <= ea -> Rabs (B - (bh + bl)) <= eb ->
  let s := rnd (ah + bh) in let sl := two_sum_lo ah bh in
  let t := rnd (al + bl) in let e := rnd (sl + t) in
  Rabs ((A + B) - (rnd (s + e) + two_sum_lo s e)) <= dw_sum_bound al bl ea eb t e.
Proof.
  intros Fah Fal Fea Fbh Fbl Feb Ha Hb HA HB s sl t e.
  assert (Fs : F s) by apply rnd_F; assert (Fsl : F sl) by (unfold sl, two_sum_lo; apply rnd_F).
  assert (Ft : F t) by apply rnd_F; assert (Fe : F e) by apply rnd_F.
  rewrite (two_sum_exact s e Fs Fe).
  assert (Es : s + sl = ah + bh) by (apply two_sum_exact; assumption).
  replace (A + B - (s + e))
    with ((A - (ah + al)) + (B - (bh + bl)) + ((al + bl) - t) + ((sl + t) - e))
    by lra.
  assert (Et := rnd_sum_error al bl Fal Fbl); fold t in Et.
  assert (Ee := rnd_sum_error sl t Fsl Ft); fold e in Ee.
  rewrite Rabs_minus_sym in Et, Ee.
  assert (Tri : forall w x y z : R, Rabs (w + x + y + z) <= Rabs w + Rabs x + Rabs y + Rabs z).
  { intros w x y z. eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r, Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r, Rplus_le_compat_r, Rabs_triang | lra]. }
  eapply Rle_trans; [apply Tri | ].
  assert (General : ea + eb + kUnitRoundoff * (Rabs t + Rabs e)
            <= rnd (rnd (rnd (ea + eb) + rnd (rnd (kUnitRoundoff * rnd (Rabs t + Rabs e)) + kTiny))
                    * kInflate)).
  { apply (sum_bound_covers ea eb (Rabs t) (Rabs e) Fea Feb (F_abs t Ft) (F_abs e Fe) Ha Hb
      (Rabs_pos t) (Rabs_pos e)). }
  unfold dw_sum_bound.
  destruct (Req_EM_T al 0) as [Za | Na]; [destruct (Req_EM_T bl 0) as [Zb | Nb] | ].
  - (* both low parts zero: the low sums are exact *)
    assert (T0 : t = 0) by (unfold t; rewrite Za, Zb, Rplus_0_r; apply rnd_exact, generic_format_0).
    assert (E0 : e = sl) by (unfold e; rewrite T0, Rplus_0_r; apply rnd_exact, Fsl).
    assert (Z1 : al + bl - t = 0) by (rewrite T0, Za, Zb; ring).
    assert (Z2 : sl + t - e = 0) by (rewrite T0, E0; ring).
    rewrite Z1, Z2, Rabs_R0.
    assert (C := error_term_covers ea eb 0 Fea Feb (generic_format_0 radix2 binary64) Ha Hb (Rle_refl 0)).
    rewrite !Rplus_0_r, (rnd_exact (rnd (ea + eb))) in C by apply rnd_F.
    assert (Hs0 : 0 <= rnd (ea + eb)) by (apply rnd_nonneg; lra).
    assert (Mono : rnd (rnd (ea + eb) * Binary64.kInflate) <= rnd (rnd (ea + eb) * kInflate)).
    { apply rnd_monotone, Rmult_le_compat_l; [exact Hs0 | ].
      rewrite kInflate_dw_value, Binary64.kInflate_value, u_value; lra. }
    lra.
  - lra.
  - lra.
Qed.

(* ---- The product, operator* in two_product's range ---- *)

(* The computed bound of the product covers its exact parts. The arguments are the magnitudes
   |c1|, |c2|, |c|, |e|, |ah|, |al|, |bh|, |bl| and the input bounds. *)
Lemma product_bound_covers (k1 k2 k ke pah pal pbh pbl ea eb : R) :
  F k1 -> F k2 -> F k -> F ke -> F pah -> F pal -> F pbh -> F pbl -> F ea -> F eb ->
  0 <= k1 -> 0 <= k2 -> 0 <= k -> 0 <= ke -> 0 <= pah -> 0 <= pal -> 0 <= pbh -> 0 <= pbl ->
  0 <= ea -> 0 <= eb ->
  kUnitRoundoff * (k1 + k2 + k + ke) + kUnderflow + pal * pbl + (pah + pal) * eb
    + ea * (pbh + pbl) + ea * eb
  <= rnd (rnd (rnd (rnd (kUnitRoundoff * rnd (rnd (rnd (k1 + k2) + k) + ke)) + rnd (pal * pbl))
                + rnd (rnd (rnd (rnd (rnd (pah + pal) * eb) + rnd (ea * rnd (pbh + pbl)))
                            + rnd (ea * eb)) + kTiny)) * kInflate).
Proof.
  intros Fk1 Fk2 Fk Fke Fah Fal Fbh Fbl Fea Feb H1 H2 H3 H4 H5 H6 H7 H8 Ha Hb.
  assert (Hu := u_value); assert (He := eta_pos); assert (Ht := kTiny_value);
    assert (Hk := kInflate_dw_value).
  assert (Hu0 : 0 < kUnitRoundoff) by (rewrite Hu; lra).
  set (r1 := rnd (k1 + k2)); set (r2 := rnd (r1 + k)); set (r3 := rnd (r2 + ke));
    set (rd := rnd (kUnitRoundoff * r3)); set (dr := rnd (pal * pbl));
    set (pa := rnd (pah + pal)); set (q1 := rnd (pa * eb)); set (pb := rnd (pbh + pbl));
    set (q2 := rnd (ea * pb)); set (q3 := rnd (q1 + q2)); set (q4 := rnd (ea * eb));
    set (pr := rnd (q3 + q4)); set (g1 := rnd (rd + dr)); set (g2 := rnd (pr + kTiny));
    set (g3 := rnd (g1 + g2)); set (E := rnd (g3 * kInflate)).
  assert (L1 := rnd_sum_lower k1 k2 Fk1 Fk2 ltac:(lra)); fold r1 in L1.
  assert (r10 : 0 <= r1) by (apply rnd_nonneg; lra).
  assert (L2 := rnd_sum_lower r1 k (rnd_F _) Fk ltac:(lra)); fold r2 in L2.
  assert (r20 : 0 <= r2) by (apply rnd_nonneg; lra).
  assert (L3 := rnd_sum_lower r2 ke (rnd_F _) Fke ltac:(lra)); fold r3 in L3.
  assert (r30 : 0 <= r3) by (apply rnd_nonneg; lra).
  assert (L4 := rnd_lower (kUnitRoundoff * r3) ltac:(nra)); fold rd in L4.
  assert (rd0 : 0 <= rd) by (apply rnd_nonneg; nra).
  assert (L5 := rnd_lower (pal * pbl) ltac:(nra)); fold dr in L5.
  assert (dr0 : 0 <= dr) by (apply rnd_nonneg; nra).
  assert (L6 := rnd_sum_lower pah pal Fah Fal ltac:(lra)); fold pa in L6.
  assert (pa0 : 0 <= pa) by (apply rnd_nonneg; lra).
  assert (M6 : (pah + pal) * eb <= ((1 + kUnitRoundoff) * pa) * eb)
    by (apply Rmult_le_compat_r; lra).
  assert (L7 := rnd_lower (pa * eb) ltac:(nra)); fold q1 in L7.
  assert (q10 : 0 <= q1) by (apply rnd_nonneg; nra).
  assert (L8 := rnd_sum_lower pbh pbl Fbh Fbl ltac:(lra)); fold pb in L8.
  assert (pb0 : 0 <= pb) by (apply rnd_nonneg; lra).
  assert (M8 : ea * (pbh + pbl) <= ea * ((1 + kUnitRoundoff) * pb))
    by (apply Rmult_le_compat_l; lra).
  assert (L9 := rnd_lower (ea * pb) ltac:(nra)); fold q2 in L9.
  assert (q20 : 0 <= q2) by (apply rnd_nonneg; nra).
  assert (L10 := rnd_sum_lower q1 q2 (rnd_F _) (rnd_F _) ltac:(lra)); fold q3 in L10.
  assert (q30 : 0 <= q3) by (apply rnd_nonneg; lra).
  assert (L11 := rnd_lower (ea * eb) ltac:(nra)); fold q4 in L11.
  assert (q40 : 0 <= q4) by (apply rnd_nonneg; nra).
  assert (L12 := rnd_sum_lower q3 q4 (rnd_F _) (rnd_F _) ltac:(lra)); fold pr in L12.
  assert (pr0 : 0 <= pr) by (apply rnd_nonneg; lra).
  assert (L13 := rnd_sum_lower rd dr (rnd_F _) (rnd_F _) ltac:(lra)); fold g1 in L13.
  assert (g10 : 0 <= g1) by (apply rnd_nonneg; lra).
  assert (L14 := rnd_sum_lower pr kTiny (rnd_F _) F_kTiny ltac:(rewrite Ht; lra)); fold g2 in L14.
  assert (g2T : kTiny <= g2) by (apply rnd_ge_F; [exact F_kTiny | lra]).
  assert (L15 := rnd_sum_lower g1 g2 (rnd_F _) (rnd_F _) ltac:(rewrite Ht in g2T; lra));
    fold g3 in L15.
  assert (g3T : g2 <= g3) by (apply rnd_ge_F; [apply rnd_F | lra]).
  assert (L16 := rnd_lower (g3 * kInflate) ltac:(rewrite Hk, Ht in *; nra)); fold E in L16.
  rewrite Hk in L16. rewrite Ht in L14, g2T. rewrite Hu in *. lra.
Qed.

(* The C++ bound of operator* in range:
   ((rounding + dropped) + (propagated + kTiny)) * kInflate. *)
Definition dw_product_bound (ah al ea bh bl eb c1 c2 c e : R) : R :=
  let rounding :=
    rnd (kUnitRoundoff * rnd (rnd (rnd (Rabs c1 + Rabs c2) + Rabs c) + Rabs e)) in
  let dropped := rnd (Rabs al * Rabs bl) in
  let propagated := rnd (rnd (rnd (rnd (Rabs ah + Rabs al) * eb)
                              + rnd (ea * rnd (Rabs bh + Rabs bl))) + rnd (ea * eb)) in
  rnd (rnd (rnd (rounding + dropped) + rnd (propagated + kTiny)) * kInflate).

Lemma abs_prod_le (x y X Y : R) : Rabs x <= X -> Rabs y <= Y -> Rabs (x * y) <= X * Y.
Proof.
  intros Hx Hy; rewrite Rabs_mult.
  apply Rmult_le_compat; try apply Rabs_pos; assumption.
Qed.

Theorem dw_product_sound (ah al ea bh bl eb A B : R) :
  F ah -> F al -> F ea -> F bh -> F bl -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - (ah + al)) <= ea -> Rabs (B - (bh + bl)) <= eb ->
  bpow radix2 (-900) <= Rabs (rnd (ah * bh)) ->
  let p := rnd (ah * bh) in let t := dekker_lo ah bh in
  let c1 := rnd (ah * bl) in let c2 := rnd (al * bh) in
  let c := rnd (c1 + c2) in let e := rnd (t + c) in
  Rabs (A * B - (rnd (p + e) + two_sum_lo p e))
    <= dw_product_bound ah al ea bh bl eb c1 c2 c e.
Proof.
  intros Fah Fal Fea Fbh Fbl Feb Ha Hb HA HB Hrange p t c1 c2 c e.
  assert (Fp : F p) by apply rnd_F; assert (Ft : F t) by (unfold t, dekker_lo; apply rnd_F).
  assert (Fc1 : F c1) by apply rnd_F; assert (Fc2 : F c2) by apply rnd_F.
  assert (Fc : F c) by apply rnd_F; assert (Fe : F e) by apply rnd_F.
  rewrite (two_sum_exact p e Fp Fe).
  assert (Hr : bpow radix2 (-969) <= Rabs (ah * bh)).
  { destruct (Rle_lt_dec (bpow radix2 (-969)) (Rabs (ah * bh))) as [h | h]; [exact h | exfalso].
    assert (Hle : Rabs (rnd (ah * bh)) <= bpow radix2 (-969)).
    { apply abs_round_le_generic; auto with typeclass_instances; [fmt_bpow | lra]. }
    assert (bpow radix2 (-969) < bpow radix2 (-900)) by (apply bpow_lt; lia).
    lra. }
  assert (D := two_product_exact ah bh Fah Fbh Hr); fold p t in D.
  assert (Eq : A * B - (p + e)
     = (ah * bl - c1) + (al * bh - c2) + ((c1 + c2) - c) + ((t + c) - e) + al * bl
       + (ah + al) * (B - (bh + bl)) + (A - (ah + al)) * (bh + bl)
       + (A - (ah + al)) * (B - (bh + bl))).
  { replace p with (ah * bh - t) by lra. ring. }
  rewrite Eq.
  assert (E1 := rnd_error (ah * bl)); fold c1 in E1.
  assert (E2 := rnd_error (al * bh)); fold c2 in E2.
  assert (E3 := rnd_sum_error c1 c2 Fc1 Fc2); fold c in E3.
  assert (E4 := rnd_sum_error t c Ft Fc); fold e in E4.
  rewrite Rabs_minus_sym in E1, E2, E3, E4.
  assert (E5 : Rabs (al * bl) <= Rabs al * Rabs bl) by (rewrite Rabs_mult; lra).
  assert (E6 := abs_prod_le (ah + al) (B - (bh + bl)) (Rabs ah + Rabs al) eb
                  (Rabs_triang ah al) HB).
  assert (E7 := abs_prod_le (A - (ah + al)) (bh + bl) ea (Rabs bh + Rabs bl)
                  HA (Rabs_triang bh bl)).
  assert (E8 := abs_prod_le (A - (ah + al)) (B - (bh + bl)) ea eb HA HB).
  assert (C := product_bound_covers (Rabs c1) (Rabs c2) (Rabs c) (Rabs e) (Rabs ah) (Rabs al)
                 (Rabs bh) (Rabs bl) ea eb (F_abs _ Fc1) (F_abs _ Fc2) (F_abs _ Fc) (F_abs _ Fe)
                 (F_abs _ Fah) (F_abs _ Fal) (F_abs _ Fbh) (F_abs _ Fbl) Fea Feb
                 (Rabs_pos _) (Rabs_pos _) (Rabs_pos _) (Rabs_pos _) (Rabs_pos _) (Rabs_pos _)
                 (Rabs_pos _) (Rabs_pos _) Ha Hb).
  unfold dw_product_bound.
  apply Rabs_le_inv in E1; apply Rabs_le_inv in E2; apply Rabs_le_inv in E3;
    apply Rabs_le_inv in E4; apply Rabs_le_inv in E5; apply Rabs_le_inv in E6;
    apply Rabs_le_inv in E7; apply Rabs_le_inv in E8.
  apply Rabs_le; split; lra.
Qed.

(* ---- operator*, the other branches ---- *)

(* magnitude(x) = (fabs(x.hi) + fabs(x.lo)) + x.error *)
Definition dw_magnitude (h l err : R) : R := rnd (rnd (Rabs h + Rabs l) + err).

Lemma magnitude_covers (h l err X : R) :
  F h -> F l -> F err -> 0 <= err -> Rabs (X - (h + l)) <= err ->
  0 <= dw_magnitude h l err /\ Rabs X <= (1 + kUnitRoundoff) * (1 + kUnitRoundoff) * dw_magnitude h l err.
Proof.
  intros Fh Fl Fe He HX; unfold dw_magnitude.
  assert (Hu := u_value).
  assert (L1 := rnd_sum_lower (Rabs h) (Rabs l) (F_abs _ Fh) (F_abs _ Fl)
                  ltac:(assert (Hh := Rabs_pos h); assert (Hl := Rabs_pos l); lra)).
  set (s := rnd (Rabs h + Rabs l)) in *.
  assert (s0 : 0 <= s) by (apply rnd_nonneg; assert (Hh := Rabs_pos h); assert (Hl := Rabs_pos l); lra).
  assert (L2 := rnd_sum_lower s err (rnd_F _) Fe ltac:(lra)).
  set (m := rnd (s + err)) in *.
  assert (m0 : 0 <= m) by (apply rnd_nonneg; lra).
  split; [exact m0 | ].
  assert (T : Rabs X <= Rabs h + Rabs l + err).
  { replace X with ((X - (h + l)) + h + l) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r, Rabs_triang | ].
    assert (Hh := Rabs_pos h); lra. }
  rewrite Hu in *; nra.
Qed.

(* Out of two_product's range: the result is 0 + 0 with the bound
   (magnitude(a) magnitude(b) + kTiny) kInflate; it holds for any doubles (no range premise). *)
Theorem dw_product_crude_sound (ah al ea bh bl eb A B : R) :
  F ah -> F al -> F ea -> F bh -> F bl -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - (ah + al)) <= ea -> Rabs (B - (bh + bl)) <= eb ->
  Rabs (A * B - (0 + 0))
    <= rnd (rnd (rnd (dw_magnitude ah al ea * dw_magnitude bh bl eb) + kTiny) * kInflate).
Proof.
  intros Fah Fal Fea Fbh Fbl Feb Ha Hb HA HB.
  destruct (magnitude_covers ah al ea A Fah Fal Fea Ha HA) as [ma0 MA].
  destruct (magnitude_covers bh bl eb B Fbh Fbl Feb Hb HB) as [mb0 MB].
  set (ma := dw_magnitude ah al ea) in *; set (mb := dw_magnitude bh bl eb) in *.
  assert (Hu := u_value); assert (He := eta_pos); assert (Ht := kTiny_value);
    assert (Hk := kInflate_dw_value).
  set (w := (1 + kUnitRoundoff) * (1 + kUnitRoundoff)) in *.
  assert (w0 : 0 <= w) by (unfold w; rewrite Hu; lra).
  assert (P : Rabs (A * B) <= (w * w) * (ma * mb)).
  { rewrite Rabs_mult.
    replace ((w * w) * (ma * mb)) with ((w * ma) * (w * mb)) by ring.
    apply Rmult_le_compat; try apply Rabs_pos; assumption. }
  assert (L1 := rnd_lower (ma * mb) ltac:(nra)).
  set (m := rnd (ma * mb)) in *.
  assert (m0 : 0 <= m) by (apply rnd_nonneg; nra).
  assert (L2 := rnd_sum_lower m kTiny (rnd_F _) F_kTiny ltac:(rewrite Ht; lra)).
  set (g := rnd (m + kTiny)) in *.
  assert (gT : kTiny <= g) by (apply rnd_ge_F; [exact F_kTiny | lra]).
  assert (L3 := rnd_lower (g * kInflate) ltac:(rewrite Hk, Ht in *; nra)).
  set (E := rnd (g * kInflate)) in *.
  replace (A * B - (0 + 0)) with (A * B) by ring.
  unfold w in P. rewrite Hk in L3. rewrite Ht in L2, gT. rewrite Hu in *. lra.
Qed.

(* An exactly zero factor (hi = lo = error = 0): the C++ returns an exact 0. *)
Theorem dw_product_zero (bh bl eb A B : R) :
  Rabs (A - (0 + 0)) <= 0 -> Rabs (B - (bh + bl)) <= eb -> A * B = 0 + 0.
Proof.
  intros HA _.
  assert (A = 0) by (assert (H0 := Rabs_pos (A - (0 + 0))); apply Rabs_le_inv in HA; lra).
  subst; ring.
Qed.

(* operator-: a + (-b), the negation exact. *)
Theorem dw_difference_sound (ah al ea bh bl eb A B : R) :
  F ah -> F al -> F ea -> F bh -> F bl -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - (ah + al)) <= ea -> Rabs (B - (bh + bl)) <= eb ->
  let s := rnd (ah + - bh) in let sl := two_sum_lo ah (- bh) in
  let t := rnd (al + - bl) in let e := rnd (sl + t) in
  Rabs ((A - B) - (rnd (s + e) + two_sum_lo s e)) <= dw_sum_bound al (- bl) ea eb t e.
Proof.
  intros Fah Fal Fea Fbh Fbl Feb Ha Hb HA HB.
  assert (HnB : Rabs (- B - (- bh + - bl)) <= eb)
    by (replace (- B - (- bh + - bl)) with (- (B - (bh + bl))) by ring; rewrite Rabs_Ropp; exact HB).
  exact (dw_sum_sound ah al ea (- bh) (- bl) eb A (- B) Fah Fal Fea
           (generic_format_opp _ _ _ Fbh) (generic_format_opp _ _ _ Fbl) Feb Ha Hb HA HnB).
Qed.

(* ---- certain_sign ---- *)

(* After operator+ and operator* (both end with two_sum): |lo| <= u |hi|. *)
Theorem dw_renormalised (s e : R) :
  F s -> F e -> Rabs (two_sum_lo s e) <= kUnitRoundoff * Rabs (rnd (s + e)).
Proof.
  intros Fs Fe.
  assert (X := two_sum_exact s e Fs Fe).
  replace (two_sum_lo s e) with (- (rnd (s + e) - (s + e))) by lra.
  rewrite Rabs_Ropp; apply rnd_sum_error; assumption.
Qed.

Lemma F_small_zero (x : R) : F x -> Rabs x < bpow radix2 (-1074) -> x = 0.
Proof.
  intros Fx Hx.
  destruct (Req_dec x 0) as [Z | Nz]; [exact Z | exfalso].
  assert (Fa := F_abs x Fx).
  assert (P : 0 < Rabs x) by (apply Rabs_pos_lt; exact Nz).
  assert (G := generic_format_ge_bpow radix2 binary64 (-1074)
                 ltac:(intros k; unfold FLT_exp; lia) (Rabs x) P Fa).
  lra.
Qed.

(* certain_sign: 0.5 |hi| > error gives the sign of hi, when |lo| <= u |hi|. *)
Theorem dw_certain_sign_sound (hi lo err X : R) :
  F hi -> F lo -> Rabs lo <= kUnitRoundoff * Rabs hi -> Rabs (X - (hi + lo)) <= err ->
  err < rnd (/2 * Rabs hi) -> (0 < hi -> 0 < X) /\ (hi < 0 -> X < 0).
Proof.
  intros Fhi Flo Hlo HX Hs.
  assert (Hu := u_value).
  assert (Key : Rabs (X - hi) < Rabs hi).
  { assert (T : Rabs (X - hi) <= Rabs lo + err).
    { replace (X - hi) with (lo + (X - (hi + lo))) by ring.
      eapply Rle_trans; [apply Rabs_triang | lra]. }
    destruct (Rle_lt_dec (bpow radix2 (-1021)) (Rabs hi)) as [Big | Small].
    - (* halving is exact *)
      assert (Ex : rnd (/2 * Rabs hi) = /2 * Rabs hi).
      { apply rnd_exact.
        replace (/2 * Rabs hi) with (Rabs hi * bpow radix2 (-1)) by (simpl; lra).
        apply scale_exact; [apply F_abs, Fhi | ].
        rewrite Rabs_pos_eq by (assert (H0 := Rabs_pos hi); simpl; lra).
        replace (-1022)%Z with (-1021 + -1)%Z by reflexivity.
        rewrite bpow_plus; apply Rmult_le_compat_r; [apply bpow_ge_0 | exact Big]. }
      rewrite Ex in Hs.
      assert (0 < Rabs hi) by (generalize (bpow_gt_0 radix2 (-1021)); lra).
      rewrite Hu in Hlo; lra.
    - (* subnormal hi: lo is 0, and fl(|hi| / 2) <= |hi| *)
      assert (L0 : lo = 0).
      { apply F_small_zero; [exact Flo | ].
        assert (bpow radix2 (-1021) = bpow radix2 53 * bpow radix2 (-1074))
          by (rewrite <- bpow_plus; f_equal).
        assert (bpow radix2 53 = 9007199254740992) by reflexivity.
        generalize (bpow_gt_0 radix2 (-1074)); rewrite Hu in Hlo; nra. }
      assert (M : rnd (/2 * Rabs hi) <= Rabs hi).
      { rewrite <- (rnd_exact (Rabs hi)) at 2 by (apply F_abs, Fhi).
        apply rnd_monotone; assert (H0 := Rabs_pos hi); lra. }
      rewrite L0, Rabs_R0 in T; lra. }
  split; intros Hh.
  - rewrite (Rabs_pos_eq hi) in Key by lra.
    apply Rabs_def2 in Key; lra.
  - rewrite (Rabs_left hi) in Key by lra.
    apply Rabs_def2 in Key; lra.
Qed.

(* The hypotheses are satisfiable: 1 * 1 as double words, in two_product's range. *)
Example dw_product_sound_instance :
  Rabs (1 * 1 - (rnd (rnd (1 * 1) + rnd (dekker_lo 1 1 + rnd (rnd (1 * 0) + rnd (0 * 1))))
                 + two_sum_lo (rnd (1 * 1)) (rnd (dekker_lo 1 1 + rnd (rnd (1 * 0) + rnd (0 * 1))))))
    <= dw_product_bound 1 0 0 1 0 0 (rnd (1 * 0)) (rnd (0 * 1)) (rnd (rnd (1 * 0) + rnd (0 * 1)))
         (rnd (dekker_lo 1 1 + rnd (rnd (1 * 0) + rnd (0 * 1)))).
Proof.
  assert (F1 : F 1) by (replace 1 with (bpow radix2 0) by reflexivity; fmt_bpow).
  assert (F0 : F 0) by apply generic_format_0.
  apply (dw_product_sound 1 0 0 1 0 0 1 1 F1 F0 F0 F1 F0 F0 (Rle_refl 0) (Rle_refl 0));
    try (rewrite Rplus_0_r, Rminus_diag_eq, Rabs_R0 by reflexivity; apply Rle_refl).
  rewrite Rmult_1_r, rnd_exact, Rabs_R1 by exact F1.
  apply (bpow_le radix2 (-900) 0); lia.
Qed.

(* certain_sign on 1 + 0 with bound 0 answers +1, and the theorem gives 0 < X. *)
Example dw_certain_sign_instance : (0 < 1 -> 0 < 1) /\ (1 < 0 -> 1 < 0).
Proof.
  assert (F1 : F 1) by (replace 1 with (bpow radix2 0) by reflexivity; fmt_bpow).
  apply (dw_certain_sign_sound 1 0 0 1 F1 (generic_format_0 _ _)).
  - rewrite Rabs_R0; apply Rmult_le_pos; [apply bpow_ge_0 | apply Rabs_pos].
  - rewrite Rplus_0_r, Rminus_diag_eq, Rabs_R0 by reflexivity; apply Rle_refl.
  - rewrite Rabs_R1, rnd_exact; [lra | ].
    replace (/2 * 1) with (bpow radix2 (-1)) by (simpl; lra); fmt_bpow.
Qed.

(* scaled(): the strict tests miss the tie that rounds up onto 2^-1022 (see the header). *)
Theorem dw_scaled_strict_test_unsound :
  let hi := 1 - bpow radix2 (-53) in let lo := 0 in let err := 0 in
  let f := bpow radix2 (-1022) in
  F hi /\ hi <> 0 /\ ~ (Rabs (rnd (hi * f)) < bpow radix2 (-1022)) /\
  rnd (lo * f) = 0 /\ rnd (err * f) = 0 /\
  Rabs ((hi + lo) * f - (rnd (hi * f) + rnd (lo * f))) = kUnderflow / 2 /\
  rnd (err * f) < Rabs ((hi + lo) * f - (rnd (hi * f) + rnd (lo * f))).
Proof.
  intros hi lo err f.
  assert (R : rnd (hi * f) = bpow radix2 (-1022)) by (unfold hi, f; gappa).
  assert (Hx : F hi) by (unfold hi; gappa).
  assert (Hu : bpow radix2 (-53) = / 9007199254740992) by (simpl bpow; f_equal).
  assert (Eta := eta_pos).
  assert (Z : rnd (0 * f) = 0) by (rewrite Rmult_0_l; apply rnd_exact, generic_format_0).
  assert (D : Rabs ((hi + lo) * f - (rnd (hi * f) + rnd (lo * f))) = kUnderflow / 2).
  { unfold lo; rewrite Z, R, Rplus_0_r, Rplus_0_r; unfold hi, f.
    replace ((1 - bpow radix2 (-53)) * bpow radix2 (-1022) - bpow radix2 (-1022))
      with (- (bpow radix2 (-53) * bpow radix2 (-1022))) by ring.
    rewrite Rabs_Ropp, <- bpow_plus, Rabs_pos_eq by apply bpow_ge_0.
    unfold kUnderflow; replace (-1074)%Z with (1 + (-53 + -1022))%Z by reflexivity.
    rewrite (bpow_plus radix2 1); simpl (bpow radix2 1); simpl (IZR (Zaux.radix_val radix2)).
    lra. }
  repeat split.
  - exact Hx.
  - unfold hi; rewrite Hu; lra.
  - rewrite R; rewrite Rabs_pos_eq by apply bpow_ge_0; lra.
  - exact Z.
  - exact Z.
  - exact D.
  - unfold err; rewrite Z, D; lra.
Qed.
