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
     a.lo != 0 || b.lo != 0.

   Verdict: holds as stated, in the model (no overflow; the C++ sends infinities and NaN to
   "no sign certain", not modelled). Flocq's Dekker theorem needs only |a b| >= 2^-969 in this
   model (no upper exponent): the C++ range test is stronger than needed for exactness; its
   upper limits matter only for IEEE overflow, which the model does not have. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Pff.Pff2Flocq.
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

(* ---- The sum (operator+) ---- *)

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
