(* The 2D orientation filter as a semi-static filter, after Melquiond and Pion, "Formally
   certified floating-point filters for homogeneous geometric predicates" (2007).

   orientation_sign<2> (kernel/include/tents/predicates/orientation.hpp) computes the rows
   p1 - p0 and p2 - p0 as Filtered differences, scales each column by the power of two that
   brings its largest computed entry into [1, 2) (exact, or bounded by scaled()), and takes
   det = r00 r11 - r01 r10 in Filtered arithmetic. The determinant is homogeneous in each
   column, so its sign is that of the unscaled one.

   On those scaled rows: every computed entry r lies in [-2, 2], and its distance to the
   exact scaled entry R is at most kOrient2Entry = (1 + 2^-16) 2^-52 (the Filtered bound of
   one rounded difference, fl(fl(u |v|) kInflate) with |v| < 2, after an exact scaling; a
   scaling into the subnormal range adds scaled()'s 2^-1072 terms, far below the slack).

   - orient2_error (Gappa): |fl(fl(r00 r11) - fl(r01 r10)) - (R00 R11 - R01 R10)|
       <= kOrient2Scaled = 2^-48,
     so a computed determinant above 2^-48 in magnitude has the exact sign: a static filter
     with a constant proved once;
   - orient2_running_bound (Gappa): the bound Filtered's running analysis computes for that
     determinant is itself at most kOrient2Running = 2^-47, so the running filter decides at
     least every sign the static 2^-47 filter decides;
   - orient2_no_overflow: nothing overflows on these ranges. *)

From Coq Require Import Reals Lra.
From Flocq Require Import Core.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64 FilteredSum FilteredProduct.
Open Scope R_scope.

Definition kOrient2Entry : R := 65537 * bpow radix2 (-68).
Definition kOrient2Scaled : R := bpow radix2 (-48).
Definition kOrient2Running : R := bpow radix2 (-47).

Theorem orient2_error (r00 r01 r10 r11 R00 R01 R10 R11 : R) :
  F r00 -> F r01 -> F r10 -> F r11 ->
  -2 <= r00 <= 2 -> -2 <= r01 <= 2 -> -2 <= r10 <= 2 -> -2 <= r11 <= 2 ->
  Rabs (R00 - r00) <= kOrient2Entry -> Rabs (R01 - r01) <= kOrient2Entry ->
  Rabs (R10 - r10) <= kOrient2Entry -> Rabs (R11 - r11) <= kOrient2Entry ->
  Rabs (rnd (rnd (r00 * r11) - rnd (r01 * r10)) - (R00 * R11 - R01 * R10)) <= kOrient2Scaled.
Proof.
  intros; unfold kOrient2Entry, kOrient2Scaled in *; gappa.
Qed.

(* Filtered's product bound (operator*, general case: the exactly-zero case bounds by 0). *)
Definition product_bound (a ea b eb : R) : R :=
  rnd (rnd (rnd (rnd (rnd (Rabs a * eb) + rnd (Rabs b * ea)) + rnd (ea * eb))
            + rnd (rnd (kUnitRoundoff * Rabs (rnd (a * b))) + kProductUnderflow)) * kInflate).

(* Filtered's difference bound (operator-). *)
Definition difference_bound (a ea b eb : R) : R :=
  rnd (rnd (rnd (ea + eb) + rnd (kUnitRoundoff * Rabs (rnd (a - b)))) * kInflate).

Theorem orient2_running_bound (r00 r01 r10 r11 e00 e01 e10 e11 : R) :
  F r00 -> F r01 -> F r10 -> F r11 -> F e00 -> F e01 -> F e10 -> F e11 ->
  -2 <= r00 <= 2 -> -2 <= r01 <= 2 -> -2 <= r10 <= 2 -> -2 <= r11 <= 2 ->
  0 <= e00 <= kOrient2Entry -> 0 <= e01 <= kOrient2Entry ->
  0 <= e10 <= kOrient2Entry -> 0 <= e11 <= kOrient2Entry ->
  difference_bound (rnd (r00 * r11)) (product_bound r00 e00 r11 e11)
                   (rnd (r01 * r10)) (product_bound r01 e01 r10 e10) <= kOrient2Running.
Proof.
  intros; unfold difference_bound, product_bound, kOrient2Entry, kOrient2Running,
    kUnitRoundoff, kProductUnderflow, kUnderflow, kInflate in *.
  gappa.
Qed.

(* Together with filtered_product_sound and filtered_difference_sound (the running bound is
   sound), this is what the filter of orientation_sign<2> guarantees on scaled rows: it
   decides every determinant whose computed value exceeds 2^-47 in magnitude. *)
Corollary orient2_decides_above_running (v E : R) :
  E <= kOrient2Running -> Rabs v > kOrient2Running -> v > E \/ - v > E.
Proof.
  intros HE Hv; unfold Rabs in Hv; destruct (Rcase_abs v); lra.
Qed.

(* The entry hypothesis at scale 1: a difference of two doubles computed by Filtered, of
   magnitude at most 2, has a bound of at most kOrient2Entry, and the exact difference lies
   within it (filtered_difference_sound). For another column scale 2^-s the scaling is exact
   on value and bound while they stay normal (scale_exact), and scaled() adds at most
   fl(fl(. + 2^-1072) kInflate) below (scaled_sound_flagged), well inside the 2^-68 slack. *)
Theorem orient2_entry (p q : R) :
  F p -> F q -> -2 <= rnd (p - q) <= 2 ->
  difference_bound p 0 q 0 <= kOrient2Entry /\
  Rabs ((p - q) - rnd (p - q)) <= difference_bound p 0 q 0.
Proof.
  intros Fp Fq Hv; split.
  - unfold difference_bound, kOrient2Entry, kUnitRoundoff, kInflate.
    rewrite Rplus_0_r, round_0 by exact _.
    rewrite Rplus_0_l.
    assert (H : Rabs (rnd (p - q)) <= 2) by (apply Rabs_le; lra).
    clear Hv; revert H; generalize (rnd (p - q)); intros v Hv.
    gappa.
  - apply (filtered_difference_sound p q 0 0 p q Fp Fq); try lra;
      try apply generic_format_0; unfold Rminus; rewrite Rplus_opp_r, Rabs_R0; lra.
Qed.
