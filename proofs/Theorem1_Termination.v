(* Theorem1_Termination.v -- termination part of Theorem 1 of Ungor & Sheffer.

   Model.  A front on nV vertices 0..nV-1 is a function nat -> R with all
   times in [t0, T] (T = end of the slab).  A tent step picks a vertex i with
   tau(i) < T and raises it to t' <= T with t' >= tau(i) + eps (eps > 0 is the
   guaranteed progress of Lemma 1) or t' = T (the apex capped at the slab end).

   What is proved:
   - [run_length_bound]: for every natural N with T - t0 <= N * eps (for
     example N = ceil((T - t0) / eps)), every run of tent steps from a front
     in [t0, T] has at most nV * N steps;
   - [no_infinite_run]: there is no infinite sequence of tent steps (the
     procedure ends);
   - [run_length_bound_up]: the same bound with the explicit
     N = Z.to_nat (up ((T - t0) / eps)) (Coq's up x is the integer with
     x < up x <= x + 1, so this N is the ceiling, or the ceiling + 1 when
     (T - t0) / eps is an integer).
   Proof by a natural-number measure: for a vertex at time x < T, the number
   of k in 1..N with x < t0 + k eps; a step strictly decreases the sum of
   these over the vertices, which starts at <= nV * N. *)

Require Import Reals Lra Lia List Arith.
Import ListNotations.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Counting lemmas *)

Lemma filter_length_le {A} (f g : A -> bool) (l : list A) :
  (forall a, In a l -> g a = true -> f a = true) ->
  (length (filter g l) <= length (filter f l))%nat.
Proof.
  induction l as [|a l IH]; intro H; simpl; [lia|].
  assert (IH' := IH (fun x Hx => H x (or_intror Hx))).
  destruct (g a) eqn:Eg; destruct (f a) eqn:Ef; simpl; try lia.
  rewrite (H a (or_introl eq_refl) Eg) in Ef. discriminate.
Qed.

Lemma filter_length_lt {A} (f g : A -> bool) (l : list A) :
  (forall a, In a l -> g a = true -> f a = true) ->
  (exists a, In a l /\ f a = true /\ g a = false) ->
  (length (filter g l) < length (filter f l))%nat.
Proof.
  induction l as [|a l IH]; intros H [x [Hx [Hf Hg]]]; simpl in *; [contradiction|].
  assert (Hle := filter_length_le f g l (fun y Hy => H y (or_intror Hy))).
  destruct Hx as [E|Hx].
  - subst. rewrite Hf, Hg. simpl. lia.
  - assert (IH' := IH (fun y Hy => H y (or_intror Hy)) (ex_intro _ x (conj Hx (conj Hf Hg)))).
    destruct (g a) eqn:Eg; destruct (f a) eqn:Ef; simpl; try lia.
    rewrite (H a (or_introl eq_refl) Eg) in Ef. discriminate.
Qed.

Lemma filter_length_total {A} (f : A -> bool) (l : list A) :
  (length (filter f l) <= length l)%nat.
Proof. induction l as [|a l IH]; simpl; [lia|]. destruct (f a); simpl; lia. Qed.

Lemma sum_le_pointwise (f g : nat -> nat) (l : list nat) :
  (forall a, In a l -> (f a <= g a)%nat) ->
  (list_sum (map f l) <= list_sum (map g l))%nat.
Proof.
  induction l as [|a l IH]; intro H; simpl; [lia|].
  pose proof (H a (or_introl eq_refl)). pose proof (IH (fun x Hx => H x (or_intror Hx))). lia.
Qed.

Lemma sum_lt_pointwise (f g : nat -> nat) (l : list nat) :
  (forall a, In a l -> (f a <= g a)%nat) ->
  (exists a, In a l /\ (f a < g a)%nat) ->
  (list_sum (map f l) < list_sum (map g l))%nat.
Proof.
  induction l as [|a l IH]; intros H [x [Hx Hlt]]; simpl in *; [contradiction|].
  pose proof (H a (or_introl eq_refl)) as Ha.
  pose proof (sum_le_pointwise f g l (fun y Hy => H y (or_intror Hy))) as Hs.
  destruct Hx as [E|Hx].
  - subst. lia.
  - pose proof (IH (fun y Hy => H y (or_intror Hy)) (ex_intro _ x (conj Hx Hlt))). lia.
Qed.

Lemma sum_le_const (f : nat -> nat) (l : list nat) (c : nat) :
  (forall a, In a l -> (f a <= c)%nat) -> (list_sum (map f l) <= length l * c)%nat.
Proof.
  induction l as [|a l IH]; intro H; simpl; [lia|].
  pose proof (H a (or_introl eq_refl)). pose proof (IH (fun x Hx => H x (or_intror Hx))). lia.
Qed.

(* ------------------------------------------------------------------ *)
(** * The model *)

Section Termination.
  Variables (nV : nat) (t0 T eps : R) (N : nat).
  Hypothesis Heps : 0 < eps.
  Hypothesis HN : T - t0 <= INR N * eps.

  Definition front := nat -> R.

  Definition valid_front (tau : front) : Prop :=
    forall i, (i < nV)%nat -> t0 <= tau i <= T.

  Definition step (tau tau' : front) : Prop :=
    exists i t', (i < nV)%nat /\ tau i < T /\ t' <= T /\
                 (tau i + eps <= t' \/ t' = T) /\
                 (forall j, tau' j = if Nat.eqb j i then t' else tau j).

  (** run tau k : there is a run of k tent steps starting at tau *)
  Inductive run : front -> nat -> Prop :=
  | run_nil : forall tau, run tau 0
  | run_cons : forall tau tau' k, step tau tau' -> run tau' k -> run tau (S k).

  (** remaining budget of one vertex at time x *)
  Definition below (x : R) (k : nat) : bool :=
    if Rlt_dec x (t0 + INR k * eps) then true else false.

  Definition budget (x : R) : nat :=
    if Rlt_dec x T then length (filter (below x) (seq 1 N)) else 0.

  Definition measure (tau : front) : nat := list_sum (map (fun i => budget (tau i)) (seq 0 nV)).

  Lemma budget_le_N : forall x, (budget x <= N)%nat.
  Proof.
    intro x. unfold budget. destruct Rlt_dec; [|lia].
    rewrite <- (seq_length N 1) at 2. apply filter_length_total.
  Qed.

  Lemma measure_le : forall tau, (measure tau <= nV * N)%nat.
  Proof.
    intro tau. unfold measure.
    pose proof (sum_le_const (fun i => budget (tau i)) (seq 0 nV) N
                  (fun i _ => budget_le_N (tau i))).
    rewrite seq_length in H. exact H.
  Qed.

  (** the first k with x < t0 + k eps *)
  Lemma first_above :
    forall x, t0 <= x < T ->
      exists k, (1 <= k <= N)%nat /\ x < t0 + INR k * eps /\ t0 + INR k * eps <= x + eps.
  Proof.
    intros x [H1 H2].
    set (z := up ((x - t0) / eps)).
    destruct (archimed ((x - t0) / eps)) as [A1 A2]. fold z in A1, A2.
    assert (Hq0 : 0 <= (x - t0) / eps) by (unfold Rdiv; apply Rle_mult_inv_pos; lra).
    assert (Hz : (0 < z)%Z) by (apply lt_IZR; lra).
    exists (Z.to_nat z).
    assert (E : INR (Z.to_nat z) = IZR z).
    { rewrite INR_IZR_INZ, Z2Nat.id by lia. reflexivity. }
    rewrite E.
    assert (Hx1 : x - t0 < IZR z * eps).
    { apply (Rmult_lt_compat_r eps) in A1; [|exact Heps].
      unfold Rdiv in A1. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in A1 by lra. exact A1. }
    assert (Hx2 : IZR z * eps <= x - t0 + eps).
    { assert (IZR z <= (x - t0) / eps + 1) by lra.
      apply (Rmult_le_compat_r eps) in H; [|lra].
      rewrite Rmult_plus_distr_r, Rmult_1_l in H. unfold Rdiv in H.
      rewrite Rmult_assoc, Rinv_l, Rmult_1_r in H by lra. exact H. }
    split; [|split; lra].
    split; [lia|].
    (* t0 + (z - 1) eps <= x < T <= t0 + N eps, so z - 1 < N *)
    assert (Hlt : IZR z - 1 < INR N).
    { assert ((IZR z - 1) * eps < INR N * eps) by (rewrite Rmult_minus_distr_r; lra).
      apply (Rmult_lt_reg_r eps); [exact Heps|exact H]. }
    rewrite INR_IZR_INZ in Hlt. rewrite <- minus_IZR in Hlt. apply lt_IZR in Hlt. lia.
  Qed.

  Lemma budget_pos : forall x, t0 <= x < T -> (0 < budget x)%nat.
  Proof.
    intros x Hx. destruct (first_above x Hx) as [k [Hk [Hb _]]].
    unfold budget. destruct (Rlt_dec x T) as [_|h]; [|lra].
    assert (In k (filter (below x) (seq 1 N))).
    { apply filter_In. split; [apply in_seq; lia|]. unfold below. destruct Rlt_dec; [reflexivity|lra]. }
    destruct (filter (below x) (seq 1 N)); [contradiction|simpl; lia].
  Qed.

  Lemma budget_decreases :
    forall x x', t0 <= x < T -> x' <= T -> (x + eps <= x' \/ x' = T) ->
      (budget x' < budget x)%nat.
  Proof.
    intros x x' Hx Hx' Hstep.
    destruct (Rlt_dec x' T) as [Hlt|Hge].
    - destruct Hstep as [Hstep|E]; [|lra].
      unfold budget. destruct (Rlt_dec x' T) as [_|h]; [|lra].
      destruct (Rlt_dec x T) as [_|h]; [|lra].
      apply filter_length_lt.
      + intros k _. unfold below. destruct (Rlt_dec x' _); destruct (Rlt_dec x _); auto; lra.
      + destruct (first_above x Hx) as [k [Hk [Hb He]]]. exists k. split; [apply in_seq; lia|].
        unfold below. destruct (Rlt_dec x _); [|lra]. destruct (Rlt_dec x' _); [lra|]. auto.
    - unfold budget at 1. destruct (Rlt_dec x' T); [contradiction|]. apply budget_pos; exact Hx.
  Qed.

  Lemma step_measure :
    forall tau tau', valid_front tau -> step tau tau' ->
      valid_front tau' /\ (measure tau' < measure tau)%nat.
  Proof.
    intros tau tau' Hv [i [t' [Hi [HT [Ht' [Hstep Hup]]]]]].
    assert (Hvi := Hv i Hi).
    split.
    - intros j Hj. rewrite Hup. destruct (Nat.eqb j i); [|apply Hv, Hj].
      destruct Hstep; lra.
    - unfold measure. apply sum_lt_pointwise.
      + intros j _. rewrite Hup. destruct (Nat.eqb j i) eqn:E; [|lia].
        apply Nat.eqb_eq in E. subst j.
        pose proof (budget_decreases (tau i) t' (conj (proj1 Hvi) HT) Ht' Hstep). lia.
      + exists i. split; [apply in_seq; lia|]. rewrite Hup, Nat.eqb_refl.
        apply budget_decreases; auto. lra.
  Qed.

  Lemma run_le_measure : forall tau k, valid_front tau -> run tau k -> (k <= measure tau)%nat.
  Proof.
    intros tau k Hv Hr. induction Hr as [tau|tau tau' k Hs Hr IH]; [lia|].
    destruct (step_measure tau tau' Hv Hs) as [Hv' Hlt]. specialize (IH Hv'). lia.
  Qed.

  Theorem run_length_bound :
    forall tau k, valid_front tau -> run tau k -> (k <= nV * N)%nat.
  Proof.
    intros tau k Hv Hr. pose proof (run_le_measure tau k Hv Hr). pose proof (measure_le tau). lia.
  Qed.

  Theorem no_infinite_run :
    forall fronts : nat -> front, valid_front (fronts 0%nat) ->
      ~ (forall k, step (fronts k) (fronts (S k))).
  Proof.
    intros fronts Hv Hall.
    assert (Hvalid : forall k, valid_front (fronts k)).
    { intro k. induction k as [|k IH]; [exact Hv|].
      exact (proj1 (step_measure _ _ IH (Hall k))). }
    assert (Hrun : forall m j, run (fronts j) m).
    { intro m. induction m as [|m IH]; intro j; [constructor|].
      apply run_cons with (fronts (S j)); [apply Hall|apply IH]. }
    pose proof (run_length_bound (fronts 0%nat) (S (nV * N)) Hv (Hrun _ 0%nat)). lia.
  Qed.
End Termination.

(** the explicit bound with N = Z.to_nat (up ((T - t0) / eps)) *)
Theorem run_length_bound_up :
  forall nV t0 T eps tau k, 0 < eps -> t0 <= T ->
    valid_front nV t0 T tau ->
    run nV T eps tau k ->
    (k <= nV * Z.to_nat (up ((T - t0) / eps)))%nat.
Proof.
  intros nV t0 T eps tau k Heps HT Hv Hr.
  set (N := Z.to_nat (up ((T - t0) / eps))).
  destruct (archimed ((T - t0) / eps)) as [A1 _].
  assert (Hq0 : 0 <= (T - t0) / eps) by (unfold Rdiv; apply Rle_mult_inv_pos; lra).
  assert (Hz : (0 < up ((T - t0) / eps))%Z) by (apply lt_IZR; lra).
  assert (HN : T - t0 <= INR N * eps).
  { unfold N. rewrite INR_IZR_INZ, Z2Nat.id by lia.
    apply (Rmult_lt_compat_r eps) in A1; [|exact Heps].
    unfold Rdiv in A1. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in A1 by lra. lra. }
  exact (run_length_bound nV t0 T eps N Heps HN tau k Hv Hr).
Qed.
