(* The 3D orientation filter as a semi-static filter (see Orient2.v for the setting).
   orientation_sign<3> takes det = m00 (m11 m22 - m12 m21) - m01 (m10 m22 - m12 m20)
   + m02 (m10 m21 - m11 m20) (linear_algebra.hpp, in that order of operations) on rows
   scaled column by column into [-2, 2], each entry within kOrient2Entry of the exact one.
   - orient3_error (Gappa): the computed determinant is within kOrient3Scaled = 2^-44 of
     the exact determinant of the exact scaled rows;
   - orient3_running_bound (Gappa): Filtered's running bound for it is at most
     kOrient3Running = 2^-43. *)

From Coq Require Import Reals Lra.
From Flocq Require Import Core.
From Gappa Require Import Gappa_tactic.
From TentsGappa Require Import Binary64 FilteredSum FilteredProduct Orient2.
Open Scope R_scope.

Definition kOrient3Scaled : R := bpow radix2 (-44).
Definition kOrient3Running : R := bpow radix2 (-43).

Definition det3 (a b c d e f g h i : R) : R :=
  rnd (rnd (rnd (a * rnd (rnd (e * i) - rnd (f * h))) - rnd (b * rnd (rnd (d * i) - rnd (f * g))))
       + rnd (c * rnd (rnd (d * h) - rnd (e * g)))).

Theorem orient3_error (a b c d e f g h i A B C D E F' G H I : R) :
  -2 <= a <= 2 -> -2 <= b <= 2 -> -2 <= c <= 2 -> -2 <= d <= 2 -> -2 <= e <= 2 ->
  -2 <= f <= 2 -> -2 <= g <= 2 -> -2 <= h <= 2 -> -2 <= i <= 2 ->
  Rabs (A - a) <= kOrient2Entry -> Rabs (B - b) <= kOrient2Entry ->
  Rabs (C - c) <= kOrient2Entry -> Rabs (D - d) <= kOrient2Entry ->
  Rabs (E - e) <= kOrient2Entry -> Rabs (F' - f) <= kOrient2Entry ->
  Rabs (G - g) <= kOrient2Entry -> Rabs (H - h) <= kOrient2Entry ->
  Rabs (I - i) <= kOrient2Entry ->
  Rabs (det3 a b c d e f g h i
        - (A * (E * I - F' * H) - B * (D * I - F' * G) + C * (D * H - E * G)))
    <= kOrient3Scaled.
Proof.
  intros; unfold det3, kOrient2Entry, kOrient3Scaled in *; gappa.
Qed.

Definition sum_bound (a ea b eb : R) : R :=
  rnd (rnd (rnd (ea + eb) + rnd (kUnitRoundoff * Rabs (rnd (a + b)))) * kInflate).

(* The running bounds of the 2x2 minors and of their products with the first row. *)
Definition minor_value (p q r s : R) : R := rnd (rnd (p * q) - rnd (r * s)).
Definition minor_bound (p ep q eq r er s es : R) : R :=
  difference_bound (rnd (p * q)) (product_bound p ep q eq) (rnd (r * s)) (product_bound r er s es).

Theorem orient3_running_bound (a b c d e f g h i ea eb ec ed ee ef eg eh ei : R) :
  -2 <= a <= 2 -> -2 <= b <= 2 -> -2 <= c <= 2 -> -2 <= d <= 2 -> -2 <= e <= 2 ->
  -2 <= f <= 2 -> -2 <= g <= 2 -> -2 <= h <= 2 -> -2 <= i <= 2 ->
  0 <= ea <= kOrient2Entry -> 0 <= eb <= kOrient2Entry -> 0 <= ec <= kOrient2Entry ->
  0 <= ed <= kOrient2Entry -> 0 <= ee <= kOrient2Entry -> 0 <= ef <= kOrient2Entry ->
  0 <= eg <= kOrient2Entry -> 0 <= eh <= kOrient2Entry -> 0 <= ei <= kOrient2Entry ->
  let m1 := minor_value e i f h in let b1 := minor_bound e ee i ei f ef h eh in
  let m2 := minor_value d i f g in let b2 := minor_bound d ed i ei f ef g eg in
  let m3 := minor_value d h e g in let b3 := minor_bound d ed h eh e ee g eg in
  let t1 := rnd (a * m1) in let u1 := product_bound a ea m1 b1 in
  let t2 := rnd (b * m2) in let u2 := product_bound b eb m2 b2 in
  let t3 := rnd (c * m3) in let u3 := product_bound c ec m3 b3 in
  sum_bound (rnd (t1 - t2)) (difference_bound t1 u1 t2 u2) t3 u3 <= kOrient3Running.
Proof.
  do 18 intro; cbv zeta.
  unfold minor_value, minor_bound,
    sum_bound, difference_bound, product_bound, kOrient2Entry, kOrient3Running,
    kUnitRoundoff, kProductUnderflow, kUnderflow, kInflate in *.
  gappa.
Qed.
