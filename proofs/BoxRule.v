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
     WEAKENED as to doubles: the model is over the reals; the kernel's
     rounding rd (the two-sum) is left out.  The run predicate [box_run]
     allows any apex in [min(T, tau(v) + eps), ceiling(v)], so a rounded
     apex is covered when eps is the rounded-down rise (delta - u).
   - Theorem B "On a flat front, or any initial front that satisfies I,
     every vertex reaches T, and the number of tents is at most sum over v of
     ceil((T - tau_0(v)) / (delta_v - u))."  [theorem_B_reaches_T]: from a
     front satisfying I with times in [t0, T], a run of pitches of legal
     bases to their ceilings exists that reaches T at every vertex, every
     front of it is causal ([good_run]), and it has at most
     nverts * N tents for any N with N eps >= T - t0 ([box_run_length]:
     EVERY box run, whatever legal base is chosen, has at most that many).
     eps is one positive lower bound of all kappa_{x,T}: WEAKENED from the
     per-vertex sum to nverts * the largest per-vertex count (the counting
     of Theorem1_Termination.v is uniform).  [lowest_is_legal]: a lowest
     vertex is a legal base.  [flat_inv]: a flat front satisfies I.
   Loads: abstract convex, degree-2 homogeneous functions of the gradient
   (BoxCorner.v shows the kernel's load_T -- the maximum of the PSD forms
   speed^2 g^T M g / slope^2 of T's cones, isotropic |g|^2/s^2 included --
   is one).  The cones are the rule cones, fixed during the slab (the
   kernel's tightest cone over [t0(v), T]); a gradient causal at them is
   causal at every cone carried (not modelled).

   Examples: a right triangle (non-acute at the right angle... precisely:
   right-angled, where the paper's Lemma 1 does not apply) with the
   isotropic cone s = 1, r = (1/2, 1, 1), theta = 7/10, kappa = theta r, a
   front satisfying I, causality by B1 and one progress step; the paper's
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

  (** ** Theorem B *)
  Variables (t0 eps : R) (N : nat).
  Hypothesis Heps : 0 < eps.
  Hypothesis HN : Tend - t0 <= INR N * eps.
  (** eps: one positive lower bound of every kappa_{x,T} (so of every delta_v). *)
  Hypothesis Heps_kappa : forall T x, In T (simplices M) -> In x T -> eps <= kappa x T.

  Definition valid (tau : front) : Prop := T1.valid_front (nverts M) t0 Tend tau.

  (** A run of the box rule: each pitch raises a legal base below T to an
      apex between min(T, tau(v) + eps) and the ceiling (the exact ceiling,
      or a rounding of it that keeps a rise of eps). *)
  Fixpoint box_run (tau : front) (ps : list pitch) : Prop :=
    match ps with
    | [] => True
    | (v, t) :: rest =>
        (v < nverts M)%nat /\ legal M tau v /\ tau v < Tend /\
        Rmin Tend (tau v + eps) <= t <= ceiling tau v /\ box_run (raise tau v t) rest
    end.

  (** The run the kernel makes in the reals: every apex is the ceiling. *)
  Fixpoint ceiling_run (tau : front) (ps : list pitch) : Prop :=
    match ps with
    | [] => True
    | (v, t) :: rest =>
        (v < nverts M)%nat /\ legal M tau v /\ tau v < Tend /\ t = ceiling tau v /\
        ceiling_run (raise tau v t) rest
    end.

  Lemma delta_on_star : forall v s, In s (star M v) -> eps <= kappa v s.
  Proof. intros v s Hs. apply star_In in Hs. destruct Hs. apply Heps_kappa; assumption. Qed.

  Lemma ceiling_run_is_box_run : forall ps tau, ceiling_run tau ps -> box_run tau ps.
  Proof.
    induction ps as [|[v t] ps IH]; intros tau H; simpl in *; [exact I|].
    destruct H as [Hv [Hleg [Hlt [Et Hrest]]]]. subst t.
    repeat split; try assumption.
    - apply B3_progress; [exact Hleg|apply delta_on_star].
    - lra.
    - apply IH, Hrest.
  Qed.

  Lemma box_step : forall tau v t, (v < nverts M)%nat -> tau v < Tend ->
    Rmin Tend (tau v + eps) <= t <= ceiling tau v ->
    T1.step (nverts M) Tend eps tau (raise tau v t).
  Proof.
    intros tau v t Hv Hlt [H1 H2]. pose proof (ceiling_le_T tau v).
    exists v, t. split; [exact Hv|]. split; [exact Hlt|]. split; [lra|].
    split; [|intro j; reflexivity].
    destruct (Rle_dec (tau v + eps) Tend) as [Hc|Hc].
    - left. rewrite Rmin_right in H1 by exact Hc. exact H1.
    - right. rewrite Rmin_left in H1 by lra. lra.
  Qed.

  Lemma box_run_run : forall ps tau, box_run tau ps -> T1.run (nverts M) Tend eps tau (length ps).
  Proof.
    induction ps as [|[v t] ps IH]; intros tau H; simpl in *; [constructor|].
    destruct H as [Hv [_ [Hlt [Ht Hrest]]]].
    apply T1.run_cons with (raise tau v t); [apply box_step; assumption|apply IH, Hrest].
  Qed.

  (** The tent bound: every box run from a front in [t0, T] has at most
      nverts * N pitches. *)
  Theorem box_run_length : forall tau ps, valid tau -> box_run tau ps ->
    (length ps <= nverts M * N)%nat.
  Proof.
    intros tau ps Hv Hr.
    exact (T1.run_length_bound (nverts M) t0 Tend eps N Heps HN tau (length ps) Hv
             (box_run_run ps tau Hr)).
  Qed.

  (** Every box run keeps I and the front causal: it is a [good_run]
      (apex strictly above the base, front causal after every tent). *)
  Theorem box_run_good : forall ps tau, inv tau -> valid tau -> box_run tau ps ->
    good_run M causal_box tau ps /\ inv (final_front tau ps) /\ valid (final_front tau ps).
  Proof.
    induction ps as [|[v t] ps IH]; intros tau HI Hv H; simpl in *.
    - split; [exact I|split; assumption].
    - destruct H as [Hvn [Hleg [Hlt [[H1 H2] Hrest]]]].
      assert (Hup : tau v < t).
      { destruct (Rle_dec (tau v + eps) Tend) as [h|h].
        - rewrite Rmin_right in H1 by exact h. lra.
        - rewrite Rmin_left in H1 by lra. lra. }
      assert (HI' : inv (raise tau v t)) by (apply B2_ceiling; [exact HI|lra]).
      assert (Hv' : valid (raise tau v t)).
      { exact (proj1 (T1.step_measure (nverts M) t0 Tend eps N Heps HN tau _ Hv
                        (box_step tau v t Hvn Hlt (conj H1 H2)))). }
      destruct (IH _ HI' Hv' Hrest) as [G [HIf Hvf]].
      split; [|split; assumption].
      split; [exact Hup|]. split; [apply B1_box_causal, HI'|exact G].
  Qed.

  (** Theorem B: from a front satisfying I with times in [t0, T], pitching
      legal bases to their ceilings reaches T at every vertex, every front
      is causal, within nverts * N tents. *)
  Lemma reach_T : forall m tau, (T1.measure (nverts M) t0 Tend eps N tau <= m)%nat ->
    inv tau -> valid tau ->
    exists ps, ceiling_run tau ps /\
      forall v, (v < nverts M)%nat -> final_front tau ps v = Tend.
  Proof.
    induction m as [|m IH]; intros tau Hm HI Hv.
    all: destruct (Nat.eq_dec (nverts M) 0) as [E0|E0].
    1,3: exists []; split; [exact I|intros v Hvn; lia].
    all: destruct (exists_lowest (nverts M - 1) tau) as [j [Hj Hlow]].
    all: destruct (Rlt_le_dec (tau j) Tend) as [Hjt|Hjt].
    2,4: exists []; split; [exact I|]; intros v Hvn; simpl;
         pose proof (Hlow v ltac:(lia)); unfold valid, T1.valid_front in Hv;
         pose proof (Hv v Hvn); lra.
    all: assert (Hleg : legal M tau j)
           by (apply lowest_is_legal; intros u Hu; apply Hlow; lia).
    all: assert (Hprog := B3_progress tau j eps Hleg (delta_on_star j)).
    all: assert (Hjv : (j < nverts M)%nat) by lia.
    all: assert (Hc : Rmin Tend (tau j + eps) <= ceiling tau j <= ceiling tau j) by lra.
    all: pose proof (T1.step_measure (nverts M) t0 Tend eps N Heps HN tau _ Hv
                       (box_step tau j (ceiling tau j) Hjv Hjt Hc)) as [Hv' Hlt].
    - lia.
    - assert (HI' : inv (raise tau j (ceiling tau j))).
      { apply B2_ceiling; [exact HI|]. split; [|lra].
        assert (tau j <= Rmin Tend (tau j + eps)) by (apply Rmin_glb; lra). lra. }
      destruct (IH (raise tau j (ceiling tau j)) ltac:(lia) HI' Hv') as [ps [Hps Hfin]].
      exists ((j, ceiling tau j) :: ps). split; [|exact Hfin].
      simpl. repeat split; assumption.
  Qed.

  Theorem theorem_B_reaches_T : forall tau0, inv tau0 -> valid tau0 ->
    exists ps, ceiling_run tau0 ps /\ box_run tau0 ps /\
      (forall v, (v < nverts M)%nat -> final_front tau0 ps v = Tend) /\
      (length ps <= nverts M * N)%nat /\
      good_run M causal_box tau0 ps /\ front_causal M causal_box (final_front tau0 ps).
  Proof.
    intros tau0 HI Hv.
    destruct (reach_T _ tau0 (le_n _) HI Hv) as [ps [Hc Hfin]].
    pose proof (ceiling_run_is_box_run ps tau0 Hc) as Hb.
    destruct (box_run_good ps tau0 HI Hv Hb) as [G [HIf _]].
    exists ps. repeat split; try assumption.
    - apply (box_run_length tau0); assumption.
    - apply B1_box_causal, HIf.
  Qed.
End Box.
