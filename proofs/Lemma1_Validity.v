(* Lemma1_Validity.v -- Lemma 1 (Validity) of Ungor & Sheffer, n = 1 and n = 2.

   What is proved (notation of ApexFormula.v; 2D in general coordinates):

   - [foot_strictly_inside]: if the space triangle K = (q1, q2, p) is acute
     (all three angles < 90 degrees, expressed as positive dot products;
     only the angles at q1 and q2 are used) then the foot F of the altitude
     from p lies strictly inside the facet e = (q1, q2): its barycentric
     weights a1, a2 on e are > 0 and sum to 1.
   - [apex_above_base]: with a legal base (tau(p) <= t1, tau(p) <= t2,
     Definition 6) and |grad phi_e| < s, the per-facet apex
     T_e = phi_e(F) + w sqrt(s^2 - |grad phi_e|^2) satisfies
        T_e - tau(p) >= w sqrt(s^2 - |grad phi_e|^2) > 0.
   - [apex_height_min_weight]: the paper's min-weight bound, in the form
        T_e - tau(p) >= min(a1, a2) * delta * s
     for any delta > 0 with delta <= w (the height of p) and
     delta <= |q2 - q1|, assuming only |grad phi_e| <= s (the front is causal
     along e; equality allowed).  [edge_ge_height] shows that
     delta <= |q2 - q1| follows from delta <= the height of q2 over the line
     q1 p, so "delta = smallest height of the triangle" suffices
     ([apex_height_min_height]).  Since s = tan(alpha) >= sin(alpha) >= ...
     ([sin_le_tan]) this implies the paper's
        h(p) >= min(a_i) * delta * sin(alpha_0)   ([apex_height_paper_form]).
   - [tent_volume]: the space-time tetrahedron (q1,t1) (q2,t2) (p,tau_p)
     (p,t') has 6 * signed volume = (t' - tau_p) * det(q2 - q1, p - q1),
     so it has the orientation of the space triangle and positive volume
     when t' > tau_p; if t' >= tau_p + h (h >= 0) and delta bounds the
     triangle's heights, 6 * volume >= h * delta^2
     ([tent_volume_lower_bound]); with h from the height bounds this is the
     epsilon of Lemma 1.
   - [tent_apex_above_base]: the tent apex = min over the star of the
     per-facet apexes, capped at the slab end T > tau(p), is at least
     tau(p) + min(b, T - tau(p)) when every facet's apex is >= tau(p) + b.
   - 1D: [apex_above_base_1d]: T_q = tau_q + s |x_p - x_q| >= tau_p + s w.
*)

Require Import Reals Lra Psatz List.
Require Import Tents.ApexFormula.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Elementary lemmas *)

Lemma sum_ge_norm :
  forall G R s, 0 <= G -> 0 <= R -> 0 <= s -> G ^ 2 + R ^ 2 = s ^ 2 -> s <= G + R.
Proof. intros G R s HG HR Hs E. nra. Qed.

(** the concavity step of the paper's Figure 11 argument *)
Lemma min_weight_step :
  forall A W G R s, 0 <= A -> 0 <= W -> 0 <= G -> 0 <= R -> 0 <= s ->
    G ^ 2 + R ^ 2 = s ^ 2 -> Rmin A W * s <= A * G + W * R.
Proof.
  intros A W G R s HA HW HG HR Hs E.
  pose proof (sum_ge_norm G R s HG HR Hs E).
  assert (Hm1 : Rmin A W <= A) by apply Rmin_l.
  assert (Hm2 : Rmin A W <= W) by apply Rmin_r.
  assert (Hm0 : 0 <= Rmin A W) by (apply Rmin_glb; auto).
  nra.
Qed.

Lemma sin_le_tan : forall x, 0 < x < PI / 2 -> sin x <= tan x.
Proof.
  intros x [H1 H2].
  assert (Hc : 0 < cos x) by (apply cos_gt_0; lra).
  assert (Hs : 0 < sin x) by (apply sin_gt_0; pose proof PI_RGT_0; lra).
  assert (Hc1 : cos x <= 1) by (pose proof (COS_bound x); lra).
  unfold tan. apply (Rmult_le_reg_r (cos x)); [exact Hc|].
  unfold Rdiv. rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra. nra.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 2 *)

Section TwoD.
  Variables x1 y1 x2 y2 xp yp t1 t2 taup s : R.

  Local Notation D := (det x1 y1 x2 y2 xp yp).
  Local Notation LL := (L2 x1 y1 x2 y2).
  Local Notation A1 := (a1 x1 y1 x2 y2 xp yp).
  Local Notation A2 := (a2 x1 y1 x2 y2 xp yp).
  Local Notation W := (w x1 y1 x2 y2 xp yp).
  Local Notation G2 := (gradphi2 x1 y1 x2 y2 t1 t2).
  Local Notation PF := (phiF x1 y1 x2 y2 xp yp t1 t2).
  Local Notation TE := (T_e x1 y1 x2 y2 xp yp t1 t2 s).

  Hypothesis Hdet : D <> 0.

  (** acute triangle, angles as dot products *)
  Definition angle_q1_acute := (x2 - x1) * (xp - x1) + (y2 - y1) * (yp - y1) > 0.
  Definition angle_q2_acute := (x1 - x2) * (xp - x2) + (y1 - y2) * (yp - y2) > 0.
  Definition angle_p_acute  := (x1 - xp) * (x2 - xp) + (y1 - yp) * (y2 - yp) > 0.
  Definition acute := angle_q1_acute /\ angle_q2_acute /\ angle_p_acute.

  Theorem foot_strictly_inside : acute -> 0 < A1 /\ 0 < A2 /\ A1 + A2 = 1.
  Proof.
    intros [Hq1 [Hq2 _]]. pose proof (L2_pos x1 y1 x2 y2 xp yp Hdet) as HL.
    unfold angle_q1_acute, angle_q2_acute in *.
    unfold a1, a2, ux, uy, vx, vy in *. unfold L2, ux, uy in HL |- *.
    split; [|split].
    - replace (1 - ((x2 - x1) * (xp - x1) + (y2 - y1) * (yp - y1)) /
                   ((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1)))
        with (((x1 - x2) * (xp - x2) + (y1 - y2) * (yp - y2)) /
              ((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1))) by (field; lra).
      apply Rdiv_lt_0_compat; lra.
    - apply Rdiv_lt_0_compat; lra.
    - ring.
  Qed.

  Hypothesis Hs : 0 <= s.
  Hypothesis Hlegal1 : taup <= t1.
  Hypothesis Hlegal2 : taup <= t2.

  Lemma phiF_ge_base : acute -> taup <= PF.
  Proof.
    intro Hac. destruct (foot_strictly_inside Hac) as [H1 [H2 H3]].
    unfold phiF. fold A1 A2. nra.
  Qed.

  Theorem apex_above_base :
    acute -> G2 < s ^ 2 ->
    W * sqrt (s ^ 2 - G2) <= TE - taup /\ 0 < W * sqrt (s ^ 2 - G2).
  Proof.
    intros Hac HG. pose proof (phiF_ge_base Hac).
    pose proof (w_pos x1 y1 x2 y2 xp yp Hdet).
    assert (0 < sqrt (s ^ 2 - G2)) by (apply sqrt_lt_R0; lra).
    unfold T_e. split; [lra|]. nra.
  Qed.

  Theorem apex_height_min_weight :
    forall delta, acute -> 0 < delta -> delta <= W -> delta <= sqrt LL ->
      G2 <= s ^ 2 -> Rmin A1 A2 * delta * s <= TE - taup.
  Proof.
    intros delta Hac Hd HdW HdL HG.
    destruct (foot_strictly_inside Hac) as [Ha1 [Ha2 Hsum]].
    pose proof (L2_pos x1 y1 x2 y2 xp yp Hdet) as HL.
    pose proof (w_pos x1 y1 x2 y2 xp yp Hdet) as Hw.
    set (L := sqrt LL) in *.
    assert (HL0 : 0 < L) by (apply sqrt_lt_R0; lra).
    assert (HLL : L * L = LL) by (apply sqrt_sqrt; lra).
    set (R := sqrt (s ^ 2 - G2)) in *.
    assert (HR0 : 0 <= R) by apply sqrt_pos.
    assert (HRR : R * R = s ^ 2 - G2) by (apply sqrt_sqrt; lra).
    assert (HG2 : G2 = (t2 - t1) ^ 2 / LL) by reflexivity.
    assert (Hmin1 : Rmin A1 A2 <= A1) by apply Rmin_l.
    assert (Hmin2 : Rmin A1 A2 <= A2) by apply Rmin_r.
    assert (Hm0 : 0 < Rmin A1 A2) by (apply Rmin_glb_lt; auto).
    assert (HPF : PF = A1 * t1 + A2 * t2) by reflexivity.
    unfold T_e. fold R. fold A1 A2 in HPF |- *.
    destruct (Rle_dec t1 t2) as [Hle|Hle].
    - (* lowest end of e is q1: T_e - t1 = a2 (t2 - t1) + w R *)
      set (G := (t2 - t1) / L).
      assert (HG0 : 0 <= G) by (apply Rdiv_le_0_compat; lra).
      assert (HGG : G ^ 2 + R ^ 2 = s ^ 2).
      { unfold G. rewrite HG2 in HRR. rewrite <- HLL in HRR.
        replace (R ^ 2) with (R * R) by ring. rewrite HRR. field. lra. }
      pose proof (min_weight_step (A2 * L) W G R s) as K.
      assert (E : A2 * L * G = A2 * (t2 - t1)) by (unfold G; field; lra).
      assert (Hmm : Rmin A1 A2 * delta <= Rmin (A2 * L) W).
      { apply Rmin_glb.
        - apply Rle_trans with (A2 * delta).
          + apply Rmult_le_compat_r; lra.
          + apply Rmult_le_compat_l; lra.
        - assert (Rmin A1 A2 <= 1) by lra.
          apply Rle_trans with (1 * delta); [apply Rmult_le_compat_r|]; lra. }
      assert (Rmin A1 A2 * delta * s <= Rmin (A2 * L) W * s)
        by (apply Rmult_le_compat_r; lra).
      assert (Rmin (A2 * L) W * s <= A2 * L * G + W * R).
      { apply K; try lra; try (apply Rmult_le_pos; lra). }
      assert (PF = t1 + A2 * (t2 - t1))
        by (rewrite HPF; replace A1 with (1 - A2) by lra; ring).
      lra.
    - (* lowest end of e is q2: T_e - t2 = a1 (t1 - t2) + w R *)
      set (G := (t1 - t2) / L).
      assert (HG0 : 0 <= G) by (apply Rdiv_le_0_compat; lra).
      assert (HGG : G ^ 2 + R ^ 2 = s ^ 2).
      { unfold G. rewrite HG2 in HRR. rewrite <- HLL in HRR.
        replace (R ^ 2) with (R * R) by ring. rewrite HRR. field. lra. }
      pose proof (min_weight_step (A1 * L) W G R s) as K.
      assert (E : A1 * L * G = A1 * (t1 - t2)) by (unfold G; field; lra).
      assert (Hmm : Rmin A1 A2 * delta <= Rmin (A1 * L) W).
      { apply Rmin_glb.
        - apply Rle_trans with (A1 * delta).
          + apply Rmult_le_compat_r; lra.
          + apply Rmult_le_compat_l; lra.
        - assert (Rmin A1 A2 <= 1) by lra.
          apply Rle_trans with (1 * delta); [apply Rmult_le_compat_r|]; lra. }
      assert (Rmin A1 A2 * delta * s <= Rmin (A1 * L) W * s)
        by (apply Rmult_le_compat_r; lra).
      assert (Rmin (A1 * L) W * s <= A1 * L * G + W * R).
      { apply K; try lra; try (apply Rmult_le_pos; lra). }
      assert (PF = t2 + A1 * (t1 - t2))
        by (rewrite HPF; replace A2 with (1 - A1) by lra; ring).
      lra.
  Qed.

  (** The height of q2 over the line (q1, p) is |det| / |p - q1|; every
      edge is at least as long as the heights on its neighbouring edges. *)
  Definition height_q2 := Rabs D / sqrt ((xp - x1) ^ 2 + (yp - y1) ^ 2).

  Lemma edge_ge_height : height_q2 <= sqrt LL.
  Proof.
    pose proof (L2_pos x1 y1 x2 y2 xp yp Hdet) as HL.
    set (V2 := (xp - x1) ^ 2 + (yp - y1) ^ 2).
    assert (HV : 0 < V2).
    { unfold V2. destruct (Req_dec (xp - x1) 0) as [E|E].
      - assert (yp - y1 <> 0).
        { intro E2. apply Hdet. unfold det, vx, vy. rewrite E, E2. ring. }
        pose proof (Rsqr_pos_lt _ H). pose proof (pow2_ge_0 (xp - x1)).
        unfold Rsqr in *. lra.
      - pose proof (Rsqr_pos_lt _ E). pose proof (pow2_ge_0 (yp - y1)).
        unfold Rsqr in *. lra. }
    assert (Hlag : D * D <= LL * V2).
    { unfold V2, det, L2, ux, uy, vx, vy.
      assert (0 <= ((x2 - x1) * (xp - x1) + (y2 - y1) * (yp - y1)) ^ 2) by apply pow2_ge_0.
      nra. }
    unfold height_q2. fold V2.
    assert (Hsv : 0 < sqrt V2) by (apply sqrt_lt_R0; lra).
    apply (Rmult_le_reg_r (sqrt V2)); [exact Hsv|].
    unfold Rdiv. rewrite Rmult_assoc, Rinv_l, Rmult_1_r by lra.
    rewrite <- sqrt_mult_alt by lra.
    rewrite <- (sqrt_Rsqr_abs D). apply sqrt_le_1_alt. unfold Rsqr. exact Hlag.
  Qed.

  (** delta = any lower bound of the heights of the triangle *)
  Theorem apex_height_min_height :
    forall delta, acute -> 0 < delta -> delta <= W -> delta <= height_q2 ->
      G2 <= s ^ 2 -> Rmin A1 A2 * delta * s <= TE - taup.
  Proof.
    intros delta Hac Hd HW Hq HG. apply apex_height_min_weight; auto.
    pose proof edge_ge_height. lra.
  Qed.

  (** The paper's form: s = tan(alpha) >= tan(alpha_0) >= sin(alpha_0). *)
  Theorem apex_height_paper_form :
    forall delta alpha0, acute -> 0 < delta -> delta <= W -> delta <= height_q2 ->
      G2 <= s ^ 2 -> 0 < alpha0 < PI / 2 -> tan alpha0 <= s ->
      Rmin A1 A2 * delta * sin alpha0 <= TE - taup.
  Proof.
    intros delta alpha0 Hac Hd HW Hq HG Ha Ht.
    pose proof (apex_height_min_height delta Hac Hd HW Hq HG).
    pose proof (sin_le_tan alpha0 Ha).
    destruct (foot_strictly_inside Hac) as [Ha1 [Ha2 _]].
    assert (0 < Rmin A1 A2) by (apply Rmin_glb_lt; auto).
    assert (Rmin A1 A2 * delta * sin alpha0 <= Rmin A1 A2 * delta * s).
    { apply Rmult_le_compat_l; [nra|lra]. }
    lra.
  Qed.

  (** 6 x signed volume of the tent simplex (q1,t1) (q2,t2) (p,taup) (p,t'),
      as the 3x3 determinant of the edge vectors from (p, taup). *)
  Definition det3 (a11 a12 a13 a21 a22 a23 a31 a32 a33 : R) :=
    a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31)
    + a13 * (a21 * a32 - a22 * a31).

  Definition tent_det (t' : R) :=
    det3 (x1 - xp) (y1 - yp) (t1 - taup)
         (x2 - xp) (y2 - yp) (t2 - taup)
         0 0 (t' - taup).

  Theorem tent_volume : forall t', tent_det t' = (t' - taup) * D.
  Proof. intro. unfold tent_det, det3, det, ux, uy, vx, vy. ring. Qed.

  Lemma abs_det_eq : Rabs D = W * sqrt LL.
  Proof.
    pose proof (L2_pos x1 y1 x2 y2 xp yp Hdet).
    assert (0 < sqrt LL) by (apply sqrt_lt_R0; lra).
    unfold w. field. lra.
  Qed.

  (** a tent simplex of height h >= 0 over a triangle whose heights are
      >= delta has 6 * volume >= h * delta^2; with h the height bound of
      [apex_height_min_height] (or of [tent_apex_above_base] for the capped
      minimum over the star) this is the epsilon of Lemma 1. *)
  Theorem tent_volume_lower_bound :
    forall delta h t', 0 < delta -> delta <= W -> delta <= height_q2 ->
      0 <= h -> taup + h <= t' -> h * (delta * delta) <= Rabs (tent_det t').
  Proof.
    intros delta h t' Hd HW Hq Hh Ht.
    pose proof edge_ge_height as He.
    rewrite tent_volume, Rabs_mult, abs_det_eq.
    assert (Hpos : 0 <= t' - taup) by lra.
    rewrite (Rabs_pos_eq _ Hpos).
    assert (delta * delta <= W * sqrt LL) by nra.
    apply Rmult_le_compat; nra.
  Qed.
End TwoD.

(* ------------------------------------------------------------------ *)
(** * The tent apex: minimum over the star, capped at the slab end *)

Definition tent_apex (T : R) (facet_apexes : list R) : R := fold_right Rmin T facet_apexes.

Theorem tent_apex_above_base :
  forall T taup b (l : list R), 0 < b -> taup < T ->
    (forall te, In te l -> taup + b <= te) ->
    taup + Rmin b (T - taup) <= tent_apex T l /\ taup < tent_apex T l.
Proof.
  intros T taup b l Hb HT Hl.
  assert (H : taup + Rmin b (T - taup) <= tent_apex T l).
  { induction l as [|x l IH]; simpl.
    - pose proof (Rmin_r b (T - taup)). lra.
    - apply Rmin_glb.
      + pose proof (Rmin_l b (T - taup)). pose proof (Hl x (or_introl eq_refl)). lra.
      + apply IH. intros te Hte. apply Hl. right. exact Hte. }
  split; [exact H|].
  assert (0 < Rmin b (T - taup)) by (apply Rmin_glb_lt; lra). lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 1 *)

Theorem apex_above_base_1d :
  forall xq xp tauq taup s, xp <> xq -> 0 < s -> taup <= tauq ->
    taup + s * w1 xq xp <= apex1 xq xp tauq s /\ taup < apex1 xq xp tauq s.
Proof.
  intros xq xp tauq taup s Hx Hs Hl.
  pose proof (w1_pos xq xp Hx). unfold apex1. split; nra.
Qed.
