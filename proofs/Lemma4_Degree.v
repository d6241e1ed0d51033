(* Lemma4_Degree.v -- the star/degree count used in the proof of Lemma 3, and
   Lemma 4 (degree bounds, 1D and 2D) of Ungor & Sheffer, on the shared
   model Model.v (meshes as lists of vertex lists, [star], [neighbour],
   [opposite], [tent_simplices], [path_mesh], [hexagon]).

   Paper, proof of Lemma 3: "The number of simplicial elements introduced
   ... is exactly |N(p)| if p is an interior node and |N(p)|-1 if p is on
   the boundary."
   Paper, Lemma 4: "It is possible to construct 1D and 2D simplicial meshes
   that have degree at most k.  Proof.  In 1D k is equal to 2. ... Euler's
   formula ... 3f <= 2e ... e <= 3n - 6 ... the average degree in a
   triangulation is at most 6."  (The 2D bound k = 12 via Chew's
   triangulation is not formalized.)

   Definitions: N(p) = [nbrs M p], the vertices of star(p) other than p,
   without duplicates ([nbrs_In]: exactly the [neighbour]s of p);
   deg(p) = [deg M p] = its length; [edge_count M p q] = the number of
   simplices containing p and q; a boundary edge lies in exactly one
   triangle, b(p) = [boundary_degree M p] counts those at p; E =
   [mesh_edges M] (pairs p < q of neighbours), F = the triangles
   [simplices M], b = [boundary_edges M].

   Hypotheses, all stated as premises:
   - [well_formed n M] (Model.v): every simplex has n+1 distinct vertices
     below nverts;
   - the 2D manifold hypothesis [edges_at_in_one_or_two M p] /
     [edges_in_one_or_two M]: every edge (pair of neighbours) lies in one
     or two triangles;
   - the 1D manifold hypothesis [at_most_two_segments M]: every vertex lies
     in at most two segments (proved for [path_mesh n], every n);
   - EULER'S FORMULA IS ASSUMED, NOT DERIVED: [euler_formula_assumed M]
     says V - E + f = 2 with f = F + 1 (the triangles and the outer face),
     i.e. the mesh is a triangulated disc; nothing here derives it from a
     planar embedding.  The paper's 3f <= 2e is NOT assumed for the
     triangles: 3F + b = 2E is derived from the model; for the outer face
     too (the paper's form with f = F + 1) it amounts to b >= 3, a premise
     of [degree_sum_le_6V_minus_12] only.

   What is proved:
   Lemma 3's count (2D), by double counting on the link:
   - [star_double_count]: well_formed 2 M -> 2|star(p)| = the sum over
     q in N(p) of the number of triangles containing pq (no manifold
     hypothesis);
   - [star_boundary_count]: if every edge at p is in one or two triangles,
     2|star(p)| + b(p) = 2 deg(p);
   - [star_size_interior]: every edge at p in two triangles ->
     |star(p)| = deg(p);
   - [star_size_boundary]: every edge at p in one or two triangles and
     exactly two boundary edges at p -> |star(p)| + 1 = deg(p);
   - [star_le_deg_2d]: every edge at p in <= 2 triangles ->
     |star(p)| <= deg(p);
   - [tent_size_interior] / [tent_size_boundary]: the tent at p
     ([tent_simplices], one simplex per element of star(p)) has deg(p)
     simplices at an interior vertex, deg(p) - 1 at a boundary vertex;
   - [tent_size_le_max_deg]: every edge in one or two triangles -> every
     tent has at most max_p deg(p) simplices (k <= the largest degree).
   Verdict: holds as stated, under the manifold hypotheses made explicit
   (stronger: [star_boundary_count] also covers a boundary vertex with
   more than two boundary edges, |star| = deg - b(p)/2).
   Lemma 4, 1D:
   - [lemma4_1d]: well_formed 1 M and every vertex in at most two
     segments -> every tent has at most 2 simplices and every vertex at
     most 2 neighbours ([deg_le_star_1d]: deg(p) <= |star(p)| in 1D);
   - [one_d_k_is_two]: for the path 0 - 1 - ... - n, every n: every tent
     has <= 2 simplices, every vertex <= 2 neighbours, and for n >= 2
     vertex 1 has 2 of each (k = 2 is attained);
   - [path_star_eq_deg]: in the path |star(p)| = deg(p) at every vertex
     (the 1D case of Lemma 3's count: 2 inside, 1 at the ends);
     [path_tent_sizes]: a tent of the path has 2 simplices at an inner
     vertex, 1 at an end.
   Verdict: holds as stated ("k is equal to 2").
   Lemma 4, 2D:
   - [handshake]: well_formed n M -> sum of deg(p) over 0..V-1 = 2E
     (proved on the mesh);
   - [sum_star_sizes]: sum of |star(p)| = 3F;
   - [faces_edges_count]: every edge in one or two triangles ->
     3F + b = 2E; [three_F_le_two_E]: 3F <= 2E (derived, not assumed);
   - [euler_edge_bound]: the arithmetic V + f = E + 2, 3f <= 2E, V >= 3
     -> 2E + 12 <= 6V;
   - [average_degree_lt_6]: with Euler assumed: sum of degrees + 6 <= 6V,
     so the average degree is < 6;
   - [degree_sum_le_6V_minus_12]: with Euler assumed and b >= 3, V >= 3:
     sum of degrees + 12 <= 6V (the paper's e <= 3n - 6);
   - [some_vertex_degree_le_5]: with Euler assumed, some vertex has
     degree <= 5.
   Verdict: the average-degree part holds, with Euler's formula a named
   hypothesis; 3f <= 2e for the triangles is derived.  The existence of
   meshes of bounded maximum degree (k = 12) is not formalized.

   Examples: the hexagon's centre (interior, 6 triangles, degree 6) and
   rim vertex 1 (boundary, 2 triangles, degree 3) and their tents
   (largest degree 6); the hexagon's counts
   V = 7, E = 12, F = 6, b = 6, sum of degrees 24, Euler holds, 3F + b = 2E,
   24 + 12 <= 42; path_mesh 5; the 1D cycle 0 - 1 - 2 - 0. *)

Require Import List Arith Lia Permutation Bool.
Require Import Tents.Model.
Import ListNotations.

(* ------------------------------------------------------------------ *)
(** * Counting over lists *)
Definition ind {A} (P : A -> bool) (x : A) : nat := if P x then 1 else 0.

Lemma length_filter_sum {A} (P : A -> bool) (l : list A) :
  length (filter P l) = list_sum (map (ind P) l).
Proof. induction l as [|a l IH]; simpl; [reflexivity|]. unfold ind at 1. destruct (P a); simpl; lia. Qed.

Lemma list_sum_map_plus {A} (f g : A -> nat) (l : list A) :
  list_sum (map (fun x => f x + g x) l) = list_sum (map f l) + list_sum (map g l).
Proof. induction l as [|a l IH]; simpl; lia. Qed.

Lemma list_sum_map_ext_in {A} (f g : A -> nat) (l : list A) :
  (forall x, In x l -> f x = g x) -> list_sum (map f l) = list_sum (map g l).
Proof. intro H. f_equal. apply map_ext_in. exact H. Qed.

Lemma list_sum_const {A} (c : nat) (l : list A) :
  list_sum (map (fun _ => c) l) = c * length l.
Proof. induction l as [|a l IH]; simpl; lia. Qed.

Lemma list_sum_le {A} (f g : A -> nat) (l : list A) :
  (forall x, In x l -> f x <= g x) -> list_sum (map f l) <= list_sum (map g l).
Proof.
  induction l as [|a l IH]; simpl; intro H; [lia|].
  pose proof (H a (or_introl eq_refl)). pose proof (IH (fun x Hx => H x (or_intror Hx))). lia.
Qed.

Lemma sum_swap {A B} (f : A -> B -> nat) (l1 : list A) (l2 : list B) :
  list_sum (map (fun a => list_sum (map (f a) l2)) l1) =
  list_sum (map (fun b => list_sum (map (fun a => f a b) l1)) l2).
Proof.
  induction l1 as [|a l1 IH]; simpl.
  - induction l2; simpl; auto.
  - rewrite IH. rewrite <- list_sum_map_plus. reflexivity.
Qed.

(** Two duplicate-free lists with the same elements have the same length. *)
Lemma same_elements_length (l l' : list nat) :
  NoDup l -> NoDup l' -> (forall x, In x l <-> In x l') -> length l = length l'.
Proof. intros. apply Permutation_length. apply NoDup_Permutation; auto. Qed.

Lemma opposite_length : forall p s, NoDup s -> In p s -> length (opposite p s) = length s - 1.
Proof.
  intros p s. induction s as [|a s IH]; intros Hnd Hin; [contradiction|].
  inversion Hnd as [|? ? Hna Hnd']; subst. unfold opposite; simpl.
  destruct (Nat.eqb_spec a p) as [E|E]; simpl.
  - subst. assert (filter (fun v => negb (v =? p)) s = s) as ->.
    { clear IH Hnd Hin Hnd'. induction s as [|b s IHs]; simpl; [reflexivity|].
      destruct (Nat.eqb_spec b p); [subst; exfalso; apply Hna; left; reflexivity|].
      simpl. f_equal. apply IHs. intro H; apply Hna; right; exact H. }
    lia.
  - destruct Hin as [H|H]; [congruence|]. fold (opposite p s). rewrite IH; auto.
    destruct s; [contradiction|]. simpl. lia.
Qed.

(* ------------------------------------------------------------------ *)
(** * Neighbours and degree *)

(** N(p) as a list without duplicates: the vertices of star(p) other than p. *)
Definition nbrs (M : space_mesh) (p : vertex) : list vertex :=
  nodup Nat.eq_dec (flat_map (opposite p) (star M p)).

Definition deg (M : space_mesh) (p : vertex) : nat := length (nbrs M p).

Lemma nbrs_NoDup : forall M p, NoDup (nbrs M p).
Proof. intros. apply NoDup_nodup. Qed.

Lemma nbrs_In : forall M p q, In q (nbrs M p) <-> neighbour M p q.
Proof.
  intros M p q. unfold nbrs, neighbour. rewrite nodup_In, in_flat_map. split.
  - intros [s [Hs Hq]]. apply star_In in Hs. apply opposite_In in Hq.
    destruct Hs, Hq. split; [auto|]. exists s. auto.
  - intros [Hpq [s [Hs [Hp Hq]]]]. exists s. split.
    + apply star_In. auto.
    + apply opposite_In. auto.
Qed.

Lemma nbrs_not_self : forall M p, ~ In p (nbrs M p).
Proof. intros M p H. apply nbrs_In in H. destruct H as [H _]. auto. Qed.

Lemma neighbour_sym : forall M p q, neighbour M p q -> neighbour M q p.
Proof. intros M p q [H [s [Hs [Hp Hq]]]]. split; [auto|]. exists s. auto. Qed.

(** The number of simplices of M that contain the edge pq. *)
Definition edge_count (M : space_mesh) (p q : vertex) : nat :=
  length (filter (contains q) (star M p)).

(* ------------------------------------------------------------------ *)
(** * |star(p)| against deg(p) in 2D: double counting on the link *)

Theorem star_double_count : forall M p, well_formed 2 M ->
  2 * length (star M p) = list_sum (map (edge_count M p) (nbrs M p)).
Proof.
  intros M p Hwf. unfold edge_count.
  rewrite (list_sum_map_ext_in _ (fun q => list_sum (map (fun s => ind (contains q) s) (star M p))))
    by (intros; apply length_filter_sum).
  rewrite sum_swap.
  rewrite (list_sum_map_ext_in _ (fun _ => 2)).
  { rewrite list_sum_const. lia. }
  intros s Hs.
  transitivity (length (filter (fun q => contains q s) (nbrs M p))).
  { rewrite length_filter_sum. reflexivity. }
  apply star_In in Hs. destruct Hs as [Hs Hp].
  destruct (Hwf s Hs) as [Hlen [Hnd _]].
  replace 2 with (length (opposite p s)) by (rewrite opposite_length; auto; lia).
  apply same_elements_length.
  - apply NoDup_filter, nbrs_NoDup.
  - apply NoDup_filter, Hnd.
  - intro x. rewrite filter_In, contains_In, opposite_In. split.
    + intros [Hx Hxs]. split; [auto|]. intro E; subst. apply (nbrs_not_self M p Hx).
    + intros [Hxs Hxp]. split; [|auto]. apply nbrs_In. split; [auto|]. exists s. auto.
Qed.

(** The manifold hypothesis at p (2D, with boundary): every edge pq of M
    lies in one or two triangles. *)
Definition edges_at_in_one_or_two (M : space_mesh) (p : vertex) : Prop :=
  forall q, neighbour M p q -> edge_count M p q = 1 \/ edge_count M p q = 2.

(** ... and at every vertex. *)
Definition edges_in_one_or_two (M : space_mesh) : Prop :=
  forall p, edges_at_in_one_or_two M p.

(** A boundary edge lies in one triangle only; b(p) counts those at p. *)
Definition boundary_edge (M : space_mesh) (p q : vertex) : bool := edge_count M p q =? 1.
Definition boundary_degree (M : space_mesh) (p : vertex) : nat :=
  length (filter (boundary_edge M p) (nbrs M p)).

Lemma sum_one_or_two (f : nat -> nat) (l : list nat) :
  (forall q, In q l -> f q = 1 \/ f q = 2) ->
  list_sum (map f l) + length (filter (fun q => f q =? 1) l) = 2 * length l.
Proof.
  induction l as [|a l IH]; intro H; simpl; [reflexivity|].
  pose proof (IH (fun q Hq => H q (or_intror Hq))).
  destruct (H a (or_introl eq_refl)) as [E|E]; rewrite E; simpl; lia.
Qed.

(** 2 |star(p)| + b(p) = 2 deg(p): each triangle of star(p) gives one link
    edge with two endpoints in N(p); a neighbour q is an endpoint of one
    link edge per triangle on pq, i.e. of 2 of them, 1 if pq is a boundary
    edge. *)
Theorem star_boundary_count : forall M p, well_formed 2 M -> edges_at_in_one_or_two M p ->
  2 * length (star M p) + boundary_degree M p = 2 * deg M p.
Proof.
  intros M p Hwf Hm. rewrite star_double_count by exact Hwf.
  unfold boundary_degree, boundary_edge, deg. apply sum_one_or_two.
  intros q Hq. apply Hm. apply nbrs_In. exact Hq.
Qed.

(** Lemma 3's count, interior vertex: every edge at p in two triangles ->
    |star(p)| = deg(p). *)
Theorem star_size_interior : forall M p, well_formed 2 M ->
  (forall q, neighbour M p q -> edge_count M p q = 2) ->
  length (star M p) = deg M p.
Proof.
  intros M p Hwf H2. pose proof (star_double_count M p Hwf) as E.
  rewrite (list_sum_map_ext_in _ (fun _ => 2)) in E.
  - rewrite list_sum_const in E. unfold deg. lia.
  - intros q Hq. apply H2, nbrs_In, Hq.
Qed.

(** Lemma 3's count, boundary vertex: every edge at p in one or two
    triangles, exactly two of them (the boundary edges at p) in one ->
    |star(p)| = deg(p) - 1. *)
Theorem star_size_boundary : forall M p, well_formed 2 M -> edges_at_in_one_or_two M p ->
  boundary_degree M p = 2 -> length (star M p) + 1 = deg M p.
Proof.
  intros M p Hwf Hm Hb. pose proof (star_boundary_count M p Hwf Hm). lia.
Qed.

(** Without the lower bound: every edge at p in at most two triangles ->
    |star(p)| <= deg(p) (so the largest star is at most the largest degree). *)
Theorem star_le_deg_2d : forall M p, well_formed 2 M ->
  (forall q, neighbour M p q -> edge_count M p q <= 2) ->
  length (star M p) <= deg M p.
Proof.
  intros M p Hwf H2. pose proof (star_double_count M p Hwf) as E.
  assert (list_sum (map (edge_count M p) (nbrs M p)) <= list_sum (map (fun _ => 2) (nbrs M p))).
  { apply list_sum_le. intros q Hq. apply H2, nbrs_In, Hq. }
  rewrite list_sum_const in H. unfold deg. lia.
Qed.

(** Checking the hypotheses on a concrete mesh. *)
Lemma neighbour_lt : forall n M p q, well_formed n M -> neighbour M p q ->
  p < nverts M /\ q < nverts M.
Proof.
  intros n M p q Hwf [_ [s [Hs [Hp Hq]]]]. destruct (Hwf s Hs) as [_ [_ Hv]]. auto.
Qed.

Lemma check_edges_at : forall M p,
  forallb (fun q => (edge_count M p q =? 1) || (edge_count M p q =? 2)) (nbrs M p) = true ->
  edges_at_in_one_or_two M p.
Proof.
  intros M p H q Hq. apply nbrs_In in Hq. rewrite forallb_forall in H.
  specialize (H q Hq). apply Bool.orb_true_iff in H.
  destruct H as [H|H]; apply Nat.eqb_eq in H; auto.
Qed.

Lemma check_edges : forall n M, well_formed n M ->
  forallb (fun p => forallb (fun q => (edge_count M p q =? 1) || (edge_count M p q =? 2))
                            (nbrs M p)) (seq 0 (nverts M)) = true ->
  edges_in_one_or_two M.
Proof.
  intros n M Hwf H p. destruct (Nat.lt_ge_cases p (nverts M)) as [Hp|Hp].
  - apply check_edges_at. rewrite forallb_forall in H. apply H. apply in_seq. lia.
  - intros q Hq. exfalso. destruct (neighbour_lt n M p q Hwf Hq). lia.
Qed.

Lemma check_interior : forall M p,
  forallb (fun q => edge_count M p q =? 2) (nbrs M p) = true ->
  forall q, neighbour M p q -> edge_count M p q = 2.
Proof.
  intros M p H q Hq. apply nbrs_In in Hq. rewrite forallb_forall in H.
  apply Nat.eqb_eq, H, Hq.
Qed.

Lemma hexagon_well_formed : well_formed 2 hexagon.
Proof.
  intros s Hs. simpl in Hs.
  repeat (destruct Hs as [<- | Hs]; [repeat split; [repeat constructor; simpl; lia | simpl; lia]|]).
  contradiction.
Qed.

Lemma hexagon_manifold : edges_in_one_or_two hexagon.
Proof. apply (check_edges 2); [exact hexagon_well_formed | vm_compute; reflexivity]. Qed.

(** The centre of the hexagon: interior, 6 triangles, 6 neighbours. *)
Example hexagon_centre_interior : forall q, neighbour hexagon 0 q -> edge_count hexagon 0 q = 2.
Proof. apply check_interior. vm_compute. reflexivity. Qed.

Example hexagon_centre_star :
  length (star hexagon 0) = deg hexagon 0 /\ deg hexagon 0 = 6.
Proof.
  split; [apply star_size_interior; [exact hexagon_well_formed | exact hexagon_centre_interior]|].
  reflexivity.
Qed.

(** A rim vertex: two boundary edges (1-0 is in two triangles, 1-2 and 1-6
    in one), 2 triangles, 3 neighbours. *)
Example hexagon_rim_boundary : boundary_degree hexagon 1 = 2.
Proof. reflexivity. Qed.

Example hexagon_rim_star :
  length (star hexagon 1) + 1 = deg hexagon 1 /\ deg hexagon 1 = 3 /\ length (star hexagon 1) = 2.
Proof.
  split; [apply star_size_boundary; [exact hexagon_well_formed | apply hexagon_manifold
                                    | exact hexagon_rim_boundary]|].
  split; reflexivity.
Qed.

(* ------------------------------------------------------------------ *)
(** * Lemma 4 in 1D: k = 2 *)

Lemma flat_map_length_sum {A B} (f : A -> list B) (l : list A) :
  length (flat_map f l) = list_sum (map (fun x => length (f x)) l).
Proof. induction l as [|a l IH]; simpl; [reflexivity|]. rewrite app_length, IH. reflexivity. Qed.

(** In 1D every segment at p gives one neighbour, so deg(p) <= |star(p)|. *)
Lemma deg_le_star_1d : forall M p, well_formed 1 M -> deg M p <= length (star M p).
Proof.
  intros M p Hwf. unfold deg, nbrs.
  eapply Nat.le_trans.
  - apply NoDup_incl_length; [apply NoDup_nodup|]. intros x Hx. apply nodup_In in Hx. exact Hx.
  - rewrite flat_map_length_sum, (list_sum_map_ext_in _ (fun _ => 1)), list_sum_const; [lia|].
    intros s Hs. apply star_In in Hs. destruct Hs as [Hs Hp].
    destruct (Hwf s Hs) as [Hl [Hnd _]]. rewrite opposite_length by auto. lia.
Qed.

(** The tent at p has |star(p)| simplices (Lemma 3 in the model). *)
Lemma tent_simplices_length : forall M T, length (tent_simplices M T) = length (star M (base T)).
Proof. intros. unfold tent_simplices. apply map_length. Qed.

(** The 1D manifold hypothesis: every vertex lies in at most two segments. *)
Definition at_most_two_segments (M : space_mesh) : Prop :=
  forall p, length (star M p) <= 2.

(** Lemma 4, 1D, any mesh: a 1D mesh in which every vertex lies in at most
    two segments has every tent of at most 2 simplices and every vertex of
    at most 2 neighbours. *)
Theorem lemma4_1d : forall M, well_formed 1 M -> at_most_two_segments M ->
  (forall T, length (tent_simplices M T) <= 2) /\ (forall p, deg M p <= 2).
Proof.
  intros M Hwf H2. split.
  - intro T. rewrite tent_simplices_length. apply H2.
  - intro p. pose proof (deg_le_star_1d M p Hwf). pose proof (H2 p). lia.
Qed.

(** The star of p in the path 0 - 1 - ... - n: the segment [p-1; p] if
    1 <= p <= n, the segment [p; p+1] if p < n. *)
Definition path_star_formula (n p : nat) : list simplex :=
  (if (0 <? p) && (p <=? n) then [[pred p; p]] else []) ++ (if p <? n then [[p; S p]] else []).

Lemma path_star : forall n p, star (path_mesh n) p = path_star_formula n p.
Proof.
  intros n p. unfold star, path_mesh, path_star_formula. simpl simplices.
  induction n as [|n IH].
  - simpl. destruct p; reflexivity.
  - rewrite seq_S, map_app, filter_app.
    change (@filter (list nat)) with (@filter simplex). rewrite IH. simpl. unfold contains. simpl.
    destruct (Nat.ltb_spec 0 p); destruct (Nat.leb_spec p n); destruct (Nat.leb_spec p (S n));
      destruct (Nat.ltb_spec p n); destruct (Nat.ltb_spec p (S n));
      destruct (Nat.eqb_spec p n); destruct (Nat.eqb_spec p (S n)); simpl;
      try (exfalso; lia); subst; try reflexivity.
Qed.

Lemma path_well_formed : forall n, well_formed 1 (path_mesh n).
Proof.
  intros n s Hs. simpl in Hs. apply in_map_iff in Hs. destruct Hs as [i [<- Hi]].
  apply in_seq in Hi. repeat split.
  - repeat constructor; simpl; lia.
  - intros v Hv. simpl in Hv. simpl. lia.
Qed.

Lemma path_at_most_two_segments : forall n, at_most_two_segments (path_mesh n).
Proof.
  intros n p. rewrite path_star. unfold path_star_formula.
  destruct ((0 <? p) && (p <=? n)), (p <? n); simpl; lia.
Qed.

(** In the path, |star(p)| = deg(p) at every vertex (interior: 2 = 2,
    ends: 1 = 1), the 1D case of the count in Lemma 3. *)
Lemma opposite_left : forall p, 0 < p -> opposite p [pred p; p] = [pred p].
Proof.
  intros p Hp. unfold opposite. cbn [filter]. rewrite Nat.eqb_refl. cbn [negb].
  destruct (Nat.eqb_spec (pred p) p); [lia|reflexivity].
Qed.

Lemma opposite_right : forall p, opposite p [p; S p] = [S p].
Proof.
  intro p. unfold opposite. cbn [filter]. rewrite Nat.eqb_refl. cbn [negb].
  destruct (Nat.eqb_spec (S p) p); [lia|reflexivity].
Qed.

Theorem path_star_eq_deg : forall n p, length (star (path_mesh n) p) = deg (path_mesh n) p.
Proof.
  intros n p. unfold deg, nbrs. rewrite path_star. unfold path_star_formula.
  destruct (Nat.ltb_spec 0 p); destruct (Nat.leb_spec p n); destruct (Nat.ltb_spec p n);
    cbn [andb app flat_map]; rewrite ?opposite_left, ?opposite_right by lia; cbn [app];
    try reflexivity.
  rewrite nodup_fixed_point; [reflexivity|]. repeat constructor; simpl; lia.
Qed.

(** Lemma 4, 1D ("In 1D k is equal to 2"), on the path 0 - ... - n for
    every n: every tent has at most 2 simplices, every vertex at most 2
    neighbours, and for n >= 2 the bound is attained (vertex 1). *)
Theorem one_d_k_is_two : forall n,
  (forall T, length (tent_simplices (path_mesh n) T) <= 2) /\
  (forall p, deg (path_mesh n) p <= 2) /\
  (2 <= n -> length (star (path_mesh n) 1) = 2 /\ deg (path_mesh n) 1 = 2).
Proof.
  intro n. destruct (lemma4_1d (path_mesh n) (path_well_formed n) (path_at_most_two_segments n))
    as [H1 H2].
  split; [exact H1|]. split; [exact H2|].
  intro Hn. rewrite <- path_star_eq_deg. rewrite path_star. unfold path_star_formula.
  destruct (Nat.ltb_spec 1 n); [|lia]. simpl.
  destruct n as [|n]; [lia|]. simpl. auto.
Qed.

Example path_5_tent : forall tau t,
  length (tent_simplices (path_mesh 5) (mk_tent 3 tau t)) = 2 /\
  deg (path_mesh 5) 3 = 2 /\ deg (path_mesh 5) 5 = 1 /\ deg (path_mesh 5) 0 = 1.
Proof. intros. repeat split; reflexivity. Qed.

(* ------------------------------------------------------------------ *)
(** * Lemma 4 in 2D: the handshake, 3F + b = 2E, Euler *)

(** The edges of M: the pairs (p, q), p < q < nverts, of neighbours. *)
Definition all_pairs (M : space_mesh) : list (vertex * vertex) :=
  list_prod (seq 0 (nverts M)) (seq 0 (nverts M)).

Definition edges_where (M : space_mesh) (R : vertex -> vertex -> bool) : list (vertex * vertex) :=
  filter (fun e => (fst e <? snd e) && R (fst e) (snd e)) (all_pairs M).

Definition is_nbr (M : space_mesh) (p q : vertex) : bool := contains q (nbrs M p).

Definition mesh_edges (M : space_mesh) : list (vertex * vertex) := edges_where M (is_nbr M).

Lemma is_nbr_iff : forall M p q, is_nbr M p q = true <-> neighbour M p q.
Proof. intros. unfold is_nbr. rewrite contains_In. apply nbrs_In. Qed.

Lemma is_nbr_sym : forall M p q, is_nbr M p q = is_nbr M q p.
Proof.
  intros M p q. destruct (is_nbr M q p) eqn:E.
  - apply is_nbr_iff. apply neighbour_sym. apply is_nbr_iff. exact E.
  - destruct (is_nbr M p q) eqn:E'; [|reflexivity].
    rewrite <- E. symmetry. apply is_nbr_iff, neighbour_sym, is_nbr_iff, E'.
Qed.

Lemma prod_filter_length {A B} (P : A * B -> bool) (l1 : list A) (l2 : list B) :
  length (filter P (list_prod l1 l2)) =
  list_sum (map (fun a => list_sum (map (fun b => ind P (a, b)) l2)) l1).
Proof.
  induction l1 as [|a l1 IH]; simpl; [reflexivity|].
  rewrite filter_app, app_length, IH, length_filter_sum, map_map. reflexivity.
Qed.

(** Handshake for any symmetric loop-free relation on 0..V-1. *)
Lemma handshake_rel : forall M (R : vertex -> vertex -> bool),
  (forall p q, R p q = R q p) -> (forall p, R p p = false) ->
  list_sum (map (fun p => length (filter (R p) (seq 0 (nverts M)))) (seq 0 (nverts M))) =
  2 * length (edges_where M R).
Proof.
  intros M R Hsym Hloop. unfold edges_where, all_pairs. rewrite prod_filter_length.
  set (l := seq 0 (nverts M)).
  set (up := fun p q => ind (fun e => (fst e <? snd e) && R (fst e) (snd e)) (p, q)).
  rewrite (list_sum_map_ext_in _ (fun p => list_sum (map (up p) l) +
                                           list_sum (map (fun q => up q p) l))).
  - assert (Hs : list_sum (map (fun p => list_sum (map (fun q => up q p) l)) l) =
                 list_sum (map (fun p => list_sum (map (up p) l)) l))
      by (symmetry; apply (sum_swap up)).
    rewrite list_sum_map_plus, Hs.
    transitivity (2 * list_sum (map (fun p => list_sum (map (up p) l)) l)); [lia | reflexivity].
  - intros p _. rewrite length_filter_sum, <- list_sum_map_plus. apply list_sum_map_ext_in.
    intros q _. unfold up, ind; simpl. rewrite (Hsym q p).
    destruct (Nat.ltb_spec p q); destruct (Nat.ltb_spec q p); simpl;
      destruct (R p q) eqn:E; try lia.
    assert (p = q) by lia. subst. rewrite Hloop in E. discriminate.
Qed.

Lemma nbrs_lt : forall n M p q, well_formed n M -> In q (nbrs M p) -> q < nverts M.
Proof. intros n M p q Hwf H. apply nbrs_In in H. apply (neighbour_lt n M p q Hwf H). Qed.

(** deg(p) counted over the vertex range, with an extra condition. *)
Lemma filter_nbrs_length : forall n M p (P : vertex -> bool), well_formed n M ->
  length (filter P (nbrs M p)) =
  length (filter (fun q => is_nbr M p q && P q) (seq 0 (nverts M))).
Proof.
  intros n M p P Hwf. apply same_elements_length.
  - apply NoDup_filter, nbrs_NoDup.
  - apply NoDup_filter, seq_NoDup.
  - intro x. rewrite !filter_In, in_seq, andb_true_iff. unfold is_nbr. rewrite contains_In.
    split.
    + intros [Hx HP]. pose proof (nbrs_lt n M p x Hwf Hx). repeat split; auto; lia.
    + intros [_ [Hx HP]]. auto.
Qed.

(** Handshake on the mesh: the sum of the degrees is twice the number of edges. *)
Theorem handshake : forall n M, well_formed n M ->
  list_sum (map (deg M) (seq 0 (nverts M))) = 2 * length (mesh_edges M).
Proof.
  intros n M Hwf. unfold mesh_edges. rewrite <- handshake_rel.
  - apply list_sum_map_ext_in. intros p _. unfold deg.
    assert (Ht : forall l : list vertex, filter (fun _ => true) l = l)
      by (induction l as [|a l IH]; simpl; congruence).
    rewrite <- (Ht (nbrs M p)) at 1.
    rewrite (filter_nbrs_length n M p (fun _ => true) Hwf).
    f_equal. apply filter_ext. intro q. apply andb_true_r.
  - apply is_nbr_sym.
  - intro p. destruct (is_nbr M p p) eqn:E; [|reflexivity].
    apply is_nbr_iff in E. destruct E as [E _]. congruence.
Qed.

(** Each triangle is counted at its 3 vertices: sum of |star(p)| = 3F. *)
Theorem sum_star_sizes : forall M, well_formed 2 M ->
  list_sum (map (fun p => length (star M p)) (seq 0 (nverts M))) = 3 * length (simplices M).
Proof.
  intros M Hwf. unfold star.
  rewrite (list_sum_map_ext_in _ (fun p => list_sum (map (fun s => ind (contains p) s) (simplices M))))
    by (intros; apply length_filter_sum).
  rewrite sum_swap, (list_sum_map_ext_in _ (fun _ => 3)).
  { rewrite list_sum_const. reflexivity. }
  intros s Hs. destruct (Hwf s Hs) as [Hlen [Hnd Hv]].
  transitivity (length (filter (fun p => contains p s) (seq 0 (nverts M)))).
  { rewrite length_filter_sum. reflexivity. }
  rewrite <- Hlen. apply same_elements_length.
  - apply NoDup_filter, seq_NoDup.
  - exact Hnd.
  - intro x. rewrite filter_In, contains_In, in_seq. split; [tauto|].
    intro Hx. pose proof (Hv x Hx). split; [lia|exact Hx].
Qed.

(** pq and qp lie in the same triangles. *)
Lemma filter_filter_and {A} (f g : A -> bool) (l : list A) :
  filter f (filter g l) = filter (fun x => g x && f x) l.
Proof.
  induction l as [|a l IH]; simpl; [reflexivity|].
  destruct (g a) eqn:Eg, (f a) eqn:Ef; simpl; rewrite ?Ef, ?IH; reflexivity.
Qed.

Lemma edge_count_sym : forall M p q, edge_count M p q = edge_count M q p.
Proof.
  intros M p q. unfold edge_count, star. rewrite !filter_filter_and.
  f_equal. apply filter_ext. intro s. apply andb_comm.
Qed.

Definition boundary_edges (M : space_mesh) : list (vertex * vertex) :=
  edges_where M (fun p q => is_nbr M p q && boundary_edge M p q).

(** Every boundary edge is counted at its two endpoints. *)
Lemma sum_boundary_degree : forall n M, well_formed n M ->
  list_sum (map (boundary_degree M) (seq 0 (nverts M))) = 2 * length (boundary_edges M).
Proof.
  intros n M Hwf. unfold boundary_edges. rewrite <- handshake_rel.
  - apply list_sum_map_ext_in. intros p _. unfold boundary_degree.
    apply (filter_nbrs_length n M p (boundary_edge M p) Hwf).
  - intros p q. rewrite is_nbr_sym. unfold boundary_edge. rewrite edge_count_sym. reflexivity.
  - intro p. destruct (is_nbr M p p) eqn:E; [|reflexivity].
    apply is_nbr_iff in E. destruct E as [E _]. congruence.
Qed.

(** 3F + b = 2E: F triangles, E edges, b boundary edges (in one triangle);
    under the manifold hypothesis that every edge is in one or two
    triangles.  Derived from the model, not assumed. *)
Theorem faces_edges_count : forall M, well_formed 2 M -> edges_in_one_or_two M ->
  3 * length (simplices M) + length (boundary_edges M) = 2 * length (mesh_edges M).
Proof.
  intros M Hwf Hm.
  pose proof (sum_star_sizes M Hwf) as H3.
  pose proof (sum_boundary_degree 2 M Hwf) as Hb.
  pose proof (handshake 2 M Hwf) as Hd.
  assert (E : list_sum (map (fun p => 2 * length (star M p) + boundary_degree M p) (seq 0 (nverts M)))
              = list_sum (map (fun p => 2 * deg M p) (seq 0 (nverts M)))).
  { apply list_sum_map_ext_in. intros p _. apply star_boundary_count; auto. }
  rewrite list_sum_map_plus in E.
  assert (Hmul : forall (f : vertex -> nat) (l : list vertex), list_sum (map (fun p => 2 * f p) l) = 2 * list_sum (map f l)).
  { intros f l. induction l as [|a l IH]; [reflexivity|].
    change (2 * f a + list_sum (map (fun p => 2 * f p) l) = 2 * (f a + list_sum (map f l))).
    lia. }
  rewrite !Hmul in E. lia.
Qed.

(** 3F <= 2E, the paper's face/edge inequality for the triangles. *)
Theorem three_F_le_two_E : forall M, well_formed 2 M -> edges_in_one_or_two M ->
  3 * length (simplices M) <= 2 * length (mesh_edges M).
Proof. intros M Hwf Hm. pose proof (faces_edges_count M Hwf Hm). lia. Qed.

(** Euler's formula, ASSUMED (not derived from a planar embedding): the
    mesh is a triangulated disc, a connected plane graph with V vertices,
    E edges and f = F + 1 faces (the F triangles and the outer face), and
    V - E + f = 2, i.e. V + F = E + 1. *)
Definition euler_formula_assumed (M : space_mesh) : Prop :=
  nverts M + (length (simplices M) + 1) = length (mesh_edges M) + 2.

(** The arithmetic of the paper's proof: V - E + f = 2 and 3f <= 2E give
    2E <= 6V - 12. *)
Theorem euler_edge_bound :
  forall V E f, 3 <= V -> V + f = E + 2 -> 3 * f <= 2 * E -> 2 * E + 12 <= 6 * V.
Proof. intros. lia. Qed.

(** Lemma 4 (2D), with only Euler's formula assumed (3F + b = 2E is
    derived): the sum of the degrees is at most 6V - 6, so the average
    degree is below 6. *)
Theorem average_degree_lt_6 : forall M, well_formed 2 M -> edges_in_one_or_two M ->
  euler_formula_assumed M ->
  list_sum (map (deg M) (seq 0 (nverts M))) + 6 <= 6 * nverts M /\
  list_sum (map (deg M) (seq 0 (nverts M))) < 6 * nverts M.
Proof.
  intros M Hwf Hm He. rewrite (handshake 2 M Hwf).
  pose proof (faces_edges_count M Hwf Hm). unfold euler_formula_assumed in He. lia.
Qed.

(** The paper's bound 2E <= 6V - 12 needs in addition the paper's 3f <= 2E
    for the outer face too, i.e. (given 3F + b = 2E) that the boundary has
    at least 3 edges. *)
Theorem degree_sum_le_6V_minus_12 : forall M, well_formed 2 M -> edges_in_one_or_two M ->
  euler_formula_assumed M -> 3 <= length (boundary_edges M) -> 3 <= nverts M ->
  list_sum (map (deg M) (seq 0 (nverts M))) + 12 <= 6 * nverts M.
Proof.
  intros M Hwf Hm He Hb HV. rewrite (handshake 2 M Hwf).
  pose proof (faces_edges_count M Hwf Hm).
  apply (euler_edge_bound (nverts M) (length (mesh_edges M)) (length (simplices M) + 1));
    unfold euler_formula_assumed in He; lia.
Qed.

Lemma sum_ge : forall (f : nat -> nat) l c, (forall v, In v l -> c <= f v) ->
  c * length l <= list_sum (map f l).
Proof.
  induction l as [|a l IH]; intros c H; simpl; [lia|].
  pose proof (H a (or_introl eq_refl)).
  pose proof (IH c (fun v Hv => H v (or_intror Hv))). lia.
Qed.

(** Hence some vertex has degree at most 5. *)
Theorem some_vertex_degree_le_5 : forall M, well_formed 2 M -> edges_in_one_or_two M ->
  euler_formula_assumed M -> exists v, v < nverts M /\ deg M v <= 5.
Proof.
  intros M Hwf Hm He.
  destruct (average_degree_lt_6 M Hwf Hm He) as [_ Hlt].
  destruct (Exists_dec (fun v => deg M v <= 5) (seq 0 (nverts M))) as [Hex|Hnex].
  - intro v. destruct (le_dec (deg M v) 5); [left|right]; auto.
  - apply Exists_exists in Hex. destruct Hex as [v [Hin Hd]].
    apply in_seq in Hin. exists v. split; [lia|exact Hd].
  - exfalso.
    assert (H6 : 6 * length (seq 0 (nverts M)) <= list_sum (map (deg M) (seq 0 (nverts M)))).
    { apply sum_ge. intros v Hv. destruct (le_dec (deg M v) 5) as [h|h]; [|lia].
      exfalso. apply Hnex. apply Exists_exists. exists v. auto. }
    rewrite seq_length in H6. lia.
Qed.

(** The hexagon: V = 7, E = 12, F = 6, b = 6, V - E + (F + 1) = 2; the
    degrees 6, 3, 3, 3, 3, 3, 3 sum to 24 = 2E <= 6V - 12 = 30. *)
Example hexagon_counts :
  nverts hexagon = 7 /\ length (mesh_edges hexagon) = 12 /\ length (simplices hexagon) = 6 /\
  length (boundary_edges hexagon) = 6 /\ list_sum (map (deg hexagon) (seq 0 7)) = 24.
Proof. vm_compute. repeat split. Qed.

Example hexagon_euler : euler_formula_assumed hexagon.
Proof. vm_compute. reflexivity. Qed.

Example hexagon_lemma4 :
  3 * length (simplices hexagon) + length (boundary_edges hexagon) = 2 * length (mesh_edges hexagon) /\
  list_sum (map (deg hexagon) (seq 0 (nverts hexagon))) + 12 <= 6 * nverts hexagon /\
  exists v, v < nverts hexagon /\ deg hexagon v <= 5.
Proof.
  split; [apply faces_edges_count; [exact hexagon_well_formed | exact hexagon_manifold]|].
  split; [apply degree_sum_le_6V_minus_12;
          [exact hexagon_well_formed | exact hexagon_manifold | exact hexagon_euler
          | vm_compute; lia | vm_compute; lia]|].
  apply some_vertex_degree_le_5; [exact hexagon_well_formed | exact hexagon_manifold | exact hexagon_euler].
Qed.

(** A 1D mesh that is not a path: the closed cycle 0 - 1 - 2 - 0. *)
Definition cycle3 : space_mesh := mk_mesh 3 [[0;1]; [1;2]; [2;0]].

Example cycle3_lemma4 :
  (forall T, length (tent_simplices cycle3 T) <= 2) /\ (forall p, deg cycle3 p <= 2) /\
  deg cycle3 0 = 2.
Proof.
  assert (Hwf : well_formed 1 cycle3).
  { intros s Hs. simpl in Hs.
    repeat (destruct Hs as [<- | Hs]; [repeat split; [repeat constructor; simpl; lia | simpl; lia]|]).
    contradiction. }
  assert (H2 : at_most_two_segments cycle3).
  { intros [|[|[|p]]]; simpl; lia. }
  destruct (lemma4_1d cycle3 Hwf H2) as [A B]. split; [exact A|]. split; [exact B|].
  reflexivity.
Qed.

(* ------------------------------------------------------------------ *)
(** * Tent sizes (Lemma 3 with the counts above) *)

(** The tent at an interior vertex of a 2D mesh has deg(p) simplices. *)
Theorem tent_size_interior : forall M T, well_formed 2 M ->
  (forall q, neighbour M (base T) q -> edge_count M (base T) q = 2) ->
  length (tent_simplices M T) = deg M (base T).
Proof. intros M T Hwf H2. rewrite tent_simplices_length. apply star_size_interior; auto. Qed.

(** The tent at a boundary vertex of a 2D mesh has deg(p) - 1 simplices. *)
Theorem tent_size_boundary : forall M T, well_formed 2 M -> edges_at_in_one_or_two M (base T) ->
  boundary_degree M (base T) = 2 -> length (tent_simplices M T) + 1 = deg M (base T).
Proof. intros M T Hwf Hm Hb. rewrite tent_simplices_length. apply star_size_boundary; auto. Qed.

Definition max_deg (M : space_mesh) : nat := fold_right max 0 (map (deg M) (seq 0 (nverts M))).

Lemma fold_max_ge : forall (l : list nat) x, In x l -> x <= fold_right max 0 l.
Proof.
  induction l as [|a l IH]; simpl; intros x H; [contradiction|].
  destruct H as [E|H]; [subst; lia|]. specialize (IH x H). lia.
Qed.

(** k <= the largest degree: in a 2D mesh whose edges lie in one or two
    triangles, every tent has at most max_p deg(p) simplices. *)
Theorem tent_size_le_max_deg : forall M T, well_formed 2 M -> edges_in_one_or_two M ->
  length (tent_simplices M T) <= max_deg M.
Proof.
  intros M T Hwf Hm. rewrite tent_simplices_length. set (p := base T).
  destruct (Nat.lt_ge_cases p (nverts M)) as [Hp|Hp].
  - eapply Nat.le_trans.
    + apply star_le_deg_2d; [exact Hwf|]. intros q Hq. destruct (Hm p q Hq); lia.
    + apply fold_max_ge. apply in_map. apply in_seq. lia.
  - destruct (star M p) as [|s l] eqn:E; [simpl; lia|].
    exfalso. assert (Hs : In s (star M p)) by (rewrite E; left; reflexivity).
    apply star_In in Hs. destruct Hs as [Hs Hin]. destruct (Hwf s Hs) as [_ [_ Hv]].
    specialize (Hv p Hin). lia.
Qed.

(** In the path: 2 simplices at an inner vertex, 1 at an end. *)
Theorem path_tent_sizes : forall n T,
  (0 < base T < n -> length (tent_simplices (path_mesh n) T) = 2) /\
  (0 < n -> (base T = 0 \/ base T = n) -> length (tent_simplices (path_mesh n) T) = 1).
Proof.
  intros n T. rewrite tent_simplices_length, path_star. unfold path_star_formula.
  split.
  - intros [H0 Hn]. destruct (Nat.ltb_spec 0 (base T)); destruct (Nat.leb_spec (base T) n);
      destruct (Nat.ltb_spec (base T) n); simpl; lia.
  - intros Hn [E|E]; rewrite E;
      destruct (Nat.ltb_spec 0 n); destruct (Nat.leb_spec n n); destruct (Nat.ltb_spec n n);
      simpl; try lia.
Qed.

Example hexagon_tents : forall tau t,
  length (tent_simplices hexagon (mk_tent 0 tau t)) = deg hexagon 0 /\
  length (tent_simplices hexagon (mk_tent 1 tau t)) + 1 = deg hexagon 1 /\
  max_deg hexagon = 6.
Proof.
  intros tau t. split; [apply tent_size_interior; [exact hexagon_well_formed | exact hexagon_centre_interior]|].
  split; [apply tent_size_boundary; [exact hexagon_well_formed | apply hexagon_manifold
                                    | exact hexagon_rim_boundary]|].
  reflexivity.
Qed.
