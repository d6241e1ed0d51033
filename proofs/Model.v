(* Model.v -- the combinatorial model that the lemma files share.

   One definition for each notion of the paper (Ungor & Sheffer, Section 2
   and 3.2), so that a reader can hold the Coq statements against the paper:

     paper                                   here
     mesh of the space sub-domain (Def. 4)   [space_mesh], [well_formed n]
     a node p, its neighbours N(p)           [vertex], [neighbour]
     the simplices around p (its star)       [star]
     e in E(p): the facets opposite p        [opposite]
     the advancing front                     [front] (a time per vertex)
     illegal base node (Def. 6)              [legal] (its negation)
     tent(p) with apex p' (Def. 5)           [tent], [tent_simplex],
                                             [tent_simplices]
     projecting p to p'                      [raise], [top]
     the tent mesh built so far              [tents_of], [tent_mesh],
                                             [final_front]
     faces of a space-time simplex           [faces]
     a run whose pitches keep their promises [good_run]

   Geometry (coordinates, cones, causality) is not fixed here: each lemma
   file adds what it needs (1D positions nat -> R, 2D positions, a cone per
   vertex), because the paper's statements differ in what they need.  A
   front is causal on a simplex when a predicate [causal_on tau s] holds;
   [front_causal] asks it of every simplex of the mesh.

   Conventions: vertices are natural numbers 0..nverts-1; a space simplex is
   the list of its n+1 vertices; a space-time vertex is a pair (space
   vertex, time); time goes up (a tent raises its base: apex >= base time). *)

Require Import Reals Lra List Arith Lia.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Space meshes *)

Definition vertex := nat.
Definition simplex := list vertex.

Record space_mesh := mk_mesh { nverts : nat; simplices : list simplex }.

(** An n-dimensional simplicial mesh: every simplex has n+1 distinct
    vertices, all numbered below [nverts].  (Geometric validity -- positive
    volume, conformity -- is a hypothesis of the files that need it.) *)
Definition well_formed (n : nat) (M : space_mesh) : Prop :=
  forall s, In s (simplices M) ->
    length s = S n /\ NoDup s /\ (forall v, In v s -> (v < nverts M)%nat).

Definition contains (p : vertex) (s : simplex) : bool := existsb (Nat.eqb p) s.

Lemma contains_In : forall p s, contains p s = true <-> In p s.
Proof.
  intros p s. unfold contains. rewrite existsb_exists. split.
  - intros [x [Hx E]]. apply Nat.eqb_eq in E. subst. exact Hx.
  - intro H. exists p. split; [exact H | apply Nat.eqb_refl].
Qed.

(** star(p): the simplices of M that contain p, in the mesh's order. *)
Definition star (M : space_mesh) (p : vertex) : list simplex :=
  filter (contains p) (simplices M).

Lemma star_In : forall M p s, In s (star M p) <-> In s (simplices M) /\ In p s.
Proof.
  intros M p s. unfold star. rewrite filter_In, contains_In. tauto.
Qed.

(** N(p): q is joined to p by an edge of the mesh (in a common simplex). *)
Definition neighbour (M : space_mesh) (p q : vertex) : Prop :=
  p <> q /\ exists s, In s (simplices M) /\ In p s /\ In q s.

(** The facet of s opposite p (the paper's e in E(p) when s is in star(p)). *)
Definition opposite (p : vertex) (s : simplex) : list vertex :=
  filter (fun v => negb (Nat.eqb v p)) s.

Lemma opposite_In : forall p s v, In v (opposite p s) <-> In v s /\ v <> p.
Proof.
  intros p s v. unfold opposite. rewrite filter_In. split.
  - intros [H E]. split; [exact H|]. intro Hv. subst. rewrite Nat.eqb_refl in E. discriminate.
  - intros [H Hv]. split; [exact H|]. apply Nat.eqb_neq in Hv. rewrite Hv. reflexivity.
Qed.

(* ------------------------------------------------------------------ *)
(** * Fronts, legal bases, causality *)

(** The advancing front: a time per vertex (linear on every simplex). *)
Definition front := vertex -> R.

(** Definition 6, negated: p is a legal base when no neighbour is below it. *)
Definition legal (M : space_mesh) (tau : front) (p : vertex) : Prop :=
  forall q, neighbour M p q -> tau p <= tau q.

(** Projecting p to time t (p' on pole(p)); every other vertex stays. *)
Definition raise (tau : front) (p : vertex) (t : R) : front :=
  fun v => if Nat.eqb v p then t else tau v.

Lemma raise_at : forall tau p t, raise tau p t p = t.
Proof. intros. unfold raise. rewrite Nat.eqb_refl. reflexivity. Qed.

Lemma raise_other : forall tau p t v, v <> p -> raise tau p t v = tau v.
Proof. intros. unfold raise. apply Nat.eqb_neq in H. rewrite H. reflexivity. Qed.

(** [causal_on tau s]: the front over the simplex s satisfies the cone
    constraint; supplied by the geometric files. *)
Definition front_causal (M : space_mesh) (causal_on : front -> simplex -> Prop)
  (tau : front) : Prop :=
  forall s, In s (simplices M) -> causal_on tau s.

(** A causality predicate is local when it reads the front on s only. *)
Definition local (causal_on : front -> simplex -> Prop) : Prop :=
  forall tau tau' s, (forall v, In v s -> tau v = tau' v) ->
    causal_on tau s -> causal_on tau' s.

(* ------------------------------------------------------------------ *)
(** * Tents (Definition 5) and tent meshes *)

Definition st_vertex := (vertex * R)%type.
Definition st_simplex := list st_vertex.

(** The front over the vertices l, as space-time points. *)
Definition lift (tau : front) (l : list vertex) : st_simplex :=
  map (fun v => (v, tau v)) l.

(** tent(p): base p on the front [bottom], apex p' = (p, apex). *)
Record tent := mk_tent { base : vertex; bottom : front; apex : R }.

(** The front after the tent: p moved to p'. *)
Definition top (T : tent) : front := raise (bottom T) (base T) (apex T).

(** The space-time simplex of tent T over s in star(p): p' and the front
    over s (so p and p' are both vertices; its bottom face is the front over
    s, its top face the new front over s). *)
Definition tent_simplex (T : tent) (s : simplex) : st_simplex :=
  (base T, apex T) :: lift (bottom T) s.

Definition tent_simplices (M : space_mesh) (T : tent) : list st_simplex :=
  map (tent_simplex T) (star M (base T)).

(** A run of the algorithm is the list of its pitches (base, apex time);
    the tents and fronts follow from the initial front. *)
Definition pitch := (vertex * R)%type.

Fixpoint tents_of (tau0 : front) (ps : list pitch) : list tent :=
  match ps with
  | [] => []
  | (p, t) :: rest => mk_tent p tau0 t :: tents_of (raise tau0 p t) rest
  end.

Fixpoint final_front (tau0 : front) (ps : list pitch) : front :=
  match ps with
  | [] => tau0
  | (p, t) :: rest => final_front (raise tau0 p t) rest
  end.

(** The space-time mesh the run builds: the simplices of all its tents. *)
Definition tent_mesh (M : space_mesh) (tau0 : front) (ps : list pitch) : list st_simplex :=
  flat_map (tent_simplices M) (tents_of tau0 ps).

(** What Lemmas 1 and 2 give every pitch and Lemma 3 consumes: each apex is
    strictly above its base, and the front after each pitch is causal. *)
Fixpoint good_run (M : space_mesh) (causal_on : front -> simplex -> Prop)
  (tau : front) (ps : list pitch) : Prop :=
  match ps with
  | [] => True
  | (p, t) :: rest =>
      tau p < t /\ front_causal M causal_on (raise tau p t) /\
      good_run M causal_on (raise tau p t) rest
  end.

(** The faces of a simplex: drop one vertex ([faces [a;b;c] = [[b;c];[a;c];[a;b]]]). *)
Fixpoint faces {A} (l : list A) : list (list A) :=
  match l with
  | [] => []
  | a :: rest => rest :: map (cons a) (faces rest)
  end.

(* ------------------------------------------------------------------ *)
(** * Concrete meshes for the [Example]s *)

(** 1D: the path 0 - 1 - ... - n, segments [i; i+1]. *)
Definition path_mesh (n : nat) : space_mesh :=
  mk_mesh (S n) (map (fun i => [i; S i]) (seq 0 n)).

(** 2D: a hexagon fan, centre 0, rim 1..6, triangles [0; i; i+1] (rim mod 6). *)
Definition hexagon : space_mesh :=
  mk_mesh 7 [[0;1;2]; [0;2;3]; [0;3;4]; [0;4;5]; [0;5;6]; [0;6;1]]%nat.

Example path_star : star (path_mesh 3) 1%nat = [[0;1]; [1;2]]%nat.
Proof. reflexivity. Qed.

Example hexagon_star_centre : length (star hexagon 0%nat) = 6%nat.
Proof. reflexivity. Qed.

Example faces_triangle : faces [1;2;3]%nat = [[2;3]; [1;3]; [1;2]]%nat.
Proof. reflexivity. Qed.

Example tent_in_path :
  tent_simplices (path_mesh 2) (mk_tent 1%nat (fun _ => 0) 1) =
  [[(1%nat, 1); (0%nat, 0); (1%nat, 0)]; [(1%nat, 1); (1%nat, 0); (2%nat, 0)]].
Proof. reflexivity. Qed.
