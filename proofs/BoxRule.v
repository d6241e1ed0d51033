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

(** Theorem B on the example: from tau_rt (times in [0, 1]), with eps = 7/20
    (every kappa >= 7/20) and N = 3 (3 * 7/20 >= 1), a box run reaches 1
    at the three vertices with at most 9 tents, all fronts causal. *)
Example rt_theorem_B :
  exists ps, ceiling_run M_rt kappa_rt 1 tau_rt ps /\
    (forall v, (v < 3)%nat -> final_front tau_rt ps v = 1) /\ (length ps <= 9)%nat /\
    good_run M_rt (causal_box 2 grads_rt load_rt) tau_rt ps.
Proof.
  assert (Hk : forall T x, In T (simplices M_rt) -> In x T -> 7/20 <= kappa_rt x T)
    by (intros T x _ _; unfold kappa_rt; destruct x; lra).
  assert (Hv : valid M_rt 1 0 tau_rt) by (intros i _; unfold tau_rt; destruct i; lra).
  destruct (theorem_B_reaches_T 2 M_rt rt_wf grads_rt load_rt rt_sum rt_conv rt_hom r_rt
              theta_rt kappa_rt rt_corner rt_kappa 1 0 (7/20) 3 ltac:(lra)
              ltac:(simpl; lra) Hk tau_rt rt_inv Hv)
    as [ps [Hc [_ [Hfin [Hlen [G _]]]]]].
  exists ps. split; [exact Hc|]. split; [exact Hfin|]. split; [exact Hlen|exact G].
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
