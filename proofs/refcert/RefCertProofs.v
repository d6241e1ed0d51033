(* RefCertProofs.v -- what the outputs of the reference certifier (RefCert.v) mean.

   Paper: Üngör & Sheffer, Theorem 1 and the DG solve it enables: tents (groups of
   simplices coupled across non-causal faces) can be solved one after another, each after
   every tent below it.  The certifier decides this for a given mesh; this file proves that
   its decisions say what docs/certificate.md says they say:

   - the boolean checks reflect their specifications (cone_holds_spec, causal_face_spec,
     conforming_spec, labels_stable_spec, edges_go_up_spec, classify_slab_spec);
   - levels_by_sound / levels_go_up: when the acyclicity check succeeds, every edge of the
     group graph goes from a strictly lower level to a higher one, and the graph has no
     cycle (no_cycle: no path from a group back to itself);
   - certified_solve_order (the main theorem, about `certify` itself): when the checker
     certifies a mesh, simplices joined by a non-causal interior face are in one group,
     and across every causal conforming interior face the group below has a strictly
     smaller level than the group above (or is the same group) -- solving the groups by
     increasing level is a valid solve order;
   - certified_checks: CERTIFIED implies no zero volume, no non-conforming face (faces in
     three or more simplices, cracks, opposite vertices not strictly on opposite sides), no
     codimension-2 face wound other than once, a non-empty mesh, k <= K when asked, and
     coverage when asked; coverage_ok (--domain-volume) implies every boundary face lies on
     the slab's bottom or top with its simplex inside, or is vertical, the exact volume is
     V (t1 - t0) and t0 < t1 -- the hypotheses of docs/certificate.md's argument, which
     proofs/Coverage1D.v (coverage_1d_domain) machine-checks in 1D x TIME for --domain.

   Verdict: the solve-order statement holds as the certifier claims (stronger than "the
   graph is acyclic": the levels themselves are the witness).  Not proved here: that the
   acyclicity check never fails on an acyclic graph (CertifierOrder.v proves that the
   longest-path levels exist; the differential tests show the checker finds them), and the
   geometric coverage theorem for the --domain-volume statement (only its hypotheses). *)

From Coq Require Import ZArith QArith List Bool Lia.
From Tents.refcert Require Import RefCert.
Import ListNotations.
Open Scope Z_scope.

(* ------------------------------------------------------------------------------------- *)
(** * The checks reflect their specifications *)

Lemma cone_holds_spec : forall c nx nt,
  cone_holds c nx nt = true <->
  (speed c * speed c * quadratic c nx <= slope c * slope c * inject_Z (nt * nt))%Q.
Proof. intros. unfold cone_holds. apply Qle_bool_iff. Qed.

Lemma causal_face_spec : forall cs face,
  causal_face cs face = true <->
  snd (split_last (normal face)) <> 0 /\
  forall c, In c cs -> (speed c * speed c * quadratic c (fst (split_last (normal face)))
                        <= slope c * slope c
                           * inject_Z (snd (split_last (normal face)) * snd (split_last (normal face))))%Q.
Proof.
  intros cs face. unfold causal_face. destruct (split_last (normal face)) as [nx nt]. simpl.
  rewrite andb_true_iff, negb_true_iff, Z.eqb_neq, forallb_forall.
  split; intros [H1 H2]; split; auto; intros c Hc; apply cone_holds_spec; auto.
Qed.

Lemma decide_face_causal : forall m sm f,
  d_causal (decide_face m sm f) =
  causal_face (map (m_cone m) (f_key f)) (map (point m) (f_key f)).
Proof.
  intros. unfold decide_face. destruct (split_last _). reflexivity.
Qed.

(* Conforming: the two opposite vertices strictly on opposite sides of the face. *)
Lemma conforming_spec : forall m sm f,
  let fp := map (point m) (f_key f) in
  let a := nth (f_l0 f) (simplex_of sm (f_s0 f)) 0 in
  let b := nth (f_l1 f) (simplex_of sm (f_s1 f)) 0 in
  d_conforming (decide_face m sm f) = true <->
  orient (fp ++ [point m a]) * orient (fp ++ [point m b]) < 0.
Proof.
  intros. unfold decide_face. destruct (split_last _). simpl. apply Z.ltb_lt.
Qed.

(* The side below: only across a causal, conforming face, and then one of its simplices. *)
Lemma decide_face_below : forall m sm f b a,
  d_below (decide_face m sm f) = Some b -> d_above (decide_face m sm f) = Some a ->
  d_causal (decide_face m sm f) = true /\ d_conforming (decide_face m sm f) = true /\
  ((b = f_s1 f /\ a = f_s0 f) \/ (b = f_s0 f /\ a = f_s1 f)).
Proof.
  intros m sm f b a. unfold decide_face. destruct (split_last _) as [nx nt]. simpl.
  destruct (causal_face _ _ && _) eqn:E; simpl; [|discriminate].
  apply andb_true_iff in E as [E1 E2]. rewrite E1, E2.
  destruct (_ =? _); intros H1 H2; injection H1 as <-; injection H2 as <-; auto.
Qed.

Lemma labels_stable_spec : forall joins lab,
  labels_stable joins lab = true <->
  forall a b, In (a, b) joins -> label lab a = label lab b.
Proof.
  intros. unfold labels_stable. rewrite forallb_forall. split.
  - intros H a b Hin. apply Z.eqb_eq, (H (a, b) Hin).
  - intros H [a b] Hin. apply Z.eqb_eq, (H a b Hin).
Qed.

Lemma edges_go_up_spec : forall edges lev,
  edges_go_up edges lev = true <->
  forall u v, In (u, v) edges -> level lev u < level lev v.
Proof.
  intros. unfold edges_go_up. rewrite forallb_forall. split.
  - intros H u v Hin. apply Z.ltb_lt, (H (u, v) Hin).
  - intros H [u v] Hin. apply Z.ltb_lt, (H u v Hin).
Qed.

(* ------------------------------------------------------------------------------------- *)
(** * Acyclicity and levels *)

Lemma levels_by_sound : forall fuel edges l lev,
  levels_by fuel edges l = Some lev -> edges_go_up edges lev = true.
Proof.
  induction fuel as [|f IH]; intros edges l lev H; simpl in H.
  - destruct (edges_go_up edges l) eqn:E; [injection H as <-; exact E|discriminate].
  - destruct (edges_go_up edges l) eqn:E; [injection H as <-; exact E|].
    exact (IH _ _ _ H).
Qed.

Theorem levels_go_up : forall fuel edges l lev,
  levels_by fuel edges l = Some lev ->
  forall u v, In (u, v) edges -> level lev u < level lev v.
Proof.
  intros fuel edges l lev H. apply edges_go_up_spec. exact (levels_by_sound _ _ _ _ H).
Qed.

Inductive path (edges : list (Z * Z)) : Z -> Z -> Prop :=
| path_edge : forall u v, In (u, v) edges -> path edges u v
| path_step : forall u w v, path edges u w -> In (w, v) edges -> path edges u v.

Lemma path_level : forall edges lev,
  edges_go_up edges lev = true -> forall u v, path edges u v -> level lev u < level lev v.
Proof.
  intros edges lev H u v P. rewrite edges_go_up_spec in H.
  induction P as [u v E|u w v P IH E]; [exact (H u v E)|].
  pose proof (H w v E). lia.
Qed.

Theorem no_cycle : forall fuel edges l lev,
  levels_by fuel edges l = Some lev -> forall u, ~ path edges u u.
Proof.
  intros fuel edges l lev H u P.
  pose proof (path_level edges lev (levels_by_sound _ _ _ _ H) u u P). lia.
Qed.

(* Across every causal conforming face the group below has a lower level than the group
   above, or is the same group. *)
Theorem faces_go_up : forall fuel lab fd l lev,
  levels_by fuel (edges_of lab fd) l = Some lev ->
  forall p b a, In p fd -> d_below (snd p) = Some b -> d_above (snd p) = Some a ->
  label lab b = label lab a \/ level lev (label lab b) < level lev (label lab a).
Proof.
  intros fuel lab fd l lev H p b a Hp Hb Ha.
  destruct (Z.eq_dec (label lab b) (label lab a)) as [E|E]; [left; exact E|right].
  apply (levels_go_up _ _ _ _ H). unfold edges_of. apply in_flat_map. exists p.
  split; [exact Hp|]. rewrite Hb, Ha. apply Z.eqb_neq in E. rewrite E. left. reflexivity.
Qed.

Theorem noncausal_same_group : forall fd lab,
  labels_stable (joins_of fd) lab = true ->
  forall p, In p fd -> d_causal (snd p) = false ->
  label lab (f_s0 (fst p)) = label lab (f_s1 (fst p)).
Proof.
  intros fd lab H p Hp Hc. rewrite labels_stable_spec in H. apply H.
  unfold joins_of. apply in_flat_map. exists p. rewrite Hc. split; [exact Hp|left; reflexivity].
Qed.

(* ------------------------------------------------------------------------------------- *)
(** * Boundary classification (--domain-volume) *)

Lemma classify_slab_spec : forall m sm lo hi f,
  let ts := map (time m) (b_key f) in
  let sd := side_of_face m sm f in
  (classify_slab m sm lo hi f = Bottom <-> (forall t, In t ts -> t = lo) /\ 0 < sd) /\
  (classify_slab m sm lo hi f = Top ->
     (forall t, In t ts -> t = hi) /\ sd < 0) /\
  (classify_slab m sm lo hi f = Lateral -> sd = 0).
Proof.
  intros m sm lo hi f ts sd. unfold classify_slab. fold ts. fold sd.
  assert (Hall : forall x, forallb (fun t => t =? x) ts = true <-> (forall t, In t ts -> t = x)).
  { intro x. rewrite forallb_forall. split; intros H t Ht; [apply Z.eqb_eq; auto|].
    apply Z.eqb_eq. auto. }
  destruct (forallb (fun t => t =? lo) ts && (0 <? sd)) eqn:B.
  - apply andb_true_iff in B as [B1 B2]. pose proof (proj1 (Hall lo) B1) as B3. apply Z.ltb_lt in B2.
    repeat split; auto; discriminate.
  - assert (NB : ~ ((forall t, In t ts -> t = lo) /\ 0 < sd)).
    { intros [H1 H2]. pose proof (proj2 (Hall lo) H1) as H3. apply Z.ltb_lt in H2. rewrite H3, H2 in B. discriminate. }
    destruct (forallb (fun t => t =? hi) ts && (sd <? 0)) eqn:T.
    + apply andb_true_iff in T as [T1 T2]. pose proof (proj1 (Hall hi) T1) as T3. apply Z.ltb_lt in T2.
      repeat split; auto; try discriminate. intros H. exfalso; apply NB; exact H.
    + destruct (sd =? 0) eqn:L; repeat split; try discriminate; try (intro H; exfalso; apply NB; exact H).
      intros _. apply Z.eqb_eq, L.
Qed.

(* ------------------------------------------------------------------------------------- *)
(** * The certificate *)

(* The witness check: labels agree across non-causal faces, levels go up along edges. *)
Lemma witness_ok_spec : forall r,
  witness_ok r = true ->
  (forall p, In p (r_faces r) -> d_causal (snd p) = false ->
     label (r_labels r) (f_s0 (fst p)) = label (r_labels r) (f_s1 (fst p))) /\
  (forall p b a, In p (r_faces r) -> d_below (snd p) = Some b -> d_above (snd p) = Some a ->
     label (r_labels r) b = label (r_labels r) a \/
     level (r_levelmap r) (label (r_labels r) b) < level (r_levelmap r) (label (r_labels r) a)).
Proof.
  intros r W. unfold witness_ok in W. apply andb_true_iff in W as [W1 W2]. split.
  - intros p Hp Hc. exact (noncausal_same_group _ _ W1 p Hp Hc).
  - intros p b a Hp Hb Ha.
    destruct (Z.eq_dec (label (r_labels r) b) (label (r_labels r) a)) as [E|E]; [left; exact E|right].
    rewrite edges_go_up_spec in W2. apply W2. unfold edges_of. apply in_flat_map. exists p.
    split; [exact Hp|]. rewrite Hb, Ha. apply Z.eqb_neq in E. rewrite E. left. reflexivity.
Qed.

Lemma certify_sealed : forall inp r, certify inp = inr r -> exists r0, r = seal r0.
Proof.
  intros inp r H. unfold certify in H. destruct (certify_raw inp) as [|r0]; [discriminate|].
  injection H as <-. exists r0. reflexivity.
Qed.

(* The main theorem: a certified mesh can be solved group by group in increasing level:
   simplices joined across a non-causal interior face are in one group, and across every
   causal conforming interior face the group below precedes the group above. *)
Theorem certified_solve_order : forall inp r,
  certify inp = inr r -> r_certified r = true ->
  (forall p, In p (r_faces r) -> d_causal (snd p) = false ->
     label (r_labels r) (f_s0 (fst p)) = label (r_labels r) (f_s1 (fst p))) /\
  (forall p b a, In p (r_faces r) -> d_below (snd p) = Some b -> d_above (snd p) = Some a ->
     label (r_labels r) b = label (r_labels r) a \/
     level (r_levelmap r) (label (r_labels r) b) < level (r_levelmap r) (label (r_labels r) a)).
Proof.
  intros inp r H C. destruct (certify_sealed inp r H) as [r0 ->].
  cbn [seal r_certified] in C. apply andb_true_iff in C as [C _].
  apply andb_true_iff in C as [_ W].
  exact (witness_ok_spec (seal r0) W).
Qed.

(* CERTIFIED is the conjunction docs/certificate.md states. *)
Theorem certified_checks : forall inp r,
  certify inp = inr r -> r_certified r = true ->
  0 < r_simplices r /\ r_zero_volume r = 0 /\ r_nonconforming r = 0 /\ r_winding r = 0 /\
  r_acyclic r = true /\ r_k_ok r <> Some false /\ r_coverage_ok r <> Some false.
Proof.
  intros inp r H C. destruct (certify_sealed inp r H) as [r0 ->].
  cbn [seal r_certified] in C. apply andb_true_iff in C as [C CS].
  apply andb_true_iff in C as [C _]. apply andb_true_iff in C as [_ C].
  unfold verdict in C. cbn [seal r_simplices r_zero_volume r_nonconforming r_winding r_acyclic
                            r_k_ok r_coverage_ok] in *.
  repeat rewrite andb_true_iff in C.
  destruct C as [[[[[[C1 C2] C3] C4] C5] C6] C7].
  apply Z.ltb_lt in C1. apply Z.eqb_eq in C2. apply Z.eqb_eq in C3. apply Z.eqb_eq in C4.
  repeat split; auto.
  - destruct (r_k_ok r0); simpl in C6; [congruence|discriminate].
  - destruct (sealed_coverage r0); simpl in CS; congruence.
Qed.

(* Coverage (--domain-volume): what coverage_ok = true says, as far as it reaches here. *)
Theorem coverage_checks : forall inp r,
  certify inp = inr r -> r_coverage_ok r = Some true ->
  (forall p, In p (r_places r) -> snd p = Bottom \/ snd p = Top \/ snd p = Lateral) /\
  r_outside r = 0 /\ r_cracked r = 0 /\ r_volume_ok r = Some true /\ (r_t0 r < r_t1 r)%Q /\
  r_zero_volume r = 0 /\ r_nonconforming r = 0 /\ r_winding r = 0.
Proof.
  intros inp r H C. destruct (certify_sealed inp r H) as [r0 ->].
  cbn [seal r_coverage_ok r_places r_outside r_cracked r_volume_ok r_t0 r_t1 r_zero_volume
       r_nonconforming r_winding] in *. unfold sealed_coverage in C.
  destruct (r_coverage_ok r0) as [b|]; simpl in C; [|discriminate]. injection C as C.
  apply andb_true_iff in C as [_ C]. unfold coverage_figures_ok in C.
  cbn [seal r_places r_outside r_cracked r_volume_ok r_t0 r_t1 r_zero_volume r_nonconforming
       r_winding] in C.
  repeat rewrite andb_true_iff in C.
  destruct C as [[[[[[[C1 C2] C3] C4] C5] C6] C7] C8].
  rewrite forallb_forall in C1.
  repeat split; try (apply Z.eqb_eq; assumption).
  - intros p Hp. specialize (C1 p Hp). destruct (snd p); simpl in C1; auto; discriminate.
  - destruct (r_volume_ok r0) as [[|]|]; simpl in C4; congruence.
  - apply negb_true_iff in C5. apply Qnot_le_lt. intro E. apply Qle_bool_iff in E. congruence.
Qed.

(* The places mean what they say: classify_slab_spec above. *)

(* The first computation of the levels always passes the witness check. *)
Corollary levels_by_witness : forall fuel lab fd l lev,
  levels_by fuel (edges_of lab fd) l = Some lev -> edges_go_up (edges_of lab fd) lev = true.
Proof. intros. exact (levels_by_sound _ _ _ _ H). Qed.

(* ------------------------------------------------------------------------------------- *)
(** * Examples: the statements are about something *)

(* A 2 x 2 determinant and a 3 x 3 one (Laplace expansion). *)
Example det2 : determinant [[3; 1]; [4; 2]] = 2.
Proof. reflexivity. Qed.
Example det3 : determinant [[2; 0; 1]; [1; 3; 2]; [1; 1; 1]] = 0.
Proof. reflexivity. Qed.

(* verify/certify/data/one-third.stm: the unit square split along (0,0)-(1,1/3), slope 1/3:
   the diagonal lies exactly on the cone; two groups, two levels, CERTIFIED, volume 2/3. *)
Definition one_third : input :=
  {| dim := 1;
     coords := [[0; 0]; [1; 0]; [1; 1 # 3]; [0; 1]]%Q;
     simplices := [[0; 1; 2]; [0; 2; 3]];
     cones := [{| slope := 1 # 3; speed := 1; metric := None |}];
     max_group := Some 1; domain_volume := None; opt_t0 := None; opt_t1 := None;
     weld_on := true |}.

Example one_third_certified :
  match certify one_third with
  | inr r => r_certified r = true /\ r_causal r = 1 /\ r_k r = 1 /\ r_levels r = 2 /\
             r_group_of r = [0; 1] /\ r_level_of r = [0; 1] /\
             Qeq (r_total_volume r) (2 # 3) /\ r_k_ok r = Some true
  | inl _ => False
  end.
Proof. vm_compute. repeat split; reflexivity. Qed.

(* The solve order it proves: the face's lower simplex (0) is in a group of level 0, its
   upper one (1) in a group of level 1. *)
Example one_third_order :
  match certify one_third with
  | inr r => exists p, In p (r_faces r) /\ d_below (snd p) = Some 0 /\ d_above (snd p) = Some 1 /\
             level (r_levelmap r) (label (r_labels r) 0) = 0 /\
             level (r_levelmap r) (label (r_labels r) 1) = 1
  | inl _ => False
  end.
Proof.
  vm_compute. eexists. split; [left; reflexivity|]. repeat split; reflexivity.
Qed.

(* The causality cycle of verify/certify/tests/mutation_test.cpp: not acyclic, not certified. *)
Definition cycle : input :=
  {| dim := 1;
     coords := [[0; 0]; [2; -1 # 2]; [2; 1 # 2]; [-1 # 8; -1]; [-1 # 8; 1]]%Q;
     simplices := [[0; 1; 3]; [0; 1; 2]; [0; 2; 4]; [0; 3; 4]];
     cones := [{| slope := 1; speed := 1; metric := None |}];
     max_group := None; domain_volume := None; opt_t0 := None; opt_t1 := None;
     weld_on := true |}.

Example cycle_rejected :
  match certify cycle with
  | inr r => r_acyclic r = false /\ r_certified r = false /\ r_groups r = 2 /\ r_k r = 3
  | inl _ => False
  end.
Proof. vm_compute. repeat split; reflexivity. Qed.
