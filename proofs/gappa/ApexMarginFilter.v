(* HEADER-PLACEHOLDER *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Mult_error.
From TentsGappa Require Import Binary64.
Open Scope R_scope.

(* apex_margin_filter.hpp, apex_margin_filter_detail (kUnitRoundoff is Binary64.v's). *)
Definition kBetaInflate : R := 1 + bpow radix2 (-40).
Definition kDetFactor : R := 4.
Definition kGamma1 : R := 2 * kUnitRoundoff.
Definition kGamma2 : R := 3 * kUnitRoundoff.
Definition kGamma3 : R := 4 * kUnitRoundoff.
(* Transcribed for the C++ expression of beta0; its value is not used by the proof (any
   non-negative double would do) and its purpose, the underflows, is not proved here. *)
Definition floor600 : R := bpow radix2 (-600).

Local Notation u := kUnitRoundoff.
Local Notation U := (1 + kUnitRoundoff).

(* ---------------------------------------------------------------------------------- *)
(* Rounding facts. *)

(* The relative error bound of one rounding: what holds for every sum of doubles
   (rnd_sum_error) and for a product that does not underflow (rel_normal0). *)
Definition rel (x : R) : Prop := Rabs (rnd x - x) <= u * Rabs (rnd x).

(* The no-underflow condition on the exact value of one rounded product. *)
Definition normal0 (x : R) : Prop := x = 0 \/ bpow radix2 (-1022) <= Rabs x.

Lemma u_pos : 0 <= u.
Proof. apply bpow_ge_0. Qed.

Lemma rnd_zero : rnd 0 = 0.
Proof. apply round_0; exact _. Qed.

Lemma rnd_abs' (x : R) : rnd (Rabs x) = Rabs (rnd x).
Proof.
  apply round_NE_abs; try exact _.
  all: try (apply exists_NE_FLT; right; reflexivity).
Qed.

Lemma rel_normal0 (x : R) : normal0 x -> rel x.
Proof.
  unfold rel; intros [Z | H].
  - subst; rewrite rnd_zero, Rminus_0_r, Rabs_R0; generalize u_pos; lra.
  - assert (Hn : bpow radix2 (-1022) <= Rabs (rnd x)).
    { apply abs_round_ge_generic; auto with typeclass_instances. fmt_bpow. }
    eapply Rle_trans; [apply error_half_ulp | apply half_ulp_normal; exact Hn].
Qed.

Lemma rel_sum (a b : R) : F a -> F b -> rel (a + b).
Proof. intros; apply rnd_sum_error; assumption. Qed.

Lemma rel_diff (a b : R) : F a -> F b -> rel (a - b).
Proof. intros Fa Fb; unfold Rminus; apply rel_sum; [exact Fa | apply generic_format_opp; exact Fb]. Qed.

(* A non-negative x is at most (1 + u) fl(x). *)
Lemma rel_up (x : R) : 0 <= x -> rel x -> x <= U * rnd x.
Proof.
  unfold rel; intros Hx H.
  assert (Hr := rnd_nonneg _ Hx).
  rewrite (Rabs_pos_eq (rnd x)) in H by exact Hr.
  apply Rabs_le_inv in H; lra.
Qed.

Lemma rel_abs (x : R) : rel x -> Rabs x <= U * Rabs (rnd x).
Proof.
  unfold rel; intros H.
  assert (T : Rabs x <= Rabs (rnd x) + Rabs (rnd x - x)).
  { replace x with (rnd x - (rnd x - x)) at 1 by ring.
    eapply Rle_trans; [apply Rabs_triang | rewrite Rabs_Ropp; lra]. }
  lra.
Qed.

Lemma rel_err (x : R) : rel x -> Rabs (rnd x - x) <= u * Rabs (rnd x).
Proof. auto. Qed.

Lemma bpow1 : bpow radix2 1 = 2.
Proof. reflexivity. Qed.

Lemma F_two_abs (x : R) : F x -> rnd (2 * Rabs x) = 2 * Rabs x.
Proof.
  intros Fx; apply rnd_exact.
  replace (2 * Rabs x) with (Rabs x * bpow radix2 1) by (rewrite bpow1; ring).
  apply mult_bpow_pos_exact_FLT; [apply generic_format_abs; exact Fx | lia].
Qed.

Lemma F_1 : F 1.
Proof. replace 1 with (bpow radix2 0) by reflexivity; fmt_bpow. Qed.

Lemma rnd_ge_1 (x : R) : 1 <= x -> 1 <= rnd x.
Proof. intros; apply rnd_ge_F; [exact F_1 | assumption]. Qed.

Lemma rnd_mul_ge (a k : R) : F a -> 0 <= a -> 1 <= k -> a <= rnd (a * k).
Proof.
  intros Fa Ha Hk; apply rnd_ge_F; [exact Fa | ].
  replace a with (a * 1) at 1 by ring; apply Rmult_le_compat_l; lra.
Qed.

Lemma rnd_mul_ge' (a k : R) : F a -> 0 <= a -> 1 <= k -> a <= rnd (k * a).
Proof. intros Fa Ha Hk; rewrite Rmult_comm; apply rnd_mul_ge; assumption. Qed.

Lemma sq_nonneg (x : R) : 0 <= x * x.
Proof. apply Rle_0_sqr. Qed.

Ltac pos :=
  match goal with
  | |- 0 <= ?x * ?x => apply sq_nonneg
  | |- 0 <= _ * _ => apply Rmult_le_pos; pos
  | |- 0 <= _ + _ => apply Rplus_le_le_0_compat; pos
  | |- 0 <= Rabs _ => apply Rabs_pos
  | _ => first [assumption | lra]
  end.

Lemma mul_le (k x y : R) : 0 <= k -> x <= y -> k * x <= k * y.
Proof. intros; apply Rmult_le_compat_l; assumption. Qed.

Lemma Upow_ge_1 (n : nat) : 1 <= U ^ n.
Proof. apply pow_R1_Rle; generalize u_pos; lra. Qed.

Lemma Upow_mono (m n : nat) : (m <= n)%nat -> U ^ m <= U ^ n.
Proof. intros; apply Rle_pow; [generalize u_pos; lra | assumption]. Qed.

Lemma Upow_S (n : nat) : U ^ S n = U * U ^ n.
Proof. reflexivity. Qed.

(* The arithmetic of the final step: (1 + u)^22 <= kBetaInflate. *)
Lemma inflate_covers : U ^ 22 <= kBetaInflate.
Proof.
  unfold kBetaInflate; rewrite u_value.
  replace (bpow radix2 (-40)) with (/ 1099511627776) by (simpl bpow; f_equal).
  simpl pow. lra.
Qed.

(* |w^2 - W^2| <= E (2 |w| + E) when |w - W| <= E. *)
Lemma sq_diff (w W E : R) : Rabs (w - W) <= E -> Rabs (w * w - W * W) <= E * (2 * Rabs w + E).
Proof.
  intros H.
  assert (HE : 0 <= E) by (generalize (Rabs_pos (w - W)); lra).
  replace (w * w - W * W) with ((w - W) * (w + W)) by ring.
  rewrite Rabs_mult.
  assert (T : Rabs (w + W) <= 2 * Rabs w + E).
  { replace (w + W) with (2 * w - (w - W)) by ring.
    eapply Rle_trans; [apply Rabs_triang | rewrite Rabs_Ropp, Rabs_mult, (Rabs_pos_eq 2) by lra; lra]. }
  apply Rmult_le_compat; [apply Rabs_pos | apply Rabs_pos | exact H | exact T].
Qed.

Lemma sq_diff_K (w W e K : R) :
  1 <= K -> 0 <= e -> Rabs (w - W) <= K * e -> Rabs (w * w - W * W) <= K * K * (e * (2 * Rabs w + e)).
Proof.
  intros HK He H.
  eapply Rle_trans; [apply sq_diff; exact H | ].
  assert (Hw := Rabs_pos w).
  assert (A : K * e * (2 * Rabs w) <= K * K * (e * (2 * Rabs w))).
  { replace (K * e * (2 * Rabs w)) with (1 * (K * (e * (2 * Rabs w)))) by ring.
    replace (K * K * (e * (2 * Rabs w))) with (K * (K * (e * (2 * Rabs w)))) by ring.
    apply Rmult_le_compat_r; [ | exact HK]. apply Rmult_le_pos; [lra | nra]. }
  nra.
Qed.

(* ---------------------------------------------------------------------------------- *)
(* One cone, given the probe's q and qe (prepare() per cone, and decide()'s loop over k). *)

(* s2 = slope * slope, v2 = speed * speed *)
Definition sq (s : R) : R := rnd (s * s).
(* c.l = s2 * d2 with d2 = d * d *)
Definition lval (s d : R) : R := rnd (sq s * rnd (d * d)).
(* the three factors of s2 * (1 + 2 * u) * ed * (2 * std::fabs(d) + ed) *)
Definition z1 (s : R) : R := rnd (sq s * rnd (1 + rnd (2 * u))).
Definition z2 (s ed : R) : R := rnd (z1 s * ed).
Definition z3 (d ed : R) : R := rnd (rnd (2 * Rabs d) + ed).
(* c.beta0 = (kDetFactor * u * c.l + s2 * (1 + 2 * u) * ed * (2 * std::fabs(d) + ed)) + kBoundFloor *)
Definition beta0 (s d ed : R) : R :=
  rnd (rnd (rnd (rnd (kDetFactor * u) * lval s d) + rnd (z2 s ed * z3 d ed)) + floor600).
(* gradient_side = (1 + u) * qe + u * q *)
Definition gside (q qe : R) : R := rnd (rnd (rnd (1 + u) * qe) + rnd (u * q)).
(* big_r = c.v2 * q; m = c.l - big_r *)
Definition bigR (v q : R) : R := rnd (sq v * q).
Definition mval (s d v q : R) : R := rnd (lval s d - bigR v q).
(* bound = ((c.beta0 + (u * big_r + c.v2 * gradient_side)) + u * std::fabs(m)) * kBetaInflate *)
Definition bsum (s d ed v q qe : R) : R :=
  rnd (rnd (beta0 s d ed + rnd (rnd (u * bigR v q) + rnd (sq v * gside q qe)))
       + rnd (u * Rabs (mval s d v q))).
Definition bound (s d ed v q qe : R) : R := rnd (bsum s d ed v q qe * kBetaInflate).

(* The named hypothesis: no product of the cone's part underflows. *)
Definition no_underflow_cone (s d ed v q qe : R) : Prop :=
  normal0 (s * s) /\ normal0 (d * d) /\ normal0 (sq s * rnd (d * d)) /\ normal0 (v * v) /\
  normal0 (rnd (kDetFactor * u) * lval s d) /\ normal0 (z1 s * ed) /\
  normal0 (z2 s ed * z3 d ed) /\ normal0 (u * q) /\ normal0 (sq v * q) /\
  normal0 (u * bigR v q) /\ normal0 (sq v * gside q qe) /\
  normal0 (u * Rabs (mval s d v q)) /\ normal0 (bsum s d ed v q qe * kBetaInflate).

Lemma F_4u : F (4 * u).
Proof.
  replace (4 * u) with (bpow radix2 (-51)).
  - fmt_bpow.
  - unfold kUnitRoundoff; replace (-51)%Z with (2 + -53)%Z by reflexivity.
    rewrite bpow_plus; replace (bpow radix2 2) with 4 by reflexivity; ring.
Qed.

(* prepare(): beta0 covers |L - s^2 det^2|. *)
Lemma beta0_covers (s d ed det : R) :
  F s -> F d -> F ed -> 0 <= ed -> Rabs (d - det) <= ed ->
  normal0 (s * s) -> normal0 (d * d) -> normal0 (sq s * rnd (d * d)) ->
  normal0 (rnd (kDetFactor * u) * lval s d) -> normal0 (z1 s * ed) ->
  normal0 (z2 s ed * z3 d ed) ->
  Rabs (s * s * (det * det) - lval s d) <= U ^ 5 * beta0 s d ed.
Proof.
  intros Fs Fd Fed Hed Hdet N1 N2 N3 N4 N5 N6.
  assert (Hu := u_pos).
  set (S2 := sq s) in *. set (d2 := rnd (d * d)) in *. unfold lval in *.
  set (L := rnd (S2 * d2)) in *.
  assert (HS0 : 0 <= S2) by (unfold S2, sq; apply rnd_nonneg; nra).
  assert (Hd0 : 0 <= d2) by (apply rnd_nonneg; nra).
  assert (HL0 : 0 <= L) by (apply rnd_nonneg; nra).
  assert (FS2 : F S2) by apply rnd_F.
  assert (ES := rel_normal0 _ N1); unfold rel in ES; change (rnd (s * s)) with S2 in ES.
  assert (Ed := rel_normal0 _ N2); unfold rel in Ed; change (rnd (d * d)) with d2 in Ed.
  assert (EL := rel_normal0 _ N3); unfold rel in EL; change (rnd (S2 * d2)) with L in EL.
  rewrite (Rabs_pos_eq S2) in ES by exact HS0.
  rewrite (Rabs_pos_eq d2) in Ed by exact Hd0.
  rewrite (Rabs_pos_eq L) in EL by exact HL0.
  (* the error *)
  assert (Hdd : Rabs (det * det - d * d) <= ed * (2 * Rabs d + ed)).
  { rewrite Rabs_minus_sym; apply sq_diff; exact Hdet. }
  assert (Hss : s * s <= U * S2) by (apply Rabs_le_inv in ES; lra).
  assert (Hd2 : d * d <= U * d2) by (apply Rabs_le_inv in Ed; lra).
  assert (HSd : S2 * d2 <= U * L) by (apply Rabs_le_inv in EL; lra).
  assert (Hs0 : 0 <= s * s) by nra.
  assert (Hdd0 : 0 <= d * d) by nra.
  assert (T1 : Rabs (s * s * (det * det - d * d)) <= U * S2 * (ed * (2 * Rabs d + ed))).
  { rewrite Rabs_mult, (Rabs_pos_eq (s * s)) by exact Hs0.
    apply Rmult_le_compat; [exact Hs0 | apply Rabs_pos | exact Hss | exact Hdd]. }
  assert (T2 : Rabs ((s * s - S2) * (d * d)) <= u * U * U * L).
  { rewrite Rabs_mult, (Rabs_pos_eq (d * d)) by exact Hdd0.
    rewrite Rabs_minus_sym.
    assert (A : Rabs (S2 - s * s) * (d * d) <= u * S2 * (U * d2))
      by (apply Rmult_le_compat; [apply Rabs_pos | exact Hdd0 | exact ES | exact Hd2]).
    assert (B : u * U * (S2 * d2) <= u * U * (U * L)) by (apply mul_le; [nra | exact HSd]).
    nra. }
  assert (T3 : Rabs (S2 * (d * d - d2)) <= u * U * L).
  { rewrite Rabs_mult, (Rabs_pos_eq S2) by exact HS0. rewrite Rabs_minus_sym.
    assert (A : S2 * Rabs (d2 - d * d) <= S2 * (u * d2)) by (apply mul_le; [exact HS0 | exact Ed]).
    assert (B : u * (S2 * d2) <= u * (U * L)) by (apply mul_le; [exact Hu | exact HSd]).
    nra. }
  assert (T4 : Rabs (S2 * d2 - L) <= u * L) by (rewrite Rabs_minus_sym; exact EL).
  assert (Herr : Rabs (s * s * (det * det) - L)
                 <= U * S2 * (ed * (2 * Rabs d + ed)) + (u * U * U + u * U + u) * L).
  { replace (s * s * (det * det) - L)
      with (s * s * (det * det - d * d) + (s * s - S2) * (d * d) + S2 * (d * d - d2) + (S2 * d2 - L))
      by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rplus_le_compat_r; apply Rabs_triang | ].
    lra. }
  (* the computed beta0 *)
  unfold beta0; change (lval s d) with L in N4 |- *.
  assert (E4 : rnd (kDetFactor * u) = 4 * u) by (unfold kDetFactor; apply rnd_exact; exact F_4u).
  rewrite E4 in N4 |- *.
  set (X := rnd (4 * u * L)).
  assert (HX : 4 * u * L <= U * X) by (apply rel_up; [nra | apply rel_normal0; exact N4]).
  unfold z2, z1, z3 in *; fold S2 in N5, N6 |- *.
  assert (Hk : 1 <= rnd (1 + rnd (2 * u))).
  { apply rnd_ge_1. assert (0 <= rnd (2 * u)) by (apply rnd_nonneg; lra). lra. }
  set (Z1 := rnd (S2 * rnd (1 + rnd (2 * u)))) in *.
  assert (HZ1 : S2 <= Z1) by (apply rnd_mul_ge; assumption).
  set (Z2 := rnd (Z1 * ed)) in *.
  assert (HZ2 : Z1 * ed <= U * Z2) by (apply rel_up; [nra | apply rel_normal0; exact N5]).
  rewrite (F_two_abs d Fd) in N6 |- *.
  set (Z3 := rnd (2 * Rabs d + ed)) in *.
  assert (Hda := Rabs_pos d).
  assert (HZ3 : 2 * Rabs d + ed <= U * Z3).
  { apply rnd_sum_lower; [ | exact Fed | lra].
    replace (2 * Rabs d) with (Rabs d * bpow radix2 1) by (rewrite bpow1; ring).
    apply mult_bpow_pos_exact_FLT; [apply generic_format_abs; exact Fd | lia]. }
  set (Y := rnd (Z2 * Z3)) in *.
  assert (HZ20 : 0 <= Z2) by (apply rnd_nonneg; nra).
  assert (HZ30 : 0 <= Z3) by (apply rnd_nonneg; lra).
  assert (HY : Z2 * Z3 <= U * Y) by (apply rel_up; [nra | apply rel_normal0; exact N6]).
  assert (HX0 : 0 <= X) by (apply rnd_nonneg; nra).
  assert (HY0 : 0 <= Y) by (apply rnd_nonneg; nra).
  set (B1 := rnd (X + Y)).
  assert (HB1 : X + Y <= U * B1) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  assert (Hfl : 0 <= floor600) by apply bpow_ge_0.
  assert (HB : B1 <= rnd (B1 + floor600)) by (apply rnd_ge_F; [apply rnd_F | lra]).
  (* chain *)
  assert (C1 : S2 * (ed * (2 * Rabs d + ed)) <= U * U * U * Y).
  { assert (A : S2 * (ed * (2 * Rabs d + ed)) <= Z1 * ed * (2 * Rabs d + ed)).
    { replace (S2 * (ed * (2 * Rabs d + ed))) with (S2 * ed * (2 * Rabs d + ed)) by ring.
      apply Rmult_le_compat_r; [lra | ]. apply Rmult_le_compat_r; lra. }
    assert (B : Z1 * ed * (2 * Rabs d + ed) <= U * Z2 * (U * Z3))
      by (apply Rmult_le_compat; [nra | lra | exact HZ2 | exact HZ3]).
    assert (C : U * U * (Z2 * Z3) <= U * U * (U * Y)) by (apply mul_le; [nra | exact HY]).
    nra. }
  assert (C2 : (u * U * U + u * U + u) * L <= 4 * u * U * U * U * L).
  { assert (0 <= u * L) by nra. assert (0 <= u * u * L) by nra. assert (0 <= u * u * u * L) by nra.
    nra. }
  assert (C3 : 4 * u * U * U * U * L <= U * U * U * U * X).
  { assert (A : U * U * U * (4 * u * L) <= U * U * U * (U * X)) by (apply mul_le; [nra | exact HX]).
    nra. }
  assert (C4 : U * U * U * U * (X + Y) <= U * U * U * U * (U * B1)) by (apply mul_le; [nra | exact HB1]).
  assert (C5 : U ^ 5 * B1 <= U ^ 5 * rnd (B1 + floor600)) by (apply mul_le; [nra | exact HB]).
  assert (C6 : U * (S2 * (ed * (2 * Rabs d + ed))) <= U * (U * U * U * Y)) by (apply mul_le; [lra | exact C1]).
  simpl pow in C5 |- *.
  eapply Rle_trans; [exact Herr | ].
  lra.
Qed.

(* decide(), one cone: with |q - Q| <= (1 + u)^15 qe, the computed m is within the computed
   bound of s^2 det^2 - v^2 Q. *)
Lemma cone_sound (s d ed v q qe det Q : R) :
  F s -> F d -> F ed -> F v -> F q -> F qe -> 0 <= ed -> 0 <= q -> 0 <= qe ->
  Rabs (d - det) <= ed -> Rabs (q - Q) <= U ^ 15 * qe ->
  no_underflow_cone s d ed v q qe ->
  Rabs (mval s d v q - (s * s * (det * det) - v * v * Q)) <= bound s d ed v q qe.
Proof.
  intros Fs Fd Fed Fv Fq Feq Hed Hq Heq Hdet HQ
    [N1 [N2 [N3 [N4 [N5 [N6 [N7 [N8 [N9 [N10 [N11 [N12 N13]]]]]]]]]]]].
  assert (Hu := u_pos).
  assert (HB0 := beta0_covers s d ed det Fs Fd Fed Hed Hdet N1 N2 N3 N5 N6 N7).
  assert (H15 := Upow_ge_1 15).
  set (b0 := beta0 s d ed) in *.
  assert (Hb0 : 0 <= b0).
  { unfold b0, beta0. apply rnd_nonneg. assert (0 <= floor600) by apply bpow_ge_0.
    assert (0 <= rnd (rnd (rnd (kDetFactor * u) * lval s d) + rnd (z2 s ed * z3 d ed))); [ | lra].
    apply rnd_nonneg. unfold lval, z2, z3, z1, sq, kDetFactor.
    assert (0 <= rnd (4 * u)) by (apply rnd_nonneg; lra).
    assert (0 <= rnd (s * s)) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (d * d)) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (rnd (s * s) * rnd (d * d))) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (2 * u)) by (apply rnd_nonneg; lra).
    assert (0 <= rnd (1 + rnd (2 * u))) by (apply rnd_nonneg; lra).
    assert (0 <= rnd (rnd (s * s) * rnd (1 + rnd (2 * u)))) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (rnd (rnd (s * s) * rnd (1 + rnd (2 * u))) * ed)) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (2 * Rabs d)) by (apply rnd_nonneg; generalize (Rabs_pos d); lra).
    assert (0 <= rnd (rnd (2 * Rabs d) + ed)) by (apply rnd_nonneg; lra).
    assert (0 <= rnd (rnd (4 * u) * rnd (rnd (s * s) * rnd (d * d)))) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (rnd (rnd (rnd (s * s) * rnd (1 + rnd (2 * u))) * ed) * rnd (rnd (2 * Rabs d) + ed)))
      by (apply rnd_nonneg; pos).
    lra. }
  unfold mval, bound, bsum in *. fold b0.
  set (L := lval s d) in *.
  set (V2 := sq v) in *.
  assert (HV0 : 0 <= V2) by (unfold V2, sq; apply rnd_nonneg; apply sq_nonneg).
  assert (EV := rel_normal0 _ N4); unfold rel in EV; change (rnd (v * v)) with V2 in EV.
  rewrite (Rabs_pos_eq V2) in EV by exact HV0.
  assert (Hvv : v * v <= U * V2) by (apply Rabs_le_inv in EV; lra).
  assert (Hvv0 : 0 <= v * v) by apply sq_nonneg.
  unfold bigR in *; fold V2 in N9, N10 |- *.
  set (bR := rnd (V2 * q)) in *.
  assert (HR0 : 0 <= bR) by (apply rnd_nonneg; pos).
  assert (ER := rel_normal0 _ N9); unfold rel in ER; fold bR in ER.
  rewrite (Rabs_pos_eq bR) in ER by exact HR0.
  (* gradient_side *)
  unfold gside in *.
  assert (G1 : qe <= rnd (rnd (1 + u) * qe)).
  { apply rnd_mul_ge'; [exact Feq | exact Heq | apply rnd_ge_1; lra]. }
  set (g1 := rnd (rnd (1 + u) * qe)) in *.
  assert (G2 : u * q <= U * rnd (u * q)) by (apply rel_up; [pos | apply rel_normal0; exact N8]).
  set (g2 := rnd (u * q)) in *.
  assert (Hg20 : 0 <= g2) by (apply rnd_nonneg; pos).
  assert (G3 : g1 + g2 <= U * rnd (g1 + g2)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (gs := rnd (g1 + g2)) in *.
  assert (Hgs0 : 0 <= gs) by (apply rnd_nonneg; lra).
  assert (Hgs : U * qe + u * q <= U * U * gs).
  { assert (A : U * (g1 + g2) <= U * (U * gs)) by (apply mul_le; lra).
    assert (B : U * qe <= U * g1) by (apply mul_le; lra).
    lra. }
  set (K := U ^ 15) in *.
  (* |v^2 Q - bR| *)
  assert (R1 : Rabs (v * v * (Q - q)) <= U * V2 * (K * qe)).
  { rewrite Rabs_mult, (Rabs_pos_eq (v * v)) by exact Hvv0. rewrite Rabs_minus_sym.
    apply Rmult_le_compat; [exact Hvv0 | apply Rabs_pos | exact Hvv | exact HQ]. }
  assert (R2 : Rabs ((v * v - V2) * q) <= u * V2 * q).
  { rewrite Rabs_mult, (Rabs_pos_eq q) by exact Hq. rewrite Rabs_minus_sym.
    apply Rmult_le_compat_r; [exact Hq | exact EV]. }
  assert (R3 : Rabs (V2 * q - bR) <= u * bR) by (rewrite Rabs_minus_sym; exact ER).
  assert (HRv : Rabs (v * v * Q - bR) <= K * U * U * (V2 * gs) + u * bR).
  { replace (v * v * Q - bR) with (v * v * (Q - q) + (v * v - V2) * q + (V2 * q - bR)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rabs_triang | ].
    assert (Hvuq : 0 <= V2 * (u * q)) by (apply Rmult_le_pos; [exact HV0 | apply Rmult_le_pos; assumption]).
    assert (A : 1 * (V2 * (u * q)) <= K * (V2 * (u * q))) by (apply Rmult_le_compat_r; [exact Hvuq | exact H15]).
    assert (B : K * V2 * (U * qe + u * q) <= K * V2 * (U * U * gs)) by (apply mul_le; [pos | exact Hgs]).
    lra. }
  (* m *)
  assert (FL : F L) by apply rnd_F.
  assert (FR : F bR) by apply rnd_F.
  assert (EM := rel_diff L bR FL FR); unfold rel in EM.
  set (m := rnd (L - bR)) in *.
  assert (HM : Rabs (m - (s * s * (det * det) - v * v * Q))
               <= u * Rabs m + U ^ 5 * b0 + K * U * U * (V2 * gs) + u * bR).
  { replace (m - (s * s * (det * det) - v * v * Q))
      with ((m - (L - bR)) + (L - s * s * (det * det)) + (v * v * Q - bR)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rabs_triang | ].
    rewrite (Rabs_minus_sym L). lra. }
  (* the bound, evaluated *)
  assert (Hm0 := Rabs_pos m).
  assert (P1 : u * bR <= U * rnd (u * bR)) by (apply rel_up; [pos | apply rel_normal0; exact N10]).
  set (p1 := rnd (u * bR)) in *.
  assert (P2 : V2 * gs <= U * rnd (V2 * gs)) by (apply rel_up; [pos | apply rel_normal0; exact N11]).
  set (p2 := rnd (V2 * gs)) in *.
  assert (Hp10 : 0 <= p1) by (apply rnd_nonneg; pos).
  assert (Hp20 : 0 <= p2) by (apply rnd_nonneg; pos).
  assert (P3 : p1 + p2 <= U * rnd (p1 + p2)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (p3 := rnd (p1 + p2)) in *.
  assert (Hp30 : 0 <= p3) by (apply rnd_nonneg; lra).
  assert (Fb0 : F b0) by (unfold b0, beta0; apply rnd_F).
  assert (P4 : b0 + p3 <= U * rnd (b0 + p3)) by (apply rnd_sum_lower; [exact Fb0 | apply rnd_F | lra]).
  set (p4 := rnd (b0 + p3)) in *.
  assert (Hp40 : 0 <= p4) by (apply rnd_nonneg; lra).
  assert (P5 : u * Rabs m <= U * rnd (u * Rabs m)) by (apply rel_up; [pos | apply rel_normal0; exact N12]).
  set (p5 := rnd (u * Rabs m)) in *.
  assert (Hp50 : 0 <= p5) by (apply rnd_nonneg; pos).
  assert (P6 : p4 + p5 <= U * rnd (p4 + p5)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (p6 := rnd (p4 + p5)) in *.
  assert (Hp60 : 0 <= p6) by (apply rnd_nonneg; lra).
  assert (Hinf : 0 <= kBetaInflate) by (unfold kBetaInflate; generalize (bpow_ge_0 radix2 (-40)); lra).
  assert (P7 : p6 * kBetaInflate <= U * rnd (p6 * kBetaInflate))
    by (apply rel_up; [pos | apply rel_normal0; exact N13]).
  set (bd := rnd (p6 * kBetaInflate)) in *.
  (* chain *)
  assert (H5 : U ^ 5 <= K * U * U) by (replace (K * U * U) with (U ^ 17) by (unfold K; ring); apply Upow_mono; lia).
  assert (HK0 : 1 <= K * U * U) by (replace (K * U * U) with (U ^ 17) by (unfold K; ring); apply Upow_ge_1).
  set (K2 := K * U * U) in *.
  assert (C1 : u * Rabs m + U ^ 5 * b0 + K2 * (V2 * gs) + u * bR
               <= K2 * (u * Rabs m + b0 + V2 * gs + u * bR)).
  { assert (A : U ^ 5 * b0 <= K2 * b0) by (apply Rmult_le_compat_r; assumption).
    assert (B : 1 * (u * Rabs m) <= K2 * (u * Rabs m)) by (apply Rmult_le_compat_r; [pos | exact HK0]).
    assert (C : 1 * (u * bR) <= K2 * (u * bR)) by (apply Rmult_le_compat_r; [pos | exact HK0]).
    lra. }
  assert (C2 : u * Rabs m + b0 + V2 * gs + u * bR <= U * U * U * U * p6).
  { assert (A : U * (p1 + p2) <= U * (U * p3)) by (apply mul_le; lra).
    assert (B : U * U * (b0 + p3) <= U * U * (U * p4)) by (apply mul_le; [pos | lra]).
    assert (B' : 1 * b0 <= U * U * b0) by (apply Rmult_le_compat_r; [pos | replace (U * U) with (U ^ 2) by ring; apply Upow_ge_1]).
    assert (C : U * U * U * (p4 + p5) <= U * U * U * (U * p6)) by (apply mul_le; [pos | lra]).
    assert (C' : U * p5 <= U * U * U * p5) by (apply Rmult_le_compat_r; [pos | replace U with (U ^ 1) at 1 by ring; replace (U * U * U) with (U ^ 3) by ring; apply Upow_mono; lia]).
    lra. }
  assert (C3 : K2 * (u * Rabs m + b0 + V2 * gs + u * bR) <= K2 * (U * U * U * U * p6))
    by (apply mul_le; [lra | exact C2]).
  assert (C4 : U * (K2 * (U * U * U * U * p6)) <= kBetaInflate * p6).
  { replace (U * (K2 * (U * U * U * U * p6))) with (U ^ 22 * p6) by (unfold K2, K; ring).
    apply Rmult_le_compat_r; [exact Hp60 | exact inflate_covers]. }
  assert (C5 : K2 * (U * U * U * U * p6) <= bd).
  { assert (0 < U) by lra.
    apply Rmult_le_reg_l with U; [lra | ]. lra. }
  change (rnd (rnd (p4 + rnd (u * Rabs (mval s d v q))) * kBetaInflate)) with bd.
  lra.
Qed.
