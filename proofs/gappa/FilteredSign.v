(* filtered.hpp, scaled() as one function and certain_sign_of_difference's comparison when
   the exponents are at most 1022 apart, composed from the proofs of the operations.

   C++ (ea >= eb, by = ea - eb <= 1022):
       certain_sign(a - scaled(b, power_of_two(-by)))
   Statements:
   - scaled_sound: |X 2^k - scaled_value x 2^k| <= scaled_bound x e 2^k, with scaled_value
     and scaled_bound the value and bound scaled() returns (its two tests included);
   - sign_of_difference_near: for Filtered a, b (doubles with non-negative double bounds
     around reals A, B) and 0 <= by, the answer of certain_sign on a - scaled(b, 2^-by),
     when it is given, is the sign of A - B 2^-by, that is (multiplying by 2^ea) the sign
     of A 2^ea - B 2^eb;
   - sign_of_difference_far: the same for by > 1022, where the shrunk side is
     scaled(Filtered(0, fl(fl(|b| + eb) kInflate)), 2^-1022). *)

From Coq Require Import Reals Lra Lia Psatz.
From Flocq Require Import Core.
From TentsGappa Require Import Binary64 FilteredSum FilteredScaled.
Open Scope R_scope.

Definition scaled_value (x f : R) : R := rnd (x * f).

Definition scaled_bound (x e f : R) : R :=
  let rv := rnd (x * f) in
  let re := rnd (e * f) in
  let flagged := orb (if Req_EM_T x 0 then false
                       else if Rle_dec (Rabs rv) kSmallestNormal then true else false)
                      (if Req_EM_T e 0 then false
                       else if Rle_dec re kSmallestNormal then true else false) in
  if flagged then rnd (rnd (re + kScaledUnderflow) * kInflate) else re.

Theorem scaled_sound (x e X : R) (k : Z) :
  F x -> F e -> 0 <= e -> Rabs (X - x) <= e ->
  Rabs (X * bpow radix2 k - scaled_value x (bpow radix2 k))
    <= scaled_bound x e (bpow radix2 k).
Proof.
  intros Fx Fe He HX.
  unfold scaled_value, scaled_bound.
  destruct (Req_EM_T x 0) as [Zx | Nx]; destruct (Req_EM_T e 0) as [Ze | Ne];
    repeat match goal with
           | |- context [Rle_dec ?a ?b] => destruct (Rle_dec a b)
           end; simpl;
    first [ apply scaled_sound_flagged; assumption
          | apply scaled_sound_unflagged; auto; intros [[A B] | [A B]]; auto; lra ].
Qed.

Theorem sign_of_difference_near (a ea b eb A B : R) (by_ : Z) :
  F a -> F ea -> F b -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb ->
  let f := bpow radix2 (- by_) in
  let bv := scaled_value b f in
  let be := scaled_bound b eb f in
  let v := rnd (a - bv) in
  let E := rnd (rnd (rnd (ea + be) + rnd (kUnitRoundoff * Rabs v)) * kInflate) in
  (v > E -> A - B * f > 0) /\ (- v > E -> A - B * f < 0) /\
  (v = 0 -> E = 0 -> A - B * f = 0).
Proof.
  intros Fa Fea Fb Feb Ha Hb HA HB f bv be v E.
  assert (S := scaled_sound b eb B (- by_) Fb Feb Hb HB); fold f bv be in S.
  assert (Fbv : F bv) by apply rnd_F.
  assert (Fbe : F be).
  { unfold be, scaled_bound; destruct (orb _ _); apply rnd_F. }
  assert (Nbe : 0 <= be) by (eapply Rle_trans; [apply Rabs_pos | exact S]).
  assert (D := filtered_difference_sound a bv ea be A (B * f) Fa Fbv Fea Fbe Ha Nbe HA S).
  fold v E in D.
  exact (certain_sign_sound _ _ _ D).
Qed.

(* The far case, by > 1022: the shrunk side is scaled(Filtered(0, m), 2^-1022) with
   m = fl(fl(|b| + eb) kInflate). *)
Lemma shrink_enclosure (b eb B : R) (by_ : Z) :
  F b -> F eb -> 0 <= eb -> Rabs (B - b) <= eb -> (1022 < by_)%Z ->
  Rabs (B * bpow radix2 (1022 - by_) - 0) <= rnd (rnd (Rabs b + eb) * kInflate).
Proof.
  intros Fb Feb Heb HB Hby.
  assert (Fa : F (Rabs b)) by (apply generic_format_abs; exact Fb).
  assert (Cm := error_term_covers (Rabs b) eb 0 Fa Feb (generic_format_0 _ _)
                  (Rabs_pos b) Heb (Rle_refl 0)).
  rewrite !Rplus_0_r, (rnd_exact (rnd (Rabs b + eb))) in Cm by apply rnd_F.
  rewrite Rminus_0_r, Rabs_mult, (Rabs_pos_eq (bpow _ _)) by apply bpow_ge_0.
  assert (bpow radix2 (1022 - by_) <= 1)
    by (replace 1 with (bpow radix2 0) by reflexivity; apply bpow_le; lia).
  assert (Rabs B <= Rabs b + eb).
  { replace B with ((B - b) + b) by ring. eapply Rle_trans; [apply Rabs_triang | lra]. }
  assert (0 <= Rabs B) by apply Rabs_pos.
  assert (0 <= bpow radix2 (1022 - by_)) by apply bpow_ge_0.
  nra.
Qed.

Theorem sign_of_difference_far (a ea b eb A B : R) (by_ : Z) :
  F a -> F ea -> F b -> F eb -> 0 <= ea -> 0 <= eb ->
  Rabs (A - a) <= ea -> Rabs (B - b) <= eb -> (1022 < by_)%Z ->
  let m := rnd (rnd (Rabs b + eb) * kInflate) in
  let f := bpow radix2 (-1022) in
  let bv := scaled_value 0 f in
  let be := scaled_bound 0 m f in
  let v := rnd (a - bv) in
  let E := rnd (rnd (rnd (ea + be) + rnd (kUnitRoundoff * Rabs v)) * kInflate) in
  (v > E -> A - B * bpow radix2 (- by_) > 0) /\ (- v > E -> A - B * bpow radix2 (- by_) < 0) /\
  (v = 0 -> E = 0 -> A - B * bpow radix2 (- by_) = 0).
Proof.
  intros Fa Fea Fb Feb Ha Hb HA HB Hby m f bv be v E.
  assert (En := shrink_enclosure b eb B by_ Fb Feb Hb HB Hby); fold m in En.
  assert (Fm : F m) by apply rnd_F.
  assert (Nm : 0 <= m) by (eapply Rle_trans; [apply Rabs_pos | exact En]).
  assert (S := scaled_sound 0 m _ (-1022) (generic_format_0 _ _) Fm Nm En); fold f bv be in S.
  replace (B * bpow radix2 (1022 - by_) * f) with (B * bpow radix2 (- by_)) in S
    by (unfold f; rewrite Rmult_assoc, <- bpow_plus; do 3 f_equal; lia).
  assert (Fbv : F bv) by apply rnd_F.
  assert (Fbe : F be) by (unfold be, scaled_bound; destruct (orb _ _); apply rnd_F).
  assert (Nbe : 0 <= be) by (eapply Rle_trans; [apply Rabs_pos | exact S]).
  assert (D := filtered_difference_sound a bv ea be A _ Fa Fbv Fea Fbe Ha Nbe HA S).
  fold v E in D.
  exact (certain_sign_sound _ _ _ D).
Qed.
