(* Examples_Classic.v -- one concrete instance for each theorem of the first round's files
   (ApexFormula.v, Lemma1_Validity.v, Lemma2_ConeSatisfaction.v, CertifierOrder.v): every
   hypothesis is discharged on concrete numbers, and the conclusion says something one can
   check by hand.  A statement whose hypotheses cannot all be met would fail here.

   The triangle used throughout: facet e = (q1, q2) = ((0,0), (2,0)), base p = (1,2),
   acute (angles at q1, q2, p have positive dot products 2, 2, 3); the front is flat at 0
   and the slope bound is s = 1.  Then det = 4, |e|^2 = 4, the foot of p is F = (1,0)
   (a1 = a2 = 1/2), w = |p - F| = 2, grad phi_e = 0 and the facet's apex is
   T_e = phi_e(F) + w sqrt(s^2 - 0) = 2. *)

Require Import Reals Lra Psatz List Arith Lia.
Require Import Tents.ApexFormula Tents.Lemma1_Validity Tents.Lemma2_ConeSatisfaction.
Require Import Tents.CertifierOrder.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Definition 5 in 1D: q at x = 0 with time 0, p at x = 1, slope 1 *)

(** The apex is at time 1, and no time above it is causal (here 3/2). *)
Example apex_1d_instance :
  apex1 0 1 0 1 = 1 /\ causal1 0 1 0 1 1 /\ ~ causal1 0 1 0 1 (3 / 2).
Proof.
  assert (Hw : apex1 0 1 0 1 = 1).
  { unfold apex1, w1. rewrite Rminus_0_r, Rabs_R1. ring. }
  destruct (apex1_largest_causal 0 1 0 1 ltac:(lra) ltac:(lra)) as [Hc Hmax].
  rewrite Hw in Hc, Hmax. split; [exact Hw|]. split; [exact Hc|].
  intro H. specialize (Hmax _ H). lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Definition 5 in 2D, Lemma 1 (per facet) on the acute triangle above *)

Lemma sqrt_4 : sqrt 4 = 2.
Proof. replace 4 with (2 * 2) by ring. apply sqrt_square. lra. Qed.

Lemma example_det : det 0 0 2 0 1 2 = 4.
Proof. unfold det, ux, uy, vx, vy. ring. Qed.

Lemma example_w : w 0 0 2 0 1 2 = 2.
Proof.
  unfold w. rewrite example_det. unfold L2, ux, uy.
  replace ((2 - 0) * (2 - 0) + (0 - 0) * (0 - 0)) with 4 by ring.
  rewrite sqrt_4, Rabs_right by lra. field.
Qed.

Lemma example_T_e : T_e 0 0 2 0 1 2 0 0 1 = 2.
Proof.
  unfold T_e. rewrite example_w. unfold phiF, gradphi2.
  replace (1 ^ 2 - (0 - 0) ^ 2 / L2 0 0 2 0) with 1.
  - rewrite sqrt_1. ring.
  - unfold L2, ux, uy. field.
Qed.

(** The facet's apex is 2, and nothing above it is causal. *)
Example apex_2d_instance :
  T_e 0 0 2 0 1 2 0 0 1 = 2 /\ causal2 0 0 2 0 1 2 0 0 1 2 /\
  forall t, causal2 0 0 2 0 1 2 0 0 1 t -> t <= 2.
Proof.
  assert (Hd : det 0 0 2 0 1 2 <> 0) by (rewrite example_det; lra).
  assert (HG : gradphi2 0 0 2 0 0 0 <= 1 ^ 2) by (unfold gradphi2; unfold Rdiv; nra).
  destruct (apex_is_largest_causal 0 0 2 0 1 2 0 0 Hd 1 ltac:(lra) HG) as [Hc Hmax].
  rewrite example_T_e in Hc, Hmax. split; [exact example_T_e|split; assumption].
Qed.

Example triangle_acute : acute 0 0 2 0 1 2.
Proof.
  unfold acute, angle_q1_acute, angle_q2_acute, angle_p_acute. lra.
Qed.

(** Lemma 1 per facet: the apex rises at least min(a1, a2) delta s = 1/2 * 2 * 1 = 1
    above the base (here it rises 2), with delta = 2 <= w = 2 and delta <= |e| = 2. *)
Example lemma1_facet_instance :
  Rmin (a1 0 0 2 0 1 2) (a2 0 0 2 0 1 2) = 1 / 2 /\
  1 <= T_e 0 0 2 0 1 2 0 0 1 - 0.
Proof.
  assert (Ha2 : a2 0 0 2 0 1 2 = 1 / 2).
  { unfold a2, L2, ux, uy, vx, vy. field. }
  assert (Ha1 : a1 0 0 2 0 1 2 = 1 / 2) by (unfold a1; rewrite Ha2; field).
  assert (Hmin : Rmin (a1 0 0 2 0 1 2) (a2 0 0 2 0 1 2) = 1 / 2).
  { rewrite Ha1, Ha2. apply Rmin_left. lra. }
  split; [exact Hmin|].
  assert (Hd : det 0 0 2 0 1 2 <> 0) by (rewrite example_det; lra).
  assert (HL : sqrt (L2 0 0 2 0) = 2).
  { unfold L2, ux, uy. replace ((2 - 0) * (2 - 0) + (0 - 0) * (0 - 0)) with 4 by ring.
    exact sqrt_4. }
  pose proof (apex_height_min_weight 0 0 2 0 1 2 0 0 0 1 Hd ltac:(lra) ltac:(lra) ltac:(lra)
                2 triangle_acute ltac:(lra) ltac:(rewrite example_w; lra)
                ltac:(rewrite HL; lra) ltac:(unfold gradphi2; unfold Rdiv; nra)) as H.
  rewrite Hmin in H. lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Lemma 2, corrected form, with Lemma 1: a one-facet star *)

Definition example_facet : facet2 := mkFacet2 0 0 2 0 0 0 1 1.

(** Base p = (1, 2) at time 0, apex constraint 1, slab end 10: the tent's apex is strictly
    above the base and equals the facet's apex 2, and every new face is causal at all
    three vertices. *)
Example lemma2_tent_instance :
  0 < apex2 1 2 1 10 [example_facet] /\ apex2 1 2 1 10 [example_facet] = 2 /\
  face_causal_all 1 2 1 example_facet (apex2 1 2 1 10 [example_facet]).
Proof.
  assert (Hsmin : smin 1 example_facet = 1).
  { unfold smin, example_facet. simpl. rewrite (Rmin_left 1 1) by lra. apply Rmin_left; lra. }
  assert (Happ : apex2 1 2 1 10 [example_facet] = 2).
  { unfold apex2, Te. simpl. rewrite Hsmin. unfold example_facet; simpl.
    rewrite example_T_e. apply Rmin_left. lra. }
  assert (Hstar : forall e, In e [example_facet] ->
     det (ex1 e) (ey1 e) (ex2 e) (ey2 e) 1 2 <> 0 /\ 0 <= es1 e /\ 0 <= es2 e /\
     acute (ex1 e) (ey1 e) (ex2 e) (ey2 e) 1 2 /\ 0 <= et1 e /\ 0 <= et2 e /\
     gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e) < (smin 1 e) ^ 2 /\
     face_causal_all 1 2 1 e 0).
  { intros e [E|[]]. subst e. rewrite Hsmin. unfold example_facet; simpl.
    rewrite example_det. split; [lra|]. split; [lra|]. split; [lra|].
    split; [exact triangle_acute|]. split; [lra|]. split; [lra|].
    split; [unfold gradphi2; unfold Rdiv; nra|].
    unfold face_causal_all, causal2, gx, gy; simpl. rewrite example_det.
    repeat split; unfold ux, uy, vx, vy; unfold Rdiv; nra. }
  destruct (lemma2_tent_2d 1 2 1 10 0 [example_facet] ltac:(lra) ltac:(lra) Hstar)
    as [Habove Hfaces].
  split; [exact Habove|]. split; [exact Happ|]. apply Hfaces. left. reflexivity.
Qed.

(* ------------------------------------------------------------------ *)
(** * Certifier order: the dependency graph 0 -> 1 -> 2, 0 -> 2 *)

Definition example_edges : list (nat * nat) := [(0, 1); (1, 2); (0, 2)]%nat.

Lemma example_acyclic : acyclic example_edges.
Proof.
  assert (Hup : forall u v, path example_edges u v -> (u < v)%nat).
  { intros u v H. induction H as [u v E|u w v _ IH E].
    - unfold edge, example_edges in E. simpl in E.
      destruct E as [E|[E|[E|[]]]]; inversion E; lia.
    - unfold edge, example_edges in E. simpl in E.
      destruct E as [E|[E|[E|[]]]]; inversion E; subst; lia. }
  intros v H. apply Hup in H. lia.
Qed.

(** The solve order is 0, 1, 2, the levels are 0, 1, 2 (2 waits for the longest path
    0 -> 1 -> 2), and each node's predecessors come before it. *)
Example certifier_order_instance :
  order 3 example_edges = [0; 1; 2]%nat /\
  map (level 3 example_edges) [0; 1; 2]%nat = [0; 1; 2]%nat /\
  (forall u, edge example_edges u 2 -> In u [0; 1]%nat).
Proof.
  assert (Hr : forall u v, In (u, v) example_edges -> (u < 3 /\ v < 3)%nat).
  { intros u v H. unfold example_edges in H. simpl in H.
    destruct H as [E|[E|[E|[]]]]; inversion E; lia. }
  split; [vm_compute; reflexivity|]. split; [vm_compute; reflexivity|].
  intros u Hu.
  exact (order_is_topological 3 example_edges Hr example_acyclic [0; 1]%nat 2 []
           ltac:(vm_compute; reflexivity) u Hu).
Qed.
