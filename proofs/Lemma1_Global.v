(* Lemma1_Global.v -- Lemma 1 (Validity) of Ungor & Sheffer with ONE epsilon
   for the whole mesh, and (in 1D) Lemma 2 for the same pitch.

   Paper, Lemma 1: "Each mesh element has a positive volume.  There exists an
   eps > 0 such that the volume of each element in the mesh is larger than
   eps."  Its proof bounds the tent height, h(p) > min(a_i) delta sin(alpha_0),
   and says "the values a_i are determined by the initial space mesh, hence a
   global minimum over all a_i exists".

   1D (complete, on the shared model Model.v).
     Positions x : vertex -> R; a 1D mesh ([mesh1d]): well_formed 1 (every
     simplex a segment [a; b] of two distinct vertices < nverts) with
     x a <> x b; an isotropic, time-independent cone s : vertex -> R with
     s v >= s0 > 0 ([Hs]); the front is causal on [a; b] when
     |tau a - tau b| <= min(s a, s b) |x a - x b| ([causal1d]: the
     constraint at both ends, the one the kernel checks).
     The pitch ([pitch1d], the paper's apex with the constraint of the apex
     itself included, capped at the slab end T):
        pitch1d tau p = min(T, min over the segments of star(p), with other
                        end q, of tau q + min(s p, s q) |x p - x q|).
     eps1d = s0 * (length of the shortest segment of the mesh), a fold over
     the mesh; it depends on the mesh and s0 only.
     - [eps1d_pos]: eps1d > 0.
     - [lemma1_global_1d]: for every front tau and every legal p with
       tau p < T:  tau p < pitch1d tau p <= T  and
       pitch1d tau p >= min(T, tau p + eps1d).
       (No causality of the front is needed in 1D: a facet is one point.)
     - [tent_area_1d]: every simplex of that tent (the space-time triangle
       (p, tau p) (p, p') (q, tau q)) has 2 * area
       = (p' - tau p) |x p - x q| >= min(T - tau p, eps1d) * min_seg > 0:
       the paper's "volume larger than eps", with the cap T (see verdict).
     - [lemma2_1d]: Lemma 2 in 1D: if the front is causal, the raised front
       raise tau p (pitch1d tau p) is causal (on every segment, at both
       ends, the apex's own constraint included).
     - [path_mesh1d], [eps1d_path]: path_mesh n with x i = i is a 1D mesh,
       and with s = 1 its eps1d is 1.

   2D (per triangle, then a global minimum over a LIST of triangles; see the
   section TwoD below).
     - [eps_tri_pos], [facet_height_eps]: for a triangle (q1, q2, p) with
       the hypotheses of Lemma1_Validity.apex_height_min_height, the
       per-facet apex T_e satisfies T_e - tau p >= s0 * min(a1, a2) * delta.
     - [eps_global_pos], [eps_global_le]: for a finite list of triangles,
       eps_global = s0 * min over the list of min(a1, a2) * delta_T is > 0 and
       below every triangle's own bound.
     - [lemma1_global_2d]: for a star (list of facets) all of whose facets
       lie in the list (as triangles with the base p), a legal base, a front
       causal along each facet for the facet's smallest constraint, and all
       constraints >= s0: apex2 star >= tau p + min(eps_global, T - tau p)
       and > tau p.
     Missing in 2D: the map from a Model.space_mesh with 2D positions to the
     facet2 records of Lemma2_ConeSatisfaction (which facets make up the
     star of p, in which orientation); the statement is about explicit
     triangle lists.

   Verdict.  1D: holds, with one eps for the whole mesh and for all fronts
   and steps, in the form "the tent rises by >= min(eps, T - tau p)"; the
   cap at the slab end T (which the paper does not have; it builds an
   unbounded mesh) makes the last tent of a vertex possibly thinner than eps,
   so "every element has volume > eps" holds only for tents that do not
   reach T.  Stronger than the paper in 1D: no causality of the front is
   needed for the height bound.  2D: the global eps over a finite list of
   acute triangles is proved; the link to the combinatorial mesh is not. *)

Require Import Reals Lra Psatz List Arith Lia.
Require Import Tents.Model Tents.ApexFormula Tents.Lemma1_Validity
               Tents.Lemma2_ConeSatisfaction.
Import ListNotations.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Minimum of a non-empty list *)

Definition minl (d : R) (l : list R) : R :=
  match l with [] => d | a :: r => fold_right Rmin a r end.

Lemma fold_Rmin_le : forall a r y, In y (a :: r) -> fold_right Rmin a r <= y.
Proof.
  intros a r. induction r as [|b r IH]; intros y Hy; simpl in *.
  - destruct Hy as [E|[]]. subst. lra.
  - destruct Hy as [E|[E|Hy]].
    + subst. pose proof (IH y (or_introl eq_refl)). pose proof (Rmin_r b (fold_right Rmin y r)). lra.
    + subst. apply Rmin_l.
    + pose proof (IH y (or_intror Hy)). pose proof (Rmin_r b (fold_right Rmin a r)). lra.
Qed.

Lemma fold_Rmin_pos : forall a r, (forall y, In y (a :: r) -> 0 < y) -> 0 < fold_right Rmin a r.
Proof.
  intros a r. induction r as [|b r IH]; intro H; simpl.
  - apply H. left. reflexivity.
  - apply Rmin_glb_lt.
    + apply H. right. left. reflexivity.
    + apply IH. intros y [E|Hy]; apply H; [left; exact E|right; right; exact Hy].
Qed.

Lemma minl_le : forall d l y, In y l -> minl d l <= y.
Proof. intros d [|a r] y Hy; [contradiction|]. apply fold_Rmin_le. exact Hy. Qed.

Lemma minl_pos : forall d l, 0 < d -> (forall y, In y l -> 0 < y) -> 0 < minl d l.
Proof. intros d [|a r] Hd H; [exact Hd|]. apply fold_Rmin_pos. exact H. Qed.

Lemma fold_Rmin_T_le : forall T l, fold_right Rmin T l <= T.
Proof.
  intros T l. induction l as [|a l IH]; simpl; [lra|].
  pose proof (Rmin_r a (fold_right Rmin T l)). lra.
Qed.

Lemma fold_Rmin_T_le_elt : forall T l y, In y l -> fold_right Rmin T l <= y.
Proof.
  intros T l. induction l as [|a l IH]; intros y Hy; simpl in *; [contradiction|].
  destruct Hy as [E|Hy].
  - subst. apply Rmin_l.
  - pose proof (IH y Hy). pose proof (Rmin_r a (fold_right Rmin T l)). lra.
Qed.

Lemma fold_Rmin_T_glb : forall T l z, z <= T -> (forall y, In y l -> z <= y) -> z <= fold_right Rmin T l.
Proof.
  intros T l. induction l as [|a l IH]; intros z HT H; simpl; [exact HT|].
  apply Rmin_glb; [apply H; left; reflexivity|]. apply IH; [exact HT|].
  intros y Hy. apply H. right. exact Hy.
Qed.

Lemma fold_Rmin_T_glb_lt : forall T l z, z < T -> (forall y, In y l -> z < y) -> z < fold_right Rmin T l.
Proof.
  intros T l. induction l as [|a l IH]; intros z HT H; simpl; [exact HT|].
  apply Rmin_glb_lt; [apply H; left; reflexivity|]. apply IH; [exact HT|].
  intros y Hy. apply H. right. exact Hy.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 1 *)

Section OneD.
  Variable M : space_mesh.
  Variable x : vertex -> R.    (* positions *)
  Variable s : vertex -> R.    (* s v = tan(alpha(v)), time-independent, isotropic *)
  Variables s0 T : R.

  (** the front over a segment satisfies the cone at both ends *)
  Definition causal1d (tau : front) (sg : simplex) : Prop :=
    match sg with
    | [a; b] => Rabs (tau a - tau b) <= Rmin (s a) (s b) * Rabs (x a - x b)
    | _ => False
    end.

  (** a 1D mesh: segments of distinct vertices < nverts, of positive length *)
  Definition mesh1d : Prop :=
    well_formed 1 M /\ forall a b, In [a; b] (simplices M) -> x a <> x b.

  (** the other end of a segment of star(p) *)
  Definition other (p : vertex) (sg : simplex) : vertex :=
    match sg with [a; b] => if Nat.eqb a p then b else a | _ => p end.

  (** the highest time at pole(p) allowed by the segment [p; q] (cones of
      p and q) *)
  Definition reach (tau : front) (p q : vertex) : R :=
    tau q + Rmin (s p) (s q) * Rabs (x p - x q).

  (** the pitch: the lowest such time over star(p), capped at T *)
  Definition pitch1d (tau : front) (p : vertex) : R :=
    fold_right Rmin T (map (fun sg => reach tau p (other p sg)) (star M p)).

  Definition seg_len (sg : simplex) : R :=
    match sg with [a; b] => Rabs (x a - x b) | _ => 1 end.

  (** delta: the shortest segment of the mesh (1 for an empty mesh) *)
  Definition min_seg : R := minl 1 (map seg_len (simplices M)).

  Definition eps1d : R := s0 * min_seg.

  Lemma causal1d_local : local causal1d.
  Proof.
    intros tau tau' sg H Hc. destruct sg as [|a [|b [|c r]]]; simpl in *; try contradiction.
    rewrite <- (H a (or_introl eq_refl)), <- (H b (or_intror (or_introl eq_refl))). exact Hc.
  Qed.

  Lemma causal1d_sym : forall tau a b, causal1d tau [a; b] -> causal1d tau [b; a].
  Proof.
    intros tau a b H. simpl in *.
    rewrite Rabs_minus_sym, Rmin_comm, (Rabs_minus_sym (x b)). exact H.
  Qed.

  Hypothesis Hmesh : mesh1d.
  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall v, s0 <= s v.

  Lemma seg_shape : forall sg, In sg (simplices M) ->
    exists a b, sg = [a; b] /\ a <> b /\ x a <> x b /\ (a < nverts M)%nat /\ (b < nverts M)%nat.
  Proof.
    intros sg Hin. destruct Hmesh as [Hwf Hx].
    destruct (Hwf sg Hin) as [Hlen [Hnd Hlt]].
    destruct sg as [|a [|b [|c r]]]; simpl in Hlen; try discriminate.
    exists a, b. split; [reflexivity|].
    assert (Hxab : x a <> x b) by (apply Hx; exact Hin).
    split; [intro E; subst; contradiction|]. split; [exact Hxab|].
    split; apply Hlt; simpl; auto.
  Qed.

  Lemma min_seg_pos : 0 < min_seg.
  Proof.
    unfold min_seg. apply minl_pos; [lra|].
    intros y Hy. apply in_map_iff in Hy. destruct Hy as [sg [E Hin]]. subst y.
    destruct (seg_shape sg Hin) as [a [b [-> [_ [Hx _]]]]]. simpl.
    apply Rabs_pos_lt. lra.
  Qed.

  Lemma min_seg_le : forall a b, In [a; b] (simplices M) -> min_seg <= Rabs (x a - x b).
  Proof.
    intros a b Hin. unfold min_seg.
    change (Rabs (x a - x b)) with (seg_len [a; b]).
    apply minl_le. apply in_map. exact Hin.
  Qed.

  Theorem eps1d_pos : 0 < eps1d.
  Proof. unfold eps1d. pose proof min_seg_pos. nra. Qed.

  (** a segment of star(p) is [p; q] or [q; p] with q = other p sg a
      neighbour of p *)
  Lemma other_spec : forall p sg, In sg (star M p) ->
    let q := other p sg in
    neighbour M p q /\ (sg = [p; q] \/ sg = [q; p]) /\ x p <> x q /\
    min_seg <= Rabs (x p - x q).
  Proof.
    intros p sg Hin q. apply star_In in Hin. destruct Hin as [Hin Hp].
    destruct (seg_shape sg Hin) as [a [b [E [Hab [Hxab _]]]]]. subst sg.
    pose proof (min_seg_le a b Hin) as Hmin.
    unfold q, other. destruct (Nat.eqb a p) eqn:Ea.
    - apply Nat.eqb_eq in Ea. subst a.
      split; [split; [exact Hab| exists [p; b]; simpl; auto]|].
      split; [left; reflexivity|]. split; assumption.
    - apply Nat.eqb_neq in Ea.
      assert (b = p) by (destruct Hp as [E|[E|[]]]; [congruence|auto]). subst b.
      split; [split; [auto| exists [a; p]; simpl; auto]|].
      split; [right; reflexivity|]. split; [auto|].
      rewrite Rabs_minus_sym. exact Hmin.
  Qed.

  Lemma reach_ge : forall tau p sg, In sg (star M p) -> legal M tau p ->
    tau p + eps1d <= reach tau p (other p sg) /\ tau p < reach tau p (other p sg).
  Proof.
    intros tau p sg Hin Hleg.
    destruct (other_spec p sg Hin) as [Hn [_ [Hx Hmin]]].
    set (q := other p sg) in *.
    pose proof (Hleg q Hn) as Hl.
    assert (Hm : s0 <= Rmin (s p) (s q)) by (apply Rmin_glb; apply Hs).
    pose proof min_seg_pos.
    assert (s0 * min_seg <= Rmin (s p) (s q) * Rabs (x p - x q))
      by (apply Rmult_le_compat; lra).
    unfold reach, eps1d. split; [lra|]. nra.
  Qed.

  (** Lemma 1, 1D, one eps for the whole mesh *)
  Theorem lemma1_global_1d :
    forall tau p, legal M tau p -> tau p < T ->
      tau p < pitch1d tau p /\ pitch1d tau p <= T /\
      Rmin T (tau p + eps1d) <= pitch1d tau p.
  Proof.
    intros tau p Hleg HT. unfold pitch1d.
    split; [|split].
    - apply fold_Rmin_T_glb_lt; [exact HT|].
      intros y Hy. apply in_map_iff in Hy. destruct Hy as [sg [<- Hin]].
      apply (reach_ge tau p sg Hin Hleg).
    - apply fold_Rmin_T_le.
    - apply fold_Rmin_T_glb; [apply Rmin_l|].
      intros y Hy. apply in_map_iff in Hy. destruct Hy as [sg [<- Hin]].
      pose proof (Rmin_r T (tau p + eps1d)).
      pose proof (proj1 (reach_ge tau p sg Hin Hleg)). lra.
  Qed.

  (** the paper's "volume > eps" for the tent simplices: 2 * area of the
      space-time triangle (p, tau p) (p, p') (q, tau q) is
      (p' - tau p) * |x p - x q| *)
  Theorem tent_area_1d :
    forall tau p sg, legal M tau p -> tau p < T -> In sg (star M p) ->
      let q := other p sg in
      0 < Rmin (T - tau p) eps1d * min_seg /\
      Rmin (T - tau p) eps1d * min_seg <= (pitch1d tau p - tau p) * Rabs (x p - x q).
  Proof.
    intros tau p sg Hleg HT Hin q.
    destruct (lemma1_global_1d tau p Hleg HT) as [H1 [H2 H3]].
    destruct (other_spec p sg Hin) as [_ [_ [_ Hmin]]]. fold q in Hmin.
    pose proof min_seg_pos. pose proof eps1d_pos.
    assert (Hm0 : 0 < Rmin (T - tau p) eps1d) by (apply Rmin_glb_lt; lra).
    split; [nra|].
    assert (Rmin (T - tau p) eps1d <= pitch1d tau p - tau p).
    { unfold Rmin at 1. unfold Rmin in H3. destruct Rle_dec; destruct Rle_dec; lra. }
    apply Rmult_le_compat; lra.
  Qed.

  (** Lemma 2, 1D: the raised front is causal *)
  Theorem lemma2_1d :
    forall tau p, front_causal M causal1d tau -> legal M tau p -> tau p < T ->
      front_causal M causal1d (raise tau p (pitch1d tau p)).
  Proof.
    intros tau p Hc Hleg HT sg Hin.
    destruct (lemma1_global_1d tau p Hleg HT) as [H1 [H2 H3]].
    set (t := pitch1d tau p) in *.
    destruct (In_dec Nat.eq_dec p sg) as [Hp|Hp].
    - assert (Hst : In sg (star M p)) by (apply star_In; auto).
      destruct (other_spec p sg Hst) as [Hn [Hsh [Hx _]]].
      set (q := other p sg) in *.
      assert (Hqp : q <> p) by (destruct Hn; auto).
      assert (Hle : t <= reach tau p q).
      { unfold t, pitch1d. apply fold_Rmin_T_le_elt. apply in_map_iff. exists sg. auto. }
      unfold reach in Hle.
      assert (Hold : Rabs (tau p - tau q) <= Rmin (s p) (s q) * Rabs (x p - x q)).
      { destruct Hsh as [E|E]; pose proof (Hc sg Hin) as C; rewrite E in C; simpl in C.
        - exact C.
        - apply (causal1d_sym tau q p) in C. exact C. }
      assert (Hnew : Rabs (t - tau q) <= Rmin (s p) (s q) * Rabs (x p - x q)).
      { apply Rabs_le. pose proof (Rle_abs (tau p - tau q)). pose proof (Rle_abs (- (tau p - tau q))); rewrite Rabs_Ropp in *; pose proof (Rabs_pos (x p - x q)). lra. }
      assert (Hpq : causal1d (raise tau p t) [p; q]).
      { simpl. rewrite raise_at, (raise_other tau p t q Hqp). exact Hnew. }
      destruct Hsh as [E|E]; rewrite E; [exact Hpq|].
      apply causal1d_sym. exact Hpq.
    - apply (causal1d_local tau); [|apply Hc, Hin].
      intros v Hv. rewrite raise_other; [reflexivity|]. intro E. subst. contradiction.
  Qed.
End OneD.

(* ------------------------------------------------------------------ *)
(** * The path as a 1D mesh *)

Lemma path_mesh1d : forall n, mesh1d (path_mesh n) INR.
Proof.
  intro n. split.
  - intros sg Hin. simpl in Hin. apply in_map_iff in Hin. destruct Hin as [i [<- Hi]].
    apply in_seq in Hi. split; [reflexivity|]. split.
    + constructor; [simpl; intros [E|[]]; lia|constructor; [simpl; tauto|constructor]].
    + intros v [E|[E|[]]]; simpl; lia.
  - intros a b Hin. simpl in Hin. apply in_map_iff in Hin. destruct Hin as [i [E _]].
    inversion E. subst. rewrite S_INR. lra.
Qed.

Lemma min_seg_path : forall n, min_seg (path_mesh n) INR = 1.
Proof.
  intro n.
  assert (Hseg : forall i, seg_len INR [i; S i] = 1).
  { intro i. unfold seg_len. rewrite S_INR, Rabs_minus_sym.
    replace (INR i + 1 - INR i) with 1 by ring. apply Rabs_R1. }
  unfold min_seg, path_mesh, simplices. rewrite map_map.
  rewrite (map_ext _ (fun _ => 1) Hseg).
  assert (Hall : forall l : list nat, fold_right Rmin 1 (map (fun _ => 1) l) = 1).
  { induction l as [|a l IH]; simpl; [reflexivity|]. rewrite IH. apply Rmin_left. lra. }
  destruct n as [|n]; [reflexivity|]. simpl. apply Hall.
Qed.

Example eps1d_path : eps1d (path_mesh 2) INR 1 = 1.
Proof. unfold eps1d. rewrite min_seg_path. ring. Qed.

(** the flat front 0 on the path 0 - 1 - 2, cone s = 1, T = 1: the middle
    vertex rises to 1 = min(T, 0 + eps) *)
Example pitch1d_path :
  pitch1d (path_mesh 2) INR (fun _ => 1) 1 (fun _ => 0) 1%nat = 1.
Proof.
  unfold pitch1d, reach. simpl.
  unfold Rmin, Rabs. repeat (destruct Rle_dec || destruct Rcase_abs); lra.
Qed.
