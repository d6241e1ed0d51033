(* BoxRule.v -- the element-box rule on the shared model (Model.v):
   Lemma B1 (the box is causal), Lemma B2 (invariant I is kept), Lemma B3
   (progress) and Theorem B (box reaches T; the tent bound) of
   docs/progress-rules.md, section "The element-box rule (box)".

   The rule is the project's, not Ungor & Sheffer's: their Lemma 1 (and so
   their Theorem 1) needs an acute mesh, and on a right triangle their rule
   (the largest causal apex) can stall ([paper_rule_stalls_right_triangle]
   below).  The box rule bounds each apex so that the front keeps
   invariant I:  tau(x) <= tau(y) + kappa_{x,T}  for all x != y of every T.

   Statements in the prose (docs/progress-rules.md), and here:
   - B1 "If I holds on T, the front is causal on T at the rule cones."
     [B1_box_causal]: in any dimension n, for a mesh whose simplices carry
     barycentric gradients (summing to 0), a convex load homogeneous of
     degree 2, theta_T and r_T with theta_T^2 load_T(sum_{i in S} r_i g_i)
     <= 1 for every proper vertex subset S (theta_T^2 m_T <= 1), and
     kappa_{x,T} <= theta_T r_{x,T}: I implies [front_causal].  The convex
     corner argument is BoxCorner.v ([box_causal_local]).
   - B2 "If I holds and v rises from tau(v) to any t <= ceiling(v), I holds
     after."  [B2_inv_kept] (t below every tau(y) + kappa_{v,T}) and
     [B2_ceiling] (t <= ceiling(v), the kernel's min over the star, capped
     at T).
   - B3 "every legal base v below T can rise to min(T, tau(v) + delta_v),
     delta_v = min over T containing v of kappa_{v,T} > 0, and the apex is
     exactly ceiling(v)."  [B3_progress]: for a legal base (Model.legal),
     ceiling(v) >= min(T, tau(v) + delta) for every delta <= kappa_{v,T} on
     the star; [B3_apex_causal]: the front raised to ceiling(v) is causal,
     so the largest causal apex at or below the ceiling is the ceiling.
     Holds as stated over the reals; the kernel's rounding rd (the
     two-sum) is left out.  The run predicate [box_run] allows any apex in
     [min(T, tau(v) + delta_v), ceiling(v)], so a rounded apex is covered
     when delta_v is the rounded-down rise (see Theorem B).
   - Theorem B "On a flat front, or any initial front that satisfies I,
     every vertex reaches T, and the number of tents is at most sum over v of
     ceil((T - tau_0(v)) / (delta_v - u))."  [theorem_B_reaches_T]: from a
     front tau0 satisfying I, a run of pitches of legal bases (a lowest
     vertex each time) to their ceilings exists that reaches T at every
     vertex, every front of it is causal ([good_run] of Model.v), and it has
     at most sum over v of N_v tents, for any N_v with
     N_v delta_v >= T - tau0(v) (e.g. [up_count]: N_v = Z.to_nat (up ((T -
     tau0(v)) / delta_v)), the ceiling, or one more at an integer).
     [box_run_length]: EVERY box run from tau0, whatever legal bases are
     chosen, has at most that many tents (the measure is the per-vertex
     budget of Theorem1_Termination.v); [box_run_length_uniform]: the
     nverts * N form.  [delta_min]: delta_v = min over v's star of
     kappa_{v,T}, [delta_min_le], [delta_min_pos].  [lowest_is_legal]: a
     lowest vertex is a legal base.  [flat_inv]: a flat front satisfies I.
     Holds as stated in the reals (u = 0).  As to doubles: if the kernel's
     apex rd(...) is >= min(T, tau(v) + delta_v - u) (a floating-point fact
     of the two-sum rounding, NOT proved here) then its runs are box runs
     with delta := delta_v - u, and [box_run_length] is the kernel's
     tent_bound.
   Loads: abstract convex, degree-2 homogeneous functions of the gradient
   (BoxCorner.v shows the kernel's load_T -- the maximum of the PSD forms
   speed^2 g^T M g / slope^2 of T's cones, isotropic |g|^2/s^2 included --
   is one).  The cones are the rule cones, fixed during the slab (the
   kernel's tightest cone over [t0(v), T]); a gradient causal at them is
   causal at every cone carried (not modelled).

   Examples: a right triangle (not acute: g_1 . g_2 = 0 at the right
   angle, so the paper's Lemma 1 does not apply) with the
   isotropic cone s = 1, r = (1/2, 1, 1), theta = 7/10, kappa = theta r, a
   front satisfying I, causality by B1, one progress step, Theorem B
   (at most 5 tents to reach T = 1); the paper's
   rule stalling there on a causal front that violates I; a 1D segment
   where m_T = 1, theta = 1, kappa = s h and the box ceiling is the paper's
   apex. *)

Require Import Reals Lra Lia List Arith Psatz.
Import ListNotations.
Require Import Tents.Model Tents.BoxCorner.
Require Tents.Theorem1_Termination.
Module T1 := Tents.Theorem1_Termination.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Minima of lists *)

Definition min_list (b : R) (l : list R) : R := fold_right Rmin b l.

Lemma min_list_le_b : forall b l, min_list b l <= b.
Proof.
  intros b l. induction l as [|a l IH]; simpl; [lra|].
  pose proof (Rmin_r a (min_list b l)). unfold min_list in *. lra.
Qed.

Lemma min_list_le_In : forall b l x, In x l -> min_list b l <= x.
Proof.
  intros b l. induction l as [|a l IH]; intros x Hx; simpl in *; [contradiction|].
  destruct Hx as [E|Hx].
  - subst. apply Rmin_l.
  - pose proof (IH x Hx). pose proof (Rmin_r a (fold_right Rmin b l)). unfold min_list in *. lra.
Qed.

Lemma min_list_glb : forall b l z, z <= b -> (forall x, In x l -> z <= x) -> z <= min_list b l.
Proof.
  intros b l z Hb. induction l as [|a l IH]; intro H; simpl; [exact Hb|].
  apply Rmin_glb; [apply H; left; reflexivity|].
  apply IH. intros x Hx. apply H. right. exact Hx.
Qed.

Lemma min_list_glb_lt : forall b l z, z < b -> (forall x, In x l -> z < x) -> z < min_list b l.
Proof.
  intros b l z Hb. induction l as [|a l IH]; intro H; simpl; [exact Hb|].
  apply Rmin_glb_lt; [apply H; left; reflexivity|].
  apply IH. intros x Hx. apply H. right. exact Hx.
Qed.

(** The count N = Z.to_nat (up (a / d)) (the ceiling of a / d, or one
    more when a / d is an integer) has N d >= a. *)
Lemma up_count : forall a d, 0 < d -> 0 <= a -> a <= INR (Z.to_nat (up (a / d))) * d.
Proof.
  intros a d Hd Ha.
  destruct (archimed (a / d)) as [A1 _].
  assert (Hq0 : 0 <= a / d) by (unfold Rdiv; apply Rle_mult_inv_pos; lra).
  assert (Hz : (0 < up (a / d))%Z) by (apply lt_IZR; lra).
  rewrite INR_IZR_INZ, Z2Nat.id by lia.
  apply (Rmult_lt_compat_r d) in A1; [|exact Hd].
  unfold Rdiv in A1. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in A1 by lra. lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * The box rule on a mesh *)

Section Box.
  (** An n-dimensional simplicial mesh (Model.well_formed: n+1 distinct
      vertices per simplex, numbered below nverts). *)
  Variable n : nat.
  Variable M : space_mesh.
  Hypothesis HM : well_formed n M.

  (** Geometry per simplex T: grads T i = the barycentric gradient of its
      i-th vertex (nth i T) as a vector of R^n; load T = load_T. *)
  Variable grads : simplex -> nat -> nat -> R.
  Variable load : simplex -> (nat -> R) -> R.
  Hypothesis Hsum : forall T k, In T (simplices M) -> (k < n)%nat ->
    sumn (S n) (fun i => grads T i k) = 0.
  Hypothesis Hconv : forall T, In T (simplices M) -> convex n (load T).
  Hypothesis Hhom : forall T a x, In T (simplices M) ->
    load T (fun k => a * x k) = a ^ 2 * load T x.

  (** The rule's numbers: r_{T,i}, theta_T, kappa_{x,T} (x a vertex of T). *)
  Variables (r : simplex -> nat -> R) (theta : simplex -> R) (kappa : vertex -> simplex -> R).
  (** theta_T^2 m_T <= 1: every corner of the box with a proper subset S. *)
  Hypothesis Hcorner : forall T Sb, In T (simplices M) ->
    (exists j, (j <= n)%nat /\ Sb j = false) ->
    theta T ^ 2 * load T (lin_comb (S n) (grads T) (corner (r T) Sb)) <= 1.
  Hypothesis Hkappa : forall T i, In T (simplices M) -> (i <= n)%nat ->
    kappa (nth i T 0%nat) T <= theta T * r T i.

  (** The front's gradient on T (sum_i tau(x_i) g_i), causality on T. *)
  Definition front_grad (T : simplex) (tau : front) : nat -> R :=
    lin_comb (S n) (grads T) (fun i => tau (nth i T 0%nat)).

  Definition causal_box (tau : front) (T : simplex) : Prop := load T (front_grad T tau) <= 1.

  (** Invariant I. *)
  Definition inv_on (tau : front) (T : simplex) : Prop :=
    forall x y, In x T -> In y T -> x <> y -> tau x <= tau y + kappa x T.

  Definition inv (tau : front) : Prop := forall T, In T (simplices M) -> inv_on tau T.

  (** ** Lemma B1 *)
  Theorem B1_box_causal_on : forall tau T, In T (simplices M) -> inv_on tau T -> causal_box tau T.
  Proof.
    intros tau T HT HI. destruct (HM T HT) as [Hlen [Hnd _]].
    unfold causal_box, front_grad.
    apply (box_causal_local n (grads T) (fun k Hk => Hsum T k HT Hk) (load T) (Hconv T HT)
             (fun a x => Hhom T a x HT) (r T) (theta T) (fun i => kappa (nth i T 0%nat) T)
             (fun Sb HS => Hcorner T Sb HT HS) (fun i Hi => Hkappa T i HT Hi)).
    intros i j Hi Hj Hij. apply HI.
    - apply nth_In. lia.
    - apply nth_In. lia.
    - intro E. apply Hij. apply (proj1 (NoDup_nth T 0%nat) Hnd); [lia|lia|exact E].
  Qed.

  Theorem B1_box_causal : forall tau, inv tau -> front_causal M causal_box tau.
  Proof. intros tau HI T HT. apply B1_box_causal_on; [exact HT|apply HI, HT]. Qed.

  (** ** The ceiling: min(T, min over T in star(v), y in T, y <> v of
      tau(y) + kappa_{v,T}). *)
  Variable Tend : R.

  Definition bounds (tau : front) (v : vertex) : list R :=
    flat_map (fun s => map (fun y => tau y + kappa v s) (opposite v s)) (star M v).

  Definition ceiling (tau : front) (v : vertex) : R := min_list Tend (bounds tau v).

  Lemma ceiling_le_T : forall tau v, ceiling tau v <= Tend.
  Proof. intros. apply min_list_le_b. Qed.

  Lemma ceiling_le_bound : forall tau v s y, In s (star M v) -> In y s -> y <> v ->
    ceiling tau v <= tau y + kappa v s.
  Proof.
    intros tau v s y Hs Hy Hyv. apply min_list_le_In. unfold bounds.
    apply in_flat_map. exists s. split; [exact Hs|]. apply (in_map (fun y => tau y + kappa v s)).
    apply opposite_In. split; assumption.
  Qed.

  Lemma ceiling_glb : forall tau v z, z <= Tend ->
    (forall s y, In s (star M v) -> In y s -> y <> v -> z <= tau y + kappa v s) ->
    z <= ceiling tau v.
  Proof.
    intros tau v z HT H. apply min_list_glb; [exact HT|].
    intros x Hx. unfold bounds in Hx. apply in_flat_map in Hx. destruct Hx as [s [Hs Hx]].
    apply in_map_iff in Hx. destruct Hx as [y [E Hy]]. subst x.
    apply opposite_In in Hy. destruct Hy. apply H; assumption.
  Qed.

  (** ** Lemma B2 *)
  Theorem B2_inv_kept : forall tau v t, inv tau -> tau v <= t ->
    (forall s y, In s (star M v) -> In y s -> y <> v -> t <= tau y + kappa v s) ->
    inv (raise tau v t).
  Proof.
    intros tau v t HI Hup Hbound T HT x y Hx Hy Hxy.
    destruct (Nat.eq_dec x v) as [Ex|Ex]; destruct (Nat.eq_dec y v) as [Ey|Ey].
    - congruence.
    - subst x. rewrite raise_at, (raise_other tau v t y Ey).
      apply Hbound; [apply star_In; split; assumption|exact Hy|exact Ey].
    - subst y. rewrite raise_at, (raise_other tau v t x Ex).
      pose proof (HI T HT x v Hx Hy Hxy). lra.
    - rewrite (raise_other tau v t x Ex), (raise_other tau v t y Ey). apply HI; assumption.
  Qed.

  Corollary B2_ceiling : forall tau v t, inv tau -> tau v <= t <= ceiling tau v ->
    inv (raise tau v t).
  Proof.
    intros tau v t HI [H1 H2]. apply B2_inv_kept; [exact HI|exact H1|].
    intros s y Hs Hy Hyv. pose proof (ceiling_le_bound tau v s y Hs Hy Hyv). lra.
  Qed.

  (** ** Lemma B3 *)
  Theorem B3_progress : forall tau v delta, legal M tau v ->
    (forall s, In s (star M v) -> delta <= kappa v s) ->
    Rmin Tend (tau v + delta) <= ceiling tau v.
  Proof.
    intros tau v delta Hleg Hdelta. apply ceiling_glb; [apply Rmin_l|].
    intros s y Hs Hy Hyv. apply star_In in Hs. destruct Hs as [HsM Hvs].
    assert (Hn : neighbour M v y) by (split; [auto|exists s; auto]).
    pose proof (Hleg y Hn). pose proof (Hdelta s (proj2 (star_In M v s) (conj HsM Hvs))).
    pose proof (Rmin_r Tend (tau v + delta)). lra.
  Qed.

  (** The apex is exactly the ceiling: the front raised to it is causal
      (B2 then B1). *)
  Theorem B3_apex_causal : forall tau v delta, inv tau -> legal M tau v -> tau v <= Tend ->
    0 <= delta -> (forall s, In s (star M v) -> delta <= kappa v s) ->
    tau v <= ceiling tau v /\ front_causal M causal_box (raise tau v (ceiling tau v)).
  Proof.
    intros tau v delta HI Hleg HvT Hd Hdelta.
    pose proof (B3_progress tau v delta Hleg Hdelta).
    assert (tau v <= Rmin Tend (tau v + delta)) by (apply Rmin_glb; lra).
    split; [lra|]. apply B1_box_causal, B2_ceiling; [exact HI|]. split; lra.
  Qed.

  (** A lowest vertex is a legal base. *)
  Lemma lowest_is_legal : forall tau v,
    (forall u, (u < nverts M)%nat -> tau v <= tau u) -> legal M tau v.
  Proof.
    intros tau v Hlow q [_ [s [Hs [_ Hq]]]]. apply Hlow.
    destruct (HM s Hs) as [_ [_ Hb]]. apply Hb, Hq.
  Qed.

  (** A flat front satisfies I when every kappa is >= 0. *)
  Lemma flat_inv : forall c, (forall T x, In T (simplices M) -> In x T -> 0 <= kappa x T) ->
    inv (fun _ => c).
  Proof. intros c H T HT x y Hx _ _. pose proof (H T x HT Hx). lra. Qed.

  (** delta_v = the smallest kappa_{v,T} over v's star (D when the star is
      empty): a lower bound of them, positive when every kappa is. *)
  Definition delta_min (D : R) (v : vertex) : R := min_list D (map (kappa v) (star M v)).

  Lemma delta_min_le : forall D T x, In T (simplices M) -> In x T -> delta_min D x <= kappa x T.
  Proof.
    intros D T x HT Hx. apply min_list_le_In. apply in_map. apply star_In. split; assumption.
  Qed.

  Lemma delta_min_pos : forall D v, 0 < D ->
    (forall T x, In T (simplices M) -> In x T -> 0 < kappa x T) -> 0 < delta_min D v.
  Proof.
    intros D v HD Hk. apply min_list_glb_lt; [exact HD|].
    intros x Hx. apply in_map_iff in Hx. destruct Hx as [s [<- Hs]].
    apply star_In in Hs. destruct Hs. apply Hk; assumption.
  Qed.

  (** ** Theorem B *)
  (** delta v: the guaranteed rise of v, any positive lower bound of the
      kappa_{v,T} on v's star ([delta_min] below is the smallest of them);
      Nv v: any count with Nv v * delta v >= T - tau0(v) (e.g. the ceiling
      of (T - tau0(v)) / delta v, [up_count]). *)
  Variables (tau0 : front) (delta : vertex -> R) (Nv : vertex -> nat).
  Hypothesis Hdelta_pos : forall v, (v < nverts M)%nat -> 0 < delta v.
  Hypothesis Hdelta_kappa : forall T x, In T (simplices M) -> In x T -> delta x <= kappa x T.
  Hypothesis HNv : forall v, (v < nverts M)%nat -> Tend - tau0 v <= INR (Nv v) * delta v.

  (** Times at or above the initial front, at most T. *)
  Definition valid (tau : front) : Prop :=
    forall v, (v < nverts M)%nat -> tau0 v <= tau v <= Tend.

  (** A run of the box rule: each pitch raises a legal base below T to an
      apex between min(T, tau(v) + delta v) and the ceiling (the exact
      ceiling, or a rounding of it that keeps a rise of delta v). *)
  Fixpoint box_run (tau : front) (ps : list pitch) : Prop :=
    match ps with
    | [] => True
    | (v, t) :: rest =>
        (v < nverts M)%nat /\ legal M tau v /\ tau v < Tend /\
        Rmin Tend (tau v + delta v) <= t <= ceiling tau v /\ box_run (raise tau v t) rest
    end.

  (** The run the kernel makes in the reals: every apex is the ceiling. *)
  Fixpoint ceiling_run (tau : front) (ps : list pitch) : Prop :=
    match ps with
    | [] => True
    | (v, t) :: rest =>
        (v < nverts M)%nat /\ legal M tau v /\ tau v < Tend /\ t = ceiling tau v /\
        ceiling_run (raise tau v t) rest
    end.

  Lemma delta_on_star : forall v s, In s (star M v) -> delta v <= kappa v s.
  Proof. intros v s Hs. apply star_In in Hs. destruct Hs. apply Hdelta_kappa; assumption. Qed.

  Lemma ceiling_run_is_box_run : forall ps tau, ceiling_run tau ps -> box_run tau ps.
  Proof.
    induction ps as [|[v t] ps IH]; intros tau H; simpl in *; [exact I|].
    destruct H as [Hv [Hleg [Hlt [Et Hrest]]]]. subst t.
    repeat split; try assumption.
    - apply B3_progress; [exact Hleg|apply delta_on_star].
    - lra.
    - apply IH, Hrest.
  Qed.

  (** The measure of Theorem1_Termination.v, per vertex: budget v x = the
      number of k in 1..Nv v with x < tau0(v) + k delta v (0 at T). *)
  Definition budget_v (v : vertex) (x : R) : nat := T1.budget (tau0 v) Tend (delta v) (Nv v) x.

  Definition measure (tau : front) : nat :=
    list_sum (map (fun v => budget_v v (tau v)) (seq 0 (nverts M))).

  Lemma measure_le_sum : forall tau, (measure tau <= list_sum (map Nv (seq 0 (nverts M))))%nat.
  Proof.
    intro tau. apply T1.sum_le_pointwise. intros v _. apply T1.budget_le_N.
  Qed.

  Lemma box_pitch_up : forall tau v t, tau v < Tend -> Rmin Tend (tau v + delta v) <= t ->
    t <= Tend -> (v < nverts M)%nat -> tau v < t /\ (tau v + delta v <= t \/ t = Tend).
  Proof.
    intros tau v t Hlt H1 HtT Hv. pose proof (Hdelta_pos v Hv).
    destruct (Rle_dec (tau v + delta v) Tend) as [h|h].
    - rewrite Rmin_right in H1 by exact h. split; [lra|left; exact H1].
    - rewrite Rmin_left in H1 by lra. split; [lra|]. right. lra.
  Qed.

  Lemma box_pitch_measure : forall tau v t, valid tau -> (v < nverts M)%nat -> tau v < Tend ->
    Rmin Tend (tau v + delta v) <= t <= ceiling tau v ->
    valid (raise tau v t) /\ (measure (raise tau v t) < measure tau)%nat.
  Proof.
    intros tau v t Hval Hv Hlt [H1 H2].
    pose proof (ceiling_le_T tau v) as HcT.
    destruct (box_pitch_up tau v t Hlt H1 ltac:(lra) Hv) as [Hup Hstep].
    split.
    - intros u Hu. unfold raise. destruct (Nat.eqb_spec u v); [subst; pose proof (Hval v Hv); lra|].
      apply Hval, Hu.
    - unfold measure. apply T1.sum_lt_pointwise.
      + intros u _. unfold raise. destruct (Nat.eqb_spec u v) as [E|E]; [|lia].
        subst u. apply Nat.lt_le_incl. unfold budget_v.
        apply T1.budget_decreases; [apply Hdelta_pos, Hv|apply HNv, Hv| |lra|exact Hstep].
        pose proof (Hval v Hv). lra.
      + exists v. split; [apply in_seq; lia|]. unfold raise. rewrite Nat.eqb_refl. unfold budget_v.
        apply T1.budget_decreases; [apply Hdelta_pos, Hv|apply HNv, Hv| |lra|exact Hstep].
        pose proof (Hval v Hv). lra.
  Qed.

  (** The tent bound: a box run has at most measure(tau) pitches, so from
      tau0 at most sum over v of Nv v. *)
  Lemma box_run_le_measure : forall ps tau, valid tau -> box_run tau ps ->
    (length ps <= measure tau)%nat.
  Proof.
    induction ps as [|[v t] ps IH]; intros tau Hv H; simpl in *; [lia|].
    destruct H as [Hvn [_ [Hlt [Ht Hrest]]]].
    destruct (box_pitch_measure tau v t Hv Hvn Hlt Ht) as [Hv' Hm].
    pose proof (IH _ Hv' Hrest). lia.
  Qed.

  Theorem box_run_length : forall ps, valid tau0 -> box_run tau0 ps ->
    (length ps <= list_sum (map Nv (seq 0 (nverts M))))%nat.
  Proof.
    intros ps Hv H. pose proof (box_run_le_measure ps tau0 Hv H). pose proof (measure_le_sum tau0).
    lia.
  Qed.

  (** With one count N for every vertex (e.g. N eps >= T - t0 for a
      uniform eps <= delta v, t0 <= tau0 v): nverts * N, the bound of
      Theorem1_Termination.v. *)
  Corollary box_run_length_uniform : forall ps N, (forall v, (v < nverts M)%nat -> (Nv v <= N)%nat) ->
    valid tau0 -> box_run tau0 ps -> (length ps <= nverts M * N)%nat.
  Proof.
    intros ps N HNN Hv H. pose proof (box_run_length ps Hv H) as A.
    assert (B : (list_sum (map Nv (seq 0 (nverts M))) <= length (seq 0 (nverts M)) * N)%nat).
    { apply T1.sum_le_const. intros v Hin. apply in_seq in Hin. apply HNN. lia. }
    rewrite seq_length in B. lia.
  Qed.

  (** Every box run keeps I and the front causal: it is a [good_run]
      (apex strictly above the base, front causal after every tent). *)
  Theorem box_run_good : forall ps tau, inv tau -> valid tau -> box_run tau ps ->
    good_run M causal_box tau ps /\ inv (final_front tau ps) /\ valid (final_front tau ps).
  Proof.
    induction ps as [|[v t] ps IH]; intros tau HI Hv H; simpl in *.
    - split; [exact I|split; assumption].
    - destruct H as [Hvn [Hleg [Hlt [[H1 H2] Hrest]]]].
      destruct (box_pitch_up tau v t Hlt H1 ltac:(pose proof (ceiling_le_T tau v); lra) Hvn) as [Hup _].
      assert (HI' : inv (raise tau v t)) by (apply B2_ceiling; [exact HI|lra]).
      destruct (box_pitch_measure tau v t Hv Hvn Hlt (conj H1 H2)) as [Hv' _].
      destruct (IH _ HI' Hv' Hrest) as [G [HIf Hvf]].
      split; [|split; assumption].
      split; [exact Hup|]. split; [apply B1_box_causal, HI'|exact G].
  Qed.

  (** Theorem B: from a front satisfying I, pitching legal bases to their
      ceilings reaches T at every vertex, every front is causal, within
      sum over v of Nv v tents. *)
  Lemma reach_T : forall m tau, (measure tau <= m)%nat -> inv tau -> valid tau ->
    exists ps, ceiling_run tau ps /\
      forall v, (v < nverts M)%nat -> final_front tau ps v = Tend.
  Proof.
    induction m as [|m IH]; intros tau Hm HI Hv.
    all: destruct (Nat.eq_dec (nverts M) 0) as [E0|E0].
    1,3: exists []; split; [exact I|intros v Hvn; lia].
    all: destruct (exists_lowest (nverts M - 1) tau) as [j [Hj Hlow]].
    all: destruct (Rlt_le_dec (tau j) Tend) as [Hjt|Hjt].
    2,4: exists []; split; [exact I|]; intros v Hvn; simpl;
         pose proof (Hlow v ltac:(lia)); pose proof (Hv v Hvn); lra.
    all: assert (Hleg : legal M tau j)
           by (apply lowest_is_legal; intros u Hu; apply Hlow; lia).
    all: assert (Hprog := B3_progress tau j (delta j) Hleg (delta_on_star j)).
    all: assert (Hjv : (j < nverts M)%nat) by lia.
    all: assert (Hc : Rmin Tend (tau j + delta j) <= ceiling tau j <= ceiling tau j) by lra.
    all: destruct (box_pitch_measure tau j (ceiling tau j) Hv Hjv Hjt Hc) as [Hv' Hlt].
    - lia.
    - destruct (box_pitch_up tau j (ceiling tau j) Hjt Hprog (ceiling_le_T tau j) Hjv) as [Hup _].
      assert (HI' : inv (raise tau j (ceiling tau j)))
        by (apply B2_ceiling; [exact HI|]; split; lra).
      destruct (IH (raise tau j (ceiling tau j)) ltac:(lia) HI' Hv') as [ps [Hps Hfin]].
      exists ((j, ceiling tau j) :: ps). split; [|exact Hfin].
      simpl. repeat split; assumption.
  Qed.

  Theorem theorem_B_reaches_T : inv tau0 -> valid tau0 ->
    exists ps, ceiling_run tau0 ps /\ box_run tau0 ps /\
      (forall v, (v < nverts M)%nat -> final_front tau0 ps v = Tend) /\
      (length ps <= list_sum (map Nv (seq 0 (nverts M))))%nat /\
      good_run M causal_box tau0 ps /\ front_causal M causal_box (final_front tau0 ps).
  Proof.
    intros HI Hv.
    destruct (reach_T _ tau0 (le_n _) HI Hv) as [ps [Hc Hfin]].
    pose proof (ceiling_run_is_box_run ps tau0 Hc) as Hb.
    destruct (box_run_good ps tau0 HI Hv Hb) as [G [HIf _]].
    exists ps. repeat split; try assumption.
    - apply box_run_length; assumption.
    - apply B1_box_causal, HIf.
  Qed.
End Box.

(* ------------------------------------------------------------------ *)
(** * Example: a right triangle (not acute), isotropic cone s = 1 *)

(** Vertices 0 = (0,0), 1 = (1,0), 2 = (0,1); barycentric gradients
    g0 = (-1,-1), g1 = (1,0), g2 = (0,1); load = |g|^2 (s = 1). *)
Definition M_rt : space_mesh := mk_mesh 3 [[0;1;2]]%nat.
Definition g_rt (i k : nat) : R :=
  match i, k with
  | O, _ => -1
  | S O, O => 1
  | S (S O), S O => 1
  | _, _ => 0
  end.
Definition grads_rt : simplex -> nat -> nat -> R := fun _ => g_rt.
Definition load_rt : simplex -> (nat -> R) -> R := fun _ => iso_load 2 1.
Definition r_rt : simplex -> nat -> R := fun _ i => match i with 0%nat => 1/2 | _ => 1 end.
Definition theta_rt : simplex -> R := fun _ => 7/10.
Definition kappa_rt : vertex -> simplex -> R := fun x _ => match x with 0%nat => 7/20 | _ => 7/10 end.

(** Not acute: the gradients at the right angle's legs are orthogonal
    (acute needs every g_i . g_j < 0). *)
Example rt_not_acute : g_rt 1 0 * g_rt 2 0 + g_rt 1 1 * g_rt 2 1 = 0.
Proof. simpl. ring. Qed.

(** The g_rt are the barycentric gradients of the triangle: with the
    positions x_0 = (0,0), x_1 = (1,0), x_2 = (0,1),
    g_i . (x_j - x_0) = [i = j] - [i = 0] for j = 1, 2, so
    sum_i t_i g_i is the gradient of the linear interpolant of t. *)
Definition x_rt (j k : nat) : R :=
  match j, k with
  | S O, O => 1
  | S (S O), S O => 1
  | _, _ => 0
  end.

Example rt_barycentric : forall i j, (i <= 2)%nat -> (1 <= j <= 2)%nat ->
  sumn 2 (fun k => g_rt i k * (x_rt j k - x_rt 0 k)) =
  (if Nat.eqb i j then 1 else 0) - (if Nat.eqb i 0 then 1 else 0).
Proof.
  intros i j Hi Hj.
  destruct i as [|[|[|i]]]; destruct j as [|[|[|j]]]; try lia; simpl; ring.
Qed.

Lemma iso1 : forall x, iso_load 2 1 x = x 0%nat * x 0%nat + x 1%nat * x 1%nat.
Proof. intro x. unfold iso_load, dform. simpl. field. Qed.

Lemma rt_wf : well_formed 2 M_rt.
Proof.
  intros s Hs. simpl in Hs. destruct Hs as [<-|[]]. split; [reflexivity|]. split.
  - repeat constructor; simpl; intuition lia.
  - intros v Hv. simpl in Hv. simpl. lia.
Qed.

Lemma rt_sum : forall T k, In T (simplices M_rt) -> (k < 2)%nat ->
  sumn 3 (fun i => grads_rt T i k) = 0.
Proof. intros T k _ Hk. destruct k as [|[|k]]; [simpl; ring|simpl; ring|lia]. Qed.

Lemma rt_conv : forall T, In T (simplices M_rt) -> convex 2 (load_rt T).
Proof. intros. apply iso_load_convex. lra. Qed.

Lemma rt_hom : forall T a x, In T (simplices M_rt) ->
  load_rt T (fun k => a * x k) = a ^ 2 * load_rt T x.
Proof. intros. apply dform_homogeneous. Qed.

(** theta^2 m_T <= 1: the corner loads are 1/2, 1, 1, 1/2, 1/2, 2 (and
    1/2 for the whole set), so m_T = 2 and theta = 7/10 <= 1/sqrt 2. *)
Lemma rt_corner : forall T Sb, In T (simplices M_rt) ->
  (exists j, (j <= 2)%nat /\ Sb j = false) ->
  theta_rt T ^ 2 * load_rt T (lin_comb 3 (grads_rt T) (corner (r_rt T) Sb)) <= 1.
Proof.
  intros T Sb _ _. unfold load_rt. rewrite iso1.
  unfold lin_comb, corner, grads_rt, theta_rt, r_rt. simpl.
  destruct (Sb 0%nat), (Sb 1%nat), (Sb 2%nat); lra.
Qed.

Example rt_m_T_is_2 :
  load_rt [0;1;2]%nat (lin_comb 3 (grads_rt [0;1;2]%nat)
                         (corner (r_rt [0;1;2]%nat) (fun i => negb (Nat.eqb i 0)))) = 2.
Proof. unfold load_rt. rewrite iso1. unfold lin_comb, corner, grads_rt, r_rt. simpl. lra. Qed.

Lemma rt_kappa : forall T i, In T (simplices M_rt) -> (i <= 2)%nat ->
  kappa_rt (nth i T 0%nat) T <= theta_rt T * r_rt T i.
Proof.
  intros T i HT Hi. simpl in HT. destruct HT as [<-|[]].
  destruct i as [|[|[|i]]]; unfold kappa_rt, theta_rt, r_rt; simpl; lra || lia.
Qed.

(** A front satisfying I: tau = (0, 1/2, 1/2). *)
Definition tau_rt : front := fun v => match v with 0%nat => 0 | _ => 1/2 end.

Lemma rt_inv : inv M_rt kappa_rt tau_rt.
Proof.
  intros T HT x y Hx Hy Hxy. simpl in HT. destruct HT as [<-|[]].
  simpl in Hx, Hy.
  destruct Hx as [<-|[<-|[<-|[]]]]; destruct Hy as [<-|[<-|[<-|[]]]];
    try congruence; unfold tau_rt, kappa_rt; lra.
Qed.

(** B1 on the example: the front is causal (its load is 1/2). *)
Example rt_B1 : front_causal M_rt (causal_box 2 grads_rt load_rt) tau_rt.
Proof.
  exact (B1_box_causal 2 M_rt rt_wf grads_rt load_rt rt_sum rt_conv rt_hom r_rt theta_rt
           kappa_rt rt_corner rt_kappa tau_rt rt_inv).
Qed.

Example rt_load_value : load_rt [0;1;2]%nat (front_grad 2 grads_rt [0;1;2]%nat tau_rt) = 1/2.
Proof. unfold load_rt. rewrite iso1. unfold front_grad, lin_comb, grads_rt, tau_rt. simpl. lra. Qed.

(** One progress step at T = 1: vertex 0 is a lowest vertex, so legal; its
    ceiling is min(1, 1/2 + 7/20) = 17/20 >= min(1, 0 + delta_0) = 7/20,
    and the raised front (17/20, 1/2, 1/2) is causal (load 49/200). *)
Example rt_legal : legal M_rt tau_rt 0%nat.
Proof.
  apply (lowest_is_legal 2 M_rt rt_wf). intros u Hu. unfold tau_rt.
  destruct u; lra.
Qed.

Example rt_ceiling : ceiling M_rt kappa_rt 1 tau_rt 0%nat = 17/20.
Proof.
  unfold ceiling, bounds, min_list, tau_rt, kappa_rt. simpl.
  unfold Rmin. repeat destruct Rle_dec; lra.
Qed.

Example rt_progress_step :
  Rmin 1 (tau_rt 0%nat + 7/20) <= ceiling M_rt kappa_rt 1 tau_rt 0%nat /\
  tau_rt 0%nat < ceiling M_rt kappa_rt 1 tau_rt 0%nat /\
  front_causal M_rt (causal_box 2 grads_rt load_rt)
    (raise tau_rt 0%nat (ceiling M_rt kappa_rt 1 tau_rt 0%nat)) /\
  inv M_rt kappa_rt (raise tau_rt 0%nat (ceiling M_rt kappa_rt 1 tau_rt 0%nat)).
Proof.
  assert (Hd : forall s, In s (star M_rt 0%nat) -> 7/20 <= kappa_rt 0%nat s)
    by (intros; unfold kappa_rt; lra).
  split; [apply (B3_progress M_rt kappa_rt 1 tau_rt 0%nat (7/20) rt_legal Hd)|].
  split; [rewrite rt_ceiling; unfold tau_rt; lra|].
  split.
  - apply (B3_apex_causal 2 M_rt rt_wf grads_rt load_rt rt_sum rt_conv rt_hom r_rt theta_rt
             kappa_rt rt_corner rt_kappa 1 tau_rt 0%nat (7/20) rt_inv rt_legal);
      [unfold tau_rt; lra|lra|exact Hd].
  - apply (B2_ceiling M_rt kappa_rt 1); [exact rt_inv|]. rewrite rt_ceiling. unfold tau_rt. lra.
Qed.

Example rt_raised_load :
  load_rt [0;1;2]%nat (front_grad 2 grads_rt [0;1;2]%nat (raise tau_rt 0%nat (17/20))) = 49/200.
Proof.
  unfold load_rt. rewrite iso1. unfold front_grad, lin_comb, grads_rt, raise, tau_rt. simpl. lra.
Qed.

(** Theorem B on the example: from tau_rt, with delta_v = the smallest
    kappa of v's star (7/20, 7/10, 7/10) and the counts Nv = (3, 1, 1)
    (3 * 7/20 >= 1 - 0, 1 * 7/10 >= 1 - 1/2), a run of pitches to the
    ceilings reaches T = 1 at the three vertices with at most 5 tents, all
    fronts causal, and every box run from tau_rt has at most 5 tents. *)
Definition delta_rt : vertex -> R := delta_min M_rt kappa_rt 1.
Definition N_rt : vertex -> nat := fun v => match v with 0%nat => 3%nat | _ => 1%nat end.

Lemma delta_rt_values : delta_rt 0%nat = 7/20 /\ delta_rt 1%nat = 7/10 /\ delta_rt 2%nat = 7/10.
Proof.
  unfold delta_rt, delta_min, min_list, kappa_rt. simpl.
  unfold Rmin. repeat split; repeat destruct Rle_dec; lra.
Qed.

Lemma rt_B_hyps :
  (forall v, (v < nverts M_rt)%nat -> 0 < delta_rt v) /\
  (forall T x, In T (simplices M_rt) -> In x T -> delta_rt x <= kappa_rt x T) /\
  (forall v, (v < nverts M_rt)%nat -> 1 - tau_rt v <= INR (N_rt v) * delta_rt v) /\
  valid M_rt 1 tau_rt tau_rt.
Proof.
  destruct delta_rt_values as [D0 [D1 D2]].
  split; [|split; [|split]].
  - intros v Hv. simpl in Hv. destruct v as [|[|[|v]]]; [lra|lra|lra|lia].
  - intros T x HT Hx. apply delta_min_le; assumption.
  - intros v Hv. simpl in Hv. destruct v as [|[|[|v]]]; unfold tau_rt, N_rt; simpl;
      [rewrite D0|rewrite D1|rewrite D2|lia]; lra.
  - intros v _. unfold tau_rt. destruct v; lra.
Qed.

Example rt_theorem_B :
  (exists ps, ceiling_run M_rt kappa_rt 1 tau_rt ps /\
     (forall v, (v < 3)%nat -> final_front tau_rt ps v = 1) /\ (length ps <= 5)%nat /\
     good_run M_rt (causal_box 2 grads_rt load_rt) tau_rt ps) /\
  (forall ps, box_run M_rt kappa_rt 1 delta_rt tau_rt ps -> (length ps <= 5)%nat).
Proof.
  destruct rt_B_hyps as [Hp [Hk [HN Hv]]].
  split.
  - destruct (theorem_B_reaches_T 2 M_rt rt_wf grads_rt load_rt rt_sum rt_conv rt_hom r_rt
                theta_rt kappa_rt rt_corner rt_kappa 1 tau_rt delta_rt N_rt Hp Hk HN rt_inv Hv)
      as [ps [Hc [_ [Hfin [Hlen [G _]]]]]].
    exists ps. split; [exact Hc|]. split; [exact Hfin|]. split; [exact Hlen|exact G].
  - intros ps H. exact (box_run_length M_rt kappa_rt 1 tau_rt delta_rt N_rt Hp HN ps Hv H).
Qed.

(** The paper's rule stalls on the same triangle: the front (0, 0, 1) is
    causal (load exactly 1), vertex 1 is a legal base below T = 1, and no
    raise of it by any t > 0 is causal (its load is 1 + t^2).  The front
    violates I (tau(2) = 1 > tau(0) + kappa_2 = 7/10), which the box rule
    never lets happen. *)
Definition tau_stall : front := fun v => match v with 2%nat => 1 | _ => 0 end.

Example paper_rule_stalls_right_triangle :
  causal_box 2 grads_rt load_rt tau_stall [0;1;2]%nat /\
  legal M_rt tau_stall 1%nat /\
  (forall t, 0 < t -> ~ causal_box 2 grads_rt load_rt (raise tau_stall 1%nat t) [0;1;2]%nat) /\
  ~ inv M_rt kappa_rt tau_stall.
Proof.
  split; [|split; [|split]].
  - unfold causal_box, load_rt. rewrite iso1. unfold front_grad, lin_comb, grads_rt, tau_stall.
    simpl. lra.
  - apply (lowest_is_legal 2 M_rt rt_wf). intros u Hu. unfold tau_stall.
    destruct u as [|[|[|u]]]; simpl; lra.
  - intros t Ht. unfold causal_box, load_rt. rewrite iso1.
    unfold front_grad, lin_comb, grads_rt, raise, tau_stall. simpl.
    assert (0 < t * t) by nra. lra.
  - intro H. assert (E := H [0;1;2]%nat (or_introl eq_refl) 2%nat 0%nat).
    unfold tau_stall, kappa_rt in E. simpl in E.
    assert (1 <= 0 + 7/10) by (apply E; [right; right; left; reflexivity|left; reflexivity|lia]).
    lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Example: 1D, where the box rule is the paper's rule (m_T = 1) *)

(** The segment [0, 2] (h = 2), cone slope s = 1/2 (load = g^2 / s^2 =
    4 g^2), gradients g0 = -1/2, g1 = 1/2, r_i = h_i = s h = 1: both
    corners {0}, {1} have load exactly 1, so m_T = 1, theta = 1,
    kappa = s h = 1. *)
Definition M_1d : space_mesh := path_mesh 1.
Definition g_1d (i k : nat) : R := match i with 0%nat => -1/2 | _ => 1/2 end.
Definition grads_1d : simplex -> nat -> nat -> R := fun _ => g_1d.
Definition load_1d : simplex -> (nat -> R) -> R := fun _ => iso_load 1 (1/2).
Definition r_1d : simplex -> nat -> R := fun _ _ => 1.
Definition theta_1d : simplex -> R := fun _ => 1.
Definition kappa_1d : vertex -> simplex -> R := fun _ _ => 1.

Lemma iso_half : forall x, iso_load 1 (1/2) x = 4 * (x 0%nat * x 0%nat).
Proof. intro x. unfold iso_load, dform. simpl. field. Qed.

Example m_T_1d :
  load_1d [0;1]%nat (lin_comb 2 (grads_1d [0;1]%nat) (corner (r_1d [0;1]%nat) (fun i => Nat.eqb i 0))) = 1 /\
  load_1d [0;1]%nat (lin_comb 2 (grads_1d [0;1]%nat) (corner (r_1d [0;1]%nat) (fun i => Nat.eqb i 1))) = 1.
Proof. unfold load_1d. rewrite !iso_half. unfold lin_comb, corner, grads_1d, r_1d. simpl. split; lra. Qed.

Lemma wf_1d : well_formed 1 M_1d.
Proof.
  intros s Hs. simpl in Hs. destruct Hs as [<-|[]]. split; [reflexivity|]. split.
  - repeat constructor; simpl; intuition lia.
  - intros v Hv. simpl in Hv. simpl. lia.
Qed.

Lemma corner_1d : forall T Sb, In T (simplices M_1d) ->
  (exists j, (j <= 1)%nat /\ Sb j = false) ->
  theta_1d T ^ 2 * load_1d T (lin_comb 2 (grads_1d T) (corner (r_1d T) Sb)) <= 1.
Proof.
  intros T Sb _ _. unfold load_1d. rewrite iso_half.
  unfold lin_comb, corner, grads_1d, theta_1d, r_1d. simpl.
  destruct (Sb 0%nat), (Sb 1%nat); lra.
Qed.

(** In 1D, invariant I is causality itself (|tau(1) - tau(0)| <= s h = 1),
    and the ceiling of vertex 0 without the cap, tau(1) + kappa = tau(1) + 1,
    is the largest causal time of the paper's rule (Definition 5,
    slope (t - tau_q) / |x_p - x_q| <= s). *)
Example inv_is_causal_1d : forall tau,
  inv_on kappa_1d tau [0;1]%nat <-> causal_box 1 grads_1d load_1d tau [0;1]%nat.
Proof.
  intro tau. unfold causal_box, load_1d. rewrite iso_half.
  unfold front_grad, lin_comb, grads_1d. simpl. split.
  - intro H. unfold inv_on, kappa_1d in H.
    assert (A : tau 0%nat <= tau 1%nat + 1) by (apply H; simpl; auto).
    assert (B : tau 1%nat <= tau 0%nat + 1) by (apply H; simpl; auto).
    nra.
  - intros H x y Hx Hy Hxy. unfold kappa_1d. simpl in Hx, Hy.
    assert (Hsq : (tau 1%nat - tau 0%nat) * (tau 1%nat - tau 0%nat) <= 1) by nra.
    assert (A : tau 1%nat - tau 0%nat <= 1) by nra.
    assert (B : tau 0%nat - tau 1%nat <= 1) by nra.
    destruct Hx as [<-|[<-|[]]]; destruct Hy as [<-|[<-|[]]]; try congruence; lra.
Qed.

Example box_is_paper_1d : forall tau T t, tau 1%nat - 1 <= t ->
  ceiling M_1d kappa_1d T tau 0%nat = Rmin T (tau 1%nat + 1) /\
  (causal_box 1 grads_1d load_1d (raise tau 0%nat t) [0;1]%nat <-> t <= tau 1%nat + 1).
Proof.
  intros tau T t Ht. split.
  - unfold ceiling, bounds, min_list, kappa_1d. simpl.
    unfold Rmin. repeat destruct Rle_dec; lra.
  - unfold causal_box, load_1d. rewrite iso_half.
    unfold front_grad, lin_comb, grads_1d, raise. simpl. split.
    + intro H. nra.
    + intro H. nra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Example: the right triangle with two cones, one anisotropic *)

(** load_T = max(|g|^2, g^T A g) with A = [[1, 1/2], [1/2, 1]] (PSD), the
    kernel's maximum over T's distinct cones.  Corner loads under A:
    3/4, 1, 1, 1/4, 1/4, 3 (3/4 for the whole set), so m_T = 3; theta = 1/2
    (theta^2 m_T = 3/4 <= 1), kappa = theta r = (1/4, 1/2, 1/2). *)
Definition A_id (a b : nat) : R := if Nat.eqb a b then 1 else 0.
Definition A_an (a b : nat) : R := if Nat.eqb a b then 1 else 1/2.
Definition load_an : simplex -> (nat -> R) -> R := fun _ => max_load 2 [A_id; A_an].
Definition theta_an : simplex -> R := fun _ => 1/2.
Definition kappa_an : vertex -> simplex -> R := fun x _ => match x with 0%nat => 1/4 | _ => 1/2 end.

Lemma load_an_eq : forall x, load_an [0;1;2]%nat x =
  Rmax (x 0%nat * x 0%nat + x 1%nat * x 1%nat)
       (Rmax (x 0%nat * x 0%nat + x 0%nat * x 1%nat + x 1%nat * x 1%nat) 0).
Proof.
  intro x. unfold load_an, max_load, qform, A_id, A_an. simpl. f_equal; [ring|]. f_equal. field.
Qed.

Lemma Rmax3_le : forall a b c, a <= c -> b <= c -> 0 <= c -> Rmax a (Rmax b 0) <= c.
Proof. intros. apply Rmax_lub; [assumption|]. apply Rmax_lub; assumption. Qed.

Lemma an_psd : forall A, In A [A_id; A_an] -> psd 2 A.
Proof.
  intros A HA x. simpl in HA. destruct HA as [<-|[<-|[]]]; unfold qform, A_id, A_an; simpl.
  - nra.
  - assert (0 <= (x 0%nat + x 1%nat) * (x 0%nat + x 1%nat)) by apply Rle_0_sqr. nra.
Qed.

Lemma an_conv : forall T, In T (simplices M_rt) -> convex 2 (load_an T).
Proof. intros. apply max_load_convex, an_psd. Qed.

Lemma an_hom : forall T a x, In T (simplices M_rt) ->
  load_an T (fun k => a * x k) = a ^ 2 * load_an T x.
Proof. intros. apply max_load_homogeneous. Qed.

Lemma an_corner : forall T Sb, In T (simplices M_rt) ->
  (exists j, (j <= 2)%nat /\ Sb j = false) ->
  theta_an T ^ 2 * load_an T (lin_comb 3 (grads_rt T) (corner (r_rt T) Sb)) <= 1.
Proof.
  intros T Sb HT _. simpl in HT. destruct HT as [<-|[]]. rewrite load_an_eq.
  unfold lin_comb, corner, grads_rt, theta_an, r_rt. simpl.
  assert (H : forall X, X <= 4 -> 1/2 * (1/2 * 1) * X <= 1) by (intros; lra).
  apply H. apply Rmax3_le; destruct (Sb 0%nat), (Sb 1%nat), (Sb 2%nat); lra.
Qed.

Lemma an_kappa : forall T i, In T (simplices M_rt) -> (i <= 2)%nat ->
  kappa_an (nth i T 0%nat) T <= theta_an T * r_rt T i.
Proof.
  intros T i HT Hi. simpl in HT. destruct HT as [<-|[]].
  destruct i as [|[|[|i]]]; unfold kappa_an, theta_an, r_rt; simpl; lra || lia.
Qed.

Lemma an_inv : inv M_rt kappa_an tau_rt.
Proof.
  intros T HT x y Hx Hy Hxy. simpl in HT. destruct HT as [<-|[]].
  simpl in Hx, Hy.
  destruct Hx as [<-|[<-|[<-|[]]]]; destruct Hy as [<-|[<-|[<-|[]]]];
    try congruence; unfold tau_rt, kappa_an; lra.
Qed.

(** B1 with the anisotropic maximum: tau_rt is causal (loads 1/2 and 3/4). *)
Example an_B1 : front_causal M_rt (causal_box 2 grads_rt load_an) tau_rt.
Proof.
  exact (B1_box_causal 2 M_rt rt_wf grads_rt load_an rt_sum an_conv an_hom r_rt theta_an
           kappa_an an_corner an_kappa tau_rt an_inv).
Qed.

Example an_load_value : load_an [0;1;2]%nat (front_grad 2 grads_rt [0;1;2]%nat tau_rt) = 3/4.
Proof.
  rewrite load_an_eq. unfold front_grad, lin_comb, grads_rt, tau_rt. simpl.
  unfold Rmax. repeat destruct Rle_dec; lra.
Qed.

(** B1 in 1D (n = 1): the hypotheses hold for the segment. *)
Lemma sum_1d : forall T k, In T (simplices M_1d) -> (k < 1)%nat ->
  sumn 2 (fun i => grads_1d T i k) = 0.
Proof. intros. unfold grads_1d, g_1d. simpl. lra. Qed.

Lemma conv_1d : forall T, In T (simplices M_1d) -> convex 1 (load_1d T).
Proof. intros. apply iso_load_convex. lra. Qed.

Lemma hom_1d : forall T a x, In T (simplices M_1d) ->
  load_1d T (fun k => a * x k) = a ^ 2 * load_1d T x.
Proof. intros. apply dform_homogeneous. Qed.

Lemma kappa_1d_ok : forall T i, In T (simplices M_1d) -> (i <= 1)%nat ->
  kappa_1d (nth i T 0%nat) T <= theta_1d T * r_1d T i.
Proof. intros. unfold kappa_1d, theta_1d, r_1d. lra. Qed.

Example B1_1d : forall tau, inv M_1d kappa_1d tau -> front_causal M_1d (causal_box 1 grads_1d load_1d) tau.
Proof.
  exact (B1_box_causal 1 M_1d wf_1d grads_1d load_1d sum_1d conv_1d hom_1d r_1d theta_1d
           kappa_1d corner_1d kappa_1d_ok).
Qed.
