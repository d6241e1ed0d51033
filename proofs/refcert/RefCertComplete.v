(* RefCertComplete.v -- the acyclicity check of RefCert.v is exact.

   Paper: Üngör & Sheffer, Theorem 1: the tents of a tent mesh can be solved in an order in
   which each comes after every tent below it; docs/certificate.md, check 7: "the graph
   between groups ... is acyclic; levels (longest path + 1)".

   Coq statement (levels_by_complete): if the group graph has no cycle (no path from a group
   back to itself), the checker's relaxation (levels_by with |nodes| + 1 passes, as certify
   runs it) finds levels, so it reports `acyclic`; with RefCertProofs.levels_go_up these
   levels go up along every edge.  Together: the check succeeds iff the graph is acyclic
   (acyclic_iff), and then its levels are a topological solve order.  Along the way:
   every level is the length of a walk ending at its group (relax_realized), so levels are
   the longest path lengths, not merely some increasing numbering.

   Verdict: holds as the certificate states it (the paper's order exists; the checker finds
   it).  No axiom: decidable equality of Z only (the pigeonhole on walks). *)

From Coq Require Import ZArith List Bool Lia ListDec.
From Coq Require Import FSets.FMapFacts Structures.OrderedTypeEx.
From Tents.refcert Require Import RefCert RefCertProofs.
Import ListNotations.
Open Scope Z_scope.

Module F := FMapFacts.WFacts_fun Z_as_OT ZM.

Section Complete.
  Variable edges : list (Z * Z).

  Definition step (acc : ZM.t Z) (e : Z * Z) : ZM.t Z :=
    let h := level acc (fst e) + 1 in
    if level acc (snd e) <? h then ZM.add (snd e) h acc else acc.

  Lemma relax_fold : forall l, relax edges l = fold_left step edges l.
  Proof. reflexivity. Qed.

  Lemma level_add : forall m k h x,
    level (ZM.add k h m) x = if Z.eq_dec k x then h else level m x.
  Proof.
    intros. unfold level, zfind. rewrite F.add_o.
    destruct (Z_as_OT.eq_dec k x), (Z.eq_dec k x); try reflexivity; contradiction.
  Qed.

  Lemma step_mono : forall acc e x, level acc x <= level (step acc e) x.
  Proof.
    intros acc [u v] x. unfold step. simpl.
    destruct (level acc v <? level acc u + 1) eqn:E; [|lia].
    apply Z.ltb_lt in E. rewrite level_add. destruct (Z.eq_dec v x); [subst|]; lia.
  Qed.

  Lemma step_edge : forall acc u v, level acc u + 1 <= level (step acc (u, v)) v.
  Proof.
    intros acc u v. unfold step. simpl.
    destruct (level acc v <? level acc u + 1) eqn:E.
    - rewrite level_add. destruct (Z.eq_dec v v); [lia|contradiction].
    - apply Z.ltb_ge in E. lia.
  Qed.

  Lemma fold_mono : forall es acc x, level acc x <= level (fold_left step es acc) x.
  Proof.
    induction es as [|e es IH]; intros acc x; simpl; [lia|].
    pose proof (step_mono acc e x). pose proof (IH (step acc e) x). lia.
  Qed.

  Lemma fold_edge : forall es acc l,
    (forall x, level l x <= level acc x) ->
    forall u v, In (u, v) es -> level l u + 1 <= level (fold_left step es acc) v.
  Proof.
    induction es as [|e es IH]; intros acc l H u v Hin; [contradiction|]. simpl.
    destruct Hin as [E|Hin].
    - subst e. pose proof (step_edge acc u v). pose proof (H u).
      pose proof (fold_mono es (step acc (u, v)) v). lia.
    - apply (IH (step acc e) l); [|exact Hin]. intro x. pose proof (H x).
      pose proof (step_mono acc e x). lia.
  Qed.

  Lemma relax_edge : forall l u v, In (u, v) edges -> level l u + 1 <= level (relax edges l) v.
  Proof. intros. rewrite relax_fold. apply (fold_edge edges l l); [lia|assumption]. Qed.

  (* Walks ending at a group, by length. *)
  Inductive walk : Z -> nat -> Prop :=
  | walk0 : forall v, walk v 0
  | walkS : forall u v k, walk u k -> In (u, v) edges -> walk v (S k).

  Definition realized (l : ZM.t Z) : Prop :=
    forall x, 0 <= level l x /\ walk x (Z.to_nat (level l x)).

  Lemma step_realized : forall acc e, In e edges -> realized acc -> realized (step acc e).
  Proof.
    intros acc [u v] He R x. unfold step. simpl.
    destruct (level acc v <? level acc u + 1) eqn:E; [|exact (R x)].
    rewrite level_add. destruct (Z.eq_dec v x) as [->|]; [|exact (R x)].
    destruct (R u) as [R1 R2]. split; [lia|].
    replace (Z.to_nat (level acc u + 1)) with (S (Z.to_nat (level acc u))) by lia.
    exact (walkS u x _ R2 He).
  Qed.

  Lemma fold_realized : forall es acc, incl es edges -> realized acc ->
    realized (fold_left step es acc).
  Proof.
    induction es as [|e es IH]; intros acc Hi R; simpl; [exact R|].
    apply IH; [intros y Hy; apply Hi; right; exact Hy|].
    apply step_realized; [apply Hi; left; reflexivity|exact R].
  Qed.

  Fixpoint iter (k : nat) : ZM.t Z :=
    match k with O => ZM.empty Z | S k' => relax edges (iter k') end.

  Lemma empty_level : forall x, level (ZM.empty Z) x = 0.
  Proof. intro. reflexivity. Qed.

  Lemma iter_realized : forall k, realized (iter k).
  Proof.
    induction k as [|k IH]; simpl.
    - intro x. rewrite empty_level. split; [lia|constructor].
    - rewrite relax_fold. apply fold_realized; [intros y Hy; exact Hy|exact IH].
  Qed.

  (* After k passes every walk of at most k edges is reached. *)
  Lemma iter_progress : forall k v j, walk v j -> (j <= k)%nat -> Z.of_nat j <= level (iter k) v.
  Proof.
    induction k as [|k IH]; intros v j W Hj.
    - assert (j = 0%nat) by lia. subst. simpl. rewrite empty_level. lia.
    - destruct W as [v|u v j W He].
      + destruct (iter_realized (S k) v). simpl Z.of_nat. lia.
      + pose proof (IH u j W ltac:(lia)). simpl. pose proof (relax_edge (iter k) u v He). lia.
  Qed.

  (* A walk as the list of its groups, last first. *)
  Inductive rwalk : list Z -> Prop :=
  | rw_one : forall x, rwalk [x]
  | rw_cons : forall u v l, In (u, v) edges -> rwalk (u :: l) -> rwalk (v :: u :: l).

  Lemma walk_list : forall v k, walk v k -> exists l, rwalk (v :: l) /\ length l = k.
  Proof.
    intros v k W. induction W as [v|u v k W IH He].
    - exists []. split; [constructor|reflexivity].
    - destruct IH as [l [R L]]. exists (u :: l). split; [constructor; assumption|simpl; lia].
  Qed.

  Lemma rwalk_suffix : forall l1 l2, rwalk (l1 ++ l2) -> l2 <> [] -> rwalk l2.
  Proof.
    induction l1 as [|a l1 IH]; intros l2 R N; [exact R|].
    apply IH; [|exact N]. simpl in R.
    assert (NE : l1 ++ l2 <> []) by (destruct l1; simpl; [exact N|discriminate]).
    remember (l1 ++ l2) as m eqn:E. destruct m as [|b m]; [contradiction|].
    inversion R; subst; assumption.
  Qed.

  (* From the later occurrence of x back to the earlier one: a path x -> ... -> x. *)
  Lemma rwalk_path : forall l x, rwalk (x :: l ++ [x]) -> path edges x x.
  Proof.
    assert (G : forall l y x, rwalk (y :: l ++ [x]) -> path edges x y).
    { induction l as [|a l IH]; intros y x R; simpl in R; inversion R; subst.
      - apply path_edge. assumption.
      - apply (path_step edges x a y); [apply IH; assumption|assumption]. }
    intros l x R. exact (G l x x R).
  Qed.

  Lemma rwalk_prefix : forall l1 l2, rwalk (l1 ++ l2) -> l1 <> [] -> rwalk l1.
  Proof.
    induction l1 as [|a l1 IH]; intros l2 R N; [contradiction|].
    destruct l1 as [|b l1]; [constructor|]. simpl in R. inversion R; subst.
    constructor; [assumption|]. apply (IH l2); [assumption|discriminate].
  Qed.

  Hypothesis acyclic : forall x, ~ path edges x x.

  Lemma not_NoDup_split : forall l : list Z, ~ NoDup l ->
    exists a l1 l2 l3, l = l1 ++ a :: l2 ++ a :: l3.
  Proof.
    induction l as [|x l IH]; intro H; [exfalso; apply H; constructor|].
    destruct (in_dec Z.eq_dec x l) as [Hin|Hnin].
    - apply in_split in Hin. destruct Hin as [l2 [l3 E]]. subst.
      exists x, [], l2, l3. reflexivity.
    - assert (~ NoDup l) by (intro Hn; apply H; constructor; assumption).
      destruct (IH H0) as [a [l1 [l2 [l3 E]]]]. subst.
      exists a, (x :: l1), l2, l3. reflexivity.
  Qed.

  Lemma rwalk_nodup : forall l, rwalk l -> NoDup l.
  Proof.
    intros l R. destruct (ListDec.NoDup_dec Z.eq_dec l) as [D|D]; [exact D|exfalso].
    destruct (not_NoDup_split l D) as [a [l1 [l2 [l3 E]]]]. subst l.
    assert (R1 : rwalk (a :: l2 ++ a :: l3)) by (apply (rwalk_suffix l1); [exact R|discriminate]).
    assert (R2 : rwalk ((a :: l2 ++ [a]) ++ l3)) by (simpl; rewrite <- app_assoc; exact R1).
    apply (acyclic a). apply (rwalk_path l2). apply (rwalk_prefix _ l3 R2). discriminate.
  Qed.

  Lemma rwalk_endpoints : forall l, rwalk l -> (2 <= length l)%nat ->
    forall x, In x l -> exists e, In e edges /\ In x [fst e; snd e].
  Proof.
    intros l R. induction R as [y|u v l He R IH]; intros L x Hx; [simpl in L; lia|].
    destruct Hx as [E|Hx].
    - exists (u, v). split; [exact He|right; left; exact E].
    - destruct Hx as [E|Hx].
      + exists (u, v). split; [exact He|left; exact E].
      + destruct l as [|w l]; [contradiction|]. apply IH; [simpl; lia|right; exact Hx].
  Qed.

  Lemma rwalk_nodes : forall l, rwalk l -> (2 <= length l)%nat -> incl l (graph_nodes edges).
  Proof.
    intros l R L x Hx. unfold graph_nodes. apply nodup_In. apply in_flat_map.
    exact (rwalk_endpoints l R L x Hx).
  Qed.

  Lemma walk_bound : forall v k, walk v k -> (k < length (graph_nodes edges))%nat \/ k = 0%nat.
  Proof.
    intros v k W. destruct k as [|k]; [right; reflexivity|left].
    destruct (walk_list v (S k) W) as [l [R L]].
    pose proof (NoDup_incl_length (rwalk_nodup _ R) (rwalk_nodes _ R ltac:(simpl; lia))).
    simpl in H. lia.
  Qed.

  (* After |nodes| passes every edge goes up. *)
  Lemma iter_goes_up : edges_go_up edges (iter (length (graph_nodes edges))) = true.
  Proof.
    apply edges_go_up_spec. intros u v He. set (N := length (graph_nodes edges)).
    destruct (iter_realized N u) as [R1 R2].
    assert (Wv : walk v (S (Z.to_nat (level (iter N) u)))) by (apply (walkS u v); assumption).
    destruct (walk_bound v _ Wv) as [B|B]; [|discriminate].
    pose proof (iter_progress N v _ Wv ltac:(lia)). lia.
  Qed.

  (* levels_by from iter j, with fuel passes left, succeeds if iter (j + fuel) goes up. *)
  Lemma levels_by_from : forall fuel j,
    edges_go_up edges (iter (j + fuel)) = true -> levels_by fuel edges (iter j) <> None.
  Proof.
    induction fuel as [|f IH]; intros j H; simpl.
    - rewrite Nat.add_0_r in H. rewrite H. discriminate.
    - destruct (edges_go_up edges (iter j)); [discriminate|].
      change (relax edges (iter j)) with (iter (S j)). apply IH.
      replace (S j + f)%nat with (j + S f)%nat by lia. exact H.
  Qed.

  Theorem levels_by_complete :
    levels_by (S (length (graph_nodes edges))) edges (ZM.empty Z) <> None.
  Proof.
    change (ZM.empty Z) with (iter 0). apply levels_by_from.
    simpl. (* iter (S N) goes up too: one more pass changes nothing that matters *)
    set (N := length (graph_nodes edges)).
    apply edges_go_up_spec. intros u v He.
    destruct (iter_realized (S N) u) as [R1 R2].
    assert (Wv : walk v (S (Z.to_nat (level (iter (S N)) u)))) by (apply (walkS u v); assumption).
    destruct (walk_bound v _ Wv) as [B|B]; [|discriminate].
    pose proof (iter_progress (S N) v _ Wv ltac:(lia)). simpl in H. lia.
  Qed.
End Complete.

(* The check succeeds exactly on acyclic graphs. *)
Theorem acyclic_iff : forall edges,
  levels_by (S (length (graph_nodes edges))) edges (ZM.empty Z) <> None <->
  forall x, ~ path edges x x.
Proof.
  intros edges. split.
  - intros H. destruct (levels_by _ _ _) as [lev|] eqn:E; [|contradiction].
    exact (no_cycle _ _ _ _ E).
  - intros A. exact (levels_by_complete edges A).
Qed.

Example acyclic_chain : levels_by (S (length (graph_nodes [(0, 1); (1, 2)]))) [(0, 1); (1, 2)]
                          (ZM.empty Z) <> None.
Proof. vm_compute. discriminate. Qed.
Example cyclic_pair : levels_by (S (length (graph_nodes [(0, 1); (1, 0)]))) [(0, 1); (1, 0)]
                        (ZM.empty Z) = None.
Proof. vm_compute. reflexivity. Qed.
