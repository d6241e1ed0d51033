(* Lemma3_KBound.v -- Lemma 3 (k-satisfaction: tent size) and Lemma 4
   (average degree in a planar triangulation) of Ungor & Sheffer.

   What is proved:

   Lemma 3.  A space mesh is a list of elements, each element the list of its
   vertices (natural numbers).  The star of p is the list of elements
   containing p; the tent at p with apex p' is the list of simplices
   (p, p', e), one per element K of the star, e = K without p (the facet
   opposite p).  [tent_size]: the tent has exactly |star(p)| simplices;
   [tent_simplices_from_star]: each simplex comes from a star element;
   [tent_size_le_kmax]: every tent has at most k = max_p |star(p)| simplices,
   so the groups of coupled elements have size <= k.  (The combinatorial
   fact that |star(p)| equals deg(p) for an interior vertex of a
   triangulation -- the link of p is a cycle -- is not formalized.)

   Lemma 4.  For a graph on vertices 0..n-1 given by a list of edges
   (no loops, endpoints < n):
   - [handshake]: sum of degrees = 2 |E| (proved);
   - [euler_edge_bound]: from Euler's formula V - E + F = 2 (F counting the
     outer face), stated as the hypothesis V + F = E + 2, and 3F <= 2E
     (each face has >= 3 edges, each edge borders <= 2 faces), stated as a
     hypothesis: 2E <= 6V - 12 (as naturals: 2E + 12 <= 6V);
   - [average_degree_lt_6]: with the handshake, the sum of degrees is
     <= 6V - 12 < 6V, i.e. the average degree is < 6;
   - [some_vertex_degree_le_5]: hence some vertex has degree <= 5.
   Euler's formula and 3F <= 2E are hypotheses about the counts, stated
   plainly; they are not derived from a planar embedding. *)

Require Import List Arith Lia.
Import ListNotations.

(* ------------------------------------------------------------------ *)
(** * Lemma 3: a tent has |star| simplices *)

Definition element := list nat.
Definition mesh := list element.

Definition contains (p : nat) (K : element) : bool := existsb (Nat.eqb p) K.

Definition star (M : mesh) (p : nat) : list element := filter (contains p) M.

Definition opposite_facet (p : nat) (K : element) : list nat :=
  filter (fun v => negb (Nat.eqb p v)) K.

(** a tent simplex: base p, apex p' (a new front vertex id), facet e *)
Record simplex := mkSimplex { s_base : nat; s_apex : nat; s_facet : list nat }.

Definition tent (M : mesh) (p p' : nat) : list simplex :=
  map (fun K => mkSimplex p p' (opposite_facet p K)) (star M p).

Theorem tent_size : forall M p p', length (tent M p p') = length (star M p).
Proof. intros. unfold tent. apply map_length. Qed.

Theorem tent_simplices_from_star :
  forall M p p' S, In S (tent M p p') ->
    exists K, In K M /\ contains p K = true /\
              S = mkSimplex p p' (opposite_facet p K).
Proof.
  intros M p p' S H. unfold tent in H. apply in_map_iff in H.
  destruct H as [K [E HK]]. unfold star in HK. apply filter_In in HK.
  exists K. intuition.
Qed.

Definition kmax (M : mesh) (vertices : list nat) : nat :=
  fold_right max 0 (map (fun p => length (star M p)) vertices).

Lemma fold_max_ge : forall (l : list nat) x, In x l -> x <= fold_right max 0 l.
Proof.
  induction l as [|a l IH]; simpl; intros x H; [contradiction|].
  destruct H as [E|H]; [subst; lia|]. specialize (IH x H). lia.
Qed.

Theorem tent_size_le_kmax :
  forall M vertices p p', In p vertices -> length (tent M p p') <= kmax M vertices.
Proof.
  intros M vertices p p' H. rewrite tent_size. unfold kmax.
  apply fold_max_ge. apply in_map_iff. exists p. auto.
Qed.

(* ------------------------------------------------------------------ *)
(** * Lemma 4: average degree < 6 *)

Section Degrees.
  Variable n : nat.
  Variable edges : list (nat * nat).
  Hypothesis Hrange : forall u v, In (u, v) edges -> u < n /\ v < n.
  Hypothesis Hnoloop : forall u v, In (u, v) edges -> u <> v.

  Definition incident (v : nat) (e : nat * nat) : bool := (fst e =? v) || (snd e =? v).
  Definition deg (v : nat) : nat := length (filter (incident v) edges).

  Definition ind (a v : nat) : nat := if a =? v then 1 else 0.

  Lemma sum_ind : forall a m, list_sum (map (ind a) (seq 0 m)) = if a <? m then 1 else 0.
  Proof.
    intros a m. induction m as [|m IH]; [reflexivity|].
    rewrite seq_S, map_app, list_sum_app, IH. simpl. unfold ind.
    destruct (a =? m) eqn:E1; destruct (a <? m) eqn:E2; destruct (a <? S m) eqn:E3;
      apply Nat.eqb_eq in E1 || apply Nat.eqb_neq in E1;
      apply Nat.ltb_lt in E2 || apply Nat.ltb_ge in E2;
      apply Nat.ltb_lt in E3 || apply Nat.ltb_ge in E3; lia.
  Qed.

  Lemma list_sum_map_plus :
    forall (f g : nat -> nat) l, list_sum (map (fun v => f v + g v) l) =
                                 list_sum (map f l) + list_sum (map g l).
  Proof. intros f g l. induction l as [|a l IH]; simpl; lia. Qed.

  Lemma handshake_gen :
    forall es, (forall u v, In (u, v) es -> u < n /\ v < n /\ u <> v) ->
      list_sum (map (fun v => length (filter (incident v) es)) (seq 0 n)) = 2 * length es.
  Proof.
    induction es as [|[a b] es IH]; intros H.
    - simpl. clear. induction (seq 0 n); simpl; auto.
    - assert (Hab : a < n /\ b < n /\ a <> b) by (apply H; left; reflexivity).
      assert (IH' := IH (fun u v Hin => H u v (or_intror Hin))).
      simpl length.
      transitivity (list_sum (map (fun v => ind a v + ind b v + length (filter (incident v) es))
                                  (seq 0 n))).
      + f_equal. apply map_ext. intro v. simpl. unfold incident at 1, ind. simpl.
        destruct (a =? v) eqn:E1; destruct (b =? v) eqn:E2; simpl; try reflexivity.
        apply Nat.eqb_eq in E1, E2. lia.
      + rewrite list_sum_map_plus, IH'.
        rewrite (list_sum_map_plus (ind a) (ind b)), !sum_ind.
        destruct (a <? n) eqn:E1; destruct (b <? n) eqn:E2;
          apply Nat.ltb_lt in E1 || apply Nat.ltb_ge in E1;
          apply Nat.ltb_lt in E2 || apply Nat.ltb_ge in E2; lia.
  Qed.

  Theorem handshake : list_sum (map deg (seq 0 n)) = 2 * length edges.
  Proof.
    apply handshake_gen. intros u v Hin.
    destruct (Hrange u v Hin). pose proof (Hnoloop u v Hin). auto.
  Qed.

  (** Euler's formula and the face/edge count, as hypotheses on the counts *)
  Theorem euler_edge_bound :
    forall V E F, 3 <= V -> V + F = E + 2 -> 3 * F <= 2 * E -> 2 * E + 12 <= 6 * V.
  Proof. intros. lia. Qed.

  Theorem average_degree_lt_6 :
    forall F, 3 <= n -> n + F = length edges + 2 -> 3 * F <= 2 * length edges ->
      list_sum (map deg (seq 0 n)) + 12 <= 6 * n /\ list_sum (map deg (seq 0 n)) < 6 * n.
  Proof.
    intros F H3 He Hf. rewrite handshake.
    pose proof (euler_edge_bound n (length edges) F H3 He Hf). lia.
  Qed.

  Lemma sum_ge : forall l c, (forall v, In v l -> c <= deg v) ->
    c * length l <= list_sum (map deg l).
  Proof.
    induction l as [|a l IH]; intros c H; simpl; [lia|].
    pose proof (H a (or_introl eq_refl)).
    pose proof (IH c (fun v Hv => H v (or_intror Hv))). lia.
  Qed.

  Theorem some_vertex_degree_le_5 :
    forall F, 3 <= n -> n + F = length edges + 2 -> 3 * F <= 2 * length edges ->
      exists v, v < n /\ deg v <= 5.
  Proof.
    intros F H3 He Hf.
    destruct (average_degree_lt_6 F H3 He Hf) as [_ Hlt].
    destruct (Exists_dec (fun v => deg v <= 5) (seq 0 n)) as [Hex|Hnex].
    - intro v. destruct (le_dec (deg v) 5); [left|right]; auto.
    - apply Exists_exists in Hex. destruct Hex as [v [Hin Hd]].
      apply in_seq in Hin. exists v. split; [lia|exact Hd].
    - exfalso.
      assert (H6 : 6 * length (seq 0 n) <= list_sum (map deg (seq 0 n))).
      { apply sum_ge. intros v Hv. destruct (le_dec (deg v) 5) as [h|h]; [|lia].
        exfalso. apply Hnex. apply Exists_exists. exists v. auto. }
      rewrite seq_length in H6. lia.
  Qed.
End Degrees.
