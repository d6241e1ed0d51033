(* ApexFormula.v -- the apex formula of a tent face (Definition 5 of
   Ungor & Sheffer, "Pitching tents in space-time", as restated in
   shared/design/tent-pitching.md).

   What is proved (over Coq's standard real numbers):

   n = 1.  Facet e = one vertex q at (x_q, tau_q), base p at x_p <> x_q, apex
     p' = (x_p, t).  The new face is the segment q p'; its slope is
     (t - tau_q) / (x_p - x_q), its squared slope is ((t - tau_q) / w)^2 with
     w = |x_p - x_q|, it is causal (slope^2 <= s^2) exactly for
     t in [tau_q - w s, tau_q + w s], the largest causal time is
     T_q = tau_q + s w, and the causal times form an interval (convexity).

   n = 2.  General coordinates, no "without loss of generality": facet
     e = (q1, q2) with q1 = (x1, y1), q2 = (x2, y2) and front times t1, t2;
     base p = (xp, yp) not on the line q1 q2 (det <> 0); apex p' = (xp, yp, t).
     With u = q2 - q1, v = p - q1:
       - the gradient g(t) of the affine time function of the face
         (q1,t1) (q2,t2) (p,t) is given by Cramer's rule, it is the unique
         vector with g.u = t2 - t1, g.v = t - t1, and it is affine in t;
       - the foot F of p on the line of e is F = a1 q1 + a2 q2 with
         barycentric weights a2 = (u.v)/|u|^2, a1 = 1 - a2, (p - F).u = 0,
         and w = |det(u,v)| / |u| = |p - F| > 0 is the height of p over e;
       - phi_e, the affine function equal to t1, t2 on q1, q2 and constant
         along the normal of e, has phi_e(F) = a1 t1 + a2 t2 and
         |grad phi_e|^2 = (t2 - t1)^2 / |u|^2;
       - THE APEX FORMULA:
           |g(t)|^2 = |grad phi_e|^2 + ((t - phi_e(F)) / w)^2 ;
       - hence the face is causal (|g|^2 <= s^2) iff |grad phi_e|^2 <= s^2
         and  phi_e(F) - w sqrt(s^2 - |grad phi_e|^2) <= t
                                  <= phi_e(F) + w sqrt(s^2 - |grad phi_e|^2);
       - T_e = phi_e(F) + w sqrt(s^2 - |grad phi_e|^2) is the largest
         causal time (it is causal and every causal time is <= T_e);
       - any t between two causal times is causal (convexity), and more
         generally, for ANY affine vector function a + t b in R^2 and any
         bound s, the set {t | |a + t b|^2 <= s^2} is convex
         (affine_sq_convex); this is what Lemma 2 uses at every vertex. *)

Require Import Reals Lra Psatz.
Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Generic facts *)

Lemma Rdiv_le_0_compat : forall a b, 0 <= a -> 0 < b -> 0 <= a / b.
Proof. intros a b Ha Hb. unfold Rdiv. apply Rle_mult_inv_pos; assumption. Qed.

Lemma sq_le_sq_abs : forall x r, 0 <= r -> (x * x <= r * r <-> - r <= x <= r).
Proof.
  intros x r Hr; split.
  - intro H. split.
    + destruct (Rle_dec (- r) x) as [h|h]; [exact h|]. exfalso. nra.
    + destruct (Rle_dec x r) as [h|h]; [exact h|]. exfalso. nra.
  - intros [H1 H2]. nra.
Qed.

(** Convexity of the squared norm along an affine line in R^2: if
    a + ta b and a + tb b both satisfy |.|^2 <= s2, so does a + t b for
    every t between ta and tb.  (No formula needed: the face gradient is
    affine in the apex time, see [grad2_affine].) *)
Lemma affine_sq_convex :
  forall ax ay bx by_ s2 ta tb t,
    (ax + ta * bx) ^ 2 + (ay + ta * by_) ^ 2 <= s2 ->
    (ax + tb * bx) ^ 2 + (ay + tb * by_) ^ 2 <= s2 ->
    ta <= t <= tb ->
    (ax + t * bx) ^ 2 + (ay + t * by_) ^ 2 <= s2.
Proof.
  intros ax ay bx by_ s2 ta tb t Ha Hb [H1 H2].
  destruct (Req_dec ta tb) as [E|E].
  - assert (t = ta) by lra. subst. exact Ha.
  - set (l := (t - ta) / (tb - ta)).
    assert (Hl0 : 0 <= l) by (unfold l; apply Rdiv_le_0_compat; lra).
    assert (Hl1 : l <= 1).
    { unfold l. apply (Rmult_le_reg_r (tb - ta)); [lra|].
      field_simplify; lra. }
    assert (Ht : t = (1 - l) * ta + l * tb) by (unfold l; field; lra).
    rewrite Ht.
    (* |(1-l) A + l B|^2 <= (1-l)|A|^2 + l |B|^2 *)
    set (Ax := ax + ta * bx). set (Ay := ay + ta * by_).
    set (Bx := ax + tb * bx). set (By := ay + tb * by_).
    assert (Ex : ax + ((1 - l) * ta + l * tb) * bx = (1 - l) * Ax + l * Bx)
      by (unfold Ax, Bx; ring).
    assert (Ey : ay + ((1 - l) * ta + l * tb) * by_ = (1 - l) * Ay + l * By)
      by (unfold Ay, By; ring).
    rewrite Ex, Ey.
    assert (K : ((1 - l) * Ax + l * Bx) ^ 2 + ((1 - l) * Ay + l * By) ^ 2
                = (1 - l) * (Ax ^ 2 + Ay ^ 2) + l * (Bx ^ 2 + By ^ 2)
                  - l * (1 - l) * ((Ax - Bx) ^ 2 + (Ay - By) ^ 2)) by ring.
    rewrite K.
    assert (0 <= l * (1 - l) * ((Ax - Bx) ^ 2 + (Ay - By) ^ 2)).
    { apply Rmult_le_pos; [nra|].
      apply Rplus_le_le_0_compat; apply pow2_ge_0. }
    assert (HA : Ax ^ 2 + Ay ^ 2 <= s2) by (unfold Ax, Ay; exact Ha).
    assert (HB : Bx ^ 2 + By ^ 2 <= s2) by (unfold Bx, By; exact Hb).
    assert ((1 - l) * (Ax ^ 2 + Ay ^ 2) <= (1 - l) * s2)
      by (apply Rmult_le_compat_l; lra).
    assert (l * (Bx ^ 2 + By ^ 2) <= l * s2) by (apply Rmult_le_compat_l; lra).
    lra.
Qed.

(** The same in 1D (a scalar affine function a + t b). *)
Lemma affine_sq_convex_1d :
  forall a b s2 ta tb t,
    (a + ta * b) ^ 2 <= s2 -> (a + tb * b) ^ 2 <= s2 -> ta <= t <= tb ->
    (a + t * b) ^ 2 <= s2.
Proof.
  intros a b s2 ta tb t Ha Hb Ht.
  pose proof (affine_sq_convex a 0 b 0 s2 ta tb t) as H.
  replace ((0 + ta * 0) ^ 2) with 0 in H by ring.
  replace ((0 + tb * 0) ^ 2) with 0 in H by ring.
  replace ((0 + t * 0) ^ 2) with 0 in H by ring.
  rewrite !Rplus_0_r in H. auto.
Qed.

(** Causal window of |grad|^2 = G2 + ((t - c)/w)^2. *)
Lemma window :
  forall G2 c w s t, 0 < w -> 0 <= G2 -> 0 <= s ->
    (G2 + ((t - c) / w) ^ 2 <= s ^ 2 <->
     G2 <= s ^ 2 /\
     c - w * sqrt (s ^ 2 - G2) <= t <= c + w * sqrt (s ^ 2 - G2)).
Proof.
  intros G2 c w s t Hw HG Hs.
  assert (Hq : ((t - c) / w) ^ 2 = (t - c) * (t - c) / (w * w))
    by (field; lra).
  split.
  - intro H.
    assert (Hpos : 0 <= ((t - c) / w) ^ 2) by (apply pow2_ge_0).
    assert (HG2 : G2 <= s ^ 2) by lra. split; [exact HG2|].
    set (r := sqrt (s ^ 2 - G2)).
    assert (Hr0 : 0 <= r) by apply sqrt_pos.
    assert (Hr2 : r * r = s ^ 2 - G2) by (apply sqrt_sqrt; lra).
    assert (Hwr : 0 <= w * r) by nra.
    assert (Hx : (t - c) * (t - c) <= (w * r) * (w * r)).
    { assert (((t - c) / w) ^ 2 <= r * r) by lra.
      rewrite Hq in H0.
      apply (Rmult_le_compat_r (w * w)) in H0; [|nra].
      replace ((t - c) * (t - c) / (w * w) * (w * w)) with ((t - c) * (t - c))
        in H0 by (field; lra).
      nra. }
    apply (sq_le_sq_abs (t - c) (w * r) Hwr) in Hx. lra.
  - intros [HG2 [H1 H2]].
    set (r := sqrt (s ^ 2 - G2)) in *.
    assert (Hr0 : 0 <= r) by apply sqrt_pos.
    assert (Hr2 : r * r = s ^ 2 - G2) by (apply sqrt_sqrt; lra).
    assert (Hwr : 0 <= w * r) by nra.
    assert (Hx : (t - c) * (t - c) <= (w * r) * (w * r)).
    { apply sq_le_sq_abs; [exact Hwr| lra]. }
    rewrite Hq.
    assert ((t - c) * (t - c) / (w * w) <= r * r).
    { apply (Rmult_le_reg_r (w * w)); [nra|].
      replace ((t - c) * (t - c) / (w * w) * (w * w)) with ((t - c) * (t - c))
        by (field; lra). nra. }
    lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * n = 1 *)

Section OneD.
  Variables xq xp tauq s : R.
  Hypothesis Hxne : xp <> xq.
  Hypothesis Hs : 0 <= s.

  Definition slope1 (t : R) : R := (t - tauq) / (xp - xq).
  Definition w1 : R := Rabs (xp - xq).
  Definition causal1 (t : R) : Prop := slope1 t ^ 2 <= s ^ 2.
  Definition apex1 : R := tauq + s * w1.

  Lemma w1_pos : 0 < w1.
  Proof. unfold w1. apply Rabs_pos_lt. lra. Qed.

  (** The squared slope is ((t - tau_q) / w)^2 with w = |x_p - x_q|
      (grad phi_e = 0 in 1D: the facet is a single point). *)
  Theorem apex_formula_1d : forall t, slope1 t ^ 2 = ((t - tauq) / w1) ^ 2.
  Proof.
    intro t. unfold slope1, w1.
    assert (xp - xq <> 0) by lra.
    assert (Rabs (xp - xq) <> 0) by (apply Rabs_no_R0; auto).
    unfold Rdiv. rewrite !Rpow_mult_distr, !pow_inv, pow2_abs. reflexivity.
  Qed.

  Theorem causal_window_1d :
    forall t, causal1 t <-> tauq - s * w1 <= t <= tauq + s * w1.
  Proof.
    intro t. unfold causal1. rewrite apex_formula_1d.
    pose proof (window 0 tauq w1 s t w1_pos (Rle_refl 0) Hs) as W.
    rewrite Rplus_0_l in W. rewrite W.
    replace (s ^ 2 - 0) with (s * s) by ring. rewrite sqrt_square by exact Hs.
    split.
    - intros [_ H]. lra.
    - intro H. split; [nra | lra].
  Qed.

  Theorem apex1_largest_causal :
    causal1 apex1 /\ forall t, causal1 t -> t <= apex1.
  Proof.
    pose proof w1_pos as Hw. split.
    - apply causal_window_1d. unfold apex1. nra.
    - intros t Ht. apply causal_window_1d in Ht. unfold apex1. lra.
  Qed.

  Theorem causal1_convex :
    forall ta tb t, causal1 ta -> causal1 tb -> ta <= t <= tb -> causal1 t.
  Proof.
    intros ta tb t Ha Hb Ht.
    apply causal_window_1d in Ha. apply causal_window_1d in Hb.
    apply causal_window_1d. lra.
  Qed.
End OneD.

(* ------------------------------------------------------------------ *)
(** * n = 2, general coordinates *)

Section TwoD.
  Variables x1 y1 x2 y2 xp yp t1 t2 : R.

  Definition ux := x2 - x1.
  Definition uy := y2 - y1.
  Definition vx := xp - x1.
  Definition vy := yp - y1.
  (** twice the signed area of the space triangle (q1, q2, p) *)
  Definition det := ux * vy - uy * vx.
  Definition L2 := ux * ux + uy * uy.            (* |q2 - q1|^2 *)

  Hypothesis Hdet : det <> 0.

  Lemma L2_pos : 0 < L2.
  Proof.
    unfold L2. destruct (Req_dec ux 0) as [E|E].
    - assert (uy <> 0) by (intro; apply Hdet; unfold det; rewrite E, H; ring).
      nra.
    - nra.
  Qed.

  (** Barycentric weights of the foot F on e = (q1, q2). *)
  Definition a2 := (ux * vx + uy * vy) / L2.
  Definition a1 := 1 - a2.
  Definition Fx := a1 * x1 + a2 * x2.
  Definition Fy := a1 * y1 + a2 * y2.

  Lemma foot_perpendicular : (xp - Fx) * ux + (yp - Fy) * uy = 0.
  Proof.
    pose proof L2_pos. unfold Fx, Fy, a1, a2, vx, vy in *. unfold L2, ux, uy in *.
    field. lra.
  Qed.

  (** w = height of p over e *)
  Definition w := Rabs det / sqrt L2.

  Lemma w_pos : 0 < w.
  Proof.
    unfold w. apply Rdiv_lt_0_compat.
    - apply Rabs_pos_lt; exact Hdet.
    - apply sqrt_lt_R0, L2_pos.
  Qed.

  Lemma w_sq : w ^ 2 = det ^ 2 / L2.
  Proof.
    pose proof L2_pos. unfold w.
    assert (sqrt L2 <> 0) by (apply Rgt_not_eq, sqrt_lt_R0; lra).
    unfold Rdiv. rewrite Rpow_mult_distr, pow2_abs, pow_inv.
    rewrite <- Rsqr_pow2 with (x := sqrt L2), Rsqr_sqrt by lra. reflexivity.
  Qed.

  (** w is the distance |p - F| *)
  Lemma w_is_distance : w ^ 2 = (xp - Fx) ^ 2 + (yp - Fy) ^ 2.
  Proof.
    rewrite w_sq. pose proof L2_pos.
    unfold Fx, Fy, a1, a2, det, vx, vy in *. unfold L2, ux, uy in *.
    field. lra.
  Qed.

  (** phi_e: affine, equal to t1 at q1 and t2 at q2, constant along the
      normal of e:  phi_e(X) = t1 + (t2 - t1) (X - q1).u / |u|^2.  *)
  Definition phi (X Y : R) := t1 + (t2 - t1) * ((X - x1) * ux + (Y - y1) * uy) / L2.
  Definition gphix := (t2 - t1) * ux / L2.
  Definition gphiy := (t2 - t1) * uy / L2.
  Definition gradphi2 := (t2 - t1) ^ 2 / L2.
  Definition phiF := a1 * t1 + a2 * t2.

  Lemma phi_at_vertices : phi x1 y1 = t1 /\ phi x2 y2 = t2.
  Proof.
    pose proof L2_pos. unfold phi, L2, ux, uy in *. split; field; lra.
  Qed.

  Lemma phi_affine : forall X Y, phi X Y = t1 + gphix * (X - x1) + gphiy * (Y - y1).
  Proof. pose proof L2_pos. intros. unfold phi, gphix, gphiy. field. lra. Qed.

  Lemma phi_normal_constant : forall X Y k, phi (X - k * uy) (Y + k * ux) = phi X Y.
  Proof. pose proof L2_pos. intros. unfold phi. field. lra. Qed.

  Lemma gradphi2_eq : gphix ^ 2 + gphiy ^ 2 = gradphi2.
  Proof. pose proof L2_pos. unfold gphix, gphiy, gradphi2, L2 in *. field. lra. Qed.

  Lemma phiF_eq : phi Fx Fy = phiF.
  Proof.
    pose proof L2_pos. unfold phi, phiF, Fx, Fy, a1, a2, vx, vy in *.
    unfold L2, ux, uy in *. field. lra.
  Qed.

  (** The gradient of the new face (e, p'), p' = (xp, yp, t): Cramer. *)
  Definition gx (t : R) := ((t2 - t1) * vy - (t - t1) * uy) / det.
  Definition gy (t : R) := (ux * (t - t1) - vx * (t2 - t1)) / det.

  Lemma grad_interpolates :
    forall t, gx t * ux + gy t * uy = t2 - t1 /\ gx t * vx + gy t * vy = t - t1.
  Proof. intro t. unfold gx, gy. split; unfold det in *; field; auto. Qed.

  Lemma grad_unique :
    forall t hx hy, hx * ux + hy * uy = t2 - t1 -> hx * vx + hy * vy = t - t1 ->
      hx = gx t /\ hy = gy t.
  Proof.
    intros t hx hy E1 E2. unfold gx, gy.
    rewrite <- E1, <- E2. unfold det in *. split; field; auto.
  Qed.

  (** the gradient is affine in the apex time t *)
  Lemma grad2_affine :
    forall t, gx t = gx 0 + t * (- uy / det) /\ gy t = gy 0 + t * (ux / det).
  Proof. intro t. unfold gx, gy. split; field; auto. Qed.

  (** THE APEX FORMULA *)
  Theorem apex_formula_2d :
    forall t, gx t ^ 2 + gy t ^ 2 = gradphi2 + ((t - phiF) / w) ^ 2.
  Proof.
    intro t. pose proof L2_pos as HL. pose proof w_pos as Hw.
    assert (Hq : ((t - phiF) / w) ^ 2 = (t - phiF) ^ 2 * L2 / det ^ 2).
    { unfold Rdiv. rewrite Rpow_mult_distr, pow_inv.
      rewrite w_sq. field; repeat split; auto; lra. }
    rewrite Hq. unfold gx, gy, gradphi2, phiF, a1, a2, det, vx, vy in *.
    unfold L2, ux, uy in *. field; repeat split; auto; lra.
  Qed.

  Definition causal2 (s t : R) := gx t ^ 2 + gy t ^ 2 <= s ^ 2.

  Theorem causal_window_2d :
    forall s t, 0 <= s ->
      (causal2 s t <->
       gradphi2 <= s ^ 2 /\
       phiF - w * sqrt (s ^ 2 - gradphi2) <= t <= phiF + w * sqrt (s ^ 2 - gradphi2)).
  Proof.
    intros s t Hs. unfold causal2. rewrite apex_formula_2d.
    apply window; [apply w_pos| |exact Hs].
    unfold gradphi2. pose proof L2_pos. apply Rdiv_le_0_compat; [apply pow2_ge_0|lra].
  Qed.

  (** the per-facet apex time *)
  Definition T_e (s : R) := phiF + w * sqrt (s ^ 2 - gradphi2).

  Theorem apex_is_largest_causal :
    forall s, 0 <= s -> gradphi2 <= s ^ 2 ->
      causal2 s (T_e s) /\ forall t, causal2 s t -> t <= T_e s.
  Proof.
    intros s Hs HG. pose proof w_pos.
    assert (0 <= w * sqrt (s ^ 2 - gradphi2)) by (pose proof (sqrt_pos (s ^ 2 - gradphi2)); nra).
    split.
    - apply causal_window_2d; [exact Hs|]. unfold T_e. split; [exact HG|lra].
    - intros t Ht. apply causal_window_2d in Ht; [|exact Hs]. unfold T_e. lra.
  Qed.

  Theorem causal2_convex :
    forall s ta tb t, causal2 s ta -> causal2 s tb -> ta <= t <= tb -> causal2 s t.
  Proof.
    intros s ta tb t Ha Hb Ht. unfold causal2 in *.
    destruct (grad2_affine ta) as [Ea1 Ea2]. destruct (grad2_affine tb) as [Eb1 Eb2].
    destruct (grad2_affine t) as [E1 E2].
    rewrite Ea1, Ea2 in Ha. rewrite Eb1, Eb2 in Hb. rewrite E1, E2.
    apply (affine_sq_convex (gx 0) (gy 0) (- uy / det) (ux / det) (s ^ 2) ta tb t); assumption.
  Qed.

  (** The face is causal at ALL its vertices (constraints s1, s2 at q1, q2
      and sp at the apex) iff it is causal for the smallest of them. *)
  Lemma causal_all_vertices :
    forall s1 s2 sp t, 0 <= s1 -> 0 <= s2 -> 0 <= sp ->
      (causal2 s1 t /\ causal2 s2 t /\ causal2 sp t <->
       causal2 (Rmin s1 (Rmin s2 sp)) t).
  Proof.
    intros s1 s2 sp t H1 H2 H3. unfold causal2, Rmin.
    repeat destruct Rle_dec; split; intros; try tauto; repeat split; nra.
  Qed.
End TwoD.
