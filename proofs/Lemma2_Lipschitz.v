(* Lemma2_Lipschitz.v -- what the paper's argument for Lemma 2 does give.

   THE PAPER (Ungor & Sheffer, Section 4, Lemma 2, "alpha() satisfaction"):
     "If the cone constraint function alpha() is Lipschitz and Delta is
      smaller than a given positive constant C, then the tent faces satisfy
      the cone constraint."
   Its proof takes tan(alpha) c-Lipschitz, C = 1/c, Delta = the largest
   distance between adjacent nodes, and the apex p' = the lowest
   intersection of the cone planes P_p(e) built from the cones at the
   vertices of the facets e of star(p) (not at p').  Slopes: a face is
   causal for cone slope s (= tan alpha) iff its time gradient has norm
   <= s.  Lemma2_ConeSatisfaction.v shows the literal statement FALSE
   ([paper_lemma2_false], 1D counterexample s(x) = 1 + min(|x|,1)/100,
   c = 1/100, Delta = 1) and proves the corrected statement
   ([lemma2_corrected], [lemma2_corrected_2d]); this file imports both
   (its examples reuse [s_cex]; [lowered_apex2_is_corrected] meets
   [apex2]) and proves what the paper's argument does give.

   (1) VIOLATION AT MOST c Delta.  Time-independent field s >= 0,
       c-Lipschitz in space; |x_p - x_q| <= Delta for the vertices q of the
       star; causal front (each old face causal at its vertices' cones).
       1D [paper_apex1_slope_bound]: each face of the paper's apex
       t' = min(T, min_q tau_q + s(q)|x_p - x_q|) is causal at its
       neighbour's cone and has |slope| <= s(p) + c Delta;
       [paper_apex1_violation]: |slope| - s(p') <= c Delta (s(p') = s(p)).
       TIGHT: [paper_apex1_tight_on_counterexample], the violation is
       exactly 1/100 = c Delta there.
       2D [paper_apex2_violation]: with t' = min(T, min_e T_e(min(s(q1),
       s(q2)))) (ApexFormula's T_e), every face is causal at s(q1), s(q2)
       and |grad|^2 <= (s(p) + c Delta)^2.  [paper_apex2_example]: the
       counterexample lifted to 2D (|grad| = 101/100 > 1 = s(p')).
       Verdict: the paper's claim WEAKENED -- the faces may violate the
       cone at p', by at most c Delta; no condition on Delta is needed.

   (2) LOWERED APEX (time-independent field): t'' = min(t', the largest
       t <= T with every face causal at s(p)).
       1D [lowered_apex1_causal]: tau(p) <= t'' <= t', every face causal at
       both its vertices (neighbour's cone and the apex's own);
       [lowered_apex1_largest]: t'' is the largest such time <= T;
       [lowering1_binding]: t'' = t', or for the binding neighbour q
       (t'' = tau_q + s(p)|x_p - x_q|) the lowering t' - t'' is at most
       c |x_p - x_q|^2 (<= c Delta |x_p - x_q|); [lowering1_bound]:
       t' - t'' <= c Delta^2, attained on the counterexample
       ([lowered_apex1_on_counterexample]).
       2D [lowered_apex2_causal]: every face causal at its three vertices;
       [lowered_apex2_is_corrected]: t'' = [apex2] of
       Lemma2_ConeSatisfaction (the corrected Lemma 2 with s' = s(p));
       [lowering2_binding]: t'' = t', or for the binding facet e the
       lowering is at most w_e sqrt(s_e^2 - s(p)^2)
       <= w_e sqrt(c Delta (2 s(p) + c Delta)) (w_e the height of p over e);
       [lowered_apex2_example].
       Verdict: the corrected Lemma 2, with the lowering bounded by the
       Lipschitz constant.  Causality of t'' needs only the causal front
       (not Lipschitz, not the legal base); Lemma 1 gives t'' > tau(p).

   (3) TIME-DEPENDENT CONE, the case the paper's proof is about (p and p'
       have the same space position; it uses c ||p - p'||).
       1D [td_apex_causal]: s(x, t) >= s0 > 0, c-Lipschitz in time at p,
       neighbours at distances in [delta, Delta], Delta * c <= 1 (paper:
       Delta < 1/c), legal base below T, causal front.  The EXPLICIT apex
       t' = tau(p) + min(T - tau(p), s0 delta / (1 + c Delta)) is > tau(p),
       <= T, and every new face is causal at the neighbour's cone
       s(q, tau_q) and at the apex's own cone s(p, t').  Delta * c <= 1 is
       used once: for the face going down from p' to a higher neighbour,
       tight at p's old cone.  [td_statement_holds]: the statement as a
       Prop (with also s <= s1, the paper's alpha <= alpha1 < pi/2);
       [td_condition_sharp]: it is FALSE with Delta * c <= k for any
       k > 1 (no apex above tau(p) is causal at its own cone);
       [td_condition_matters]: the condition cannot be dropped;
       [td_example]: s(x, t) = s_cex(x) + 1 - s_cex(t), apex 99/101.
       Verdict: the paper's argument made precise in 1D: it gives the
       EXISTENCE of an apex causal at its own cone (not that the paper's
       apex is), under the paper's condition (even with <= for <), and
       the condition is sharp.
       2D [td2_condition_not_sufficient]: Delta * c < 1 is NOT enough in
       2D: one facet of an acute triangle, a front steep along e
       (|grad phi_e| = 12/13), a field with values in [1/2, 2],
       sqrt(2)/25-Lipschitz in space-time, Delta = 13
       (Delta * c = 13 sqrt 2 / 25 < 1), legal base, causal front -- and no
       apex above tau(p) is causal at its own cone.
       [td2_apex_causal]: what does suffice in 2D: a margin of the front
       over p, c s(p, tau_p) w_e^2 < phi_e(F) - tau_p for every facet e
       (in 1D with a tight front this is c w_e < 1); then the explicit
       apex tau(p) + min(s0/(1+c), T - tau(p),
       min_e 2(phi_e(F) - tau_p - c s(p, tau_p) w_e^2)) is causal at its
       three vertices for every facet.  [td2_example].
       Verdict: in 2D the paper's condition on Delta alone is insufficient;
       a condition on the front is needed.

   Premises are Section hypotheses: the paper's (Lipschitz, alpha >= alpha0
   > 0, Delta, legal base Def. 6) and the modelling ones named there
   (causal front, the slab end T, time-independence in (1), (2)).
   Every proof is closed; only the standard library's reals are assumed. *)

Require Import Reals Lra Psatz List.
Require Import Tents.ApexFormula Tents.Lemma1_Validity Tents.Lemma2_ConeSatisfaction.
Import ListNotations.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Generic facts *)

Lemma abs_le_iff : forall a b, Rabs a <= b <-> - b <= a <= b.
Proof. intros a b. unfold Rabs. destruct (Rcase_abs a); split; intros; lra. Qed.

Lemma div_le_iff : forall a w B, 0 < w -> (a / w <= B <-> a <= B * w).
Proof.
  intros a w B Hw. split; intro H.
  - replace a with (a / w * w) by (field; lra). apply Rmult_le_compat_r; lra.
  - apply (Rmult_le_reg_r w); [exact Hw|].
    replace (a / w * w) with a by (field; lra). exact H.
Qed.

Lemma abs_div : forall a b, Rabs (a / b) = Rabs a / Rabs b.
Proof. intros a b. unfold Rdiv. rewrite Rabs_mult, Rabs_inv. reflexivity. Qed.

Section FoldMin.
  Context {A : Type}.

  Lemma fold_min_le_T : forall (f : A -> R) T l, fold_right Rmin T (map f l) <= T.
  Proof.
    intros f T l. induction l as [|x l IH]; simpl; [lra|].
    pose proof (Rmin_r (f x) (fold_right Rmin T (map f l))). lra.
  Qed.

  Lemma fold_min_le : forall (f : A -> R) T l x, In x l -> fold_right Rmin T (map f l) <= f x.
  Proof.
    intros f T l x Hin. induction l as [|y l IH]; simpl in *; [contradiction|].
    destruct Hin as [E|Hin].
    - subst. apply Rmin_l.
    - pose proof (Rmin_r (f y) (fold_right Rmin T (map f l))). specialize (IH Hin). lra.
  Qed.

  Lemma fold_min_glb : forall (f : A -> R) T l t,
      t <= T -> (forall x, In x l -> t <= f x) -> t <= fold_right Rmin T (map f l).
  Proof.
    intros f T l t HT Hf. induction l as [|y l IH]; simpl; [exact HT|].
    apply Rmin_glb.
    - apply Hf. left. reflexivity.
    - apply IH. intros x Hx. apply Hf. right. exact Hx.
  Qed.

  Lemma fold_min_attained : forall (f : A -> R) T l,
      fold_right Rmin T (map f l) = T \/
      exists x, In x l /\ fold_right Rmin T (map f l) = f x.
  Proof.
    intros f T l. induction l as [|y l IH]; simpl; [left; reflexivity|].
    destruct (Rle_dec (f y) (fold_right Rmin T (map f l))) as [H|H].
    - rewrite Rmin_left by exact H. right. exists y. split; [left; reflexivity|reflexivity].
    - rewrite Rmin_right by lra. destruct IH as [E|[x [Hx E]]].
      + left. exact E.
      + right. exists x. split; [right; exact Hx|exact E].
  Qed.
End FoldMin.

(* ------------------------------------------------------------------ *)
(** * 1D: faces, slopes, causality *)

(** The new face from the neighbour (x_q, tau_q) to the apex (x_p, t) is
    causal for the cone slope sv. *)
Definition ok1 (xp t xq tq sv : R) : Prop := Rabs (t - tq) <= sv * Rabs (xp - xq).

(** the same as ApexFormula's [causal1] (squared slope <= sv^2) *)
Lemma ok1_causal1 : forall xp t xq tq sv, xp <> xq -> 0 <= sv ->
    (ok1 xp t xq tq sv <-> causal1 xq xp tq sv t).
Proof.
  intros xp t xq tq sv Hne Hs. rewrite (causal_window_1d xq xp tq sv Hne Hs t).
  unfold ok1, w1. rewrite abs_le_iff. split; intros; lra.
Qed.

(** |slope| <= B iff the face is causal for cone slope B *)
Lemma slope1_le_iff : forall xp t xq tq B, xp <> xq ->
    (Rabs (slope1 xq xp tq t) <= B <-> ok1 xp t xq tq B).
Proof.
  intros xp t xq tq B Hne. unfold slope1, ok1.
  assert (Hw : 0 < Rabs (xp - xq)) by (apply Rabs_pos_lt; lra).
  rewrite abs_div. apply div_le_iff. exact Hw.
Qed.

Lemma slope1_abs : forall xp t xq tq, xp <> xq ->
    Rabs (slope1 xq xp tq t) = Rabs (t - tq) / Rabs (xp - xq).
Proof. intros. unfold slope1. apply abs_div. Qed.

(** the top of the cone of slope sv from the neighbour q over p *)
Definition cone_top (xp sv : R) (q : R * R) : R := snd q + sv * Rabs (xp - fst q).

(* ------------------------------------------------------------------ *)
(** * (1) and (2) in 1D: time-independent field *)

Section Lipschitz1D.
  Variable s : R -> R.                 (* s = tan(alpha), time independent *)
  Variables c Delta xp taup T : R.
  Variable nbs : list (R * R).         (* the neighbours q = (x_q, tau_q) *)

  Hypothesis Hs : forall x, 0 <= s x.
  Hypothesis Hc : 0 <= c.
  Hypothesis Hlip : forall x y, Rabs (s x - s y) <= c * Rabs (x - y).
  Hypothesis Hnb : forall q, In q nbs -> xp <> fst q /\ Rabs (xp - fst q) <= Delta.
  (** causal front: the old face (q, p) is causal at both its vertices *)
  Hypothesis Hfront : forall q, In q nbs ->
    ok1 xp taup (fst q) (snd q) (s (fst q)) /\ ok1 xp taup (fst q) (snd q) (s xp).
  Hypothesis HT : taup <= T.

  (** The paper's apex: the lowest of the cone tops from the neighbours'
      cones (capped at the slab end T). *)
  Definition paper_apex1 : R :=
    fold_right Rmin T (map (fun q => cone_top xp (s (fst q)) q) nbs).
  (** the largest time <= T with all faces causal at p's own cone *)
  Definition own_apex1 : R := fold_right Rmin T (map (cone_top xp (s xp)) nbs).
  (** the apex lowered onto its own cone *)
  Definition lowered_apex1 : R := Rmin paper_apex1 own_apex1.

  Lemma nb_s_le : forall q, In q nbs -> s (fst q) <= s xp + c * Rabs (xp - fst q).
  Proof.
    intros q Hq. pose proof (Hlip (fst q) xp) as L.
    rewrite (Rabs_minus_sym (fst q) xp) in L.
    apply abs_le_iff in L. lra.
  Qed.

  Lemma paper_apex1_above : taup <= paper_apex1.
  Proof.
    unfold paper_apex1. apply fold_min_glb; [exact HT|].
    intros q Hq. destruct (Hfront q Hq) as [F _]. unfold ok1 in F.
    apply abs_le_iff in F. unfold cone_top. lra.
  Qed.

  Lemma own_apex1_above : taup <= own_apex1.
  Proof.
    unfold own_apex1. apply fold_min_glb; [exact HT|].
    intros q Hq. destruct (Hfront q Hq) as [_ F]. unfold ok1 in F.
    apply abs_le_iff in F. unfold cone_top. lra.
  Qed.

  (** (1) the faces of the paper's apex are causal at the neighbours'
      cones, and causal for the cone slope s(p) + c Delta *)
  Theorem paper_apex1_slope_bound : forall q, In q nbs ->
      ok1 xp paper_apex1 (fst q) (snd q) (s (fst q)) /\
      Rabs (slope1 (fst q) xp (snd q) paper_apex1) <= s xp + c * Delta.
  Proof.
    intros q Hq. destruct (Hnb q Hq) as [Hne HD].
    destruct (Hfront q Hq) as [F1 F2]. unfold ok1 in F1, F2.
    apply abs_le_iff in F1. apply abs_le_iff in F2.
    pose proof paper_apex1_above as Ha.
    assert (Hb : paper_apex1 <= cone_top xp (s (fst q)) q).
    { unfold paper_apex1. apply (fold_min_le (fun q => cone_top xp (s (fst q)) q)). exact Hq. }
    unfold cone_top in Hb.
    pose proof (nb_s_le q Hq) as Hsq.
    set (w := Rabs (xp - fst q)) in *.
    assert (Hw : 0 <= w) by apply Rabs_pos.
    assert (HcD : c * w <= c * Delta) by (apply Rmult_le_compat_l; lra).
    split.
    - unfold ok1. apply abs_le_iff. fold w. lra.
    - apply slope1_le_iff; [exact Hne|]. unfold ok1. fold w. apply abs_le_iff.
      assert (s (fst q) * w <= (s xp + c * Delta) * w) by (apply Rmult_le_compat_r; lra).
      assert (s xp * w <= (s xp + c * Delta) * w).
      { apply Rmult_le_compat_r; [exact Hw|].
        assert (0 <= c * Delta) by (apply Rmult_le_pos; lra). lra. }
      lra.
  Qed.

  (** the violation at p' (s(p') = s(p): the field does not depend on
      time) is at most c Delta *)
  Corollary paper_apex1_violation : forall q, In q nbs ->
      Rabs (slope1 (fst q) xp (snd q) paper_apex1) - s xp <= c * Delta.
  Proof. intros q Hq. destruct (paper_apex1_slope_bound q Hq) as [_ B]. lra. Qed.

  (** (2) the lowered apex: above the base, below the paper's apex, every
      face causal at both its vertices *)
  Theorem lowered_apex1_causal :
      taup <= lowered_apex1 <= paper_apex1 /\
      forall q, In q nbs ->
        ok1 xp lowered_apex1 (fst q) (snd q) (s (fst q)) /\
        ok1 xp lowered_apex1 (fst q) (snd q) (s xp).
  Proof.
    pose proof paper_apex1_above. pose proof own_apex1_above.
    assert (L1 : lowered_apex1 <= paper_apex1) by apply Rmin_l.
    assert (L2 : lowered_apex1 <= own_apex1) by apply Rmin_r.
    assert (L0 : taup <= lowered_apex1) by (apply Rmin_glb; lra).
    split; [lra|]. intros q Hq.
    destruct (Hfront q Hq) as [F1 F2]. unfold ok1 in F1, F2 |- *.
    apply abs_le_iff in F1. apply abs_le_iff in F2.
    assert (B1 : paper_apex1 <= cone_top xp (s (fst q)) q).
    { unfold paper_apex1. apply (fold_min_le (fun q => cone_top xp (s (fst q)) q)). exact Hq. }
    assert (B2 : own_apex1 <= cone_top xp (s xp) q).
    { unfold own_apex1. apply fold_min_le. exact Hq. }
    unfold cone_top in B1, B2.
    split; apply abs_le_iff; lra.
  Qed.

  (** t'' is the largest time <= T with every face causal at both vertices *)
  Theorem lowered_apex1_largest : forall t, t <= T ->
      (forall q, In q nbs -> ok1 xp t (fst q) (snd q) (s (fst q)) /\
                             ok1 xp t (fst q) (snd q) (s xp)) ->
      t <= lowered_apex1.
  Proof.
    intros t HtT Hc1. apply Rmin_glb.
    - unfold paper_apex1. apply fold_min_glb; [exact HtT|]. intros q Hq.
      destruct (Hc1 q Hq) as [A _]. unfold ok1 in A. apply abs_le_iff in A.
      unfold cone_top. lra.
    - unfold own_apex1. apply fold_min_glb; [exact HtT|]. intros q Hq.
      destruct (Hc1 q Hq) as [_ A]. unfold ok1 in A. apply abs_le_iff in A.
      unfold cone_top. lra.
  Qed.

  (** the lowering, for the binding neighbour *)
  Theorem lowering1_binding :
      lowered_apex1 = paper_apex1 \/
      exists q, In q nbs /\ lowered_apex1 = cone_top xp (s xp) q /\
                paper_apex1 - lowered_apex1 <= c * Rabs (xp - fst q) ^ 2.
  Proof.
    unfold lowered_apex1. destruct (Rle_dec paper_apex1 own_apex1) as [Hle|Hlt].
    - left. apply Rmin_left. exact Hle.
    - right. rewrite Rmin_right by lra. destruct (fold_min_attained (cone_top xp (s xp)) T nbs) as [E|[q [Hq E]]].
      + exfalso. pose proof (fold_min_le_T (fun q => cone_top xp (s (fst q)) q) T nbs).
        fold own_apex1 in E. fold paper_apex1 in H. lra.
      + fold own_apex1 in E. exists q. split; [exact Hq|]. split; [exact E|].
        assert (B1 : paper_apex1 <= cone_top xp (s (fst q)) q).
        { unfold paper_apex1. apply (fold_min_le (fun q => cone_top xp (s (fst q)) q)). exact Hq. }
        rewrite E. unfold cone_top in *.
        pose proof (nb_s_le q Hq) as Hsq.
        set (w := Rabs (xp - fst q)) in *.
        assert (Hw : 0 <= w) by apply Rabs_pos.
        assert (s (fst q) * w <= (s xp + c * w) * w) by (apply Rmult_le_compat_r; lra).
        replace (c * w ^ 2) with (c * w * w) by ring. lra.
  Qed.

  Corollary lowering1_bound : paper_apex1 - lowered_apex1 <= c * Delta ^ 2.
  Proof.
    assert (Hd : 0 <= paper_apex1 - lowered_apex1) by (unfold lowered_apex1; pose proof (Rmin_l paper_apex1 own_apex1); lra).
    destruct lowering1_binding as [E|[q [Hq [_ B]]]].
    - rewrite E. assert (0 <= c * Delta ^ 2) by (apply Rmult_le_pos; [exact Hc|apply pow2_ge_0]). lra.
    - destruct (Hnb q Hq) as [_ HD]. pose proof (Rabs_pos (xp - fst q)).
      assert (Rabs (xp - fst q) ^ 2 <= Delta ^ 2) by nra.
      assert (c * Rabs (xp - fst q) ^ 2 <= c * Delta ^ 2) by (apply Rmult_le_compat_l; lra).
      lra.
  Qed.
End Lipschitz1D.

(** ** Examples: the counterexample of Lemma2_ConeSatisfaction.v *)

(** p = 0, neighbours -1 and 1, flat front tau = 0, s = s_cex
    (s = 101/100 at the neighbours, 1 at p), c = 1/100, Delta = 1, T = 2. *)
Definition cex_nbs : list (R * R) := [(-1, 0); (1, 0)].

Ltac num := try unfold ok1 in *; try unfold cone_top in *; try unfold Rabs in *;
            try unfold Rmin in *; cbn [fst snd] in *;
            repeat destruct Rcase_abs; repeat destruct Rle_dec; lra.

Lemma cex_hyps :
  (forall x, 0 <= s_cex x) /\
  (forall x y, Rabs (s_cex x - s_cex y) <= 1 / 100 * Rabs (x - y)) /\
  (forall q, In q cex_nbs -> 0 <> fst q /\ Rabs (0 - fst q) <= 1) /\
  (forall q, In q cex_nbs -> ok1 0 0 (fst q) (snd q) (s_cex (fst q)) /\
                            ok1 0 0 (fst q) (snd q) (s_cex 0)).
Proof.
  destruct s_cex_values as [Hl [Hp Hr]].
  split; [intro x; pose proof (s_cex_bounds x); lra|].
  split; [exact s_cex_lipschitz|].
  split; intros q Hq; simpl in Hq; destruct Hq as [E|[E|[]]]; subst q; cbn [fst snd].
  - split; [intro; lra|num].
  - split; [intro; lra|num].
  - rewrite Hl, Hp. split; num.
  - rewrite Hr, Hp. split; num.
Qed.

Lemma cex_paper_apex : paper_apex1 s_cex 0 2 cex_nbs = 101 / 100.
Proof.
  destruct s_cex_values as [Hl [Hp Hr]].
  unfold paper_apex1, cex_nbs. cbn [map fold_right fst snd]. rewrite Hl, Hr. num.
Qed.

Lemma cex_own_apex : own_apex1 s_cex 0 2 cex_nbs = 1.
Proof.
  destruct s_cex_values as [Hl [Hp Hr]].
  unfold own_apex1, cex_nbs. cbn [map fold_right fst snd]. rewrite Hp. num.
Qed.

(** (1) on the counterexample: the theorem applies, and its bound is
    ATTAINED: the violation at p' is exactly c Delta = 1/100. *)
Example paper_apex1_tight_on_counterexample :
  (forall q, In q cex_nbs ->
     Rabs (slope1 (fst q) 0 (snd q) (paper_apex1 s_cex 0 2 cex_nbs)) - s_cex 0 <= 1 / 100 * 1) /\
  (forall q, In q cex_nbs ->
     Rabs (slope1 (fst q) 0 (snd q) (paper_apex1 s_cex 0 2 cex_nbs)) - s_cex 0 = 1 / 100 * 1).
Proof.
  destruct cex_hyps as [H1 [H2 [H3 H4]]]. split.
  - apply (paper_apex1_violation s_cex (1/100) 1 0 0 2 cex_nbs); auto; lra.
  - rewrite cex_paper_apex. destruct s_cex_values as [Hl [Hp Hr]]. rewrite Hp.
    intros q Hq; simpl in Hq; destruct Hq as [E|[E|[]]]; subst q; cbn [fst snd];
      unfold slope1; rewrite abs_div; rewrite (Rabs_pos_eq (101/100 - 0)) by lra.
    + rewrite (Rabs_pos_eq (0 - -1)) by lra. field.
    + rewrite (Rabs_left1 (0 - 1)) by lra. field.
Qed.

(** (2) on the counterexample: the lowered apex is 1 (the faces have slope
    +-1 = s(p)), all faces causal at both vertices, and the lowering
    101/100 - 1 = 1/100 ATTAINS the bound c Delta^2. *)
Example lowered_apex1_on_counterexample :
  lowered_apex1 s_cex 0 2 cex_nbs = 1 /\
  (forall q, In q cex_nbs ->
     ok1 0 (lowered_apex1 s_cex 0 2 cex_nbs) (fst q) (snd q) (s_cex (fst q)) /\
     ok1 0 (lowered_apex1 s_cex 0 2 cex_nbs) (fst q) (snd q) (s_cex 0)) /\
  paper_apex1 s_cex 0 2 cex_nbs - lowered_apex1 s_cex 0 2 cex_nbs = 1 / 100 * 1 ^ 2.
Proof.
  destruct cex_hyps as [H1 [H2 [H3 H4]]].
  assert (E : lowered_apex1 s_cex 0 2 cex_nbs = 1).
  { unfold lowered_apex1. rewrite cex_paper_apex, cex_own_apex. num. }
  split; [exact E|]. split.
  - destruct (lowered_apex1_causal s_cex 0 0 2 cex_nbs H4) as [_ C]; [lra|exact C].
  - rewrite E, cex_paper_apex. lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * (3) 1D, a time-dependent cone s(x, t) *)

Section TimeDependent1D.
  Variable s : R -> R -> R.            (* s x t = tan(alpha) at (x, t) *)
  Variables c s0 delta Delta xp taup T : R.
  Variable nbs : list (R * R).         (* the neighbours q = (x_q, tau_q) *)

  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall x t, s0 <= s x t.                   (* alpha >= alpha_0 > 0 *)
  Hypothesis Hc : 0 <= c.
  Hypothesis Hlip_t : forall t1 t2, Rabs (s xp t1 - s xp t2) <= c * Rabs (t1 - t2).
  Hypothesis Hdelta : 0 < delta <= Delta.
  Hypothesis Hnb : forall q, In q nbs ->
    xp <> fst q /\ delta <= Rabs (xp - fst q) <= Delta.
  Hypothesis HDc : Delta * c <= 1.                           (* Delta <= C = 1/c *)
  Hypothesis Hlegal : forall q, In q nbs -> taup <= snd q.   (* Def. 6 *)
  Hypothesis Hfront : forall q, In q nbs ->
    ok1 xp taup (fst q) (snd q) (s (fst q) (snd q)) /\ ok1 xp taup (fst q) (snd q) (s xp taup).
  Hypothesis HT : taup < T.

  Definition td_h : R := Rmin (T - taup) (s0 * delta / (1 + c * Delta)).
  Definition td_apex : R := taup + td_h.

  Theorem td_apex_causal :
      taup < td_apex <= T /\
      forall q, In q nbs ->
        ok1 xp td_apex (fst q) (snd q) (s (fst q) (snd q)) /\
        ok1 xp td_apex (fst q) (snd q) (s xp td_apex).
  Proof.
    assert (HcD : 0 <= c * Delta) by (apply Rmult_le_pos; lra).
    assert (Hk : 0 < 1 + c * Delta) by lra.
    assert (Hq0 : 0 < s0 * delta / (1 + c * Delta))
      by (apply Rdiv_lt_0_compat; [apply Rmult_lt_0_compat|]; lra).
    assert (Hh0 : 0 < td_h) by (unfold td_h; apply Rmin_glb_lt; lra).
    assert (HhT : td_h <= T - taup) by apply Rmin_l.
    assert (Hh1 : td_h * (1 + c * Delta) <= s0 * delta).
    { assert (td_h <= s0 * delta / (1 + c * Delta)) by apply Rmin_r.
      apply (Rmult_le_compat_r (1 + c * Delta)) in H; [|lra].
      replace (s0 * delta / (1 + c * Delta) * (1 + c * Delta)) with (s0 * delta) in H
        by (field; lra). exact H. }
    split; [unfold td_apex; lra|].
    intros q Hq. destruct (Hnb q Hq) as [Hne [Hw1 Hw2]].
    pose proof (Hlegal q Hq) as Hl.
    destruct (Hfront q Hq) as [F1 F2]. unfold ok1 in F1, F2 |- *.
    apply abs_le_iff in F1. apply abs_le_iff in F2.
    set (w := Rabs (xp - fst q)) in *.
    set (h := td_h) in *.
    set (sq := s (fst q) (snd q)) in *.
    set (sp0 := s xp taup) in *.
    assert (Ht : td_apex = taup + h) by reflexivity. rewrite Ht.
    set (spt := s xp (taup + h)).
    assert (Hspt : sp0 - c * h <= spt).
    { pose proof (Hlip_t (taup + h) taup) as L. fold spt sp0 in L.
      replace (taup + h - taup) with h in L by ring.
      rewrite (Rabs_pos_eq h) in L by lra. apply abs_le_iff in L. lra. }
    pose proof (Hs (fst q) (snd q)) as Hsq. fold sq in Hsq.
    pose proof (Hs xp taup) as Hsp0. fold sp0 in Hsp0.
    (* the products the arithmetic needs *)
    assert (P1 : s0 * delta <= s0 * w) by (apply Rmult_le_compat_l; lra).
    assert (P2 : s0 * w <= sq * w) by (apply Rmult_le_compat_r; lra).
    assert (P3 : h <= h * (1 + c * Delta)) by nra.
    assert (P4 : (sp0 - c * h) * w <= spt * w) by (apply Rmult_le_compat_r; lra).
    assert (P5 : s0 * w <= sp0 * w) by (apply Rmult_le_compat_r; lra).
    assert (P6 : c * h * w <= c * h * Delta)
      by (apply Rmult_le_compat_l; [apply Rmult_le_pos|]; lra).
    assert (P7 : c * h * Delta <= h) by nra.        (* here Delta * c <= 1 works *)
    split; apply abs_le_iff.
    - (* the neighbour's cone s(q, tau_q) *)
      split; nra.
    - (* the apex's own cone s(p, t') *)
      split; nra.
  Qed.
End TimeDependent1D.

(** ** (3) as one statement: it holds with Delta * c <= 1, and fails for
    every weaker bound Delta * c <= k, k > 1 *)

Definition td_statement (cond : R -> R -> Prop) : Prop :=
  forall (s : R -> R -> R) (c s0 s1 delta Delta xp taup T : R) (nbs : list (R * R)),
    0 < s0 -> (forall x t, s0 <= s x t <= s1) -> 0 <= c ->
    (forall t1 t2, Rabs (s xp t1 - s xp t2) <= c * Rabs (t1 - t2)) ->
    0 < delta <= Delta ->
    (forall q, In q nbs -> xp <> fst q /\ delta <= Rabs (xp - fst q) <= Delta) ->
    cond Delta c ->
    (forall q, In q nbs -> taup <= snd q) ->
    (forall q, In q nbs -> ok1 xp taup (fst q) (snd q) (s (fst q) (snd q)) /\
                           ok1 xp taup (fst q) (snd q) (s xp taup)) ->
    taup < T ->
    exists t', taup < t' <= T /\
      forall q, In q nbs -> ok1 xp t' (fst q) (snd q) (s (fst q) (snd q)) /\
                            ok1 xp t' (fst q) (snd q) (s xp t').

Theorem td_statement_holds : td_statement (fun Delta c => Delta * c <= 1).
Proof.
  intros s c s0 s1 delta Delta xp taup T nbs H0 H1 H2 H3 H4 H5 H6 H7 H8 H9.
  exists (td_apex c s0 delta Delta taup T).
  refine (td_apex_causal s c s0 delta Delta xp taup T nbs H0 _ H2 H3 H4 H5 H6 H7 H8 H9).
  intros x t. apply H1.
Qed.

Lemma rmax_lip : forall a x y, Rabs (Rmax a x - Rmax a y) <= Rabs (x - y).
Proof.
  intros a x y. unfold Rmax. destruct (Rle_dec a x); destruct (Rle_dec a y);
  unfold Rabs; repeat destruct Rcase_abs; lra.
Qed.

(** the field of the counterexample: at p = 0 the cone narrows from slope
    1 at t = 0 at rate k > 1 down to 1/10; at the neighbours +-1 it is
    9/10 wider. *)
Definition s_fast (k x t : R) : R := Rmax (1/10) (1 - k * Rmax 0 t) + 9/10 * Rmin (Rabs x) 1.

Lemma s_fast_at_0 : forall k t, s_fast k 0 t = Rmax (1/10) (1 - k * Rmax 0 t).
Proof.
  intros k t. unfold s_fast. rewrite Rabs_R0. rewrite Rmin_left by lra. ring.
Qed.

Theorem td_condition_sharp : forall k, 1 < k -> ~ td_statement (fun Delta c => Delta * c <= k).
Proof.
  intros k Hk H.
  set (nbs := [(-1, 0); (1, 1)]).
  assert (Hbig : forall x t, 1/10 <= s_fast k x t).
  { intros x t. unfold s_fast. pose proof (Rmax_l (1/10) (1 - k * Rmax 0 t)).
    assert (0 <= Rmin (Rabs x) 1) by (apply Rmin_glb; [apply Rabs_pos|lra]). lra. }
  assert (Hsmall : forall x t, s_fast k x t <= 19/10).
  { intros x t. unfold s_fast.
    assert (0 <= k * Rmax 0 t) by (apply Rmult_le_pos; [lra|apply Rmax_l]).
    pose proof (Rmin_r (Rabs x) 1).
    assert (Rmax (1/10) (1 - k * Rmax 0 t) <= 1) by (apply Rmax_lub; lra).
    lra. }
  assert (Hlip : forall t1 t2, Rabs (s_fast k 0 t1 - s_fast k 0 t2) <= k * Rabs (t1 - t2)).
  { intros t1 t2. rewrite !s_fast_at_0.
    eapply Rle_trans; [apply rmax_lip|].
    replace (1 - k * Rmax 0 t1 - (1 - k * Rmax 0 t2)) with (k * (Rmax 0 t2 - Rmax 0 t1)) by ring.
    rewrite Rabs_mult, (Rabs_pos_eq k) by lra. apply Rmult_le_compat_l; [lra|].
    rewrite Rabs_minus_sym. apply rmax_lip. }
  assert (Hq1 : s_fast k 1 1 >= 1).
  { unfold s_fast. rewrite Rabs_R1, Rmin_left by lra.
    pose proof (Rmax_l (1/10) (1 - k * Rmax 0 1)). lra. }
  assert (Hp0 : s_fast k 0 0 = 1).
  { rewrite s_fast_at_0. replace (Rmax 0 0) with 0 by (unfold Rmax; destruct Rle_dec; lra).
    rewrite Rmax_right by lra. ring. }
  destruct (H (s_fast k) k (1/10) (19/10) 1 1 0 0 1 nbs) as [t [[Ht0 _] Hall]].
  - lra.
  - intros x t. split; [apply Hbig|apply Hsmall].
  - lra.
  - exact Hlip.
  - lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E|[E|[]]]; subst q; cbn [fst snd];
      (split; [intro; lra|]); unfold Rabs; destruct Rcase_abs; lra.
  - lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E|[E|[]]]; subst q; cbn [fst snd]; lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E|[E|[]]]; subst q; cbn [fst snd]; unfold ok1.
    + replace (0 - 0) with 0 by ring. rewrite Rabs_R0.
      pose proof (Hbig (-1) 0). pose proof (Hbig 0 0). pose proof (Rabs_pos (0 - -1)).
      split; apply Rmult_le_pos; lra.
    + rewrite Hp0. replace (Rabs (0 - 1)) with 1 by (unfold Rabs; destruct Rcase_abs; lra). lra.
  - lra.
  - (* no apex t > 0 is causal at its own cone *)
    destruct (Hall (-1, 0) (or_introl eq_refl)) as [_ A].
    destruct (Hall (1, 1) (or_intror (or_introl eq_refl))) as [_ B].
    cbn [fst snd] in A, B. unfold ok1 in A, B.
    rewrite s_fast_at_0, (Rmax_right 0 t) in A, B by lra.
    replace (Rabs (0 - -1)) with 1 in A by (unfold Rabs; destruct Rcase_abs; lra).
    replace (Rabs (0 - 1)) with 1 in B by (unfold Rabs; destruct Rcase_abs; lra).
    apply abs_le_iff in A. apply abs_le_iff in B.
    assert (Hkt : t < k * t) by nra.
    unfold Rmax in A, B. destruct (Rle_dec (1/10) (1 - k * t)); lra.
Qed.

(** in particular the paper's condition cannot be dropped *)
Corollary td_condition_matters : ~ td_statement (fun _ _ => True).
Proof.
  intro H. apply (td_condition_sharp 2); [lra|].
  intros s c s0 s1 delta Delta xp taup T nbs H0 H1 H2 H3 H4 H5 _ H7 H8 H9.
  exact (H s c s0 s1 delta Delta xp taup T nbs H0 H1 H2 H3 H4 H5 I H7 H8 H9).
Qed.

(** a concrete instance: the counterexample's field made to narrow in
    time at rate 1/100, s(x, t) = s_cex(x) + 1 - s_cex(t); neighbours
    (-1, 0) and (1, 1/2); c = 1/100, s0 = 99/100, delta = Delta = 1, T = 2.
    The explicit apex is 99/101, strictly above tau(p) = 0. *)
Definition s_ex (x t : R) : R := s_cex x + 1 - s_cex t.
Definition ex_nbs : list (R * R) := [(-1, 0); (1, 1/2)].

Example td_example :
  td_apex (1/100) (99/100) 1 1 0 2 = 99 / 101 /\
  0 < 99 / 101 <= 2 /\
  forall q, In q ex_nbs ->
    ok1 0 (99 / 101) (fst q) (snd q) (s_ex (fst q) (snd q)) /\
    ok1 0 (99 / 101) (fst q) (snd q) (s_ex 0 (99 / 101)).
Proof.
  assert (E : td_apex (1/100) (99/100) 1 1 0 2 = 99 / 101).
  { unfold td_apex, td_h.
    replace (99 / 100 * 1 / (1 + 1 / 100 * 1)) with (99 / 101) by field.
    rewrite Rmin_right by lra. ring. }
  assert (Hb : forall x t, 99/100 <= s_ex x t).
  { intros x t. unfold s_ex. pose proof (s_cex_bounds x). pose proof (s_cex_bounds t). lra. }
  destruct s_cex_values as [Hl [Hp Hr]].
  destruct (td_apex_causal s_ex (1/100) (99/100) 1 1 0 0 2 ex_nbs) as [_ C].
  - lra.
  - exact Hb.
  - lra.
  - intros t1 t2. unfold s_ex.
    replace (s_cex 0 + 1 - s_cex t1 - (s_cex 0 + 1 - s_cex t2)) with (s_cex t2 - s_cex t1) by ring.
    rewrite (Rabs_minus_sym t1 t2). apply s_cex_lipschitz.
  - lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E'|[E'|[]]]; subst q; cbn [fst snd];
      (split; [intro; lra|]); unfold Rabs; destruct Rcase_abs; lra.
  - lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E'|[E'|[]]]; subst q; cbn [fst snd]; lra.
  - intros q Hq. simpl in Hq. destruct Hq as [E'|[E'|[]]]; subst q; cbn [fst snd]; unfold ok1.
    + replace (0 - 0) with 0 by ring. rewrite Rabs_R0.
      pose proof (Hb (-1) 0). pose proof (Hb 0 0). pose proof (Rabs_pos (0 - -1)).
      split; apply Rmult_le_pos; lra.
    + replace (Rabs (0 - 1 / 2)) with (1/2) by (unfold Rabs; destruct Rcase_abs; lra).
      replace (Rabs (0 - 1)) with 1 by (unfold Rabs; destruct Rcase_abs; lra).
      pose proof (Hb 1 (1/2)). pose proof (Hb 0 0). split; lra.
  - lra.
  - rewrite E in C. split; [exact E|]. split; [lra|exact C].
Qed.

(* ------------------------------------------------------------------ *)
(** * (1) and (2) in 2D (time-independent field), with ApexFormula's faces *)

(** shorthands for a facet e = (q1, q2) of the star of p = (xp, yp) *)
Definition dete (xp yp : R) (e : facet2) : R := det (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp.
Definition c2 (xp yp : R) (e : facet2) (sv t : R) : Prop :=
  causal2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) sv t.
Definition TE (xp yp : R) (e : facet2) (sv : R) : R :=
  T_e (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e) sv.
Definition G2 (e : facet2) : R := gradphi2 (ex1 e) (ey1 e) (ex2 e) (ey2 e) (et1 e) (et2 e).
Definition dist2 (x1 y1 x2 y2 : R) : R := sqrt ((x1 - x2) ^ 2 + (y1 - y2) ^ 2).
Definition PF (xp yp : R) (e : facet2) : R :=
  phiF (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp (et1 e) (et2 e).
Definition WE (xp yp : R) (e : facet2) : R := w (ex1 e) (ey1 e) (ex2 e) (ey2 e) xp yp.

Lemma c2_formula : forall xp yp e sv t, dete xp yp e <> 0 ->
    (c2 xp yp e sv t <-> G2 e + ((t - PF xp yp e) / WE xp yp e) ^ 2 <= sv ^ 2).
Proof.
  intros xp yp e sv t Hd. unfold c2, causal2, G2, PF, WE.
  rewrite (apex_formula_2d _ _ _ _ _ _ _ _ Hd t). tauto.
Qed.

Lemma c2_mono : forall xp yp e a b t, 0 <= a <= b -> c2 xp yp e a t -> c2 xp yp e b t.
Proof. intros xp yp e a b t Hab H. unfold c2, causal2 in *. nra. Qed.

(** a face causal for the bound a at some time t0 has its top T_e(a), causal,
    above t0, and |grad phi_e|^2 <= a^2 *)
Lemma c2_top : forall xp yp e a t0, dete xp yp e <> 0 -> 0 <= a -> c2 xp yp e a t0 ->
    G2 e <= a ^ 2 /\ c2 xp yp e a (TE xp yp e a) /\ t0 <= TE xp yp e a.
Proof.
  intros xp yp e a t0 Hd Ha H.
  assert (HG : G2 e <= a ^ 2).
  { unfold c2 in H. apply (causal_window_2d _ _ _ _ _ _ _ _ Hd a t0 Ha) in H. apply H. }
  destruct (apex_is_largest_causal _ _ _ _ _ _ _ _ Hd a Ha HG) as [A B].
  split; [exact HG|]. split; [exact A|]. apply B. exact H.
Qed.

Lemma TE_mono : forall xp yp e a b, dete xp yp e <> 0 -> 0 <= a <= b -> G2 e <= a ^ 2 ->
    TE xp yp e a <= TE xp yp e b.
Proof.
  intros xp yp e a b Hd Hab HG. unfold TE, T_e.
  pose proof (w_pos _ _ _ _ _ _ Hd).
  assert (sqrt (a ^ 2 - G2 e) <= sqrt (b ^ 2 - G2 e)) by (apply sqrt_le_1_alt; nra).
  unfold G2 in H0.
  apply Rplus_le_compat_l. apply Rmult_le_compat_l; lra.
Qed.

Section Lipschitz2D.
  Variable s : R -> R -> R.            (* s = tan(alpha) at (x, y) *)
  Variables c Delta xp yp taup T : R.
  Variable star : list facet2.         (* the facets e of E(p) *)

  Hypothesis Hs : forall x y, 0 <= s x y.
  Hypothesis Hc : 0 <= c.
  Hypothesis Hlip : forall x1 y1 x2 y2, Rabs (s x1 y1 - s x2 y2) <= c * dist2 x1 y1 x2 y2.
  Hypothesis Hstar : forall e, In e star ->
    dete xp yp e <> 0 /\ es1 e = s (ex1 e) (ey1 e) /\ es2 e = s (ex2 e) (ey2 e).
  Hypothesis Hdist : forall e, In e star ->
    dist2 (ex1 e) (ey1 e) xp yp <= Delta /\ dist2 (ex2 e) (ey2 e) xp yp <= Delta.
  (** causal front: the old face (e, p) is causal at its three vertices *)
  Hypothesis Hfront : forall e, In e star -> face_causal_all xp yp (s xp yp) e taup.
  Hypothesis HT : taup <= T.

  (** the cone at e's vertices only *)
  Definition se (e : facet2) : R := Rmin (es1 e) (es2 e).
  Definition paper_apex2 : R := fold_right Rmin T (map (fun e => TE xp yp e (se e)) star).
  Definition own_apex2 : R := fold_right Rmin T (map (fun e => TE xp yp e (s xp yp)) star).
  Definition lowered_apex2 : R := Rmin paper_apex2 own_apex2.

  Lemma se_facts : forall e, In e star ->
      0 <= se e /\ se e <= es1 e /\ se e <= es2 e /\ c2 xp yp e (se e) taup /\
      c2 xp yp e (s xp yp) taup.
  Proof.
    intros e He. destruct (Hstar e He) as [_ [E1 E2]].
    destruct (Hfront e He) as [F1 [F2 F3]].
    pose proof (Hs (ex1 e) (ey1 e)). pose proof (Hs (ex2 e) (ey2 e)).
    unfold se. split; [apply Rmin_glb; lra|]. split; [apply Rmin_l|]. split; [apply Rmin_r|].
    split; [|exact F3]. unfold Rmin. destruct Rle_dec; [exact F1|exact F2].
  Qed.

  Lemma se_le : forall e, In e star -> se e <= s xp yp + c * Delta.
  Proof.
    intros e He. destruct (Hstar e He) as [_ [E1 _]]. destruct (Hdist e He) as [D1 _].
    destruct (se_facts e He) as [_ [L _]].
    pose proof (Hlip (ex1 e) (ey1 e) xp yp) as L1. apply abs_le_iff in L1.
    assert (c * dist2 (ex1 e) (ey1 e) xp yp <= c * Delta) by (apply Rmult_le_compat_l; lra).
    lra.
  Qed.

  Lemma paper_apex2_above : taup <= paper_apex2.
  Proof.
    unfold paper_apex2. apply fold_min_glb; [exact HT|]. intros e He.
    destruct (se_facts e He) as [H0 [_ [_ [F _]]]].
    destruct (Hstar e He) as [Hd _].
    apply (c2_top xp yp e (se e) taup Hd H0 F).
  Qed.

  Lemma own_apex2_above : taup <= own_apex2.
  Proof.
    unfold own_apex2. apply fold_min_glb; [exact HT|]. intros e He.
    destruct (se_facts e He) as [_ [_ [_ [_ F]]]].
    destruct (Hstar e He) as [Hd _].
    apply (c2_top xp yp e (s xp yp) taup Hd (Hs xp yp) F).
  Qed.

  (** (1) in 2D: every face of the paper's apex is causal at e's vertices
      and for the cone slope s(p) + c Delta: |grad|^2 <= (s(p) + c Delta)^2 *)
  Theorem paper_apex2_violation : forall e, In e star ->
      c2 xp yp e (es1 e) paper_apex2 /\ c2 xp yp e (es2 e) paper_apex2 /\
      c2 xp yp e (s xp yp + c * Delta) paper_apex2.
  Proof.
    intros e He. destruct (Hstar e He) as [Hd _]. destruct (Hdist e He) as [D1 _].
    destruct (se_facts e He) as [H0 [L1 [L2 [F Fp]]]].
    destruct (c2_top xp yp e (se e) taup Hd H0 F) as [_ [Ctop Hup]].
    pose proof paper_apex2_above as Ha.
    assert (Hb : paper_apex2 <= TE xp yp e (se e)).
    { unfold paper_apex2. apply (fold_min_le (fun e => TE xp yp e (se e))). exact He. }
    assert (Cse : c2 xp yp e (se e) paper_apex2).
    { apply (causal2_convex _ _ _ _ _ _ _ _ Hd (se e) taup (TE xp yp e (se e))); auto. }
    pose proof (se_le e He) as Hle.
    assert (HD : 0 <= Delta) by (pose proof (sqrt_pos ((ex1 e - xp) ^ 2 + (ey1 e - yp) ^ 2)); unfold dist2 in D1; lra).
    assert (HcD : 0 <= c * Delta) by (apply Rmult_le_pos; lra).
    pose proof (Hs xp yp).
    split; [apply (c2_mono xp yp e (se e)); [lra|exact Cse]|].
    split; [apply (c2_mono xp yp e (se e)); [lra|exact Cse]|].
    apply (causal2_convex _ _ _ _ _ _ _ _ Hd _ taup (TE xp yp e (se e))).
    - apply (c2_mono xp yp e (s xp yp)); [lra|exact Fp].
    - apply (c2_mono xp yp e (se e)); [lra|exact Ctop].
    - lra.
  Qed.

  (** (2) in 2D: the lowered apex, every face causal at its three vertices *)
  Theorem lowered_apex2_causal :
      taup <= lowered_apex2 <= paper_apex2 /\
      forall e, In e star -> face_causal_all xp yp (s xp yp) e lowered_apex2.
  Proof.
    pose proof paper_apex2_above as A1. pose proof own_apex2_above as A2.
    assert (L1 : lowered_apex2 <= paper_apex2) by apply Rmin_l.
    assert (L2 : lowered_apex2 <= own_apex2) by apply Rmin_r.
    assert (L0 : taup <= lowered_apex2) by (apply Rmin_glb; lra).
    split; [lra|]. intros e He.
    destruct (Hstar e He) as [Hd _].
    destruct (se_facts e He) as [H0 [B1 [B2 [F Fp]]]].
    destruct (c2_top xp yp e (se e) taup Hd H0 F) as [_ [Ct1 _]].
    destruct (c2_top xp yp e (s xp yp) taup Hd (Hs xp yp) Fp) as [_ [Ct2 _]].
    assert (Hb1 : paper_apex2 <= TE xp yp e (se e)).
    { unfold paper_apex2. apply (fold_min_le (fun e => TE xp yp e (se e))). exact He. }
    assert (Hb2 : own_apex2 <= TE xp yp e (s xp yp)).
    { unfold own_apex2. apply (fold_min_le (fun e => TE xp yp e (s xp yp))). exact He. }
    assert (C1 : c2 xp yp e (se e) lowered_apex2).
    { apply (causal2_convex _ _ _ _ _ _ _ _ Hd (se e) taup (TE xp yp e (se e))); auto; lra. }
    assert (C2 : c2 xp yp e (s xp yp) lowered_apex2).
    { apply (causal2_convex _ _ _ _ _ _ _ _ Hd (s xp yp) taup (TE xp yp e (s xp yp))); auto; lra. }
    unfold face_causal_all. split; [|split].
    - apply (c2_mono xp yp e (se e)); [lra|exact C1].
    - apply (c2_mono xp yp e (se e)); [lra|exact C1].
    - exact C2.
  Qed.

  (** the lowered apex IS the apex of the corrected Lemma 2
      (Lemma2_ConeSatisfaction.lemma2_corrected_2d, with s' = s(p)) *)
  Theorem lowered_apex2_is_corrected : lowered_apex2 = apex2 xp yp (s xp yp) T star.
  Proof.
    destruct lowered_apex2_causal as [[L0 L1] C].
    assert (Hsm : forall e, In e star -> 0 <= smin (s xp yp) e /\
                  G2 e <= smin (s xp yp) e ^ 2 /\
                  smin (s xp yp) e <= se e /\ smin (s xp yp) e <= s xp yp).
    { intros e He. destruct (Hstar e He) as [Hd _].
      destruct (se_facts e He) as [H0 [B1 [B2 [F Fp]]]].
      pose proof (Hs xp yp) as Hp.
      assert (S0 : 0 <= smin (s xp yp) e).
      { unfold smin. apply Rmin_glb; [lra|apply Rmin_glb; lra]. }
      assert (S1 : smin (s xp yp) e <= se e).
      { unfold smin, se. pose proof (Rmin_r (es2 e) (s xp yp)).
        pose proof (Rmin_l (es2 e) (s xp yp)). pose proof (Rmin_l (es1 e) (Rmin (es2 e) (s xp yp))).
        pose proof (Rmin_r (es1 e) (Rmin (es2 e) (s xp yp))).
        apply Rmin_glb; lra. }
      assert (S2 : smin (s xp yp) e <= s xp yp).
      { unfold smin. pose proof (Rmin_r (es2 e) (s xp yp)).
        pose proof (Rmin_r (es1 e) (Rmin (es2 e) (s xp yp))). lra. }
      assert (Cm : c2 xp yp e (smin (s xp yp) e) taup).
      { unfold c2, smin. apply causal_all_vertices; [lra|lra|lra|]. apply (Hfront e He). }
      destruct (c2_top xp yp e _ taup Hd S0 Cm) as [HG _].
      repeat split; assumption. }
    apply Rle_antisym.
    - apply apex2_is_largest.
      + apply Hs.
      + intros e He. destruct (Hstar e He) as [Hd _].
        destruct (se_facts e He) as [H0 [B1 [B2 _]]]. destruct (Hsm e He) as [S0 [HG _]].
        split; [exact Hd|]. split; [lra|]. split; [lra|]. exact HG.
      + pose proof (fold_min_le_T (fun e => TE xp yp e (se e)) T star). fold paper_apex2 in H. lra.
      + exact C.
    - apply Rmin_glb.
      + unfold paper_apex2. apply fold_min_glb.
        * unfold apex2. apply fold_min_le_T.
        * intros e He. eapply Rle_trans; [apply apex2_le_Te; exact He|].
          destruct (Hstar e He) as [Hd _]. destruct (Hsm e He) as [S0 [HG [S1 _]]].
          apply (TE_mono xp yp e); [exact Hd|lra|exact HG].
      + unfold own_apex2. apply fold_min_glb.
        * unfold apex2. apply fold_min_le_T.
        * intros e He. eapply Rle_trans; [apply apex2_le_Te; exact He|].
          destruct (Hstar e He) as [Hd _]. destruct (Hsm e He) as [S0 [HG [_ S2]]].
          apply (TE_mono xp yp e); [exact Hd|lra|exact HG].
  Qed.
  Lemma TE_eq : forall e sv, TE xp yp e sv = PF xp yp e + WE xp yp e * sqrt (sv ^ 2 - G2 e).
  Proof. reflexivity. Qed.

  (** the lowering in 2D, for the binding facet e (t'' = T_e(s(p))) *)
  Theorem lowering2_binding :
      lowered_apex2 = paper_apex2 \/
      exists e, In e star /\ lowered_apex2 = TE xp yp e (s xp yp) /\
        paper_apex2 - lowered_apex2 <= WE xp yp e * sqrt (se e ^ 2 - s xp yp ^ 2) /\
        paper_apex2 - lowered_apex2 <=
          WE xp yp e * sqrt (c * Delta * (2 * s xp yp + c * Delta)).
  Proof.
    unfold lowered_apex2. destruct (Rle_dec paper_apex2 own_apex2) as [Hle|Hlt].
    - left. apply Rmin_left. exact Hle.
    - right. rewrite Rmin_right by lra.
      destruct (fold_min_attained (fun e => TE xp yp e (s xp yp)) T star) as [E|[e [He E]]].
      + exfalso. pose proof (fold_min_le_T (fun e => TE xp yp e (se e)) T star).
        fold own_apex2 in E. fold paper_apex2 in H. lra.
      + fold own_apex2 in E. exists e. split; [exact He|]. split; [exact E|].
        destruct (Hstar e He) as [Hd _]. destruct (Hdist e He) as [D1 _].
        destruct (se_facts e He) as [H0 [B1 [B2 [F Fp]]]].
        pose proof (Hs xp yp) as Hp.
        destruct (c2_top xp yp e (s xp yp) taup Hd Hp Fp) as [HGp _].
        destruct (c2_top xp yp e (se e) taup Hd H0 F) as [HGe _].
        assert (Hb : paper_apex2 <= TE xp yp e (se e)).
        { unfold paper_apex2. apply (fold_min_le (fun e => TE xp yp e (se e))). exact He. }
        assert (Hlt' : s xp yp < se e).
        { destruct (Rlt_dec (s xp yp) (se e)) as [L|L]; [exact L|].
          exfalso. assert (TE xp yp e (se e) <= TE xp yp e (s xp yp))
            by (apply TE_mono; [exact Hd|lra|exact HGe]). lra. }
        assert (HW : 0 < WE xp yp e) by (apply w_pos; exact Hd).
        assert (Hdiff : paper_apex2 - own_apex2 <=
                        WE xp yp e * (sqrt (se e ^ 2 - G2 e) - sqrt (s xp yp ^ 2 - G2 e))).
        { rewrite E. rewrite !TE_eq in *. lra. }
        assert (Hsq : sqrt (se e ^ 2 - G2 e) - sqrt (s xp yp ^ 2 - G2 e)
                      <= sqrt (se e ^ 2 - s xp yp ^ 2)).
        { set (A := se e ^ 2 - G2 e). set (B := s xp yp ^ 2 - G2 e).
          replace (se e ^ 2 - s xp yp ^ 2) with (A - B) by (unfold A, B; ring).
          assert (HB : 0 <= B) by (unfold B; lra).
          assert (HAB : B <= A) by (unfold A, B; nra).
          pose proof (sqrt_pos B). pose proof (sqrt_pos (A - B)).
          assert (sqrt A <= sqrt B + sqrt (A - B)).
          { rewrite <- (sqrt_pow2 (sqrt B + sqrt (A - B))) by lra. apply sqrt_le_1_alt.
            pose proof (sqrt_sqrt B HB). pose proof (sqrt_sqrt (A - B) ltac:(lra)).
            assert (0 <= sqrt B * sqrt (A - B)) by (apply Rmult_le_pos; lra).
            nra. }
          lra. }
        assert (D1' : se e ^ 2 - s xp yp ^ 2 <= c * Delta * (2 * s xp yp + c * Delta)).
        { pose proof (se_le e He).
          assert (0 <= se e - s xp yp) by lra.
          replace (se e ^ 2 - s xp yp ^ 2) with ((se e - s xp yp) * (se e + s xp yp)) by ring.
          replace (c * Delta * (2 * s xp yp + c * Delta))
            with ((c * Delta) * (s xp yp + c * Delta + s xp yp)) by ring.
          apply Rmult_le_compat; lra. }
        assert (Hs2 : sqrt (se e ^ 2 - s xp yp ^ 2) <= sqrt (c * Delta * (2 * s xp yp + c * Delta)))
          by (apply sqrt_le_1_alt; exact D1').
        assert (WE xp yp e * (sqrt (se e ^ 2 - G2 e) - sqrt (s xp yp ^ 2 - G2 e))
                <= WE xp yp e * sqrt (se e ^ 2 - s xp yp ^ 2))
          by (apply Rmult_le_compat_l; lra).
        assert (WE xp yp e * sqrt (se e ^ 2 - s xp yp ^ 2)
                <= WE xp yp e * sqrt (c * Delta * (2 * s xp yp + c * Delta)))
          by (apply Rmult_le_compat_l; lra).
        split; lra.
  Qed.
End Lipschitz2D.

(** ** 2D examples: the counterexample lifted to 2D.
    p = (0, 0), one facet e = (q1, q2), q1 = (1, -1), q2 = (1, 1), flat
    front tau = 0, field s(x, y) = s_cex(x) (101/100 at q1, q2; 1 at p),
    c = 1/100, Delta = sqrt 2 (= |p - q1| = |p - q2|), T = 2.
    (Any star is a list of facets; one facet shows the face computation.) *)
Definition e_ex : facet2 := mkFacet2 1 (-1) 1 1 0 0 (101/100) (101/100).
Definition s2_ex (x y : R) : R := s_cex x.

Lemma e_ex_det : dete 0 0 e_ex = 2.
Proof. unfold dete, e_ex, det, ux, uy, vx, vy. cbn [ex1 ey1 ex2 ey2]. ring. Qed.

(** the face gradient of (e, p') with p' = (0, 0, t) is (-t, 0) *)
Lemma e_ex_grad : forall t, gx 1 (-1) 1 1 0 0 0 0 t = - t /\ gy 1 (-1) 1 1 0 0 0 0 t = 0.
Proof. intro t. unfold gx, gy, det, ux, uy, vx, vy. split; field. Qed.

Lemma e_ex_c2 : forall sv t, c2 0 0 e_ex sv t <-> t ^ 2 <= sv ^ 2.
Proof.
  intros sv t. unfold c2, causal2, e_ex. cbn [ex1 ey1 ex2 ey2 et1 et2].
  destruct (e_ex_grad t) as [E1 E2]. rewrite E1, E2.
  replace ((- t) ^ 2 + 0 ^ 2) with (t ^ 2) by ring. tauto.
Qed.

Lemma e_ex_TE : forall sv, 0 <= sv -> TE 0 0 e_ex sv = sv.
Proof.
  intros sv Hsv. unfold TE, T_e, e_ex. cbn [ex1 ey1 ex2 ey2 et1 et2].
  assert (Ew : w 1 (-1) 1 1 0 0 = 1).
  { unfold w. replace (L2 1 (-1) 1 1) with (2 * 2) by (unfold L2, ux, uy; ring).
    rewrite sqrt_square by lra.
    replace (det 1 (-1) 1 1 0 0) with 2 by (unfold det, ux, uy, vx, vy; ring).
    rewrite Rabs_pos_eq by lra. field. }
  assert (EG : gradphi2 1 (-1) 1 1 0 0 = 0).
  { unfold gradphi2. replace (0 - 0) with 0 by ring. unfold Rdiv. ring. }
  assert (EF : phiF 1 (-1) 1 1 0 0 0 0 = 0) by (unfold phiF; ring).
  rewrite Ew, EG, EF. replace (sv ^ 2 - 0) with (sv * sv) by ring.
  rewrite sqrt_square by exact Hsv. ring.
Qed.

Lemma e_ex_hyps :
  (forall x y, 0 <= s2_ex x y) /\
  (forall x1 y1 x2 y2, Rabs (s2_ex x1 y1 - s2_ex x2 y2) <= 1 / 100 * dist2 x1 y1 x2 y2) /\
  (forall e, In e [e_ex] ->
     dete 0 0 e <> 0 /\ es1 e = s2_ex (ex1 e) (ey1 e) /\ es2 e = s2_ex (ex2 e) (ey2 e)) /\
  (forall e, In e [e_ex] ->
     dist2 (ex1 e) (ey1 e) 0 0 <= sqrt 2 /\ dist2 (ex2 e) (ey2 e) 0 0 <= sqrt 2) /\
  (forall e, In e [e_ex] -> face_causal_all 0 0 (s2_ex 0 0) e 0).
Proof.
  destruct s_cex_values as [Hl [Hp Hr]].
  split; [intros x y; unfold s2_ex; pose proof (s_cex_bounds x); lra|].
  split.
  { intros x1 y1 x2 y2. unfold s2_ex. eapply Rle_trans; [apply s_cex_lipschitz|].
    apply Rmult_le_compat_l; [lra|]. unfold dist2.
    rewrite <- (sqrt_pow2 (Rabs (x1 - x2))) by apply Rabs_pos.
    rewrite pow2_abs. apply sqrt_le_1_alt.
    pose proof (pow2_ge_0 (y1 - y2)). lra. }
  split; [|split]; intros e He; simpl in He; destruct He as [E|[]]; subst e.
  - split; [rewrite e_ex_det; lra|]. unfold s2_ex, e_ex. cbn [es1 es2 ex1 ex2].
    rewrite Hr. split; reflexivity.
  - unfold e_ex, dist2. cbn [ex1 ey1 ex2 ey2].
    split; apply Req_le; f_equal; ring.
  - unfold face_causal_all. fold (c2 0 0 e_ex (es1 e_ex) 0).
    fold (c2 0 0 e_ex (es2 e_ex) 0). fold (c2 0 0 e_ex (s2_ex 0 0) 0).
    rewrite !e_ex_c2. replace (0 ^ 2) with 0 by ring.
    repeat split; apply pow2_ge_0.
Qed.

(** (1) in 2D: the paper's apex is 101/100, the face has |grad| = 101/100,
    violating the apex's cone s(p') = 1 (so the paper's Lemma 2 fails in
    2D too) by 1/100, within the bound c Delta = sqrt 2 / 100. *)
Example paper_apex2_example :
  paper_apex2 0 0 2 [e_ex] = 101 / 100 /\
  gx 1 (-1) 1 1 0 0 0 0 (101/100) ^ 2 + gy 1 (-1) 1 1 0 0 0 0 (101/100) ^ 2 = (101 / 100) ^ 2 /\
  s2_ex 0 0 ^ 2 < (101 / 100) ^ 2 /\
  c2 0 0 e_ex (s2_ex 0 0 + 1 / 100 * sqrt 2) (paper_apex2 0 0 2 [e_ex]).
Proof.
  destruct e_ex_hyps as [H1 [H2 [H3 [H4 H5]]]].
  destruct s_cex_values as [Hl [Hp Hr]].
  assert (E : paper_apex2 0 0 2 [e_ex] = 101 / 100).
  { unfold paper_apex2. cbn [map fold_right].
    assert (Hse : se e_ex = 101 / 100) by (unfold se, e_ex; cbn [es1 es2]; apply Rmin_left; lra).
    rewrite Hse, e_ex_TE by lra. apply Rmin_left. lra. }
  split; [exact E|]. split.
  { destruct (e_ex_grad (101/100)) as [G1 G2]. rewrite G1, G2. ring. }
  split; [unfold s2_ex; rewrite Hp; lra|].
  destruct (paper_apex2_violation s2_ex (1/100) (sqrt 2) 0 0 0 2 [e_ex] H1 ltac:(lra) H2 H3 H4 H5
              ltac:(lra) e_ex (or_introl eq_refl)) as [_ [_ C]].
  exact C.
Qed.

(** (2) in 2D: the lowered apex is 1, the face is causal at its three
    vertices, and it is the corrected apex [apex2] of Lemma2_ConeSatisfaction. *)
Example lowered_apex2_example :
  lowered_apex2 s2_ex 0 0 2 [e_ex] = 1 /\
  face_causal_all 0 0 (s2_ex 0 0) e_ex (lowered_apex2 s2_ex 0 0 2 [e_ex]) /\
  lowered_apex2 s2_ex 0 0 2 [e_ex] = apex2 0 0 (s2_ex 0 0) 2 [e_ex].
Proof.
  destruct e_ex_hyps as [H1 [H2 [H3 [H4 H5]]]].
  destruct s_cex_values as [Hl [Hp Hr]].
  assert (E : lowered_apex2 s2_ex 0 0 2 [e_ex] = 1).
  { unfold lowered_apex2, paper_apex2, own_apex2. cbn [map fold_right].
    assert (Hse : se e_ex = 101 / 100) by (unfold se, e_ex; cbn [es1 es2]; apply Rmin_left; lra).
    assert (Hsp : s2_ex 0 0 = 1) by (unfold s2_ex; exact Hp).
    rewrite Hse, Hsp, !e_ex_TE by lra.
    rewrite (Rmin_left (101/100) 2) by lra. rewrite (Rmin_left 1 2) by lra.
    apply Rmin_right. lra. }
  split; [exact E|]. split.
  - destruct (lowered_apex2_causal s2_ex 0 0 0 2 [e_ex] H1 H3 H5 ltac:(lra)) as [_ C].
    apply C. left. reflexivity.
  - apply (lowered_apex2_is_corrected s2_ex 0 0 0 2 [e_ex] H1 H3 H5). lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * (3) in 2D: Delta * c < 1 is NOT enough

    p = (0, 0) at tau_p = 0, one facet e = (q1, q2), q1 = (12, -5) at time 0,
    q2 = (12, 5) at time 120/13 (legal base: both >= 0), so
    |p - q1| = |p - q2| = 13 = Delta, the height of p over e is w = 12, the
    front along e has |grad phi_e| = 12/13, and phi_e(F) = 60/13.
    The triangle (p, q1, q2) is acute.
    Field s(x, y, t) = max(1/2, min(2, 1 - t/25 + |x|/25)): in [1/2, 2]
    (alpha0 = atan(1/2) > 0, alpha1 = atan 2 < pi/2), Lipschitz in
    space-time with constant sqrt(2)/25, so Delta * c = 13 sqrt(2)/25 < 1
    (and in time at p with 1/25: Delta * (1/25) = 13/25 < 1).  The old face
    (e, p) has |grad| = 1 = s(p, 0): causal at all three vertices.  But NO
    apex t > 0 is causal at its own cone s(p, t): the face gradient at
    apex time t is (5/13 - t/12, 12/13), and
    |grad(t)|^2 - s(p, t)^2 > 0 for every t > 0.
    The 1D mechanism (Delta * c <= 1) fails because the front is steep
    along e: with a tight front the face gets less steep at rate
    sqrt(s^2 - |grad phi_e|^2)/w per unit of time, and the cone at p
    narrows at rate c; 1D is the case |grad phi_e| = 0. *)

Definition s3 (x y t : R) : R := Rmax (1/2) (Rmin 2 (1 - t / 25 + Rabs x / 25)).

Lemma rmin_lip : forall a x y, Rabs (Rmin a x - Rmin a y) <= Rabs (x - y).
Proof.
  intros a x y. unfold Rmin. destruct (Rle_dec a x); destruct (Rle_dec a y);
  unfold Rabs; repeat destruct Rcase_abs; lra.
Qed.

Lemma e3_grad : forall t,
    gx 12 (-5) 12 5 0 0 0 (120/13) t = 5/13 - t/12 /\
    gy 12 (-5) 12 5 0 0 0 (120/13) t = 12/13.
Proof. intro t. unfold gx, gy, det, ux, uy, vx, vy. split; field. Qed.

Lemma e3_causal : forall sv t,
    causal2 12 (-5) 12 5 0 0 0 (120/13) sv t <-> (5/13 - t/12) ^ 2 + (12/13) ^ 2 <= sv ^ 2.
Proof.
  intros sv t. unfold causal2. destruct (e3_grad t) as [E1 E2]. rewrite E1, E2. tauto.
Qed.

Lemma abs_sum_le_sqrt2 : forall a b d, Rabs a + Rabs b <= sqrt 2 * sqrt (a ^ 2 + b ^ 2 + d ^ 2).
Proof.
  intros a b d.
  rewrite <- sqrt_mult by (try lra; pose proof (pow2_ge_0 a); pose proof (pow2_ge_0 b);
                           pose proof (pow2_ge_0 d); lra).
  pose proof (Rabs_pos a). pose proof (Rabs_pos b).
  rewrite <- (sqrt_pow2 (Rabs a + Rabs b)) by lra.
  apply sqrt_le_1_alt.
  assert (Ea : Rabs a ^ 2 = a ^ 2) by apply pow2_abs.
  assert (Eb : Rabs b ^ 2 = b ^ 2) by apply pow2_abs.
  pose proof (pow2_ge_0 d). pose proof (pow2_ge_0 (Rabs a - Rabs b)).
  nra.
Qed.

Lemma s3_lipschitz : forall x1 y1 t1 x2 y2 t2,
    Rabs (s3 x1 y1 t1 - s3 x2 y2 t2) <=
    sqrt 2 / 25 * sqrt ((t1 - t2) ^ 2 + (x1 - x2) ^ 2 + (y1 - y2) ^ 2).
Proof.
  intros. unfold s3. eapply Rle_trans; [apply rmax_lip|].
  eapply Rle_trans; [apply rmin_lip|].
  pose proof (abs_sum_le_sqrt2 (t1 - t2) (x1 - x2) (y1 - y2)) as H.
  pose proof (Rabs_triang_inv x1 x2). pose proof (Rabs_triang_inv x2 x1).
  rewrite (Rabs_minus_sym x2 x1) in H1.
  assert (Rabs (1 - t1 / 25 + Rabs x1 / 25 - (1 - t2 / 25 + Rabs x2 / 25))
          <= (Rabs (t1 - t2) + Rabs (x1 - x2)) / 25).
  { apply abs_le_iff. pose proof (Rle_abs (t1 - t2)).
    pose proof (Rle_abs (- (t1 - t2))) as Hn. rewrite Rabs_Ropp in Hn.
    split; lra. }
  lra.
Qed.

Lemma sqrt2_lt : 13 * (sqrt 2 / 25) < 1.
Proof.
  assert (sqrt 2 < 25 / 13).
  { rewrite <- (sqrt_pow2 (25/13)) by lra. apply sqrt_lt_1_alt. lra. }
  lra.
Qed.

Theorem td2_condition_not_sufficient :
  (* the hypotheses *)
  (forall x y t, 1/2 <= s3 x y t <= 2) /\
  (forall x1 y1 t1 x2 y2 t2, Rabs (s3 x1 y1 t1 - s3 x2 y2 t2) <=
     sqrt 2 / 25 * sqrt ((t1 - t2) ^ 2 + (x1 - x2) ^ 2 + (y1 - y2) ^ 2)) /\
  dist2 12 (-5) 0 0 = 13 /\ dist2 12 5 0 0 = 13 /\
  13 * (sqrt 2 / 25) < 1 /\
  (forall t1 t2, Rabs (s3 0 0 t1 - s3 0 0 t2) <= 1/25 * Rabs (t1 - t2)) /\ 13 * (1/25) < 1 /\
  det 12 (-5) 12 5 0 0 <> 0 /\ acute 12 (-5) 12 5 0 0 /\ 0 <= 0 /\ 0 <= 120/13 /\
  causal2 12 (-5) 12 5 0 0 0 (120/13) (s3 12 (-5) 0) 0 /\
  causal2 12 (-5) 12 5 0 0 0 (120/13) (s3 12 5 (120/13)) 0 /\
  causal2 12 (-5) 12 5 0 0 0 (120/13) (s3 0 0 0) 0 /\
  (* and no apex above tau_p = 0 is causal at its own cone *)
  forall t, 0 < t -> ~ causal2 12 (-5) 12 5 0 0 0 (120/13) (s3 0 0 t) t.
Proof.
  assert (S0 : forall t, s3 0 0 t = Rmax (1/2) (Rmin 2 (1 - t / 25))).
  { intro t. unfold s3. rewrite Rabs_R0. f_equal. f_equal. field. }
  split.
  { intros x y t. split; [apply Rmax_l|]. unfold s3, Rmax.
    pose proof (Rmin_l 2 (1 - t / 25 + Rabs x / 25)). destruct Rle_dec; lra. }
  split; [exact s3_lipschitz|].
  split; [unfold dist2; rewrite <- (sqrt_pow2 13) by lra; f_equal; ring|].
  split; [unfold dist2; rewrite <- (sqrt_pow2 13) by lra; f_equal; ring|].
  split; [exact sqrt2_lt|].
  split.
  { intros t1 t2. rewrite !S0. eapply Rle_trans; [apply rmax_lip|].
    eapply Rle_trans; [apply rmin_lip|].
    replace (1 - t1 / 25 - (1 - t2 / 25)) with (- (1/25) * (t1 - t2)) by field.
    rewrite Rabs_mult, Rabs_Ropp, (Rabs_pos_eq (1/25)) by lra. lra. }
  split; [lra|].
  split; [unfold det, ux, uy, vx, vy; lra|].
  split; [unfold acute, angle_q1_acute, angle_q2_acute, angle_p_acute; lra|].
  split; [lra|]. split; [lra|].
  split.
  { apply e3_causal. unfold s3. rewrite Rabs_pos_eq by lra.
    rewrite Rmin_right by lra. rewrite Rmax_right by lra. nra. }
  split.
  { apply e3_causal. unfold s3. rewrite Rabs_pos_eq by lra.
    rewrite Rmin_right by lra. rewrite Rmax_right by lra. nra. }
  split.
  { apply e3_causal. rewrite S0. rewrite Rmin_right by lra. rewrite Rmax_right by lra. nra. }
  intros t Ht C. apply e3_causal in C. rewrite S0 in C.
  rewrite (Rmin_right 2 (1 - t / 25)) in C by lra.
  unfold Rmax in C. destruct (Rle_dec (1/2) (1 - t / 25)) as [H|H].
  - (* |grad(t)|^2 - (1 - t/25)^2 = t (t (1/144 - 1/625) + (2/25 - 5/78)) > 0 *)
    assert (K : (5/13 - t/12) ^ 2 + (12/13) ^ 2 - (1 - t / 25) ^ 2
                = t * (t * (1/144 - 1/625) + (2/25 - 5/78))) by field.
    assert (0 < t * (t * (1/144 - 1/625) + (2/25 - 5/78)))
      by (apply Rmult_lt_0_compat; lra).
    lra.
  - assert (0 <= (5/13 - t/12) ^ 2) by apply pow2_ge_0. nra.
Qed.

(** ** (3) in 2D: what does suffice -- a margin of the front over p

    With a time-dependent cone, an apex tau_p + h (h > 0 explicit) is causal
    at every vertex, the apex's own cone s(p, tau_p + h) included, when
    every facet e of the star is high enough above p:
        c * s(p, tau_p) * w_e^2 < phi_e(F) - tau_p            (margin)
    (w_e the height of p over e).  In 1D (|grad phi_e| = 0) with a tight
    front (phi_e(F) - tau_p = s(p) w_e) this is exactly c w_e < 1, the
    paper's condition; in 2D with a tight front it reads
    c w_e s(p) < sqrt(s(p)^2 - |grad phi_e|^2), which the example above
    violates (c w s = 12/25 > 5/13) although Delta * c < 1. *)


Section TimeDependent2D.
  Variable s : R -> R -> R -> R.       (* s x y t *)
  Variables c s0 xp yp taup T : R.
  Variable star : list facet2.

  Hypothesis Hs0 : 0 < s0.
  Hypothesis Hs : forall x y t, s0 <= s x y t.
  Hypothesis Hc : 0 <= c.
  Hypothesis Hlip_t : forall t1 t2, Rabs (s xp yp t1 - s xp yp t2) <= c * Rabs (t1 - t2).
  Hypothesis Hstar : forall e, In e star ->
    dete xp yp e <> 0 /\ es1 e = s (ex1 e) (ey1 e) (et1 e) /\ es2 e = s (ex2 e) (ey2 e) (et2 e).
  Hypothesis Hfront : forall e, In e star -> face_causal_all xp yp (s xp yp taup) e taup.
  Hypothesis Hmargin : forall e, In e star ->
    c * s xp yp taup * WE xp yp e ^ 2 < PF xp yp e - taup.
  Hypothesis HT : taup < T.

  Definition td2_h : R :=
    Rmin (s0 / (1 + c))
      (fold_right Rmin (T - taup)
         (map (fun e => 2 * (PF xp yp e - taup - c * s xp yp taup * WE xp yp e ^ 2)) star)).
  Definition td2_apex : R := taup + td2_h.

  Theorem td2_apex_causal :
      taup < td2_apex <= T /\
      forall e, In e star -> face_causal_all xp yp (s xp yp td2_apex) e td2_apex.
  Proof.
    set (m := fun e => 2 * (PF xp yp e - taup - c * s xp yp taup * WE xp yp e ^ 2)).
    assert (Hq : 0 < s0 / (1 + c)) by (apply Rdiv_lt_0_compat; lra).
    assert (Hf : 0 < fold_right Rmin (T - taup) (map m star)).
    { clear -Hmargin HT. induction star as [|e l IH]; simpl; [lra|].
      apply Rmin_glb_lt.
      - specialize (Hmargin e (or_introl eq_refl)). unfold m. lra.
      - apply IH. intros e' He'. apply Hmargin. right. exact He'. }
    assert (Hh0 : 0 < td2_h) by (unfold td2_h; apply Rmin_glb_lt; fold m; lra).
    assert (Hh1 : td2_h <= s0 / (1 + c)) by apply Rmin_l.
    assert (Hh2 : td2_h <= fold_right Rmin (T - taup) (map m star)) by (unfold td2_h; fold m; apply Rmin_r).
    assert (HhT : td2_h <= T - taup).
    { pose proof (fold_min_le_T m (T - taup) star). lra. }
    split; [unfold td2_apex; lra|].
    intros e He. destruct (Hstar e He) as [Hd _].
    assert (Hme : td2_h <= m e).
    { pose proof (fold_min_le m (T - taup) star e He). lra. }
    pose proof (Hmargin e He) as Hmg.
    destruct (Hfront e He) as [F1 [F2 F3]].
    change (c2 xp yp e (es1 e) taup) in F1. change (c2 xp yp e (es2 e) taup) in F2.
    change (c2 xp yp e (s xp yp taup) taup) in F3.
    rewrite (c2_formula xp yp e _ _ Hd) in F1. rewrite (c2_formula xp yp e _ _ Hd) in F2.
    rewrite (c2_formula xp yp e _ _ Hd) in F3.
    unfold face_causal_all.
    change (c2 xp yp e (es1 e) td2_apex /\ c2 xp yp e (es2 e) td2_apex /\
            c2 xp yp e (s xp yp td2_apex) td2_apex).
    rewrite !(c2_formula xp yp e _ _ Hd).
    set (h := td2_h) in *. set (d := PF xp yp e - taup) in *.
    set (W := WE xp yp e) in *. set (sp0 := s xp yp taup) in *.
    assert (HW : 0 < W) by (apply w_pos; exact Hd).
    assert (Et : td2_apex - PF xp yp e = h - d) by (unfold td2_apex, d, h; ring).
    assert (E0 : taup - PF xp yp e = - d) by (unfold d; ring).
    rewrite Et. rewrite E0 in F1, F2, F3.
    pose proof (Hs xp yp taup) as Hsp0. fold sp0 in Hsp0.
    assert (Hcw : 0 <= c * sp0 * W ^ 2)
      by (apply Rmult_le_pos; [apply Rmult_le_pos; lra|apply pow2_ge_0]).
    assert (Hhd : h <= 2 * d) by (unfold m in Hme; fold d sp0 W in Hme; lra).
    (* the face gets less steep: ((h - d)/W)^2 = (d/W)^2 - h (2 d - h) / W^2 *)
    assert (Ex : ((h - d) / W) ^ 2 = ((- d) / W) ^ 2 - h * (2 * d - h) / W ^ 2)
      by (field; lra).
    assert (Hdec : 0 <= h * (2 * d - h) / W ^ 2).
    { apply Rdiv_le_0_compat; [apply Rmult_le_pos; lra|]. apply pow_lt. exact HW. }
    split; [lra|]. split; [lra|].
    (* the apex's own cone: s(p, tau_p + h) >= sp0 - c h >= 0 *)
    set (spt := s xp yp td2_apex).
    assert (Hspt : sp0 - c * h <= spt).
    { pose proof (Hlip_t td2_apex taup) as L. fold spt sp0 in L.
      replace (td2_apex - taup) with h in L by (unfold td2_apex, h; ring).
      rewrite (Rabs_pos_eq h) in L by lra. apply abs_le_iff in L. lra. }
    assert (Hch : c * h <= s0).
    { assert (h * (1 + c) <= s0).
      { apply (Rmult_le_compat_r (1 + c)) in Hh1; [|lra].
        replace (s0 / (1 + c) * (1 + c)) with s0 in Hh1 by (field; lra). exact Hh1. }
      nra. }
    assert (Hsq : (sp0 - c * h) ^ 2 <= spt ^ 2).
    { pose proof (Hs xp yp td2_apex). fold spt in H. nra. }
    (* h (2 d - h) / W^2 >= 2 sp0 c h, from h <= 2 (d - c sp0 W^2) *)
    assert (Hk : 2 * sp0 * c * h <= h * (2 * d - h) / W ^ 2).
    { assert (HW2 : 0 < W ^ 2) by (apply pow_lt; exact HW).
      apply (Rmult_le_reg_r (W ^ 2)); [exact HW2|].
      replace (h * (2 * d - h) / W ^ 2 * W ^ 2) with (h * (2 * d - h)) by (field; lra).
      assert (h <= 2 * (d - c * sp0 * W ^ 2)) by (unfold m in Hme; fold d sp0 W in Hme; lra).
      assert (2 * c * sp0 * W ^ 2 <= 2 * d - h) by lra.
      assert (h * (2 * c * sp0 * W ^ 2) <= h * (2 * d - h)) by (apply Rmult_le_compat_l; lra).
      lra. }
    assert (0 <= (c * h) ^ 2) by apply pow2_ge_0.
    assert (Eq : (sp0 - c * h) ^ 2 = sp0 ^ 2 - 2 * sp0 * c * h + (c * h) ^ 2) by ring.
    lra.
  Qed.
End TimeDependent2D.

(** the same facet as in [td2_condition_not_sufficient], with a cone that
    narrows at rate c = 1/50 < (60/13)/144 (the margin holds):
    s(x, y, t) = max(1/2, 1 - t/50 + |x|/50), T = 10.  The explicit apex is
    tau_p + 25/51, and the face is causal at its three vertices, the apex's
    own cone s(p, 25/51) included. *)
Definition s4 (x y t : R) : R := Rmax (1/2) (1 - t / 50 + Rabs x / 50).
Definition e4 : facet2 := mkFacet2 12 (-5) 12 5 0 (120/13) (s4 12 (-5) 0) (s4 12 5 (120/13)).

Lemma e4_PF : PF 0 0 e4 = 60 / 13.
Proof.
  unfold PF, e4, phiF, a1, a2, L2, ux, uy, vx, vy. cbn [ex1 ey1 ex2 ey2 et1 et2]. field.
Qed.

Lemma e4_WE : WE 0 0 e4 = 12.
Proof.
  unfold WE, e4, w. cbn [ex1 ey1 ex2 ey2].
  replace (L2 12 (-5) 12 5) with (10 * 10) by (unfold L2, ux, uy; ring).
  rewrite sqrt_square by lra.
  replace (det 12 (-5) 12 5 0 0) with 120 by (unfold det, ux, uy, vx, vy; ring).
  rewrite Rabs_pos_eq by lra. field.
Qed.

Example td2_example :
  td2_apex s4 (1/50) (1/2) 0 0 0 10 [e4] = 25 / 51 /\
  face_causal_all 0 0 (s4 0 0 (25 / 51)) e4 (25 / 51).
Proof.
  assert (S0 : forall t, s4 0 0 t = Rmax (1/2) (1 - t / 50)).
  { intro t. unfold s4. rewrite Rabs_R0. f_equal. field. }
  assert (Sp : s4 0 0 0 = 1).
  { rewrite S0. rewrite Rmax_right by lra. field. }
  assert (E : td2_apex s4 (1/50) (1/2) 0 0 0 10 [e4] = 25 / 51).
  { unfold td2_apex, td2_h. cbn [map fold_right]. rewrite e4_PF, e4_WE, Sp.
    replace (1 / 2 / (1 + 1 / 50)) with (25 / 51) by field.
    replace (12 ^ 2) with 144 by ring.
    unfold Rmin. repeat destruct Rle_dec; lra. }
  split; [exact E|]. rewrite <- E.
  apply (td2_apex_causal s4 (1/50) (1/2) 0 0 0 10 [e4]).
  - lra.
  - intros; apply Rmax_l.
  - lra.
  - intros t1 t2. rewrite !S0. eapply Rle_trans; [apply rmax_lip|].
    replace (1 - t1 / 50 - (1 - t2 / 50)) with (- (1/50) * (t1 - t2)) by field.
    rewrite Rabs_mult, Rabs_Ropp, (Rabs_pos_eq (1/50)) by lra. lra.
  - intros e He. simpl in He. destruct He as [Ee|[]]. subst e.
    split; [unfold dete, e4, det, ux, uy, vx, vy; cbn [ex1 ey1 ex2 ey2]; lra|].
    split; reflexivity.
  - intros e He. simpl in He. destruct He as [Ee|[]]. subst e.
    unfold face_causal_all, e4. cbn [ex1 ey1 ex2 ey2 et1 et2 es1 es2].
    rewrite !e3_causal. rewrite Sp. unfold s4.
    rewrite (Rabs_pos_eq 12) by lra.
    rewrite (Rmax_right (1/2) (1 - 0 / 50 + 12 / 50)) by lra.
    rewrite (Rmax_right (1/2) (1 - 120 / 13 / 50 + 12 / 50)) by lra.
    split; [|split]; nra.
  - intros e He. simpl in He. destruct He as [Ee|[]]. subst e.
    rewrite e4_PF, e4_WE, Sp. replace (12 ^ 2) with 144 by ring. lra.
  - lra.
  - left. reflexivity.
Qed.
