(* Theorem1_Main.v -- Theorem 1 of Ungor & Sheffer as the paper states it.

   The paper: "Theorem 1 (Verification). The tent-pitching algorithm terminates generating
   a mesh that k-satisfies the cone constraint." (k: the highest node degree of the space
   mesh, Lemma 3.)

   The Coq statement, in words (n = 1 and n = 2; an isotropic cone s >= s0 > 0 that does
   not change in time; in 2D an acute mesh; an initial front that is causal, with times in
   [t0, T]; N any natural number with N * eps >= T - t0, eps the mesh's Lemma 1 constant):
   - there is a run of the algorithm ("pitch a lowest vertex below T to the paper's apex",
     the apex including the cone at the apex: Lemma 2 corrected) that brings every vertex
     to T in at most |V| * N tents, and its space-time mesh k-satisfies the cone
     constraint (Definition 3, with the tents as the groups) with k = the highest node
     degree;
   - every run, whatever legal base it picks at each step, has at most |V| * N tents and
     its mesh k-satisfies the constraint with the same k.
   It is the composition of Theorem1_Verification.theorem1_1d / theorem1_2d (termination,
   progress from Lemma 1, causality from Lemma 2, all proved) and
   Lemma3_KSatisfaction.lemma3_as_stated_1d / _2d (k-satisfaction of any good run).

   Modelling premises beyond the paper's: the space mesh lists no simplex twice, and in 2D
   it is conforming (a facet lies in at most two triangles); in 1D no two segments have the
   same two vertices.  Verdict: holds as stated for n = 1, 2 (stronger: the slab is covered
   and the number of tents is bounded); Lemma 3 shows k = highest degree is false for
   n = 3 (Lemma3_KSatisfaction.degree_k_fails). *)

Require Import Reals Lra List Arith Lia.
Require Import Tents.Model Tents.Lemma1_Global Tents.Theorem1_Verification.
Require Import Tents.Lemma3_KSatisfaction.
Import ListNotations.
Local Open Scope R_scope.

Lemma causal1d_local : forall x s, local (causal1d x s).
Proof.
  intros x s tau tau' sg H C.
  destruct sg as [|a [|b [|c rest]]]; simpl in *; try contradiction.
  rewrite <- (H a), <- (H b) by auto. exact C.
Qed.

Lemma causal2d_local : forall X Y s, local (causal2d X Y s).
Proof.
  intros X Y s tau tau' sg H C.
  destruct sg as [|a [|b [|c [|d rest]]]]; simpl in *; try contradiction.
  rewrite <- (H a), <- (H b), <- (H c) by auto. exact C.
Qed.

Theorem theorem1_as_stated_1d :
  forall M x s s0 t0 T N tau0,
    mesh1d M x -> NoDup (simplices M) -> no_repeated_simplex M ->
    0 < s0 -> (forall v, s0 <= s v) ->
    T - t0 <= INR N * eps1d M x s0 ->
    front_causal M (causal1d x s) tau0 -> in_slab M t0 T tau0 ->
    (exists ps,
       (length ps <= nverts M * N)%nat /\
       (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
       k_satisfies M (causal1d x s) (max_degree M) (tent_mesh M tau0 ps)
         (map (tent_simplices M) (tents_of tau0 ps))) /\
    (forall ps, pitch_run M T (pitch1d M x s T) tau0 ps ->
       (length ps <= nverts M * N)%nat /\
       k_satisfies M (causal1d x s) (max_degree M) (tent_mesh M tau0 ps)
         (map (tent_simplices M) (tents_of tau0 ps))).
Proof.
  intros M x s s0 t0 T N tau0 Hm Hnd Hrep Hs0 Hs HN Hc Hv.
  destruct (theorem1_1d M x s s0 t0 T Hm Hs0 Hs N HN tau0 Hc Hv) as [[ps [_ [Hl [Hf Hg]]]] Hall].
  split.
  - exists ps. split; [exact Hl|]. split; [exact Hf|].
    exact (lemma3_as_stated_1d M _ tau0 ps (proj1 Hm) Hnd Hrep (causal1d_local x s) Hc Hg).
  - intros qs Hr. destruct (Hall qs Hr) as [Hlq Hgq]. split; [exact Hlq|].
    exact (lemma3_as_stated_1d M _ tau0 qs (proj1 Hm) Hnd Hrep (causal1d_local x s) Hc Hgq).
Qed.

Theorem theorem1_as_stated_2d :
  forall M X Y s s0 t0 T N tau0,
    mesh2d M X Y -> conforming M -> NoDup (simplices M) ->
    0 < s0 -> (forall v, s0 <= s v) ->
    T - t0 <= INR N * eps2d M X Y s0 ->
    front_causal M (causal2d X Y s) tau0 -> in_slab M t0 T tau0 ->
    (exists ps,
       (length ps <= nverts M * N)%nat /\
       (forall v, (v < nverts M)%nat -> final_front tau0 ps v = T) /\
       k_satisfies M (causal2d X Y s) (max_degree M) (tent_mesh M tau0 ps)
         (map (tent_simplices M) (tents_of tau0 ps))) /\
    (forall ps, pitch_run M T (pitch2d M X Y s T) tau0 ps ->
       (length ps <= nverts M * N)%nat /\
       k_satisfies M (causal2d X Y s) (max_degree M) (tent_mesh M tau0 ps)
         (map (tent_simplices M) (tents_of tau0 ps))).
Proof.
  intros M X Y s s0 t0 T N tau0 Hm Hconf Hnd Hs0 Hs HN Hc Hv.
  destruct (theorem1_2d M X Y s s0 t0 T Hm Hs0 Hs N HN tau0 Hc Hv)
    as [[ps [_ [Hl [Hf Hg]]]] Hall].
  split.
  - exists ps. split; [exact Hl|]. split; [exact Hf|].
    exact (lemma3_as_stated_2d M _ tau0 ps (proj1 Hm) Hconf Hnd (causal2d_local X Y s) Hc Hg).
  - intros qs Hr. destruct (Hall qs Hr) as [Hlq Hgq]. split; [exact Hlq|].
    exact (lemma3_as_stated_2d M _ tau0 qs (proj1 Hm) Hconf Hnd (causal2d_local X Y s) Hc Hgq).
Qed.

(* ------------------------------------------------------------------ *)
(** * Example: the path 0 - 1 - 2 at x = 0, 1, 2, slope 1, from a flat front to T = 1 *)

Lemma path3_nodup : NoDup (simplices (path_mesh 2)).
Proof.
  simpl. constructor.
  - intros [E|[]]. discriminate.
  - constructor; [intros []|constructor].
Qed.

Lemma path3_no_repeat : no_repeated_simplex (path_mesh 2).
Proof.
  intros s1 s2 H1 H2 I1 I2. simpl in H1, H2.
  destruct H1 as [<-|[<-|[]]]; destruct H2 as [<-|[<-|[]]]; try reflexivity.
  - exfalso. specialize (I1 0%nat (or_introl eq_refl)). simpl in I1. lia.
  - exfalso. specialize (I1 2%nat (or_intror (or_introl eq_refl))). simpl in I1. lia.
Qed.

(** With eps = 1 (N = 1), the slab [0, 1] is covered in at most 3 tents, by a mesh whose
    groups (the tents) have at most 2 simplices each -- the highest degree of the path --
    and whose outside faces are causal or on the domain's boundary. *)
Example theorem1_path3 :
  max_degree (path_mesh 2) = 2%nat /\
  exists ps, (length ps <= 3)%nat /\
    (forall v, (v < 3)%nat -> final_front (fun _ => 0) ps v = 1) /\
    k_satisfies (path_mesh 2) (causal1d INR (fun _ => 1)) 2 (tent_mesh (path_mesh 2) (fun _ => 0) ps)
      (map (tent_simplices (path_mesh 2)) (tents_of (fun _ => 0) ps)).
Proof.
  assert (Hk : max_degree (path_mesh 2) = 2%nat) by (vm_compute; reflexivity).
  split; [exact Hk|].
  assert (HN : 1 - 0 <= INR 1 * eps1d (path_mesh 2) INR 1) by (rewrite eps1d_path; simpl; lra).
  assert (Hv : in_slab (path_mesh 2) 0 1 (fun _ => 0)) by (intros i _; lra).
  destruct (theorem1_as_stated_1d (path_mesh 2) INR (fun _ => 1) 1 0 1 1%nat (fun _ => 0)
              (path_mesh1d 2) path3_nodup path3_no_repeat Rlt_0_1 (fun _ => Rle_refl 1)
              HN flat_causal Hv) as [[ps [Hl [Hf Hks]]] _].
  rewrite Hk in Hks. exists ps. simpl in Hl. auto.
Qed.
