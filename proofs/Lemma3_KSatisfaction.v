(* Lemma3_KSatisfaction.v -- Lemma 3 of Ungor & Sheffer (k-satisfaction),
   on the shared model Model.v.

   THE PAPER.
     Definition 3 (k-satisfaction): "A mesh M of a domain D k-satisfies a
     cone constraint function alpha() if the mesh elements can be subdivided
     into groups of k or less elements such that the outside faces of each
     group satisfy the cone constraint."
     Lemma 3 (k-satisfaction): "The tent-pitching algorithm generates a mesh
     that k-satisfies the cone constraint alpha() where k is the highest node
     degree in the input space sub-domain mesh."  (Its proof: a tent has
     |N(p)| simplices, |N(p)| - 1 on the boundary, and its outer faces are
     causal by Lemma 2.)

   THE DEFINITIONS HERE.
   - A space-time face f (a list of space-time points) is causal
     ([causal_face M causal_on f]) when its space vertices are pairwise
     distinct (f is not vertical), they are (as a set) a simplex s of M, and
     causal_on tau s holds for every front tau taking f's times at f's
     vertices (such fronts exist: [front_through_agrees]; for a [local]
     causal_on one of them decides: [causal_face_intro]).  It is read from
     the face's own points, not from its tent.  A vertical face (two points
     over one space vertex) is never causal.
   - [outside_face G f]: f is a face of the simplex at some position i of
     the group G, and (as a set of points) no face of the simplex at any
     other position of G.
   - [boundary_face M f]: f is vertical and exactly one simplex of M (by
     position) contains its space vertices: f is over the boundary of the
     space domain.  These are exempted: Definition 3 read literally would
     demand the cone constraint on them too, which no vertical face can meet
     (alpha <= alpha_1 < pi/2), while every tent at a boundary vertex has
     such faces; the paper evidently means the faces between groups.
   - [k_satisfies M causal_on k mesh groups] (Definition 3): mesh is a
     permutation of the concatenation of the groups (a subdivision), every
     group has <= k simplices, and every outside face of every group is
     causal or a boundary face.
   - The run: a space mesh M (well_formed n M), a causality predicate
     causal_on that is [local], a causal initial front tau0, a run ps with
     [good_run] (each apex strictly above its base, every front causal: what
     Lemmas 1 and 2 supply).  Groups = the tents; kmax M = the largest star;
     max_degree M = the highest node degree |N(p)| ([degree]).

   THE THEOREMS.
   Any n:
   - [lemma3_k_satisfaction]: the tent mesh k-satisfies the constraint with
     groups = the tents and k = kmax M.  Via [outside_causal_or_lateral]
     (an outside face of a tent is its bottom face or a top face, both
     causal, or a vertical face over a facet through the base lying in only
     one simplex of star(base)), [lateral_boundary] (such a face is a
     boundary face), [tent_size] (|tent| = |star(base)|), [star_le_kmax].
   - [k_lower_bound] (no grouping does better): if M is conforming (a facet
     lies in at most two simplices) with no simplex listed twice, every
     grouping satisfying Definition 3 has k >= |star(base T)| for every tent
     T with a star connected through facets at its centre.
   - Why the groups are the tents (what the certifier recovers):
     [shared_face_causal]: a face shared by simplices of two different tents
     is causal (fronts rise strictly, so no two tents share a vertical
     face); [coupled_same_tent]: simplices joined by a chain of non-causal
     shared faces are in one tent; [adjacent_coupled], [tent_is_coupled]:
     tent simplices over star simplices sharing a facet through the base are
     coupled; [coupled_iff_same_tent]: with every star connected through
     facets at its centre, the coupled groups are exactly the tents.
   n = 2: [star_le_degree_2d] (|star(p)| <= deg(p) on a conforming
     triangulation, by double counting: each triangle of star(p) holds 2
     neighbours, each edge pq lies in <= 2 triangles), hence
     [lemma3_as_stated_2d]: k = the highest node degree works.
   n = 1: [star_le_degree_1d] (no two segments on the same two vertices),
     hence [lemma3_as_stated_1d].
   n = 3: [degree_k_fails]: if a pitched base has a connected star larger
     than the highest node degree, NO grouping satisfies Definition 3 with
     k = the highest degree.  This happens: in a tetrahedral mesh an
     interior vertex of degree d has 2d - 4 tetrahedra (Euler on its link).
     [icosa_k]: the icosahedral star (centre of degree 12 = the highest
     degree, 20 tetrahedra, all dihedral angles acute, 69.1 to 72 degrees),
     flat front, centre pitched: k = 20 works, k = 12 does not.
     [paper_k_fails_3d], [octa_k]: the same on the octahedral star
     (degree 6, 8 tetrahedra; right-angled, so outside the paper's
     acuteness hypothesis, but the simplest).

   VERDICT.  n = 1, 2: holds as stated (k = highest node degree), for
   conforming meshes, with the domain's lateral boundary faces exempted
   explicitly.  Any n: holds with k = the largest star, and that k is
   optimal (stronger than the paper).  n = 3: FALSE as stated (the paper
   claims its proofs apply to any n): k must be at least the largest star,
   which exceeds the highest degree, on an acute mesh too.  The combinatorial
   model has no coordinates: acuteness of the icosahedral star is checked
   outside Coq (a comment below); the failure does not depend on geometry.

   Property tests: Lemma3_KBound.TentSizeEqualsStar,
   Lemma3_KBound.CertifierGroupsAreTheTents
   (verify/properties/lemma3_k_bound.cpp); kernel: tents::SpaceMesh::star,
   tents::SpaceMesh::largest_star, the certifier's grouping
   tents::verify::detail::group_simplices (verify/certify/src/groups.cpp:
   union of simplices across non-causal interior faces = [coupled]),
   called by tents::verify::certify. *)

Require Import Reals Lra List Arith Lia Relations Permutation.
Require Import Tents.Model.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Faces, outside faces, causal faces, Definition 3 *)

(** Two faces are the same when they have the same points. *)
Definition same_points (f g : st_simplex) : Prop := forall x, In x f <-> In x g.

(** f is a face of the space-time simplex S (as a set of points). *)
Definition face_of (f S : st_simplex) : Prop :=
  exists g, In g (faces S) /\ same_points f g.

(** f is an outside face of the group G: a face of the simplex at some
    position i of G that is no face of the simplex at any other position. *)
Definition outside_face (G : list st_simplex) (f : st_simplex) : Prop :=
  exists i S, nth_error G i = Some S /\ In f (faces S) /\
    forall j S', nth_error G j = Some S' -> j <> i -> ~ face_of f S'.

(** tau takes f's times at f's space vertices. *)
Definition agrees (tau : front) (f : st_simplex) : Prop :=
  forall v t, In (v, t) f -> tau v = t.

(** f is causal: not vertical (distinct space vertices), over a simplex s of
    M, and every front through f's points is causal on s. *)
Definition causal_face (M : space_mesh) (causal_on : front -> simplex -> Prop)
  (f : st_simplex) : Prop :=
  NoDup (map fst f) /\
  exists s, In s (simplices M) /\ (forall v, In v s <-> In v (map fst f)) /\
    forall tau, agrees tau f -> causal_on tau s.

(** f is a vertical face over the boundary of the space domain: two of its
    points are over one space vertex, and exactly one simplex of M (counted
    by position) contains its space vertices. *)
Definition boundary_face (M : space_mesh) (f : st_simplex) : Prop :=
  ~ NoDup (map fst f) /\
  exists i s, nth_error (simplices M) i = Some s /\ incl (map fst f) s /\
    forall j s2, nth_error (simplices M) j = Some s2 -> incl (map fst f) s2 -> j = i.

(** Definition 3: the groups subdivide the mesh (every simplex in exactly
    one group: a permutation of the concatenation), each has <= k simplices,
    and their outside faces are causal (or on the domain boundary). *)
Definition k_satisfies (M : space_mesh) (causal_on : front -> simplex -> Prop)
  (k : nat) (mesh : list st_simplex) (groups : list (list st_simplex)) : Prop :=
  Permutation mesh (concat groups) /\
  (forall G, In G groups -> (length G <= k)%nat) /\
  (forall G f, In G groups -> outside_face G f ->
     causal_face M causal_on f \/ boundary_face M f).

(** k: the largest star over the vertices 0..nverts-1. *)
Definition kmax (M : space_mesh) : nat :=
  fold_right max 0%nat (map (fun p => length (star M p)) (seq 0 (nverts M))).

(** The lateral faces of tent T: the vertical face over a facet e of a
    simplex s of star(p) with p in e, when e lies in no other simplex of
    star(p) (by position). *)
Definition lateral (M : space_mesh) (T : tent) (f : st_simplex) : Prop :=
  exists i s e, nth_error (star M (base T)) i = Some s /\ In e (faces s) /\
    In (base T) e /\ f = (base T, apex T) :: lift (bottom T) e /\
    forall j s2, nth_error (star M (base T)) j = Some s2 -> incl e s2 -> j = i.

(** Coupling (what the certifier computes): two simplices of the tent mesh
    are coupled when they share a face that is not causal. *)
Definition coupled (M : space_mesh) (causal_on : front -> simplex -> Prop)
  (tau0 : front) (ps : list pitch) (S1 S2 : st_simplex) : Prop :=
  In S1 (tent_mesh M tau0 ps) /\ In S2 (tent_mesh M tau0 ps) /\
  exists f, In f (faces S1) /\ face_of f S2 /\ ~ causal_face M causal_on f.

(** s1 and s2 of star(p) share a facet through p. *)
Definition adjacent_in_star (M : space_mesh) (p : vertex) (s1 s2 : simplex) : Prop :=
  In s1 (star M p) /\ In s2 (star M p) /\
  exists e1 e2, In e1 (faces s1) /\ In e2 (faces s2) /\ In p e1 /\ incl e1 e2 /\ incl e2 e1.

(** star(p) is connected through facets containing p. *)
Definition star_connected (M : space_mesh) (p : vertex) : Prop :=
  forall s1 s2, In s1 (star M p) -> In s2 (star M p) ->
    clos_refl_trans _ (adjacent_in_star M p) s1 s2.

(** M is conforming (a pseudo-manifold): a facet of a simplex of M lies in
    at most one other simplex of M. *)
Definition conforming (M : space_mesh) : Prop :=
  forall s1 s2 s3 e, In s1 (simplices M) -> In s2 (simplices M) -> In s3 (simplices M) ->
    In e (faces s1) -> incl e s2 -> incl e s3 -> s2 <> s1 -> s3 <> s1 -> s2 = s3.

(* ------------------------------------------------------------------ *)
(** * Lists *)

Lemma faces_split {A} : forall (l : list A) e, In e (faces l) ->
  exists l1 a l2, l = l1 ++ a :: l2 /\ e = l1 ++ l2.
Proof.
  induction l as [|b l IH]; simpl; intros e H; [contradiction|].
  destruct H as [<-|H].
  - exists [], b, l. auto.
  - apply in_map_iff in H. destruct H as [e' [<- He']].
    destruct (IH e' He') as [l1 [a [l2 [-> ->]]]].
    exists (b :: l1), a, l2. auto.
Qed.

Lemma faces_app {A} : forall (l1 l2 : list A) a, In (l1 ++ l2) (faces (l1 ++ a :: l2)).
Proof.
  induction l1 as [|b l1 IH]; simpl; intros l2 a; [left; reflexivity|].
  right. apply in_map. apply IH.
Qed.

Lemma faces_map {A B} (g : A -> B) : forall l, faces (map g l) = map (map g) (faces l).
Proof.
  induction l as [|a l IH]; simpl; [reflexivity|]. f_equal.
  rewrite IH, !map_map. reflexivity.
Qed.

Lemma faces_incl {A} : forall (l e : list A), In e (faces l) -> incl e l.
Proof.
  intros l e H. destruct (faces_split l e H) as [l1 [a [l2 [-> ->]]]].
  intros x Hx. apply in_app_iff in Hx. apply in_app_iff. simpl. tauto.
Qed.

Lemma lift_In : forall tau l x, In x (lift tau l) <-> exists v, x = (v, tau v) /\ In v l.
Proof.
  intros. unfold lift. rewrite in_map_iff. split; intros [v [H1 H2]]; exists v; auto.
Qed.

Lemma lift_fst : forall tau l, map fst (lift tau l) = l.
Proof. intros tau l. induction l as [|a l IH]; simpl; congruence. Qed.

Lemma incl_or_out : forall (l m : list nat), incl l m \/ exists q, In q l /\ ~ In q m.
Proof.
  induction l as [|a l IH]; intro m.
  - left. intros x [].
  - destruct (in_dec Nat.eq_dec a m) as [Ha|Ha].
    + destruct (IH m) as [H|[q [Hq Hqm]]].
      * left. intros x [<-|Hx]; auto.
      * right. exists q. split; [right|]; auto.
    + right. exists a. split; [left|]; auto.
Qed.

(** A set of n distinct vertices inside a simplex of n+1 distinct vertices
    is (as a set) one of its facets. *)
Lemma facet_of_superset : forall n (e s2 : list nat), NoDup e -> length e = n -> NoDup s2 ->
  length s2 = S n -> incl e s2 -> exists e2, In e2 (faces s2) /\ incl e e2 /\ incl e2 e.
Proof.
  intros n e s2 Hne Hle Hns Hls Hinc.
  destruct (incl_or_out s2 e) as [H|[q [Hq Hqe]]].
  - pose proof (NoDup_incl_length Hns H). lia.
  - destruct (in_split q s2 Hq) as [m1 [m2 Es]]. subst s2.
    assert (Hee : incl e (m1 ++ m2)).
    { intros x Hx. pose proof (Hinc x Hx) as H. apply in_app_iff in H.
      apply in_app_iff. destruct H as [H|[H|H]]; auto. subst. contradiction. }
    exists (m1 ++ m2). split; [apply faces_app|]. split; [exact Hee|].
    apply NoDup_length_incl; [exact Hne| |exact Hee].
    rewrite app_length in Hls |- *. simpl in Hls. lia.
Qed.

Lemma fold_max_ge : forall (l : list nat) x, In x l -> (x <= fold_right max 0 l)%nat.
Proof.
  induction l as [|a l IH]; simpl; intros x H; [contradiction|].
  destruct H as [E|H]; [subst; lia|]. specialize (IH x H). lia.
Qed.

Lemma filter_nth {A} (P : A -> bool) : forall l j y, nth_error l j = Some y -> P y = true ->
  exists j', nth_error (filter P l) j' = Some y.
Proof.
  induction l as [|a l IH]; intros j y Hj Hy; [destruct j; discriminate|].
  destruct j as [|j]; simpl in Hj.
  - injection Hj as ->. simpl. rewrite Hy. exists 0%nat. reflexivity.
  - destruct (IH j y Hj Hy) as [j' Hj']. simpl. destruct (P a).
    + exists (S j'). exact Hj'.
    + exists j'. exact Hj'.
Qed.

(** Two positions of l whose elements pass the filter give two positions of
    the filtered list. *)
Lemma filter_two {A} (P : A -> bool) : forall l i j x y,
  nth_error l i = Some x -> nth_error l j = Some y -> P x = true -> P y = true -> i <> j ->
  exists i' j', i' <> j' /\ nth_error (filter P l) i' = Some x /\
                nth_error (filter P l) j' = Some y.
Proof.
  induction l as [|a l IH]; intros i j x y Hi Hj Hx Hy Hij; [destruct i; discriminate|].
  destruct i as [|i], j as [|j]; simpl in Hi, Hj; [lia| | |].
  - injection Hi as ->. destruct (filter_nth P l j y Hj Hy) as [j' Hj'].
    exists 0%nat, (S j'). simpl. rewrite Hx. auto.
  - injection Hj as ->. destruct (filter_nth P l i x Hi Hx) as [i' Hi'].
    exists (S i'), 0%nat. simpl. rewrite Hy. auto.
  - destruct (IH i j x y Hi Hj Hx Hy ltac:(lia)) as [i' [j' [Hn [Hi' Hj']]]].
    simpl. destruct (P a).
    + exists (S i'), (S j'). simpl. auto.
    + exists i', j'. auto.
Qed.

(** [causal_face] is not vacuous: a non-vertical face has a front through
    its points, and for a local predicate one such front decides. *)
Definition front_through (f : st_simplex) : front :=
  fun v => match find (fun x => Nat.eqb (fst x) v) f with Some x => snd x | None => 0 end.

Lemma front_through_agrees : forall f, NoDup (map fst f) -> agrees (front_through f) f.
Proof.
  induction f as [|[u t] f IH]; intros Hnd v t' Hin; [destruct Hin|].
  simpl in Hnd. apply NoDup_cons_iff in Hnd as [Hu Hnd].
  unfold front_through. simpl. destruct Hin as [E|Hin].
  - injection E as -> ->. rewrite Nat.eqb_refl. reflexivity.
  - assert (Hv : u <> v).
    { intro E. subst v. apply Hu. apply in_map_iff. exists (u, t'). auto. }
    apply Nat.eqb_neq in Hv. rewrite Hv. exact (IH Hnd v t' Hin).
Qed.

Lemma causal_face_intro : forall M c f s, local c -> NoDup (map fst f) ->
  In s (simplices M) -> (forall v, In v s <-> In v (map fst f)) ->
  (exists tau, agrees tau f /\ c tau s) -> causal_face M c f.
Proof.
  intros M c f s Hl Hnd Hs Hset [tau [Hag Hc]]. split; [exact Hnd|].
  exists s. split; [exact Hs|]. split; [exact Hset|].
  intros tau' Hag'. apply (Hl tau); [|exact Hc].
  intros v Hv. apply Hset in Hv. apply in_map_iff in Hv. destruct Hv as [[v' t] [E Hin]].
  simpl in E. subst v'. rewrite (Hag v t Hin), (Hag' v t Hin). reflexivity.
Qed.

(* ------------------------------------------------------------------ *)
(** * The faces of a tent simplex *)

Lemma tent_faces : forall T s, faces (tent_simplex T s) =
  lift (bottom T) s :: map (fun e => (base T, apex T) :: lift (bottom T) e) (faces s).
Proof.
  intros. unfold tent_simplex. cbn [faces]. f_equal. unfold lift.
  rewrite faces_map, map_map. reflexivity.
Qed.

(** Every face of a tent simplex over s is its bottom face (the old front
    over s), or p' with the old front over s minus one vertex a. *)
Lemma tent_face_cases : forall T s f, In f (faces (tent_simplex T s)) ->
  f = lift (bottom T) s \/
  exists l1 a l2, s = l1 ++ a :: l2 /\ f = (base T, apex T) :: lift (bottom T) (l1 ++ l2).
Proof.
  intros T s f H. rewrite tent_faces in H. destruct H as [<-|H]; [left; reflexivity|].
  right. apply in_map_iff in H. destruct H as [e [<- He]].
  destruct (faces_split s e He) as [l1 [a [l2 [-> ->]]]]. exists l1, a, l2. auto.
Qed.

Lemma tent_simplex_points : forall T s x, In x (tent_simplex T s) ->
  x = (base T, apex T) \/ exists v, x = (v, bottom T v) /\ In v s.
Proof.
  intros T s x [<-|H]; [left; reflexivity|]. right. apply lift_In. exact H.
Qed.

(** The bottom face is causal when the old front is. *)
Lemma bottom_causal : forall M c T s, NoDup s -> In s (simplices M) -> local c ->
  front_causal M c (bottom T) -> causal_face M c (lift (bottom T) s).
Proof.
  intros M c T s Hnd Hs Hl Hc. split.
  - rewrite lift_fst. exact Hnd.
  - exists s. split; [exact Hs|]. split.
    + intro v. rewrite lift_fst. tauto.
    + intros tau Hag. apply (Hl (bottom T)); [|apply Hc, Hs].
      intros v Hv. symmetry. apply Hag. apply lift_In. exists v. auto.
Qed.

(** The top face (drop the old base point (p, tau p)) is causal when the
    new front is. *)
Lemma top_causal : forall M c T l1 l2, NoDup (l1 ++ base T :: l2) ->
  In (l1 ++ base T :: l2) (simplices M) -> local c -> front_causal M c (top T) ->
  causal_face M c ((base T, apex T) :: lift (bottom T) (l1 ++ l2)).
Proof.
  intros M c T l1 l2 Hnd Hs Hl Hc. split.
  - simpl. rewrite lift_fst. constructor.
    + apply (NoDup_remove_2 _ _ _ Hnd).
    + apply (NoDup_remove_1 _ _ _ Hnd).
  - exists (l1 ++ base T :: l2). split; [exact Hs|]. split.
    + intro v. simpl. rewrite lift_fst, !in_app_iff. simpl. tauto.
    + intros tau Hag. apply (Hl (top T)); [|apply Hc, Hs].
      intros v Hv. destruct (Nat.eq_dec v (base T)) as [E|Hvp].
      * rewrite E. unfold top. rewrite raise_at. symmetry. apply Hag. left. reflexivity.
      * unfold top. rewrite raise_other by exact Hvp. symmetry. apply Hag. right.
        apply lift_In. exists v. split; [reflexivity|].
        apply in_app_iff in Hv. apply in_app_iff. destruct Hv as [Hv|[Hv|Hv]]; auto.
        congruence.
Qed.

(** A face with two points over one space vertex is never causal. *)
Lemma vertical_not_causal : forall M c tau p t l, In p l ->
  ~ causal_face M c ((p, t) :: lift tau l).
Proof.
  intros M c tau p t l Hp [Hnd _]. simpl in Hnd. rewrite lift_fst in Hnd.
  apply NoDup_cons_iff in Hnd. tauto.
Qed.

(* ------------------------------------------------------------------ *)
(** * Runs: what every tent of a good run gets *)

Lemma run_tents : forall M c ps tau, front_causal M c tau -> good_run M c tau ps ->
  forall T, In T (tents_of tau ps) ->
  front_causal M c (bottom T) /\ front_causal M c (top T) /\ bottom T (base T) < apex T.
Proof.
  induction ps as [|[p t] ps IH]; simpl; intros tau Hc Hr T HT; [contradiction|].
  destruct Hr as [Hlt [Hc' Hr']]. destruct HT as [<-|HT].
  - unfold top. simpl. auto.
  - exact (IH _ Hc' Hr' T HT).
Qed.

(** The front only rises along a good run. *)
Lemma run_rises : forall M c ps tau j Tj, good_run M c tau ps ->
  nth_error (tents_of tau ps) j = Some Tj -> forall v, tau v <= bottom Tj v.
Proof.
  induction ps as [|[p t] ps IH]; intros tau j Tj Hr Hj v; simpl in Hj.
  - destruct j; discriminate.
  - destruct Hr as [Hlt [_ Hr']]. destruct j as [|j]; simpl in Hj.
    + injection Hj as <-. simpl. lra.
    + specialize (IH _ j Tj Hr' Hj v). unfold raise in IH.
      destruct (Nat.eqb v p) eqn:E; [apply Nat.eqb_eq in E; subst; lra | lra].
Qed.

(** A later tent starts on or above the top of an earlier one. *)
Lemma run_later : forall M c ps tau i j Ti Tj, good_run M c tau ps ->
  nth_error (tents_of tau ps) i = Some Ti -> nth_error (tents_of tau ps) j = Some Tj ->
  (i < j)%nat -> forall v, top Ti v <= bottom Tj v.
Proof.
  induction ps as [|[p t] ps IH]; intros tau i j Ti Tj Hr Hi Hj Hij v; simpl in Hi, Hj.
  - destruct i; discriminate.
  - destruct Hr as [Hlt [_ Hr']]. destruct j as [|j]; [lia|]. simpl in Hj.
    destruct i as [|i]; simpl in Hi.
    + injection Hi as <-. unfold top. simpl. eapply run_rises; eauto.
    + apply (IH (raise tau p t) i j); auto. lia.
Qed.

Lemma run_apex_above : forall M c ps tau, good_run M c tau ps ->
  forall T, In T (tents_of tau ps) -> bottom T (base T) < apex T.
Proof.
  induction ps as [|[p t] ps IH]; simpl; intros tau Hr T HT; [contradiction|].
  destruct Hr as [Hlt [_ Hr']]. destruct HT as [<-|HT]; [exact Hlt|exact (IH _ Hr' T HT)].
Qed.

Lemma NoDup_app_intro {A} : forall (l1 l2 : list A), NoDup l1 -> NoDup l2 ->
  (forall x, In x l1 -> ~ In x l2) -> NoDup (l1 ++ l2).
Proof.
  induction l1 as [|a l1 IH]; simpl; intros l2 H1 H2 Hd; [exact H2|].
  apply NoDup_cons_iff in H1 as [Ha H1]. constructor.
  - rewrite in_app_iff. intros [H|H]; [contradiction|exact (Hd a (or_introl eq_refl) H)].
  - apply IH; [exact H1|exact H2|]. intros x Hx. apply Hd. right. exact Hx.
Qed.

Lemma NoDup_app_inv {A} : forall (l1 l2 : list A), NoDup (l1 ++ l2) -> NoDup l1 /\ NoDup l2.
Proof.
  induction l1 as [|a l1 IH]; simpl; intros l2 H; [split; [constructor|exact H]|].
  apply NoDup_cons_iff in H as [Ha H]. destruct (IH l2 H) as [H1 H2]. split; [|exact H2].
  constructor; [|exact H1]. intro H'. apply Ha. apply in_app_iff. left. exact H'.
Qed.

Lemma NoDup_concat_member {A} : forall (gs : list (list A)) G,
  NoDup (concat gs) -> In G gs -> NoDup G.
Proof.
  intros gs G H HG. destruct (in_split _ _ HG) as [l1 [l2 ->]].
  rewrite concat_app in H. simpl in H.
  apply NoDup_app_inv in H as [_ H]. apply NoDup_app_inv in H as [H _]. exact H.
Qed.

Lemma tent_simplex_inj : forall T s1 s2, tent_simplex T s1 = tent_simplex T s2 -> s1 = s2.
Proof.
  intros T s1 s2 E. unfold tent_simplex in E. injection E as E.
  rewrite <- (lift_fst (bottom T) s1), <- (lift_fst (bottom T) s2), E. reflexivity.
Qed.

(** No simplex of M listed twice => no simplex of the tent mesh twice. *)
Lemma tent_mesh_nodup : forall M c ps tau, NoDup (simplices M) -> good_run M c tau ps ->
  NoDup (flat_map (tent_simplices M) (tents_of tau ps)).
Proof.
  intros M c. induction ps as [|[p t] ps IH]; simpl; intros tau Hnd Hr; [constructor|].
  destruct Hr as [Hlt [_ Hr']]. apply NoDup_app_intro.
  - unfold tent_simplices. apply FinFun.Injective_map_NoDup.
    + intros s1 s2. apply tent_simplex_inj.
    + unfold star. apply NoDup_filter. exact Hnd.
  - apply IH; auto.
  - intros S HS HS'. apply in_flat_map in HS'. destruct HS' as [Tj [HTj HSj]].
    unfold tent_simplices in HS, HSj. apply in_map_iff in HS, HSj.
    destruct HS as [s1 [<- _]]. destruct HSj as [s2 [E _]].
    unfold tent_simplex in E. simpl in E. injection E as Eb Ea _.
    destruct (In_nth_error _ _ HTj) as [j Hj].
    pose proof (run_rises M c ps (raise tau p t) j Tj Hr' Hj p) as Hrise.
    rewrite raise_at in Hrise.
    pose proof (run_apex_above M c ps (raise tau p t) Hr' Tj HTj) as Habove.
    rewrite Eb, Ea in Habove. lra.
Qed.

Definition st_vertex_eq_dec : forall x y : st_vertex, {x = y} + {x <> y}.
Proof.
  intros [a u] [b v]. destruct (Nat.eq_dec a b) as [->|H].
  - destruct (Req_EM_T u v) as [->|H']; [left; reflexivity|right; congruence].
  - right. congruence.
Defined.

Definition st_simplex_eq_dec : forall x y : st_simplex, {x = y} + {x <> y} :=
  list_eq_dec st_vertex_eq_dec.

(* ------------------------------------------------------------------ *)
(** * Lemma 3 *)

Section Lemma3.

Variable n : nat.
Variable M : space_mesh.
Hypothesis WF : well_formed n M.
Variable causal_on : front -> simplex -> Prop.
Hypothesis Hlocal : local causal_on.
Variable tau0 : front.
Hypothesis H0 : front_causal M causal_on tau0.
Variable ps : list pitch.
Hypothesis Hrun : good_run M causal_on tau0 ps.

(** A tent has |star(base)| simplices. *)
Theorem tent_size : forall T, length (tent_simplices M T) = length (star M (base T)).
Proof. intro T. unfold tent_simplices. apply map_length. Qed.

(** Every star has at most k = kmax M simplices. *)
Theorem star_le_kmax : forall p, (length (star M p) <= kmax M)%nat.
Proof.
  intros p. destruct (lt_dec p (nverts M)) as [Hp|Hp].
  - unfold kmax. apply fold_max_ge. apply in_map_iff. exists p.
    split; [reflexivity|]. apply in_seq. lia.
  - destruct (star M p) as [|s l] eqn:E; [simpl; lia|]. exfalso.
    assert (Hs : In s (star M p)) by (rewrite E; left; reflexivity).
    apply star_In in Hs. destruct Hs as [HsM Hps].
    destruct (WF s HsM) as [_ [_ Hv]]. specialize (Hv p Hps). lia.
Qed.

(** Every outside face of a tent is causal or lateral. *)
Theorem outside_causal_or_lateral : forall T, In T (tents_of tau0 ps) ->
  forall f, outside_face (tent_simplices M T) f ->
  causal_face M causal_on f \/ lateral M T f.
Proof.
  intros T HT f [i [S [HS [Hf Hout]]]].
  destruct (run_tents M causal_on ps tau0 H0 Hrun T HT) as [Hcb [Hct Hlt]].
  unfold tent_simplices in HS. rewrite nth_error_map in HS.
  destruct (nth_error (star M (base T)) i) as [s|] eqn:Hs; simpl in HS; [|discriminate].
  injection HS as <-.
  assert (Hsin : In s (star M (base T))) by (eapply nth_error_In; eauto).
  apply star_In in Hsin. destruct Hsin as [HsM Hps].
  destruct (WF s HsM) as [Hlen [Hnd _]].
  destruct (tent_face_cases T s f Hf) as [->|[l1 [a [l2 [Es ->]]]]].
  - left. apply bottom_causal; auto.
  - destruct (Nat.eq_dec a (base T)) as [Ea|Ha].
    + left. subst s a. apply top_causal; auto.
    + right. exists i, s, (l1 ++ l2). split; [exact Hs|].
      split; [rewrite Es; apply faces_app|]. split.
      { rewrite Es in Hps. apply in_app_iff in Hps. apply in_app_iff.
        destruct Hps as [H|[H|H]]; auto. congruence. }
      split; [reflexivity|].
      intros j s2 Hj Hincl. destruct (Nat.eq_dec j i) as [->|Hji]; [reflexivity|].
      exfalso. apply (Hout j (tent_simplex T s2)).
      * unfold tent_simplices. rewrite nth_error_map, Hj. reflexivity.
      * exact Hji.
      * assert (Hs2 : In s2 (star M (base T))) by (eapply nth_error_In; eauto).
        apply star_In in Hs2. destruct Hs2 as [Hs2M _].
        destruct (WF s2 Hs2M) as [Hlen2 [Hnd2 _]].
        rewrite Es in Hlen, Hnd.
        destruct (facet_of_superset n (l1 ++ l2) s2 (NoDup_remove_1 _ _ _ Hnd))
          as [e2 [He2 [Hi1 Hi2]]]; auto.
        { rewrite app_length in Hlen |- *. simpl in Hlen. lia. }
        exists ((base T, apex T) :: lift (bottom T) e2). split.
        -- rewrite tent_faces. right. apply in_map_iff. exists e2. auto.
        -- intro x. simpl. rewrite !lift_In.
           split; (intros [H|[v [-> Hv]]]; [left; exact H | right; exists v; split; auto]).
Qed.

(** A lateral face is a boundary face: vertical, and its space vertices lie
    in exactly one simplex of M. *)
Lemma lateral_boundary : forall T f, lateral M T f -> boundary_face M f.
Proof.
  intros T f [i [s [e [Hs [He [Hpe [-> Huniq]]]]]]]. unfold boundary_face. simpl. rewrite lift_fst. split.
  - intro Hnd. apply NoDup_cons_iff in Hnd. tauto.
  - assert (Hsin : In s (star M (base T))) by (eapply nth_error_In; eauto).
    apply star_In in Hsin. destruct Hsin as [HsM Hps].
    pose proof (faces_incl s e He) as Hes.
    assert (Hinc : incl (base T :: e) s) by (intros x [<-|Hx]; auto).
    destruct (In_nth_error _ _ HsM) as [iM HiM].
    exists iM, s. split; [exact HiM|]. split; [exact Hinc|].
    intros j s2 Hj Hinc2. destruct (Nat.eq_dec j iM) as [->|Hji]; [reflexivity|].
    exfalso.
    assert (Hc1 : contains (base T) s = true) by (apply contains_In; auto).
    assert (Hc2 : contains (base T) s2 = true) by (apply contains_In; apply Hinc2; left; auto).
    destruct (filter_two (contains (base T)) (simplices M) j iM s2 s Hj HiM Hc2 Hc1 Hji)
      as [j' [i' [Hne [Hj' Hi']]]].
    fold (star M (base T)) in Hj', Hi'.
    assert (Ei : i' = i).
    { apply (Huniq i' s Hi'). exact Hes. }
    assert (Ej : j' = i).
    { apply (Huniq j' s2 Hj'). intros x Hx. apply Hinc2. right. exact Hx. }
    lia.
Qed.

(** Lemma 3: the tent mesh k-satisfies the cone constraint, with the tents
    as the groups and k the largest star. *)
Theorem lemma3_k_satisfaction :
  k_satisfies M causal_on (kmax M) (tent_mesh M tau0 ps)
    (map (tent_simplices M) (tents_of tau0 ps)).
Proof.
  split; [|split].
  - unfold tent_mesh. rewrite flat_map_concat_map. apply Permutation_refl.
  - intros G HG. apply in_map_iff in HG. destruct HG as [T [<- _]].
    rewrite tent_size. apply star_le_kmax.
  - intros G f HG Hf. apply in_map_iff in HG. destruct HG as [T [<- HT]].
    destruct (outside_causal_or_lateral T HT f Hf) as [H|H]; [left; exact H|].
    right. eapply lateral_boundary; eauto.
Qed.

(* ------------------------------------------------------------------ *)
(** ** Stronger than the paper: the groups are forced to be the tents *)

(** Two different tents over the same base have different apexes (the
    later one is strictly higher). *)
Lemma apex_strictly_rises : forall i j Ti Tj,
  nth_error (tents_of tau0 ps) i = Some Ti -> nth_error (tents_of tau0 ps) j = Some Tj ->
  (i < j)%nat -> base Ti = base Tj -> apex Ti < apex Tj.
Proof.
  intros i j Ti Tj Hi Hj Hij Eb.
  destruct (run_tents M causal_on ps tau0 H0 Hrun Tj (nth_error_In _ _ Hj)) as [_ [_ Hltj]].
  pose proof (run_later M causal_on ps tau0 i j Ti Tj Hrun Hi Hj Hij (base Ti)) as H.
  unfold top in H. rewrite raise_at in H. rewrite Eb in H. lra.
Qed.

Lemma apex_point_unique : forall i j Ti Tj,
  nth_error (tents_of tau0 ps) i = Some Ti -> nth_error (tents_of tau0 ps) j = Some Tj ->
  (base Ti, apex Ti) = (base Tj, apex Tj) -> i = j.
Proof.
  intros i j Ti Tj Hi Hj E. injection E as Eb Ea.
  destruct (lt_eq_lt_dec i j) as [[Hij|Hij]|Hij]; [|exact Hij|].
  - pose proof (apex_strictly_rises i j Ti Tj Hi Hj Hij Eb). lra.
  - pose proof (apex_strictly_rises j i Tj Ti Hj Hi Hij (eq_sym Eb)). lra.
Qed.

(** A face shared by simplices of two different tents is causal. *)
Theorem shared_face_causal : forall i j Ti Tj S1 S2 f,
  nth_error (tents_of tau0 ps) i = Some Ti -> nth_error (tents_of tau0 ps) j = Some Tj ->
  i <> j -> In S1 (tent_simplices M Ti) -> In S2 (tent_simplices M Tj) ->
  In f (faces S1) -> face_of f S2 -> causal_face M causal_on f.
Proof.
  intros i j Ti Tj S1 S2 f Hi Hj Hij HS1 HS2 Hf [g [Hg Hsame]].
  destruct (run_tents M causal_on ps tau0 H0 Hrun Ti (nth_error_In _ _ Hi)) as [Hcb [Hct Hlt]].
  destruct (run_tents M causal_on ps tau0 H0 Hrun Tj (nth_error_In _ _ Hj)) as [_ [_ Hltj]].
  unfold tent_simplices in HS1, HS2. apply in_map_iff in HS1, HS2.
  destruct HS1 as [s1 [<- Hs1]]. destruct HS2 as [s2 [<- Hs2]].
  apply star_In in Hs1. destruct Hs1 as [Hs1M Hp1].
  destruct (WF s1 Hs1M) as [_ [Hnd1 _]].
  destruct (tent_face_cases Ti s1 f Hf) as [->|[l1 [a [l2 [Es ->]]]]].
  - apply bottom_causal; auto.
  - destruct (Nat.eq_dec a (base Ti)) as [Ea|Ha].
    + subst s1 a. apply top_causal; auto.
    + exfalso.
      assert (Hpe : In (base Ti) (l1 ++ l2)).
      { rewrite Es in Hp1. apply in_app_iff in Hp1. apply in_app_iff.
        destruct Hp1 as [H|[H|H]]; auto. congruence. }
      assert (HA : In (base Ti, apex Ti) (tent_simplex Tj s2)).
      { apply (faces_incl _ g Hg). apply Hsame. left. reflexivity. }
      assert (HB : In (base Ti, bottom Ti (base Ti)) (tent_simplex Tj s2)).
      { apply (faces_incl _ g Hg). apply Hsame. right. apply lift_In.
        exists (base Ti). auto. }
      apply tent_simplex_points in HA, HB.
      destruct HA as [HA|[v [HA _]]].
      * apply Hij. exact (apex_point_unique i j Ti Tj Hi Hj HA).
      * injection HA as Ev Ea. subst v.
        destruct HB as [HB|[w [HB _]]].
        -- injection HB as Eb Et. rewrite <- Eb in Hltj. lra.
        -- injection HB as Ew Et. subst w. lra.
Qed.

(** Each simplex of the tent mesh belongs to one tent only. *)
Lemma simplex_one_tent : forall i j Ti Tj S,
  nth_error (tents_of tau0 ps) i = Some Ti -> nth_error (tents_of tau0 ps) j = Some Tj ->
  In S (tent_simplices M Ti) -> In S (tent_simplices M Tj) -> i = j.
Proof.
  intros i j Ti Tj S Hi Hj H1 H2. unfold tent_simplices in H1, H2.
  apply in_map_iff in H1, H2. destruct H1 as [s1 [<- _]]. destruct H2 as [s2 [E _]].
  injection E as Eb Ea _. apply (apex_point_unique i j Ti Tj Hi Hj). rewrite Eb, Ea. reflexivity.
Qed.

Lemma in_tent_mesh : forall S, In S (tent_mesh M tau0 ps) ->
  exists i T, nth_error (tents_of tau0 ps) i = Some T /\ In S (tent_simplices M T).
Proof.
  intros S H. unfold tent_mesh in H. apply in_flat_map in H. destruct H as [T [HT HS]].
  destruct (In_nth_error _ _ HT) as [i Hi]. exists i, T. auto.
Qed.

(** The coupled groups lie inside tents: simplices joined by a chain of
    non-causal shared faces belong to one tent. *)
Theorem coupled_same_tent : forall S1 S2,
  In S1 (tent_mesh M tau0 ps) -> clos_refl_trans _ (coupled M causal_on tau0 ps) S1 S2 ->
  exists i T, nth_error (tents_of tau0 ps) i = Some T /\
    In S1 (tent_simplices M T) /\ In S2 (tent_simplices M T).
Proof.
  intros S1 S2 Hin H. induction H as [x y Hxy|x|x y z Hxy IH1 Hyz IH2].
  - destruct Hxy as [Hx [Hy [f [Hf [Hfy Hnc]]]]].
    destruct (in_tent_mesh x Hx) as [i [Ti [Hi HxT]]].
    destruct (in_tent_mesh y Hy) as [j [Tj [Hj HyT]]].
    destruct (Nat.eq_dec i j) as [->|Hij].
    + rewrite Hi in Hj. injection Hj as <-. exists j, Ti. auto.
    + exfalso. apply Hnc. exact (shared_face_causal i j Ti Tj x y f Hi Hj Hij HxT HyT Hf Hfy).
  - destruct (in_tent_mesh x Hin) as [i [T [Hi HT]]]. exists i, T. auto.
  - destruct (IH1 Hin) as [i [Ti [Hi [HxT HyT]]]].
    assert (Hy : In y (tent_mesh M tau0 ps)).
    { unfold tent_mesh. apply in_flat_map. exists Ti. split; [eapply nth_error_In; eauto|exact HyT]. }
    destruct (IH2 Hy) as [j [Tj [Hj [HyT' HzT]]]].
    pose proof (simplex_one_tent i j Ti Tj y Hi Hj HyT HyT') as <-.
    rewrite Hi in Hj. injection Hj as <-. exists i, Ti. auto.
Qed.

(** Two simplices of one tent over star simplices that share a facet
    through the base share a vertical face: they are coupled. *)
Theorem adjacent_coupled : forall T s1 s2, In T (tents_of tau0 ps) ->
  adjacent_in_star M (base T) s1 s2 ->
  coupled M causal_on tau0 ps (tent_simplex T s1) (tent_simplex T s2).
Proof.
  intros T s1 s2 HT [Hs1 [Hs2 [e1 [e2 [He1 [He2 [Hp [Hi12 Hi21]]]]]]]].
  assert (Hmesh : forall s, In s (star M (base T)) -> In (tent_simplex T s) (tent_mesh M tau0 ps)).
  { intros s Hs. unfold tent_mesh. apply in_flat_map. exists T. split; [exact HT|].
    apply in_map. exact Hs. }
  split; [auto|]. split; [auto|].
  exists ((base T, apex T) :: lift (bottom T) e1). split; [|split].
  - rewrite tent_faces. right. apply in_map_iff. exists e1. auto.
  - exists ((base T, apex T) :: lift (bottom T) e2). split.
    + rewrite tent_faces. right. apply in_map_iff. exists e2. auto.
    + intro x. simpl. rewrite !lift_In.
      split; (intros [H|[v [-> Hv]]]; [left; exact H | right; exists v; split; auto]).
  - apply vertical_not_causal. exact Hp.
Qed.

(** When star(base) is connected through facets containing the base, all
    simplices of the tent are coupled (one coupled group). *)
Theorem tent_is_coupled : forall T, In T (tents_of tau0 ps) -> star_connected M (base T) ->
  forall S1 S2, In S1 (tent_simplices M T) -> In S2 (tent_simplices M T) ->
  clos_refl_trans _ (coupled M causal_on tau0 ps) S1 S2.
Proof.
  intros T HT Hconn S1 S2 H1 H2. unfold tent_simplices in H1, H2.
  apply in_map_iff in H1, H2. destruct H1 as [s1 [<- Hs1]]. destruct H2 as [s2 [<- Hs2]].
  specialize (Hconn s1 s2 Hs1 Hs2). clear Hs1 Hs2.
  induction Hconn as [x y Hxy|x|x y z _ IH1 _ IH2].
  - apply rt_step. apply adjacent_coupled; auto.
  - apply rt_refl.
  - apply rt_trans with (tent_simplex T y); [exact IH1|exact IH2].
Qed.

(** Hence, when every star is connected through facets at its centre, the
    coupled groups are exactly the tents. *)
Theorem coupled_iff_same_tent : (forall p, star_connected M p) ->
  forall S1 S2, In S1 (tent_mesh M tau0 ps) ->
  clos_refl_trans _ (coupled M causal_on tau0 ps) S1 S2 <->
  exists T, In T (tents_of tau0 ps) /\ In S1 (tent_simplices M T) /\ In S2 (tent_simplices M T).
Proof.
  intros Hconn S1 S2 Hin. split.
  - intro H. destruct (coupled_same_tent S1 S2 Hin H) as [i [T [Hi [H1 H2]]]].
    exists T. split; [eapply nth_error_In; eauto|auto].
  - intros [T [HT [H1 H2]]]. apply (tent_is_coupled T HT (Hconn (base T))); auto.
Qed.

(* ------------------------------------------------------------------ *)
(** ** No grouping does better: k >= |star(base)| for every tent *)

(** In any grouping that satisfies Definition 3, a group that holds the
    tent simplex over x also holds the tent simplex over every y of the
    star that shares a facet through the base with x (their common vertical
    face would otherwise be an outside face, neither causal nor on the
    boundary). *)
Lemma group_closed : NoDup (simplices M) -> conforming M ->
  forall groups, Permutation (tent_mesh M tau0 ps) (concat groups) ->
  (forall G f, In G groups -> outside_face G f ->
     causal_face M causal_on f \/ boundary_face M f) ->
  forall G T x y, In G groups -> In T (tents_of tau0 ps) ->
  In (tent_simplex T x) G -> adjacent_in_star M (base T) x y -> In (tent_simplex T y) G.
Proof.
  intros Hnd Hconf groups Hperm Hout G T x y HG HT Hx
    [Hxs [Hys [e1 [e2 [He1 [He2 [Hp [H12 H21]]]]]]]].
  destruct (in_dec st_simplex_eq_dec (tent_simplex T y) G) as [Hy|Hy]; [exact Hy|exfalso].
  assert (Hxy : x <> y) by (intro E; subst; contradiction).
  assert (HndG : NoDup G).
  { apply (NoDup_concat_member groups G); [|exact HG].
    apply (Permutation_NoDup Hperm). apply (tent_mesh_nodup M causal_on ps tau0 Hnd Hrun). }
  destruct (In_nth_error _ _ Hx) as [i Hi].
  destruct (In_nth_error _ _ HT) as [iT HiT].
  pose proof Hxs as Hxs'. pose proof Hys as Hys'.
  apply star_In in Hxs', Hys'. destruct Hxs' as [HxM Hpx]. destruct Hys' as [HyM Hpy].
  assert (He1y : incl e1 y) by (intros v Hv; exact (faces_incl y e2 He2 v (H12 v Hv))).
  assert (Hf : In ((base T, apex T) :: lift (bottom T) e1) (faces (tent_simplex T x))).
  { rewrite tent_faces. right. apply in_map_iff. exists e1. auto. }
  assert (Houtf : outside_face G ((base T, apex T) :: lift (bottom T) e1)).
  { exists i, (tent_simplex T x). split; [exact Hi|]. split; [exact Hf|].
    intros j S' Hj Hji Hface.
    assert (HS'G : In S' G) by (eapply nth_error_In; eauto).
    assert (HS'x : S' <> tent_simplex T x).
    { intro E. subst S'. apply Hji. apply (proj1 (NoDup_nth_error G) HndG j i).
      - apply nth_error_Some. rewrite Hj. discriminate.
      - rewrite Hj, Hi. reflexivity. }
    assert (HS'm : In S' (tent_mesh M tau0 ps)).
    { apply (Permutation_in _ (Permutation_sym Hperm)). apply in_concat. exists G. auto. }
    destruct (in_tent_mesh S' HS'm) as [j' [Tj [Hj' HS'T]]].
    destruct (Nat.eq_dec iT j') as [<-|Hne].
    - rewrite HiT in Hj'. injection Hj' as <-.
      unfold tent_simplices in HS'T. apply in_map_iff in HS'T. destruct HS'T as [s' [<- Hs']].
      apply star_In in Hs'. destruct Hs' as [Hs'M Hps'].
      assert (Hinc : incl e1 s').
      { intros v Hv. destruct Hface as [g [Hg Hsame]].
        assert (Hpt : In (v, bottom T v) (tent_simplex T s')).
        { apply (faces_incl _ g Hg). apply Hsame. right. apply lift_In. exists v. auto. }
        apply tent_simplex_points in Hpt. destruct Hpt as [E|[w [E Hw]]].
        - injection E as -> _. exact Hps'.
        - injection E as -> _. exact Hw. }
      assert (Es' : s' = y).
      { apply (Hconf x s' y e1); auto. intro E. subst s'. apply HS'x. reflexivity. }
      subst s'. contradiction.
    - apply (vertical_not_causal M causal_on (bottom T) (base T) (apex T) e1 Hp).
      apply (shared_face_causal iT j' T Tj (tent_simplex T x) S' _ HiT Hj' Hne); auto.
      unfold tent_simplices. apply in_map. exact Hxs. }
  destruct (Hout G _ HG Houtf) as [Hc|[_ [iM [sM [HiM [HincM Huniq]]]]]].
  - exact (vertical_not_causal M causal_on (bottom T) (base T) (apex T) e1 Hp Hc).
  - simpl in HincM, Huniq. rewrite lift_fst in HincM, Huniq.
    destruct (In_nth_error _ _ HxM) as [ix Hix].
    destruct (In_nth_error _ _ HyM) as [iy Hiy].
    assert (Ex : ix = iM).
    { apply (Huniq ix x Hix). intros v [<-|Hv]; [exact Hpx|exact (faces_incl x e1 He1 v Hv)]. }
    assert (Ey : iy = iM).
    { apply (Huniq iy y Hiy). intros v [<-|Hv]; [exact Hpy|exact (He1y v Hv)]. }
    subst ix iy. rewrite Hix in Hiy. injection Hiy as ->. contradiction.
Qed.

(** Any grouping that satisfies Definition 3 has k >= |star(base)| for every
    tent whose star is connected through facets at its centre: with
    [lemma3_k_satisfaction], k = the largest star of a pitched base is the
    least k. *)
Theorem k_lower_bound : NoDup (simplices M) -> conforming M ->
  forall k groups, k_satisfies M causal_on k (tent_mesh M tau0 ps) groups ->
  forall T, In T (tents_of tau0 ps) -> star_connected M (base T) ->
  (length (star M (base T)) <= k)%nat.
Proof.
  intros Hnd Hconf k groups [Hperm [Hsize Hout]] T HT Hconn.
  destruct (star M (base T)) as [|s0 rest] eqn:Est; [simpl; lia|].
  assert (Hs0 : In s0 (star M (base T))) by (rewrite Est; left; reflexivity).
  assert (HS0 : In (tent_simplex T s0) (concat groups)).
  { apply (Permutation_in _ Hperm). unfold tent_mesh. apply in_flat_map.
    exists T. split; [exact HT|]. apply in_map. exact Hs0. }
  apply in_concat in HS0. destruct HS0 as [G [HG HS0G]].
  assert (HndG : NoDup G).
  { apply (NoDup_concat_member groups G); [|exact HG].
    apply (Permutation_NoDup Hperm). apply (tent_mesh_nodup M causal_on ps tau0 Hnd Hrun). }
  assert (Hall : forall s, In s (star M (base T)) -> In (tent_simplex T s) G).
  { intros s Hs. specialize (Hconn s0 s Hs0 Hs).
    assert (Hgen : forall a b, clos_refl_trans _ (adjacent_in_star M (base T)) a b ->
              In (tent_simplex T a) G -> In (tent_simplex T b) G).
    { intros a b H. induction H as [a b Hab|a|a b c _ IH1 _ IH2]; intro Ha; auto.
      exact (group_closed Hnd Hconf groups Hperm Hout G T a b HG HT Ha Hab). }
    exact (Hgen s0 s Hconn HS0G). }
  rewrite <- Est.
  assert (Hle : (length (tent_simplices M T) <= length G)%nat).
  { apply NoDup_incl_length.
    - unfold tent_simplices. apply FinFun.Injective_map_NoDup.
      + intros s1 s2. apply tent_simplex_inj.
      + unfold star. apply NoDup_filter. exact Hnd.
    - intros S HS. unfold tent_simplices in HS. apply in_map_iff in HS.
      destruct HS as [s [<- Hs]]. exact (Hall s Hs). }
  rewrite tent_size in Hle. specialize (Hsize G HG). lia.
Qed.

End Lemma3.

(* ------------------------------------------------------------------ *)
(** * Example: a run on the path 0 - 1 - 2 *)

(** 1D positions x(v) = v, cone slope 1: the front is causal on a segment
    when |tau a - tau b| <= |x a - x b|. *)
Definition causal1 (tau : front) (s : simplex) : Prop :=
  forall a b, In a s -> In b s -> (tau a - tau b) ^ 2 <= (INR a - INR b) ^ 2.

Definition ex_M : space_mesh := path_mesh 2.
Definition ex_tau0 : front := fun _ => 0.
(** Pitch vertex 1 to time 1, then vertex 0 to time 1. *)
Definition ex_run : list pitch := [(1%nat, 1); (0%nat, 1)].

Lemma causal1_local : local causal1.
Proof.
  intros tau tau' s H Hc a b Ha Hb. rewrite <- (H a Ha), <- (H b Hb). apply Hc; auto.
Qed.

Ltac solve_front_causal :=
  let s := fresh "s" in let Hs := fresh "Hs" in
  let a := fresh "a" in let b := fresh "b" in
  let Ha := fresh "Ha" in let Hb := fresh "Hb" in
  intros s Hs; simpl in Hs; destruct Hs as [<-|[<-|[]]];
  intros a b Ha Hb; simpl in Ha, Hb;
  destruct Ha as [<-|[<-|[]]]; destruct Hb as [<-|[<-|[]]];
  unfold raise, ex_tau0; simpl; nra.

(** All hypotheses of the section hold for this run. *)
Example ex_hypotheses :
  well_formed 1 ex_M /\ local causal1 /\ front_causal ex_M causal1 ex_tau0 /\
  good_run ex_M causal1 ex_tau0 ex_run.
Proof.
  split; [|split; [exact causal1_local|split]].
  - intros s Hs. simpl in Hs. destruct Hs as [<-|[<-|[]]]; simpl;
      (split; [reflexivity|split]);
      [ repeat constructor; simpl; lia | intros v Hv; simpl in Hv; lia
      | repeat constructor; simpl; lia | intros v Hv; simpl in Hv; lia ].
  - solve_front_causal.
  - simpl. split; [unfold ex_tau0; lra|]. split; [solve_front_causal|].
    split; [unfold raise, ex_tau0; simpl; lra|]. split; [solve_front_causal|exact I].
Qed.

Definition ex_groups := map (tent_simplices ex_M) (tents_of ex_tau0 ex_run).

(** k = 2 (the largest star, at vertex 1); the tents have 2 and 1 simplices. *)
Example ex_k : kmax ex_M = 2%nat /\ map (@length _) ex_groups = [2; 1]%nat.
Proof. split; reflexivity. Qed.

(** Lemma 3 for this run. *)
Example ex_lemma3 :
  k_satisfies ex_M causal1 2 (tent_mesh ex_M ex_tau0 ex_run) ex_groups.
Proof.
  destruct ex_hypotheses as [WF [Hl [H0 Hr]]].
  rewrite <- (proj1 ex_k). exact (lemma3_k_satisfaction 1 ex_M WF causal1 Hl ex_tau0 H0 ex_run Hr).
Qed.

(** The tents, written out. *)
Example ex_groups_value : ex_groups =
  [ [[(1%nat, 1); (0%nat, 0); (1%nat, 0)]; [(1%nat, 1); (1%nat, 0); (2%nat, 0)]];
    [[(0%nat, 1); (0%nat, 0); (1%nat, 1)]] ].
Proof. reflexivity. Qed.

(** The top face of the first tent over [0;1] is an outside face, and it is
    causal (slope 1). *)
Example ex_top_face :
  outside_face [[(1%nat, 1); (0%nat, 0); (1%nat, 0)]; [(1%nat, 1); (1%nat, 0); (2%nat, 0)]]
    [(1%nat, 1); (0%nat, 0)] /\
  causal_face ex_M causal1 [(1%nat, 1); (0%nat, 0)].
Proof.
  split.
  - exists 0%nat, [(1%nat, 1); (0%nat, 0); (1%nat, 0)]. split; [reflexivity|].
    split; [simpl; auto|].
    intros j S' HS' Hj. destruct j as [|[|j]]; [lia| |destruct j; discriminate].
    simpl in HS'. injection HS' as <-. intros [g [Hg Hsame]].
    assert (Hin : In (0%nat, 0) g) by (apply Hsame; simpl; auto).
    simpl in Hg. destruct Hg as [<-|[<-|[<-|[]]]]; simpl in Hin;
      repeat destruct Hin as [Hin|Hin]; try discriminate; contradiction.
  - split; [repeat constructor; simpl; lia|].
    exists [0; 1]%nat. split; [simpl; auto|]. split; [intro v; simpl; tauto|].
    intros tau Hag. assert (E1 : tau 1%nat = 1) by (apply Hag; simpl; auto).
    assert (E0 : tau 0%nat = 0) by (apply Hag; simpl; auto).
    intros a b Ha Hb. simpl in Ha, Hb.
    destruct Ha as [<-|[<-|[]]]; destruct Hb as [<-|[<-|[]]]; rewrite ?E0, ?E1; simpl; nra.
Qed.

(** The vertical face over vertex 1 in the first tent is not causal; it is
    not an outside face (both simplices of the tent have it), so the
    theorem says something: it had to show that. *)
Example ex_inner_vertical :
  ~ causal_face ex_M causal1 [(1%nat, 1); (1%nat, 0)] /\
  ~ outside_face [[(1%nat, 1); (0%nat, 0); (1%nat, 0)]; [(1%nat, 1); (1%nat, 0); (2%nat, 0)]]
      [(1%nat, 1); (1%nat, 0)].
Proof.
  split.
  - intros [Hnd _]. simpl in Hnd. apply NoDup_cons_iff in Hnd. simpl in Hnd. tauto.
  - intros [i [S [HS [Hf Hout]]]]. destruct i as [|[|i]]; simpl in HS.
    + injection HS as <-. apply (Hout 1%nat [(1%nat, 1); (1%nat, 0); (2%nat, 0)]); auto.
      exists [(1%nat, 1); (1%nat, 0)]. split; [simpl; auto | intro; tauto].
    + injection HS as <-. apply (Hout 0%nat [(1%nat, 1); (0%nat, 0); (1%nat, 0)]); auto.
      exists [(1%nat, 1); (1%nat, 0)]. split; [simpl; auto | intro; tauto].
    + destruct i; discriminate.
Qed.

(** The second tent (base 0, on the boundary of the path) has the vertical
    face over vertex 0 as an outside face; it is not causal, and it is a
    boundary face. *)
Example ex_boundary_face :
  outside_face [[(0%nat, 1); (0%nat, 0); (1%nat, 1)]] [(0%nat, 1); (0%nat, 0)] /\
  ~ causal_face ex_M causal1 [(0%nat, 1); (0%nat, 0)] /\
  boundary_face ex_M [(0%nat, 1); (0%nat, 0)].
Proof.
  split; [|split].
  - exists 0%nat, [(0%nat, 1); (0%nat, 0); (1%nat, 1)]. split; [reflexivity|].
    split; [simpl; auto|]. intros j S' HS' Hj. destruct j as [|j]; [lia|].
    destruct j; discriminate.
  - intros [Hnd _]. simpl in Hnd. apply NoDup_cons_iff in Hnd. simpl in Hnd. tauto.
  - split.
    + intro Hnd. simpl in Hnd. apply NoDup_cons_iff in Hnd. simpl in Hnd. tauto.
    + exists 0%nat, [0; 1]%nat. split; [reflexivity|]. split.
      * intros x Hx. simpl in Hx |- *. tauto.
      * intros j s2 Hj Hinc. destruct j as [|[|j]]; [reflexivity| |destruct j; discriminate].
        simpl in Hj. injection Hj as <-. exfalso.
        assert (H : In 0%nat [1; 2]%nat) by (apply Hinc; simpl; auto).
        simpl in H. lia.
Qed.

(** Every star of the path is connected through facets at its centre. *)
Example ex_star_connected : forall p, star_connected ex_M p.
Proof.
  intros p s1 s2 H1 H2. pose proof H1 as H1'. pose proof H2 as H2'.
  apply star_In in H1, H2. destruct H1 as [H1 Hp1], H2 as [H2 Hp2].
  simpl in H1, H2.
  destruct H1 as [<-|[<-|[]]]; destruct H2 as [<-|[<-|[]]]; try apply rt_refl;
    assert (Ep : p = 1%nat) by (simpl in Hp1, Hp2; lia); subst p; apply rt_step;
    (split; [exact H1'|split; [exact H2'|]]); exists [1%nat], [1%nat];
    (split; [simpl; auto|split; [simpl; auto|split; [simpl; auto|split; apply incl_refl]]]).
Qed.

Definition ex_S1 : st_simplex := [(1%nat, 1); (0%nat, 0); (1%nat, 0)].
Definition ex_S2 : st_simplex := [(1%nat, 1); (1%nat, 0); (2%nat, 0)].
Definition ex_S3 : st_simplex := [(0%nat, 1); (0%nat, 0); (1%nat, 1)].

(** The certifier's groups in the example: the two simplices of the first
    tent are coupled; the first tent's simplex over [0;1] and the second
    tent's simplex share the face {(0,0), (1,1)}, which is causal, and they
    are not coupled, not even through a chain. *)
Example ex_coupling :
  clos_refl_trans _ (coupled ex_M causal1 ex_tau0 ex_run) ex_S1 ex_S2 /\
  face_of [(1%nat, 1); (0%nat, 0)] ex_S3 /\
  causal_face ex_M causal1 [(1%nat, 1); (0%nat, 0)] /\
  ~ clos_refl_trans _ (coupled ex_M causal1 ex_tau0 ex_run) ex_S1 ex_S3.
Proof.
  destruct ex_hypotheses as [WF [Hl [H0 Hr]]].
  assert (Hin1 : In ex_S1 (tent_mesh ex_M ex_tau0 ex_run)) by (simpl; auto).
  split; [|split; [|split]].
  - apply (coupled_iff_same_tent 1 ex_M WF causal1 Hl ex_tau0 H0 ex_run Hr
             ex_star_connected ex_S1 ex_S2 Hin1).
    exists (mk_tent 1%nat ex_tau0 1). split; [simpl; auto|]. split; simpl; auto.
  - exists [(0%nat, 0); (1%nat, 1)]. split; [simpl; auto|]. intro x. simpl. tauto.
  - exact (proj2 ex_top_face).
  - intro H.
    destruct (coupled_same_tent 1 ex_M WF causal1 Hl ex_tau0 H0 ex_run Hr ex_S1 ex_S3 Hin1 H)
      as [i [T [Hi [H1 H3]]]].
    destruct i as [|[|i]]; simpl in Hi; [| |destruct i; discriminate];
      injection Hi as <-; simpl in H1, H3;
      repeat destruct H1 as [H1|H1]; try discriminate H1; try contradiction;
      repeat destruct H3 as [H3|H3]; try discriminate H3; try contradiction.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 3: the paper's k (the largest node degree) is too small *)

(** Boolean checks for concrete meshes, with their specifications. *)
Local Open Scope bool_scope.

Definition incl_b (e s : list nat) : bool := forallb (fun v => contains v s) e.

Lemma incl_b_spec : forall e s, incl_b e s = true <-> incl e s.
Proof.
  intros e s. unfold incl_b. rewrite forallb_forall. split.
  - intros H v Hv. apply contains_In. apply H. exact Hv.
  - intros H v Hv. apply contains_In. apply H. exact Hv.
Qed.

Definition list_eqb (a b : list nat) : bool :=
  if list_eq_dec Nat.eq_dec a b then true else false.

Lemma list_eqb_spec : forall a b, list_eqb a b = true <-> a = b.
Proof.
  intros a b. unfold list_eqb. destruct (list_eq_dec Nat.eq_dec a b); split; congruence.
Qed.

Definition conforming_b (M : space_mesh) : bool :=
  forallb (fun s1 => forallb (fun e => forallb (fun s2 => forallb (fun s3 =>
     implb (incl_b e s2 && incl_b e s3 && negb (list_eqb s2 s1) && negb (list_eqb s3 s1))
           (list_eqb s2 s3)) (simplices M)) (simplices M)) (faces s1)) (simplices M).

Lemma conforming_b_spec : forall M, conforming_b M = true -> conforming M.
Proof.
  intros M H s1 s2 s3 e H1 H2 H3 He Hi2 Hi3 N2 N3. unfold conforming_b in H.
  rewrite forallb_forall in H. specialize (H s1 H1).
  rewrite forallb_forall in H. specialize (H e He).
  rewrite forallb_forall in H. specialize (H s2 H2).
  rewrite forallb_forall in H. specialize (H s3 H3).
  rewrite (proj2 (incl_b_spec e s2) Hi2), (proj2 (incl_b_spec e s3) Hi3) in H.
  destruct (list_eqb s2 s1) eqn:E2; [apply list_eqb_spec in E2; contradiction|].
  destruct (list_eqb s3 s1) eqn:E3; [apply list_eqb_spec in E3; contradiction|].
  simpl in H. apply list_eqb_spec. exact H.
Qed.

Definition in_b (x : list nat) (l : list (list nat)) : bool := existsb (list_eqb x) l.

Lemma in_b_spec : forall x l, in_b x l = true -> In x l.
Proof.
  intros x l H. unfold in_b in H. apply existsb_exists in H.
  destruct H as [y [Hy E]]. apply list_eqb_spec in E. subst. exact Hy.
Qed.

Definition adj_b (M : space_mesh) (p : vertex) (s1 s2 : simplex) : bool :=
  in_b s1 (star M p) && in_b s2 (star M p) &&
  existsb (fun e1 => contains p e1 &&
     existsb (fun e2 => incl_b e1 e2 && incl_b e2 e1) (faces s2)) (faces s1).

Lemma adj_b_spec : forall M p s1 s2, adj_b M p s1 s2 = true -> adjacent_in_star M p s1 s2.
Proof.
  intros M p s1 s2 H. unfold adj_b in H.
  apply andb_prop in H as [H H3]. apply andb_prop in H as [H1 H2].
  split; [apply in_b_spec; exact H1|]. split; [apply in_b_spec; exact H2|].
  apply existsb_exists in H3. destruct H3 as [e1 [He1 H3]]. apply andb_prop in H3 as [Hp H3].
  apply existsb_exists in H3. destruct H3 as [e2 [He2 H3]]. apply andb_prop in H3 as [Ha Hb].
  exists e1, e2. split; [exact He1|]. split; [exact He2|].
  split; [apply contains_In; exact Hp|].
  split; apply incl_b_spec; assumption.
Qed.

Lemma adjacent_sym : forall M p s1 s2, adjacent_in_star M p s1 s2 -> adjacent_in_star M p s2 s1.
Proof.
  intros M p s1 s2 [H1 [H2 [e1 [e2 [He1 [He2 [Hp [Ha Hb]]]]]]]].
  split; [exact H2|]. split; [exact H1|]. exists e2, e1.
  split; [exact He2|]. split; [exact He1|]. split; [exact (Ha p Hp)|]. split; assumption.
Qed.

Lemma crt_sym_of {A} (R : A -> A -> Prop) : (forall a b, R a b -> R b a) ->
  forall x y, clos_refl_trans _ R x y -> clos_refl_trans _ R y x.
Proof.
  intros Hs x y H. induction H as [x y H|x|x y z _ IH1 _ IH2].
  - apply rt_step. auto.
  - apply rt_refl.
  - exact (rt_trans _ _ _ _ _ IH2 IH1).
Qed.

(** deg(p) = |N(p)|: the number of vertices joined to p by an edge. *)
Definition neighbour_b (M : space_mesh) (p q : vertex) : bool :=
  negb (Nat.eqb p q) && existsb (fun s => contains p s && contains q s) (simplices M).

Lemma neighbour_b_spec : forall M p q, neighbour_b M p q = true <-> neighbour M p q.
Proof.
  intros M p q. unfold neighbour_b, neighbour.
  rewrite Bool.andb_true_iff, Bool.negb_true_iff, Nat.eqb_neq, existsb_exists. split.
  - intros [Hpq [s [Hs E]]]. apply andb_prop in E as [E1 E2].
    apply contains_In in E1, E2. split; [exact Hpq|]. exists s. auto.
  - intros [Hpq [s [Hs [E1 E2]]]]. split; [exact Hpq|]. exists s. split; [exact Hs|].
    apply andb_true_intro. split; apply contains_In; assumption.
Qed.

Definition degree (M : space_mesh) (p : vertex) : nat :=
  length (filter (neighbour_b M p) (seq 0 (nverts M))).

Definition max_degree (M : space_mesh) : nat :=
  fold_right max 0%nat (map (degree M) (seq 0 (nverts M))).

(** The octahedron around vertex 0 (at the origin) with vertices 1, 2 at
    +-e1, 3, 4 at +-e2, 5, 6 at +-e3, cut into its 8 octant tetrahedra
    [0; a; b; c]: a conforming 3D mesh with one interior vertex. *)
Definition octa : space_mesh :=
  mk_mesh 7 [[0;1;3;5]; [0;1;3;6]; [0;1;4;5]; [0;1;4;6];
             [0;2;3;5]; [0;2;3;6]; [0;2;4;5]; [0;2;4;6]]%nat.

(** |star(0)| = 8, deg(0) = 6, the largest degree is 6, the largest star 8. *)
Example octa_counts :
  length (star octa 0%nat) = 8%nat /\ degree octa 0%nat = 6%nat /\
  max_degree octa = 6%nat /\ kmax octa = 8%nat.
Proof. repeat split; reflexivity. Qed.

Lemma octa_wf : well_formed 3 octa.
Proof.
  intros s Hs. simpl in Hs.
  repeat destruct Hs as [<-|Hs]; try contradiction;
    (split; [reflexivity|split; [repeat constructor; simpl; lia | intros v Hv; simpl in Hv |- *; lia]]).
Qed.

Lemma octa_nodup : NoDup (simplices octa).
Proof.
  simpl. repeat constructor; simpl; intro H;
    repeat destruct H as [H|H]; try discriminate; contradiction.
Qed.

Lemma octa_conforming : conforming octa.
Proof. apply conforming_b_spec. vm_compute. reflexivity. Qed.

Ltac adj_step := apply rt_step; apply adj_b_spec; vm_compute; reflexivity.

Lemma octa_to_hub : forall s, In s (star octa 0%nat) ->
  clos_refl_trans _ (adjacent_in_star octa 0%nat) s [0;1;3;5]%nat.
Proof.
  intros s Hs. simpl in Hs.
  destruct Hs as [<-|[<-|[<-|[<-|[<-|[<-|[<-|[<-|[]]]]]]]]].
  - apply rt_refl.
  - adj_step.
  - adj_step.
  - apply rt_trans with [0;1;3;6]%nat; adj_step.
  - adj_step.
  - apply rt_trans with [0;1;3;6]%nat; adj_step.
  - apply rt_trans with [0;1;4;5]%nat; adj_step.
  - apply rt_trans with [0;1;4;6]%nat; [adj_step|].
    apply rt_trans with [0;1;3;6]%nat; adj_step.
Qed.

Lemma octa_star_connected : star_connected octa 0%nat.
Proof.
  intros s1 s2 H1 H2. apply rt_trans with [0;1;3;5]%nat; [exact (octa_to_hub s1 H1)|].
  apply crt_sym_of; [apply adjacent_sym|]. exact (octa_to_hub s2 H2).
Qed.

Definition oct_tau0 : front := fun _ => 0.

(** Lemma 3 with the paper's k fails in 3D: on the octahedron, for every
    local constraint under which pitching the centre to some time t is a
    good run, no grouping satisfies Definition 3 with k = the largest node
    degree (6): the tent at the centre has 8 tetrahedra, all coupled. *)
Theorem paper_k_fails_3d : forall causal_on t, local causal_on ->
  front_causal octa causal_on oct_tau0 -> good_run octa causal_on oct_tau0 [(0%nat, t)] ->
  ~ exists groups, k_satisfies octa causal_on (max_degree octa)
                     (tent_mesh octa oct_tau0 [(0%nat, t)]) groups.
Proof.
  intros c t Hl H0 Hr [groups Hk].
  pose proof (k_lower_bound 3 octa octa_wf c Hl oct_tau0 H0 [(0%nat, t)] Hr
                octa_nodup octa_conforming _ groups Hk (mk_tent 0%nat oct_tau0 t)
                ltac:(simpl; auto) octa_star_connected) as H.
  change (8 <= 6)%nat in H. lia.
Qed.

(** The hypotheses are satisfiable, with the genuine cone constraint of
    slope 1: the linear interpolant of tau on an octant tetrahedron
    [o; a; b; c] (o the origin, a, b, c at +-e1, +-e2, +-e3) has gradient
    (+-(tau a - tau o), +-(tau b - tau o), +-(tau c - tau o)), and the
    constraint is |grad|^2 <= 1.  Pitch the centre to t = 1/2 (|grad|^2 =
    3/4). *)
Definition causal_octa (tau : front) (s : simplex) : Prop :=
  match s with
  | [o; a; b; c] => (tau a - tau o) ^ 2 + (tau b - tau o) ^ 2 + (tau c - tau o) ^ 2 <= 1
  | _ => False
  end.

Lemma causal_octa_local : local causal_octa.
Proof.
  intros tau tau' s H Hc. destruct s as [|o [|a [|b [|c [|]]]]]; try contradiction.
  simpl in Hc |- *.
  rewrite <- (H o), <- (H a), <- (H b), <- (H c) by (simpl; auto). exact Hc.
Qed.

Example octa_hypotheses :
  local causal_octa /\ front_causal octa causal_octa oct_tau0 /\
  good_run octa causal_octa oct_tau0 [(0%nat, 1/2)].
Proof.
  split; [exact causal_octa_local|]. split.
  - intros s Hs. simpl in Hs. repeat destruct Hs as [<-|Hs]; try contradiction;
      unfold causal_octa, oct_tau0; nra.
  - simpl. split; [unfold oct_tau0; lra|]. split; [|exact I].
    intros s Hs. simpl in Hs. repeat destruct Hs as [<-|Hs]; try contradiction;
      unfold causal_octa, raise, oct_tau0; simpl; nra.
Qed.

(** So on this run the tent mesh k-satisfies the constraint with k = 8 (the
    largest star; Lemma 3 here) and with no k below 8, in particular not
    with the paper's k = 6. *)
Example octa_k :
  k_satisfies octa causal_octa 8 (tent_mesh octa oct_tau0 [(0%nat, 1/2)])
    (map (tent_simplices octa) (tents_of oct_tau0 [(0%nat, 1/2)])) /\
  ~ exists groups, k_satisfies octa causal_octa 6
                     (tent_mesh octa oct_tau0 [(0%nat, 1/2)]) groups.
Proof.
  destruct octa_hypotheses as [Hl [H0 Hr]]. split.
  - exact (lemma3_k_satisfaction 3 octa octa_wf causal_octa Hl oct_tau0 H0 _ Hr).
  - exact (paper_k_fails_3d causal_octa (1/2) Hl H0 Hr).
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 2: |star(p)| <= deg(p), so the paper's k works in 2D *)

Fixpoint sumn (l : list nat) : nat :=
  match l with [] => 0%nat | a :: l => (a + sumn l)%nat end.

Lemma sumn_zero {B} : forall (lb : list B), sumn (map (fun _ => 0%nat) lb) = 0%nat.
Proof. induction lb; simpl; auto. Qed.

Lemma sumn_map_add {B} (g h : B -> nat) : forall lb,
  sumn (map (fun b => (g b + h b)%nat) lb) = (sumn (map g lb) + sumn (map h lb))%nat.
Proof. induction lb as [|b lb IH]; simpl; [reflexivity|]. rewrite IH. lia. Qed.

(** Counting pairs both ways. *)
Lemma sumn_swap {A B} (f : A -> B -> nat) : forall (la : list A) (lb : list B),
  sumn (map (fun a => sumn (map (f a) lb)) la) =
  sumn (map (fun b => sumn (map (fun a => f a b) la)) lb).
Proof.
  induction la as [|a la IH]; intro lb; simpl.
  - symmetry. apply sumn_zero.
  - rewrite IH. symmetry. apply (sumn_map_add (f a) (fun b => sumn (map (fun a0 => f a0 b) la))).
Qed.

Lemma sumn_ind {A} (P : A -> bool) : forall l,
  sumn (map (fun x => if P x then 1%nat else 0%nat) l) = length (filter P l).
Proof. induction l as [|a l IH]; simpl; [reflexivity|]. destruct (P a); simpl; lia. Qed.

Lemma sumn_le {A} (f : A -> nat) c : forall l, (forall x, In x l -> (f x <= c)%nat) ->
  (sumn (map f l) <= c * length l)%nat.
Proof.
  induction l as [|a l IH]; simpl; intro H; [lia|].
  specialize (H a (or_introl eq_refl)) as Ha. assert (IH' := IH (fun x Hx => H x (or_intror Hx))).
  lia.
Qed.

Lemma sumn_eq {A} (f : A -> nat) c : forall l, (forall x, In x l -> f x = c) ->
  sumn (map f l) = (c * length l)%nat.
Proof.
  induction l as [|a l IH]; simpl; intro H; [lia|].
  rewrite (H a (or_introl eq_refl)), (IH (fun x Hx => H x (or_intror Hx))). lia.
Qed.

Lemma nodup_same_length {A} : forall (a b : list A), NoDup a -> NoDup b ->
  (forall x, In x a <-> In x b) -> length a = length b.
Proof.
  intros a b Ha Hb H.
  assert (H1 := NoDup_incl_length Ha (fun x => proj1 (H x))).
  assert (H2 := NoDup_incl_length Hb (fun x => proj2 (H x))). lia.
Qed.

Definition neighbours (M : space_mesh) (p : vertex) : list vertex :=
  filter (neighbour_b M p) (seq 0 (nverts M)).

Lemma neighbours_nodup : forall M p, NoDup (neighbours M p).
Proof. intros. unfold neighbours. apply NoDup_filter. apply seq_NoDup. Qed.

Lemma fold_max_mono {A} (f g : A -> nat) : forall l, (forall x, In x l -> (f x <= g x)%nat) ->
  (fold_right max 0%nat (map f l) <= fold_right max 0%nat (map g l))%nat.
Proof.
  induction l as [|a l IH]; simpl; intro H; [lia|].
  specialize (H a (or_introl eq_refl)) as Ha. assert (IH' := IH (fun x Hx => H x (or_intror Hx))).
  lia.
Qed.

(** A simplex of star(p) holds exactly n neighbours of p. *)
Lemma per_simplex : forall n M p s, well_formed n M -> In s (star M p) ->
  length (filter (fun q => contains q s) (neighbours M p)) = n.
Proof.
  intros n M p s WF Hs. apply star_In in Hs as [HsM Hps].
  destruct (WF s HsM) as [Hlen [Hnds Hlt]].
  destruct (in_split p s Hps) as [l1 [l2 Es]].
  assert (H2 : length (l1 ++ l2) = n).
  { rewrite Es, app_length in Hlen. simpl in Hlen. rewrite app_length. lia. }
  rewrite <- H2. apply nodup_same_length.
  - apply NoDup_filter. apply neighbours_nodup.
  - rewrite Es in Hnds. exact (NoDup_remove_1 _ _ _ Hnds).
  - intro q. unfold neighbours. rewrite !filter_In, contains_In, in_seq, neighbour_b_spec.
    rewrite Es in Hnds. pose proof (NoDup_remove_2 _ _ _ Hnds) as Hp. split.
    + intros [[_ [Hqp _]] Hq]. rewrite Es in Hq. apply in_app_iff in Hq. apply in_app_iff.
      destruct Hq as [H|[H|H]]; auto. congruence.
    + intro Hq. assert (Hqs : In q s) by (rewrite Es; apply in_app_iff; apply in_app_iff in Hq;
                                         simpl; tauto).
      split; [|exact Hqs]. split.
      * split; [lia|]. simpl. pose proof (Hlt q Hqs). lia.
      * split; [intro E; subst q; contradiction|]. exists s. auto.
Qed.

Section Degree2D.

Variable M : space_mesh.
Hypothesis WF2 : well_formed 2 M.
Hypothesis Hconf : conforming M.
Hypothesis Hnd : NoDup (simplices M).

(** A triangle of star(p) holds exactly 2 neighbours of p. *)
Lemma per_triangle : forall p s, In s (star M p) ->
  length (filter (fun q => contains q s) (neighbours M p)) = 2%nat.
Proof. intros p s Hs. exact (per_simplex 2 M p s WF2 Hs). Qed.

(** An edge pq lies in at most 2 triangles of M (conformity). *)
Lemma per_neighbour : forall p q, In q (neighbours M p) ->
  (length (filter (contains q) (star M p)) <= 2)%nat.
Proof.
  intros p q Hq. unfold neighbours in Hq. apply filter_In in Hq as [_ Hq].
  apply neighbour_b_spec in Hq as [Hpq _].
  assert (HF : NoDup (filter (contains q) (star M p))).
  { apply NoDup_filter. unfold star. apply NoDup_filter. exact Hnd. }
  assert (Hin : forall s, In s (filter (contains q) (star M p)) ->
            In s (simplices M) /\ In p s /\ In q s).
  { intros s Hs. apply filter_In in Hs as [Hs Hqs]. apply star_In in Hs.
    apply contains_In in Hqs. tauto. }
  destruct (filter (contains q) (star M p)) as [|s1 [|s2 [|s3 rest]]] eqn:EF;
    simpl; try lia. exfalso.
  destruct (Hin s1 (or_introl eq_refl)) as [H1M [Hp1 Hq1]].
  destruct (Hin s2 (or_intror (or_introl eq_refl))) as [H2M [Hp2 Hq2]].
  destruct (Hin s3 (or_intror (or_intror (or_introl eq_refl)))) as [H3M [Hp3 Hq3]].
  apply NoDup_cons_iff in HF as [N1 HF]. apply NoDup_cons_iff in HF as [N2 _].
  destruct (WF2 s1 H1M) as [Hlen1 [Hnd1 _]].
  destruct (incl_or_out s1 [p; q]) as [Hinc|[r [Hr Hrpq]]].
  { pose proof (NoDup_incl_length Hnd1 Hinc). simpl in *. lia. }
  destruct (in_split r s1 Hr) as [l1 [l2 Es]].
  assert (Hsub : forall v, In v (l1 ++ l2) -> v = p \/ v = q).
  { intros v Hv.
    assert (Hpqr : incl s1 [p; q; r]).
    { apply NoDup_length_incl.
      - constructor; [|constructor; [|constructor; [intros []|constructor]]].
        + intros [E|[E|[]]]; [congruence|]. apply Hrpq. simpl. auto.
        + intros [E|[]]. apply Hrpq. simpl. auto.
      - simpl. lia.
      - intros x [<-|[<-|[<-|[]]]]; auto. }
    assert (Hvs : In v s1) by (rewrite Es; apply in_app_iff; apply in_app_iff in Hv; simpl; tauto).
    rewrite Es in Hnd1. pose proof (NoDup_remove_2 _ _ _ Hnd1) as Hr'.
    destruct (Hpqr v Hvs) as [E|[E|[E|[]]]]; auto. subst v. contradiction. }
  assert (He : In (l1 ++ l2) (faces s1)) by (rewrite Es; apply faces_app).
  assert (Hinc : forall s, In p s -> In q s -> incl (l1 ++ l2) s).
  { intros s Hp Hq' v Hv. destruct (Hsub v Hv) as [->| ->]; assumption. }
  apply N2. left. symmetry.
  apply (Hconf s1 s2 s3 (l1 ++ l2) H1M H2M H3M He (Hinc s2 Hp2 Hq2) (Hinc s3 Hp3 Hq3)).
  - intro E. apply N1. left. exact E.
  - intro E. apply N1. right. left. exact E.
Qed.

(** Double counting the pairs (triangle of star(p), neighbour of p in it):
    2 |star(p)| = sum over neighbours q of #(triangles through pq) <= 2 deg(p). *)
Theorem star_le_degree_2d : forall p, (length (star M p) <= degree M p)%nat.
Proof.
  intro p.
  set (ind := fun (s : simplex) (q : vertex) => if contains q s then 1%nat else 0%nat).
  assert (L : sumn (map (fun s => sumn (map (ind s) (neighbours M p))) (star M p)) =
              (2 * length (star M p))%nat).
  { apply sumn_eq. intros s Hs. unfold ind. rewrite (sumn_ind (fun q => contains q s)).
    exact (per_triangle p s Hs). }
  assert (R : (sumn (map (fun q => sumn (map (fun s => ind s q) (star M p))) (neighbours M p))
               <= 2 * length (neighbours M p))%nat).
  { apply sumn_le. intros q Hq. unfold ind. rewrite (sumn_ind (contains q)).
    exact (per_neighbour p q Hq). }
  rewrite <- sumn_swap, L in R. unfold degree. fold (neighbours M p). lia.
Qed.

Corollary kmax_le_max_degree_2d : (kmax M <= max_degree M)%nat.
Proof.
  unfold kmax, max_degree. apply fold_max_mono. intros p _. apply star_le_degree_2d.
Qed.

End Degree2D.

Lemma k_satisfies_mono : forall M c k k' mesh groups, (k <= k')%nat ->
  k_satisfies M c k mesh groups -> k_satisfies M c k' mesh groups.
Proof.
  intros M c k k' mesh groups Hk [H1 [H2 H3]]. split; [exact H1|]. split; [|exact H3].
  intros G HG. specialize (H2 G HG). lia.
Qed.

(** Lemma 3 as the paper states it, n = 2: on a conforming triangulation
    (no triangle listed twice) the tent mesh k-satisfies the cone
    constraint with k = the highest node degree. *)
Theorem lemma3_as_stated_2d : forall M causal_on tau0 ps,
  well_formed 2 M -> conforming M -> NoDup (simplices M) -> local causal_on ->
  front_causal M causal_on tau0 -> good_run M causal_on tau0 ps ->
  k_satisfies M causal_on (max_degree M) (tent_mesh M tau0 ps)
    (map (tent_simplices M) (tents_of tau0 ps)).
Proof.
  intros M c tau0 ps WF Hconf Hnd Hl H0 Hr.
  apply (k_satisfies_mono M c (kmax M)); [apply kmax_le_max_degree_2d; auto|].
  exact (lemma3_k_satisfaction 2 M WF c Hl tau0 H0 ps Hr).
Qed.

(** Example: the hexagon fan (regular, unit sides: every edge has length 1),
    the constraint "slope <= 1 along every edge", the centre pitched from
    the flat front to time 1. *)
Definition causal_edges (tau : front) (s : simplex) : Prop :=
  forall a b, In a s -> In b s -> (tau a - tau b) ^ 2 <= 1.

Lemma causal_edges_local : local causal_edges.
Proof.
  intros tau tau' s H Hc a b Ha Hb. rewrite <- (H a Ha), <- (H b Hb). apply Hc; auto.
Qed.

Definition hex_tau0 : front := fun _ => 0.

Example hexagon_hypotheses :
  well_formed 2 hexagon /\ conforming hexagon /\ NoDup (simplices hexagon) /\
  local causal_edges /\ front_causal hexagon causal_edges hex_tau0 /\
  good_run hexagon causal_edges hex_tau0 [(0%nat, 1)].
Proof.
  split; [|split; [|split; [|split; [exact causal_edges_local|split]]]].
  - intros s Hs. simpl in Hs.
    repeat destruct Hs as [<-|Hs]; try contradiction;
      (split; [reflexivity|split; [repeat constructor; simpl; lia | intros v Hv; simpl in Hv |- *; lia]]).
  - apply conforming_b_spec. vm_compute. reflexivity.
  - simpl. repeat constructor; simpl; intro H;
      repeat destruct H as [H|H]; try discriminate; contradiction.
  - intros s Hs a b Ha Hb. unfold hex_tau0. nra.
  - simpl. split; [unfold hex_tau0; lra|]. split; [|exact I].
    intros s Hs a b Ha Hb. simpl in Hs.
    repeat destruct Hs as [<-|Hs]; try contradiction; simpl in Ha, Hb;
      repeat destruct Ha as [<-|Ha]; try contradiction;
      repeat destruct Hb as [<-|Hb]; try contradiction;
      unfold raise, hex_tau0; simpl; nra.
Qed.

(** The paper's k for the hexagon is 6 (the centre's degree); the largest
    star is 6 too, and the rim vertex 1 has degree 3, star 2 (deg - 1 on the
    boundary). *)
Example hexagon_counts :
  max_degree hexagon = 6%nat /\ kmax hexagon = 6%nat /\
  degree hexagon 1%nat = 3%nat /\ length (star hexagon 1%nat) = 2%nat.
Proof. repeat split; reflexivity. Qed.

Example hexagon_lemma3 :
  k_satisfies hexagon causal_edges 6 (tent_mesh hexagon hex_tau0 [(0%nat, 1)])
    (map (tent_simplices hexagon) (tents_of hex_tau0 [(0%nat, 1)])).
Proof.
  destruct hexagon_hypotheses as [WF [Hc [Hnd [Hl [H0 Hr]]]]].
  rewrite <- (proj1 hexagon_counts).
  exact (lemma3_as_stated_2d hexagon causal_edges hex_tau0 _ WF Hc Hnd Hl H0 Hr).
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 1: |star(p)| <= deg(p) too *)

(** Double counting, any n: if every neighbour q of p lies in at most c
    simplices of star(p), then n |star(p)| <= c deg(p). *)
Lemma double_count : forall n c M p, well_formed n M ->
  (forall q, In q (neighbours M p) -> (length (filter (contains q) (star M p)) <= c)%nat) ->
  (n * length (star M p) <= c * degree M p)%nat.
Proof.
  intros n c M p WF Hc.
  set (ind := fun (s : simplex) (q : vertex) => if contains q s then 1%nat else 0%nat).
  assert (L : sumn (map (fun s => sumn (map (ind s) (neighbours M p))) (star M p)) =
              (n * length (star M p))%nat).
  { apply sumn_eq. intros s Hs. unfold ind. rewrite (sumn_ind (fun q => contains q s)).
    exact (per_simplex n M p s WF Hs). }
  assert (R : (sumn (map (fun q => sumn (map (fun s => ind s q) (star M p))) (neighbours M p))
               <= c * length (neighbours M p))%nat).
  { apply sumn_le. intros q Hq. unfold ind. rewrite (sumn_ind (contains q)). exact (Hc q Hq). }
  rewrite <- sumn_swap, L in R. unfold degree. fold (neighbours M p). exact R.
Qed.

(** No two simplices of M on the same vertex set. *)
Definition no_repeated_simplex (M : space_mesh) : Prop :=
  forall s1 s2, In s1 (simplices M) -> In s2 (simplices M) -> incl s1 s2 -> incl s2 s1 -> s1 = s2.

Theorem star_le_degree_1d : forall M p, well_formed 1 M -> NoDup (simplices M) ->
  no_repeated_simplex M -> (length (star M p) <= degree M p)%nat.
Proof.
  intros M p WF Hnd Hrep.
  cut (1 * length (star M p) <= 1 * degree M p)%nat; [lia|].
  apply (double_count 1 1 M p WF). intros q Hq.
  unfold neighbours in Hq. apply filter_In in Hq as [_ Hq].
  apply neighbour_b_spec in Hq as [Hpq _].
  assert (HF : NoDup (filter (contains q) (star M p))).
  { apply NoDup_filter. unfold star. apply NoDup_filter. exact Hnd. }
  assert (Hin : forall s, In s (filter (contains q) (star M p)) ->
            In s (simplices M) /\ incl s [p; q] /\ incl [p; q] s).
  { intros s Hs. apply filter_In in Hs as [Hs Hqs]. apply star_In in Hs as [HsM Hps].
    apply contains_In in Hqs. destruct (WF s HsM) as [Hlen [Hnds _]].
    assert (H2 : incl [p; q] s) by (intros x [<-|[<-|[]]]; assumption).
    split; [exact HsM|]. split; [|exact H2].
    apply NoDup_length_incl; [|simpl; lia|exact H2].
    constructor; [intros [E|[]]; congruence|constructor; [intros []|constructor]]. }
  destruct (filter (contains q) (star M p)) as [|s1 [|s2 rest]] eqn:EF; simpl; try lia.
  exfalso. destruct (Hin s1 (or_introl eq_refl)) as [H1M [H1a H1b]].
  destruct (Hin s2 (or_intror (or_introl eq_refl))) as [H2M [H2a H2b]].
  apply NoDup_cons_iff in HF as [N1 _]. apply N1. left.
  apply Hrep; auto; intros x Hx; auto.
Qed.

Corollary kmax_le_max_degree_1d : forall M, well_formed 1 M -> NoDup (simplices M) ->
  no_repeated_simplex M -> (kmax M <= max_degree M)%nat.
Proof.
  intros M WF Hnd Hrep. unfold kmax, max_degree. apply fold_max_mono.
  intros p _. apply star_le_degree_1d; auto.
Qed.

(** Lemma 3 as the paper states it, n = 1. *)
Theorem lemma3_as_stated_1d : forall M causal_on tau0 ps,
  well_formed 1 M -> NoDup (simplices M) -> no_repeated_simplex M -> local causal_on ->
  front_causal M causal_on tau0 -> good_run M causal_on tau0 ps ->
  k_satisfies M causal_on (max_degree M) (tent_mesh M tau0 ps)
    (map (tent_simplices M) (tents_of tau0 ps)).
Proof.
  intros M c tau0 ps WF Hnd Hrep Hl H0 Hr.
  apply (k_satisfies_mono M c (kmax M)); [apply kmax_le_max_degree_1d; auto|].
  exact (lemma3_k_satisfaction 1 M WF c Hl tau0 H0 ps Hr).
Qed.

(** The path example: k = max degree = 2. *)
Example ex_lemma3_as_stated :
  max_degree ex_M = 2%nat /\
  k_satisfies ex_M causal1 (max_degree ex_M) (tent_mesh ex_M ex_tau0 ex_run) ex_groups.
Proof.
  destruct ex_hypotheses as [WF [Hl [H0 Hr]]]. split; [reflexivity|].
  apply (lemma3_as_stated_1d ex_M causal1 ex_tau0 ex_run WF); auto.
  - simpl. constructor; [intros [E|[]]; discriminate|constructor; [intros []|constructor]].
  - intros s1 s2 H1 H2 Ha Hb. simpl in H1, H2.
    destruct H1 as [<-|[<-|[]]]; destruct H2 as [<-|[<-|[]]]; try reflexivity; exfalso.
    + assert (H : In 0%nat [1; 2]%nat) by (apply Ha; simpl; auto). simpl in H. lia.
    + assert (H : In 2%nat [0; 1]%nat) by (apply Ha; simpl; auto). simpl in H. lia.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 3, acute: the icosahedral star *)

(** The general form of the 3D failure: if a pitched base has a connected
    star larger than the highest node degree, no grouping satisfies
    Definition 3 with k = the highest node degree. *)
Theorem degree_k_fails : forall n M c tau0 ps T,
  well_formed n M -> NoDup (simplices M) -> conforming M -> local c ->
  front_causal M c tau0 -> good_run M c tau0 ps ->
  In T (tents_of tau0 ps) -> star_connected M (base T) ->
  (max_degree M < length (star M (base T)))%nat ->
  ~ exists groups, k_satisfies M c (max_degree M) (tent_mesh M tau0 ps) groups.
Proof.
  intros n M c tau0 ps T WF Hnd Hconf Hl H0 Hr HT Hconn Hlt [groups Hk].
  pose proof (k_lower_bound n M WF c Hl tau0 H0 ps Hr Hnd Hconf _ groups Hk T HT Hconn).
  lia.
Qed.

(** A checker for [star_connected]: the simplices of star(p) reached from
    [hub] in [fuel] rounds of adjacency. *)
Fixpoint reach (M : space_mesh) (p : vertex) (hub : simplex) (fuel : nat) : list simplex :=
  match fuel with
  | O => [hub]
  | S k => let R := reach M p hub k in
           R ++ filter (fun s => negb (in_b s R) && existsb (fun r => adj_b M p r s) R) (star M p)
  end.

Lemma reach_sound : forall M p hub k s, In s (reach M p hub k) ->
  clos_refl_trans _ (adjacent_in_star M p) hub s.
Proof.
  intros M p hub. induction k as [|k IH]; simpl; intros s Hs.
  - destruct Hs as [<-|[]]. apply rt_refl.
  - apply in_app_iff in Hs. destruct Hs as [Hs|Hs]; [exact (IH s Hs)|].
    apply filter_In in Hs as [_ Hs]. apply andb_prop in Hs as [_ Hs].
    apply existsb_exists in Hs. destruct Hs as [r [Hr Hadj]].
    apply rt_trans with r; [exact (IH r Hr)|]. apply rt_step. apply adj_b_spec. exact Hadj.
Qed.

Definition star_connected_b (M : space_mesh) (p : vertex) (hub : simplex) (fuel : nat) : bool :=
  let R := reach M p hub fuel in forallb (fun s => in_b s R) (star M p).

Lemma star_connected_b_spec : forall M p hub fuel,
  star_connected_b M p hub fuel = true -> star_connected M p.
Proof.
  intros M p hub fuel H s1 s2 H1 H2. unfold star_connected_b in H. rewrite forallb_forall in H. apply rt_trans with hub.
  - apply crt_sym_of; [apply adjacent_sym|]. apply (reach_sound M p hub fuel).
    apply in_b_spec. apply H. exact H1.
  - apply (reach_sound M p hub fuel). apply in_b_spec. apply H. exact H2.
Qed.

(** Centre 0 at the origin, vertices 1..12 of a regular icosahedron (edge 1,
    circumradius 0.951), 20 tetrahedra [0; a; b; c] over its faces.  All
    dihedral angles are acute: 72 degrees at the radial edges, 69.1 degrees
    at the rim edges (computed outside Coq; the model has no coordinates),
    so this mesh meets the paper's acuteness hypothesis. *)
Definition icosa : space_mesh :=
  mk_mesh 13 [[0;1;2;3]; [0;1;2;8]; [0;1;3;7]; [0;1;6;7]; [0;1;6;8];
              [0;2;3;9]; [0;2;4;8]; [0;2;4;9]; [0;3;5;7]; [0;3;5;9];
              [0;4;8;12]; [0;4;9;10]; [0;4;10;12]; [0;5;7;11]; [0;5;9;10];
              [0;5;10;11]; [0;6;7;11]; [0;6;8;12]; [0;6;11;12]; [0;10;11;12]]%nat.

(** deg(0) = 12 = the highest degree (the rim vertices have 6), |star(0)| = 20
    (= 2 deg - 4, Euler on the link). *)
Example icosa_counts :
  length (star icosa 0%nat) = 20%nat /\ degree icosa 0%nat = 12%nat /\
  degree icosa 1%nat = 6%nat /\ max_degree icosa = 12%nat /\ kmax icosa = 20%nat.
Proof. repeat split; vm_compute; reflexivity. Qed.

Lemma icosa_wf : well_formed 3 icosa.
Proof.
  intros s Hs. simpl in Hs.
  repeat destruct Hs as [<-|Hs]; try contradiction;
    (split; [reflexivity|split; [repeat constructor; simpl; lia | intros v Hv; simpl in Hv |- *; lia]]).
Qed.

Lemma icosa_nodup : NoDup (simplices icosa).
Proof.
  simpl. repeat constructor; simpl; intro H;
    repeat destruct H as [H|H]; try discriminate; contradiction.
Qed.

Lemma icosa_conforming : conforming icosa.
Proof. apply conforming_b_spec. vm_compute. reflexivity. Qed.

Lemma icosa_star_connected : star_connected icosa 0%nat.
Proof. apply (star_connected_b_spec icosa 0%nat [0;1;2;3]%nat 5). vm_compute. reflexivity. Qed.

Lemma causal_edges_bounded : forall M tau, (forall v, 0 <= tau v <= 1) ->
  front_causal M causal_edges tau.
Proof.
  intros M tau H s _ a b _ _. destruct (H a), (H b). nra.
Qed.

(** A good run: the flat front, the centre pitched to 1/2, the constraint
    "time difference at most 1 along every edge" (any local constraint would
    do: [degree_k_fails] quantifies over all of them). *)
Example icosa_hypotheses :
  local causal_edges /\ front_causal icosa causal_edges hex_tau0 /\
  good_run icosa causal_edges hex_tau0 [(0%nat, 1/2)].
Proof.
  split; [exact causal_edges_local|]. split.
  - apply causal_edges_bounded. intro v. unfold hex_tau0. lra.
  - simpl. split; [unfold hex_tau0; lra|]. split; [|exact I].
    apply causal_edges_bounded. intro v. unfold raise, hex_tau0.
    destruct (Nat.eqb v 0%nat); lra.
Qed.

(** Lemma 3 with the paper's k fails on an acute 3D mesh: k = 20 works
    (Lemma 3 with the largest star), k = 12 = the highest degree does not. *)
Example icosa_k :
  k_satisfies icosa causal_edges 20 (tent_mesh icosa hex_tau0 [(0%nat, 1/2)])
    (map (tent_simplices icosa) (tents_of hex_tau0 [(0%nat, 1/2)])) /\
  ~ exists groups, k_satisfies icosa causal_edges 12
                     (tent_mesh icosa hex_tau0 [(0%nat, 1/2)]) groups.
Proof.
  destruct icosa_hypotheses as [Hl [H0 Hr]].
  destruct icosa_counts as [Hstar [_ [_ [Hmax Hkmax]]]]. split.
  - pose proof (lemma3_k_satisfaction 3 icosa icosa_wf causal_edges Hl hex_tau0 H0 _ Hr) as H.
    rewrite Hkmax in H. exact H.
  - intro Hex.
    apply (degree_k_fails 3 icosa causal_edges hex_tau0 _ (mk_tent 0%nat hex_tau0 (1/2))
             icosa_wf icosa_nodup icosa_conforming Hl H0 Hr ltac:(simpl; auto)
             icosa_star_connected).
    + cbn [base]. rewrite Hmax, Hstar. lia.
    + rewrite Hmax. exact Hex.
Qed.
