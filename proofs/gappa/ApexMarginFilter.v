(* The apex margin filter: ApexMarginFilter<Dim> of
   kernel/include/tents/predicates/apex_margin_filter.hpp, prepare() (per cone: s2, v2, c.l,
   c.beta0, adj_error_) and decide() (r, abs_r, rise_sum, rise_error, w, size, q, e, spread,
   eq, gradient_side, big_r, m, bound), transcribed operation by operation in C++'s grouping
   (every rnd is one rounded double operation, the exact ones 0 + x and 2 * |x| included).

   The C++ claim: for doubles d = det.value, ed = det.error, A^_ij = adj[i][j].value with
   every adj[i][j].error <= ea (prepare() takes the maximum), reals det, adj with
   |d - det| <= ed and |A^_ij - adj_ij| <= ea, doubles s (slope), v (speed) and times
   t_0 .. t_n, m > bound implies s^2 det^2 - v^2 |adj rho|^2 > 0 and -m > bound implies it is
   < 0, rho_j = t_(j+1) - t_0 exact.

   Proved here, for n = Dim = 1, 2 and 3 (Sections Dim1, Dim2, Dim3):
   - apex_margin1_sound, apex_margin2_sound, apex_margin3_sound:
       |m - (s^2 det^2 - v^2 |adj rho|^2)| <= bound, for each cone (s, v);
   - apex_margin1_sign, apex_margin2_sign, apex_margin3_sign: the two answers of decide()
     (return false on -m > bound, and m > bound for every cone before returning true) are
     the exact signs;
   under the named hypotheses no_underflow1, no_underflow2, no_underflow3 (each with
   no_underflow_cone): the exact value of each of these rounded products is 0 or at least
   2^-1022 in magnitude: adj_[i][j] * r[j], adj_error_ * rise_sum, ((g + u)(1 + g)) * size,
   and prepare()'s (s2 (1 + 2u)) * ed.
   Every other product is covered without a hypothesis:
   - s * s and v * v cannot underflow, from prepare()'s check 2^-64 <= |s|, |v| (normal_sq);
   - d * d, s2 * d2, w * w, c.v2 * q (big_r), (kDetFactor u) * c.l, beta0's last product, g * q,
     e * (2 |w| + e) (spread_term), u * q, u * big_r, c.v2 * gradient_side and u * |m| may
     underflow: each loses at most 2^-1075, carried to m by factors below 2^130
     (s2, c.v2 <= 2^128 from |s|, |v| <= 2^64), and kBoundFloor, added inside beta0,
     absorbs the sum (beta0_covers, floor_covers, cone_sound);
   - the final product by kBetaInflate cannot underflow: its factor is at least beta0 >=
     kBoundFloor.
   Premises taken from prepare()'s checks: 2^-64 <= |s|, |v| <= 2^64. Not used: the rises'
   bound kLargestRise = 2^64, and any positivity; with the face's bounds on the space
   differences they serve the header's argument for the four remaining kinds of
   underflow (whose losses are multiplied by |w|, e or 2 |d| + ed), not proved here.

   The proof is a running error analysis on the computed values (Higham, 3.1), with every
   rounding of an exact x either |fl(x) - x| <= u |fl(x)| (rel: sums of doubles always,
   rnd_sum_error; products under the hypothesis) or, for the bound's own terms, x <= (1 + u)
   fl(x) (+ 2^-1075 where a product may underflow): a non-negative term computed with k
   roundings is at least its exact value over (1 + u)^k. The constants reached, with U = 1 + u:
     |L - s^2 det^2| <= U^5 beta0c           (beta0_covers; beta0c is beta0 before the
                                              + kBoundFloor: 3.0 u L + U S2 ed (2|d| + ed)
                                              against kDetFactor u = 4u and (1 + 2u));
     |w_i - (adj rho)_i| <= U^5 e_i          (row2: about 3 u size + U ea sum |r| against
                                              (g + u)(1 + g) size = 4u size; row1, row3
                                              alike: 2 u and 4 u against 3 u and 5 u);
     |q - |adj rho|^2| <= U^15 eq + 6 eta    (q2_sound, eta = 2^-1074: (2 + u) u q against g q = 3u q;
                                              q1_sound, q3_sound alike);
     |m - M*| <= U^21 fl-sum of the bound    (cone_sound; the underflow terms, below
                                              2^-940, are paid by kBoundFloor), and
                                              U^22 <= kBetaInflate (inflate_covers), the
                                              last product's rounding.
   The slack is large: the chain is 22 factors of (1 + u) deep where 1 + 2^-40 allows
   about 2^13. The factors (1 + u) of adj_error_ and gradient_side are used only as
   fl(1 + u) >= 1: in binary64 1 + 2^-53 is a tie and rounds to 1
   (one_plus_u_rounds_to_one), so the C++ computes
   adj_error_ = ea and gradient_side = fl(eq + fl(u q)) (harmless, but not what the header
   writes).

   Overflow is outside the model (Flocq's FLT has no upper exponent); the C++ gives up on
   non-finite c.l and c.beta0, and an infinite or NaN m or bound fails both comparisons. *)

From Coq Require Import Reals Lra Psatz.
From Flocq Require Import Core Mult_error.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64.
Open Scope R_scope.

(* apex_margin_filter.hpp, apex_margin_filter_detail (kUnitRoundoff is Binary64.v's). *)
Definition kBetaInflate : R := 1 + bpow radix2 (-40).
Definition kDetFactor : R := 4.
Definition kGamma1 : R := 2 * kUnitRoundoff.
Definition kGamma2 : R := 3 * kUnitRoundoff.
Definition kGamma3 : R := 4 * kUnitRoundoff.
(* kBoundFloor: the proof uses its value only as a double of at least 2^-941 (it absorbs the
   underflows of the products listed in the header, floor_covers and cone_sound); that it
   also covers those hypothesised away (no_underflow1..3) is the header's argument, not
   proved. *)
Definition kBoundFloor : R := bpow radix2 (-600).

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

(* In binary64 1 + 2^-53 is a tie between 1 and 1 + 2^-52 and rounds to 1 (even): the C++'s
   (1 + u) factors (adj_error_, gradient_side) are 1. The proof only uses fl(1 + u) >= 1. *)
Theorem one_plus_u_rounds_to_one : rnd (1 + kUnitRoundoff) = 1.
Proof.
  assert (H : 1 <= rnd (1 + bpow radix2 (-53)) <= 1) by gappa.
  unfold kUnitRoundoff; lra.
Qed.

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

Lemma Upow_le_2 (n : nat) : (n <= 22)%nat -> U ^ n <= 2.
Proof.
  intros Hn.
  eapply Rle_trans; [apply Upow_mono; exact Hn | ].
  eapply Rle_trans; [apply inflate_covers | ].
  unfold kBetaInflate.
  assert (bpow radix2 (-40) <= bpow radix2 0) by (apply bpow_le; lia).
  simpl (bpow radix2 0) in *; lra.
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
Definition beta0c (s d ed : R) : R :=
  rnd (rnd (rnd (kDetFactor * u) * lval s d) + rnd (z2 s ed * z3 d ed)).
Definition beta0 (s d ed : R) : R := rnd (beta0c s d ed + kBoundFloor).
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
Definition no_underflow_cone (s d ed v q qe : R) : Prop := normal0 (z1 s * ed).

(* s * s and v * v do not underflow: prepare() checks 2^-64 <= |s|, |v| (moderate). *)
Lemma normal_sq (x : R) : bpow radix2 (-64) <= Rabs x -> normal0 (x * x).
Proof.
  intros H; right; rewrite Rabs_mult.
  assert (E : bpow radix2 (-1022) <= bpow radix2 (-64) * bpow radix2 (-64)).
  { rewrite <- bpow_plus; apply bpow_le; lia. }
  assert (0 <= bpow radix2 (-64)) by apply bpow_ge_0.
  assert (bpow radix2 (-64) * bpow radix2 (-64) <= Rabs x * Rabs x)
    by (apply Rmult_le_compat; assumption).
  lra.
Qed.

Lemma F_4u : F (4 * u).
Proof.
  replace (4 * u) with (bpow radix2 (-51)).
  - fmt_bpow.
  - unfold kUnitRoundoff; replace (-51)%Z with (2 + -53)%Z by reflexivity.
    rewrite bpow_plus; replace (bpow radix2 2) with 4 by reflexivity; ring.
Qed.

(* prepare(): beta0 covers |L - s^2 det^2|. *)
Lemma triang3 (x y z : R) : Rabs (x + y + z) <= Rabs x + Rabs y + Rabs z.
Proof.
  eapply Rle_trans; [apply Rabs_triang | ].
  assert (T := Rabs_triang x y); lra.
Qed.

Lemma triang4 (x y z t : R) : Rabs (x + y + z + t) <= Rabs x + Rabs y + Rabs z + Rabs t.
Proof.
  eapply Rle_trans; [apply Rabs_triang | ].
  assert (T := triang3 x y z); lra.
Qed.

Lemma beta0_covers (s d ed det : R) :
  F s -> F d -> F ed -> 0 <= ed -> Rabs (d - det) <= ed ->
  normal0 (s * s) -> sq s <= bpow radix2 128 -> normal0 (z1 s * ed) ->
  Rabs (s * s * (det * det) - lval s d) <= U ^ 5 * beta0c s d ed + bpow radix2 130 * kUnderflow.
Proof.
  intros Fs Fd Fed Hed Hdet N1 HS2 N5.
  assert (Hu := u_pos).
  assert (Heta := eta_pos).
  set (S2 := sq s) in *. set (d2 := rnd (d * d)) in *. unfold lval in *.
  set (L := rnd (S2 * d2)) in *.
  assert (HS0 : 0 <= S2) by (unfold S2, sq; apply rnd_nonneg; apply sq_nonneg).
  assert (Hd0 : 0 <= d2) by (apply rnd_nonneg; apply sq_nonneg).
  assert (HL0 : 0 <= L) by (apply rnd_nonneg; pos).
  assert (FS2 : F S2) by apply rnd_F.
  assert (ES := rel_normal0 _ N1); unfold rel in ES; change (rnd (s * s)) with S2 in ES.
  assert (Ed := rnd_error (d * d)); change (rnd (d * d)) with d2 in Ed.
  assert (EL := rnd_error (S2 * d2)); change (rnd (S2 * d2)) with L in EL.
  rewrite (Rabs_pos_eq S2) in ES by exact HS0.
  rewrite (Rabs_pos_eq d2) in Ed by exact Hd0.
  rewrite (Rabs_pos_eq L) in EL by exact HL0.
  (* the error *)
  assert (Hdd : Rabs (det * det - d * d) <= ed * (2 * Rabs d + ed)).
  { rewrite Rabs_minus_sym; apply sq_diff; exact Hdet. }
  assert (Hss : s * s <= U * S2) by (apply Rabs_le_inv in ES; lra).
  assert (Hd2 : d * d <= U * d2 + kUnderflow / 2) by (apply Rabs_le_inv in Ed; lra).
  assert (HSd : S2 * d2 <= U * L + kUnderflow / 2) by (apply Rabs_le_inv in EL; lra).
  assert (Hs0 : 0 <= s * s) by apply sq_nonneg.
  assert (Hdd0 : 0 <= d * d) by apply sq_nonneg.
  assert (T1 : Rabs (s * s * (det * det - d * d)) <= U * S2 * (ed * (2 * Rabs d + ed))).
  { rewrite Rabs_mult, (Rabs_pos_eq (s * s)) by exact Hs0.
    apply Rmult_le_compat; [exact Hs0 | apply Rabs_pos | exact Hss | exact Hdd]. }
  assert (T2 : Rabs ((s * s - S2) * (d * d))
               <= u * U * U * L + u * U * (kUnderflow / 2) + u * S2 * (kUnderflow / 2)).
  { rewrite Rabs_mult, (Rabs_pos_eq (d * d)) by exact Hdd0.
    rewrite Rabs_minus_sym.
    assert (A : Rabs (S2 - s * s) * (d * d) <= u * S2 * (U * d2 + kUnderflow / 2))
      by (apply Rmult_le_compat; [apply Rabs_pos | exact Hdd0 | exact ES | exact Hd2]).
    assert (B : u * U * (S2 * d2) <= u * U * (U * L + kUnderflow / 2)) by (apply mul_le; [pos | exact HSd]).
    lra. }
  assert (T3 : Rabs (S2 * (d * d - d2)) <= u * U * L + u * (kUnderflow / 2) + S2 * (kUnderflow / 2)).
  { rewrite Rabs_mult, (Rabs_pos_eq S2) by exact HS0. rewrite Rabs_minus_sym.
    assert (A : S2 * Rabs (d2 - d * d) <= S2 * (u * d2 + kUnderflow / 2)) by (apply mul_le; [exact HS0 | exact Ed]).
    assert (B : u * (S2 * d2) <= u * (U * L + kUnderflow / 2)) by (apply mul_le; [exact Hu | exact HSd]).
    lra. }
  assert (T4 : Rabs (S2 * d2 - L) <= u * L + kUnderflow / 2) by (rewrite Rabs_minus_sym; exact EL).
  set (Eb := u * U * (kUnderflow / 2) + u * S2 * (kUnderflow / 2) + u * (kUnderflow / 2)
             + S2 * (kUnderflow / 2) + kUnderflow / 2).
  assert (Herr : Rabs (s * s * (det * det) - L)
                 <= U * S2 * (ed * (2 * Rabs d + ed)) + (u * U * U + u * U + u) * L + Eb).
  { replace (s * s * (det * det) - L)
      with (s * s * (det * det - d * d) + (s * s - S2) * (d * d) + S2 * (d * d - d2) + (S2 * d2 - L))
      by ring.
    eapply Rle_trans; [apply triang4 | ].
    unfold Eb; lra. }
  (* the computed beta0 *)
  unfold beta0c; change (lval s d) with L.
  assert (E4 : rnd (kDetFactor * u) = 4 * u) by (unfold kDetFactor; apply rnd_exact; exact F_4u).
  rewrite E4.
  set (X := rnd (4 * u * L)).
  assert (HX : 4 * u * L <= U * X + kUnderflow / 2) by (apply rnd_lower; pos).
  unfold z2, z1, z3 in *; fold S2 in N5 |- *.
  assert (Hk : 1 <= rnd (1 + rnd (2 * u))).
  { apply rnd_ge_1. assert (0 <= rnd (2 * u)) by (apply rnd_nonneg; lra). lra. }
  set (Z1 := rnd (S2 * rnd (1 + rnd (2 * u)))) in *.
  assert (HZ1 : S2 <= Z1) by (apply rnd_mul_ge; assumption).
  set (Z2 := rnd (Z1 * ed)) in *.
  assert (HZ2 : Z1 * ed <= U * Z2) by (apply rel_up; [pos | apply rel_normal0; exact N5]).
  rewrite (F_two_abs d Fd).
  set (Z3 := rnd (2 * Rabs d + ed)) in *.
  assert (Hda := Rabs_pos d).
  assert (HZ3 : 2 * Rabs d + ed <= U * Z3).
  { apply rnd_sum_lower; [ | exact Fed | lra].
    replace (2 * Rabs d) with (Rabs d * bpow radix2 1) by (rewrite bpow1; ring).
    apply mult_bpow_pos_exact_FLT; [apply generic_format_abs; exact Fd | lia]. }
  set (Y := rnd (Z2 * Z3)) in *.
  assert (HZ20 : 0 <= Z2) by (apply rnd_nonneg; pos).
  assert (HZ30 : 0 <= Z3) by (apply rnd_nonneg; lra).
  assert (HY : Z2 * Z3 <= U * Y + kUnderflow / 2) by (apply rnd_lower; pos).
  assert (HX0 : 0 <= X) by (apply rnd_nonneg; pos).
  assert (HY0 : 0 <= Y) by (apply rnd_nonneg; pos).
  set (B1 := rnd (X + Y)).
  assert (HB1 : X + Y <= U * B1) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  (* chain *)
  assert (C1 : S2 * (ed * (2 * Rabs d + ed)) <= U * U * U * Y + U * U * (kUnderflow / 2)).
  { assert (A : S2 * (ed * (2 * Rabs d + ed)) <= Z1 * ed * (2 * Rabs d + ed)).
    { replace (S2 * (ed * (2 * Rabs d + ed))) with (S2 * ed * (2 * Rabs d + ed)) by ring.
      apply Rmult_le_compat_r; [lra | ]. apply Rmult_le_compat_r; lra. }
    assert (B : Z1 * ed * (2 * Rabs d + ed) <= U * Z2 * (U * Z3))
      by (apply Rmult_le_compat; [pos | lra | exact HZ2 | exact HZ3]).
    assert (C : U * U * (Z2 * Z3) <= U * U * (U * Y + kUnderflow / 2)) by (apply mul_le; [pos | exact HY]).
    lra. }
  assert (C2 : (u * U * U + u * U + u) * L <= 4 * u * U * U * U * L).
  { assert (0 <= u * L) by pos. assert (0 <= u * u * L) by pos. assert (0 <= u * u * u * L) by pos.
    assert (0 <= u * u * u * u * L) by pos.
    lra. }
  assert (C3 : 4 * u * U * U * U * L <= U * U * U * U * X + U * U * U * (kUnderflow / 2)).
  { assert (A : U * U * U * (4 * u * L) <= U * U * U * (U * X + kUnderflow / 2)) by (apply mul_le; [pos | exact HX]).
    lra. }
  assert (C4 : U * U * U * U * (X + Y) <= U * U * U * U * (U * B1)) by (apply mul_le; [pos | exact HB1]).
  assert (C6 : U * (S2 * (ed * (2 * Rabs d + ed))) <= U * (U * U * U * Y + U * U * (kUnderflow / 2)))
    by (apply mul_le; [lra | exact C1]).
  (* the underflow terms *)
  assert (Hu1 : u <= 1) by (unfold kUnitRoundoff; replace 1 with (bpow radix2 0) by reflexivity; apply bpow_le; lia).
  assert (F1 : U ^ 3 * kUnderflow <= 2 * kUnderflow) by (apply Rmult_le_compat_r; [lra | apply Upow_le_2; lia]).
  assert (F2 : S2 * kUnderflow <= bpow radix2 128 * kUnderflow) by (apply Rmult_le_compat_r; lra).
  assert (F3 : u * (S2 * kUnderflow) <= 1 * (S2 * kUnderflow)) by (apply Rmult_le_compat_r; [pos | exact Hu1]).
  assert (F4 : u * (U * kUnderflow) <= 1 * (2 * kUnderflow)).
  { apply Rmult_le_compat; [lra | pos | exact Hu1 | ].
    apply Rmult_le_compat_r; [lra | replace U with (U ^ 1) by ring; apply Upow_le_2; lia]. }
  assert (F5 : u * kUnderflow <= 1 * kUnderflow) by (apply Rmult_le_compat_r; lra).
  assert (F6 : bpow radix2 130 * kUnderflow = 4 * (bpow radix2 128 * kUnderflow)).
  { replace (130)%Z with (2 + 128)%Z by reflexivity. rewrite bpow_plus.
    replace (bpow radix2 2) with 4 by reflexivity. ring. }
  assert (F7 : 2 * kUnderflow <= bpow radix2 128 * kUnderflow).
  { apply Rmult_le_compat_r; [lra | ].
    replace 2 with (bpow radix2 1) by reflexivity; apply bpow_le; lia. }
  eapply Rle_trans; [exact Herr | ].
  unfold Eb. simpl pow in *.
  lra.
Qed.

Lemma sq_le_128 (x : R) : Rabs x <= bpow radix2 64 -> sq x <= bpow radix2 128.
Proof.
  intros H.
  assert (A : x * x <= bpow radix2 64 * bpow radix2 64).
  { replace (x * x) with (Rabs x * Rabs x) by (rewrite <- Rabs_mult; apply Rabs_pos_eq; apply sq_nonneg).
    apply Rmult_le_compat; try apply Rabs_pos; exact H. }
  rewrite <- bpow_plus in A; unfold sq.
  rewrite <- (rnd_exact (bpow radix2 128)) by fmt_bpow. apply rnd_monotone; exact A.
Qed.

(* The underflow terms the floor absorbs (V2 <= 2^128 from |v| <= 2^64). *)
Lemma floor_covers (A B V2 : R) :
  0 <= V2 -> V2 <= bpow radix2 128 -> 0 <= A -> A <= 2 -> 0 <= B -> B <= 2 ->
  A * V2 * (6 * kUnderflow) + B * V2 * (kUnderflow / 2) + (kUnderflow / 2 + bpow radix2 130 * kUnderflow)
  <= kBoundFloor / 2.
Proof.
  intros HV0 HV HA0 HA HB0 HB.
  assert (EP : bpow radix2 128 * kUnderflow = bpow radix2 (-946))
    by (unfold kUnderflow; rewrite <- bpow_plus; f_equal).
  assert (EF : 64 * bpow radix2 (-946) <= kBoundFloor).
  { unfold kBoundFloor. replace (-600)%Z with (6 + -946 + 340)%Z by reflexivity.
    rewrite !bpow_plus. replace (bpow radix2 6) with 64 by reflexivity.
    assert (1 <= bpow radix2 340) by (replace 1 with (bpow radix2 0) by reflexivity; apply bpow_le; lia).
    assert (0 <= bpow radix2 (-946)) by apply bpow_ge_0.
    nra. }
  assert (He := eta_pos).
  assert (T1 : A * V2 <= 2 * bpow radix2 128) by (apply Rmult_le_compat; assumption).
  assert (T2 : B * V2 <= 2 * bpow radix2 128) by (apply Rmult_le_compat; assumption).
  assert (T3 : A * V2 * kUnderflow <= 2 * bpow radix2 128 * kUnderflow) by (apply Rmult_le_compat_r; lra).
  assert (T4 : B * V2 * kUnderflow <= 2 * bpow radix2 128 * kUnderflow) by (apply Rmult_le_compat_r; lra).
  assert (0 <= bpow radix2 (-946)) by apply bpow_ge_0.
  assert (F6 : bpow radix2 130 * kUnderflow = 4 * (bpow radix2 128 * kUnderflow)).
  { replace (130)%Z with (2 + 128)%Z by reflexivity. rewrite bpow_plus.
    replace (bpow radix2 2) with 4 by reflexivity. ring. }
  assert (F7 : 2 * kUnderflow <= bpow radix2 128 * kUnderflow).
  { apply Rmult_le_compat_r; [lra | ].
    replace 2 with (bpow radix2 1) by reflexivity; apply bpow_le; lia. }
  replace (A * V2 * (6 * kUnderflow) + B * V2 * (kUnderflow / 2))
    with (6 * (A * V2 * kUnderflow) + (B * V2 * kUnderflow) / 2) by field.
  lra.
Qed.

(* decide(), one cone: with |q - Q| <= (1 + u)^15 qe, the computed m is within the computed
   bound of s^2 det^2 - v^2 Q. *)
Lemma cone_sound (s d ed v q qe det Q : R) :
  F s -> F d -> F ed -> F v -> F q -> F qe -> 0 <= ed -> 0 <= q -> 0 <= qe ->
  Rabs (d - det) <= ed -> Rabs (q - Q) <= U ^ 15 * qe + 6 * kUnderflow ->
  bpow radix2 (-64) <= Rabs s -> bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  Rabs s <= bpow radix2 64 -> no_underflow_cone s d ed v q qe ->
  Rabs (mval s d v q - (s * s * (det * det) - v * v * Q)) <= bound s d ed v q qe.
Proof.
  intros Fs Fd Fed Fv Fq Feq Hed Hq Heq Hdet HQ Hsm Hvm Hvb Hsb N6.
  assert (N1 := normal_sq s Hsm). assert (N4 := normal_sq v Hvm).
  assert (Hu := u_pos).
  assert (HS2 : sq s <= bpow radix2 128) by (apply sq_le_128; exact Hsb).
  assert (HB0 := beta0_covers s d ed det Fs Fd Fed Hed Hdet N1 HS2 N6).
  assert (H15 := Upow_ge_1 15).
  set (B1 := beta0c s d ed) in *.
  assert (HB10 : 0 <= B1).
  { unfold B1, beta0c.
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
  assert (Hfl : 0 <= kBoundFloor) by apply bpow_ge_0.
  assert (Ffl : F kBoundFloor) by (unfold kBoundFloor; fmt_bpow).
  set (b0 := beta0 s d ed) in *.
  assert (Hb0s : B1 + kBoundFloor <= U * b0)
    by (unfold b0, beta0; fold B1; apply rnd_sum_lower; [apply rnd_F | exact Ffl | lra]).
  assert (Hb0f : kBoundFloor <= b0) by (unfold b0, beta0; fold B1; apply rnd_ge_F; [exact Ffl | lra]).
  assert (Hb0 : 0 <= b0) by lra.
  unfold mval, bound, bsum in *. fold b0.
  set (L := lval s d) in *.
  set (V2 := sq v) in *.
  assert (HV0 : 0 <= V2) by (unfold V2, sq; apply rnd_nonneg; apply sq_nonneg).
  assert (EV := rel_normal0 _ N4); unfold rel in EV; change (rnd (v * v)) with V2 in EV.
  rewrite (Rabs_pos_eq V2) in EV by exact HV0.
  assert (Hvv : v * v <= U * V2) by (apply Rabs_le_inv in EV; lra).
  assert (Hvv0 : 0 <= v * v) by apply sq_nonneg.
  unfold bigR in *; fold V2.
  set (bR := rnd (V2 * q)) in *.
  assert (HR0 : 0 <= bR) by (apply rnd_nonneg; pos).
  assert (ER := rnd_error (V2 * q)); fold bR in ER.
  rewrite (Rabs_pos_eq bR) in ER by exact HR0.
  (* gradient_side *)
  unfold gside in *.
  assert (G1 : qe <= rnd (rnd (1 + u) * qe)).
  { apply rnd_mul_ge'; [exact Feq | exact Heq | apply rnd_ge_1; lra]. }
  set (g1 := rnd (rnd (1 + u) * qe)) in *.
  assert (G2 : u * q <= U * rnd (u * q) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (g2 := rnd (u * q)) in *.
  assert (Hg20 : 0 <= g2) by (apply rnd_nonneg; pos).
  assert (G3 : g1 + g2 <= U * rnd (g1 + g2)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (gs := rnd (g1 + g2)) in *.
  assert (Hgs0 : 0 <= gs) by (apply rnd_nonneg; lra).
  assert (Hgs : U * qe + u * q <= U * U * gs + kUnderflow / 2).
  { assert (A : U * (g1 + g2) <= U * (U * gs)) by (apply mul_le; lra).
    assert (B : U * qe <= U * g1) by (apply mul_le; lra).
    lra. }
  set (K := U ^ 15) in *.
  (* |v^2 Q - bR| *)
  assert (R1 : Rabs (v * v * (Q - q)) <= U * V2 * (K * qe + 6 * kUnderflow)).
  { rewrite Rabs_mult, (Rabs_pos_eq (v * v)) by exact Hvv0. rewrite Rabs_minus_sym.
    apply Rmult_le_compat; [exact Hvv0 | apply Rabs_pos | exact Hvv | exact HQ]. }
  assert (R2 : Rabs ((v * v - V2) * q) <= u * V2 * q).
  { rewrite Rabs_mult, (Rabs_pos_eq q) by exact Hq. rewrite Rabs_minus_sym.
    apply Rmult_le_compat_r; [exact Hq | exact EV]. }
  assert (R3 : Rabs (V2 * q - bR) <= u * bR + kUnderflow / 2) by (rewrite Rabs_minus_sym; exact ER).
  set (E := U * V2 * (6 * kUnderflow) + K * V2 * (kUnderflow / 2)
            + (kUnderflow / 2 + bpow radix2 130 * kUnderflow)).
  assert (HRv : Rabs (v * v * Q - bR)
                <= K * U * U * (V2 * gs) + u * bR
                   + (U * V2 * (6 * kUnderflow) + K * V2 * (kUnderflow / 2) + kUnderflow / 2)).
  { replace (v * v * Q - bR) with (v * v * (Q - q) + (v * v - V2) * q + (V2 * q - bR)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rabs_triang | ].
    assert (Hvuq : 0 <= V2 * (u * q)) by (apply Rmult_le_pos; [exact HV0 | apply Rmult_le_pos; assumption]).
    assert (A : 1 * (V2 * (u * q)) <= K * (V2 * (u * q))) by (apply Rmult_le_compat_r; [exact Hvuq | exact H15]).
    assert (B : K * V2 * (U * qe + u * q) <= K * V2 * (U * U * gs + kUnderflow / 2)) by (apply mul_le; [pos | exact Hgs]).
    lra. }
  (* m *)
  assert (FL : F L) by apply rnd_F.
  assert (FR : F bR) by apply rnd_F.
  assert (EM := rel_diff L bR FL FR); unfold rel in EM.
  set (m := rnd (L - bR)) in *.
  assert (HM : Rabs (m - (s * s * (det * det) - v * v * Q))
               <= u * Rabs m + U ^ 5 * B1 + K * U * U * (V2 * gs) + u * bR + E).
  { replace (m - (s * s * (det * det) - v * v * Q))
      with ((m - (L - bR)) + (L - s * s * (det * det)) + (v * v * Q - bR)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rabs_triang | ].
    rewrite (Rabs_minus_sym L). unfold E; lra. }
  (* the bound, evaluated *)
  assert (Hm0 := Rabs_pos m).
  assert (P1 : u * bR <= U * rnd (u * bR) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (p1 := rnd (u * bR)) in *.
  assert (P2 : V2 * gs <= U * rnd (V2 * gs) + kUnderflow / 2) by (apply rnd_lower; pos).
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
  assert (P5 : u * Rabs m <= U * rnd (u * Rabs m) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (p5 := rnd (u * Rabs m)) in *.
  assert (Hp50 : 0 <= p5) by (apply rnd_nonneg; pos).
  assert (P6 : p4 + p5 <= U * rnd (p4 + p5)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (p6 := rnd (p4 + p5)) in *.
  assert (Hp60 : 0 <= p6) by (apply rnd_nonneg; lra).
  assert (Hinf : 0 <= kBetaInflate) by (unfold kBetaInflate; generalize (bpow_ge_0 radix2 (-40)); lra).
  (* the last product does not underflow: p6 >= p4 >= b0 >= kBoundFloor *)
  assert (Hp4 : b0 <= p4) by (unfold p4; apply rnd_ge_F; [exact Fb0 | lra]).
  assert (Hp6 : p4 <= p6) by (unfold p6; apply rnd_ge_F; [apply rnd_F | lra]).
  assert (Hinf1 : 1 <= kBetaInflate) by (unfold kBetaInflate; generalize (bpow_ge_0 radix2 (-40)); lra).
  assert (N13 : normal0 (p6 * kBetaInflate)).
  { right; rewrite Rabs_pos_eq by pos.
    assert (bpow radix2 (-1022) <= kBoundFloor) by (unfold kBoundFloor; apply bpow_le; lia).
    assert (p6 * 1 <= p6 * kBetaInflate) by (apply mul_le; lra).
    lra. }
  assert (P7 : p6 * kBetaInflate <= U * rnd (p6 * kBetaInflate))
    by (apply rel_up; [pos | apply rel_normal0; exact N13]).
  assert (Heta : 3 * kUnderflow <= kBoundFloor).
  { unfold kUnderflow, kBoundFloor. replace (-600)%Z with (2 + -602)%Z by reflexivity.
    rewrite bpow_plus. replace (bpow radix2 2) with 4 by reflexivity.
    assert (bpow radix2 (-1074) <= bpow radix2 (-602)) by (apply bpow_le; lia).
    assert (0 <= bpow radix2 (-1074)) by apply bpow_ge_0. lra. }
  set (bd := rnd (p6 * kBetaInflate)) in *.
  (* chain *)
  assert (H5 : U ^ 5 <= K * U * U) by (replace (K * U * U) with (U ^ 17) by (unfold K; ring); apply Upow_mono; lia).
  assert (HK0 : 1 <= K * U * U) by (replace (K * U * U) with (U ^ 17) by (unfold K; ring); apply Upow_ge_1).
  set (K2 := K * U * U) in *.
  assert (C1 : u * Rabs m + U ^ 5 * B1 + K2 * (V2 * gs) + u * bR
               <= K2 * (u * Rabs m + B1 + V2 * gs + u * bR)).
  { assert (A : U ^ 5 * B1 <= K2 * B1) by (apply Rmult_le_compat_r; assumption).
    assert (B : 1 * (u * Rabs m) <= K2 * (u * Rabs m)) by (apply Rmult_le_compat_r; [pos | exact HK0]).
    assert (C : 1 * (u * bR) <= K2 * (u * bR)) by (apply Rmult_le_compat_r; [pos | exact HK0]).
    lra. }
  assert (Hv2 : V2 <= bpow radix2 128).
  { assert (A : v * v <= bpow radix2 64 * bpow radix2 64).
    { replace (v * v) with (Rabs v * Rabs v) by (rewrite <- Rabs_mult; apply Rabs_pos_eq; apply sq_nonneg).
      apply Rmult_le_compat; try apply Rabs_pos; exact Hvb. }
    rewrite <- bpow_plus in A; unfold V2, sq.
    rewrite <- (rnd_exact (bpow radix2 128)) by fmt_bpow. apply rnd_monotone; exact A. }
  assert (HE : E <= kBoundFloor / 2).
  { unfold E; apply floor_covers;
      [exact HV0 | exact Hv2 | lra | replace U with (U ^ 1) by ring; apply Upow_le_2; lia
      | unfold K; apply pow_le; lra | unfold K; apply Upow_le_2; lia]. }
  assert (C2 : u * Rabs m + B1 + V2 * gs + u * bR + (kBoundFloor - 3 * (kUnderflow / 2)) <= U * U * U * U * p6).
  { assert (A : U * (p1 + p2) <= U * (U * p3)) by (apply mul_le; lra).
    assert (B : U * U * (b0 + p3) <= U * U * (U * p4)) by (apply mul_le; [pos | lra]).
    assert (B' : 0 <= u * b0) by pos.
    assert (B'' : 0 <= u * u * b0) by pos.
    assert (C : U * U * U * (p4 + p5) <= U * U * U * (U * p6)) by (apply mul_le; [pos | lra]).
    assert (C' : U * p5 <= U * U * U * p5) by (apply Rmult_le_compat_r; [pos | replace U with (U ^ 1) at 1 by ring; replace (U * U * U) with (U ^ 3) by ring; apply Upow_mono; lia]).
    lra. }
  assert (C3 : K2 * (u * Rabs m + B1 + V2 * gs + u * bR) + K2 * (kBoundFloor - 3 * (kUnderflow / 2))
               <= K2 * (U * U * U * U * p6))
    by (rewrite <- Rmult_plus_distr_l; apply mul_le; [lra | exact C2]).
  assert (C6 : 1 * (kBoundFloor - 3 * (kUnderflow / 2)) <= K2 * (kBoundFloor - 3 * (kUnderflow / 2)))
    by (apply Rmult_le_compat_r; [generalize eta_pos; lra | exact HK0]).
  assert (C4 : U * (K2 * (U * U * U * U * p6)) <= kBetaInflate * p6).
  { replace (U * (K2 * (U * U * U * U * p6))) with (U ^ 22 * p6) by (unfold K2, K; ring).
    apply Rmult_le_compat_r; [exact Hp60 | exact inflate_covers]. }
  assert (C5 : K2 * (U * U * U * U * p6) <= bd).
  { assert (0 < U) by lra.
    apply Rmult_le_reg_l with U; [lra | ]. lra. }
  change (rnd (rnd (p4 + rnd (u * Rabs (mval s d v q))) * kBetaInflate)) with bd.
  lra.
Qed.

(* ---------------------------------------------------------------------------------- *)
(* decide(), the probe's part, common to every dimension. *)

(* r[j] = time[j + 1] - time[0] *)
Definition rise (t0 t : R) : R := rnd (t - t0).
(* adj_error_ = (1 + u) * ea (prepare()) *)
Definition adjerr (ea : R) : R := rnd (rnd (1 + u) * ea).

Lemma rise_error (t0 t : R) : F t0 -> F t -> Rabs (rise t0 t - (t - t0)) <= u * Rabs (rise t0 t).
Proof. intros; unfold rise; apply rel_diff; assumption. Qed.

Lemma adjerr_ge (ea : R) : F ea -> 0 <= ea -> ea <= adjerr ea.
Proof.
  intros; unfold adjerr; apply rnd_mul_ge'; [assumption | assumption | ].
  apply rnd_ge_1; generalize u_pos; lra.
Qed.

(* |a r - A P| for |a - A| <= ea and |r - P| <= u |r|. *)
Lemma exact_term (a r A P ea : R) :
  Rabs (a - A) <= ea -> Rabs (r - P) <= u * Rabs r ->
  Rabs (a * r - A * P) <= U * (ea * Rabs r) + u * Rabs (a * r).
Proof.
  intros Ha Hr.
  assert (Hu := u_pos).
  replace (a * r - A * P) with ((a - A) * r + (a * (r - P) - (a - A) * (r - P))) by ring.
  eapply Rle_trans; [apply Rabs_triang | ].
  unfold Rminus at 2; eapply Rle_trans; [apply Rplus_le_compat_l; apply Rabs_triang | ].
  rewrite Rabs_Ropp, !Rabs_mult.
  assert (A1 : Rabs (a - A) * Rabs r <= ea * Rabs r) by (apply Rmult_le_compat_r; [apply Rabs_pos | exact Ha]).
  assert (A2 : Rabs a * Rabs (r - P) <= Rabs a * (u * Rabs r)) by (apply mul_le; [apply Rabs_pos | exact Hr]).
  assert (A3 : Rabs (a - A) * Rabs (r - P) <= ea * (u * Rabs r))
    by (apply Rmult_le_compat; [apply Rabs_pos | apply Rabs_pos | exact Ha | exact Hr]).
  lra.
Qed.

(* ---------------------------------------------------------------------------------- *)
(* Dimension 2. *)

(* rise_sum = 0; rise_sum += abs_r[0]; rise_sum += abs_r[1] *)
Definition rsum2 (r0 r1 : R) : R := rnd (rnd (0 + Rabs r0) + Rabs r1).
(* rise_error = adj_error_ * rise_sum *)
Definition rerr2 (ea r0 r1 : R) : R := rnd (adjerr ea * rsum2 r0 r1).
(* w = adj_[i][0] * r[0]; w += adj_[i][1] * r[1] *)
Definition w2 (a0 a1 r0 r1 : R) : R := rnd (rnd (a0 * r0) + rnd (a1 * r1)).
(* size = abs_adj_[i][0] * abs_r[0]; size += abs_adj_[i][1] * abs_r[1] *)
Definition size2 (a0 a1 r0 r1 : R) : R := rnd (rnd (Rabs a0 * Rabs r0) + rnd (Rabs a1 * Rabs r1)).
(* (g + u) * (1 + g), g = kGamma2 *)
Definition cg2 : R := rnd (rnd (kGamma2 + u) * rnd (1 + kGamma2)).
(* e = (g + u) * (1 + g) * size + rise_error *)
Definition e2 (a0 a1 r0 r1 re : R) : R := rnd (rnd (cg2 * size2 a0 a1 r0 r1) + re).
(* q = 0; q += w0 * w0; q += w1 * w1 *)
Definition q2 (w0 w1 : R) : R := rnd (rnd (0 + rnd (w0 * w0)) + rnd (w1 * w1)).
(* spread = 0; spread += e0 * (2 * fabs(w0) + e0); spread += e1 * (2 * fabs(w1) + e1) *)
Definition h (w e : R) : R := rnd (rnd (2 * Rabs w) + e).
Definition spread2 (w0 w1 e0 e1 : R) : R := rnd (rnd (0 + rnd (e0 * h w0 e0)) + rnd (e1 * h w1 e1)).
(* eq = g * q + spread *)
Definition eq2 (w0 w1 e0 e1 : R) : R := rnd (rnd (kGamma2 * q2 w0 w1) + spread2 w0 w1 e0 e1).

Lemma cg2_ge : 4 * u <= cg2.
Proof.
  unfold cg2.
  assert (E : rnd (kGamma2 + u) = 4 * u)
    by (replace (kGamma2 + u) with (4 * u) by (unfold kGamma2; ring); apply rnd_exact; exact F_4u).
  rewrite E; apply rnd_mul_ge; [exact F_4u | generalize u_pos; lra | ].
  apply rnd_ge_1; unfold kGamma2; generalize u_pos; lra.
Qed.

Lemma row2 (a0 a1 r0 r1 P0 P1 A0 A1 ea re : R) :
  F a0 -> F a1 -> F r0 -> F r1 -> F re -> 0 <= ea -> 0 <= re ->
  Rabs (a0 - A0) <= ea -> Rabs (a1 - A1) <= ea ->
  Rabs (r0 - P0) <= u * Rabs r0 -> Rabs (r1 - P1) <= u * Rabs r1 ->
  ea * (Rabs r0 + Rabs r1) <= U * U * re ->
  rel (a0 * r0) -> rel (a1 * r1) -> rel (cg2 * size2 a0 a1 r0 r1) ->
  Rabs (w2 a0 a1 r0 r1 - (A0 * P0 + A1 * P1)) <= U ^ 5 * e2 a0 a1 r0 r1 re /\
  Rabs (w2 a0 a1 r0 r1) <= size2 a0 a1 r0 r1.
Proof.
  intros Fa0 Fa1 Fr0 Fr1 Fre Hea Hre H0 H1 Hr0 Hr1 Hrs E0 E1 Ec.
  assert (Hu := u_pos).
  assert (Hc := cg2_ge).
  unfold e2, w2, size2 in *.
  rewrite <- !Rabs_mult, !rnd_abs' in *.
  set (p0 := rnd (a0 * r0)) in *. set (p1 := rnd (a1 * r1)) in *.
  set (w := rnd (p0 + p1)).
  set (sz := rnd (Rabs p0 + Rabs p1)) in *.
  assert (Fp0 : F p0) by apply rnd_F. assert (Fp1 : F p1) by apply rnd_F.
  assert (Ew := rnd_sum_error p0 p1 Fp0 Fp1); fold w in Ew.
  assert (Hws : Rabs w <= sz).
  { unfold w, sz; rewrite <- rnd_abs'; apply rnd_monotone; apply Rabs_triang. }
  assert (Hsz : Rabs p0 + Rabs p1 <= U * sz).
  { apply rnd_sum_lower; [apply generic_format_abs; exact Fp0 | apply generic_format_abs; exact Fp1 | pos]. }
  assert (Ha0 := rel_abs _ E0); fold p0 in Ha0.
  assert (Ha1 := rel_abs _ E1); fold p1 in Ha1.
  unfold rel in E0, E1; fold p0 in E0; fold p1 in E1.
  assert (X0 := exact_term a0 r0 A0 P0 ea H0 Hr0).
  assert (X1 := exact_term a1 r1 A1 P1 ea H1 Hr1).
  split; [ | exact Hws].
  assert (Herr : Rabs (w - (A0 * P0 + A1 * P1))
                 <= u * sz + u * (Rabs p0 + Rabs p1) + U * (ea * (Rabs r0 + Rabs r1))
                    + u * (Rabs (a0 * r0) + Rabs (a1 * r1))).
  { replace (w - (A0 * P0 + A1 * P1))
      with ((w - (p0 + p1)) + ((p0 - a0 * r0) + (p1 - a1 * r1)) + ((a0 * r0 - A0 * P0) + (a1 * r1 - A1 * P1)))
      by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat; [apply Rabs_triang | apply Rabs_triang] | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rplus_le_compat_l; apply Rabs_triang | ].
    assert (u * Rabs w <= u * sz) by (apply mul_le; assumption).
    lra. }
  assert (Hsz0 : 0 <= sz) by (unfold sz; apply rnd_nonneg; pos).
  assert (Ecs : cg2 * sz <= U * rnd (cg2 * sz)) by (apply rel_up; [pos | exact Ec]).
  set (cs := rnd (cg2 * sz)) in *.
  assert (Hcs0 : 0 <= cs) by (unfold cs; apply rnd_nonneg; pos).
  assert (Ee : cs + re <= U * rnd (cs + re)) by (apply rnd_sum_lower; [apply rnd_F | exact Fre | lra]).
  set (e := rnd (cs + re)) in *.
  assert (B1 : u * (Rabs p0 + Rabs p1) <= u * (U * sz)) by (apply mul_le; assumption).
  assert (B2 : U * (ea * (Rabs r0 + Rabs r1)) <= U * (U * U * re)) by (apply mul_le; [lra | exact Hrs]).
  assert (B3' : U * (Rabs p0 + Rabs p1) <= U * (U * sz)) by (apply mul_le; [lra | exact Hsz]).
  assert (B3 : u * (Rabs (a0 * r0) + Rabs (a1 * r1)) <= u * (U * (U * sz)))
    by (apply mul_le; [exact Hu | lra]).
  assert (B4 : U ^ 4 * (cs + re) <= U ^ 4 * (U * e)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 3 * (cg2 * sz) <= U ^ 3 * (U * cs)) by (apply mul_le; [apply pow_le; lra | exact Ecs]).
  assert (B6 : U ^ 3 * (4 * u * sz) <= U ^ 3 * (cg2 * sz))
    by (apply mul_le; [apply pow_le; lra | apply Rmult_le_compat_r; assumption]).
  assert (Hus : 0 <= u * sz) by pos.
  assert (B7 : (u * sz) * 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_ge_1]).
  assert (B8 : (u * sz) * U ^ 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_mono; lia]).
  assert (B9 : (u * sz) * U ^ 2 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_mono; lia]).
  assert (B10 : re * U ^ 3 <= re * U ^ 4) by (apply mul_le; [exact Hre | apply Upow_mono; lia]).
  simpl pow in *.
  lra.
Qed.

Lemma rnd_0_plus (x : R) : rnd (0 + rnd x) = rnd x.
Proof. rewrite Rplus_0_l; apply rnd_exact, rnd_F. Qed.

(* One term of spread: e (2 |w| + e) <= (1 + u)^2 fl(e fl(2 |w| + e)). *)
(* One term of spread, which may underflow (losing at most 2^-1075). *)
Lemma spread_term (w e : R) :
  F w -> F e -> 0 <= e ->
  e * (2 * Rabs w + e) <= U * U * rnd (e * h w e) + U * (kUnderflow / 2) /\ 0 <= rnd (e * h w e).
Proof.
  intros Fw Fe He.
  assert (Hu := u_pos).
  unfold h in *; rewrite (F_two_abs w Fw) in *.
  assert (Hw := Rabs_pos w).
  assert (Hh : 2 * Rabs w + e <= U * rnd (2 * Rabs w + e)).
  { apply rnd_sum_lower; [ | exact Fe | lra].
    rewrite <- (F_two_abs w Fw); apply rnd_F. }
  set (hh := rnd (2 * Rabs w + e)) in *.
  assert (Hh0 : 0 <= hh) by (unfold hh; apply rnd_nonneg; lra).
  assert (Hx : e * hh <= U * rnd (e * hh) + kUnderflow / 2) by (apply rnd_lower; pos).
  assert (A : e * (2 * Rabs w + e) <= e * (U * hh)) by (apply mul_le; assumption).
  assert (B : U * (e * hh) <= U * (U * rnd (e * hh) + kUnderflow / 2)) by (apply mul_le; [lra | exact Hx]).
  split; [lra | apply rnd_nonneg; pos].
Qed.

Lemma q2_sound (w0 w1 W0 W1 e0 e1 : R) :
  F w0 -> F w1 -> F e0 -> F e1 -> 0 <= e0 -> 0 <= e1 ->
  Rabs (w0 - W0) <= U ^ 5 * e0 -> Rabs (w1 - W1) <= U ^ 5 * e1 ->
  Rabs (q2 w0 w1 - (W0 * W0 + W1 * W1)) <= U ^ 15 * eq2 w0 w1 e0 e1 + 6 * kUnderflow.
Proof.
  intros Fw0 Fw1 Fe0 Fe1 He0 He1 H0 H1.
  assert (S0 := rnd_error (w0 * w0)). assert (S1 := rnd_error (w1 * w1)).
  assert (Hu := u_pos).
  assert (K1 : 1 <= U ^ 5) by apply Upow_ge_1.
  assert (D0 := sq_diff_K w0 W0 e0 (U ^ 5) K1 He0 H0).
  assert (D1 := sq_diff_K w1 W1 e1 (U ^ 5) K1 He1 H1).
  destruct (spread_term w0 e0 Fw0 Fe0 He0) as [X0 X00].
  destruct (spread_term w1 e1 Fw1 Fe1 He1) as [X1 X10].
  unfold eq2, spread2, q2 in *; rewrite !rnd_0_plus in *.
  set (x0 := rnd (e0 * h w0 e0)) in *. set (x1 := rnd (e1 * h w1 e1)) in *.
  assert (Esp : x0 + x1 <= U * rnd (x0 + x1)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (sp := rnd (x0 + x1)) in *.
  assert (Hsp0 : 0 <= sp) by (unfold sp; apply rnd_nonneg; lra).
  assert (Hs0 : 0 <= rnd (w0 * w0)) by (apply rnd_nonneg; pos).
  assert (Hs1 : 0 <= rnd (w1 * w1)) by (apply rnd_nonneg; pos).
  rewrite (Rabs_pos_eq (rnd (w0 * w0))) in S0 by exact Hs0.
  rewrite (Rabs_pos_eq (rnd (w1 * w1))) in S1 by exact Hs1.
  set (s0 := rnd (w0 * w0)) in *. set (s1 := rnd (w1 * w1)) in *.
  assert (Eq := rnd_sum_error s0 s1 (rnd_F _) (rnd_F _)).
  assert (Hq : s0 + s1 <= U * rnd (s0 + s1)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (q := rnd (s0 + s1)) in *.
  assert (Hq0 : 0 <= q) by (unfold q; apply rnd_nonneg; lra).
  rewrite (Rabs_pos_eq q) in Eq by exact Hq0.
  assert (Herr : Rabs (q - (W0 * W0 + W1 * W1))
                 <= u * q + u * (s0 + s1) + U ^ 5 * U ^ 5 * (e0 * (2 * Rabs w0 + e0))
                    + U ^ 5 * U ^ 5 * (e1 * (2 * Rabs w1 + e1)) + 2 * (kUnderflow / 2)).
  { replace (q - (W0 * W0 + W1 * W1))
      with ((q - (s0 + s1)) + ((s0 - w0 * w0) + (s1 - w1 * w1)) + ((w0 * w0 - W0 * W0) + (w1 * w1 - W1 * W1)))
      by ring.
    eapply Rle_trans; [apply Rabs_triang | ].
    eapply Rle_trans; [apply Rplus_le_compat; [apply Rabs_triang | apply Rabs_triang] | ].
    eapply Rle_trans; [apply Rplus_le_compat_r; apply Rplus_le_compat_l; apply Rabs_triang | ].
    lra. }
  unfold kGamma2 in *.
  assert (Eg : 3 * u * q <= U * rnd (3 * u * q) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (gq := rnd (3 * u * q)) in *.
  assert (Hgq0 : 0 <= gq) by (unfold gq; apply rnd_nonneg; pos).
  assert (Ee : gq + sp <= U * rnd (gq + sp)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (qe := rnd (gq + sp)) in *.
  assert (K10 : 0 <= U ^ 5 * U ^ 5) by (apply Rmult_le_pos; apply pow_le; lra).
  assert (B1 : U ^ 5 * U ^ 5 * (e0 * (2 * Rabs w0 + e0)) <= U ^ 5 * U ^ 5 * (U * U * x0 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B2 : U ^ 5 * U ^ 5 * (e1 * (2 * Rabs w1 + e1)) <= U ^ 5 * U ^ 5 * (U * U * x1 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B3 : U ^ 12 * (x0 + x1) <= U ^ 12 * (U * sp)) by (apply mul_le; [apply pow_le; lra | exact Esp]).
  assert (B4 : U ^ 14 * (gq + sp) <= U ^ 14 * (U * qe)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 13 * (3 * u * q) <= U ^ 13 * (U * gq + kUnderflow / 2)) by (apply mul_le; [apply pow_le; lra | exact Eg]).
  assert (Heta0 : 0 <= kUnderflow) by (generalize eta_pos; lra).
  assert (Heta11 : U ^ 11 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (Heta13 : U ^ 13 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (B6 : u * (s0 + s1) <= u * (U * q)) by (apply mul_le; [lra | exact Hq]).
  assert (Huq : 0 <= u * q) by pos.
  assert (B7 : (u * q) * 1 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_ge_1]).
  assert (B8 : (u * q) * U ^ 1 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_mono; lia]).
  assert (B9 : sp * U ^ 13 <= sp * U ^ 14) by (apply mul_le; [exact Hsp0 | apply Upow_mono; lia]).
  eapply Rle_trans; [exact Herr | ].
  simpl pow in *.
  lra.
Qed.

Lemma eq2_nonneg (w0 w1 e0 e1 : R) :
  F w0 -> F w1 -> F e0 -> F e1 -> 0 <= e0 -> 0 <= e1 -> 0 <= q2 w0 w1 /\ 0 <= eq2 w0 w1 e0 e1.
Proof.
  intros Fw0 Fw1 Fe0 Fe1 He0 He1.
  assert (Hu := u_pos).
  assert (Hq : 0 <= q2 w0 w1).
  { unfold q2; rewrite rnd_0_plus; apply rnd_nonneg.
    assert (0 <= rnd (w0 * w0)) by (apply rnd_nonneg; pos).
    assert (0 <= rnd (w1 * w1)) by (apply rnd_nonneg; pos). lra. }
  split; [exact Hq | ].
  unfold eq2, spread2, h; rewrite rnd_0_plus; apply rnd_nonneg.
  assert (0 <= rnd (kGamma2 * q2 w0 w1)) by (apply rnd_nonneg; unfold kGamma2; pos).
  assert (A : forall w e, 0 <= e -> 0 <= rnd (e * rnd (rnd (2 * Rabs w) + e))).
  { intros w e He; apply rnd_nonneg, Rmult_le_pos; [exact He | apply rnd_nonneg].
    assert (0 <= rnd (2 * Rabs w)) by (apply rnd_nonneg; pos). lra. }
  assert (0 <= rnd (rnd (e0 * rnd (rnd (2 * Rabs w0) + e0)) + rnd (e1 * rnd (rnd (2 * Rabs w1) + e1)))).
  { apply rnd_nonneg; generalize (A w0 e0 He0) (A w1 e1 He1); lra. }
  lra.
Qed.

(* The rise sums and the rise error, for any dimension's last step. *)
Lemma rerr_covers (ea rs X : R) :
  F ea -> 0 <= ea -> 0 <= X -> X <= U * rs -> 0 <= rs -> rel (adjerr ea * rs) ->
  ea * X <= U * U * rnd (adjerr ea * rs) /\ 0 <= rnd (adjerr ea * rs).
Proof.
  intros Fea Hea HX HXr Hrs E.
  assert (Hu := u_pos).
  assert (Ha := adjerr_ge ea Fea Hea).
  assert (Hr : adjerr ea * rs <= U * rnd (adjerr ea * rs)) by (apply rel_up; [pos | exact E]).
  assert (A : ea * X <= ea * (U * rs)) by (apply mul_le; assumption).
  assert (B : ea * rs <= adjerr ea * rs) by (apply Rmult_le_compat_r; assumption).
  assert (C : U * (adjerr ea * rs) <= U * (U * rnd (adjerr ea * rs))) by (apply mul_le; [lra | exact Hr]).
  assert (D : U * (ea * rs) <= U * (adjerr ea * rs)) by (apply mul_le; [lra | exact B]).
  split; [lra | apply rnd_nonneg; pos].
Qed.

Section Dim2.
Variables (s v d ed ea a00 a01 a10 a11 t0 t1 t2 : R).
Variables (det adj00 adj01 adj10 adj11 : R).

Definition d2_r0 : R := rise t0 t1.
Definition d2_r1 : R := rise t0 t2.
Definition d2_re : R := rerr2 ea d2_r0 d2_r1.
Definition d2_w0 : R := w2 a00 a01 d2_r0 d2_r1.
Definition d2_w1 : R := w2 a10 a11 d2_r0 d2_r1.
Definition d2_e0 : R := e2 a00 a01 d2_r0 d2_r1 d2_re.
Definition d2_e1 : R := e2 a10 a11 d2_r0 d2_r1 d2_re.
Definition d2_q : R := q2 d2_w0 d2_w1.
Definition d2_qe : R := eq2 d2_w0 d2_w1 d2_e0 d2_e1.
(* m and bound of decide<2> for the cone (s, v) prepared with det.value = d, det.error = ed,
   and every adj[i][j].error <= ea. *)
Definition margin2 : R := mval s d v d2_q.
Definition bound2 : R := bound s d ed v d2_q d2_qe.

(* The named hypothesis: no rounded product of the computation underflows. *)
Definition no_underflow2 : Prop :=
  normal0 (a00 * d2_r0) /\ normal0 (a01 * d2_r1) /\ normal0 (a10 * d2_r0) /\ normal0 (a11 * d2_r1) /\
  normal0 (adjerr ea * rsum2 d2_r0 d2_r1) /\
  normal0 (cg2 * size2 a00 a01 d2_r0 d2_r1) /\ normal0 (cg2 * size2 a10 a11 d2_r0 d2_r1) /\
  no_underflow_cone s d ed v d2_q d2_qe.

(* The exact margin s^2 det^2 - v^2 |adj rho|^2, rho_j = t_(j+1) - t_0. *)
Definition exact_w20 : R := adj00 * (t1 - t0) + adj01 * (t2 - t0).
Definition exact_w21 : R := adj10 * (t1 - t0) + adj11 * (t2 - t0).
Definition exact_margin2 : R :=
  s * s * (det * det) - v * v * (exact_w20 * exact_w20 + exact_w21 * exact_w21).

Theorem apex_margin2_sound :
  F s -> F v -> F d -> F ed -> F ea -> F a00 -> F a01 -> F a10 -> F a11 ->
  F t0 -> F t1 -> F t2 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed ->
  Rabs (a00 - adj00) <= ea -> Rabs (a01 - adj01) <= ea ->
  Rabs (a10 - adj10) <= ea -> Rabs (a11 - adj11) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow2 ->
  Rabs (margin2 - exact_margin2) <= bound2.
Proof.
  intros Fs Fv Fd Fed Fea F00 F01 F10 F11 Ft0 Ft1 Ft2 Hed Hea Hdet H00 H01 H10 H11 Hsm Hsb Hvm Hvb
    [N1 [N2 [N3 [N4 [N5 [N6 [N7 Nc]]]]]]].
  assert (Hu := u_pos).
  assert (Fr0 : F d2_r0) by apply rnd_F. assert (Fr1 : F d2_r1) by apply rnd_F.
  assert (Hr0 := rise_error t0 t1 Ft0 Ft1); fold d2_r0 in Hr0.
  assert (Hr1 := rise_error t0 t2 Ft0 Ft2); fold d2_r1 in Hr1.
  (* rise_sum and rise_error *)
  assert (Hrs : Rabs d2_r0 + Rabs d2_r1 <= U * rsum2 d2_r0 d2_r1).
  { unfold rsum2; rewrite Rplus_0_l, (rnd_exact (Rabs d2_r0)) by (apply generic_format_abs; exact Fr0).
    apply rnd_sum_lower; [apply generic_format_abs; exact Fr0 | apply generic_format_abs; exact Fr1 | pos]. }
  assert (Hrs0 : 0 <= rsum2 d2_r0 d2_r1).
  { unfold rsum2; apply rnd_nonneg.
    rewrite Rplus_0_l, (rnd_exact (Rabs d2_r0)) by (apply generic_format_abs; exact Fr0). pos. }
  destruct (rerr_covers ea (rsum2 d2_r0 d2_r1) (Rabs d2_r0 + Rabs d2_r1) Fea Hea ltac:(pos) Hrs Hrs0
              (rel_normal0 _ N5)) as [Hre Hre0].
  change (rnd (adjerr ea * rsum2 d2_r0 d2_r1)) with d2_re in Hre, Hre0.
  assert (Fre : F d2_re) by apply rnd_F.
  (* w *)
  destruct (row2 a00 a01 d2_r0 d2_r1 (t1 - t0) (t2 - t0) adj00 adj01 ea d2_re
              F00 F01 Fr0 Fr1 Fre Hea Hre0 H00 H01 Hr0 Hr1 Hre
              (rel_normal0 _ N1) (rel_normal0 _ N2) (rel_normal0 _ N6)) as [W0 _].
  destruct (row2 a10 a11 d2_r0 d2_r1 (t1 - t0) (t2 - t0) adj10 adj11 ea d2_re
              F10 F11 Fr0 Fr1 Fre Hea Hre0 H10 H11 Hr0 Hr1 Hre
              (rel_normal0 _ N3) (rel_normal0 _ N4) (rel_normal0 _ N7)) as [W1 _].
  fold d2_w0 d2_e0 exact_w20 in W0. fold d2_w1 d2_e1 exact_w21 in W1.
  assert (He0 : 0 <= d2_e0).
  { unfold d2_e0, e2; apply rnd_nonneg.
    assert (0 <= rnd (cg2 * size2 a00 a01 d2_r0 d2_r1)); [ | lra].
    apply rnd_nonneg, Rmult_le_pos; [generalize cg2_ge; lra | ].
    unfold size2; apply rnd_nonneg; apply Rplus_le_le_0_compat; apply rnd_nonneg; pos. }
  assert (He1 : 0 <= d2_e1).
  { unfold d2_e1, e2; apply rnd_nonneg.
    assert (0 <= rnd (cg2 * size2 a10 a11 d2_r0 d2_r1)); [ | lra].
    apply rnd_nonneg, Rmult_le_pos; [generalize cg2_ge; lra | ].
    unfold size2; apply rnd_nonneg; apply Rplus_le_le_0_compat; apply rnd_nonneg; pos. }
  assert (Fw0 : F d2_w0) by apply rnd_F. assert (Fw1 : F d2_w1) by apply rnd_F.
  assert (Fe0 : F d2_e0) by apply rnd_F. assert (Fe1 : F d2_e1) by apply rnd_F.
  (* q *)
  assert (HQ := q2_sound d2_w0 d2_w1 exact_w20 exact_w21 d2_e0 d2_e1 Fw0 Fw1 Fe0 Fe1 He0 He1 W0 W1
                  ).
  fold d2_q d2_qe in HQ.
  destruct (eq2_nonneg d2_w0 d2_w1 d2_e0 d2_e1 Fw0 Fw1 Fe0 Fe1 He0 He1) as [Hq Hqe].
  fold d2_q d2_qe in Hq, Hqe.
  (* the cone *)
  exact (cone_sound s d ed v d2_q d2_qe det (exact_w20 * exact_w20 + exact_w21 * exact_w21)
           Fs Fd Fed Fv (rnd_F _) (rnd_F _) Hed Hq Hqe Hdet HQ Hsm Hvm Hvb Hsb Nc).
Qed.

Theorem apex_margin2_sign :
  F s -> F v -> F d -> F ed -> F ea -> F a00 -> F a01 -> F a10 -> F a11 ->
  F t0 -> F t1 -> F t2 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed ->
  Rabs (a00 - adj00) <= ea -> Rabs (a01 - adj01) <= ea ->
  Rabs (a10 - adj10) <= ea -> Rabs (a11 - adj11) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow2 ->
  (margin2 > bound2 -> exact_margin2 > 0) /\ (- margin2 > bound2 -> exact_margin2 < 0).
Proof.
  intros. assert (Hs : Rabs (margin2 - exact_margin2) <= bound2) by (apply apex_margin2_sound; assumption).
  apply Rabs_le_inv in Hs; split; intros; lra.
Qed.

End Dim2.

(* ---------------------------------------------------------------------------------- *)
(* Dimension 1: every loop over j has one step (no sum in w or size). *)

(* rise_sum = 0; rise_sum += abs_r[0] *)
Definition rsum1 (r0 : R) : R := rnd (0 + Rabs r0).
Definition rerr1 (ea r0 : R) : R := rnd (adjerr ea * rsum1 r0).
(* w = adj_[0][0] * r[0]; size = abs_adj_[0][0] * abs_r[0] *)
Definition w1 (a0 r0 : R) : R := rnd (a0 * r0).
Definition size1 (a0 r0 : R) : R := rnd (Rabs a0 * Rabs r0).
Definition cg1 : R := rnd (rnd (kGamma1 + u) * rnd (1 + kGamma1)).
Definition e1 (a0 r0 re : R) : R := rnd (rnd (cg1 * size1 a0 r0) + re).
(* q = 0; q += w * w;  spread = 0; spread += e * (2 * fabs(w) + e);  eq = g * q + spread *)
Definition q1 (w : R) : R := rnd (0 + rnd (w * w)).
Definition spread1 (w e : R) : R := rnd (0 + rnd (e * h w e)).
Definition eq1 (w e : R) : R := rnd (rnd (kGamma1 * q1 w) + spread1 w e).

Lemma F_2u : F (2 * u).
Proof.
  replace (2 * u) with (bpow radix2 (-52)).
  - fmt_bpow.
  - unfold kUnitRoundoff; replace (-52)%Z with (1 + -53)%Z by reflexivity.
    rewrite bpow_plus, bpow1; ring.
Qed.

Lemma cg1_ge : 2 * u <= cg1.
Proof.
  assert (Hu := u_pos).
  unfold cg1.
  assert (A : 2 * u <= rnd (kGamma1 + u)) by (apply rnd_ge_F; [exact F_2u | unfold kGamma1; lra]).
  eapply Rle_trans; [exact A | ].
  apply rnd_mul_ge; [apply rnd_F | lra | apply rnd_ge_1; unfold kGamma1; lra].
Qed.

Lemma row1 (a0 r0 P0 A0 ea re : R) :
  F a0 -> F r0 -> F re -> 0 <= ea -> 0 <= re ->
  Rabs (a0 - A0) <= ea -> Rabs (r0 - P0) <= u * Rabs r0 ->
  ea * Rabs r0 <= U * U * re ->
  rel (a0 * r0) -> rel (cg1 * size1 a0 r0) ->
  Rabs (w1 a0 r0 - A0 * P0) <= U ^ 5 * e1 a0 r0 re.
Proof.
  intros Fa0 Fr0 Fre Hea Hre H0 Hr0 Hrs E0 Ec.
  assert (Hu := u_pos).
  assert (Hc := cg1_ge).
  unfold e1, w1, size1 in *.
  rewrite <- !Rabs_mult, !rnd_abs' in *.
  set (p0 := rnd (a0 * r0)) in *.
  assert (Ha0 := rel_abs _ E0); fold p0 in Ha0.
  unfold rel in E0; fold p0 in E0.
  assert (X0 := exact_term a0 r0 A0 P0 ea H0 Hr0).
  set (sz := Rabs p0) in *.
  assert (Herr : Rabs (p0 - A0 * P0) <= u * sz + U * (ea * Rabs r0) + u * Rabs (a0 * r0)).
  { replace (p0 - A0 * P0) with ((p0 - a0 * r0) + (a0 * r0 - A0 * P0)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ]. lra. }
  assert (Hsz0 : 0 <= sz) by (unfold sz; apply Rabs_pos).
  assert (Ecs : cg1 * sz <= U * rnd (cg1 * sz)) by (apply rel_up; [pos | exact Ec]).
  set (cs := rnd (cg1 * sz)) in *.
  assert (Hcs0 : 0 <= cs) by (unfold cs; apply rnd_nonneg; pos).
  assert (Ee : cs + re <= U * rnd (cs + re)) by (apply rnd_sum_lower; [apply rnd_F | exact Fre | lra]).
  set (e := rnd (cs + re)) in *.
  assert (B2 : U * (ea * Rabs r0) <= U * (U * U * re)) by (apply mul_le; [lra | exact Hrs]).
  assert (B3 : u * Rabs (a0 * r0) <= u * (U * sz)) by (apply mul_le; [exact Hu | lra]).
  assert (B4 : U ^ 4 * (cs + re) <= U ^ 4 * (U * e)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 3 * (cg1 * sz) <= U ^ 3 * (U * cs)) by (apply mul_le; [apply pow_le; lra | exact Ecs]).
  assert (B6 : U ^ 3 * (2 * u * sz) <= U ^ 3 * (cg1 * sz))
    by (apply mul_le; [apply pow_le; lra | apply Rmult_le_compat_r; assumption]).
  assert (Hus : 0 <= u * sz) by pos.
  assert (B7 : (u * sz) * 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_ge_1]).
  assert (B8 : (u * sz) * U ^ 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_mono; lia]).
  assert (B10 : re * U ^ 3 <= re * U ^ 4) by (apply mul_le; [exact Hre | apply Upow_mono; lia]).
  simpl pow in *.
  lra.
Qed.

Lemma q1_sound (w W e : R) :
  F w -> F e -> 0 <= e -> Rabs (w - W) <= U ^ 5 * e ->
  Rabs (q1 w - W * W) <= U ^ 15 * eq1 w e + 6 * kUnderflow /\ 0 <= q1 w /\ 0 <= eq1 w e.
Proof.
  intros Fw Fe He H0.
  assert (S0 := rnd_error (w * w)).
  assert (Hu := u_pos).
  assert (K1 : 1 <= U ^ 5) by apply Upow_ge_1.
  assert (D0 := sq_diff_K w W e (U ^ 5) K1 He H0).
  destruct (spread_term w e Fw Fe He) as [X0 X00].
  unfold eq1, spread1, q1 in *; rewrite !rnd_0_plus in *.
  set (x0 := rnd (e * h w e)) in *.
  assert (Hs0 : 0 <= rnd (w * w)) by (apply rnd_nonneg; pos).
  rewrite (Rabs_pos_eq (rnd (w * w))) in S0 by exact Hs0.
  set (q := rnd (w * w)) in *.
  assert (Herr : Rabs (q - W * W) <= u * q + U ^ 5 * U ^ 5 * (e * (2 * Rabs w + e)) + kUnderflow / 2).
  { replace (q - W * W) with ((q - w * w) + (w * w - W * W)) by ring.
    eapply Rle_trans; [apply Rabs_triang | ]. lra. }
  unfold kGamma1 in *.
  assert (Eg : 2 * u * q <= U * rnd (2 * u * q) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (gq := rnd (2 * u * q)) in *.
  assert (Hgq0 : 0 <= gq) by (unfold gq; apply rnd_nonneg; pos).
  assert (Ee : gq + x0 <= U * rnd (gq + x0)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (qe := rnd (gq + x0)) in *.
  assert (Hqe0 : 0 <= qe) by (unfold qe; apply rnd_nonneg; lra).
  split; [ | split; [exact Hs0 | exact Hqe0]].
  assert (K10 : 0 <= U ^ 5 * U ^ 5) by (apply Rmult_le_pos; apply pow_le; lra).
  assert (B1 : U ^ 5 * U ^ 5 * (e * (2 * Rabs w + e)) <= U ^ 5 * U ^ 5 * (U * U * x0 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B4 : U ^ 14 * (gq + x0) <= U ^ 14 * (U * qe)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 13 * (2 * u * q) <= U ^ 13 * (U * gq + kUnderflow / 2)) by (apply mul_le; [apply pow_le; lra | exact Eg]).
  assert (Heta0 : 0 <= kUnderflow) by (generalize eta_pos; lra).
  assert (Heta11 : U ^ 11 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (Heta13 : U ^ 13 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (Huq : 0 <= u * q) by pos.
  assert (B7 : (u * q) * 1 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_ge_1]).
  assert (B9 : x0 * U ^ 12 <= x0 * U ^ 14) by (apply mul_le; [exact X00 | apply Upow_mono; lia]).
  eapply Rle_trans; [exact Herr | ].
  simpl pow in *.
  lra.
Qed.

Section Dim1.
Variables (s v d ed ea a00 t0 t1 : R).
Variables (det adj00 : R).

Definition d1_r0 : R := rise t0 t1.
Definition d1_re : R := rerr1 ea d1_r0.
Definition d1_w0 : R := w1 a00 d1_r0.
Definition d1_e0 : R := e1 a00 d1_r0 d1_re.
Definition d1_q : R := q1 d1_w0.
Definition d1_qe : R := eq1 d1_w0 d1_e0.
Definition margin1 : R := mval s d v d1_q.
Definition bound1 : R := bound s d ed v d1_q d1_qe.

Definition no_underflow1 : Prop :=
  normal0 (a00 * d1_r0) /\ normal0 (adjerr ea * rsum1 d1_r0) /\ normal0 (cg1 * size1 a00 d1_r0) /\
  no_underflow_cone s d ed v d1_q d1_qe.

Definition exact_w10 : R := adj00 * (t1 - t0).
Definition exact_margin1 : R := s * s * (det * det) - v * v * (exact_w10 * exact_w10).

Theorem apex_margin1_sound :
  F s -> F v -> F d -> F ed -> F ea -> F a00 -> F t0 -> F t1 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed -> Rabs (a00 - adj00) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow1 ->
  Rabs (margin1 - exact_margin1) <= bound1.
Proof.
  intros Fs Fv Fd Fed Fea F00 Ft0 Ft1 Hed Hea Hdet H00 Hsm Hsb Hvm Hvb [N1 [N2 [N3 Nc]]].
  assert (Hu := u_pos).
  assert (Fr0 : F d1_r0) by apply rnd_F.
  assert (Hr0 := rise_error t0 t1 Ft0 Ft1); fold d1_r0 in Hr0.
  assert (Ers : rsum1 d1_r0 = Rabs d1_r0).
  { unfold rsum1; rewrite Rplus_0_l; apply rnd_exact, generic_format_abs; exact Fr0. }
  assert (Hrs : Rabs d1_r0 <= U * rsum1 d1_r0) by (rewrite Ers; generalize (Rabs_pos d1_r0); nra).
  assert (Hrs0 : 0 <= rsum1 d1_r0) by (rewrite Ers; apply Rabs_pos).
  destruct (rerr_covers ea (rsum1 d1_r0) (Rabs d1_r0) Fea Hea (Rabs_pos _) Hrs Hrs0
              (rel_normal0 _ N2)) as [Hre Hre0].
  change (rnd (adjerr ea * rsum1 d1_r0)) with d1_re in Hre, Hre0.
  assert (Fre : F d1_re) by apply rnd_F.
  assert (W0 := row1 a00 d1_r0 (t1 - t0) adj00 ea d1_re F00 Fr0 Fre Hea Hre0 H00 Hr0 Hre
                  (rel_normal0 _ N1) (rel_normal0 _ N3)).
  fold d1_w0 d1_e0 exact_w10 in W0.
  assert (He0 : 0 <= d1_e0).
  { unfold d1_e0, e1; apply rnd_nonneg.
    assert (0 <= rnd (cg1 * size1 a00 d1_r0)); [ | lra].
    apply rnd_nonneg, Rmult_le_pos; [generalize cg1_ge; lra | ].
    unfold size1; apply rnd_nonneg; pos. }
  assert (Fw0 : F d1_w0) by apply rnd_F. assert (Fe0 : F d1_e0) by apply rnd_F.
  destruct (q1_sound d1_w0 exact_w10 d1_e0 Fw0 Fe0 He0 W0
              ) as [HQ [Hq Hqe]].
  fold d1_q d1_qe in HQ, Hq, Hqe.
  exact (cone_sound s d ed v d1_q d1_qe det (exact_w10 * exact_w10)
           Fs Fd Fed Fv (rnd_F _) (rnd_F _) Hed Hq Hqe Hdet HQ Hsm Hvm Hvb Hsb Nc).
Qed.

Theorem apex_margin1_sign :
  F s -> F v -> F d -> F ed -> F ea -> F a00 -> F t0 -> F t1 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed -> Rabs (a00 - adj00) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow1 ->
  (margin1 > bound1 -> exact_margin1 > 0) /\ (- margin1 > bound1 -> exact_margin1 < 0).
Proof.
  intros. assert (Hs : Rabs (margin1 - exact_margin1) <= bound1) by (apply apex_margin1_sound; assumption).
  apply Rabs_le_inv in Hs; split; intros; lra.
Qed.

End Dim1.

(* ---------------------------------------------------------------------------------- *)
(* Dimension 3. *)

Definition rsum3 (r0 r1 r2 : R) : R := rnd (rnd (rnd (0 + Rabs r0) + Rabs r1) + Rabs r2).
Definition rerr3 (ea r0 r1 r2 : R) : R := rnd (adjerr ea * rsum3 r0 r1 r2).
(* w = adj_[i][0] * r[0]; w += adj_[i][1] * r[1]; w += adj_[i][2] * r[2]; size alike *)
Definition w3 (a0 a1 a2 r0 r1 r2 : R) : R :=
  rnd (rnd (rnd (a0 * r0) + rnd (a1 * r1)) + rnd (a2 * r2)).
Definition size3 (a0 a1 a2 r0 r1 r2 : R) : R :=
  rnd (rnd (rnd (Rabs a0 * Rabs r0) + rnd (Rabs a1 * Rabs r1)) + rnd (Rabs a2 * Rabs r2)).
Definition cg3 : R := rnd (rnd (kGamma3 + u) * rnd (1 + kGamma3)).
Definition e3 (a0 a1 a2 r0 r1 r2 re : R) : R := rnd (rnd (cg3 * size3 a0 a1 a2 r0 r1 r2) + re).
Definition q3 (w0 w1 w2 : R) : R :=
  rnd (rnd (rnd (0 + rnd (w0 * w0)) + rnd (w1 * w1)) + rnd (w2 * w2)).
Definition spread3 (w0 w1 w2 e0 e1 e2 : R) : R :=
  rnd (rnd (rnd (0 + rnd (e0 * h w0 e0)) + rnd (e1 * h w1 e1)) + rnd (e2 * h w2 e2)).
Definition eq3 (w0 w1 w2 e0 e1 e2 : R) : R :=
  rnd (rnd (kGamma3 * q3 w0 w1 w2) + spread3 w0 w1 w2 e0 e1 e2).

Lemma cg3_ge : 4 * u <= cg3.
Proof.
  assert (Hu := u_pos).
  unfold cg3.
  assert (A : 4 * u <= rnd (kGamma3 + u)) by (apply rnd_ge_F; [exact F_4u | unfold kGamma3; lra]).
  eapply Rle_trans; [exact A | ].
  apply rnd_mul_ge; [apply rnd_F | lra | apply rnd_ge_1; unfold kGamma3; lra].
Qed.

(* A sum of three non-negative doubles, rounded twice (left to right). *)
Lemma sum3_lower (x0 x1 x2 : R) :
  F x0 -> F x1 -> F x2 -> 0 <= x0 -> 0 <= x1 -> 0 <= x2 ->
  x0 + x1 + x2 <= U * U * rnd (rnd (x0 + x1) + x2) /\ rnd (x0 + x1) <= U * rnd (rnd (x0 + x1) + x2)
  /\ 0 <= rnd (x0 + x1).
Proof.
  intros F0 F1 F2 H0 H1 H2.
  assert (Hu := u_pos).
  assert (A : x0 + x1 <= U * rnd (x0 + x1)) by (apply rnd_sum_lower; [exact F0 | exact F1 | lra]).
  assert (Ht : 0 <= rnd (x0 + x1)) by (apply rnd_nonneg; lra).
  assert (B : rnd (x0 + x1) + x2 <= U * rnd (rnd (x0 + x1) + x2))
    by (apply rnd_sum_lower; [apply rnd_F | exact F2 | lra]).
  assert (C : U * (rnd (x0 + x1) + x2) <= U * (U * rnd (rnd (x0 + x1) + x2))) by (apply mul_le; [lra | exact B]).
  assert (D : 0 <= u * x2) by pos.
  split; [lra | split; [lra | exact Ht]].
Qed.

Lemma row3 (a0 a1 a2 r0 r1 r2 P0 P1 P2 A0 A1 A2 ea re : R) :
  F a0 -> F a1 -> F a2 -> F r0 -> F r1 -> F r2 -> F re -> 0 <= ea -> 0 <= re ->
  Rabs (a0 - A0) <= ea -> Rabs (a1 - A1) <= ea -> Rabs (a2 - A2) <= ea ->
  Rabs (r0 - P0) <= u * Rabs r0 -> Rabs (r1 - P1) <= u * Rabs r1 -> Rabs (r2 - P2) <= u * Rabs r2 ->
  ea * (Rabs r0 + Rabs r1 + Rabs r2) <= U * U * U * re ->
  rel (a0 * r0) -> rel (a1 * r1) -> rel (a2 * r2) -> rel (cg3 * size3 a0 a1 a2 r0 r1 r2) ->
  Rabs (w3 a0 a1 a2 r0 r1 r2 - (A0 * P0 + A1 * P1 + A2 * P2)) <= U ^ 5 * e3 a0 a1 a2 r0 r1 r2 re.
Proof.
  intros Fa0 Fa1 Fa2 Fr0 Fr1 Fr2 Fre Hea Hre H0 H1 H2 Hr0 Hr1 Hr2 Hrs E0 E1 E2 Ec.
  assert (Hu := u_pos).
  assert (Hc := cg3_ge).
  unfold e3, w3, size3 in *.
  rewrite <- !Rabs_mult, !rnd_abs' in *.
  set (p0 := rnd (a0 * r0)) in *. set (p1 := rnd (a1 * r1)) in *. set (p2 := rnd (a2 * r2)) in *.
  assert (Fp0 : F p0) by apply rnd_F. assert (Fp1 : F p1) by apply rnd_F. assert (Fp2 : F p2) by apply rnd_F.
  set (t := rnd (p0 + p1)).
  assert (Et := rnd_sum_error p0 p1 Fp0 Fp1); fold t in Et.
  set (w := rnd (t + p2)).
  assert (Ew := rnd_sum_error t p2 (rnd_F _) Fp2); fold w in Ew.
  destruct (sum3_lower (Rabs p0) (Rabs p1) (Rabs p2)) as [Hsz [Hst Hst0]];
    try (apply generic_format_abs; assumption); try apply Rabs_pos.
  set (st := rnd (Rabs p0 + Rabs p1)) in *.
  set (sz := rnd (st + Rabs p2)) in *.
  assert (Hts : Rabs t <= st).
  { unfold t, st; rewrite <- rnd_abs'; apply rnd_monotone; apply Rabs_triang. }
  assert (Hws : Rabs w <= sz).
  { unfold w, sz; rewrite <- rnd_abs'; apply rnd_monotone.
    eapply Rle_trans; [apply Rabs_triang | lra]. }
  assert (Ha0 := rel_abs _ E0); fold p0 in Ha0.
  assert (Ha1 := rel_abs _ E1); fold p1 in Ha1.
  assert (Ha2 := rel_abs _ E2); fold p2 in Ha2.
  unfold rel in E0, E1, E2; fold p0 in E0; fold p1 in E1; fold p2 in E2.
  assert (X0 := exact_term a0 r0 A0 P0 ea H0 Hr0).
  assert (X1 := exact_term a1 r1 A1 P1 ea H1 Hr1).
  assert (X2 := exact_term a2 r2 A2 P2 ea H2 Hr2).
  assert (Herr : Rabs (w - (A0 * P0 + A1 * P1 + A2 * P2))
                 <= u * sz + u * st + u * (Rabs p0 + Rabs p1 + Rabs p2)
                    + U * (ea * (Rabs r0 + Rabs r1 + Rabs r2))
                    + u * (Rabs (a0 * r0) + Rabs (a1 * r1) + Rabs (a2 * r2))).
  { replace (w - (A0 * P0 + A1 * P1 + A2 * P2))
      with ((w - (t + p2)) + (t - (p0 + p1)) + ((p0 - a0 * r0) + (p1 - a1 * r1) + (p2 - a2 * r2))
            + ((a0 * r0 - A0 * P0) + (a1 * r1 - A1 * P1) + (a2 * r2 - A2 * P2)))
      by ring.
    eapply Rle_trans; [apply triang4 | ].
    assert (T1 := triang3 (p0 - a0 * r0) (p1 - a1 * r1) (p2 - a2 * r2)).
    assert (T2 := triang3 (a0 * r0 - A0 * P0) (a1 * r1 - A1 * P1) (a2 * r2 - A2 * P2)).
    assert (u * Rabs w <= u * sz) by (apply mul_le; assumption).
    assert (u * Rabs t <= u * st) by (apply mul_le; assumption).
    lra. }
  assert (Hsz0 : 0 <= sz) by (generalize (Rabs_pos w); lra).
  assert (Ecs : cg3 * sz <= U * rnd (cg3 * sz)) by (apply rel_up; [pos | exact Ec]).
  set (cs := rnd (cg3 * sz)) in *.
  assert (Hcs0 : 0 <= cs) by (unfold cs; apply rnd_nonneg; pos).
  assert (Ee : cs + re <= U * rnd (cs + re)) by (apply rnd_sum_lower; [apply rnd_F | exact Fre | lra]).
  set (e := rnd (cs + re)) in *.
  assert (Hst' : u * st <= u * (U * sz)) by (apply mul_le; [exact Hu | exact Hst]).
  assert (B1 : u * (Rabs p0 + Rabs p1 + Rabs p2) <= u * (U * U * sz)) by (apply mul_le; assumption).
  assert (B2 : U * (ea * (Rabs r0 + Rabs r1 + Rabs r2)) <= U * (U * U * U * re)) by (apply mul_le; [lra | exact Hrs]).
  assert (B3' : U * (Rabs p0 + Rabs p1 + Rabs p2) <= U * (U * U * sz)) by (apply mul_le; [lra | exact Hsz]).
  assert (B3 : u * (Rabs (a0 * r0) + Rabs (a1 * r1) + Rabs (a2 * r2)) <= u * (U * (U * U * sz)))
    by (apply mul_le; [exact Hu | lra]).
  assert (B4 : U ^ 4 * (cs + re) <= U ^ 4 * (U * e)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 3 * (cg3 * sz) <= U ^ 3 * (U * cs)) by (apply mul_le; [apply pow_le; lra | exact Ecs]).
  assert (B6 : U ^ 3 * (4 * u * sz) <= U ^ 3 * (cg3 * sz))
    by (apply mul_le; [apply pow_le; lra | apply Rmult_le_compat_r; assumption]).
  assert (Hus : 0 <= u * sz) by pos.
  assert (B7 : (u * sz) * 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_ge_1]).
  assert (B8 : (u * sz) * U ^ 1 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_mono; lia]).
  assert (B9 : (u * sz) * U ^ 2 <= (u * sz) * U ^ 3) by (apply mul_le; [exact Hus | apply Upow_mono; lia]).
  eapply Rle_trans; [exact Herr | ].
  simpl pow in *.
  lra.
Qed.

Lemma q3_sound (w0 w1 w2 W0 W1 W2 e0 e1 e2 : R) :
  F w0 -> F w1 -> F w2 -> F e0 -> F e1 -> F e2 -> 0 <= e0 -> 0 <= e1 -> 0 <= e2 ->
  Rabs (w0 - W0) <= U ^ 5 * e0 -> Rabs (w1 - W1) <= U ^ 5 * e1 -> Rabs (w2 - W2) <= U ^ 5 * e2 ->
  Rabs (q3 w0 w1 w2 - (W0 * W0 + W1 * W1 + W2 * W2)) <= U ^ 15 * eq3 w0 w1 w2 e0 e1 e2 + 6 * kUnderflow /\
  0 <= q3 w0 w1 w2 /\ 0 <= eq3 w0 w1 w2 e0 e1 e2.
Proof.
  intros Fw0 Fw1 Fw2 Fe0 Fe1 Fe2 He0 He1 He2 H0 H1 H2.
  assert (S0 := rnd_error (w0 * w0)). assert (S1 := rnd_error (w1 * w1)). assert (S2 := rnd_error (w2 * w2)).
  assert (Hu := u_pos).
  assert (K1 : 1 <= U ^ 5) by apply Upow_ge_1.
  assert (D0 := sq_diff_K w0 W0 e0 (U ^ 5) K1 He0 H0).
  assert (D1 := sq_diff_K w1 W1 e1 (U ^ 5) K1 He1 H1).
  assert (D2 := sq_diff_K w2 W2 e2 (U ^ 5) K1 He2 H2).
  destruct (spread_term w0 e0 Fw0 Fe0 He0) as [X0 X00].
  destruct (spread_term w1 e1 Fw1 Fe1 He1) as [X1 X10].
  destruct (spread_term w2 e2 Fw2 Fe2 He2) as [X2 X20].
  unfold eq3, spread3, q3 in *; rewrite !rnd_0_plus in *.
  set (x0 := rnd (e0 * h w0 e0)) in *. set (x1 := rnd (e1 * h w1 e1)) in *.
  set (x2 := rnd (e2 * h w2 e2)) in *.
  destruct (sum3_lower x0 x1 x2 (rnd_F _) (rnd_F _) (rnd_F _) X00 X10 X20) as [Esp [_ _]].
  set (sp := rnd (rnd (x0 + x1) + x2)) in *.
  assert (Hsp0 : 0 <= sp) by (unfold sp; apply rnd_nonneg; apply Rplus_le_le_0_compat; [apply rnd_nonneg | ]; lra).
  assert (Hs0 : 0 <= rnd (w0 * w0)) by (apply rnd_nonneg; pos).
  assert (Hs1 : 0 <= rnd (w1 * w1)) by (apply rnd_nonneg; pos).
  assert (Hs2 : 0 <= rnd (w2 * w2)) by (apply rnd_nonneg; pos).
  rewrite (Rabs_pos_eq (rnd (w0 * w0))) in S0 by exact Hs0.
  rewrite (Rabs_pos_eq (rnd (w1 * w1))) in S1 by exact Hs1.
  rewrite (Rabs_pos_eq (rnd (w2 * w2))) in S2 by exact Hs2.
  set (s0 := rnd (w0 * w0)) in *. set (s1 := rnd (w1 * w1)) in *. set (s2 := rnd (w2 * w2)) in *.
  destruct (sum3_lower s0 s1 s2 (rnd_F _) (rnd_F _) (rnd_F _) Hs0 Hs1 Hs2) as [Hq [Htq Ht0]].
  set (t := rnd (s0 + s1)) in *.
  set (q := rnd (t + s2)) in *.
  assert (Et := rnd_sum_error s0 s1 (rnd_F _) (rnd_F _)); fold t in Et.
  assert (Eq := rnd_sum_error t s2 (rnd_F _) (rnd_F _)); fold q in Eq.
  assert (Hq0 : 0 <= q) by (unfold q; apply rnd_nonneg; lra).
  rewrite (Rabs_pos_eq q) in Eq by exact Hq0.
  rewrite (Rabs_pos_eq t) in Et by exact Ht0.
  assert (Herr : Rabs (q - (W0 * W0 + W1 * W1 + W2 * W2))
                 <= u * q + u * t + u * (s0 + s1 + s2)
                    + U ^ 5 * U ^ 5 * (e0 * (2 * Rabs w0 + e0))
                    + U ^ 5 * U ^ 5 * (e1 * (2 * Rabs w1 + e1))
                    + U ^ 5 * U ^ 5 * (e2 * (2 * Rabs w2 + e2)) + 3 * (kUnderflow / 2)).
  { replace (q - (W0 * W0 + W1 * W1 + W2 * W2))
      with ((q - (t + s2)) + (t - (s0 + s1)) + ((s0 - w0 * w0) + (s1 - w1 * w1) + (s2 - w2 * w2))
            + ((w0 * w0 - W0 * W0) + (w1 * w1 - W1 * W1) + (w2 * w2 - W2 * W2)))
      by ring.
    eapply Rle_trans; [apply triang4 | ].
    assert (T3 := triang3 (s0 - w0 * w0) (s1 - w1 * w1) (s2 - w2 * w2)).
    assert (T4 := triang3 (w0 * w0 - W0 * W0) (w1 * w1 - W1 * W1) (w2 * w2 - W2 * W2)).
    lra. }
  unfold kGamma3 in *.
  assert (Eg : 4 * u * q <= U * rnd (4 * u * q) + kUnderflow / 2) by (apply rnd_lower; pos).
  set (gq := rnd (4 * u * q)) in *.
  assert (Hgq0 : 0 <= gq) by (unfold gq; apply rnd_nonneg; pos).
  assert (Ee : gq + sp <= U * rnd (gq + sp)) by (apply rnd_sum_lower; [apply rnd_F | apply rnd_F | lra]).
  set (qe := rnd (gq + sp)) in *.
  assert (Hqe0 : 0 <= qe) by (unfold qe; apply rnd_nonneg; lra).
  split; [ | split; [exact Hq0 | exact Hqe0]].
  assert (K10 : 0 <= U ^ 5 * U ^ 5) by (apply Rmult_le_pos; apply pow_le; lra).
  assert (B0 : U ^ 5 * U ^ 5 * (e0 * (2 * Rabs w0 + e0)) <= U ^ 5 * U ^ 5 * (U * U * x0 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B1 : U ^ 5 * U ^ 5 * (e1 * (2 * Rabs w1 + e1)) <= U ^ 5 * U ^ 5 * (U * U * x1 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B2 : U ^ 5 * U ^ 5 * (e2 * (2 * Rabs w2 + e2)) <= U ^ 5 * U ^ 5 * (U * U * x2 + U * (kUnderflow / 2)))
    by (apply mul_le; assumption).
  assert (B3 : U ^ 12 * (x0 + x1 + x2) <= U ^ 12 * (U * U * sp)) by (apply mul_le; [apply pow_le; lra | exact Esp]).
  assert (B4 : U ^ 14 * (gq + sp) <= U ^ 14 * (U * qe)) by (apply mul_le; [apply pow_le; lra | exact Ee]).
  assert (B5 : U ^ 13 * (4 * u * q) <= U ^ 13 * (U * gq + kUnderflow / 2)) by (apply mul_le; [apply pow_le; lra | exact Eg]).
  assert (Heta0 : 0 <= kUnderflow) by (generalize eta_pos; lra).
  assert (Heta11 : U ^ 11 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (Heta13 : U ^ 13 * kUnderflow <= 2 * kUnderflow)
    by (apply Rmult_le_compat_r; [exact Heta0 | apply Upow_le_2; lia]).
  assert (B6 : u * t <= u * (U * q)) by (apply mul_le; [lra | exact Htq]).
  assert (B6' : u * (s0 + s1 + s2) <= u * (U * U * q)) by (apply mul_le; [lra | exact Hq]).
  assert (Huq : 0 <= u * q) by pos.
  assert (B7 : (u * q) * 1 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_ge_1]).
  assert (B8 : (u * q) * U ^ 1 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_mono; lia]).
  assert (B9 : (u * q) * U ^ 2 <= (u * q) * U ^ 13) by (apply mul_le; [exact Huq | apply Upow_mono; lia]).
  eapply Rle_trans; [exact Herr | ].
  simpl pow in *.
  lra.
Qed.

Lemma rerr_covers3 (ea rs X : R) :
  F ea -> 0 <= ea -> 0 <= X -> X <= U * U * rs -> 0 <= rs -> rel (adjerr ea * rs) ->
  ea * X <= U * U * U * rnd (adjerr ea * rs) /\ 0 <= rnd (adjerr ea * rs).
Proof.
  intros Fea Hea HX HXr Hrs E.
  assert (Hu := u_pos).
  assert (Ha := adjerr_ge ea Fea Hea).
  assert (Hr : adjerr ea * rs <= U * rnd (adjerr ea * rs)) by (apply rel_up; [pos | exact E]).
  assert (A : ea * X <= ea * (U * U * rs)) by (apply mul_le; assumption).
  assert (B : ea * rs <= adjerr ea * rs) by (apply Rmult_le_compat_r; assumption).
  assert (C : U * U * (adjerr ea * rs) <= U * U * (U * rnd (adjerr ea * rs))) by (apply mul_le; [pos | exact Hr]).
  assert (D : U * U * (ea * rs) <= U * U * (adjerr ea * rs)) by (apply mul_le; [pos | exact B]).
  split; [lra | apply rnd_nonneg; pos].
Qed.

Section Dim3.
Variables (s v d ed ea a00 a01 a02 a10 a11 a12 a20 a21 a22 t0 t1 t2 t3 : R).
Variables (det adj00 adj01 adj02 adj10 adj11 adj12 adj20 adj21 adj22 : R).

Definition d3_r0 : R := rise t0 t1.
Definition d3_r1 : R := rise t0 t2.
Definition d3_r2 : R := rise t0 t3.
Definition d3_re : R := rerr3 ea d3_r0 d3_r1 d3_r2.
Definition d3_w0 : R := w3 a00 a01 a02 d3_r0 d3_r1 d3_r2.
Definition d3_w1 : R := w3 a10 a11 a12 d3_r0 d3_r1 d3_r2.
Definition d3_w2 : R := w3 a20 a21 a22 d3_r0 d3_r1 d3_r2.
Definition d3_e0 : R := e3 a00 a01 a02 d3_r0 d3_r1 d3_r2 d3_re.
Definition d3_e1 : R := e3 a10 a11 a12 d3_r0 d3_r1 d3_r2 d3_re.
Definition d3_e2 : R := e3 a20 a21 a22 d3_r0 d3_r1 d3_r2 d3_re.
Definition d3_q : R := q3 d3_w0 d3_w1 d3_w2.
Definition d3_qe : R := eq3 d3_w0 d3_w1 d3_w2 d3_e0 d3_e1 d3_e2.
Definition margin3 : R := mval s d v d3_q.
Definition bound3 : R := bound s d ed v d3_q d3_qe.

Definition no_underflow3 : Prop :=
  normal0 (a00 * d3_r0) /\ normal0 (a01 * d3_r1) /\ normal0 (a02 * d3_r2) /\
  normal0 (a10 * d3_r0) /\ normal0 (a11 * d3_r1) /\ normal0 (a12 * d3_r2) /\
  normal0 (a20 * d3_r0) /\ normal0 (a21 * d3_r1) /\ normal0 (a22 * d3_r2) /\
  normal0 (adjerr ea * rsum3 d3_r0 d3_r1 d3_r2) /\
  normal0 (cg3 * size3 a00 a01 a02 d3_r0 d3_r1 d3_r2) /\
  normal0 (cg3 * size3 a10 a11 a12 d3_r0 d3_r1 d3_r2) /\
  normal0 (cg3 * size3 a20 a21 a22 d3_r0 d3_r1 d3_r2) /\
  no_underflow_cone s d ed v d3_q d3_qe.

Definition exact_w30 : R := adj00 * (t1 - t0) + adj01 * (t2 - t0) + adj02 * (t3 - t0).
Definition exact_w31 : R := adj10 * (t1 - t0) + adj11 * (t2 - t0) + adj12 * (t3 - t0).
Definition exact_w32 : R := adj20 * (t1 - t0) + adj21 * (t2 - t0) + adj22 * (t3 - t0).
Definition exact_margin3 : R :=
  s * s * (det * det) - v * v * (exact_w30 * exact_w30 + exact_w31 * exact_w31 + exact_w32 * exact_w32).

Lemma e3_nonneg (a0 a1 a2 re : R) : 0 <= re -> 0 <= e3 a0 a1 a2 d3_r0 d3_r1 d3_r2 re.
Proof.
  intros Hre; unfold e3; apply rnd_nonneg.
  assert (0 <= rnd (cg3 * size3 a0 a1 a2 d3_r0 d3_r1 d3_r2)); [ | lra].
  apply rnd_nonneg, Rmult_le_pos; [generalize cg3_ge u_pos; lra | ].
  unfold size3; apply rnd_nonneg; apply Rplus_le_le_0_compat; apply rnd_nonneg; [ | pos].
  apply Rplus_le_le_0_compat; apply rnd_nonneg; pos.
Qed.

Theorem apex_margin3_sound :
  F s -> F v -> F d -> F ed -> F ea ->
  F a00 -> F a01 -> F a02 -> F a10 -> F a11 -> F a12 -> F a20 -> F a21 -> F a22 ->
  F t0 -> F t1 -> F t2 -> F t3 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed ->
  Rabs (a00 - adj00) <= ea -> Rabs (a01 - adj01) <= ea -> Rabs (a02 - adj02) <= ea ->
  Rabs (a10 - adj10) <= ea -> Rabs (a11 - adj11) <= ea -> Rabs (a12 - adj12) <= ea ->
  Rabs (a20 - adj20) <= ea -> Rabs (a21 - adj21) <= ea -> Rabs (a22 - adj22) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow3 ->
  Rabs (margin3 - exact_margin3) <= bound3.
Proof.
  intros Fs Fv Fd Fed Fea F00 F01 F02 F10 F11 F12 F20 F21 F22 Ft0 Ft1 Ft2 Ft3 Hed Hea Hdet
    H00 H01 H02 H10 H11 H12 H20 H21 H22 Hsm Hsb Hvm Hvb
    [N00 [N01 [N02 [N10 [N11 [N12 [N20 [N21 [N22 [Nr [Nc0 [Nc1 [Nc2 Nc]]]]]]]]]]]]].
  assert (Hu := u_pos).
  assert (Fr0 : F d3_r0) by apply rnd_F. assert (Fr1 : F d3_r1) by apply rnd_F.
  assert (Fr2 : F d3_r2) by apply rnd_F.
  assert (Hr0 := rise_error t0 t1 Ft0 Ft1); fold d3_r0 in Hr0.
  assert (Hr1 := rise_error t0 t2 Ft0 Ft2); fold d3_r1 in Hr1.
  assert (Hr2 := rise_error t0 t3 Ft0 Ft3); fold d3_r2 in Hr2.
  assert (Ers : rsum3 d3_r0 d3_r1 d3_r2 = rnd (rnd (Rabs d3_r0 + Rabs d3_r1) + Rabs d3_r2)).
  { unfold rsum3; rewrite Rplus_0_l, (rnd_exact (Rabs d3_r0)) by (apply generic_format_abs; exact Fr0).
    reflexivity. }
  destruct (sum3_lower (Rabs d3_r0) (Rabs d3_r1) (Rabs d3_r2)) as [Hrs [_ Hst0]];
    try (apply generic_format_abs; assumption); try apply Rabs_pos.
  rewrite <- Ers in Hrs.
  assert (Hrs0 : 0 <= rsum3 d3_r0 d3_r1 d3_r2).
  { rewrite Ers; apply rnd_nonneg; apply Rplus_le_le_0_compat; [exact Hst0 | apply Rabs_pos]. }
  destruct (rerr_covers3 ea (rsum3 d3_r0 d3_r1 d3_r2) (Rabs d3_r0 + Rabs d3_r1 + Rabs d3_r2)
              Fea Hea ltac:(pos) Hrs Hrs0 (rel_normal0 _ Nr)) as [Hre Hre0].
  change (rnd (adjerr ea * rsum3 d3_r0 d3_r1 d3_r2)) with d3_re in Hre, Hre0.
  assert (Fre : F d3_re) by apply rnd_F.
  assert (W0 := row3 a00 a01 a02 d3_r0 d3_r1 d3_r2 (t1 - t0) (t2 - t0) (t3 - t0) adj00 adj01 adj02 ea d3_re
                  F00 F01 F02 Fr0 Fr1 Fr2 Fre Hea Hre0 H00 H01 H02 Hr0 Hr1 Hr2 Hre
                  (rel_normal0 _ N00) (rel_normal0 _ N01) (rel_normal0 _ N02) (rel_normal0 _ Nc0)).
  assert (W1 := row3 a10 a11 a12 d3_r0 d3_r1 d3_r2 (t1 - t0) (t2 - t0) (t3 - t0) adj10 adj11 adj12 ea d3_re
                  F10 F11 F12 Fr0 Fr1 Fr2 Fre Hea Hre0 H10 H11 H12 Hr0 Hr1 Hr2 Hre
                  (rel_normal0 _ N10) (rel_normal0 _ N11) (rel_normal0 _ N12) (rel_normal0 _ Nc1)).
  assert (W2 := row3 a20 a21 a22 d3_r0 d3_r1 d3_r2 (t1 - t0) (t2 - t0) (t3 - t0) adj20 adj21 adj22 ea d3_re
                  F20 F21 F22 Fr0 Fr1 Fr2 Fre Hea Hre0 H20 H21 H22 Hr0 Hr1 Hr2 Hre
                  (rel_normal0 _ N20) (rel_normal0 _ N21) (rel_normal0 _ N22) (rel_normal0 _ Nc2)).
  fold d3_w0 d3_e0 exact_w30 in W0. fold d3_w1 d3_e1 exact_w31 in W1. fold d3_w2 d3_e2 exact_w32 in W2.
  assert (He0 : 0 <= d3_e0) by (apply e3_nonneg; exact Hre0).
  assert (He1 : 0 <= d3_e1) by (apply e3_nonneg; exact Hre0).
  assert (He2 : 0 <= d3_e2) by (apply e3_nonneg; exact Hre0).
  destruct (q3_sound d3_w0 d3_w1 d3_w2 exact_w30 exact_w31 exact_w32 d3_e0 d3_e1 d3_e2
              (rnd_F _) (rnd_F _) (rnd_F _) (rnd_F _) (rnd_F _) (rnd_F _) He0 He1 He2 W0 W1 W2
              )
    as [HQ [Hq Hqe]].
  fold d3_q d3_qe in HQ, Hq, Hqe.
  exact (cone_sound s d ed v d3_q d3_qe det
           (exact_w30 * exact_w30 + exact_w31 * exact_w31 + exact_w32 * exact_w32)
           Fs Fd Fed Fv (rnd_F _) (rnd_F _) Hed Hq Hqe Hdet HQ Hsm Hvm Hvb Hsb Nc).
Qed.

Theorem apex_margin3_sign :
  F s -> F v -> F d -> F ed -> F ea ->
  F a00 -> F a01 -> F a02 -> F a10 -> F a11 -> F a12 -> F a20 -> F a21 -> F a22 ->
  F t0 -> F t1 -> F t2 -> F t3 -> 0 <= ed -> 0 <= ea ->
  Rabs (d - det) <= ed ->
  Rabs (a00 - adj00) <= ea -> Rabs (a01 - adj01) <= ea -> Rabs (a02 - adj02) <= ea ->
  Rabs (a10 - adj10) <= ea -> Rabs (a11 - adj11) <= ea -> Rabs (a12 - adj12) <= ea ->
  Rabs (a20 - adj20) <= ea -> Rabs (a21 - adj21) <= ea -> Rabs (a22 - adj22) <= ea ->
  bpow radix2 (-64) <= Rabs s -> Rabs s <= bpow radix2 64 ->
  bpow radix2 (-64) <= Rabs v -> Rabs v <= bpow radix2 64 ->
  no_underflow3 ->
  (margin3 > bound3 -> exact_margin3 > 0) /\ (- margin3 > bound3 -> exact_margin3 < 0).
Proof.
  intros. assert (Hs : Rabs (margin3 - exact_margin3) <= bound3) by (apply apex_margin3_sound; assumption).
  apply Rabs_le_inv in Hs; split; intros; lra.
Qed.

End Dim3.
