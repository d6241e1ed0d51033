(* Lemma2_ConeSatisfaction.v -- Lemma 2 (alpha() satisfaction) of Ungor & Sheffer.

   Two results.

   (A) The CORRECTED statement, the one the kernel guarantees
       ([lemma2_corrected], [apex_is_largest], and the concrete 2D form
       [lemma2_corrected_2d]).
       A tent at base p has one new face (e, p') per facet e of its star.
       The face's gradient is affine in the apex time t (ApexFormula.v,
       [grad2_affine]); it must satisfy the constraint at EVERY one of its
       vertices, including the apex p' itself, whose constraint value s' is
       the field evaluated at (x_p, t) (the kernel re-evaluates it at the
       final apex and checks exactly; here it is a fixed number per face).
       Let Tmax(e) be the largest time at which face e is causal at all its
       vertices.  The apex is t* = min(T, min_e Tmax(e)).  Then, provided
       some time t_lo <= t* makes every face causal (e.g. t_lo = tau(p): the
       old faces (e, p) are causal, also for s'), EVERY tent face is causal at
       ALL its vertices at t*: lowering a face from Tmax(e) to t* keeps it
       causal by convexity (ApexFormula.affine_sq_convex).  And t* is the
       largest such time.  In 2D with Tmax(e) = T_e computed from ApexFormula
       with s = min of the three vertex constraints, this is
       [lemma2_corrected_2d]; combined with Lemma 1 (acute elements, legal
       base, |grad phi_e| < s) it gives [lemma2_tent_2d]: the apex is
       strictly above tau(p) and every new face is causal at all its
       vertices.

   (B) The LITERAL statement of the paper is FALSE ([paper_lemma2_false]).
       [paper_lemma2_1d] is the paper's Lemma 2 in 1D x TIME for a field that
       does not depend on time (a special case of alpha(x, theta)):
       s = tan(alpha) bounded in [s0, s1] with s0 > 0, c-Lipschitz,
       Delta * c < 1 (Delta = largest distance between adjacent nodes), legal
       base, causal front, apex built from the cones on e only
       (t = min over the neighbours q of tau(q) + s(q) |x_p - x_q|); the
       claimed conclusion: the new faces satisfy the constraint at p'.
       Counterexample: nodes -1, 0, 1, p = 0, flat front tau = 0,
       s(x) = 1 + min(|x|, 1) / 100 (so s(q) = 101/100 at both neighbours,
       s(p) = 1), c = 1/100, Delta = 1, Delta * c = 1/100 < 1.  The apex is
       t = 101/100, each new face has slope 101/100 in absolute value,
       > 1 = s(p').
       We also check the hypotheses in the paper's own terms:
       alpha(x) = atan(s(x)) is (1/100)-Lipschitz, PI/4 <= alpha <= atan(101/100)
       < PI/2 ([counterexample_alpha_hypotheses]). *)

Require Import Reals Lra Psatz List.
Require Import Tents.ApexFormula Tents.Lemma1_Validity.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * (A) the corrected statement *)

(** A new face (e, p'): gradient g(t) = (ax + t bx, ay + t by) and the
    constraint values at its vertices (those of e's vertices and s' at p'). *)
Record face := mkFace { fax : R; fay : R; fbx : R; fby : R; fsv : list R }.

Definition grad_sq (f : face) (t : R) : R :=
  (fax f + t * fbx f) ^ 2 + (fay f + t * fby f) ^ 2.

Definition causal_face (f : face) (t : R) : Prop :=
  forall sv, In sv (fsv f) -> grad_sq f t <= sv ^ 2.

Definition largest_causal (f : face) (tm : R) : Prop :=
  causal_face f tm /\ forall t, causal_face f t -> t <= tm.

(** lowering preserves causality (convexity, at every vertex) *)
Lemma causal_face_convex :
  forall f ta tb t, causal_face f ta -> causal_face f tb -> ta <= t <= tb ->
    causal_face f t.
Proof.
  intros f ta tb t Ha Hb Ht sv Hsv. unfold grad_sq.
  apply (affine_sq_convex _ _ _ _ _ ta tb t); [apply Ha|apply Hb|]; auto.
Qed.

Definition apex (T : R) (Tmax : face -> R) (star : list face) : R :=
  fold_right Rmin T (map Tmax star).

Lemma apex_le_T : forall T Tmax star, apex T Tmax star <= T.
Proof.
  intros T Tmax star. unfold apex. induction star as [|f star IH]; simpl.
  - lra.
  - pose proof (Rmin_r (Tmax f) (fold_right Rmin T (map Tmax star))). lra.
Qed.

Lemma apex_le_Tmax : forall T Tmax star f, In f star -> apex T Tmax star <= Tmax f.
Proof.
  intros T Tmax star f Hin. unfold apex. induction star as [|g star IH]; simpl in *.
  - contradiction.
  - destruct Hin as [E|Hin].
    + subst. apply Rmin_l.
    + pose proof (Rmin_r (Tmax g) (fold_right Rmin T (map Tmax star))).
      specialize (IH Hin). lra.
Qed.

Lemma apex_glb :
  forall T Tmax star t, t <= T -> (forall f, In f star -> t <= Tmax f) ->
    t <= apex T Tmax star.
Proof.
  intros T Tmax star t HT Hf. unfold apex. induction star as [|g star IH]; simpl.
  - exact HT.
  - apply Rmin_glb.
    + apply Hf. left. reflexivity.
    + apply IH. intros f Hin. apply Hf. right. exact Hin.
Qed.

Theorem lemma2_corrected :
  forall (T t_lo : R) (Tmax : face -> R) (star : list face),
    (forall f, In f star -> largest_causal f (Tmax f)) ->
    (forall f, In f star -> causal_face f t_lo) ->
    t_lo <= apex T Tmax star ->
    forall f, In f star -> causal_face f (apex T Tmax star).
Proof.
  intros T t_lo Tmax star Hmax Hlo Hle f Hin.
  apply (causal_face_convex f t_lo (Tmax f)).
  - apply Hlo, Hin.
  - apply (Hmax f Hin).
  - split; [exact Hle| apply apex_le_Tmax; exact Hin].
Qed.

(** the apex is the largest time (below the cap T) at which the whole tent
    is causal *)
Theorem apex_is_largest :
  forall (T t : R) (Tmax : face -> R) (star : list face),
    (forall f, In f star -> largest_causal f (Tmax f)) ->
    t <= T -> (forall f, In f star -> causal_face f t) ->
    t <= apex T Tmax star.
Proof.
  intros T t Tmax star Hmax HT Hc. apply apex_glb; [exact HT|].
  intros f Hin. apply (proj2 (Hmax f Hin)). apply Hc, Hin.
Qed.

(** ** The concrete 2D form, with the faces and apexes of ApexFormula.v *)

(** A facet e = (q1, q2) of the star of p = (xp, yp): coordinates, front
    times, and the constraints s1, s2 at q1, q2. *)
Record facet2 := mkFacet2 {
  ex1 : R; ey1 : R; ex2 : R; ey2 : R; et1 : R; et2 : R; es1 : R; es2 : R }.

Section Concrete2D.
  Variables xp yp sp T : R.   (* sp: the constraint at the apex p' *)

  Definition smin (e : facet2) := Rmin (es1 e) (Rmin (es2 e) sp).

  Definition face_causal_all (e : facet2) (t : R) : Prop :=
    causal2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) (es1 e) t /\
    causal2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) (es2 e) t /\
    causal2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) sp t.

  Definition Te (e : facet2) : R :=
    T_e (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) (smin e).

  Definition apex2 (star : list facet2) : R := fold_right Rmin T (map Te star).

  Lemma apex2_le_Te : forall star e, In e star -> apex2 star <= Te e.
  Proof.
    intros star e Hin. unfold apex2. induction star as [|g star IH]; simpl in *.
    - contradiction.
    - destruct Hin as [E|Hin].
      + subst. apply Rmin_l.
      + pose proof (Rmin_r (Te g) (fold_right Rmin T (map Te star))).
        specialize (IH Hin). lra.
  Qed.

  Theorem lemma2_corrected_2d :
    forall (taup : R) (star : list facet2),
      0 <= sp ->
      (forall e, In e star ->
         det (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp <> 0 /\
         0 <= es1 e /\ 0 <= es2 e /\
         gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e) <= (smin e) ^ 2 /\
         face_causal_all e taup) ->
      taup <= apex2 star ->
      forall e, In e star -> face_causal_all e (apex2 star).
  Proof.
    intros taup star Hsp Hstar Hle e Hin.
    destruct (Hstar e Hin) as [Hd [H1 [H2 [HG Hold]]]].
    assert (Hs0 : 0 <= smin e).
    { unfold smin. apply Rmin_glb; [exact H1|apply Rmin_glb; assumption]. }
    unfold face_causal_all.
    rewrite (causal_all_vertices _ _ _ _ _ _ _ _ _ _ _ _ H1 H2 Hsp).
    unfold face_causal_all in Hold.
    rewrite (causal_all_vertices _ _ _ _ _ _ _ _ _ _ _ _ H1 H2 Hsp) in Hold.
    fold (smin e) in Hold |- *.
    destruct (apex_is_largest_causal _ _ _ _ _ _ _ _ Hd (smin e) Hs0 HG) as [Hmax _].
    apply (causal2_convex _ _ _ _ _ _ _ _ Hd (smin e) taup (Te e)); auto.
    split; [exact Hle| apply apex2_le_Te; exact Hin].
  Qed.

  Theorem apex2_is_largest :
    forall (t : R) (star : list facet2),
      0 <= sp ->
      (forall e, In e star ->
         det (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp <> 0 /\
         0 <= es1 e /\ 0 <= es2 e /\
         gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e) <= (smin e) ^ 2) ->
      t <= T -> (forall e, In e star -> face_causal_all e t) ->
      t <= apex2 star.
  Proof.
    intros t star Hsp Hstar HT Hc. unfold apex2. induction star as [|g star IH]; simpl.
    - exact HT.
    - apply Rmin_glb.
      + destruct (Hstar g (or_introl eq_refl)) as [Hd [H1 [H2 HG]]].
        assert (Hs0 : 0 <= smin g).
        { unfold smin. apply Rmin_glb; [exact H1|apply Rmin_glb; assumption]. }
        destruct (apex_is_largest_causal _ _ _ _ _ _ _ _ Hd (smin g) Hs0 HG) as [_ Hlarge].
        apply Hlarge. specialize (Hc g (or_introl eq_refl)). unfold face_causal_all in Hc.
        rewrite (causal_all_vertices _ _ _ _ _ _ _ _ _ _ _ _ H1 H2 Hsp) in Hc. exact Hc.
      + apply IH.
        * intros e Hin. apply Hstar. right. exact Hin.
        * intros e Hin. apply Hc. right. exact Hin.
  Qed.
  (** Lemma 1 + Lemma 2 together: on acute elements with a legal base, the
      tent is strictly higher than its base AND every new face is causal
      at all its vertices. *)
  Theorem lemma2_tent_2d :
    forall (taup : R) (star : list facet2),
      0 <= sp -> taup < T ->
      (forall e, In e star ->
         det (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp <> 0 /\
         0 <= es1 e /\ 0 <= es2 e /\
         acute (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp /\
         taup <= et1 e /\ taup <= et2 e /\
         gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e) < (smin e) ^ 2 /\
         face_causal_all e taup) ->
      taup < apex2 star /\ forall e, In e star -> face_causal_all e (apex2 star).
  Proof.
    intros taup star Hsp HT Hstar.
    assert (Habove : taup < apex2 star).
    { unfold apex2. induction star as [|g star IH]; simpl; [exact HT|].
      apply Rmin_glb_lt.
      - destruct (Hstar g (or_introl eq_refl)) as [Hd [_ [_ [Hac [Hl1 [Hl2 [HG _]]]]]]].
        destruct (apex_above_base _ _ _ _ _ _ _ _ taup (smin g) Hd Hl1 Hl2 Hac HG) as [A B].
        unfold Te. lra.
      - apply IH. intros e Hin. apply Hstar. right. exact Hin. }
    split; [exact Habove|].
    apply (lemma2_corrected_2d taup star Hsp); [|lra].
    intros e Hin. destruct (Hstar e Hin) as [Hd [H1 [H2 [_ [_ [_ [HG Hc]]]]]]].
    refine (conj Hd (conj H1 (conj H2 (conj _ Hc)))). lra.
  Qed.
End Concrete2D.

(* ------------------------------------------------------------------ *)
(** * (B) the paper's literal statement is false *)

(** The paper's Lemma 2 in 1D x TIME, for an interior base p with neighbours
    xl < xp < xr, for a time-independent field s = tan(alpha). *)
Definition paper_lemma2_1d : Prop :=
  forall (s : R -> R) (c s0 s1 xl xp xr taul taup taur : R),
    0 < s0 -> (forall x, s0 <= s x <= s1) ->
    0 < c -> (forall x y, Rabs (s x - s y) <= c * Rabs (x - y)) ->
    xl < xp < xr ->
    Rmax (xp - xl) (xr - xp) * c < 1 ->                  (* Delta < 1/c *)
    taup <= taul -> taup <= taur ->                       (* legal base *)
    Rabs (taul - taup) <= Rmin (s xl) (s xp) * (xp - xl) -> (* causal front *)
    Rabs (taur - taup) <= Rmin (s xr) (s xp) * (xr - xp) ->
    let t := Rmin (taul + s xl * (xp - xl)) (taur + s xr * (xr - xp)) in
    ((t - taul) / (xp - xl)) ^ 2 <= (s xp) ^ 2 /\
    ((t - taur) / (xr - xp)) ^ 2 <= (s xp) ^ 2.

(** the counterexample field *)
Definition s_cex (x : R) : R := 1 + Rmin (Rabs x) 1 / 100.

Lemma s_cex_bounds : forall x, 1 <= s_cex x <= 101 / 100.
Proof.
  intro x. unfold s_cex, Rmin. pose proof (Rabs_pos x).
  destruct (Rle_dec (Rabs x) 1); lra.
Qed.

Lemma s_cex_lipschitz : forall x y, Rabs (s_cex x - s_cex y) <= 1 / 100 * Rabs (x - y).
Proof.
  intros x y. unfold s_cex.
  pose proof (Rabs_triang_inv x y) as H1.
  pose proof (Rabs_triang_inv y x) as H2.
  rewrite (Rabs_minus_sym y x) in H2.
  pose proof (Rabs_pos x). pose proof (Rabs_pos y).
  unfold Rmin. destruct (Rle_dec (Rabs x) 1); destruct (Rle_dec (Rabs y) 1);
  unfold Rabs at 1; destruct Rcase_abs; lra.
Qed.

Lemma s_cex_values : s_cex (-1) = 101 / 100 /\ s_cex 0 = 1 /\ s_cex 1 = 101 / 100.
Proof.
  unfold s_cex, Rmin, Rabs.
  repeat split; repeat destruct Rcase_abs; repeat destruct Rle_dec; lra.
Qed.

(** the counterexample satisfies the paper's hypotheses ... *)
Theorem counterexample_hypotheses :
  let s := s_cex in
  let c := 1 / 100 in
  let xl := -1 in let xp := 0 in let xr := 1 in
  let taul := 0 in let taup := 0 in let taur := 0 in
  0 < 1 /\ (forall x, 1 <= s x <= 101 / 100) /\
  0 < c /\ (forall x y, Rabs (s x - s y) <= c * Rabs (x - y)) /\
  xl < xp < xr /\
  Rmax (xp - xl) (xr - xp) * c < 1 /\
  taup <= taul /\ taup <= taur /\
  Rabs (taul - taup) <= Rmin (s xl) (s xp) * (xp - xl) /\
  Rabs (taur - taup) <= Rmin (s xr) (s xp) * (xr - xp).
Proof.
  cbv zeta. destruct s_cex_values as [Hl [Hp Hr]].
  repeat split; try lra.
  - apply s_cex_bounds.
  - apply s_cex_bounds.
  - apply s_cex_lipschitz.
  - unfold Rmax. destruct Rle_dec; lra.
  - replace (0 - 0) with 0 by ring. rewrite Rabs_R0, Hl, Hp. unfold Rmin. destruct Rle_dec; lra.
  - replace (0 - 0) with 0 by ring. rewrite Rabs_R0, Hr, Hp. unfold Rmin. destruct Rle_dec; lra.
Qed.

(** ... and violates the conclusion: the apex from the neighbours' cones is
    101/100 and both new faces have slope 101/100 > 1 = s(p'). *)
Theorem counterexample_violates :
  let s := s_cex in
  let xl := -1 in let xp := 0 in let xr := 1 in
  let taul := 0 in let taur := 0 in
  let t := Rmin (taul + s xl * (xp - xl)) (taur + s xr * (xr - xp)) in
  t = 101 / 100 /\
  ((t - taul) / (xp - xl)) = 101 / 100 /\ ((t - taur) / (xr - xp)) = 101 / 100 /\
  (s xp) ^ 2 < ((t - taul) / (xp - xl)) ^ 2 /\
  (s xp) ^ 2 < ((t - taur) / (xr - xp)) ^ 2.
Proof.
  cbv zeta. destruct s_cex_values as [Hl [Hp Hr]]. rewrite Hl, Hp, Hr.
  assert (Ht : Rmin (0 + 101 / 100 * (0 - -1)) (0 + 101 / 100 * (1 - 0)) = 101 / 100).
  { unfold Rmin. destruct Rle_dec; lra. }
  rewrite Ht.
  assert (E1 : (101 / 100 - 0) / (0 - -1) = 101 / 100) by field.
  assert (E2 : (101 / 100 - 0) / (1 - 0) = 101 / 100) by field.
  rewrite E1, E2.
  assert (E3 : (101 / 100) ^ 2 = 10201 / 10000) by field.
  rewrite E3. repeat split; lra.
Qed.

Theorem paper_lemma2_false : ~ paper_lemma2_1d.
Proof.
  intro H.
  destruct counterexample_hypotheses as
    [H0 [Hb [Hc [HL [Hx [HD [Hl1 [Hl2 [Hf1 Hf2]]]]]]]]].
  pose proof (H s_cex (1/100) 1 (101/100) (-1) 0 1 0 0 0
                H0 Hb Hc HL Hx HD Hl1 Hl2 Hf1 Hf2) as [Hc1 _].
  destruct counterexample_violates as [_ [_ [_ [V _]]]].
  cbv zeta in Hc1, V. lra.
Qed.

(** The hypotheses in the paper's own terms: alpha = atan o s is Lipschitz
    with the same constant 1/100 (atan is 1-Lipschitz), and
    0 < alpha_0 = PI/4 <= alpha <= alpha_1 = atan(101/100) < PI/2. *)
Lemma atan_lipschitz : forall a b, Rabs (atan b - atan a) <= Rabs (b - a).
Proof.
  intros a b.
  destruct (MVT_abs atan (fun x => / (1 + x ^ 2)) a b) as [c [E _]].
  { intros c _. apply derivable_pt_lim_atan. }
  rewrite E.
  assert (Hc : 0 < 1 + c ^ 2) by (pose proof (pow2_ge_0 c); lra).
  assert (Hi : 0 < / (1 + c ^ 2) <= 1).
  { split; [apply Rinv_0_lt_compat; exact Hc|].
    rewrite <- Rinv_1. apply Rinv_le_contravar; [lra|]. pose proof (pow2_ge_0 c); lra. }
  rewrite (Rabs_pos_eq (/ (1 + c ^ 2))) by lra.
  pose proof (Rabs_pos (b - a)). nra.
Qed.

Theorem counterexample_alpha_hypotheses :
  let alpha := fun x => atan (s_cex x) in
  (forall x y, Rabs (alpha x - alpha y) <= 1 / 100 * Rabs (x - y)) /\
  (forall x, 0 < PI / 4 <= alpha x /\ alpha x <= atan (101 / 100) /\ atan (101 / 100) < PI / 2) /\
  (forall x, tan (alpha x) = s_cex x).
Proof.
  cbv zeta. split; [|split].
  - intros x y. rewrite Rabs_minus_sym.
    apply Rle_trans with (Rabs (s_cex x - s_cex y)).
    + rewrite (Rabs_minus_sym (s_cex x)). apply atan_lipschitz.
    + apply s_cex_lipschitz.
  - intro x. destruct (s_cex_bounds x) as [B1 B2].
    pose proof PI_RGT_0. repeat split.
    + lra.
    + rewrite <- atan_1. destruct (Req_dec 1 (s_cex x)) as [E|E].
      * rewrite <- E. lra.
      * left. apply atan_increasing. lra.
    + destruct (Req_dec (s_cex x) (101/100)) as [E|E].
      * rewrite E. lra.
      * left. apply atan_increasing. lra.
    + pose proof (atan_bound (101/100)). lra.
  - intro x. apply tan_atan.
Qed.
