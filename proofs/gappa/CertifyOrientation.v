(* The certifier's semi-static orientation filter: filtered_orientation<D> of
   verify/certify/src/fast_orientation.hpp, for D = 2, 3 and 4 (all the D it admits but
   the trivial D = 1).

   The C++ claim: with entries a_ij = fl(p_(i+1),j - p_0,j) of doubles p, every non-zero
   |a_ij| in [2^-240, 2^240], and det^, perm^ computed in doubles by the recursive expansion
   double_minor (along the rows, column by column, det = det +/- fl(d x) with alternating
   signs, perm = perm + fl(p |x|), each minor starting from 0 and the 1 x 1 minors from
   fl(1 x)), |det^ - det| <= 2^-49 perm^, det the exact determinant of the exact
   differences p_(i+1),j - p_0,j. Hence |det^| > 2^-49 perm^ gives the sign of det and
   perm^ = 0 gives det = 0.

   Coq statement: det2/perm2, det3/perm3, det4/perm4 below are double_minor<2>, <3>, <4>
   operation by operation (every rnd is one rounded double operation of the C++, in its
   order, including the exact ones 0 + d and 1 * x); the theorems
   - certify_orientation2_error, certify_orientation3_error, certify_orientation4_error:
       |det^ - det| <= kOrientationFilterBound * perm^ (kOrientationFilterBound = 2^-49);
   - certify_orientation2_sign, certify_orientation3_sign, certify_orientation4_sign: with
     bound = fl(perm^ 2^-49) as the C++ computes it, det^ > bound -> det > 0, det^ < -bound -> det < 0, and
     perm^ = 0 -> det = 0 — exactly the three answers filtered_orientation returns.
   The proof does not use Gappa: each entry is within u |a| of the exact difference
   (rnd_sum_error), and an invariant (approx below) is carried through each operation:
   |d| <= p and |d - D| <= alpha p, with p either 0 or at least 2^(-240 m) for a minor of
   order m, so that the underflow term 2^-1075 of every product is below 2^-115 p. The
   constants reached are alpha = 4.02 u (D = 2), 8.05 u (D = 3) and 13.09 u (D = 4), under
   16 u = 2^-49: about k u for the header's count k = D + (D - 1) + D (D - 1) / 2 = 4, 8, 13
   rounding factors per monomial; D = 4 has the least room (16 / 13.09).

   Verdict: holds as stated, in Flocq's binary64 (gradual underflow, no overflow: the
   model's exponent range is unbounded above). The upper bound 2^240 on |a_ij|, which in
   the C++ is what rules out overflow, is not needed by these theorems and is not a
   premise; that nothing overflows (products of at most D entries below 2^(240 D), sums of
   at most D! of them) is not proved here. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core.
From TentsGappa Require Import Binary64.
Open Scope R_scope.

(* fast_orientation.hpp: const double bound = perm * kOrientationFilterBound; *)
Definition kOrientationFilterBound : R := bpow radix2 (-49).

Local Notation u := kUnitRoundoff.

(* One entry: a computed difference b of the exact B, as the C++ admits it. *)
Definition entry (b B : R) : Prop :=
  F b /\ Rabs (B - b) <= u * Rabs b /\ (b = 0 \/ bpow radix2 (-240) <= Rabs b).

(* The invariant of a computed minor (d, p) of the exact minor D. *)
Definition approx (d p D alpha : R) (k : Z) : Prop :=
  F d /\ F p /\ Rabs d <= p /\ Rabs (d - D) <= alpha * p /\ (p = 0 \/ bpow radix2 k <= p).

Lemma rnd_abs (x : R) : rnd (Rabs x) = Rabs (rnd x).
Proof.
  apply round_NE_abs; try exact _.
  all: try (apply exists_NE_FLT; right; reflexivity).
Qed.

Lemma abs_le_0 (x : R) : Rabs x <= 0 -> x = 0.
Proof. unfold Rabs; destruct (Rcase_abs x); lra. Qed.

Lemma rnd_0 : rnd 0 = 0.
Proof. apply round_0; exact _. Qed.

Lemma entry_of_difference (p q : R) :
  F p -> F q -> (rnd (p - q) = 0 \/ bpow radix2 (-240) <= Rabs (rnd (p - q))) ->
  entry (rnd (p - q)) (p - q).
Proof.
  intros Fp Fq Hr; split; [apply rnd_F | split; [ | exact Hr]].
  rewrite Rabs_minus_sym; unfold Rminus at 1 2.
  apply rnd_sum_error; [exact Fp | apply generic_format_opp; exact Fq].
Qed.

Lemma approx_leaf (x X : R) :
  entry x X -> approx (rnd (0 + rnd (1 * x))) (rnd (0 + rnd (1 * Rabs x))) X u (-240).
Proof.
  intros [Fx [HX Hz]].
  assert (Fa : F (Rabs x)) by (apply generic_format_abs; exact Fx).
  rewrite !Rmult_1_l, (rnd_exact x Fx), (rnd_exact _ Fa), !Rplus_0_l, (rnd_exact x Fx),
    (rnd_exact _ Fa).
  split; [exact Fx | split; [exact Fa | split; [lra | split]]].
  - rewrite Rabs_minus_sym; exact HX.
  - destruct Hz as [Z | H]; [left; rewrite Z, Rabs_R0; reflexivity | right; exact H].
Qed.

(* 2^-1075 is at most 2^-115 p once p >= 2^-960. *)
Lemma eta_small (p : R) : bpow radix2 (-960) <= p -> kUnderflow / 2 <= bpow radix2 (-115) * p.
Proof.
  intros Hp.
  assert (E : kUnderflow / 2 = bpow radix2 (-115) * bpow radix2 (-960)).
  { unfold kUnderflow; rewrite <- bpow_plus.
    replace (-1074)%Z with (1 + (-115 + -960))%Z by reflexivity.
    rewrite bpow_plus; simpl (bpow radix2 1); simpl (IZR (Zaux.radix_val radix2)); lra. }
  rewrite E; apply Rmult_le_compat_l; [apply bpow_ge_0 | exact Hp].
Qed.

Lemma approx_mul (d p D alpha alpha' : R) (k : Z) (x X : R) :
  approx d p D alpha k -> entry x X -> (-960 <= k - 240)%Z -> 0 <= alpha ->
  (alpha + u + u * alpha) * (1 + u + bpow radix2 (-115)) + u + bpow radix2 (-115) <= alpha' ->
  approx (rnd (d * x)) (rnd (p * Rabs x)) (D * X) alpha' (k - 240).
Proof.
  intros [Fd [Fp [Hdp [HdD Hpk]]]] [Fx [HX Hz]] Hk Ha Ha'.
  assert (Hu : 0 <= u) by apply bpow_ge_0.
  assert (He : 0 <= bpow radix2 (-115)) by apply bpow_ge_0.
  assert (Hp0 : 0 <= p) by (generalize (Rabs_pos d); lra).
  assert (Hx0 := Rabs_pos x).
  assert (Hdx : Rabs (rnd (d * x)) <= rnd (p * Rabs x)).
  { rewrite <- rnd_abs, Rabs_mult; apply rnd_monotone.
    apply Rmult_le_compat_r; [exact Hx0 | exact Hdp]. }
  assert (Hzero : p = 0 \/ x = 0 -> approx (rnd (d * x)) (rnd (p * Rabs x)) (D * X) alpha' (k - 240)).
  { intros Z.
    assert (Ed : d * x = 0 /\ D * X = 0 /\ p * Rabs x = 0).
    { destruct Z as [Z | Z].
      - rewrite Z in Hdp, HdD; rewrite Rmult_0_r in HdD.
        assert (d = 0) by (apply abs_le_0; lra).
        subst d; rewrite Rminus_0_l, Rabs_Ropp in HdD.
        assert (D = 0) by (apply abs_le_0; lra).
        subst; repeat split; ring.
      - rewrite Z, Rabs_R0, Rmult_0_r, Rminus_0_r in HX.
        assert (X = 0) by (apply abs_le_0; nra).
        subst; rewrite ?Rabs_R0; repeat split; ring. }
    destruct Ed as [E1 [E2 E3]]; rewrite E1, E2, E3, rnd_0.
    split; [apply generic_format_0 | split; [apply generic_format_0 | ]].
    rewrite Rminus_0_r, Rabs_R0; split; [lra | split; [lra | left; reflexivity]]. }
  destruct Hpk as [Z | Hpk]; [apply Hzero; left; exact Z | ].
  destruct Hz as [Z | Hxk]; [apply Hzero; right; exact Z | ].
  assert (Hlow : bpow radix2 (k - 240) <= rnd (p * Rabs x)).
  { apply rnd_ge_F; [fmt_bpow | ].
    unfold Zminus; rewrite bpow_plus.
    apply Rmult_le_compat; [apply bpow_ge_0 | apply bpow_ge_0 | exact Hpk | exact Hxk]. }
  assert (H960 : bpow radix2 (-960) <= rnd (p * Rabs x))
    by (eapply Rle_trans; [apply bpow_le; exact Hk | exact Hlow]).
  split; [apply rnd_F | split; [apply rnd_F | split; [exact Hdx | split; [ | right; exact Hlow]]]].
  set (p' := rnd (p * Rabs x)) in *.
  assert (H1 := rnd_error (d * x)).
  assert (H2 := rnd_lower (p * Rabs x) (Rmult_le_pos _ _ Hp0 Hx0)); fold p' in H2.
  assert (H4 := eta_small p' H960).
  assert (HD : Rabs D <= (1 + alpha) * p).
  { replace D with (d - (d - D)) by ring.
    eapply Rle_trans; [apply Rabs_triang | rewrite Rabs_Ropp; lra]. }
  assert (H3 : Rabs (d * x - D * X) <= (alpha + u + u * alpha) * (p * Rabs x)).
  { replace (d * x - D * X) with ((d - D) * x + D * (x - X)) by ring.
    eapply Rle_trans; [apply Rabs_triang | rewrite !Rabs_mult].
    rewrite (Rabs_minus_sym x X).
    assert (A1 : Rabs (d - D) * Rabs x <= alpha * p * Rabs x)
      by (apply Rmult_le_compat_r; [exact Hx0 | exact HdD]).
    assert (A2 : Rabs D * Rabs (X - x) <= (1 + alpha) * p * (u * Rabs x))
      by (apply Rmult_le_compat; [apply Rabs_pos | apply Rabs_pos | exact HD | exact HX]).
    nra. }
  assert (Hc : 0 <= alpha + u + u * alpha) by nra.
  assert (H5 : (alpha + u + u * alpha) * (p * Rabs x)
               <= (alpha + u + u * alpha) * ((1 + u) * p' + kUnderflow / 2))
    by (apply Rmult_le_compat_l; [exact Hc | exact H2]).
  assert (H6 : (alpha + u + u * alpha) * (kUnderflow / 2)
               <= (alpha + u + u * alpha) * (bpow radix2 (-115) * p'))
    by (apply Rmult_le_compat_l; [exact Hc | exact H4]).
  assert (Hp'0 : 0 <= p') by (generalize (bpow_ge_0 radix2 (k - 240)); lra).
  assert (H7 : ((alpha + u + u * alpha) * (1 + u + bpow radix2 (-115)) + u + bpow radix2 (-115)) * p'
               <= alpha' * p') by (apply Rmult_le_compat_r; [exact Hp'0 | exact Ha']).
  replace (rnd (d * x) - D * X) with ((rnd (d * x) - d * x) + (d * x - D * X)) by ring.
  eapply Rle_trans; [apply Rabs_triang | ].
  nra.
Qed.

Lemma approx_add (d1 p1 D1 d2 p2 D2 alpha alpha' : R) (k : Z) :
  approx d1 p1 D1 alpha k -> approx d2 p2 D2 alpha k -> (-1074 <= k)%Z -> 0 <= alpha ->
  u + alpha * (1 + u) <= alpha' ->
  approx (rnd (d1 + d2)) (rnd (p1 + p2)) (D1 + D2) alpha' k.
Proof.
  intros [Fd1 [Fp1 [Hdp1 [HdD1 Hk1]]]] [Fd2 [Fp2 [Hdp2 [HdD2 Hk2]]]] Hk Ha Ha'.
  assert (Hu : 0 <= u) by apply bpow_ge_0.
  assert (P1 : 0 <= p1) by (generalize (Rabs_pos d1); lra).
  assert (P2 : 0 <= p2) by (generalize (Rabs_pos d2); lra).
  assert (Hs : Rabs (rnd (d1 + d2)) <= rnd (p1 + p2)).
  { rewrite <- rnd_abs; apply rnd_monotone.
    eapply Rle_trans; [apply Rabs_triang | lra]. }
  split; [apply rnd_F | split; [apply rnd_F | split; [exact Hs | split]]].
  - assert (E := rnd_sum_error d1 d2 Fd1 Fd2).
    assert (L := rnd_sum_lower p1 p2 Fp1 Fp2 ltac:(lra)).
    replace (rnd (d1 + d2) - (D1 + D2))
      with ((rnd (d1 + d2) - (d1 + d2)) + ((d1 - D1) + (d2 - D2))) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    assert (T := Rabs_triang (d1 - D1) (d2 - D2)).
    assert (Hp'0 : 0 <= rnd (p1 + p2)) by (apply rnd_nonneg; lra).
    assert (A : alpha * (p1 + p2) <= alpha * ((1 + u) * rnd (p1 + p2)))
      by (apply Rmult_le_compat_l; [exact Ha | exact L]).
    assert (B : (u + alpha * (1 + u)) * rnd (p1 + p2) <= alpha' * rnd (p1 + p2))
      by (apply Rmult_le_compat_r; [exact Hp'0 | exact Ha']).
    nra.
  - destruct Hk1 as [Z1 | H1]; destruct Hk2 as [Z2 | H2].
    + left; rewrite Z1, Z2, Rplus_0_l; apply rnd_0.
    + right; apply rnd_ge_F; [fmt_bpow | lra].
    + right; apply rnd_ge_F; [fmt_bpow | lra].
    + right; apply rnd_ge_F; [fmt_bpow | lra].
Qed.

Lemma approx_opp (d p D alpha : R) (k : Z) :
  approx d p D alpha k -> approx (- d) p (- D) alpha k.
Proof.
  intros [Fd [Fp [Hdp [HdD Hk]]]].
  split; [apply generic_format_opp; exact Fd | split; [exact Fp | split; [ | split; [ | exact Hk]]]].
  - rewrite Rabs_Ropp; exact Hdp.
  - replace (- d - - D) with (- (d - D)) by ring; rewrite Rabs_Ropp; exact HdD.
Qed.

Lemma approx_sub (d1 p1 D1 d2 p2 D2 alpha alpha' : R) (k : Z) :
  approx d1 p1 D1 alpha k -> approx d2 p2 D2 alpha k -> (-1074 <= k)%Z -> 0 <= alpha ->
  u + alpha * (1 + u) <= alpha' ->
  approx (rnd (d1 - d2)) (rnd (p1 + p2)) (D1 - D2) alpha' k.
Proof.
  intros H1 H2 Hk Ha Ha'; unfold Rminus.
  apply (approx_add d1 p1 D1 (- d2) p2 (- D2) alpha); auto; apply approx_opp; exact H2.
Qed.

(* det = 0.0; perm = 0.0; and the first column: det + d, perm + p, both exact. *)
Lemma approx_first (d p D alpha : R) (k : Z) :
  approx d p D alpha k -> approx (rnd (0 + d)) (rnd (0 + p)) D alpha k.
Proof.
  intros H; destruct H as [Fd [Fp R]].
  rewrite !Rplus_0_l, (rnd_exact d Fd), (rnd_exact p Fp); split; [exact Fd | split; [exact Fp | exact R]].
Qed.

Lemma e_value : bpow radix2 (-115) = / 41538374868278621028243970633760768.
Proof. simpl bpow; f_equal. Qed.

Ltac num := rewrite ?u_value, ?e_value; lra.

(* double_minor<D>, operation by operation. A 1 x 1 minor (the last row): d = 1.0, p = 1.0,
   d *= x, p *= fabs(x), then det = 0 + d, perm = 0 + p. *)
Definition leafd (x : R) : R := rnd (0 + rnd (1 * x)).
Definition leafp (x : R) : R := rnd (0 + rnd (1 * Rabs x)).

(* The 2 x 2 minor of rows (b00 b01), (b10 b11): column 0 (plus) with the minor b11, then
   column 1 (minus) with the minor b10. *)
Definition det2 (b00 b01 b10 b11 : R) : R :=
  rnd (rnd (0 + rnd (leafd b11 * b00)) - rnd (leafd b10 * b01)).
Definition perm2 (b00 b01 b10 b11 : R) : R :=
  rnd (rnd (0 + rnd (leafp b11 * Rabs b00)) + rnd (leafp b10 * Rabs b01)).

(* The 3 x 3 determinant: columns 0 (plus), 1 (minus), 2 (plus) of row 0, each with the
   2 x 2 minor of rows 1, 2 over the other two columns in increasing order (the recursion of
   double_minor on row 1 computes exactly det2/perm2 of those entries). *)
Definition det3 (a00 a01 a02 a10 a11 a12 a20 a21 a22 : R) : R :=
  rnd (rnd (rnd (0 + rnd (det2 a11 a12 a21 a22 * a00)) - rnd (det2 a10 a12 a20 a22 * a01))
       + rnd (det2 a10 a11 a20 a21 * a02)).
Definition perm3 (a00 a01 a02 a10 a11 a12 a20 a21 a22 : R) : R :=
  rnd (rnd (rnd (0 + rnd (perm2 a11 a12 a21 a22 * Rabs a00))
            + rnd (perm2 a10 a12 a20 a22 * Rabs a01))
       + rnd (perm2 a10 a11 a20 a21 * Rabs a02)).

Lemma approx2 (b00 b01 b10 b11 B00 B01 B10 B11 : R) :
  entry b00 B00 -> entry b01 B01 -> entry b10 B10 -> entry b11 B11 ->
  approx (det2 b00 b01 b10 b11) (perm2 b00 b01 b10 b11) (B11 * B00 - B10 * B01)
         (402 / 100 * u) (-480).
Proof.
  intros E00 E01 E10 E11; unfold det2, perm2.
  apply (approx_sub _ _ _ _ _ _ (301 / 100 * u)); [ | | lia | num | num].
  - apply approx_first; apply (approx_mul _ _ _ u _ (-240)); try (exact E00); try lia; try num.
    apply approx_leaf; exact E11.
  - apply (approx_mul _ _ _ u _ (-240)); try (exact E01); try lia; try num.
    apply approx_leaf; exact E10.
Qed.

Lemma approx3 (a00 a01 a02 a10 a11 a12 a20 a21 a22 A00 A01 A02 A10 A11 A12 A20 A21 A22 : R) :
  entry a00 A00 -> entry a01 A01 -> entry a02 A02 -> entry a10 A10 -> entry a11 A11 ->
  entry a12 A12 -> entry a20 A20 -> entry a21 A21 -> entry a22 A22 ->
  approx (det3 a00 a01 a02 a10 a11 a12 a20 a21 a22) (perm3 a00 a01 a02 a10 a11 a12 a20 a21 a22)
         ((A22 * A11 - A21 * A12) * A00 - (A22 * A10 - A20 * A12) * A01
          + (A21 * A10 - A20 * A11) * A02)
         (805 / 100 * u) (-720).
Proof.
  intros E00 E01 E02 E10 E11 E12 E20 E21 E22; unfold det3, perm3.
  apply (approx_add _ _ _ _ _ _ (704 / 100 * u)); [ | | lia | num | num].
  - apply (approx_sub _ _ _ _ _ _ (603 / 100 * u)); [ | | lia | num | num].
    + apply approx_first; apply (approx_mul _ _ _ (402 / 100 * u) _ (-480));
        try (exact E00); try lia; try num.
      apply approx2; assumption.
    + apply (approx_mul _ _ _ (402 / 100 * u) _ (-480)); try (exact E01); try lia; try num.
      apply approx2; assumption.
  - apply (approx_mul _ _ _ (402 / 100 * u) _ (-480)); try (exact E02); try lia; try num.
    apply approx2; assumption.
Qed.

(* The filter's conclusion from the invariant: bound = fl(perm 2^-49) is exact, and the three
   answers of filtered_orientation are the exact sign. *)
Lemma approx_bound (d p D alpha : R) (k : Z) :
  approx d p D alpha k -> alpha <= kOrientationFilterBound -> Rabs (d - D) <= kOrientationFilterBound * p.
Proof.
  intros [Fd [Fp [Hdp [HdD Hk]]]] Ha.
  assert (0 <= p) by (generalize (Rabs_pos d); lra).
  eapply Rle_trans; [exact HdD | apply Rmult_le_compat_r; lra].
Qed.

Lemma approx_sign (d p D alpha : R) (k : Z) :
  approx d p D alpha k -> alpha <= kOrientationFilterBound -> (-973 <= k)%Z ->
  (d > rnd (p * kOrientationFilterBound) -> D > 0) /\
  (d < - rnd (p * kOrientationFilterBound) -> D < 0) /\
  (p = 0 -> D = 0).
Proof.
  intros H Ha Hk.
  assert (Hb := approx_bound d p D alpha k H Ha).
  destruct H as [Fd [Fp [Hdp [HdD Hpk]]]].
  assert (Hex : rnd (p * kOrientationFilterBound) = p * kOrientationFilterBound).
  { destruct Hpk as [Z | Hpk].
    - rewrite Z, Rmult_0_l; apply rnd_0.
    - apply rnd_exact; unfold kOrientationFilterBound; apply scale_exact; [exact Fp | ].
      assert (P : 0 <= p * bpow radix2 (-49))
        by (apply Rmult_le_pos; [generalize (bpow_ge_0 radix2 k); lra | apply bpow_ge_0]).
      rewrite Rabs_pos_eq by exact P.
      replace (-1022)%Z with (-973 + -49)%Z by reflexivity; rewrite bpow_plus.
      apply Rmult_le_compat_r; [apply bpow_ge_0 | ].
      eapply Rle_trans; [apply bpow_le; exact Hk | exact Hpk]. }
  rewrite Hex.
  assert (Hr := Rabs_le_inv _ _ Hb).
  split; [intros; lra | split; [intros; lra | intros Z]].
  rewrite Z, Rmult_0_r in Hb; rewrite Z in Hdp.
  assert (d = 0) by (apply abs_le_0; exact Hdp).
  subst d; rewrite Rminus_0_l, Rabs_Ropp in Hb; apply abs_le_0; exact Hb.
Qed.

(* The inputs: coordinates p i j (vertex i, coordinate j) that are doubles; the entries
   a_ij = fl(p_(i+1),j - p_0,j) as the C++ computes them, and the exact differences. *)
Definition ent (p : nat -> nat -> R) (i j : nat) : R := rnd (p (S i) j - p O j).
Definition exd (p : nat -> nat -> R) (i j : nat) : R := p (S i) j - p O j.

(* What filtered_orientation admits: a = 0 or 2^-240 <= |a| (the C++ also requires
   |a| <= 2^240, against overflow, which the model does not have). *)
Definition in_range (a : R) : Prop := a = 0 \/ bpow radix2 (-240) <= Rabs a.

Definition det2_exact (A : nat -> nat -> R) : R :=
  A 0%nat 0%nat * A 1%nat 1%nat - A 0%nat 1%nat * A 1%nat 0%nat.
Definition det3_exact (A : nat -> nat -> R) : R :=
  A 0%nat 0%nat * (A 1%nat 1%nat * A 2%nat 2%nat - A 1%nat 2%nat * A 2%nat 1%nat)
  - A 0%nat 1%nat * (A 1%nat 0%nat * A 2%nat 2%nat - A 1%nat 2%nat * A 2%nat 0%nat)
  + A 0%nat 2%nat * (A 1%nat 0%nat * A 2%nat 1%nat - A 1%nat 1%nat * A 2%nat 0%nat).

Definition det2m (a : nat -> nat -> R) : R := det2 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 1%nat 0%nat) (a 1%nat 1%nat).
Definition perm2m (a : nat -> nat -> R) : R := perm2 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 1%nat 0%nat) (a 1%nat 1%nat).
Definition det3m (a : nat -> nat -> R) : R :=
  det3 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 0%nat 2%nat) (a 1%nat 0%nat) (a 1%nat 1%nat) (a 1%nat 2%nat) (a 2%nat 0%nat) (a 2%nat 1%nat) (a 2%nat 2%nat).
Definition perm3m (a : nat -> nat -> R) : R :=
  perm3 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 0%nat 2%nat) (a 1%nat 0%nat) (a 1%nat 1%nat) (a 1%nat 2%nat) (a 2%nat 0%nat) (a 2%nat 1%nat) (a 2%nat 2%nat).

Lemma entries (p : nat -> nat -> R) (i j : nat) :
  (forall i j, F (p i j)) -> in_range (ent p i j) -> entry (ent p i j) (exd p i j).
Proof. intros HF Hr; apply entry_of_difference; [apply HF | apply HF | exact Hr]. Qed.

Lemma kOrientationFilterBound_value : kOrientationFilterBound = / 562949953421312.
Proof. unfold kOrientationFilterBound; simpl bpow; f_equal. Qed.

Lemma approx2m (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 2)%nat -> (j < 2)%nat -> in_range (ent p i j)) ->
  approx (det2m (ent p)) (perm2m (ent p)) (det2_exact (exd p)) (402 / 100 * u) (-480).
Proof.
  intros HF Hr.
  assert (E : forall i j, (i < 2)%nat -> (j < 2)%nat -> entry (ent p i j) (exd p i j))
    by (intros; apply entries; [exact HF | apply Hr; assumption]).
  assert (H := approx2 _ _ _ _ _ _ _ _ (E 0%nat 0%nat ltac:(lia) ltac:(lia))
                 (E 0%nat 1%nat ltac:(lia) ltac:(lia)) (E 1%nat 0%nat ltac:(lia) ltac:(lia))
                 (E 1%nat 1%nat ltac:(lia) ltac:(lia))).
  unfold det2m, perm2m.
  replace (det2_exact (exd p)) with
    (exd p 1%nat 1%nat * exd p 0%nat 0%nat - exd p 1%nat 0%nat * exd p 0%nat 1%nat)
    by (unfold det2_exact; ring).
  exact H.
Qed.

Lemma approx3m (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 3)%nat -> (j < 3)%nat -> in_range (ent p i j)) ->
  approx (det3m (ent p)) (perm3m (ent p)) (det3_exact (exd p)) (805 / 100 * u) (-720).
Proof.
  intros HF Hr.
  assert (E : forall i j, (i < 3)%nat -> (j < 3)%nat -> entry (ent p i j) (exd p i j))
    by (intros; apply entries; [exact HF | apply Hr; assumption]).
  assert (H := approx3 _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _
                 (E 0%nat 0%nat ltac:(lia) ltac:(lia)) (E 0%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 0%nat 2%nat ltac:(lia) ltac:(lia)) (E 1%nat 0%nat ltac:(lia) ltac:(lia))
                 (E 1%nat 1%nat ltac:(lia) ltac:(lia)) (E 1%nat 2%nat ltac:(lia) ltac:(lia))
                 (E 2%nat 0%nat ltac:(lia) ltac:(lia)) (E 2%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 2%nat 2%nat ltac:(lia) ltac:(lia))).
  unfold det3m, perm3m.
  set (A := exd p) in *.
  replace (det3_exact A) with
    ((A 2%nat 2%nat * A 1%nat 1%nat - A 2%nat 1%nat * A 1%nat 2%nat) * A 0%nat 0%nat
     - (A 2%nat 2%nat * A 1%nat 0%nat - A 2%nat 0%nat * A 1%nat 2%nat) * A 0%nat 1%nat
     + (A 2%nat 1%nat * A 1%nat 0%nat - A 2%nat 0%nat * A 1%nat 1%nat) * A 0%nat 2%nat)
    by (unfold det3_exact; ring).
  exact H.
Qed.

Theorem certify_orientation2_error (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 2)%nat -> (j < 2)%nat -> in_range (ent p i j)) ->
  Rabs (det2m (ent p) - det2_exact (exd p)) <= kOrientationFilterBound * perm2m (ent p).
Proof.
  intros HF Hr; apply (approx_bound _ _ _ _ _ (approx2m p HF Hr)).
  rewrite kOrientationFilterBound_value; num.
Qed.

Theorem certify_orientation3_error (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 3)%nat -> (j < 3)%nat -> in_range (ent p i j)) ->
  Rabs (det3m (ent p) - det3_exact (exd p)) <= kOrientationFilterBound * perm3m (ent p).
Proof.
  intros HF Hr; apply (approx_bound _ _ _ _ _ (approx3m p HF Hr)).
  rewrite kOrientationFilterBound_value; num.
Qed.

Theorem certify_orientation2_sign (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 2)%nat -> (j < 2)%nat -> in_range (ent p i j)) ->
  (det2m (ent p) > rnd (perm2m (ent p) * kOrientationFilterBound) -> det2_exact (exd p) > 0) /\
  (det2m (ent p) < - rnd (perm2m (ent p) * kOrientationFilterBound) -> det2_exact (exd p) < 0) /\
  (perm2m (ent p) = 0 -> det2_exact (exd p) = 0).
Proof.
  intros HF Hr; apply (approx_sign _ _ _ _ _ (approx2m p HF Hr)); [ | lia].
  rewrite kOrientationFilterBound_value; num.
Qed.

Theorem certify_orientation3_sign (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 3)%nat -> (j < 3)%nat -> in_range (ent p i j)) ->
  (det3m (ent p) > rnd (perm3m (ent p) * kOrientationFilterBound) -> det3_exact (exd p) > 0) /\
  (det3m (ent p) < - rnd (perm3m (ent p) * kOrientationFilterBound) -> det3_exact (exd p) < 0) /\
  (perm3m (ent p) = 0 -> det3_exact (exd p) = 0).
Proof.
  intros HF Hr; apply (approx_sign _ _ _ _ _ (approx3m p HF Hr)); [ | lia].
  rewrite kOrientationFilterBound_value; num.
Qed.

(* D = 4: columns 0 (plus), 1 (minus), 2 (plus), 3 (minus) of row 0, each with the 3 x 3
   minor of rows 1..3 over the other three columns in increasing order. *)
Definition det4 (a00 a01 a02 a03 a10 a11 a12 a13 a20 a21 a22 a23 a30 a31 a32 a33 : R) : R :=
  rnd (rnd (rnd (rnd (0 + rnd (det3 a11 a12 a13 a21 a22 a23 a31 a32 a33 * a00))
                 - rnd (det3 a10 a12 a13 a20 a22 a23 a30 a32 a33 * a01))
            + rnd (det3 a10 a11 a13 a20 a21 a23 a30 a31 a33 * a02))
       - rnd (det3 a10 a11 a12 a20 a21 a22 a30 a31 a32 * a03)).
Definition perm4 (a00 a01 a02 a03 a10 a11 a12 a13 a20 a21 a22 a23 a30 a31 a32 a33 : R) : R :=
  rnd (rnd (rnd (rnd (0 + rnd (perm3 a11 a12 a13 a21 a22 a23 a31 a32 a33 * Rabs a00))
                 + rnd (perm3 a10 a12 a13 a20 a22 a23 a30 a32 a33 * Rabs a01))
            + rnd (perm3 a10 a11 a13 a20 a21 a23 a30 a31 a33 * Rabs a02))
       + rnd (perm3 a10 a11 a12 a20 a21 a22 a30 a31 a32 * Rabs a03)).

(* The exact 3 x 3 minor in the shape approx3 produces. *)
Definition shape3 (A00 A01 A02 A10 A11 A12 A20 A21 A22 : R) : R :=
  (A22 * A11 - A21 * A12) * A00 - (A22 * A10 - A20 * A12) * A01
  + (A21 * A10 - A20 * A11) * A02.

Lemma approx4 (a00 a01 a02 a03 a10 a11 a12 a13 a20 a21 a22 a23 a30 a31 a32 a33
               A00 A01 A02 A03 A10 A11 A12 A13 A20 A21 A22 A23 A30 A31 A32 A33 : R) :
  entry a00 A00 -> entry a01 A01 -> entry a02 A02 -> entry a03 A03 ->
  entry a10 A10 -> entry a11 A11 -> entry a12 A12 -> entry a13 A13 ->
  entry a20 A20 -> entry a21 A21 -> entry a22 A22 -> entry a23 A23 ->
  entry a30 A30 -> entry a31 A31 -> entry a32 A32 -> entry a33 A33 ->
  approx (det4 a00 a01 a02 a03 a10 a11 a12 a13 a20 a21 a22 a23 a30 a31 a32 a33)
         (perm4 a00 a01 a02 a03 a10 a11 a12 a13 a20 a21 a22 a23 a30 a31 a32 a33)
         (shape3 A11 A12 A13 A21 A22 A23 A31 A32 A33 * A00
          - shape3 A10 A12 A13 A20 A22 A23 A30 A32 A33 * A01
          + shape3 A10 A11 A13 A20 A21 A23 A30 A31 A33 * A02
          - shape3 A10 A11 A12 A20 A21 A22 A30 A31 A32 * A03)
         (1309 / 100 * u) (-960).
Proof.
  intros E00 E01 E02 E03 E10 E11 E12 E13 E20 E21 E22 E23 E30 E31 E32 E33; unfold det4, perm4.
  apply (approx_sub _ _ _ _ _ _ (1208 / 100 * u)); [ | | lia | num | num].
  - apply (approx_add _ _ _ _ _ _ (1107 / 100 * u)); [ | | lia | num | num].
    + apply (approx_sub _ _ _ _ _ _ (1006 / 100 * u)); [ | | lia | num | num].
      * apply approx_first; apply (approx_mul _ _ _ (805 / 100 * u) _ (-720));
          try (exact E00); try lia; try num.
        apply approx3; assumption.
      * apply (approx_mul _ _ _ (805 / 100 * u) _ (-720)); try (exact E01); try lia; try num.
        apply approx3; assumption.
    + apply (approx_mul _ _ _ (805 / 100 * u) _ (-720)); try (exact E02); try lia; try num.
      apply approx3; assumption.
  - apply (approx_mul _ _ _ (805 / 100 * u) _ (-720)); try (exact E03); try lia; try num.
    apply approx3; assumption.
Qed.

(* The exact 4 x 4 determinant, expanded along row 0. *)
Definition det3e (a b c d e f g h i : R) : R := a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g).
Definition det4_exact (A : nat -> nat -> R) : R :=
  A 0%nat 0%nat * det3e (A 1%nat 1%nat) (A 1%nat 2%nat) (A 1%nat 3%nat) (A 2%nat 1%nat) (A 2%nat 2%nat)
                        (A 2%nat 3%nat) (A 3%nat 1%nat) (A 3%nat 2%nat) (A 3%nat 3%nat)
  - A 0%nat 1%nat * det3e (A 1%nat 0%nat) (A 1%nat 2%nat) (A 1%nat 3%nat) (A 2%nat 0%nat) (A 2%nat 2%nat)
                          (A 2%nat 3%nat) (A 3%nat 0%nat) (A 3%nat 2%nat) (A 3%nat 3%nat)
  + A 0%nat 2%nat * det3e (A 1%nat 0%nat) (A 1%nat 1%nat) (A 1%nat 3%nat) (A 2%nat 0%nat) (A 2%nat 1%nat)
                          (A 2%nat 3%nat) (A 3%nat 0%nat) (A 3%nat 1%nat) (A 3%nat 3%nat)
  - A 0%nat 3%nat * det3e (A 1%nat 0%nat) (A 1%nat 1%nat) (A 1%nat 2%nat) (A 2%nat 0%nat) (A 2%nat 1%nat)
                          (A 2%nat 2%nat) (A 3%nat 0%nat) (A 3%nat 1%nat) (A 3%nat 2%nat).

Definition det4m (a : nat -> nat -> R) : R :=
  det4 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 0%nat 2%nat) (a 0%nat 3%nat)
       (a 1%nat 0%nat) (a 1%nat 1%nat) (a 1%nat 2%nat) (a 1%nat 3%nat)
       (a 2%nat 0%nat) (a 2%nat 1%nat) (a 2%nat 2%nat) (a 2%nat 3%nat)
       (a 3%nat 0%nat) (a 3%nat 1%nat) (a 3%nat 2%nat) (a 3%nat 3%nat).
Definition perm4m (a : nat -> nat -> R) : R :=
  perm4 (a 0%nat 0%nat) (a 0%nat 1%nat) (a 0%nat 2%nat) (a 0%nat 3%nat)
        (a 1%nat 0%nat) (a 1%nat 1%nat) (a 1%nat 2%nat) (a 1%nat 3%nat)
        (a 2%nat 0%nat) (a 2%nat 1%nat) (a 2%nat 2%nat) (a 2%nat 3%nat)
        (a 3%nat 0%nat) (a 3%nat 1%nat) (a 3%nat 2%nat) (a 3%nat 3%nat).

Lemma approx4m (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 4)%nat -> (j < 4)%nat -> in_range (ent p i j)) ->
  approx (det4m (ent p)) (perm4m (ent p)) (det4_exact (exd p)) (1309 / 100 * u) (-960).
Proof.
  intros HF Hr.
  assert (E : forall i j, (i < 4)%nat -> (j < 4)%nat -> entry (ent p i j) (exd p i j))
    by (intros; apply entries; [exact HF | apply Hr; assumption]).
  assert (H := approx4 _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _ _
                 (E 0%nat 0%nat ltac:(lia) ltac:(lia)) (E 0%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 0%nat 2%nat ltac:(lia) ltac:(lia)) (E 0%nat 3%nat ltac:(lia) ltac:(lia))
                 (E 1%nat 0%nat ltac:(lia) ltac:(lia)) (E 1%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 1%nat 2%nat ltac:(lia) ltac:(lia)) (E 1%nat 3%nat ltac:(lia) ltac:(lia))
                 (E 2%nat 0%nat ltac:(lia) ltac:(lia)) (E 2%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 2%nat 2%nat ltac:(lia) ltac:(lia)) (E 2%nat 3%nat ltac:(lia) ltac:(lia))
                 (E 3%nat 0%nat ltac:(lia) ltac:(lia)) (E 3%nat 1%nat ltac:(lia) ltac:(lia))
                 (E 3%nat 2%nat ltac:(lia) ltac:(lia)) (E 3%nat 3%nat ltac:(lia) ltac:(lia))).
  unfold det4m, perm4m.
  set (A := exd p) in *.
  match type of H with approx _ _ ?X _ _ =>
    replace (det4_exact A) with X by (unfold det4_exact, det3e, shape3; ring) end.
  exact H.
Qed.

Theorem certify_orientation4_error (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 4)%nat -> (j < 4)%nat -> in_range (ent p i j)) ->
  Rabs (det4m (ent p) - det4_exact (exd p)) <= kOrientationFilterBound * perm4m (ent p).
Proof.
  intros HF Hr; apply (approx_bound _ _ _ _ _ (approx4m p HF Hr)).
  rewrite kOrientationFilterBound_value; num.
Qed.

Theorem certify_orientation4_sign (p : nat -> nat -> R) :
  (forall i j, F (p i j)) -> (forall i j, (i < 4)%nat -> (j < 4)%nat -> in_range (ent p i j)) ->
  (det4m (ent p) > rnd (perm4m (ent p) * kOrientationFilterBound) -> det4_exact (exd p) > 0) /\
  (det4m (ent p) < - rnd (perm4m (ent p) * kOrientationFilterBound) -> det4_exact (exd p) < 0) /\
  (perm4m (ent p) = 0 -> det4_exact (exd p) = 0).
Proof.
  intros HF Hr; apply (approx_sign _ _ _ _ _ (approx4m p HF Hr)); [ | lia].
  rewrite kOrientationFilterBound_value; num.
Qed.

(* The hypotheses are satisfiable: the unit simplex p_0 = 0, p_(i+1) = e_i (every entry 0
   or 1) meets them for every D, and its exact determinant is 1. *)
Definition unit_simplex (i j : nat) : R := if Nat.eqb i (S j) then 1 else 0.

Example unit_simplex_admitted (D : nat) :
  (forall i j, F (unit_simplex i j)) /\
  (forall i j, (i < D)%nat -> (j < D)%nat -> in_range (ent unit_simplex i j)).
Proof.
  assert (F1 : F 1) by (change 1 with (bpow radix2 0); fmt_bpow).
  assert (F0 : F 0) by apply generic_format_0.
  split.
  - intros i j; unfold unit_simplex; destruct (Nat.eqb i (S j)); assumption.
  - intros i j _ _; unfold in_range, ent, unit_simplex; simpl (Nat.eqb 0 (S j)).
    rewrite Rminus_0_r; destruct (Nat.eqb (S i) (S j)).
    + right; rewrite rnd_exact by exact F1; rewrite Rabs_R1.
      change 1 with (bpow radix2 0); apply bpow_le; lia.
    + left; rewrite rnd_exact by exact F0; reflexivity.
Qed.

Example unit_simplex_det3 : det3_exact (exd unit_simplex) = 1.
Proof. unfold det3_exact, exd, unit_simplex; simpl; ring. Qed.

Lemma rnd_1 : rnd 1 = 1.
Proof. apply rnd_exact; change 1 with (bpow radix2 0); fmt_bpow. Qed.

(* On the unit simplex the filter computes det^ = perm^ = 1 and answers +1 (1 > fl(2^-49)),
   which certify_orientation3_sign proves to be the sign of the exact determinant. *)
Example unit_simplex_filter3 :
  det3m (ent unit_simplex) = 1 /\ perm3m (ent unit_simplex) = 1 /\
  det3m (ent unit_simplex) > rnd (perm3m (ent unit_simplex) * kOrientationFilterBound).
Proof.
  assert (E : det3m (ent unit_simplex) = 1 /\ perm3m (ent unit_simplex) = 1).
  { unfold det3m, perm3m, det3, perm3, det2, perm2, leafd, leafp, ent, unit_simplex; simpl.
    repeat rewrite ?Rminus_0_r, ?Rminus_diag_eq, ?Rmult_1_l, ?Rmult_1_r, ?Rmult_0_l, ?Rmult_0_r,
      ?Rplus_0_l, ?Rplus_0_r, ?Rabs_R0, ?Rabs_R1, ?rnd_0, ?rnd_1 by reflexivity.
    split; reflexivity. }
  destruct E as [E1 E2]; rewrite E1, E2, Rmult_1_l; split; [reflexivity | split; [reflexivity | ]].
  rewrite rnd_exact by (unfold kOrientationFilterBound; fmt_bpow).
  rewrite kOrientationFilterBound_value; lra.
Qed.
