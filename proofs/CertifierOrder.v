(* CertifierOrder.v -- an acyclic finite dependency graph between groups has a
   topological order; levels (longest path ending at a node) go strictly up
   along edges.  This is what the certifier (tents::verify::certify) relies on
   when it orders the groups of coupled elements by level.

   Setting: nodes 0..n-1 (nat), edges a list of pairs (u, v) meaning "u must
   come before v", all endpoints < n.  path u v: a directed path with at
   least one edge; acyclic: no node has a path to itself.

   What is proved (for an acyclic graph):
   - [level] v = longest path ending at v, computed by n rounds of
     lev (k+1) v = max over predecessors u of (lev k u + 1);
     [level_is_longest_path]: there is a path (as a reverse walk) with
     level v edges ending at v, and every walk ending at v has at most
     level v edges;
   - [level_lt_n]: level v < n for every node v < n;
   - [levels_go_up]: for every edge (u, v), level u < level v;
   - [order] = the nodes 0..n-1 sorted by level (insertion sort):
     [order_perm]: order is a permutation of [0; ...; n-1];
     [order_is_topological]: if order = pre ++ v :: post then every
     predecessor u of v (edge (u, v)) is in pre, i.e. every group comes
     after all its predecessors.
   The only reasoning principle beyond constructive logic is decidable
   equality on nat (pigeonhole on walks longer than n). *)

Require Import List Arith Lia Sorting.Sorted Sorting.Permutation.
Import ListNotations.

Section Certifier.
  Variable n : nat.
  Variable edges : list (nat * nat).
  Hypothesis Hrange : forall u v, In (u, v) edges -> u < n /\ v < n.

  Definition edge (u v : nat) : Prop := In (u, v) edges.

  Inductive path : nat -> nat -> Prop :=
  | path_edge : forall u v, edge u v -> path u v
  | path_step : forall u w v, path u w -> edge w v -> path u v.

  Definition acyclic : Prop := forall v, ~ path v v.

  Definition preds (v : nat) : list nat :=
    map fst (filter (fun e => Nat.eqb (snd e) v) edges).

  Lemma in_preds : forall u v, In u (preds v) <-> edge u v.
  Proof.
    intros u v. unfold preds, edge. rewrite in_map_iff. split.
    - intros [[a b] [E Hin]]. apply filter_In in Hin. simpl in *. destruct Hin as [Hin Hb].
      apply Nat.eqb_eq in Hb. subst. exact Hin.
    - intro H. exists (u, v). split; [reflexivity|]. apply filter_In. split; [exact H|].
      simpl. apply Nat.eqb_refl.
  Qed.

  (* ---------------------------------------------------------------- *)
  (** ** max of a list *)

  Definition maxl (l : list nat) : nat := fold_right max 0 l.

  Lemma maxl_ge : forall l x, In x l -> x <= maxl l.
  Proof.
    induction l as [|a l IH]; simpl; intros x H; [contradiction|].
    destruct H as [E|H]; [subst; lia|]. specialize (IH x H). lia.
  Qed.

  Lemma maxl_cases : forall l, maxl l = 0 \/ In (maxl l) l.
  Proof.
    induction l as [|a l IH]; simpl; [left; reflexivity|].
    destruct (Nat.max_spec a (maxl l)) as [[H E]|[H E]]; rewrite E.
    - destruct IH as [IH|IH]; [lia|right; right; exact IH].
    - right; left; reflexivity.
  Qed.

  Lemma maxl_map_mono : forall (f g : nat -> nat) l,
    (forall x, In x l -> f x <= g x) -> maxl (map f l) <= maxl (map g l).
  Proof.
    intros f g l H. induction l as [|a l IH]; simpl; [lia|].
    pose proof (H a (or_introl eq_refl)). pose proof (IH (fun x Hx => H x (or_intror Hx))). lia.
  Qed.

  Lemma maxl_map_ext : forall (f g : nat -> nat) l,
    (forall x, In x l -> f x = g x) -> maxl (map f l) = maxl (map g l).
  Proof.
    intros f g l H. f_equal. apply map_ext_in. exact H.
  Qed.

  (* ---------------------------------------------------------------- *)
  (** ** levels by rounds *)

  Fixpoint lev (k v : nat) : nat :=
    match k with
    | 0 => 0
    | S k' => maxl (map (fun u => S (lev k' u)) (preds v))
    end.

  Lemma lev_mono : forall k v, lev k v <= lev (S k) v.
  Proof.
    induction k as [|k IH]; intro v; [simpl; lia|].
    change (lev (S k) v) with (maxl (map (fun u => S (lev k u)) (preds v))).
    change (lev (S (S k)) v) with (maxl (map (fun u => S (lev (S k) u)) (preds v))).
    apply maxl_map_mono. intros u _. specialize (IH u). lia.
  Qed.

  Lemma lev_mono_le : forall k k' v, k <= k' -> lev k v <= lev k' v.
  Proof.
    intros k k' v H. induction H as [|k' H IH]; [lia|]. pose proof (lev_mono k' v). lia.
  Qed.

  Lemma lev_edge : forall k u v, edge u v -> S (lev k u) <= lev (S k) v.
  Proof.
    intros k u v H. simpl. apply maxl_ge. apply in_map_iff. exists u. split; [reflexivity|].
    apply in_preds. exact H.
  Qed.

  Lemma lev_from_pred : forall k v, lev (S k) v = 0 \/
    exists u, edge u v /\ lev (S k) v = S (lev k u).
  Proof.
    intros k v. simpl. destruct (maxl_cases (map (fun u => S (lev k u)) (preds v))) as [H|H].
    - left. exact H.
    - right. apply in_map_iff in H. destruct H as [u [E Hu]]. exists u.
      split; [apply in_preds; exact Hu| symmetry; exact E].
  Qed.

  (** if a round changes the level of v, the new level is the round number *)
  Lemma lev_change : forall k v, lev (S k) v <> lev k v -> lev (S k) v = S k.
  Proof.
    induction k as [|k IH]; intros v Hne.
    - change (lev 0 v) with 0 in Hne.
      destruct (lev_from_pred 0 v) as [H|[u [_ H]]]; [lia|]. rewrite H. reflexivity.
    - destruct (lev_from_pred (S k) v) as [H|[u [Hu H]]].
      + pose proof (lev_mono (S k) v). lia.
      + destruct (Nat.eq_dec (lev (S k) u) (lev k u)) as [E|E].
        * exfalso. apply Hne. pose proof (lev_edge k u v Hu). pose proof (lev_mono (S k) v). lia.
        * rewrite H, (IH u E). reflexivity.
  Qed.

  (* ---------------------------------------------------------------- *)
  (** ** walks, written from the end: [v; u; ...] with edges u -> v *)

  Inductive rwalk : list nat -> Prop :=
  | rw_one : forall x, rwalk [x]
  | rw_cons : forall x y l, edge y x -> rwalk (y :: l) -> rwalk (x :: y :: l).

  Lemma lev_walk : forall k v, exists l, rwalk (v :: l) /\ length l = lev k v.
  Proof.
    induction k as [|k IH]; intro v.
    - exists []. split; [apply rw_one|reflexivity].
    - destruct (lev_from_pred k v) as [H|[u [Hu H]]].
      + exists []. split; [apply rw_one|rewrite H; reflexivity].
      + destruct (IH u) as [l [Hw Hl]]. exists (u :: l). split.
        * constructor; assumption.
        * rewrite H. simpl. rewrite Hl. reflexivity.
  Qed.

  Lemma rwalk_range : forall l, rwalk l -> 2 <= length l -> forall x, In x l -> x < n.
  Proof.
    intros l Hw. induction Hw as [x|x y l Hxy Hw IH]; intros Hlen z Hz; [simpl in Hlen; lia|].
    destruct (Hrange y x Hxy) as [Hy Hx].
    destruct Hz as [E|Hz]; [subst; exact Hx|].
    destruct l as [|a l].
    - destruct Hz as [E|[]]. subst. exact Hy.
    - apply IH; [simpl; lia|exact Hz].
  Qed.

  Lemma rwalk_suffix : forall l1 l2, rwalk (l1 ++ l2) -> l2 <> [] -> rwalk l2.
  Proof.
    induction l1 as [|a l1 IH]; intros l2 Hw Hne; [exact Hw|].
    apply IH; [|exact Hne]. simpl in Hw. inversion Hw; subst.
    - destruct l1; destruct l2; simpl in *; try discriminate; congruence.
    - assumption.
  Qed.

  Lemma rwalk_prefix : forall l1 l2, rwalk (l1 ++ l2) -> l1 <> [] -> rwalk l1.
  Proof.
    induction l1 as [|a l1 IH]; intros l2 Hw Hne; [contradiction|].
    destruct l1 as [|b l1]; [constructor|].
    simpl in Hw. inversion Hw; subst. constructor; [assumption|].
    apply (IH l2); [exact H3|discriminate].
  Qed.

  Lemma rwalk_path : forall l x y, rwalk (x :: l ++ [y]) -> path y x.
  Proof.
    induction l as [|z l IH]; intros x y Hw; simpl in Hw; inversion Hw; subst.
    - apply path_edge. assumption.
    - apply path_step with z; [apply IH; assumption|assumption].
  Qed.

  Lemma not_NoDup_split : forall l : list nat, ~ NoDup l ->
    exists a l1 l2 l3, l = l1 ++ a :: l2 ++ a :: l3.
  Proof.
    induction l as [|x l IH]; intro H; [exfalso; apply H; constructor|].
    destruct (in_dec Nat.eq_dec x l) as [Hin|Hnin].
    - apply in_split in Hin. destruct Hin as [l2 [l3 E]]. subst.
      exists x, [], l2, l3. reflexivity.
    - assert (~ NoDup l) by (intro Hn; apply H; constructor; assumption).
      destruct (IH H0) as [a [l1 [l2 [l3 E]]]]. subst.
      exists a, (x :: l1), l2, l3. reflexivity.
  Qed.

  (** pigeonhole: a walk with more than n nodes closes a cycle *)
  Lemma long_walk_cycle : forall l, rwalk l -> n < length l -> 2 <= length l ->
    exists a, path a a.
  Proof.
    intros l Hw Hlen H2.
    assert (Hnd : ~ NoDup l).
    { intro Hnd.
      assert (Hincl : incl l (seq 0 n)).
      { intros x Hx. apply in_seq. pose proof (rwalk_range l Hw H2 x Hx). lia. }
      pose proof (NoDup_incl_length Hnd Hincl). rewrite seq_length in H. lia. }
    destruct (not_NoDup_split l Hnd) as [a [l1 [l2 [l3 E]]]]. subst.
    exists a.
    assert (Hw2 : rwalk ((a :: l2 ++ [a]) ++ l3)).
    { apply (rwalk_suffix l1); [|destruct l2; discriminate].
      replace (l1 ++ (a :: l2 ++ [a]) ++ l3) with (l1 ++ a :: l2 ++ a :: l3)
        by (simpl; rewrite <- app_assoc; reflexivity).
      exact Hw. }
    apply rwalk_prefix in Hw2; [|discriminate].
    apply (rwalk_path l2 a a Hw2).
  Qed.

  Hypothesis Hacyclic : acyclic.

  Lemma lev_small : forall k v, lev k v = 0 \/ lev k v < n.
  Proof.
    intros k v. destruct (lev_walk k v) as [l [Hw Hl]].
    destruct l as [|u l]; [left; simpl in Hl; lia|].
    destruct (Nat.lt_ge_cases (lev k v) n) as [h|h]; [right; exact h|].
    exfalso. destruct (long_walk_cycle (v :: u :: l) Hw) as [a Ha]; simpl in *; try lia.
    exact (Hacyclic a Ha).
  Qed.

  Lemma lev_fixpoint : forall v, lev (S n) v = lev n v.
  Proof.
    intro v. destruct (Nat.eq_dec (lev (S n) v) (lev n v)) as [E|E]; [exact E|].
    exfalso. pose proof (lev_change n v E) as H.
    destruct (lev_small (S n) v); lia.
  Qed.

  Definition level (v : nat) : nat := lev n v.

  Theorem levels_go_up : forall u v, edge u v -> level u < level v.
  Proof.
    intros u v H. unfold level. rewrite <- (lev_fixpoint v). pose proof (lev_edge n u v H). lia.
  Qed.

  Theorem level_lt_n : forall v, v < n -> level v < n.
  Proof. intros v Hv. unfold level. destruct (lev_small n v); lia. Qed.

  Lemma walk_lev : forall l v, rwalk (v :: l) -> length l <= lev (length l) v.
  Proof.
    induction l as [|u l IH]; intros v Hw; [simpl; lia|].
    inversion Hw; subst. pose proof (IH u H3). pose proof (lev_edge (length l) u v H1).
    change (length (u :: l)) with (S (length l)). lia.
  Qed.

  Theorem level_is_longest_path :
    forall v, (exists l, rwalk (v :: l) /\ length l = level v) /\
              (forall l, rwalk (v :: l) -> length l <= level v).
  Proof.
    intro v. split; [apply lev_walk|].
    intros l Hw. pose proof (walk_lev l v Hw).
    destruct l as [|u l]; [simpl; lia|].
    assert (Hlen : length (u :: l) < n).
    { destruct (Nat.lt_ge_cases (length (u :: l)) n) as [h|h]; [exact h|].
      exfalso. destruct (long_walk_cycle (v :: u :: l) Hw) as [a Ha]; simpl in *; try lia.
      exact (Hacyclic a Ha). }
    pose proof (lev_mono_le (length (u :: l)) n v ltac:(lia)). unfold level. lia.
  Qed.

  (* ---------------------------------------------------------------- *)
  (** ** the order: nodes sorted by level *)

  Definition by_level (a b : nat) : Prop := level a <= level b.

  Fixpoint insert (x : nat) (l : list nat) : list nat :=
    match l with
    | [] => [x]
    | y :: l' => if level x <=? level y then x :: l else y :: insert x l'
    end.

  Fixpoint sort (l : list nat) : list nat :=
    match l with
    | [] => []
    | x :: l' => insert x (sort l')
    end.

  Definition order : list nat := sort (seq 0 n).

  Lemma insert_perm : forall x l, Permutation (insert x l) (x :: l).
  Proof.
    intros x l. induction l as [|y l IH]; simpl; [reflexivity|].
    destruct (level x <=? level y); [reflexivity|].
    apply perm_trans with (y :: x :: l); [apply perm_skip; exact IH|apply perm_swap].
  Qed.

  Lemma sort_perm : forall l, Permutation (sort l) l.
  Proof.
    induction l as [|x l IH]; simpl; [reflexivity|].
    apply perm_trans with (x :: sort l); [apply insert_perm|apply perm_skip; exact IH].
  Qed.

  Theorem order_perm : Permutation order (seq 0 n).
  Proof. apply sort_perm. Qed.

  Lemma insert_hd : forall y x l, HdRel by_level y l -> by_level y x -> HdRel by_level y (insert x l).
  Proof.
    intros y x l Hl Hyx. destruct l as [|z l]; simpl; [constructor; exact Hyx|].
    destruct (level x <=? level z); constructor; [exact Hyx|]. inversion Hl; assumption.
  Qed.

  Lemma insert_sorted : forall x l, Sorted by_level l -> Sorted by_level (insert x l).
  Proof.
    intros x l Hs. induction Hs as [|y l Hs IH Hhd]; simpl.
    - constructor; constructor.
    - destruct (level x <=? level y) eqn:E.
      + apply Nat.leb_le in E. constructor; [constructor; assumption|constructor; exact E].
      + apply Nat.leb_gt in E. constructor; [exact IH|].
        apply insert_hd; [exact Hhd|unfold by_level; lia].
  Qed.

  Lemma sort_sorted : forall l, Sorted by_level (sort l).
  Proof. induction l; simpl; [constructor|apply insert_sorted; assumption]. Qed.

  Lemma StronglySorted_app_r : forall l1 l2, StronglySorted by_level (l1 ++ l2) -> StronglySorted by_level l2.
  Proof.
    induction l1 as [|a l1 IH]; intros l2 H; [exact H|].
    simpl in H. apply StronglySorted_inv in H. apply IH, H.
  Qed.

  Theorem order_is_topological :
    forall pre v post, order = pre ++ v :: post ->
      forall u, edge u v -> In u pre.
  Proof.
    intros pre v post E u Huv.
    assert (Hss : StronglySorted by_level order).
    { apply Sorted_StronglySorted; [intros a b c; unfold by_level; lia|apply sort_sorted]. }
    rewrite E in Hss. apply StronglySorted_app_r in Hss.
    apply StronglySorted_inv in Hss. destruct Hss as [_ Hpost].
    assert (Hin : In u order).
    { apply (Permutation_in _ (Permutation_sym order_perm)). apply in_seq.
      destruct (Hrange u v Huv). lia. }
    rewrite E in Hin. apply in_app_or in Hin. destruct Hin as [Hin|[Eu|Hin]]; [exact Hin| |].
    - subst u. pose proof (levels_go_up v v Huv). lia.
    - rewrite Forall_forall in Hpost. pose proof (Hpost u Hin). unfold by_level in H.
      pose proof (levels_go_up u v Huv). lia.
  Qed.

  (** the order lists every node exactly once *)
  Theorem order_nodup : NoDup order.
  Proof. apply (Permutation_NoDup (Permutation_sym order_perm)). apply seq_NoDup. Qed.
End Certifier.
