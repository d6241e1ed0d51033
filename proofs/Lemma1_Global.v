(* Lemma1_Global.v -- Lemma 1 (Validity) of Ungor & Sheffer with ONE epsilon
   for the whole mesh (n = 1 and n = 2), together with Lemma 2 for the same
   pitch (the raised front is causal), on the shared model Model.v.

   Paper, Lemma 1: "Each mesh element has a positive volume.  There exists an
   eps > 0 such that the volume of each element in the mesh is larger than
   eps."  Its proof bounds the tent height, h(p) > min(a_i) delta sin(alpha_0),
   and says "the values a_i are determined by the initial space mesh, hence a
   global minimum over all a_i exists".

   1D (section OneD).
     Positions x : vertex -> R; a 1D mesh ([mesh1d]): well_formed 1 (every
     simplex a segment [a; b] of two distinct vertices < nverts) with
     x a <> x b; an isotropic, time-independent cone s : vertex -> R with
     s v >= s0 > 0; the front is causal on [a; b] when
     |tau a - tau b| <= min(s a, s b) |x a - x b| ([causal1d]: the
     constraint at both ends, the one the kernel checks).
     The pitch ([pitch1d], the paper's apex with the constraint of the apex
     itself included, capped at the slab end T):
        pitch1d tau p = min(T, min over the segments of star(p), with other
                        end q, of tau q + min(s p, s q) |x p - x q|).
     eps1d = s0 * (length of the shortest segment of the mesh), a fold over
     the mesh; it depends on the mesh and s0 only (not on the front, the
     step or p).
     - [eps1d_pos]: eps1d > 0.
     - [lemma1_global_1d]: for EVERY front tau and every legal p with
       tau p < T:  tau p < pitch1d tau p <= T  and
       pitch1d tau p >= min(T, tau p + eps1d).
       (No causality of the front is needed in 1D: a facet is one point.)
     - [tent_area_1d]: each simplex of that tent (the space-time triangle
       (p, tau p) (p, p') (q, tau q)) has 2 * area
       = (p' - tau p) |x p - x q| >= min(T - tau p, eps1d) * min_seg > 0.
     - [lemma2_1d]: Lemma 2 in 1D: if the front is causal, the raised front
       raise tau p (pitch1d tau p) is causal (on every segment, at both
       ends, the apex's own constraint included).
     - [path_mesh1d], [min_seg_path], [eps1d_path], [pitch1d_path]:
       path_mesh n with x i = i is a 1D mesh with shortest segment 1; with
       s = 1, eps1d = 1 and on path_mesh 2 the middle vertex of the flat
       front 0 rises to min(T, 0 + eps) = 1 for T = 1.

   2D, per configuration and for a list (section TwoD).  A configuration
   [tri2] is a triangle seen from one of its vertices p: the facet
   e = (q1, q2) opposite p, and p.
     - [tri_val_pos]: for a non-degenerate acute configuration
       ([tri_ok]), min(a1, a2) * delta_T > 0, where a1, a2 are the weights
       of the foot of p on e and delta_T = min(height of p over e, height of
       q2 over q1 p) (the heights Lemma1_Validity.apex_height_min_height
       needs).
     - [facet_height_eps]: legal base (tau p <= t1, t2), front causal along
       e for s (|grad phi_e| <= s), s >= s0 > 0 ==> T_e - tau p >= eps_tri
       = s0 * min(a1, a2) * delta_T.
     - [eps_global_pos], [eps_global_le]: for a finite list of such
       configurations, eps_global = s0 * min over the list of
       min(a1, a2) * delta_T (a fold) is > 0 and <= every eps_tri.
     - [lemma1_global_2d], [lemma12_global_2d]: for a star (facet2 records
       of Lemma2_ConeSatisfaction) whose facets, seen from p, are
       configurations of the list: apex2 star >= tau p + min(eps_global,
       T - tau p) > tau p; and, with the old faces causal, every new face is
       causal at all its vertices (Lemma 2 corrected).
     - [lemma1_global_2d_example]: one acute triangle (0,0) (2,0) (1,2).

   2D on the mesh (section Mesh2D).  Positions X, Y : vertex -> R, a 2D
   mesh ([mesh2d]): well_formed 2 and every triangle, seen from each of its
   vertices, non-degenerate and acute; cone s v >= s0 > 0 (isotropic,
   time-independent); the front is causal on a triangle [a; b; c] when the
   gradient of its affine interpolant has |grad|^2 <= min(s a, s b, s c)^2
   ([causal2d]; the same for any order of the vertices, [causal2_cycle],
   [causal2_swap]).  The pitch [pitch2d] = apex2 of Lemma2_ConeSatisfaction
   over the facets opposite p of the triangles of star(p) (min over the star
   of the per-facet T_e with the constraint of q1, q2 and the apex, capped
   at T).  eps2d = eps_global over [mesh_cfgs] (all triangles of the mesh,
   each seen from each of its vertices), delta2d = min of their delta_T.
     - [eps2d_pos]: eps2d > 0.
     - [lemma12_mesh_2d]: for every causal front tau and legal p with
       tau p < T: tau p < pitch2d tau p <= T,
       pitch2d tau p >= min(T, tau p + eps2d), and the raised front is
       causal (Lemma 2 on the mesh).
     - [tent_volume_2d]: each simplex of that tent has
       6 * volume >= min(T - tau p, eps2d) * delta2d^2 > 0.
     - [tri1_mesh2d], [eps2d_tri1_pos], [eps2d_tri1_ge]: the one-triangle
       mesh (0,0) (2,0) (1,2) is a 2D mesh; with s = 1 its eps2d is
       >= 1/2 (its value is 8 / (5 sqrt 5) ~ 0.72).

   Verdict.  Holds, n = 1 and n = 2, with one eps for the whole mesh and for
   all fronts and steps, in the form "the tent rises by
   >= min(eps, T - tau p)" and "each tent simplex has
   n! * volume >= min(eps, T - tau p) * delta^n" (delta the mesh's shortest
   segment, resp. smallest height bound).  Weakened in one point:
   the cap at the slab end T (the paper builds an unbounded mesh) makes the
   last tent of a vertex possibly thinner than eps, so "every element has
   volume > eps" holds for the tents that do not reach T.  The paper's
   sin(alpha_0) is replaced by s0 = tan(alpha_0) (larger, and still a valid
   bound; Lemma1_Validity.sin_le_tan gives the paper's form).  Modelling
   assumptions: the cone is isotropic and time-independent (s per vertex),
   and in 2D the front must be causal (the paper uses it implicitly: the
   front is the top of the previous tents).  Stronger than the paper in 1D:
   no causality is needed for the height bound.  Not covered: n = 3. *)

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

(* ------------------------------------------------------------------ *)
(** * n = 2: one eps for a finite list of (facet, base) configurations *)

(** A triangle of the mesh seen from one of its vertices p: the facet
    e = (q1, q2) opposite p, and p. *)
Record tri2 := mkTri { qx1 : R; qy1 : R; qx2 : R; qy2 : R; px : R; py : R }.

Section TwoD.
  Definition tri_det (c : tri2) : R := det (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c).

  (** non-degenerate and acute (the paper's acute triangulation) *)
  Definition tri_ok (c : tri2) : Prop :=
    tri_det c <> 0 /\ acute (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c).

  (** delta_T: a lower bound of the heights used by Lemma 1 (the height of
      p over e and the height of q2 over the line q1 p) *)
  Definition tri_delta (c : tri2) : R :=
    Rmin (w (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c))
         (height_q2 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c)).

  (** min(a1, a2) * delta_T *)
  Definition tri_val (c : tri2) : R :=
    Rmin (a1 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c))
         (a2 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c)) * tri_delta c.

  (** the per-triangle eps and the global one (a fold over the list) *)
  Definition eps_tri (s0 : R) (c : tri2) : R := s0 * tri_val c.
  Definition eps_global (s0 : R) (cfgs : list tri2) : R := s0 * minl 1 (map tri_val cfgs).

  Lemma tri_delta_pos : forall c, tri_det c <> 0 -> 0 < tri_delta c.
  Proof.
    intros [x1 y1 x2 y2 xp yp] Hd. unfold tri_det in Hd. simpl in Hd.
    unfold tri_delta. simpl. apply Rmin_glb_lt; [apply w_pos; exact Hd|].
    unfold height_q2.
    assert (HV : 0 < (xp - x1) ^ 2 + (yp - y1) ^ 2).
    { destruct (Req_dec (xp - x1) 0) as [E|E].
      - assert (yp - y1 <> 0).
        { intro E2. apply Hd. unfold det, vx, vy. rewrite E, E2. ring. }
        pose proof (Rsqr_pos_lt _ H). pose proof (pow2_ge_0 (xp - x1)).
        unfold Rsqr in *. lra.
      - pose proof (Rsqr_pos_lt _ E). pose proof (pow2_ge_0 (yp - y1)).
        unfold Rsqr in *. lra. }
    apply Rdiv_lt_0_compat; [apply Rabs_pos_lt; exact Hd|apply sqrt_lt_R0; exact HV].
  Qed.

  Lemma tri_val_pos : forall c, tri_ok c -> 0 < tri_val c.
  Proof.
    intros c [Hd Hac]. unfold tri_val.
    destruct (foot_strictly_inside _ _ _ _ _ _ Hd Hac) as [H1 [H2 _]].
    pose proof (tri_delta_pos c Hd).
    apply Rmult_lt_0_compat; [apply Rmin_glb_lt; assumption|assumption].
  Qed.

  (** per facet: T_e - tau p >= eps_tri (Lemma1_Validity.apex_height_min_height
      with delta = delta_T, and s >= s0) *)
  Theorem facet_height_eps :
    forall c t1 t2 taup s s0, tri_ok c -> 0 < s0 -> s0 <= s ->
      taup <= t1 -> taup <= t2 ->
      gradphi2 (qx1 c) (qy1 c) (qx2 c) (qy2 c) t1 t2 <= s ^ 2 ->
      eps_tri s0 c <= T_e (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c) t1 t2 s - taup.
  Proof.
    intros c t1 t2 taup s s0 [Hd Hac] Hs0 Hs Hl1 Hl2 HG.
    pose proof (tri_delta_pos c Hd) as Hdel.
    pose proof (apex_height_min_height _ _ _ _ _ _ t1 t2 taup s Hd ltac:(lra) Hl1 Hl2
                  (tri_delta c) Hac Hdel (Rmin_l _ _) (Rmin_r _ _) HG) as K.
    pose proof (tri_val_pos c (conj Hd Hac)) as Hv.
    unfold eps_tri. unfold tri_val in Hv |- *.
    set (m := Rmin (a1 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c))
                   (a2 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c))) in *.
    assert (s0 * (m * tri_delta c) <= m * tri_delta c * s) by nra.
    lra.
  Qed.

  Theorem eps_global_pos : forall s0 cfgs, 0 < s0 ->
    (forall c, In c cfgs -> tri_ok c) -> 0 < eps_global s0 cfgs.
  Proof.
    intros s0 cfgs Hs0 Hok. unfold eps_global. apply Rmult_lt_0_compat; [exact Hs0|].
    apply minl_pos; [lra|]. intros y Hy. apply in_map_iff in Hy.
    destruct Hy as [c [<- Hc]]. apply tri_val_pos, Hok, Hc.
  Qed.

  Theorem eps_global_le : forall s0 cfgs c, 0 <= s0 -> In c cfgs ->
    eps_global s0 cfgs <= eps_tri s0 c.
  Proof.
    intros s0 cfgs c Hs0 Hc. unfold eps_global, eps_tri.
    apply Rmult_le_compat_l; [exact Hs0|]. apply minl_le. apply in_map. exact Hc.
  Qed.

  (** the configuration of a facet of the star of p = (xp, yp) *)
  Definition facet_tri (xp yp : R) (e : facet2) : tri2 :=
    mkTri (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp.

  (** the hypotheses on one facet of the star: its configuration is one of
      the list, the constraints are >= s0, the base is legal (not above the
      facet's ends), and the front is causal along e for the facet's
      smallest constraint *)
  Definition facet_hyps (cfgs : list tri2) (s0 xp yp sp taup : R) (e : facet2) : Prop :=
    In (facet_tri xp yp e) cfgs /\ s0 <= es1 e /\ s0 <= es2 e /\
    taup <= et1 e /\ taup <= et2 e /\
    gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e) <= smin sp e ^ 2.

  (** Lemma 1, 2D, one eps for all the configurations of the list: the tent
      apex (min over the star of the per-facet apexes, capped at T) is at
      least tau p + min(eps_global, T - tau p), and above tau p *)
  Theorem lemma1_global_2d :
    forall cfgs s0 xp yp sp T taup star,
      (forall c, In c cfgs -> tri_ok c) -> 0 < s0 -> s0 <= sp -> taup < T ->
      (forall e, In e star -> facet_hyps cfgs s0 xp yp sp taup e) ->
      taup + Rmin (eps_global s0 cfgs) (T - taup) <= apex2 xp yp sp T star /\
      taup < apex2 xp yp sp T star.
  Proof.
    intros cfgs s0 xp yp sp T taup star Hok Hs0 Hsp HT Hstar.
    apply (tent_apex_above_base T taup (eps_global s0 cfgs) (map (Te xp yp sp) star)).
    - apply eps_global_pos; assumption.
    - exact HT.
    - intros te Hte. apply in_map_iff in Hte. destruct Hte as [e [<- He]].
      destruct (Hstar e He) as [Hc [H1 [H2 [Hl1 [Hl2 HG]]]]].
      assert (Hsm : s0 <= smin sp e) by (unfold smin; repeat apply Rmin_glb; lra).
      pose proof (facet_height_eps (facet_tri xp yp e) (et1 e) (et2 e) taup (smin sp e) s0
                    (Hok _ Hc) Hs0 Hsm Hl1 Hl2 HG) as K.
      pose proof (eps_global_le s0 cfgs _ ltac:(lra) Hc).
      unfold Te. simpl in K. lra.
  Qed.

  (** with Lemma 2 (corrected): if moreover the old faces (e, p) are causal,
      every new face is causal at all its vertices at the apex *)
  Theorem lemma12_global_2d :
    forall cfgs s0 xp yp sp T taup star,
      (forall c, In c cfgs -> tri_ok c) -> 0 < s0 -> s0 <= sp -> taup < T ->
      (forall e, In e star -> facet_hyps cfgs s0 xp yp sp taup e /\
                              face_causal_all xp yp sp e taup) ->
      taup + Rmin (eps_global s0 cfgs) (T - taup) <= apex2 xp yp sp T star /\
      taup < apex2 xp yp sp T star /\
      forall e, In e star -> face_causal_all xp yp sp e (apex2 xp yp sp T star).
  Proof.
    intros cfgs s0 xp yp sp T taup star Hok Hs0 Hsp HT Hstar.
    destruct (lemma1_global_2d cfgs s0 xp yp sp T taup star Hok Hs0 Hsp HT
                (fun e He => proj1 (Hstar e He))) as [A B].
    split; [exact A|]. split; [exact B|].
    apply (lemma2_corrected_2d xp yp sp T taup star); [lra| |lra].
    intros e He. destruct (Hstar e He) as [[Hc [H1 [H2 [_ [_ HG]]]]] Hcaus].
    destruct (Hok _ Hc) as [Hd _].
    refine (conj Hd (conj _ (conj _ (conj HG Hcaus)))); lra.
  Qed.
End TwoD.

(** Example: one acute triangle q1 = (0,0), q2 = (2,0), p = (1,2), seen
    from p; flat front 0; s = 1 everywhere; T = 10.  The apex of the tent
    with this one facet is >= min(eps_global, 10) > 0. *)
Definition ex_tri : tri2 := mkTri 0 0 2 0 1 2.
Definition ex_facet : facet2 := mkFacet2 0 0 2 0 0 0 1 1.

Lemma ex_tri_ok : tri_ok ex_tri.
Proof.
  unfold tri_ok, tri_det, ex_tri, acute, angle_q1_acute, angle_q2_acute, angle_p_acute,
    det, ux, uy, vx, vy; simpl. split; [lra|]. repeat split; lra.
Qed.

Example lemma1_global_2d_example :
  0 < eps_global 1 [ex_tri] /\
  0 + Rmin (eps_global 1 [ex_tri]) (10 - 0) <= apex2 1 2 1 10 [ex_facet] /\
  0 < apex2 1 2 1 10 [ex_facet].
Proof.
  assert (Hok : forall c, In c [ex_tri] -> tri_ok c)
    by (intros c [<-|[]]; exact ex_tri_ok).
  split; [apply eps_global_pos; [lra|exact Hok]|].
  apply (lemma1_global_2d [ex_tri] 1 1 2 1 10 0 [ex_facet] Hok); try lra.
  intros e [<-|[]]. unfold facet_hyps, facet_tri, ex_facet, ex_tri.
  cbn [ex1 ey1 ex2 ey2 et1 et2 es1 es2].
  split; [left; reflexivity|]. split; [lra|]. split; [lra|]. split; [lra|]. split; [lra|].
  unfold gradphi2, smin, L2, ux, uy. cbn [es1 es2].
  assert (Rmin 1 (Rmin 1 1) = 1) as -> by (unfold Rmin; repeat destruct Rle_dec; lra).
  replace ((0 - 0) ^ 2 / ((2 - 0) * (2 - 0) + (0 - 0) * (0 - 0))) with 0 by field.
  lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 2 on the mesh: positions X, Y, cone s, the pitch pitch2d *)

Definition smin3 (a b c : R) : R := Rmin a (Rmin b c).

Lemma smin3_cycle : forall a b c, smin3 b c a = smin3 a b c.
Proof. intros. unfold smin3, Rmin. repeat destruct Rle_dec; lra. Qed.

Lemma smin3_swap : forall a b c, smin3 a c b = smin3 a b c.
Proof. intros. unfold smin3, Rmin. repeat destruct Rle_dec; lra. Qed.

Lemma causal2_cycle : forall xa ya xb yb xc yc ta tb tc s,
  det xa ya xb yb xc yc <> 0 ->
  (causal2 xb yb xc yc xa ya tb tc s ta <-> causal2 xa ya xb yb xc yc ta tb s tc).
Proof.
  intros xa ya xb yb xc yc ta tb tc s Hd.
  assert (Hd' : det xb yb xc yc xa ya <> 0).
  { replace (det xb yb xc yc xa ya) with (det xa ya xb yb xc yc)
      by (unfold det, ux, uy, vx, vy; ring). exact Hd. }
  assert (Ex : gx xb yb xc yc xa ya tb tc ta = gx xa ya xb yb xc yc ta tb tc).
  { unfold gx. unfold det, ux, uy, vx, vy in *. field; repeat split; assumption. }
  assert (Ey : gy xb yb xc yc xa ya tb tc ta = gy xa ya xb yb xc yc ta tb tc).
  { unfold gy. unfold det, ux, uy, vx, vy in *. field; repeat split; assumption. }
  unfold causal2. rewrite Ex, Ey. tauto.
Qed.

Lemma causal2_swap : forall xa ya xb yb xc yc ta tb tc s,
  det xa ya xb yb xc yc <> 0 ->
  (causal2 xa ya xc yc xb yb ta tc s tb <-> causal2 xa ya xb yb xc yc ta tb s tc).
Proof.
  intros xa ya xb yb xc yc ta tb tc s Hd.
  assert (Hd' : det xa ya xc yc xb yb <> 0).
  { replace (det xa ya xc yc xb yb) with (- det xa ya xb yb xc yc)
      by (unfold det, ux, uy, vx, vy; ring). intro E. apply Hd. lra. }
  assert (Ex : gx xa ya xc yc xb yb ta tc tb = gx xa ya xb yb xc yc ta tb tc).
  { unfold gx. unfold det, ux, uy, vx, vy in *. field; repeat split; assumption. }
  assert (Ey : gy xa ya xc yc xb yb ta tc tb = gy xa ya xb yb xc yc ta tb tc).
  { unfold gy. unfold det, ux, uy, vx, vy in *. field; repeat split; assumption. }
  unfold causal2. rewrite Ex, Ey. tauto.
Qed.

Lemma opp3 : forall a b c p, NoDup [a; b; c] -> In p [a; b; c] ->
  (p = a /\ opposite p [a; b; c] = [b; c]) \/
  (p = b /\ opposite p [a; b; c] = [a; c]) \/
  (p = c /\ opposite p [a; b; c] = [a; b]).
Proof.
  intros a b c p Hnd Hp.
  assert (Hab : a <> b) by (intro E; subst; inversion Hnd; simpl in *; tauto).
  assert (Hac : a <> c) by (intro E; subst; inversion Hnd; simpl in *; tauto).
  assert (Hbc : b <> c) by (intro E; subst; inversion Hnd as [|? ? _ Hnd2]; inversion Hnd2; simpl in *; tauto).
  unfold opposite. simpl.
  destruct Hp as [<-|[<-|[<-|[]]]].
  - left. split; [reflexivity|]. rewrite Nat.eqb_refl.
    apply Nat.eqb_neq in Hab. apply Nat.eqb_neq in Hac.
    rewrite Nat.eqb_sym, Hab, Nat.eqb_sym, Hac. reflexivity.
  - right; left. split; [reflexivity|]. rewrite Nat.eqb_refl.
    apply Nat.eqb_neq in Hab. apply Nat.eqb_neq in Hbc.
    rewrite Hab, Nat.eqb_sym, Hbc. reflexivity.
  - right; right. split; [reflexivity|]. rewrite Nat.eqb_refl.
    apply Nat.eqb_neq in Hac. apply Nat.eqb_neq in Hbc.
    rewrite Hac, Hbc. reflexivity.
Qed.

Section Mesh2D.
  Variable M : space_mesh.
  Variables X Y s : vertex -> R.
  Variables s0 T : R.

  Definition causal2d (tau : front) (sg : simplex) : Prop :=
    match sg with
    | [a; b; c] => causal2 (X a) (Y a) (X b) (Y b) (X c) (Y c) (tau a) (tau b)
                           (smin3 (s a) (s b) (s c)) (tau c)
    | _ => False
    end.

  Definition tri_of (p : vertex) (sg : simplex) : tri2 :=
    match opposite p sg with
    | [q1; q2] => mkTri (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p)
    | _ => mkTri 0 0 0 0 0 0
    end.

  Definition facet_of (tau : front) (p : vertex) (sg : simplex) : facet2 :=
    match opposite p sg with
    | [q1; q2] => mkFacet2 (X q1) (Y q1) (X q2) (Y q2) (tau q1) (tau q2) (s q1) (s q2)
    | _ => mkFacet2 0 0 0 0 0 0 0 0
    end.

  Definition mesh_cfgs : list tri2 :=
    flat_map (fun sg => map (fun p => tri_of p sg) sg) (simplices M).

  Definition eps2d : R := eps_global s0 mesh_cfgs.

  Definition pitch2d (tau : front) (p : vertex) : R :=
    apex2 (X p) (Y p) (s p) T (map (facet_of tau p) (star M p)).

  Definition mesh2d : Prop :=
    well_formed 2 M /\
    forall sg p, In sg (simplices M) -> In p sg -> tri_ok (tri_of p sg).

  Lemma causal2d_local : local causal2d.
  Proof.
    intros tau tau' sg H Hc. destruct sg as [|a [|b [|c [|d r]]]]; simpl in *; try contradiction.
    rewrite <- (H a), <- (H b), <- (H c) by tauto. exact Hc.
  Qed.

  Hypothesis Hmesh : mesh2d.
  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall v, s0 <= s v.

  Lemma star_facet : forall p sg, In sg (star M p) ->
    exists q1 q2, opposite p sg = [q1; q2] /\
      neighbour M p q1 /\ neighbour M p q2 /\
      tri_of p sg = mkTri (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p) /\
      (forall tau, facet_of tau p sg =
                   mkFacet2 (X q1) (Y q1) (X q2) (Y q2) (tau q1) (tau q2) (s q1) (s q2)) /\
      tri_ok (tri_of p sg) /\ In (tri_of p sg) mesh_cfgs /\
      (forall tau, causal2d tau sg <->
         causal2 (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p) (tau q1) (tau q2)
                 (smin3 (s q1) (s q2) (s p)) (tau p)).
  Proof.
    intros p sg Hin. apply star_In in Hin. destruct Hin as [Hin Hp].
    destruct Hmesh as [Hwf Hok].
    destruct (Hwf sg Hin) as [Hlen [Hnd _]].
    assert (Hcfg : In (tri_of p sg) mesh_cfgs).
    { unfold mesh_cfgs. apply in_flat_map. exists sg. split; [exact Hin|].
      apply (in_map (fun q => tri_of q sg)). exact Hp. }
    pose proof (Hok sg p Hin Hp) as Htri.
    destruct sg as [|a [|b [|c [|d r]]]]; simpl in Hlen; try discriminate.
    assert (Hnb : forall q, In q [a; b; c] -> q <> p -> neighbour M p q).
    { intros q Hq Hqp. split; [auto|]. exists [a; b; c]. auto. }
    destruct (opp3 a b c p Hnd Hp) as [[-> E]|[[-> E]|[-> E]]].
    - exists b, c. unfold tri_of, facet_of in *. rewrite E in *.
      assert (Hd : det (X b) (Y b) (X c) (Y c) (X a) (Y a) <> 0)
        by (destruct Htri as [Hd _]; exact Hd).
      assert (Hd0 : det (X a) (Y a) (X b) (Y b) (X c) (Y c) <> 0).
      { replace (det (X a) (Y a) (X b) (Y b) (X c) (Y c))
          with (det (X b) (Y b) (X c) (Y c) (X a) (Y a))
          by (unfold det, ux, uy, vx, vy; ring). exact Hd. }
      assert (Hna : NoDup [a; b; c]) by exact Hnd.
      inversion Hnd as [|? ? Ha1 Hnd2]. inversion Hnd2 as [|? ? Hb1 _].
      simpl in Ha1, Hb1.
      split; [reflexivity|]. split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|].
      split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|]. split; [reflexivity|].
      split; [reflexivity|]. split; [exact Htri|]. split; [exact Hcfg|].
      intro tau. simpl. rewrite <- (smin3_cycle (s a)).
      symmetry. apply causal2_cycle. exact Hd0.
    - exists a, c. unfold tri_of, facet_of in *. rewrite E in *.
      assert (Hd : det (X a) (Y a) (X c) (Y c) (X b) (Y b) <> 0)
        by (destruct Htri as [Hd _]; exact Hd).
      assert (Hd0 : det (X a) (Y a) (X b) (Y b) (X c) (Y c) <> 0).
      { replace (det (X a) (Y a) (X b) (Y b) (X c) (Y c))
          with (- det (X a) (Y a) (X c) (Y c) (X b) (Y b))
          by (unfold det, ux, uy, vx, vy; ring). intro E0. apply Hd. lra. }
      inversion Hnd as [|? ? Ha1 Hnd2]. inversion Hnd2 as [|? ? Hb1 _].
      simpl in Ha1, Hb1.
      split; [reflexivity|]. split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|].
      split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|]. split; [reflexivity|].
      split; [reflexivity|]. split; [exact Htri|]. split; [exact Hcfg|].
      intro tau. simpl. rewrite <- (smin3_swap (s a)).
      symmetry. apply causal2_swap. exact Hd0.
    - exists a, b. unfold tri_of, facet_of in *. rewrite E in *.
      inversion Hnd as [|? ? Ha1 Hnd2]. inversion Hnd2 as [|? ? Hb1 _].
      simpl in Ha1, Hb1.
      split; [reflexivity|]. split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|].
      split; [apply Hnb; [simpl; tauto|intro; subst; simpl in *; tauto]|]. split; [reflexivity|].
      split; [reflexivity|]. split; [exact Htri|]. split; [exact Hcfg|].
      intro tau. simpl. tauto.
  Qed.

  Lemma mesh_cfgs_ok : forall c, In c mesh_cfgs -> tri_ok c.
  Proof.
    intros c Hc. unfold mesh_cfgs in Hc. apply in_flat_map in Hc.
    destruct Hc as [sg [Hsg Hc]]. apply in_map_iff in Hc. destruct Hc as [q [<- Hq]].
    apply (proj2 Hmesh); assumption.
  Qed.

  Theorem eps2d_pos : 0 < eps2d.
  Proof. apply eps_global_pos; [exact Hs0|exact mesh_cfgs_ok]. Qed.

  Lemma edge_causal : forall x1 y1 x2 y2 xp yp t1 t2 sv t,
    det x1 y1 x2 y2 xp yp <> 0 -> 0 <= sv ->
    causal2 x1 y1 x2 y2 xp yp t1 t2 sv t -> gradphi2 x1 y1 x2 y2 t1 t2 <= sv ^ 2.
  Proof.
    intros x1 y1 x2 y2 xp yp t1 t2 sv t Hd Hsv H.
    apply (causal_window_2d _ _ _ _ _ _ _ _ Hd sv t Hsv) in H. tauto.
  Qed.

  Lemma smin3_pos : forall a b c, 0 <= smin3 (s a) (s b) (s c).
  Proof.
    intros a b c. pose proof (Hs a). pose proof (Hs b). pose proof (Hs c).
    unfold smin3. repeat apply Rmin_glb; lra.
  Qed.

  Lemma face_causal_iff : forall q1 q2 p tau t,
    face_causal_all (X p) (Y p) (s p)
      (mkFacet2 (X q1) (Y q1) (X q2) (Y q2) (tau q1) (tau q2) (s q1) (s q2)) t <->
    causal2 (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p) (tau q1) (tau q2)
            (smin3 (s q1) (s q2) (s p)) t.
  Proof.
    intros q1 q2 p tau t. unfold face_causal_all. cbn [ex1 ey1 ex2 ey2 et1 et2 es1 es2].
    pose proof (Hs q1). pose proof (Hs q2). pose proof (Hs p).
    apply causal_all_vertices; lra.
  Qed.

  (** Lemmas 1 and 2 on the 2D mesh: one eps for the mesh *)
  Theorem lemma12_mesh_2d : forall tau p,
    front_causal M causal2d tau -> legal M tau p -> tau p < T ->
    tau p < pitch2d tau p /\ pitch2d tau p <= T /\
    Rmin T (tau p + eps2d) <= pitch2d tau p /\
    front_causal M causal2d (raise tau p (pitch2d tau p)).
  Proof.
    intros tau p Hc Hleg HT.
    set (st := map (facet_of tau p) (star M p)).
    assert (Hhyp : forall e, In e st ->
              facet_hyps mesh_cfgs s0 (X p) (Y p) (s p) (tau p) e /\
              face_causal_all (X p) (Y p) (s p) e (tau p)).
    { intros e He. unfold st in He. apply in_map_iff in He. destruct He as [sg [<- Hsg]].
      destruct (star_facet p sg Hsg)
        as [q1 [q2 [Eo [Hn1 [Hn2 [Etri [Efac [Hok [Hcfg Hiff]]]]]]]]].
      rewrite Efac.
      assert (Hcs := proj1 (Hiff tau) (Hc sg (proj1 (proj1 (star_In M p sg) Hsg)))).
      destruct Hok as [Hd _]. rewrite Etri in Hd. unfold tri_det in Hd. simpl in Hd.
      split.
      - unfold facet_hyps, facet_tri. cbn [ex1 ey1 ex2 ey2 et1 et2 es1 es2].
        rewrite <- Etri. split; [exact Hcfg|]. split; [apply Hs|]. split; [apply Hs|].
        split; [apply Hleg; exact Hn1|]. split; [apply Hleg; exact Hn2|].
        unfold smin. cbn [es1 es2].
        exact (edge_causal _ _ _ _ _ _ _ _ _ _ Hd (smin3_pos q1 q2 p) Hcs).
      - apply face_causal_iff. exact Hcs. }
    destruct (lemma12_global_2d mesh_cfgs s0 (X p) (Y p) (s p) T (tau p) st
                mesh_cfgs_ok Hs0 (Hs p) HT Hhyp) as [A [B C]].
    assert (Ep : pitch2d tau p = apex2 (X p) (Y p) (s p) T st) by reflexivity.
    rewrite Ep. split; [exact B|]. split; [apply fold_Rmin_T_le|]. split.
    - unfold eps2d. unfold Rmin in A |- *. destruct Rle_dec; destruct Rle_dec; lra.
    - intros sg Hin. destruct (In_dec Nat.eq_dec p sg) as [Hp|Hp].
      + assert (Hsg : In sg (star M p)) by (apply star_In; auto).
        destruct (star_facet p sg Hsg)
          as [q1 [q2 [Eo [Hn1 [Hn2 [Etri [Efac [Hok [Hcfg Hiff]]]]]]]]].
        apply Hiff. rewrite raise_at.
        rewrite (raise_other tau p _ q1) by (destruct Hn1; auto).
        rewrite (raise_other tau p _ q2) by (destruct Hn2; auto).
        apply (face_causal_iff q1 q2 p tau). rewrite <- Efac.
        apply C. unfold st. apply in_map. exact Hsg.
      + apply (causal2d_local tau); [|apply Hc, Hin].
        intros v Hv. rewrite raise_other; [reflexivity|]. intro E. subst. contradiction.
  Qed.

  (** delta of the mesh: the smallest tri_delta over its configurations *)
  Definition delta2d : R := minl 1 (map tri_delta mesh_cfgs).

  Lemma delta2d_pos : 0 < delta2d.
  Proof.
    unfold delta2d. apply minl_pos; [lra|]. intros y Hy. apply in_map_iff in Hy.
    destruct Hy as [c [<- Hc]]. apply tri_delta_pos. apply (mesh_cfgs_ok c Hc).
  Qed.

  (** the paper's "volume larger than eps": every simplex of the tent,
      (q1, tau q1) (q2, tau q2) (p, tau p) (p, p'), has
      6 * volume >= min(T - tau p, eps2d) * delta2d^2 > 0 *)
  Theorem tent_volume_2d : forall tau p sg,
    front_causal M causal2d tau -> legal M tau p -> tau p < T -> In sg (star M p) ->
    exists q1 q2, opposite p sg = [q1; q2] /\
      0 < Rmin (T - tau p) eps2d * (delta2d * delta2d) /\
      Rmin (T - tau p) eps2d * (delta2d * delta2d) <=
      Rabs (tent_det (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p) (tau q1) (tau q2) (tau p)
                     (pitch2d tau p)).
  Proof.
    intros tau p sg Hc Hl HT Hsg.
    destruct (lemma12_mesh_2d tau p Hc Hl HT) as [_ [_ [H3 _]]].
    destruct (star_facet p sg Hsg)
      as [q1 [q2 [Eo [_ [_ [Etri [_ [Hok [Hcfg _]]]]]]]]].
    exists q1, q2. split; [exact Eo|].
    pose proof delta2d_pos as Hd0. pose proof eps2d_pos as He.
    assert (Hm : 0 < Rmin (T - tau p) eps2d) by (apply Rmin_glb_lt; lra).
    split; [apply Rmult_lt_0_compat; [exact Hm|nra]|].
    destruct Hok as [Hd _]. rewrite Etri in Hd. unfold tri_det in Hd. simpl in Hd.
    assert (Hdel : delta2d <= tri_delta (tri_of p sg))
      by (unfold delta2d; apply minl_le; apply in_map; exact Hcfg).
    rewrite Etri in Hdel. unfold tri_delta in Hdel. simpl in Hdel.
    pose proof (Rmin_l (w (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p))
                       (height_q2 (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p))).
    pose proof (Rmin_r (w (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p))
                       (height_q2 (X q1) (Y q1) (X q2) (Y q2) (X p) (Y p))).
    apply (tent_volume_lower_bound _ _ _ _ _ _ _ _ _ Hd); try lra.
    unfold Rmin in H3 |- *. destruct Rle_dec; destruct Rle_dec; lra.
  Qed.
End Mesh2D.

(** Example: the one-triangle mesh (0,0) (2,0) (1,2) (acute) *)
Definition tri1 : space_mesh := mk_mesh 3 [[0; 1; 2]%nat].
Definition tri1_X (v : vertex) : R := match v with 0%nat => 0 | 1%nat => 2 | _ => 1 end.
Definition tri1_Y (v : vertex) : R := match v with 2%nat => 2 | _ => 0 end.

Lemma tri1_mesh2d : mesh2d tri1 tri1_X tri1_Y.
Proof.
  split.
  - intros sg [<-|[]]. split; [reflexivity|]. split.
    + repeat constructor; simpl; intuition lia.
    + intros v Hv. simpl in Hv |- *. intuition lia.
  - intros sg p [<-|[]] Hp. simpl in Hp.
    destruct Hp as [<-|[<-|[<-|[]]]];
      unfold tri_of, tri_ok, tri_det, acute, angle_q1_acute, angle_q2_acute, angle_p_acute,
        det, ux, uy, vx, vy; simpl; split; try lra; repeat split; lra.
Qed.

Example eps2d_tri1_pos : 0 < eps2d tri1 tri1_X tri1_Y 1.
Proof. apply (eps2d_pos tri1 tri1_X tri1_Y 1 tri1_mesh2d Rlt_0_1). Qed.

(** with s = 1 the eps of tri1 is >= 1/2 (it is 8 / (5 sqrt 5) ~ 0.72): the
    three configurations have min(a1, a2) = 2/5, 2/5, 1/2 and
    delta_T = 4 / sqrt 5 *)
Lemma sqrt4 : sqrt 4 = 2.
Proof. replace 4 with (2 * 2) by ring. apply sqrt_square. lra. Qed.

Lemma sqrt5_bounds : 2 < sqrt 5 < 16 / 5.
Proof.
  split.
  - rewrite <- sqrt4. apply sqrt_lt_1_alt. lra.
  - replace (16 / 5) with (sqrt ((16 / 5) * (16 / 5))) by (apply sqrt_square; lra).
    apply sqrt_lt_1_alt. lra.
Qed.

Lemma tri_val_ge : forall c, 2 / 5 <= Rmin (a1 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c))
                                           (a2 (qx1 c) (qy1 c) (qx2 c) (qy2 c) (px c) (py c)) ->
  5 / 4 <= tri_delta c -> 1 / 2 <= tri_val c.
Proof. intros c H1 H2. unfold tri_val. nra. Qed.

Lemma cfgs_tri1 : mesh_cfgs tri1 tri1_X tri1_Y =
  [mkTri 2 0 1 2 0 0; mkTri 0 0 1 2 2 0; mkTri 0 0 2 0 1 2].
Proof. reflexivity. Qed.

Lemma val_c1 : 1 / 2 <= tri_val (mkTri 2 0 1 2 0 0).
Proof.
  pose proof sqrt5_bounds as [S1 S2].
  apply tri_val_ge; simpl.
  - assert (E2 : a2 2 0 1 2 0 0 = 2 / 5) by (unfold a2, L2, vx, vy, ux, uy; field).
    unfold a1. rewrite E2. unfold Rmin. destruct Rle_dec; lra.
  - unfold tri_delta, w, height_q2, det, L2, vx, vy, ux, uy; cbn [qx1 qy1 qx2 qy2 px py].
    replace ((1 - 2) * (0 - 0) - (2 - 0) * (0 - 2)) with 4 by ring.
    replace ((1 - 2) * (1 - 2) + (2 - 0) * (2 - 0)) with 5 by ring.
    replace ((0 - 2) ^ 2 + (0 - 0) ^ 2) with 4 by ring.
    rewrite sqrt4, Rabs_pos_eq by lra.
    assert (5 / 4 <= 4 / sqrt 5).
    { apply Rle_trans with (4 / (16 / 5)); [replace (4 / (16 / 5)) with (5 / 4) by field; lra|].
      unfold Rdiv. apply Rmult_le_compat_l; [lra|]. apply Rinv_le_contravar; lra. }
    unfold Rmin. destruct Rle_dec; lra.
Qed.

Lemma val_c2 : 1 / 2 <= tri_val (mkTri 0 0 1 2 2 0).
Proof.
  pose proof sqrt5_bounds as [S1 S2].
  apply tri_val_ge; simpl.
  - assert (E2 : a2 0 0 1 2 2 0 = 2 / 5) by (unfold a2, L2, vx, vy, ux, uy; field).
    unfold a1. rewrite E2. unfold Rmin. destruct Rle_dec; lra.
  - unfold tri_delta, w, height_q2, det, L2, vx, vy, ux, uy; cbn [qx1 qy1 qx2 qy2 px py].
    replace ((1 - 0) * (0 - 0) - (2 - 0) * (2 - 0)) with (- (4)) by ring.
    replace ((1 - 0) * (1 - 0) + (2 - 0) * (2 - 0)) with 5 by ring.
    replace ((2 - 0) ^ 2 + (0 - 0) ^ 2) with 4 by ring.
    rewrite sqrt4, Rabs_Ropp, Rabs_pos_eq by lra.
    assert (5 / 4 <= 4 / sqrt 5).
    { apply Rle_trans with (4 / (16 / 5)); [replace (4 / (16 / 5)) with (5 / 4) by field; lra|].
      unfold Rdiv. apply Rmult_le_compat_l; [lra|]. apply Rinv_le_contravar; lra. }
    unfold Rmin. destruct Rle_dec; lra.
Qed.

Lemma val_c3 : 1 / 2 <= tri_val (mkTri 0 0 2 0 1 2).
Proof.
  pose proof sqrt5_bounds as [S1 S2].
  apply tri_val_ge; simpl.
  - assert (E2 : a2 0 0 2 0 1 2 = 1 / 2) by (unfold a2, L2, vx, vy, ux, uy; field).
    unfold a1. rewrite E2. unfold Rmin. destruct Rle_dec; lra.
  - unfold tri_delta, w, height_q2, det, L2, vx, vy, ux, uy; cbn [qx1 qy1 qx2 qy2 px py].
    replace ((2 - 0) * (2 - 0) - (0 - 0) * (1 - 0)) with 4 by ring.
    replace ((2 - 0) * (2 - 0) + (0 - 0) * (0 - 0)) with 4 by ring.
    replace ((1 - 0) ^ 2 + (2 - 0) ^ 2) with 5 by ring.
    rewrite sqrt4, Rabs_pos_eq by lra.
    assert (5 / 4 <= 4 / sqrt 5).
    { apply Rle_trans with (4 / (16 / 5)); [replace (4 / (16 / 5)) with (5 / 4) by field; lra|].
      unfold Rdiv. apply Rmult_le_compat_l; [lra|]. apply Rinv_le_contravar; lra. }
    replace (4 / 2) with 2 by field.
    unfold Rmin. destruct Rle_dec; lra.
Qed.

Lemma eps2d_tri1_ge : 1 / 2 <= eps2d tri1 tri1_X tri1_Y 1.
Proof.
  unfold eps2d, eps_global. rewrite cfgs_tri1. simpl.
  pose proof val_c1. pose proof val_c2. pose proof val_c3.
  rewrite Rmult_1_l. apply Rmin_glb; [lra|]. apply Rmin_glb; lra.
Qed.
