(* CoverageLine.v -- the degree argument of the certificate's coverage theorem,
   on one vertical line.

   What it stands for.  docs/certificate.md, "Coverage with --domain", Theorem:
   "If these hold [volumes, conformity, no cracks, winding; every boundary face
   on the bottom, the top or the lateral boundary with its simplex on the
   region's side; every domain component has a bottom face; the exact total
   volume equals the volume of R], the simplices of M have pairwise disjoint
   interiors and their union is R."  Its argument: the depth d(p) (number of
   simplices whose interior contains p) changes across a face by (#simplices
   on the far side - #on the near side); an interior face contributes
   +1 - 1 = 0 (conformity), a boundary face lies on the bottom / top of R;
   so d is constant inside R, 0 outside, >= 1 (a bottom face), and the
   volume forces d = 1.  (The certifier's code: verify/certify/src/coverage.cpp,
   CoverageCheck::against_domain, classify, compare_volumes.)

   This file is that argument on one vertical line {x} x R of a
   (1+1)-dimensional space-time mesh, at an abscissa x that is not a vertex
   abscissa.  Every triangle whose projection contains x in its interior
   meets the line in a segment [lo, hi], lo < hi (a non-degenerate triangle);
   its bottom end lies on the edge below it, its top end on the edge above.
   On the line:

     tau0 = b    the bottom front at x,  tau1 = c  the top front at x, b <> c;
     n_start S e  number of segments whose bottom end is at e,
     n_end S e    number of segments whose top end is at e,
     depth S t    number of segments with lo < t < hi (d on the line).

   [line_faces S b c nb nt], the face conditions read on the line:
     - every segment has lo < hi                        (check 1, volumes);
     - n_start e = n_end e for every e other than b, c  (check 2, conformity:
       every edge crossing the line off the fronts is interior, in two
       triangles on opposite sides: the top of the one below it and the
       bottom of the one above it; lateral faces lie over the domain's ends
       and do not cross the line);
     - n_start b = n_end b + nb: at b, besides interior edges, nb bottom
       faces, each the bottom of its triangle (the triangle lies above it);
     - n_end c = n_start c + nt: at c, nt top faces, each the top of its
       triangle (the boundary check: "its simplex lies on the region's side").
   In the certifier nb counts the bottom faces crossing the line; no two
   bottom faces over one domain simplex can coexist (they would share their
   vertices -- one face in two simplices on one side, check 2 -- or, not
   welded, overlap in one line, check 3), so nb <= 1 there (see
   Coverage1D.v); here nb is any natural number.

   Statements (all proved, no axioms beyond the standard reals):
     [balance_test]: for every g : R -> R,
        sum_i (g hi_i - g lo_i) = nt g(c) - nb g(b)   (the "divergence" form);
     [bottoms_eq_tops]: nb = nt;
     [depth_inside]: for b < t < c, t not an endpoint, depth t = nb;
     [depth_below], [depth_above]: depth t = 0 for t < b or t > c (t not an
        endpoint; for [depth_above], t > c);
     [length_sum]: sum_i (hi_i - lo_i) = nb (c - b)   (the volume on the line);
     [line_single_cover] (the coverage theorem on the line): if
        sum_i (hi_i - lo_i) = c - b (the volume condition on the line) and
        b < c, then nb = 1 and depth t = 1 at every t in (b, c) that is not an
        endpoint; [line_depth_ge_1]: nb >= 1 (a bottom face crosses the line)
        iff sum_i (hi_i - lo_i) >= c - b;
     [segments_in_slab]: every segment lies in [b, c] (no simplex outside R);
     [segments_disjoint]: if nb <= 1, two segments of the list (at distinct
        positions) have disjoint interiors;
     [segments_cover]: if nb >= 1 every t in [b, c] lies in a closed segment.
   So with the volume condition on the line the segments tile [b, c] exactly
   once.

   Verdict: the certificate's argument holds on the line, as stated; it is
   stronger in one point: on a line, the volume condition alone (without a
   bottom face on that line) forces nb = 1; and with nb <= 1 (cracks) the
   depth is <= 1 without any volume condition.  The step from lines to the
   plane (integrating over x) is in Coverage1D.v.  Modelling: the line is
   generic (not a vertex abscissa); the segments are given, not computed from
   triangles (Coverage1D.v computes them from affine edges). *)

Require Import Reals Lra Psatz Lia List Arith Bool.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Booleans, counts and sums over the reals *)

Definition Rltb (x y : R) : bool := if Rlt_dec x y then true else false.
Definition Reqb (x y : R) : bool := if Req_EM_T x y then true else false.

Lemma Rltb_spec : forall x y, Rltb x y = true <-> x < y.
Proof. intros. unfold Rltb. destruct (Rlt_dec x y); split; intro; auto; discriminate || contradiction. Qed.

Lemma Reqb_spec : forall x y, Reqb x y = true <-> x = y.
Proof. intros. unfold Reqb. destruct (Req_EM_T x y); split; intro; auto; discriminate || contradiction. Qed.

Definition ind (b : bool) : R := if b then 1 else 0.

Fixpoint sumR (l : list R) : R := match l with [] => 0 | a :: l => a + sumR l end.

Lemma sumR_ext : forall {A} (f g : A -> R) l, (forall a, In a l -> f a = g a) ->
  sumR (map f l) = sumR (map g l).
Proof.
  intros A f g l H. induction l as [|a l IH]; simpl; [reflexivity|].
  rewrite (H a (or_introl eq_refl)), IH; [reflexivity|]. intros; apply H; right; assumption.
Qed.

Lemma sumR_plus : forall {A} (f g : A -> R) l,
  sumR (map (fun a => f a + g a) l) = sumR (map f l) + sumR (map g l).
Proof. intros A f g l. induction l; simpl; lra. Qed.

Lemma sumR_minus : forall {A} (f g : A -> R) l,
  sumR (map (fun a => f a - g a) l) = sumR (map f l) - sumR (map g l).
Proof. intros A f g l. induction l; simpl; lra. Qed.

Lemma sumR_scale : forall {A} (k : R) (f : A -> R) l,
  sumR (map (fun a => k * f a) l) = k * sumR (map f l).
Proof. intros A k f l. induction l; simpl; lra. Qed.

Lemma sumR_zero : forall {A} (f : A -> R) l, (forall a, In a l -> f a = 0) -> sumR (map f l) = 0.
Proof.
  intros A f l H. induction l as [|a l IH]; simpl; [reflexivity|].
  rewrite (H a (or_introl eq_refl)), IH; [lra|]. intros; apply H; right; assumption.
Qed.

Lemma sumR_nonneg : forall {A} (f : A -> R) l, (forall a, In a l -> 0 <= f a) -> 0 <= sumR (map f l).
Proof.
  intros A f l H. induction l as [|a l IH]; simpl; [lra|].
  pose proof (H a (or_introl eq_refl)). assert (0 <= sumR (map f l)) by (apply IH; intros; apply H; right; assumption). lra.
Qed.

(** A sum of non-negative terms is zero only if every term is. *)
Lemma sumR_nonneg_zero : forall {A} (f : A -> R) l, (forall a, In a l -> 0 <= f a) ->
  sumR (map f l) = 0 -> forall a, In a l -> f a = 0.
Proof.
  intros A f l H. induction l as [|a0 l IH]; simpl; intros E a Ha; [contradiction|].
  pose proof (H a0 (or_introl eq_refl)).
  assert (0 <= sumR (map f l)) by (apply sumR_nonneg; intros; apply H; right; assumption).
  destruct Ha as [<-|Ha]; [lra|]. apply IH; [intros; apply H; right; assumption|lra|assumption].
Qed.

(** The number of occurrences of e in l. *)
Definition cnt (e : R) (l : list R) : nat := length (filter (fun y => Reqb y e) l).

Lemma cnt_cons : forall e y l, cnt e (y :: l) = ((if Reqb y e then 1 else 0) + cnt e l)%nat.
Proof. intros. unfold cnt. simpl. destruct (Reqb y e); reflexivity. Qed.

Lemma cnt_not_In : forall e l, ~ In e l -> cnt e l = 0%nat.
Proof.
  intros e l H. induction l as [|y l IH]; [reflexivity|]. rewrite cnt_cons.
  destruct (Reqb y e) eqn:E.
  - apply Reqb_spec in E. subst. exfalso. apply H. left. reflexivity.
  - simpl. apply IH. intro. apply H. right. assumption.
Qed.

(** A sum over a NoDup list of a term that is non-zero only at y. *)
Lemma sumR_single : forall (g : R -> R) y E, NoDup E -> In y E ->
  sumR (map (fun e => g e * ind (Reqb y e)) E) = g y.
Proof.
  intros g y E ND. induction ND as [|a E Ha ND IH]; simpl; intro Hy; [contradiction|].
  destruct Hy as [Ea|Hy].
  - subst a. unfold ind at 1. replace (Reqb y y) with true by (symmetry; apply Reqb_spec; reflexivity).
    rewrite sumR_zero; [lra|]. intros e He. unfold ind. destruct (Reqb y e) eqn:E'; [|lra].
    apply Reqb_spec in E'. subst. contradiction.
  - rewrite IH by assumption. unfold ind at 1. destruct (Reqb y a) eqn:E'; [|lra].
    apply Reqb_spec in E'. subst. contradiction.
Qed.

(** Grouping a sum over a list by value: sum_{y in l} g y = sum_{e in E} g e * cnt e l,
    for a NoDup list E of values that contains every element of l. *)
Lemma sum_group : forall (g : R -> R) (l E : list R), NoDup E -> incl l E ->
  sumR (map g l) = sumR (map (fun e => g e * INR (cnt e l)) E).
Proof.
  intros g l E ND. induction l as [|y l IH]; intro Hincl; simpl.
  - symmetry. apply sumR_zero. intros. unfold cnt. simpl. lra.
  - rewrite IH by (intros z Hz; apply Hincl; right; exact Hz).
    rewrite <- (sumR_single g y E ND (Hincl y (or_introl eq_refl))).
    rewrite <- sumR_plus. apply sumR_ext. intros e _. rewrite cnt_cons, plus_INR.
    unfold ind. destruct (Reqb y e); simpl; lra.
Qed.

(** A sum over a NoDup list of a term that vanishes off b and c. *)
Lemma sum_two_points : forall (h : R -> R) b c E, NoDup E -> b <> c ->
  (forall e, In e E -> e <> b -> e <> c -> h e = 0) ->
  sumR (map h E) = (if in_dec Req_EM_T b E then h b else 0) + (if in_dec Req_EM_T c E then h c else 0).
Proof.
  intros h b c E ND Hbc. induction ND as [|a E Ha ND IH]; intro H0.
  - simpl. lra.
  - assert (IH' : sumR (map h E) = (if in_dec Req_EM_T b E then h b else 0) +
                                   (if in_dec Req_EM_T c E then h c else 0))
      by (apply IH; intros; apply H0; [right|..]; assumption).
    cbn [map sumR]. rewrite IH'.
    assert (Hcase : a = b \/ a = c \/ h a = 0).
    { destruct (Req_EM_T a b) as [Eb|Eb]; [left; exact Eb|].
      destruct (Req_EM_T a c) as [Ec|Ec]; [right; left; exact Ec|].
      right; right; apply H0; [left; reflexivity|assumption|assumption]. }
    repeat match goal with |- context [in_dec Req_EM_T ?x ?l] =>
      destruct (in_dec Req_EM_T x l) end; simpl in *;
      destruct Hcase as [Hc|[Hc|Hc]]; try subst a;
      clear IH H0; try lra; try (exfalso; tauto);
      repeat match goal with H : _ \/ _ |- _ => destruct H end; subst; try lra; try (exfalso; tauto); try congruence.
Qed.

(* ------------------------------------------------------------------ *)
(** * Segments on a vertical line *)

Definition segment := (R * R)%type.
Definition lo (s : segment) : R := fst s.
Definition hi (s : segment) : R := snd s.
Definition len (s : segment) : R := hi s - lo s.

(** lo < t < hi *)
Definition inside (t : R) (s : segment) : bool := Rltb (lo s) t && Rltb t (hi s).

(** d(t): the number of segments whose interior contains t. *)
Definition depth (S : list segment) (t : R) : nat := length (filter (inside t) S).

Definition n_start (S : list segment) (e : R) : nat := cnt e (map lo S).
Definition n_end (S : list segment) (e : R) : nat := cnt e (map hi S).

Definition endpoint (S : list segment) (t : R) : Prop := In t (map lo S) \/ In t (map hi S).

(** The face conditions of the certificate, read on the line (see the header). *)
Definition line_faces (S : list segment) (b c : R) (nb nt : nat) : Prop :=
  (forall s, In s S -> lo s < hi s) /\
  (forall e, e <> b -> e <> c -> n_start S e = n_end S e) /\
  n_start S b = (n_end S b + nb)%nat /\
  n_end S c = (n_start S c + nt)%nat.

(** The depth as a sum, at a point that is not an endpoint:
    [lo < t < hi] = [lo < t] - [hi < t] when lo < hi and t <> hi. *)
Lemma depth_sum : forall S t, (forall s, In s S -> lo s < hi s) -> ~ endpoint S t ->
  INR (depth S t) = sumR (map (fun s => ind (Rltb (lo s) t) - ind (Rltb (hi s) t)) S).
Proof.
  intros S t. unfold depth. induction S as [|s l IH]; intros Hpos Ht; [simpl; lra|].
  assert (Hl : forall s, In s l -> lo s < hi s) by (intros; apply Hpos; right; assumption).
  assert (Ht' : ~ endpoint l t) by (intros [H|H]; apply Ht; [left|right]; right; exact H).
  specialize (IH Hl Ht').
  pose proof (Hpos s (or_introl eq_refl)) as Hs.
  assert (t <> lo s) by (intro; apply Ht; left; left; auto).
  assert (t <> hi s) by (intro; apply Ht; right; left; auto).
  cbn [filter map sumR].
  destruct (inside t s) eqn:Ei; cbn [length]; [rewrite S_INR|]; rewrite IH;
    unfold inside, ind, Rltb in *;
    destruct (Rlt_dec (lo s) t); destruct (Rlt_dec t (hi s)); destruct (Rlt_dec (hi s) t);
    simpl in Ei; try discriminate; lra.
Qed.

Section Line.
  Variable S : list segment.
  Variables b c : R.
  Variables nb nt : nat.
  Hypothesis Hfaces : line_faces S b c nb nt.
  Hypothesis Hbc : b <> c.

  Let E := nodup Req_EM_T (map lo S ++ map hi S).

  Let E_nodup : NoDup E.
  Proof. apply NoDup_nodup. Qed.

  Let incl_lo : incl (map lo S) E.
  Proof. intros y Hy. apply nodup_In. apply in_or_app. left. exact Hy. Qed.

  Let incl_hi : incl (map hi S) E.
  Proof. intros y Hy. apply nodup_In. apply in_or_app. right. exact Hy. Qed.

  (** The divergence form of the face conditions: for every test function g,
      sum_i (g(hi_i) - g(lo_i)) = nt g(c) - nb g(b). *)
  Theorem balance_test : forall g : R -> R,
    sumR (map (fun s => g (hi s) - g (lo s)) S) = INR nt * g c - INR nb * g b.
  Proof.
    intro g. destruct Hfaces as [_ [Hmid [Hb Hc]]].
    rewrite sumR_minus.
    replace (map (fun s => g (hi s)) S) with (map g (map hi S)) by (rewrite map_map; reflexivity).
    replace (map (fun s => g (lo s)) S) with (map g (map lo S)) by (rewrite map_map; reflexivity).
    rewrite (sum_group g (map hi S) E E_nodup incl_hi), (sum_group g (map lo S) E E_nodup incl_lo).
    rewrite <- sumR_minus.
    set (h := fun e => g e * INR (cnt e (map hi S)) - g e * INR (cnt e (map lo S))).
    assert (Hhb : h b = - INR nb * g b).
    { unfold h. fold (n_end S b) (n_start S b). rewrite Hb, plus_INR. lra. }
    assert (Hhc : h c = INR nt * g c).
    { unfold h. fold (n_end S c) (n_start S c). rewrite Hc, plus_INR. lra. }
    rewrite (sum_two_points h b c E E_nodup Hbc).
    2: { intros e _ Eb Ec. unfold h. fold (n_end S e) (n_start S e). rewrite (Hmid e Eb Ec). lra. }
    destruct (in_dec Req_EM_T b E) as [Ib|Ib]; destruct (in_dec Req_EM_T c E) as [Ic|Ic].
    - rewrite Hhb, Hhc. lra.
    - assert (nt = 0%nat).
      { assert (n_end S c = 0%nat) by (apply cnt_not_In; intro; apply Ic, incl_hi; assumption). lia. }
      subst nt. rewrite Hhb. simpl. lra.
    - assert (nb = 0%nat).
      { assert (n_start S b = 0%nat) by (apply cnt_not_In; intro; apply Ib, incl_lo; assumption). lia. }
      subst nb. rewrite Hhc. simpl. lra.
    - assert (nt = 0%nat).
      { assert (n_end S c = 0%nat) by (apply cnt_not_In; intro; apply Ic, incl_hi; assumption). lia. }
      assert (nb = 0%nat).
      { assert (n_start S b = 0%nat) by (apply cnt_not_In; intro; apply Ib, incl_lo; assumption). lia. }
      subst. simpl. lra.
  Qed.

  (** As many top faces as bottom faces cross the line. *)
  Theorem bottoms_eq_tops : nb = nt.
  Proof.
    pose proof (balance_test (fun _ => 1)) as H.
    rewrite sumR_zero in H by (intros; lra). apply INR_eq. lra.
  Qed.

  (** The total length of the segments (the volume, on the line). *)
  Theorem length_sum : sumR (map len S) = INR nb * (c - b).
  Proof.
    pose proof (balance_test (fun y => y)) as H. unfold len.
    rewrite H, <- bottoms_eq_tops. ring.
  Qed.

  (** The depth at a point t that is not an endpoint:
      d(t) = nb [b < t] - nt [c < t]. *)
  Lemma depth_formula : forall t, ~ endpoint S t ->
    INR (depth S t) = INR nb * ind (Rltb b t) - INR nt * ind (Rltb c t).
  Proof.
    intros t Ht. destruct Hfaces as [Hpos _].
    rewrite (depth_sum S t Hpos Ht).
    pose proof (balance_test (fun y => - ind (Rltb y t))) as H.
    replace (sumR (map (fun s => ind (Rltb (lo s) t) - ind (Rltb (hi s) t)) S))
      with (sumR (map (fun s => - ind (Rltb (hi s) t) - - ind (Rltb (lo s) t)) S))
      by (apply sumR_ext; intros; ring).
    rewrite H. ring.
  Qed.

  Lemma ind_true : forall x y, x < y -> ind (Rltb x y) = 1.
  Proof. intros x y H. unfold ind, Rltb. destruct (Rlt_dec x y); [reflexivity|contradiction]. Qed.

  Lemma ind_false : forall x y, ~ x < y -> ind (Rltb x y) = 0.
  Proof. intros x y H. unfold ind, Rltb. destruct (Rlt_dec x y); [contradiction|reflexivity]. Qed.

  (** Inside the slab on the line, the depth is the number of bottom faces. *)
  Theorem depth_inside : forall t, b < t < c -> ~ endpoint S t -> depth S t = nb.
  Proof.
    intros t [H1 H2] Ht. apply INR_eq. rewrite depth_formula by exact Ht.
    rewrite ind_true by exact H1. rewrite ind_false by lra. ring.
  Qed.

  (** Below the bottom front no segment. *)
  Theorem depth_below : b < c -> forall t, t < b -> ~ endpoint S t -> depth S t = 0%nat.
  Proof.
    intros Hlt t H Ht. apply INR_eq. rewrite depth_formula by exact Ht.
    rewrite !ind_false by lra. simpl. ring.
  Qed.

  (** Above the top front no segment. *)
  Theorem depth_above : b < c -> forall t, c < t -> ~ endpoint S t -> depth S t = 0%nat.
  Proof.
    intros Hlt t H Ht. apply INR_eq. rewrite depth_formula by exact Ht.
    rewrite !ind_true by lra. rewrite <- bottoms_eq_tops. simpl. ring.
  Qed.

  (** The coverage theorem on the line: with the volume condition on the line
      (total length = c - b), exactly one bottom face crosses it and every
      point of (b, c) off the endpoints lies in exactly one segment. *)
  Theorem line_single_cover : b < c -> sumR (map len S) = c - b ->
    nb = 1%nat /\ forall t, b < t < c -> ~ endpoint S t -> depth S t = 1%nat.
  Proof.
    intros Hlt Hvol. rewrite length_sum in Hvol.
    assert (Hnb : nb = 1%nat).
    { apply INR_eq. simpl. apply (Rmult_eq_reg_r (c - b)); lra. }
    split; [exact Hnb|]. intros t Hin Ht. rewrite depth_inside by assumption. exact Hnb.
  Qed.

  (** A bottom face crosses the line iff the total length is at least c - b. *)
  Theorem line_depth_ge_1 : b < c -> ((1 <= nb)%nat <-> c - b <= sumR (map len S)).
  Proof.
    intro Hlt. rewrite length_sum. split; intro H.
    - apply le_INR in H. simpl in H. nra.
    - destruct nb as [|k]; [simpl in H; lra|lia].
  Qed.
End Line.

(* ------------------------------------------------------------------ *)
(** * Consequences for the segments themselves *)

(** An open interval contains a point off any finite list. *)
Lemma avoid_finite : forall (L : list R) u v, u < v -> exists t, u < t < v /\ ~ In t L.
Proof.
  induction L as [|y L IH]; intros u v Huv.
  - exists ((u + v) / 2). split; [lra|intro H; exact H].
  - destruct (Rlt_dec u y) as [H1|H1]; [destruct (Rlt_dec y v) as [H2|H2]|].
    + destruct (IH u y H1) as [t [Ht Hn]]. exists t. split; [lra|].
      intros [E|E]; [lra|contradiction].
    + destruct (IH u v Huv) as [t [Ht Hn]]. exists t. split; [exact Ht|].
      intros [E|E]; [subst; lra|contradiction].
    + destruct (IH u v Huv) as [t [Ht Hn]]. exists t. split; [exact Ht|].
      intros [E|E]; [subst; lra|contradiction].
Qed.

Lemma endpoint_In : forall S t, endpoint S t <-> In t (map lo S ++ map hi S).
Proof. intros. unfold endpoint. rewrite in_app_iff. tauto. Qed.

Lemma depth_ge_1 : forall S t s, In s S -> lo s < t < hi s -> (1 <= depth S t)%nat.
Proof.
  intros S t s Hs [H1 H2]. unfold depth.
  assert (Hf : In s (filter (inside t) S)).
  { apply filter_In. split; [exact Hs|]. unfold inside. rewrite andb_true_iff, !Rltb_spec. lra. }
  destruct (filter (inside t) S); [contradiction|simpl; lia].
Qed.

Lemma depth_pos_segment : forall S t, (1 <= depth S t)%nat ->
  exists s, In s S /\ lo s < t < hi s.
Proof.
  intros S t H. unfold depth in H.
  destruct (filter (inside t) S) as [|s l] eqn:E; [simpl in H; lia|].
  assert (Hs : In s (filter (inside t) S)) by (rewrite E; left; reflexivity).
  apply filter_In in Hs. destruct Hs as [Hs Hi]. unfold inside in Hi.
  rewrite andb_true_iff, !Rltb_spec in Hi. exists s. split; [exact Hs|lra].
Qed.

(** Around a point t that no closed segment contains there is an open gap
    (u', v') containing no segment's interior, with u' <= t <= v'. *)
Lemma gap_around : forall (L : list segment) t u v, u <= t <= v -> u < v ->
  (forall s, In s L -> t < lo s \/ hi s < t) ->
  exists u' v', u <= u' <= t /\ t <= v' <= v /\ u' < v' /\
    forall s, In s L -> v' <= lo s \/ hi s <= u'.
Proof.
  induction L as [|s l IH]; intros t u v Ht Huv Hout.
  - exists u, v. repeat split; try lra. intros s [].
  - destruct (IH t u v Ht Huv) as [u' [v' [H1 [H2 [H3 H4]]]]]; [intros; apply Hout; right; assumption|].
    destruct (Hout s (or_introl eq_refl)) as [Hs|Hs].
    + exists u', (Rmin v' (lo s)). unfold Rmin. destruct (Rle_dec v' (lo s)).
      * repeat split; try lra. intros s0 [<-|Hs0]; [lra|apply H4; exact Hs0].
      * repeat split; try lra. intros s0 [<-|Hs0]; [lra|]. destruct (H4 s0 Hs0); lra.
    + exists (Rmax u' (hi s)), v'. unfold Rmax. destruct (Rle_dec u' (hi s)).
      * repeat split; try lra. intros s0 [<-|Hs0]; [lra|]. destruct (H4 s0 Hs0); lra.
      * repeat split; try lra. intros s0 [<-|Hs0]; [lra|apply H4; exact Hs0].
Qed.

Section Consequences.
  Variable S : list segment.
  Variables b c : R.
  Variables nb nt : nat.
  Hypothesis Hfaces : line_faces S b c nb nt.
  Hypothesis Hlt : b < c.

  Let Hbc : b <> c. Proof. lra. Qed.

  (** No segment leaves the slab [b, c] (no simplex outside the region). *)
  Theorem segments_in_slab : forall s, In s S -> b <= lo s /\ hi s <= c.
  Proof.
    intros s Hs. pose proof (proj1 Hfaces s Hs) as Hpos. split.
    - destruct (Rle_dec b (lo s)) as [H|H]; [exact H|exfalso].
      destruct (avoid_finite (map lo S ++ map hi S) (lo s) (Rmin (hi s) b)) as [t [Ht Hn]].
      { unfold Rmin. destruct (Rle_dec (hi s) b); lra. }
      rewrite <- endpoint_In in Hn.
      assert (t < hi s /\ t < b) by (unfold Rmin in Ht; destruct (Rle_dec (hi s) b); lra).
      pose proof (depth_below S b c nb nt Hfaces Hbc Hlt t ltac:(lra) Hn).
      pose proof (depth_ge_1 S t s Hs ltac:(lra)). lia.
    - destruct (Rle_dec (hi s) c) as [H|H]; [exact H|exfalso].
      destruct (avoid_finite (map lo S ++ map hi S) (Rmax (lo s) c) (hi s)) as [t [Ht Hn]].
      { unfold Rmax. destruct (Rle_dec (lo s) c); lra. }
      rewrite <- endpoint_In in Hn.
      assert (lo s < t /\ c < t) by (unfold Rmax in Ht; destruct (Rle_dec (lo s) c); lra).
      pose proof (depth_above S b c nb nt Hfaces Hbc Hlt t ltac:(lra) Hn).
      pose proof (depth_ge_1 S t s Hs ltac:(lra)). lia.
  Qed.

  (** With at most one bottom face on the line, two segments at distinct
      positions of the list have disjoint interiors (no overlap). *)
  Theorem segments_disjoint : (nb <= 1)%nat ->
    forall S1 S2 S3 s1 s2, S = S1 ++ s1 :: S2 ++ s2 :: S3 ->
    forall t, ~ (lo s1 < t < hi s1 /\ lo s2 < t < hi s2).
  Proof.
    intros Hnb S1 S2 S3 s1 s2 ES t [[H1 H2] [H3 H4]].
    destruct (avoid_finite (b :: c :: map lo S ++ map hi S) (Rmax (lo s1) (lo s2)) (Rmin (hi s1) (hi s2)))
      as [u [Hu Hn]].
    { unfold Rmax, Rmin. destruct (Rle_dec (lo s1) (lo s2)); destruct (Rle_dec (hi s1) (hi s2)); lra. }
    assert (Hu1 : lo s1 < u < hi s1 /\ lo s2 < u < hi s2).
    { unfold Rmax, Rmin in Hu. destruct (Rle_dec (lo s1) (lo s2)); destruct (Rle_dec (hi s1) (hi s2)); lra. }
    assert (Hub : u <> b) by (intro; apply Hn; left; auto).
    assert (Huc : u <> c) by (intro; apply Hn; right; left; auto).
    assert (He : ~ endpoint S u) by (rewrite endpoint_In; intro; apply Hn; right; right; assumption).
    assert (H2d : (2 <= depth S u)%nat).
    { unfold depth. rewrite ES, filter_app, app_length. cbn [filter].
      assert (inside u s1 = true) by (unfold inside; rewrite andb_true_iff, !Rltb_spec; lra).
      assert (inside u s2 = true) by (unfold inside; rewrite andb_true_iff, !Rltb_spec; lra).
      rewrite H. cbn [length]. rewrite filter_app, app_length. cbn [filter]. rewrite H0.
      cbn [length]. lia. }
    destruct (Rlt_dec u b) as [L|L]; [pose proof (depth_below S b c nb nt Hfaces Hbc Hlt u L He); lia|].
    destruct (Rlt_dec c u) as [L'|L']; [pose proof (depth_above S b c nb nt Hfaces Hbc Hlt u L' He); lia|].
    pose proof (depth_inside S b c nb nt Hfaces Hbc u ltac:(lra) He). lia.
  Qed.

  (** With a bottom face on the line, the closed segments cover [b, c]. *)
  Theorem segments_cover : (1 <= nb)%nat ->
    forall t, b <= t <= c -> exists s, In s S /\ lo s <= t <= hi s.
  Proof.
    intros Hnb t Ht.
    destruct (Exists_dec (fun s => lo s <= t <= hi s) S) as [HE|HN].
    { intro s. destruct (Rle_dec (lo s) t); [destruct (Rle_dec t (hi s))|]; [left; lra|right; lra|right; lra]. }
    - apply Exists_exists in HE. exact HE.
    - exfalso.
      assert (Hout : forall s, In s S -> t < lo s \/ hi s < t).
      { intros s Hs. destruct (Rlt_dec t (lo s)) as [H|H]; [left; exact H|].
        destruct (Rlt_dec (hi s) t) as [H'|H']; [right; exact H'|].
        exfalso. apply HN. apply Exists_exists. exists s. split; [exact Hs|lra]. }
      destruct (gap_around S t b c Ht Hlt Hout) as [u [v [H1 [H2 [H3 H4]]]]].
      destruct (avoid_finite (map lo S ++ map hi S) u v H3) as [w [Hw Hn]].
      rewrite <- endpoint_In in Hn.
      pose proof (depth_inside S b c nb nt Hfaces Hbc w ltac:(lra) Hn) as Hd.
      destruct (depth_pos_segment S w ltac:(lia)) as [s [Hs Hsw]].
      destruct (H4 s Hs); lra.
  Qed.
End Consequences.


(* ------------------------------------------------------------------ *)
(** * Examples on the line x = 1/2 *)

(** Accepted: the two-tent mesh of Coverage1D.v (domain [0, 2], flat bottom
    0, top 1) on the line x = 1/2: the first tent's left triangle gives
    [0, 1/2], the second tent's triangle [1/2, 1]; one bottom face (the front
    edge 0-1 at t = 0), one top face (the top edge at t = 1), the edge from
    (0, 0) to (1, 1) interior (the top of the first, the bottom of the second). *)
Definition S_ok : list segment := [(0, 1/2); (1/2, 1)].

Ltac solve_counts :=
  unfold n_start, n_end, cnt, Reqb; simpl;
  repeat match goal with |- context [Req_EM_T ?x ?y] => destruct (Req_EM_T x y) end;
  simpl; try reflexivity; try lra.

Lemma S_ok_faces : line_faces S_ok 0 1 1 1.
Proof.
  unfold line_faces. split; [|split; [|split]].
  - intros s [<-|[<-|[]]]; unfold lo, hi; simpl; lra.
  - intros e H0 H1. solve_counts.
  - solve_counts.
  - solve_counts.
Qed.

Example S_ok_single_cover :
  sumR (map len S_ok) = 1 - 0 /\
  forall t, 0 < t < 1 -> ~ endpoint S_ok t -> depth S_ok t = 1%nat.
Proof.
  assert (Hvol : sumR (map len S_ok) = 1 - 0) by (unfold len, lo, hi; simpl; lra).
  split; [exact Hvol|].
  exact (proj2 (line_single_cover S_ok 0 1 1 1 S_ok_faces ltac:(lra) ltac:(lra) Hvol)).
Qed.

(** Rejected: two overlapping copies of [0, 1] (two triangles over the same
    bottom edge and under the same top edge).  The face conditions on the
    line hold with nb = nt = 2; the depth inside is 2 (a double cover), and
    the volume condition fails: total length 2 <> 1 - 0.  So the volume
    condition (or a count of bottom faces) is needed. *)
Definition S_bad : list segment := [(0, 1); (0, 1)].

Lemma S_bad_faces : line_faces S_bad 0 1 2 2.
Proof.
  unfold line_faces. split; [|split; [|split]].
  - intros s [<-|[<-|[]]]; unfold lo, hi; simpl; lra.
  - intros e H0 H1. solve_counts.
  - solve_counts.
  - solve_counts.
Qed.

Example S_bad_double_cover :
  depth S_bad (1/2) = 2%nat /\ sumR (map len S_bad) <> 1 - 0.
Proof.
  split.
  - apply (depth_inside S_bad 0 1 2 2 S_bad_faces ltac:(lra)); [lra|].
    intros [H|H]; simpl in H; unfold lo, hi in H; simpl in H; lra.
  - unfold len, lo, hi; simpl; lra.
Qed.
