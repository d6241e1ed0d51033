(* Coverage1D.v -- the certificate's coverage theorem in 1D x TIME.

   What it stands for.  docs/certificate.md, "Coverage with --domain":
   "Theorem. If these hold, the simplices of M have pairwise disjoint
   interiors and their union is R", R = {(x, t) : x in Omega,
   t0(x) <= t <= t1}, with the argument: the depth d (number of simplices
   containing a point) is constant inside R, 0 outside, >= 1 by a bottom
   face, and vol(M) = vol(R) forces d = 1.  The checks it rests on are in
   verify/certify/src/coverage.cpp (CoverageCheck::against_domain,
   side_of_face, classify, find_cracks, compare_volumes) and
   verify/certify/src/ (conformity, check 2).

   Setting (n = 1: triangles in the (x, t) plane).  The domain [a, b] is cut
   at the abscissae of all vertices (of the domain mesh and of M) into
   pieces [xl, xr], xl < xr.  Over one piece no vertex lies strictly inside,
   so every triangle of M crossing the strip xl < x < xr meets each vertical
   line of the strip in a segment between two of its edges, the lower edge
   and the upper edge, and every edge is affine over the piece: it is given
   by its times at xl and at xr ([e_l], [e_r]; edges that end at xl or xr
   are extended affinely, which changes nothing inside the strip).  The
   bottom front tau0 and the top front tau1 are affine on the piece
   ([b_l], [b_r], [c_l], [c_r]; the certifier's top is flat, c_l = c_r = t1;
   here it may be any affine top).  A [piece] records this: its edges (ids,
   local to the piece), their kind (interior / bottom / top) and the list of
   triangles crossing it as pairs (lower edge, upper edge).

   [piece_faces P], the certifier's checks read on the piece:
     - xl < xr; tau0 < tau1 at xl and at xr ("t0 < t1 at every vertex",
       checked by build_domain);
     - every triangle is non-degenerate: lower edge < upper edge on the open
       strip (check 1, non-zero volume);
     - an interior edge is the lower edge of as many triangles as it is the
       upper edge of (check 2: in two triangles on opposite sides, 1 = 1);
     - a bottom edge is the lower edge of exactly one triangle and the upper
       edge of none, and equals tau0 on the piece (the boundary check: on the
       bottom, its simplex above it: side_of_face > 0);
     - a top edge is the upper edge of exactly one triangle and the lower
       edge of none, and equals tau1 on the piece (side_of_face < 0).
     Lateral faces lie over the domain's end points, not inside a strip; a
     boundary edge crossing a strip that is neither bottom nor top is an
     `open-boundary' face: not certified, so not modelled.
   [n_bottom P] is the number of bottom edges over the piece (the number of
   sheets of M over it, as it turns out).
   [adjacent P Q], [chain mesh], the checks at the interior vertex
   abscissae: consecutive pieces meet (xr P = xl Q), the fronts are
   continuous there, and the vertical edges of M at that abscissa are the
   same multiset seen from the left (the right-end sections of positive
   length of P's traces) and from the right (Q's left-end sections): a
   vertical edge over an interior domain vertex is not lateral, so if it were
   in one triangle only it would be an `open-boundary' face; conformity puts
   it in two, on opposite sides (check 2).
   The bottom check: some piece of the component has a bottom face.
   The volume check: the exact total area of M equals the area of R,
   sum over pieces of (xr - xl) ((c_l - b_l) + (c_r - b_r)) / 2 (for a flat
   top, the certifier's |sigma| (t1 - mean of t0)).

   Modelling choices (not checks): M is given on each piece by its traces
   (lower edge, upper edge) instead of by vertex coordinates; the area of M
   is the sum over the pieces of the exact areas of the traces, the
   trapezoids (xr - xl) (len(xl) + len(xr)) / 2 of the affine lengths
   (the area of a triangle is the sum of the trapezoids of its vertical
   sections over the pieces it crosses: [triangle_area_by_sections]; a
   trace is the vertical section of its triangle: [triangle_section_left],
   [triangle_section_right]); the domain component is one chain of pieces (in 1D a facet-connected
   component of the domain mesh is an interval).

   Statements:
     [piece_line]: on every line xl < x < xr of a piece the conditions of
       CoverageLine.v hold, with nb = nt = n_bottom P;
     [piece_depth]: on that line d(t) = n_bottom P for tau0(x) < t < tau1(x)
       and d(t) = 0 outside [tau0(x), tau1(x)] (t not an endpoint);
     [piece_length]: the total length of the traces on the line is
       n_bottom P (tau1(x) - tau0(x));
     [piece_end_lengths], [piece_volume]: the same at the ends xl, xr (affine
       lengths), and the area of the traces over the piece is
       n_bottom P * the area of R over the piece;
     [adjacent_same_depth] (the lateral step): across an interior vertex
       abscissa n_bottom does not change; [chain_same_depth];
     [coverage_1d_domain] (THE THEOREM, the certificate's argument, from the
       certifier's checks: faces on every piece, conformity at the vertical
       edges, a bottom face over the component, volume): every piece has
       exactly one bottom face and on every vertical line xl < x < xr of
       every piece the traces lie in [tau0(x), tau1(x)], have pairwise
       disjoint interiors, cover [tau0(x), tau1(x)], and every t in
       (tau0(x), tau1(x)) off the endpoints is in exactly one
       ([single_cover_at]);
     [coverage_1d] (the crack route): the same from the faces, at most one
       bottom face over every piece (two bottom faces over one piece lie on
       one line and overlap: one face in two triangles on one side, check 2,
       when welded; a crack, check 3, otherwise) and the volume -- no lateral
       condition and no bottom check needed (the volume check gives the
       bottom faces);
     [coverage_1d_bottoms] (the brief's route): the same from the faces, a
       bottom face over every piece (n_bottom >= 1) and the volume;
     [coverage_1d_no_volume]: the same from the faces, the chain, the bottom
       check and n_bottom <= 1, without the volume check (so, given checks
       2/3, the volume check is a redundant guard in 1D).
   Examples: [three_tents] (Model.tent_mesh of three tents over
   Model.path_mesh 2), [tents_traces_are_sections] (the traces of the
   pieces P1, P2 are the sections of its triangles), [P1_faces], [P2_faces],
   [tents_chain],
   [tents_single_cover], [tents_single_cover_cracks] (the hypotheses hold and
   the conclusion on the lines x = 1/2 and x = 3/2); [double_rejected] (two
   stacked copies: all face conditions hold, depth 2, area twice the
   region's: the volume check is what rejects it), [volume_needed] (a missing
   half: faces and n_bottom <= 1 hold, the volume fails),
   [bottom_bound_needed] (a double layer next to an empty piece passes the
   faces AND the volume: n_bottom <= 1 or the chain is needed),
   [double_empty_not_chain] (the lateral condition rejects it).

   Verdict: the certificate's theorem holds in 1D x TIME as stated, with the
   certificate's argument ([coverage_1d_domain]), for generic vertical
   lines (x not a vertex abscissa, t not a trace endpoint: a finite set on
   each line), which is the "almost every point" of the argument; the union
   of the closed traces is the whole closed segment [tau0(x), tau1(x)] on
   every such line.  Stronger than stated in two points: the top may be any
   affine front on each piece (not only flat), and [coverage_1d] shows that
   the crack/conformity checks make the lateral step and the bottom check
   unnecessary in 1D.  Not formalised: n >= 2; the construction of the
   piece data (edge ids, kinds, traces) from a mesh given by coordinates
   (the data are given; that a trace is its triangle's section and that the
   areas add up is proved); the vertical lines through vertices (a null
   set). *)

Require Import Reals Lra Psatz Lia List Arith Bool Permutation.
Require Import Tents.Model Tents.CoverageLine.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Affine functions on a piece *)

(** The affine function on [xl, xr] with value u at xl and v at xr. *)
Definition aff (xl xr u v x : R) : R := u + (v - u) * ((x - xl) / (xr - xl)).

Lemma aff_weight : forall xl xr x, xl < xr -> xl < x < xr ->
  0 < (x - xl) / (xr - xl) < 1.
Proof.
  intros xl xr x H [H1 H2]. split.
  - apply Rdiv_lt_0_compat; lra.
  - apply (Rmult_lt_reg_r (xr - xl)); [lra|]. unfold Rdiv. rewrite Rmult_assoc, Rinv_l by lra. lra.
Qed.

Lemma aff_lt : forall xl xr u v u' v' x, xl < xr -> xl < x < xr ->
  u <= u' -> v <= v' -> (u < u' \/ v < v') -> aff xl xr u v x < aff xl xr u' v' x.
Proof.
  intros xl xr u v u' v' x H Hx Hu Hv Hs. pose proof (aff_weight xl xr x H Hx) as [W1 W2].
  unfold aff. set (w := (x - xl) / (xr - xl)) in *.
  assert (u' + (v' - u') * w - (u + (v - u) * w) = (u' - u) * (1 - w) + (v' - v) * w) by ring.
  destruct Hs; nra.
Qed.

Lemma aff_minus : forall xl xr u v u' v' x,
  aff xl xr u v x - aff xl xr u' v' x = aff xl xr (u - u') (v - v') x.
Proof. intros. unfold aff. ring. Qed.

Lemma aff_scale : forall xl xr k u v x, k * aff xl xr u v x = aff xl xr (k * u) (k * v) x.
Proof. intros. unfold aff. ring. Qed.

Lemma aff_sum : forall {A} xl xr (U V : A -> R) (l : list A) x,
  sumR (map (fun a => aff xl xr (U a) (V a) x) l) = aff xl xr (sumR (map U l)) (sumR (map V l)) x.
Proof. intros A xl xr U V l x. induction l as [|a l IH]; simpl; [unfold aff; ring|]. rewrite IH. unfold aff. ring. Qed.

(** Two affine functions equal on the open interval are equal at its ends. *)
Lemma aff_eq : forall xl xr u v u' v', xl < xr ->
  (forall x, xl < x < xr -> aff xl xr u v x = aff xl xr u' v' x) -> u = u' /\ v = v'.
Proof.
  intros xl xr u v u' v' H E.
  pose proof (E (xl + (xr - xl) / 3) ltac:(lra)) as E1.
  pose proof (E (xl + 2 * (xr - xl) / 3) ltac:(lra)) as E2.
  unfold aff in E1, E2.
  replace ((xl + (xr - xl) / 3 - xl) / (xr - xl)) with (1 / 3) in E1 by (field; lra).
  replace ((xl + 2 * (xr - xl) / 3 - xl) / (xr - xl)) with (2 / 3) in E2 by (field; lra).
  split; lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Sums of naturals, grouping by key *)

Section Nat.
Local Open Scope nat_scope.

Fixpoint sumN (l : list nat) : nat := match l with [] => 0 | a :: l => a + sumN l end.

Lemma sumN_ext : forall {A} (f g : A -> nat) l, (forall a, In a l -> f a = g a) ->
  sumN (map f l) = sumN (map g l).
Proof.
  intros A f g l H. induction l as [|a l IH]; simpl; [reflexivity|].
  rewrite (H a (or_introl eq_refl)), IH; [reflexivity|]. intros; apply H; right; assumption.
Qed.

Lemma sumN_plus : forall {A} (f g : A -> nat) l,
  sumN (map (fun a => f a + g a) l) = sumN (map f l) + sumN (map g l).
Proof. intros A f g l. induction l; simpl; lia. Qed.

Lemma sumN_zero : forall {A} (f : A -> nat) l, (forall a, In a l -> f a = 0) -> sumN (map f l) = 0.
Proof.
  intros A f l H. induction l as [|a l IH]; simpl; [reflexivity|].
  rewrite (H a (or_introl eq_refl)), IH; [reflexivity|]. intros; apply H; right; assumption.
Qed.

Lemma sumN_indicator : forall {A} (q : A -> bool) l,
  sumN (map (fun a => if q a then 1 else 0) l) = length (filter q l).
Proof. intros A q l. induction l as [|a l IH]; simpl; [reflexivity|]. destruct (q a); simpl; lia. Qed.

Lemma sumN_single : forall (y : nat) (h : nat -> nat) Fs, NoDup Fs -> In y Fs ->
  sumN (map (fun f => if Nat.eqb y f then h f else 0) Fs) = h y.
Proof.
  intros y h Fs ND. induction ND as [|a Fs Ha ND IH]; simpl; intro Hy; [contradiction|].
  destruct Hy as [Ea|Hy].
  - subst a. rewrite Nat.eqb_refl. rewrite sumN_zero; [lia|].
    intros f Hf. destruct (Nat.eqb y f) eqn:E; [|reflexivity]. apply Nat.eqb_eq in E. subst. contradiction.
  - rewrite IH by assumption. destruct (Nat.eqb y a) eqn:E; [|lia].
    apply Nat.eqb_eq in E. subst. contradiction.
Qed.

(** Counting the elements whose key satisfies p, grouped by key. *)
Lemma group_nat : forall {A} (k : A -> nat) (p : nat -> bool) (T : list A) (Fs : list nat),
  NoDup Fs -> (forall a, In a T -> In (k a) Fs) ->
  length (filter (fun a => p (k a)) T) =
  sumN (map (fun f => if p f then length (filter (fun a => Nat.eqb (k a) f) T) else 0) Fs).
Proof.
  intros A k p T Fs ND. induction T as [|a T IH]; intro Hk.
  - simpl. symmetry. apply sumN_zero. intros f _. destruct (p f); reflexivity.
  - replace (length (filter (fun a0 => p (k a0)) (a :: T)))
      with ((if p (k a) then 1 else 0) + length (filter (fun a0 => p (k a0)) T))
      by (simpl; destruct (p (k a)); reflexivity).
    rewrite IH by (intros; apply Hk; right; assumption).
    rewrite <- (sumN_single (k a) (fun f => if p f then 1 else 0) Fs ND (Hk a (or_introl eq_refl))).
    rewrite <- sumN_plus. apply sumN_ext. intros f _. simpl.
    destruct (Nat.eqb (k a) f); destruct (p f); simpl; lia.
Qed.

Lemma filter_map_length : forall {A B} (f : A -> B) (p : B -> bool) l,
  length (filter p (map f l)) = length (filter (fun a => p (f a)) l).
Proof. intros A B f p l. induction l as [|a l IH]; simpl; [reflexivity|]. destruct (p (f a)); simpl; lia. Qed.

End Nat.

(* ------------------------------------------------------------------ *)
(** * A piece of the domain and the triangles crossing it *)

Inductive kind := Interior | Bottom | Top.

Record piece := mk_piece {
  xl : R; xr : R;                 (* consecutive vertex abscissae *)
  b_l : R; b_r : R;               (* the bottom front tau0 at xl, xr *)
  c_l : R; c_r : R;               (* the top front tau1 at xl, xr *)
  edges : list nat;               (* the edges of M crossing the strip *)
  e_l : nat -> R; e_r : nat -> R; (* an edge's time at xl, xr *)
  kind_of : nat -> kind;
  traces : list (nat * nat)       (* the triangles crossing: (lower edge, upper edge) *)
}.

Section Piece.
  Variable P : piece.

  Definition ev (f : nat) (x : R) : R := aff (xl P) (xr P) (e_l P f) (e_r P f) x.
  Definition tau0 (x : R) : R := aff (xl P) (xr P) (b_l P) (b_r P) x.
  Definition tau1 (x : R) : R := aff (xl P) (xr P) (c_l P) (c_r P) x.

  (** The vertical line at x meets the triangles in these segments. *)
  Definition segs (x : R) : list segment :=
    map (fun tr => (ev (fst tr) x, ev (snd tr) x)) (traces P).

  Definition uses_lower (f : nat) : nat := length (filter (fun tr => Nat.eqb (fst tr) f) (traces P)).
  Definition uses_upper (f : nat) : nat := length (filter (fun tr => Nat.eqb (snd tr) f) (traces P)).

  Definition is_bottom (k : kind) : bool := match k with Bottom => true | _ => false end.
  Definition is_top (k : kind) : bool := match k with Top => true | _ => false end.

  Definition n_bottom : nat := length (filter (fun f => is_bottom (kind_of P f)) (edges P)).
  Definition n_top : nat := length (filter (fun f => is_top (kind_of P f)) (edges P)).

  Definition edge_ok (f : nat) : Prop :=
    match kind_of P f with
    | Interior => uses_lower f = uses_upper f
    | Bottom => uses_lower f = 1%nat /\ uses_upper f = 0%nat /\ e_l P f = b_l P /\ e_r P f = b_r P
    | Top => uses_lower f = 0%nat /\ uses_upper f = 1%nat /\ e_l P f = c_l P /\ e_r P f = c_r P
    end.

  (** The certifier's checks, read on the piece (see the header). *)
  Definition piece_faces : Prop :=
    xl P < xr P /\ b_l P < c_l P /\ b_r P < c_r P /\
    NoDup (edges P) /\
    (forall tr, In tr (traces P) -> In (fst tr) (edges P) /\ In (snd tr) (edges P)) /\
    (forall tr x, In tr (traces P) -> xl P < x < xr P -> ev (fst tr) x < ev (snd tr) x) /\
    (forall f, In f (edges P) -> edge_ok f).

  (** The area of the traces (exact trapezoids of affine lengths) and of R over the piece. *)
  Definition trap (u v : R) : R := (xr P - xl P) * (u + v) / 2.
  Definition vol_traces : R :=
    sumR (map (fun tr => trap (e_l P (snd tr) - e_l P (fst tr)) (e_r P (snd tr) - e_r P (fst tr)))
              (traces P)).
  Definition vol_region : R := trap (c_l P - b_l P) (c_r P - b_r P).

  Hypothesis Hp : piece_faces.

  Lemma fronts_ordered : forall x, xl P < x < xr P -> tau0 x < tau1 x.
  Proof.
    destruct Hp as [H [H1 [H2 _]]]. intros x Hx. unfold tau0, tau1.
    apply aff_lt; try lra; auto.
  Qed.

  Lemma bottom_value : forall f x, In f (edges P) -> kind_of P f = Bottom -> ev f x = tau0 x.
  Proof.
    destruct Hp as [_ [_ [_ [_ [_ [_ Hok]]]]]]. intros f x Hf Hk.
    pose proof (Hok f Hf) as H. unfold edge_ok in H. rewrite Hk in H.
    destruct H as [_ [_ [E1 E2]]]. unfold ev, tau0. rewrite E1, E2. reflexivity.
  Qed.

  Lemma top_value : forall f x, In f (edges P) -> kind_of P f = Top -> ev f x = tau1 x.
  Proof.
    destruct Hp as [_ [_ [_ [_ [_ [_ Hok]]]]]]. intros f x Hf Hk.
    pose proof (Hok f Hf) as H. unfold edge_ok in H. rewrite Hk in H.
    destruct H as [_ [_ [E1 E2]]]. unfold ev, tau1. rewrite E1, E2. reflexivity.
  Qed.

  (** The number of segments starting / ending at e, grouped by edge. *)
  Lemma n_start_edges : forall x e,
    n_start (segs x) e = sumN (map (fun f => if Reqb (ev f x) e then uses_lower f else 0%nat) (edges P)).
  Proof.
    destruct Hp as [_ [_ [_ [ND [Hin _]]]]]. intros x e.
    unfold n_start, cnt, segs. rewrite map_map. unfold lo. cbn [fst].
    rewrite filter_map_length.
    apply (group_nat (fun tr : nat * nat => fst tr) (fun f => Reqb (ev f x) e) (traces P) (edges P) ND).
    intros tr Htr. apply (Hin tr Htr).
  Qed.

  Lemma n_end_edges : forall x e,
    n_end (segs x) e = sumN (map (fun f => if Reqb (ev f x) e then uses_upper f else 0%nat) (edges P)).
  Proof.
    destruct Hp as [_ [_ [_ [ND [Hin _]]]]]. intros x e.
    unfold n_end, cnt, segs. rewrite map_map. unfold hi. cbn [snd].
    rewrite filter_map_length.
    apply (group_nat (fun tr : nat * nat => snd tr) (fun f => Reqb (ev f x) e) (traces P) (edges P) ND).
    intros tr Htr. apply (Hin tr Htr).
  Qed.

  (** On every vertical line of the strip the conditions of CoverageLine.v hold. *)
  Theorem piece_line : forall x, xl P < x < xr P ->
    line_faces (segs x) (tau0 x) (tau1 x) n_bottom n_top.
  Proof.
    intros x Hx. pose proof (fronts_ordered x Hx) as Hord.
    pose proof Hp as Hp'. destruct Hp' as [_ [_ [_ [ND [Hin [Hlt Hok]]]]]].
    split; [|split; [|split]].
    - intros s Hs. unfold segs in Hs. apply in_map_iff in Hs. destruct Hs as [tr [<- Htr]].
      unfold lo, hi. simpl. apply Hlt; assumption.
    - intros e E0 E1. rewrite n_start_edges, n_end_edges. apply sumN_ext. intros f Hf.
      destruct (Reqb (ev f x) e) eqn:Ee; [|reflexivity]. apply Reqb_spec in Ee.
      pose proof (Hok f Hf) as H. unfold edge_ok in H.
      destruct (kind_of P f) eqn:K.
      + exact H.
      + exfalso. apply E0. rewrite <- Ee. apply bottom_value; assumption.
      + exfalso. apply E1. rewrite <- Ee. apply top_value; assumption.
    - rewrite n_start_edges, n_end_edges. unfold n_bottom. rewrite <- sumN_indicator, <- sumN_plus.
      apply sumN_ext. intros f Hf. pose proof (Hok f Hf) as H. unfold edge_ok in H.
      destruct (Reqb (ev f x) (tau0 x)) eqn:Ee.
      + apply Reqb_spec in Ee. destruct (kind_of P f) eqn:K; simpl.
        * lia.
        * lia.
        * exfalso. rewrite (top_value f x Hf K) in Ee. lra.
      + destruct (kind_of P f) eqn:K; simpl; try lia.
        exfalso. rewrite (bottom_value f x Hf K) in Ee.
        assert (Reqb (tau0 x) (tau0 x) = true) by (apply Reqb_spec; reflexivity). congruence.
    - rewrite n_start_edges, n_end_edges. unfold n_top. rewrite <- sumN_indicator, <- sumN_plus.
      apply sumN_ext. intros f Hf. pose proof (Hok f Hf) as H. unfold edge_ok in H.
      destruct (Reqb (ev f x) (tau1 x)) eqn:Ee.
      + apply Reqb_spec in Ee. destruct (kind_of P f) eqn:K; simpl.
        * lia.
        * exfalso. rewrite (bottom_value f x Hf K) in Ee. lra.
        * lia.
      + destruct (kind_of P f) eqn:K; simpl; try lia.
        exfalso. rewrite (top_value f x Hf K) in Ee.
        assert (Reqb (tau1 x) (tau1 x) = true) by (apply Reqb_spec; reflexivity). congruence.
  Qed.

  Lemma tops_eq_bottoms : xl P < xr P -> n_top = n_bottom.
  Proof.
    intro H. set (x := (xl P + xr P) / 2).
    assert (Hx : xl P < x < xr P) by (unfold x; lra).
    pose proof (fronts_ordered x Hx).
    symmetry. apply (bottoms_eq_tops (segs x) (tau0 x) (tau1 x) n_bottom n_top (piece_line x Hx)). lra.
  Qed.

  (** The depth on a vertical line of the strip. *)
  Theorem piece_depth : forall x, xl P < x < xr P -> forall t, ~ endpoint (segs x) t ->
    (tau0 x < t < tau1 x -> depth (segs x) t = n_bottom) /\
    (t < tau0 x \/ tau1 x < t -> depth (segs x) t = 0%nat).
  Proof.
    intros x Hx t Ht. pose proof (fronts_ordered x Hx) as Hord. pose proof (piece_line x Hx) as L.
    split.
    - intro Hin. apply (depth_inside _ _ _ _ _ L); [lra|assumption|assumption].
    - intros [H|H]; [apply (depth_below _ _ _ _ _ L)|apply (depth_above _ _ _ _ _ L)]; try lra; assumption.
  Qed.

  (** The length of the traces on a vertical line of the strip. *)
  Theorem piece_length : forall x, xl P < x < xr P ->
    sumR (map len (segs x)) = INR n_bottom * (tau1 x - tau0 x).
  Proof.
    intros x Hx. pose proof (fronts_ordered x Hx).
    apply (length_sum _ _ _ _ _ (piece_line x Hx)). lra.
  Qed.

  (** The total length of the traces at the two ends of the piece (affine
      lengths: the identity on the open strip extends to its ends). *)
  Theorem piece_end_lengths :
    sumR (map (fun tr => e_l P (snd tr) - e_l P (fst tr)) (traces P)) = INR n_bottom * (c_l P - b_l P) /\
    sumR (map (fun tr => e_r P (snd tr) - e_r P (fst tr)) (traces P)) = INR n_bottom * (c_r P - b_r P).
  Proof.
    pose proof Hp as Hp'. destruct Hp' as [Hlr _].
    apply (aff_eq (xl P) (xr P)); [exact Hlr|].
    intros x Hx. rewrite <- aff_sum, <- aff_scale, <- aff_minus.
    transitivity (sumR (map len (segs x))).
    - unfold segs. rewrite map_map. apply sumR_ext.
      intros tr _. unfold len, lo, hi, ev. simpl. symmetry. apply aff_minus.
    - rewrite (piece_length x Hx). unfold tau0, tau1. reflexivity.
  Qed.

  (** The area of the traces over the piece. *)
  Theorem piece_volume : vol_traces = INR n_bottom * vol_region.
  Proof.
    destruct piece_end_lengths as [E1 E2].
    set (U := fun tr : nat * nat => e_l P (snd tr) - e_l P (fst tr)) in E1.
    set (V := fun tr : nat * nat => e_r P (snd tr) - e_r P (fst tr)) in E2.
    unfold vol_traces, vol_region, trap.
    replace (sumR (map (fun tr => (xr P - xl P) * (e_l P (snd tr) - e_l P (fst tr) +
                                  (e_r P (snd tr) - e_r P (fst tr))) / 2) (traces P)))
      with ((xr P - xl P) / 2 * (sumR (map U (traces P)) + sumR (map V (traces P)))).
    2: { rewrite <- sumR_plus, <- sumR_scale. apply sumR_ext. intros. unfold U, V. field. }
    rewrite E1, E2. field.
  Qed.

  Lemma vol_region_pos : 0 < vol_region.
  Proof.
    destruct Hp as [H [H1 [H2 _]]]. unfold vol_region, trap.
    apply Rdiv_lt_0_compat; [|lra]. apply Rmult_lt_0_compat; lra.
  Qed.
End Piece.

(* ------------------------------------------------------------------ *)
(** * The lateral step: across an interior vertex abscissa *)

(** The ends of a trace are ordered: lower <= upper at xl and at xr. *)
Lemma aff_lt_ends : forall xl xr u v u' v', xl < xr ->
  (forall x, xl < x < xr -> aff xl xr u v x < aff xl xr u' v' x) -> u <= u' /\ v <= v'.
Proof.
  intros xl xr u v u' v' Hlr H.
  assert (G : forall w, 0 < w < 1 -> u + (v - u) * w < u' + (v' - u') * w).
  { intros w Hw. assert (Hx : xl < xl + w * (xr - xl) < xr) by nra.
    pose proof (H _ Hx) as Hw'. unfold aff in Hw'.
    replace ((xl + w * (xr - xl) - xl) / (xr - xl)) with w in Hw' by (field; lra). exact Hw'. }
  pose proof (G (1/2) ltac:(lra)) as Gh.
  split.
  - destruct (Rle_dec u u') as [Hu|Hu]; [exact Hu|exfalso].
    assert (HB : v - v' < 0) by lra.
    set (w := (u - u') / ((u - u') - (v - v'))).
    assert (Hw : 0 < w < 1).
    { unfold w. split; [apply Rdiv_lt_0_compat; lra|].
      apply (Rmult_lt_reg_r ((u - u') - (v - v'))); [lra|].
      unfold Rdiv. rewrite Rmult_assoc, Rinv_l by lra. lra. }
    pose proof (G w Hw).
    assert (u + (v - u) * w = u' + (v' - u') * w) by (unfold w; field; lra). lra.
  - destruct (Rle_dec v v') as [Hv|Hv]; [exact Hv|exfalso].
    assert (HA : u - u' < 0) by lra.
    set (w := (u - u') / ((u - u') - (v - v'))).
    assert (Hw : 0 < w < 1).
    { unfold w. split.
      - replace ((u - u') / (u - u' - (v - v'))) with ((u' - u) / ((v - v') - (u - u'))) by (field; lra).
        apply Rdiv_lt_0_compat; lra.
      - apply (Rmult_lt_reg_r ((v - v') - (u - u'))); [lra|].
        replace ((u - u') / (u - u' - (v - v')) * (v - v' - (u - u'))) with (u' - u) by (field; lra). lra. }
    pose proof (G w Hw).
    assert (u + (v - u) * w = u' + (v' - u') * w) by (unfold w; field; lra). lra.
Qed.

(** The vertical sections of the traces at the right / left end of a piece
    that have positive length: the vertical edges of M at that abscissa. *)
Definition right_sections (P : piece) : list segment :=
  map (fun tr => (e_r P (fst tr), e_r P (snd tr)))
      (filter (fun tr => Rltb (e_r P (fst tr)) (e_r P (snd tr))) (traces P)).
Definition left_sections (P : piece) : list segment :=
  map (fun tr => (e_l P (fst tr), e_l P (snd tr)))
      (filter (fun tr => Rltb (e_l P (fst tr)) (e_l P (snd tr))) (traces P)).

Lemma sections_length : forall (g : nat -> R) (T : list (nat * nat)),
  (forall tr, In tr T -> g (fst tr) <= g (snd tr)) ->
  sumR (map len (map (fun tr => (g (fst tr), g (snd tr)))
                     (filter (fun tr => Rltb (g (fst tr)) (g (snd tr))) T))) =
  sumR (map (fun tr => g (snd tr) - g (fst tr)) T).
Proof.
  intros g T. induction T as [|tr T IH]; intro H; [reflexivity|].
  assert (H' : forall tr, In tr T -> g (fst tr) <= g (snd tr)) by (intros; apply H; right; assumption).
  pose proof (H tr (or_introl eq_refl)) as Htr. cbn [filter].
  destruct (Rltb (g (fst tr)) (g (snd tr))) eqn:E; cbn [map sumR]; rewrite IH by exact H'.
  - unfold len, lo, hi. simpl. reflexivity.
  - assert (~ g (fst tr) < g (snd tr)) by (intro C; apply Rltb_spec in C; congruence). lra.
Qed.

Lemma sumR_perm : forall (l l' : list R), Permutation l l' -> sumR l = sumR l'.
Proof. intros l l' H. induction H; simpl; lra. Qed.

Lemma trace_ends_ordered : forall P, piece_faces P -> forall tr, In tr (traces P) ->
  e_l P (fst tr) <= e_l P (snd tr) /\ e_r P (fst tr) <= e_r P (snd tr).
Proof.
  intros P Hp tr Htr. pose proof Hp as [Hlr [_ [_ [_ [_ [Hlt _]]]]]].
  apply (aff_lt_ends (xl P) (xr P)); [exact Hlr|]. intros x Hx. apply (Hlt tr x Htr Hx).
Qed.

(** Two consecutive pieces: they meet at one abscissa, the fronts are
    continuous there, and every vertical edge of M at that abscissa is a
    right section of a triangle on the left and a left section of one on the
    right, and conversely (check 2: a vertical edge over an interior vertex of
    the domain is interior -- it would be an `open-boundary' face otherwise --
    so it lies in two triangles, one on each side; as a multiset equality
    this also excludes two triangles on one side of it). *)
Definition adjacent (P Q : piece) : Prop :=
  xr P = xl Q /\ b_r P = b_l Q /\ c_r P = c_l Q /\
  Permutation (right_sections P) (left_sections Q).

(** Across an interior abscissa the number of sheets does not change. *)
Theorem adjacent_same_depth : forall P Q, piece_faces P -> piece_faces Q -> adjacent P Q ->
  n_bottom P = n_bottom Q.
Proof.
  intros P Q HP HQ [Ex [Eb [Ec Hperm]]].
  pose proof (piece_end_lengths P HP) as [_ ER].
  pose proof (piece_end_lengths Q HQ) as [EL _].
  rewrite <- sections_length in ER by (intros; apply (trace_ends_ordered P HP); assumption).
  rewrite <- sections_length in EL by (intros; apply (trace_ends_ordered Q HQ); assumption).
  fold (right_sections P) in ER. fold (left_sections Q) in EL.
  rewrite (sumR_perm _ _ (Permutation_map len Hperm)), EL in ER.
  pose proof HP as [_ [_ [Hpr _]]].
  apply INR_eq. apply (Rmult_eq_reg_r (c_l Q - b_l Q)); [|lra]. rewrite <- Eb, <- Ec in ER |- *. lra.
Qed.

(** The pieces of one domain component, from left to right. *)
Fixpoint chain (ms : list piece) : Prop :=
  match ms with
  | P :: ((Q :: _) as rest) => adjacent P Q /\ chain rest
  | _ => True
  end.

Lemma chain_same_depth : forall ms P0, chain (P0 :: ms) ->
  (forall P, In P (P0 :: ms) -> piece_faces P) ->
  forall P, In P (P0 :: ms) -> n_bottom P = n_bottom P0.
Proof.
  induction ms as [|Q ms IH]; intros P0 Hc Hf P HP.
  - destruct HP as [<-|[]]. reflexivity.
  - destruct Hc as [Hadj Hc].
    assert (E : n_bottom P0 = n_bottom Q)
      by (apply adjacent_same_depth; [apply Hf; left; reflexivity|apply Hf; right; left; reflexivity|exact Hadj]).
    destruct HP as [<-|HP]; [reflexivity|]. rewrite E.
    apply IH; [exact Hc| |exact HP]. intros; apply Hf; right; assumption.
Qed.

(* ------------------------------------------------------------------ *)
(** * The theorem over the whole domain *)

(** The single cover on a vertical line x of piece P. *)
Definition single_cover_at (P : piece) (x : R) : Prop :=
  (forall s, In s (segs P x) -> tau0 P x <= lo s /\ hi s <= tau1 P x) /\
  (forall S1 S2 S3 s1 s2, segs P x = S1 ++ s1 :: S2 ++ s2 :: S3 ->
     forall t, ~ (lo s1 < t < hi s1 /\ lo s2 < t < hi s2)) /\
  (forall t, tau0 P x <= t <= tau1 P x -> exists s, In s (segs P x) /\ lo s <= t <= hi s) /\
  (forall t, tau0 P x < t < tau1 P x -> ~ endpoint (segs P x) t -> depth (segs P x) t = 1%nat) /\
  (forall t, (t < tau0 P x \/ tau1 P x < t) -> ~ endpoint (segs P x) t -> depth (segs P x) t = 0%nat).

Lemma piece_single_cover : forall P, piece_faces P -> n_bottom P = 1%nat ->
  forall x, xl P < x < xr P -> single_cover_at P x.
Proof.
  intros P Hp Hnb x Hx. pose proof (fronts_ordered P Hp x Hx) as Hord.
  pose proof (piece_line P Hp x Hx) as L.
  split; [|split; [|split; [|split]]].
  - apply (segments_in_slab _ _ _ _ _ L Hord).
  - apply (segments_disjoint _ _ _ _ _ L Hord). lia.
  - apply (segments_cover _ _ _ _ _ L Hord). lia.
  - intros t Ht He. rewrite <- Hnb. apply (proj1 (piece_depth P Hp x Hx t He) Ht).
  - intros t Ht He. apply (proj2 (piece_depth P Hp x Hx t He) Ht).
Qed.

(** The 1D x TIME coverage theorem, from the certifier's checks: the face
    conditions on every piece, at most one bottom face over a piece (checks
    2/3), and the volume check. *)
Theorem coverage_1d : forall mesh : list piece,
  (forall P, In P mesh -> piece_faces P) ->
  (forall P, In P mesh -> (n_bottom P <= 1)%nat) ->
  sumR (map vol_traces mesh) = sumR (map vol_region mesh) ->
  forall P, In P mesh -> n_bottom P = 1%nat /\ forall x, xl P < x < xr P -> single_cover_at P x.
Proof.
  intros mesh Hf Hb Hvol.
  assert (Hz : forall P, In P mesh -> (1 - INR (n_bottom P)) * vol_region P = 0).
  { apply sumR_nonneg_zero.
    - intros P HP. pose proof (vol_region_pos P (Hf P HP)) as Hv. pose proof (Hb P HP) as H.
      apply le_INR in H. simpl in H. nra.
    - replace (sumR (map (fun P => (1 - INR (n_bottom P)) * vol_region P) mesh))
        with (sumR (map vol_region mesh) - sumR (map vol_traces mesh)); [lra|].
      rewrite <- sumR_minus. apply sumR_ext. intros P HP.
      rewrite (piece_volume P (Hf P HP)). ring. }
  intros P HP.
  assert (Hnb : n_bottom P = 1%nat).
  { pose proof (Hz P HP) as H. pose proof (vol_region_pos P (Hf P HP)) as Hv.
    apply Rmult_integral in H. destruct H as [H|H]; [|lra].
    apply INR_eq. simpl. lra. }
  split; [exact Hnb|]. apply piece_single_cover; [apply Hf; exact HP|exact Hnb].
Qed.

(** The same with a bottom face over every piece instead of n_bottom <= 1. *)
Theorem coverage_1d_bottoms : forall mesh : list piece,
  (forall P, In P mesh -> piece_faces P) ->
  (forall P, In P mesh -> (1 <= n_bottom P)%nat) ->
  sumR (map vol_traces mesh) = sumR (map vol_region mesh) ->
  forall P, In P mesh -> n_bottom P = 1%nat /\ forall x, xl P < x < xr P -> single_cover_at P x.
Proof.
  intros mesh Hf Hb Hvol.
  assert (Hz : forall P, In P mesh -> (INR (n_bottom P) - 1) * vol_region P = 0).
  { apply sumR_nonneg_zero.
    - intros P HP. pose proof (vol_region_pos P (Hf P HP)) as Hv. pose proof (Hb P HP) as H.
      apply le_INR in H. simpl in H. nra.
    - replace (sumR (map (fun P => (INR (n_bottom P) - 1) * vol_region P) mesh))
        with (sumR (map vol_traces mesh) - sumR (map vol_region mesh)); [lra|].
      rewrite <- sumR_minus. apply sumR_ext. intros P HP.
      rewrite (piece_volume P (Hf P HP)). ring. }
  intros P HP.
  assert (Hnb : n_bottom P = 1%nat).
  { pose proof (Hz P HP) as H. pose proof (vol_region_pos P (Hf P HP)) as Hv.
    apply Rmult_integral in H. destruct H as [H|H]; [|lra].
    apply INR_eq. simpl. lra. }
  split; [exact Hnb|]. apply piece_single_cover; [apply Hf; exact HP|exact Hnb].
Qed.

(** The certificate's argument for one domain component [a, b]: the face
    conditions on every piece, conformity at the vertical edges over the
    interior vertices ([chain]), a bottom face somewhere over the component
    (the certifier's per-component bottom check) and the volume check.  The
    lateral step makes the number of sheets the same over every piece; the
    bottom face makes it >= 1; the volume makes it 1. *)
Theorem coverage_1d_domain : forall mesh : list piece,
  (forall P, In P mesh -> piece_faces P) ->
  chain mesh ->
  (exists P, In P mesh /\ (1 <= n_bottom P)%nat) ->
  sumR (map vol_traces mesh) = sumR (map vol_region mesh) ->
  forall P, In P mesh -> n_bottom P = 1%nat /\ forall x, xl P < x < xr P -> single_cover_at P x.
Proof.
  intros mesh Hf Hc [P1 [HP1 Hb1]] Hvol.
  apply coverage_1d_bottoms; [exact Hf| |exact Hvol].
  destruct mesh as [|P0 ms]; [contradiction|].
  intros P HP. rewrite (chain_same_depth ms P0 Hc Hf P HP).
  rewrite <- (chain_same_depth ms P0 Hc Hf P1 HP1). exact Hb1.
Qed.

(** With the lateral step, the bottom check and at most one bottom face over
    a piece (checks 2/3), the volume check is not needed: the number of
    sheets is the same over every piece, >= 1 and <= 1.  (The volume check is
    then an independent guard; the same holds of the general argument, where
    the crack check makes m(p) <= 1.) *)
Theorem coverage_1d_no_volume : forall mesh : list piece,
  (forall P, In P mesh -> piece_faces P) ->
  chain mesh ->
  (exists P, In P mesh /\ (1 <= n_bottom P)%nat) ->
  (forall P, In P mesh -> (n_bottom P <= 1)%nat) ->
  forall P, In P mesh -> n_bottom P = 1%nat /\ forall x, xl P < x < xr P -> single_cover_at P x.
Proof.
  intros mesh Hf Hc [P1 [HP1 Hb1]] Hle P HP.
  destruct mesh as [|P0 ms]; [contradiction|].
  assert (Hnb : n_bottom P = 1%nat).
  { pose proof (Hle P HP). rewrite (chain_same_depth ms P0 Hc Hf P HP) in *.
    rewrite <- (chain_same_depth ms P0 Hc Hf P1 HP1) in *. lia. }
  split; [exact Hnb|]. apply piece_single_cover; [apply Hf; exact HP|exact Hnb].
Qed.

(* ------------------------------------------------------------------ *)
(** * The area of a triangle from its vertical sections *)

(** A triangle with vertices (x1, t1), (x2, t2), (x3, t3), x1 < x2 < x3,
    crosses the pieces [x1, x2] and [x2, x3]; its vertical section has length
    0 at x1 and x3 and |t2 - t13(x2)| at x2 (t13 the edge from vertex 1 to
    vertex 3).  The two trapezoids add up to the exact area |det| / 2 that the
    certifier sums (a vertical edge, x1 = x2 or x2 = x3, is the case of one
    piece, with one trapezoid; it is the same identity with that piece's
    width zero). *)
Theorem triangle_area_by_sections : forall x1 t1 x2 t2 x3 t3, x1 < x3 ->
  let t13 := t1 + (t3 - t1) * ((x2 - x1) / (x3 - x1)) in
  (x2 - x1) * (0 + Rabs (t2 - t13)) / 2 + (x3 - x2) * (Rabs (t2 - t13) + 0) / 2 =
  Rabs ((x2 - x1) * (t3 - t1) - (x3 - x1) * (t2 - t1)) / 2.
Proof.
  intros x1 t1 x2 t2 x3 t3 H t13.
  replace ((x2 - x1) * (t3 - t1) - (x3 - x1) * (t2 - t1)) with ((x3 - x1) * - (t2 - t13))
    by (unfold t13; field; lra).
  rewrite Rabs_mult, Rabs_Ropp, (Rabs_right (x3 - x1)) by lra. field.
Qed.

(* ------------------------------------------------------------------ *)
(** * Traces are the vertical sections of the triangles *)

(** (x, t) lies in the closed triangle p1 p2 p3 (convex combination). *)
Definition in_triangle (p1 p2 p3 : R * R) (x t : R) : Prop :=
  exists l1 l2 l3, 0 <= l1 /\ 0 <= l2 /\ 0 <= l3 /\ l1 + l2 + l3 = 1 /\
    x = l1 * fst p1 + l2 * fst p2 + l3 * fst p3 /\ t = l1 * snd p1 + l2 * snd p2 + l3 * snd p3.

(** A triangle over a piece has two vertices at one end and one at the
    other.  Two at the left end, (xl, s1) below (xl, s2), one at (xr, s3): its
    section at xl < x < xr is [edge 1-3, edge 2-3]. *)
Theorem triangle_section_left : forall xl xr s1 s2 s3 x t, xl < xr -> s1 < s2 -> xl < x < xr ->
  (in_triangle (xl, s1) (xl, s2) (xr, s3) x t <->
   aff xl xr s1 s3 x <= t <= aff xl xr s2 s3 x).
Proof.
  intros xl xr s1 s2 s3 x t Hlr Hs Hx. unfold in_triangle, aff. simpl. split.
  - intros [l1 [l2 [l3 [H1 [H2 [H3 [Hsum [Ex Et]]]]]]]].
    assert (El1 : l1 = 1 - l2 - l3) by lra. subst l1.
    replace ((x - xl) / (xr - xl)) with l3 by (rewrite Ex; field; lra).
    rewrite Et. split; nra.
  - intros [Hlo Hhi]. set (w := (x - xl) / (xr - xl)) in *.
    pose proof (aff_weight xl xr x Hlr Hx) as Hw. fold w in Hw.
    set (l2 := (t - (s1 + (s3 - s1) * w)) / (s2 - s1)).
    assert (Hl2 : l2 * (s2 - s1) = t - (s1 + (s3 - s1) * w)) by (unfold l2; field; lra).
    assert (0 <= l2) by (unfold l2; apply Rmult_le_pos; [lra|left; apply Rinv_0_lt_compat; lra]).
    exists (1 - w - l2), l2, w. split; [nra|]. split; [lra|]. split; [lra|]. split; [lra|].
    split; [unfold w; field; lra|]. nra.
Qed.

(** One vertex at the left end, (xl, s3), two at the right end, (xr, s1)
    below (xr, s2): its section at xl < x < xr is [edge 3-1, edge 3-2]. *)
Theorem triangle_section_right : forall xl xr s1 s2 s3 x t, xl < xr -> s1 < s2 -> xl < x < xr ->
  (in_triangle (xl, s3) (xr, s1) (xr, s2) x t <->
   aff xl xr s3 s1 x <= t <= aff xl xr s3 s2 x).
Proof.
  intros xl xr s1 s2 s3 x t Hlr Hs Hx. unfold in_triangle, aff. simpl. split.
  - intros [l3 [l1 [l2 [H3 [H1 [H2 [Hsum [Ex Et]]]]]]]].
    assert (El3 : l3 = 1 - l1 - l2) by lra. subst l3.
    replace ((x - xl) / (xr - xl)) with (l1 + l2) by (rewrite Ex; field; lra).
    rewrite Et. split; nra.
  - intros [Hlo Hhi]. set (w := (x - xl) / (xr - xl)) in *.
    pose proof (aff_weight xl xr x Hlr Hx) as Hw. fold w in Hw.
    assert (Hw0 : 0 < w) by lra.
    set (l2 := (t - (s3 + (s1 - s3) * w)) / (s2 - s1)).
    assert (Hl2 : l2 * (s2 - s1) = t - (s3 + (s1 - s3) * w)) by (unfold l2; field; lra).
    assert (0 <= l2) by (unfold l2; apply Rmult_le_pos; [lra|left; apply Rinv_0_lt_compat; lra]).
    exists (1 - w), (w - l2), l2. split; [lra|]. split; [nra|]. split; [lra|]. split; [lra|].
    split; [unfold w; field; lra|]. nra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Examples *)

(** The tent mesh: domain [0, 2] with vertices 0, 1, 2 (Model.path_mesh 2),
    flat bottom front 0, top 1, three tents: at vertex 1 (apex 1), then at
    vertex 0 and at vertex 2 (apex 1).  Model.tent_mesh lists its four
    triangles (vertex, time): *)
Example three_tents :
  tent_mesh (path_mesh 2) (fun _ => 0) [(1%nat, 1); (0%nat, 1); (2%nat, 1)] =
  [ [(1%nat, 1); (0%nat, 0); (1%nat, 0)];     (* A: tent 1, over [0, 1] *)
    [(1%nat, 1); (1%nat, 0); (2%nat, 0)];     (* B: tent 1, over [1, 2] *)
    [(0%nat, 1); (0%nat, 0); (1%nat, 1)];     (* C: tent 0 *)
    [(2%nat, 1); (1%nat, 1); (2%nat, 0)] ].   (* D: tent 2 *)
Proof. reflexivity. Qed.

(** Vertex v of path_mesh sits at x = v.  Piece [0, 1]: edge 0 = (0,0)-(1,0)
    (bottom), edge 1 = (0,0)-(1,1) (interior: the top of A, the bottom of C),
    edge 2 = (0,1)-(1,1) (top); traces A = (0, 1), C = (1, 2).  Piece [1, 2]:
    edge 0 = (1,0)-(2,0) (bottom), edge 1 = (1,1)-(2,0) (interior: the top of
    B, the bottom of D), edge 2 = (1,1)-(2,1) (top); traces B = (0, 1),
    D = (1, 2).  (The vertical edges (0,0)-(0,1) and (2,0)-(2,1) are lateral,
    (1,0)-(1,1) is interior between A and B; none crosses a strip.) *)
Definition P1 : piece := mk_piece 0 1 0 0 1 1 [0; 1; 2]%nat
  (fun f => match f with O => 0 | S O => 0 | _ => 1 end)
  (fun f => match f with O => 0 | _ => 1 end)
  (fun f => match f with O => Bottom | S O => Interior | _ => Top end)
  [(0, 1); (1, 2)]%nat.

Definition P2 : piece := mk_piece 1 2 0 0 1 1 [0; 1; 2]%nat
  (fun f => match f with O => 0 | _ => 1 end)
  (fun f => match f with O => 0 | S O => 0 | _ => 1 end)
  (fun f => match f with O => Bottom | S O => Interior | _ => Top end)
  [(0, 1); (1, 2)]%nat.

(** The traces of P1 and P2 are the vertical sections of the four triangles
    of [three_tents] (vertex v at x = v), listed in the order the section
    lemmas take them. *)
Example tents_traces_are_sections :
  (forall x t, 0 < x < 1 ->   (* A = (0,0) (1,0) (1,1): trace (0, 1) of P1 *)
     (in_triangle (0, 0) (1, 0) (1, 1) x t <-> ev P1 0 x <= t <= ev P1 1 x)) /\
  (forall x t, 0 < x < 1 ->   (* C = (0,0) (0,1) (1,1): trace (1, 2) of P1 *)
     (in_triangle (0, 0) (0, 1) (1, 1) x t <-> ev P1 1 x <= t <= ev P1 2 x)) /\
  (forall x t, 1 < x < 2 ->   (* B = (1,0) (1,1) (2,0): trace (0, 1) of P2 *)
     (in_triangle (1, 0) (1, 1) (2, 0) x t <-> ev P2 0 x <= t <= ev P2 1 x)) /\
  (forall x t, 1 < x < 2 ->   (* D = (1,1) (2,0) (2,1): trace (1, 2) of P2 *)
     (in_triangle (1, 1) (2, 0) (2, 1) x t <-> ev P2 1 x <= t <= ev P2 2 x)).
Proof.
  unfold ev; simpl. split; [|split; [|split]]; intros x t Hx.
  - apply triangle_section_right; lra.
  - apply triangle_section_left; lra.
  - apply triangle_section_left; lra.
  - apply triangle_section_right; lra.
Qed.

Ltac nodup_nat := repeat (constructor; [simpl; intuition lia|]); constructor.

Ltac piece_faces_tac :=
  unfold piece_faces; simpl;
  split; [lra|]; split; [lra|]; split; [lra|];
  split; [nodup_nat|];
  split; [intros tr Htr; simpl in Htr; repeat destruct Htr as [<-|Htr]; try contradiction; simpl; tauto|];
  split;
  [ intros tr x Htr Hx; simpl in Htr; repeat destruct Htr as [<-|Htr]; try contradiction;
    unfold ev, aff; simpl; simpl in Hx;
    match goal with |- context [(x - ?a) / (?b - ?a)] =>
      pose proof (aff_weight a b x ltac:(lra) Hx); set (w := (x - a) / (b - a)) in * end;
    lra
  | intros f Hf; simpl in Hf; repeat destruct Hf as [<-|Hf]; try contradiction;
    unfold edge_ok, uses_lower, uses_upper; simpl; repeat split; reflexivity ].

Lemma P1_faces : piece_faces P1. Proof. piece_faces_tac. Qed.
Lemma P2_faces : piece_faces P2. Proof. piece_faces_tac. Qed.

Definition tents_mesh : list piece := [P1; P2].

Lemma tents_volume : sumR (map vol_traces tents_mesh) = sumR (map vol_region tents_mesh).
Proof. unfold vol_traces, vol_region, trap. simpl. lra. Qed.

Lemma tents_hyps :
  (forall P, In P tents_mesh -> piece_faces P) /\
  (forall P, In P tents_mesh -> (n_bottom P <= 1)%nat).
Proof.
  split; intros P HP; simpl in HP; repeat destruct HP as [<-|HP]; try contradiction;
    try apply P1_faces; try apply P2_faces; unfold n_bottom; simpl; lia.
Qed.

Ltac not_endpoint :=
  unfold endpoint, segs, ev, aff, lo, hi; simpl;
  intros [H|H]; repeat destruct H as [H|H]; try contradiction; lra.

Ltac decide_Rltb :=
  repeat match goal with |- context [Rltb ?a ?b] =>
    let E := fresh "E" in destruct (Rltb a b) eqn:E;
    [apply Rltb_spec in E; try lra | assert (~ a < b) by (rewrite <- Rltb_spec; congruence); try lra]
  end.

(** Conformity at the vertical edges over the interior vertex x = 1: the only
    vertical edge there, (1,0)-(1,1), is the right section of A and the left
    section of B. *)
Lemma tents_chain : chain tents_mesh.
Proof.
  simpl. split; [|exact I]. unfold adjacent, right_sections, left_sections. simpl.
  split; [reflexivity|]. split; [reflexivity|]. split; [reflexivity|].
  decide_Rltb. simpl. apply Permutation_refl.
Qed.

(** The conclusion of [coverage_1d_domain] on the line x = 1/2: one bottom
    face, t = 1/4 (inside the trace [0, 1/2] of A) and t = 3/4 (inside the
    trace [1/2, 1] of C) are in exactly one trace each, and every t in [0, 1]
    is in a closed trace. *)
Example tents_single_cover :
  n_bottom P1 = 1%nat /\ depth (segs P1 (1/2)) (1/4) = 1%nat /\
  (forall t, 0 <= t <= 1 -> exists s, In s (segs P1 (1/2)) /\ lo s <= t <= hi s) /\
  depth (segs P1 (1/2)) (3/4) = 1%nat.
Proof.
  destruct tents_hyps as [Hf Hb].
  assert (Hbot : exists P, In P tents_mesh /\ (1 <= n_bottom P)%nat)
    by (exists P1; split; [left; reflexivity|unfold n_bottom; simpl; lia]).
  destruct (coverage_1d_domain tents_mesh Hf tents_chain Hbot tents_volume P1 (or_introl eq_refl))
    as [Hnb Hx].
  destruct (Hx (1/2) ltac:(simpl; lra)) as [_ [_ [Hcov [Hin _]]]].
  assert (E0 : tau0 P1 (1/2) = 0) by (unfold tau0, aff; simpl; field).
  assert (E1 : tau1 P1 (1/2) = 1) by (unfold tau1, aff; simpl; field).
  rewrite E0, E1 in *.
  split; [exact Hnb|]. split; [apply Hin; [lra|not_endpoint]|].
  split; [exact Hcov|]. apply Hin; [lra|not_endpoint].
Qed.

(** The crack route gives the same on the line x = 3/2 of the second piece. *)
Example tents_single_cover_cracks : depth (segs P2 (3/2)) (1/4) = 1%nat.
Proof.
  destruct tents_hyps as [Hf Hb].
  destruct (coverage_1d tents_mesh Hf Hb tents_volume P2 (or_intror (or_introl eq_refl)))
    as [_ Hx].
  destruct (Hx (3/2) ltac:(simpl; lra)) as [_ [_ [_ [Hin _]]]].
  apply Hin.
  - unfold tau0, tau1, aff; simpl. split; field_simplify; lra.
  - not_endpoint.
Qed.

(** The depth is really computed from the traces: on x = 1/2 they are
    [0, 1/2] (A) and [1/2, 1] (C). *)
Example tents_traces_at_half : segs P1 (1/2) = [(0, 1/2); (1/2, 1)].
Proof.
  unfold segs, ev, aff. simpl.
  replace ((1/2 - 0) / (1 - 0)) with (1/2) by field.
  f_equal; [|f_equal]; (f_equal; [ring|ring]).
Qed.

(** [coverage_1d_bottoms] and [coverage_1d_no_volume] on the same mesh: both
    give one sheet over P2. *)
Example tents_other_routes : n_bottom P2 = 1%nat /\ depth (segs P2 (3/2)) (3/4) = 1%nat.
Proof.
  destruct tents_hyps as [Hf Hb].
  assert (Hge : forall P, In P tents_mesh -> (1 <= n_bottom P)%nat)
    by (intros P HP; simpl in HP; repeat destruct HP as [<-|HP]; try contradiction;
        unfold n_bottom; simpl; lia).
  split.
  - exact (proj1 (coverage_1d_bottoms tents_mesh Hf Hge tents_volume P2 (or_intror (or_introl eq_refl)))).
  - destruct (coverage_1d_no_volume tents_mesh Hf tents_chain
                (ex_intro _ P1 (conj (or_introl eq_refl) (Hge P1 (or_introl eq_refl)))) Hb
                P2 (or_intror (or_introl eq_refl))) as [_ Hx].
    destruct (Hx (3/2) ltac:(simpl; lra)) as [_ [_ [_ [Hin _]]]].
    apply Hin.
    + unfold tau0, tau1, aff; simpl. split; field_simplify; lra.
    + not_endpoint.
Qed.

(* ---- Rejected meshes ---- *)

(** Two stacked copies of the tiling of [0, 1] (unwelded: edges 0-2 and 3-5
    are distinct faces at the same places).  Every face condition of a piece
    holds (each copy is conforming on its own), but two bottom faces cross
    every line: the depth is 2 and the area is twice the region's, so the
    volume check rejects it (and so does the crack check: edges 0 and 3 are
    boundary faces in one line that overlap). *)
Definition P_double : piece := mk_piece 0 1 0 0 1 1 [0; 1; 2; 3; 4; 5]%nat
  (fun f => match f with O => 0 | S O => 0 | S (S O) => 1 | S (S (S O)) => 0
                       | S (S (S (S O))) => 0 | _ => 1 end)
  (fun f => match f with O => 0 | S (S (S O)) => 0 | _ => 1 end)
  (fun f => match f with O => Bottom | S (S (S O)) => Bottom | S O => Interior
                       | S (S (S (S O))) => Interior | _ => Top end)
  [(0, 1); (1, 2); (3, 4); (4, 5)]%nat.

Lemma P_double_faces : piece_faces P_double. Proof. piece_faces_tac. Qed.

Example double_rejected :
  n_bottom P_double = 2%nat /\ depth (segs P_double (1/2)) (1/4) = 2%nat /\
  vol_traces P_double = 2 * vol_region P_double /\ vol_region P_double <> 0.
Proof.
  assert (Hnb : n_bottom P_double = 2%nat) by reflexivity.
  split; [exact Hnb|]. split.
  - destruct (piece_depth P_double P_double_faces (1/2) ltac:(simpl; lra) (1/4)) as [H _].
    + not_endpoint.
    + rewrite <- Hnb. apply H. unfold tau0, tau1, aff; simpl. split; field_simplify; lra.
  - rewrite (piece_volume P_double P_double_faces), Hnb. split; [simpl; ring|].
    pose proof (vol_region_pos P_double P_double_faces). lra.
Qed.

(** The empty piece over [1, 2]: no edges and no triangles.  Its face
    conditions hold vacuously. *)
Definition P_empty : piece := mk_piece 1 2 0 0 1 1 [] (fun _ => 0) (fun _ => 0) (fun _ => Interior) [].

Lemma P_empty_faces : piece_faces P_empty.
Proof.
  unfold piece_faces; simpl. repeat split; try lra; try constructor; intros; contradiction.
Qed.

(** The volume check is needed: [P1; P_empty] passes every face condition and
    n_bottom <= 1, its area (1) is not the region's (2), and nothing covers
    the line x = 3/2. *)
Example volume_needed :
  (forall P, In P [P1; P_empty] -> piece_faces P /\ (n_bottom P <= 1)%nat) /\
  sumR (map vol_traces [P1; P_empty]) <> sumR (map vol_region [P1; P_empty]) /\
  depth (segs P_empty (3/2)) (1/2) = 0%nat.
Proof.
  split; [|split].
  - intros P HP; simpl in HP; repeat destruct HP as [<-|HP]; try contradiction;
      (split; [apply P1_faces || apply P_empty_faces | unfold n_bottom; simpl; lia]).
  - unfold vol_traces, vol_region, trap. simpl. lra.
  - reflexivity.
Qed.

(** The bound n_bottom <= 1 (the crack / conformity check) is needed too:
    [P_double; P_empty] passes every face condition and the volume check
    (2 * 1 + 0 = 1 + 1), yet the line x = 1/2 is covered twice and the line
    x = 3/2 not at all.  (In a real mesh the certifier also sees the vertical
    boundary edges at x = 1 of the double layer: open-boundary faces; the
    piece model does not carry them, the crack check stands in for them.) *)
Example bottom_bound_needed :
  (forall P, In P [P_double; P_empty] -> piece_faces P) /\
  sumR (map vol_traces [P_double; P_empty]) = sumR (map vol_region [P_double; P_empty]) /\
  depth (segs P_double (1/2)) (1/4) = 2%nat /\ depth (segs P_empty (3/2)) (1/2) = 0%nat.
Proof.
  split; [|split; [|split]].
  - intros P HP; simpl in HP; repeat destruct HP as [<-|HP]; try contradiction;
      [apply P_double_faces | apply P_empty_faces].
  - unfold vol_traces, vol_region, trap. simpl. lra.
  - apply double_rejected.
  - reflexivity.
Qed.

(** ... and the lateral condition rejects it: the double layer has two
    vertical edges at x = 1 on its right, the empty piece none on its left. *)
Example double_empty_not_chain : ~ chain [P_double; P_empty].
Proof.
  simpl. intros [[_ [_ [_ Hperm]]] _].
  unfold right_sections, left_sections in Hperm. simpl in Hperm.
  revert Hperm. decide_Rltb. simpl. intro Hperm.
  apply Permutation_sym, Permutation_nil in Hperm. discriminate.
Qed.

