(* Theorem1_Verification.v -- Theorem 1 (Verification) of Ungor & Sheffer,
   termination with progress PROVED, on the shared model Model.v.

   Paper, Theorem 1: "The tent-pitching algorithm terminates generating a
   mesh that k-satisfies the cone constraint."  Section 3.3: "the algorithm
   chooses a legal base node to pitch a tent on.  Such a node always exists,
   since the lowest node on the front is always legal."  Lemma 1's proof:
   "Since at every iteration the mesh nodes advance at least this amount in
   the time axis, the tent-pitching algorithm eventually fills the space."

   Part 1, abstract pitch (Section Abstract).  A mesh M (well_formed dim M:
   the vertices of its simplices are < nverts M), a causality predicate
   causal_on, a slab [t0, T], eps > 0 and a pitch function
   apex : front -> vertex -> R with the contract of Lemmas 1 and 2
   ([pitch_contract]): for a causal front with times in [t0, T] and a legal
   p < nverts with tau p < T,
       tau p < apex tau p <= T,  apex tau p >= min(T, tau p + eps),
       raise tau p (apex tau p) is causal.
   - [lowest_is_legal], [legal_base_exists]: a lowest vertex among
     0..nverts-1 is a legal base (Definition 6); if some vertex is below T,
     a legal base below T exists (the lowest one).  Proved, not assumed.
   - [pitch_run tau ps]: ps is a run of the algorithm: every pitch (p, t)
     has p < nverts, p legal, tau p < T and t = apex tau p (any legal base,
     in any order).
   - [every_run_bounded]: for every N with N * eps >= T - t0, every run
     has at most nverts * N pitches (via Theorem1_Termination's measure and
     run_length_bound); [every_run_good]: every run is a good_run (Model.v:
     each apex above its base, every front causal), the hypothesis Lemma 3's
     k-satisfaction consumes.
   - [stuck_means_done]: a run that cannot be continued (no legal base
     below T) has every vertex at T.
   - [theorem1_terminates]: the loop "take a lowest vertex, raise it to
     apex" ([lowest_loop]) gives a run ps with length ps <= nverts * N,
     final_front tau0 ps v = T for every v < nverts, and
     good_run M causal_on tau0 ps.

   Part 2, 1D, closed (Section OneD): with the pitch pitch1d and
   eps1d = s0 * shortest segment of Lemma1_Global.v, the contract is proved
   ([pitch1d_contract]), so [theorem1_1d] holds with no abstract contract
   left: on a 1D mesh with a cone s >= s0 > 0 and a causal initial front in
   [t0, T], the lowest-vertex loop covers the slab [t0, T] in at most
   nverts * N tents, each tent above its base and every front causal;
   every run of legal pitches has at most nverts * N tents;
   [theorem1_1d_up] with N = Z.to_nat (up ((T - t0) / eps1d)).
   [example_path3]: path_mesh 2 (3 vertices at 0, 1, 2), s = 1, T = 1,
   tau0 = 0: eps1d = 1, N = 1, a run of <= 3 tents reaches T; and
   [example_path3_tight]: every run reaching T has >= 3 tents, so the
   bound 3 is attained ([covering_needs_n]: a covering run pitches every
   vertex that starts below T).

   Part 3, 2D, closed (Section TwoD): with pitch2d and eps2d of
   Lemma1_Global.v (acute triangle mesh, isotropic time-independent cone
   s >= s0 > 0, front causal when the gradient on each triangle is within
   the smallest constraint of its vertices), [pitch2d_contract] is proved
   from lemma12_mesh_2d, and [theorem1_2d], [theorem1_2d_up] are the same
   statements as in 1D.  [example_tri1]: the one-triangle mesh
   (0,0) (2,0) (1,2), s = 1, slab [0, 1], flat front 0: a run of at most
   3 * Z.to_nat (up (1 / eps2d)) tents covers the slab; [example_tri1_N2]:
   with eps2d >= 1/2, N = 2, a covering run of <= 6 tents exists and every
   covering run has >= 3.

   Verdict: termination holds as stated, n = 1 and n = 2 closed (no
   abstract contract left), and for any dimension given the contract of
   Lemmas 1 and 2.  Stronger than "terminates": the run covers the whole
   slab (every vertex reaches T), within nverts * ceil((T - t0)/eps) tents,
   and every run of legal pitches in any order obeys the same bound.  The
   "k-satisfies" half is not in this file: it is the good_run output, which
   is what the Lemma 3 helper's theorem takes.  The mesh is modelled as the
   list of pitches of the run (Model.tents_of / tent_mesh); the paper's
   unbounded time axis is replaced by the slab [t0, T] (the kernel's
   pitch_slab).  Not covered: n = 3, anisotropic or time-dependent cones. *)

Require Import Reals Lra Lia List Arith.
Require Import Tents.Model Tents.Lemma1_Global.
Require Tents.Theorem1_Termination Tents.ApexFormula.
Module T1 := Tents.Theorem1_Termination.
Import ListNotations.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * The lowest vertex *)

Fixpoint lowest_from (tau : front) (best : vertex) (l : list vertex) : vertex :=
  match l with
  | [] => best
  | v :: r => lowest_from tau (if Rlt_dec (tau v) (tau best) then v else best) r
  end.

(** a lowest vertex among 0..n-1 (the first one found) *)
Definition lowest (n : nat) (tau : front) : vertex := lowest_from tau 0%nat (seq 0 n).

Lemma lowest_from_spec : forall tau l best,
  In (lowest_from tau best l) (best :: l) /\
  forall v, In v (best :: l) -> tau (lowest_from tau best l) <= tau v.
Proof.
  intros tau l. induction l as [|a l IH]; intro best; simpl.
  - split; [left; reflexivity|]. intros v [E|[]]. subst. lra.
  - set (b' := if Rlt_dec (tau a) (tau best) then a else best).
    destruct (IH b') as [Hin Hmin].
    assert (Hb' : b' = a \/ b' = best) by (unfold b'; destruct Rlt_dec; auto).
    assert (Hle : tau b' <= tau a /\ tau b' <= tau best)
      by (unfold b'; destruct Rlt_dec; lra).
    split.
    + destruct Hin as [E|Hin].
      * rewrite <- E. destruct Hb' as [->| ->]; auto.
      * auto.
    + intros v [E|[E|Hv]].
      * subst v. pose proof (Hmin b' (or_introl eq_refl)). lra.
      * subst v. pose proof (Hmin b' (or_introl eq_refl)). lra.
      * apply Hmin. right. exact Hv.
Qed.

Lemma lowest_lt : forall n tau, (0 < n)%nat -> (lowest n tau < n)%nat.
Proof.
  intros n tau Hn. destruct (lowest_from_spec tau (seq 0 n) 0%nat) as [Hin _].
  unfold lowest. destruct Hin as [E|Hin]; [rewrite <- E; exact Hn|].
  apply in_seq in Hin. lia.
Qed.

Lemma lowest_min : forall n tau v, (v < n)%nat -> tau (lowest n tau) <= tau v.
Proof.
  intros n tau v Hv. destruct (lowest_from_spec tau (seq 0 n) 0%nat) as [_ Hmin].
  apply Hmin. right. apply in_seq. lia.
Qed.

(* ------------------------------------------------------------------ *)
(** * Part 1: Theorem 1 for an abstract pitch with the contract of Lemmas 1, 2 *)

Section Abstract.
  Variable M : space_mesh.
  Variable dim : nat.
  Hypothesis Hwf : well_formed dim M.
  Variable causal_on : front -> simplex -> Prop.
  Variables t0 T eps : R.
  Hypothesis Heps : 0 < eps.
  Variable apex : front -> vertex -> R.

  (** all times of the front (on the vertices 0..nverts-1) in [t0, T] *)
  Definition in_slab (tau : front) : Prop := T1.valid_front (nverts M) t0 T tau.

  (** What Lemmas 1 and 2 give a pitch *)
  Definition pitch_contract : Prop :=
    forall tau p, front_causal M causal_on tau -> in_slab tau ->
      (p < nverts M)%nat -> legal M tau p -> tau p < T ->
      tau p < apex tau p /\ apex tau p <= T /\
      Rmin T (tau p + eps) <= apex tau p /\
      front_causal M causal_on (raise tau p (apex tau p)).

  Hypothesis Hapex : pitch_contract.

  (** Definition 6 / Section 3.3: the lowest vertex is a legal base *)
  Theorem lowest_is_legal : forall tau, legal M tau (lowest (nverts M) tau).
  Proof.
    intros tau q [_ [sg [Hin [_ Hq]]]].
    apply lowest_min. exact (proj2 (proj2 (Hwf sg Hin)) q Hq).
  Qed.

  Theorem legal_base_exists : forall tau,
    (exists v, (v < nverts M)%nat /\ tau v < T) ->
    exists p, (p < nverts M)%nat /\ legal M tau p /\ tau p < T.
  Proof.
    intros tau [v [Hv HT]]. exists (lowest (nverts M) tau).
    split; [apply lowest_lt; lia|]. split; [apply lowest_is_legal|].
    pose proof (lowest_min (nverts M) tau v Hv). lra.
  Qed.

  (** a run of the algorithm: legal bases below T, raised to the apex *)
  Fixpoint pitch_run (tau : front) (ps : list pitch) : Prop :=
    match ps with
    | [] => True
    | (p, t) :: rest =>
        (p < nverts M)%nat /\ legal M tau p /\ tau p < T /\ t = apex tau p /\
        pitch_run (raise tau p t) rest
    end.

  Lemma pitch_step : forall tau p, front_causal M causal_on tau -> in_slab tau ->
    (p < nverts M)%nat -> legal M tau p -> tau p < T ->
    T1.step (nverts M) T eps tau (raise tau p (apex tau p)) /\
    front_causal M causal_on (raise tau p (apex tau p)).
  Proof.
    intros tau p Hc Hv Hp Hl HT.
    destruct (Hapex tau p Hc Hv Hp Hl HT) as [H1 [H2 [H3 H4]]].
    split; [|exact H4].
    exists p, (apex tau p). split; [exact Hp|]. split; [exact HT|]. split; [exact H2|].
    split; [|intro j; reflexivity].
    unfold Rmin in H3. destruct Rle_dec; [right; lra|left; lra].
  Qed.

  Lemma pitch_in_slab : forall tau p, front_causal M causal_on tau -> in_slab tau ->
    (p < nverts M)%nat -> legal M tau p -> tau p < T ->
    in_slab (raise tau p (apex tau p)).
  Proof.
    intros tau p Hc Hv Hp Hl HT j Hj.
    destruct (Hapex tau p Hc Hv Hp Hl HT) as [H1 [H2 _]].
    unfold raise. destruct (Nat.eqb j p) eqn:E; [|apply Hv, Hj].
    destruct (Hv p Hp). lra.
  Qed.

  Lemma pitch_run_invariant : forall ps tau,
    front_causal M causal_on tau -> in_slab tau -> pitch_run tau ps ->
    T1.run (nverts M) T eps tau (length ps) /\ good_run M causal_on tau ps /\
    front_causal M causal_on (final_front tau ps) /\ in_slab (final_front tau ps).
  Proof.
    induction ps as [|[p t] ps IH]; intros tau Hc Hv Hr; simpl.
    - split; [constructor|]. auto.
    - destruct Hr as [Hp [Hl [HT [-> Hr]]]].
      destruct (pitch_step tau p Hc Hv Hp Hl HT) as [Hs Hc'].
      pose proof (pitch_in_slab tau p Hc Hv Hp Hl HT) as Hv'.
      destruct (IH _ Hc' Hv' Hr) as [R1 [R2 [R3 R4]]].
      split; [apply T1.run_cons with (raise tau p (apex tau p)); assumption|].
      split; [|auto].
      split; [exact (proj1 (Hapex tau p Hc Hv Hp Hl HT))|]. auto.
  Qed.

  (** every run is good: each apex above its base, every front causal *)
  Theorem every_run_good : forall tau ps,
    front_causal M causal_on tau -> in_slab tau -> pitch_run tau ps ->
    good_run M causal_on tau ps.
  Proof. intros tau ps Hc Hv Hr. apply (pitch_run_invariant ps tau Hc Hv Hr). Qed.

  (** a run that cannot go on has covered the slab *)
  Theorem stuck_means_done : forall tau ps,
    front_causal M causal_on tau -> in_slab tau -> pitch_run tau ps ->
    ~ (exists p, (p < nverts M)%nat /\ legal M (final_front tau ps) p /\
                 final_front tau ps p < T) ->
    forall v, (v < nverts M)%nat -> final_front tau ps v = T.
  Proof.
    intros tau ps Hc Hv Hr Hstuck v Hvn.
    destruct (pitch_run_invariant ps tau Hc Hv Hr) as [_ [_ [_ Hv']]].
    destruct (Hv' v Hvn) as [_ Hle].
    destruct (Rlt_dec (final_front tau ps v) T) as [Hlt|Hge]; [|lra].
    exfalso. apply Hstuck. apply legal_base_exists. exists v. auto.
  Qed.

  Section WithN.
    Variable N : nat.
    Hypothesis HN : T - t0 <= INR N * eps.

    (** Theorem 1, the bound: every run has at most nverts * N tents *)
    Theorem every_run_bounded : forall tau ps,
      front_causal M causal_on tau -> in_slab tau -> pitch_run tau ps ->
      (length ps <= nverts M * N)%nat.
    Proof.
      intros tau ps Hc Hv Hr.
      apply (T1.run_length_bound (nverts M) t0 T eps N Heps HN tau); [exact Hv|].
      apply (pitch_run_invariant ps tau Hc Hv Hr).
    Qed.

    (** the algorithm: a lowest vertex, while it is below T *)
    Fixpoint lowest_loop (fuel : nat) (tau : front) : list pitch :=
      match fuel with
      | O => []
      | S f =>
          let p := lowest (nverts M) tau in
          match lt_dec p (nverts M), Rlt_dec (tau p) T with
          | left _, left _ => (p, apex tau p) :: lowest_loop f (raise tau p (apex tau p))
          | _, _ => []
          end
      end.

    Lemma lowest_loop_run : forall fuel tau,
      front_causal M causal_on tau -> in_slab tau -> pitch_run tau (lowest_loop fuel tau).
    Proof.
      induction fuel as [|f IH]; intros tau Hc Hv; simpl; [exact I|].
      destruct lt_dec as [Hp|Hp]; [|exact I]. destruct Rlt_dec as [HT|HT]; [|exact I].
      simpl. pose proof (lowest_is_legal tau) as Hl.
      destruct (pitch_step _ _ Hc Hv Hp Hl HT) as [Hs Hc'].
      destruct (T1.step_measure _ _ _ _ N Heps HN _ _ Hv Hs) as [Hv' _].
      split; [exact Hp|]. split; [exact Hl|]. split; [exact HT|]. split; [reflexivity|].
      apply IH; assumption.
    Qed.

    Lemma lowest_loop_length : forall fuel tau, (length (lowest_loop fuel tau) <= fuel)%nat.
    Proof.
      induction fuel as [|f IH]; intro tau; simpl; [lia|].
      destruct lt_dec; [|simpl; lia]. destruct Rlt_dec; simpl; [|lia].
      specialize (IH (raise tau (lowest (nverts M) tau) (apex tau (lowest (nverts M) tau)))). lia.
    Qed.

    Lemma sum_ge_elt : forall (f : nat -> nat) l a, In a l -> (f a <= list_sum (map f l))%nat.
    Proof.
      intros f l. induction l as [|b l IH]; intros a Ha; simpl in *; [contradiction|].
      destruct Ha as [<-|Ha]; [lia|]. specialize (IH a Ha). lia.
    Qed.

    Lemma lowest_loop_complete : forall fuel tau,
      front_causal M causal_on tau -> in_slab tau ->
      (T1.measure (nverts M) t0 T eps N tau <= fuel)%nat ->
      forall v, (v < nverts M)%nat -> final_front tau (lowest_loop fuel tau) v = T.
    Proof.
      induction fuel as [|f IH]; intros tau Hc Hv Hm v Hvn.
      - simpl. destruct (Hv v Hvn) as [H1 H2].
        destruct (Rlt_dec (tau v) T) as [Hlt|]; [|lra]. exfalso.
        pose proof (T1.budget_pos t0 T eps N Heps HN (tau v) (conj H1 Hlt)).
        pose proof (sum_ge_elt (fun i => T1.budget t0 T eps N (tau i)) (seq 0 (nverts M)) v
                      (proj2 (in_seq _ _ _) (conj (Nat.le_0_l v) Hvn))).
        unfold T1.measure in Hm. lia.
      - simpl. destruct lt_dec as [Hp|Hp].
        + destruct Rlt_dec as [HT|HT].
          * simpl. pose proof (lowest_is_legal tau) as Hl.
            destruct (pitch_step _ _ Hc Hv Hp Hl HT) as [Hs Hc'].
            destruct (T1.step_measure _ _ _ _ N Heps HN _ _ Hv Hs) as [Hv' Hlt].
            apply IH; [exact Hc'|exact Hv'|lia|exact Hvn].
          * simpl. pose proof (lowest_min (nverts M) tau v Hvn). destruct (Hv v Hvn). lra.
        + exfalso. apply Hp. apply lowest_lt. lia.
    Qed.

    (** Theorem 1 (termination), progress proved: the lowest-vertex loop
        covers the slab within nverts * N tents, and its run is good *)
    Theorem theorem1_terminates : forall tau0,
      front_causal M causal_on tau0 -> in_slab tau0 ->
      exists ps, pitch_run tau0 ps /\ (length ps <= nverts M * N)%nat /\
        (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
        good_run M causal_on tau0 ps.
    Proof.
      intros tau0 Hc Hv. exists (lowest_loop (nverts M * N) tau0).
      pose proof (lowest_loop_run (nverts M * N) tau0 Hc Hv) as Hr.
      split; [exact Hr|]. split; [apply lowest_loop_length|]. split.
      - apply lowest_loop_complete; [exact Hc|exact Hv|]. apply T1.measure_le.
      - apply every_run_good; assumption.
    Qed.
  End WithN.
End Abstract.

(** the ceiling: N = Z.to_nat (up ((T - t0) / eps)) satisfies N * eps >= T - t0 *)
Lemma up_bound : forall t0 T eps, 0 < eps -> t0 <= T ->
  T - t0 <= INR (Z.to_nat (up ((T - t0) / eps))) * eps.
Proof.
  intros t0 T eps Heps HT.
  destruct (archimed ((T - t0) / eps)) as [A1 _].
  assert (Hq0 : 0 <= (T - t0) / eps) by (unfold Rdiv; apply Rle_mult_inv_pos; lra).
  assert (Hz : (0 < up ((T - t0) / eps))%Z) by (apply lt_IZR; lra).
  rewrite INR_IZR_INZ, Z2Nat.id by lia.
  apply (Rmult_lt_compat_r eps) in A1; [|exact Heps].
  unfold Rdiv in A1. rewrite Rmult_assoc, Rinv_l, Rmult_1_r in A1 by lra. lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Part 2: Theorem 1 in 1D, closed *)

Section OneD.
  Variable M : space_mesh.
  Variables x s : vertex -> R.
  Variables s0 t0 T : R.
  Hypothesis Hmesh : mesh1d M x.
  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall v, s0 <= s v.

  Theorem pitch1d_contract :
    pitch_contract M (causal1d x s) t0 T (eps1d M x s0) (pitch1d M x s T).
  Proof.
    intros tau p Hc _ _ Hl HT.
    destruct (lemma1_global_1d M x s s0 T Hmesh Hs0 Hs tau p Hl HT) as [H1 [H2 H3]].
    split; [exact H1|]. split; [exact H2|]. split; [exact H3|].
    apply (lemma2_1d M x s s0 T Hmesh Hs0 Hs); assumption.
  Qed.

  (** Theorem 1 in 1D: the lowest-vertex loop covers the slab within
      nverts * N tents, every tent above its base and every front causal;
      every run of legal pitches has at most nverts * N tents *)
  Theorem theorem1_1d : forall N, T - t0 <= INR N * eps1d M x s0 ->
    forall tau0, front_causal M (causal1d x s) tau0 -> in_slab M t0 T tau0 ->
      (exists ps, pitch_run M T (pitch1d M x s T) tau0 ps /\
         (length ps <= nverts M * N)%nat /\
         (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
         good_run M (causal1d x s) tau0 ps) /\
      (forall ps, pitch_run M T (pitch1d M x s T) tau0 ps ->
         (length ps <= nverts M * N)%nat /\ good_run M (causal1d x s) tau0 ps).
  Proof.
    intros N HN tau0 Hc Hv.
    pose proof (eps1d_pos M x s0 Hmesh Hs0) as He.
    pose proof (proj1 Hmesh) as Hwf.
    split.
    - exact (theorem1_terminates M 1 Hwf _ t0 T _ He _ pitch1d_contract N HN tau0 Hc Hv).
    - intros ps Hr. split.
      + exact (every_run_bounded M _ t0 T _ He _ pitch1d_contract N HN tau0 ps Hc Hv Hr).
      + exact (every_run_good M _ t0 T _ _ pitch1d_contract tau0 ps Hc Hv Hr).
  Qed.

  Theorem theorem1_1d_up : t0 <= T ->
    forall tau0, front_causal M (causal1d x s) tau0 -> in_slab M t0 T tau0 ->
      exists ps, pitch_run M T (pitch1d M x s T) tau0 ps /\
        (length ps <= nverts M * Z.to_nat (up ((T - t0) / eps1d M x s0)))%nat /\
        (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
        good_run M (causal1d x s) tau0 ps.
  Proof.
    intros Ht tau0 Hc Hv.
    pose proof (eps1d_pos M x s0 Hmesh Hs0) as He.
    apply (theorem1_1d _ (up_bound t0 T _ He Ht) tau0 Hc Hv).
  Qed.
End OneD.

(* ------------------------------------------------------------------ *)
(** * Examples *)

(** a vertex whose time changed was pitched *)
Lemma changed_is_pitched : forall ps tau v,
  final_front tau ps v <> tau v -> In v (map fst ps).
Proof.
  induction ps as [|[p t] ps IH]; intros tau v H; simpl in *; [congruence|].
  destruct (Nat.eq_dec v p) as [E|E]; [left; auto|right].
  apply (IH (raise tau p t)). rewrite raise_other by exact E. exact H.
Qed.

(** path 0 - 1 - 2 at x = 0, 1, 2; s = 1; slab [0, 1]; flat front 0 *)
Notation path3 := (path_mesh 2).

Lemma flat_causal : front_causal path3 (causal1d INR (fun _ => 1)) (fun _ => 0).
Proof.
  intros sg Hin. simpl in Hin.
  destruct Hin as [<-|[<-|[]]]; simpl; rewrite Rminus_0_r, Rabs_R0;
    apply Rmult_le_pos; try apply Rabs_pos; unfold Rmin; destruct Rle_dec; lra.
Qed.

Example example_path3 :
  eps1d path3 INR 1 = 1 /\
  exists ps, pitch_run path3 1 (pitch1d path3 INR (fun _ => 1) 1) (fun _ => 0) ps /\
    (length ps <= 3)%nat /\
    (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) /\
    good_run path3 (causal1d INR (fun _ => 1)) (fun _ => 0) ps.
Proof.
  split; [exact eps1d_path|].
  assert (HN : 1 - 0 <= INR 1 * eps1d path3 INR 1) by (rewrite eps1d_path; simpl; lra).
  assert (Hv : in_slab path3 0 1 (fun _ => 0)) by (intros i _; lra).
  destruct (theorem1_1d path3 INR (fun _ => 1) 1 0 1 (path_mesh1d 2) Rlt_0_1
              (fun _ => Rle_refl 1) 1%nat HN (fun _ => 0) flat_causal Hv)
    as [[ps [H1 [H2 [H3 H4]]]] _].
  exists ps. simpl in H2. auto.
Qed.

(** a run that brings the vertices 0..n-1 from below T to T has at least
    n tents (each of them is pitched) *)
Lemma covering_needs_n : forall n T (tau0 : front) ps,
  (forall v, (v < n)%nat -> tau0 v < T) ->
  (forall v, (v < n)%nat -> final_front tau0 ps v = T) -> (n <= length ps)%nat.
Proof.
  intros n T tau0 ps Hlow H.
  assert (Hin : forall v, (v < n)%nat -> In v (map fst ps)).
  { intros v Hv. apply (changed_is_pitched ps tau0). rewrite (H v Hv).
    pose proof (Hlow v Hv). lra. }
  replace (length ps) with (length (map fst ps)) by apply map_length.
  rewrite <- (seq_length n 0).
  apply (NoDup_incl_length (l := seq 0 n)); [apply seq_NoDup|].
  intros v Hv. apply in_seq in Hv. apply Hin. lia.
Qed.

(** the bound 3 = nverts * N is attained: a run that brings all three
    vertices from 0 to 1 pitches each of them *)
Example example_path3_tight : forall ps : list pitch,
  (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) -> (3 <= length ps)%nat.
Proof. intros ps H. apply (covering_needs_n 3 1 (fun _ => 0) ps); [intros; lra|exact H]. Qed.

(* ------------------------------------------------------------------ *)
(** * Part 3: Theorem 1 in 2D, closed (acute triangle mesh, isotropic cone) *)

Section TwoD.
  Variable M : space_mesh.
  Variables X Y s : vertex -> R.
  Variables s0 t0 T : R.
  Hypothesis Hmesh : mesh2d M X Y.
  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall v, s0 <= s v.

  Theorem pitch2d_contract :
    pitch_contract M (causal2d X Y s) t0 T (eps2d M X Y s0) (pitch2d M X Y s T).
  Proof.
    intros tau p Hc _ _ Hl HT.
    exact (lemma12_mesh_2d M X Y s s0 T Hmesh Hs0 Hs tau p Hc Hl HT).
  Qed.

  (** Theorem 1 in 2D: the lowest-vertex loop covers the slab within
      nverts * N tents, every tent above its base and every front causal;
      every run of legal pitches has at most nverts * N tents *)
  Theorem theorem1_2d : forall N, T - t0 <= INR N * eps2d M X Y s0 ->
    forall tau0, front_causal M (causal2d X Y s) tau0 -> in_slab M t0 T tau0 ->
      (exists ps, pitch_run M T (pitch2d M X Y s T) tau0 ps /\
         (length ps <= nverts M * N)%nat /\
         (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
         good_run M (causal2d X Y s) tau0 ps) /\
      (forall ps, pitch_run M T (pitch2d M X Y s T) tau0 ps ->
         (length ps <= nverts M * N)%nat /\ good_run M (causal2d X Y s) tau0 ps).
  Proof.
    intros N HN tau0 Hc Hv.
    pose proof (eps2d_pos M X Y s0 Hmesh Hs0) as He.
    pose proof (proj1 Hmesh) as Hwf.
    split.
    - exact (theorem1_terminates M 2 Hwf _ t0 T _ He _ pitch2d_contract N HN tau0 Hc Hv).
    - intros ps Hr. split.
      + exact (every_run_bounded M _ t0 T _ He _ pitch2d_contract N HN tau0 ps Hc Hv Hr).
      + exact (every_run_good M _ t0 T _ _ pitch2d_contract tau0 ps Hc Hv Hr).
  Qed.

  Theorem theorem1_2d_up : t0 <= T ->
    forall tau0, front_causal M (causal2d X Y s) tau0 -> in_slab M t0 T tau0 ->
      exists ps, pitch_run M T (pitch2d M X Y s T) tau0 ps /\
        (length ps <= nverts M * Z.to_nat (up ((T - t0) / eps2d M X Y s0)))%nat /\
        (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
        good_run M (causal2d X Y s) tau0 ps.
  Proof.
    intros Ht tau0 Hc Hv.
    pose proof (eps2d_pos M X Y s0 Hmesh Hs0) as He.
    apply (theorem1_2d _ (up_bound t0 T _ He Ht) tau0 Hc Hv).
  Qed.
End TwoD.

(** the one-triangle mesh (0,0) (2,0) (1,2) of Lemma1_Global, s = 1,
    slab [0, 1], flat front 0: a run of at most
    3 * ceil(1 / eps2d) tents covers the slab *)
Lemma tri1_flat_causal :
  front_causal tri1 (causal2d tri1_X tri1_Y (fun _ => 1)) (fun _ => 0).
Proof.
  intros sg [<-|[]]. simpl. unfold ApexFormula.causal2, ApexFormula.gx, ApexFormula.gy.
  unfold Rdiv. rewrite !Rminus_0_r, !Rmult_0_l, !Rminus_0_r.
  replace ((0 - 0) * 0) with 0 by ring. rewrite !Rmult_0_l.
  unfold smin3, Rmin. repeat destruct Rle_dec; lra.
Qed.

Example example_tri1 :
  exists ps, pitch_run tri1 1 (pitch2d tri1 tri1_X tri1_Y (fun _ => 1) 1) (fun _ => 0) ps /\
    (length ps <= 3 * Z.to_nat (up ((1 - 0) / eps2d tri1 tri1_X tri1_Y 1)))%nat /\
    (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) /\
    good_run tri1 (causal2d tri1_X tri1_Y (fun _ => 1)) (fun _ => 0) ps.
Proof.
  apply (theorem1_2d_up tri1 tri1_X tri1_Y (fun _ => 1) 1 0 1 tri1_mesh2d Rlt_0_1
           (fun _ => Rle_refl 1) ltac:(lra) (fun _ => 0) tri1_flat_causal).
  intros i _. lra.
Qed.

(** with the bound eps2d >= 1/2 (Lemma1_Global.eps2d_tri1_ge), N = 2: a run
    of at most 3 * 2 = 6 tents covers the slab [0, 1]; and every covering
    run has at least 3 *)
Example example_tri1_N2 :
  (exists ps, pitch_run tri1 1 (pitch2d tri1 tri1_X tri1_Y (fun _ => 1) 1) (fun _ => 0) ps /\
    (length ps <= 6)%nat /\
    (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) /\
    good_run tri1 (causal2d tri1_X tri1_Y (fun _ => 1)) (fun _ => 0) ps) /\
  (forall ps, (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) ->
     (3 <= length ps)%nat).
Proof.
  split.
  - assert (HN : 1 - 0 <= INR 2 * eps2d tri1 tri1_X tri1_Y 1)
      by (pose proof eps2d_tri1_ge; simpl; lra).
    destruct (theorem1_2d tri1 tri1_X tri1_Y (fun _ => 1) 1 0 1 tri1_mesh2d Rlt_0_1
                (fun _ => Rle_refl 1) 2%nat HN (fun _ => 0) tri1_flat_causal
                ltac:(intros i _; lra)) as [[ps [H1 [H2 [H3 H4]]]] _].
    exists ps. simpl in H2. auto.
  - intros ps H. apply (covering_needs_n 3 1 (fun _ => 0) ps); [intros; lra|exact H].
Qed.
