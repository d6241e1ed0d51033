(* BoxCorner.v -- the convex corner argument behind the element-box rule,
   in any dimension (docs/progress-rules.md, "The element-box rule (box)",
   proof of Lemma B1).

   Statement in the project's prose (Lemma B1's proof): "The map
   d -> load_T(sum d_i g_i) is convex, so its maximum over the box
   prod_{i != 0} [0, theta_T r_i] (which contains d) is at a corner,
   d_i in {0, theta_T r_i}"; "load_T is a maximum of convex quadratic
   forms, hence convex, and load_T(a g) = a^2 load_T(g)".  (Not a statement
   of Ungor & Sheffer: the box rule is the project's replacement for the
   paper's rule on non-acute meshes, where the paper's Lemma 1 fails.)

   Coq statements, vectors of R^m as functions nat -> R read on 0..m-1:
   - [convex m f]: f (l x + (1-l) y) <= l f x + (1-l) f y for l in [0,1]
     (the combination given pointwise on the coordinates 0..m-1, so f is a
     function on R^m; [convex_ext]: such an f reads only those coordinates).
   - [convex_box_corner] (any m): a convex f with f <= c on every corner
     (d_i in {0, b_i}, chosen by any S : nat -> bool) has f <= c on the
     whole box prod_{i<m} [0, b_i].  Induction on the number of free
     coordinates: coordinate k is the convex combination of 0 and b_k.
   - [convex_linear]: d -> f (sum_{i<m} d_i g_i) is convex when f is.
   - [qform_convex], [qform_homogeneous]: g^T A g with A positive
     semi-definite is convex and homogeneous of degree 2; [dform_convex]
     (weights >= 0: the isotropic |g|^2 / s^2); [convex_max],
     [max_load_convex], [max_load_homogeneous]: the maximum over a list of
     cones of PSD forms, i.e. the kernel's load_T, is convex and
     homogeneous.
   - [box_causal_local] (Lemma B1 on one simplex, any dimension n): for a
     simplex with barycentric gradients g_0..g_n (sum 0), a convex load
     homogeneous of degree 2, theta and r with
     theta^2 load(sum_{i in S} r_i g_i) <= 1 for every proper subset S of
     {0..n}, and kappa_i <= theta r_i (theta of any sign), every vertex-time vector t with
     t_i <= t_j + kappa_i (i != j) gives a front of load <= 1 (causal).
   Verdict: holds as stated in the prose, in every dimension (not only
   n = 1, 2, 3), for any convex degree-2-homogeneous load (so for the
   kernel's maximum of PSD forms, isotropic or not). *)

Require Import Reals Lra Lia List Arith Psatz.
Import ListNotations.
Local Open Scope R_scope.

(* ------------------------------------------------------------------ *)
(** * Finite sums *)

Fixpoint sumn (m : nat) (f : nat -> R) : R :=
  match m with
  | O => 0
  | S m' => sumn m' f + f m'
  end.

Lemma sumn_ext : forall m f g, (forall i, (i < m)%nat -> f i = g i) -> sumn m f = sumn m g.
Proof.
  induction m as [|m IH]; intros f g H; simpl; [reflexivity|].
  rewrite (IH f g) by (intros; apply H; lia). rewrite (H m) by lia. reflexivity.
Qed.

Lemma sumn_lin : forall m a b f g,
  sumn m (fun i => a * f i + b * g i) = a * sumn m f + b * sumn m g.
Proof. induction m as [|m IH]; intros; simpl; [ring|]. rewrite IH. ring. Qed.

Lemma sumn_scale : forall m a f, sumn m (fun i => a * f i) = a * sumn m f.
Proof. induction m as [|m IH]; intros; simpl; [ring|]. rewrite IH. ring. Qed.

Lemma sumn_minus : forall m f g, sumn m (fun i => f i - g i) = sumn m f - sumn m g.
Proof. induction m as [|m IH]; intros; simpl; [ring|]. rewrite IH. ring. Qed.

Lemma sumn_nonneg : forall m f, (forall i, (i < m)%nat -> 0 <= f i) -> 0 <= sumn m f.
Proof.
  induction m as [|m IH]; intros f H; simpl; [lra|].
  pose proof (IH f (fun i Hi => H i ltac:(lia))). pose proof (H m ltac:(lia)). lra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Convex functions on R^m *)

Definition convex (m : nat) (f : (nat -> R) -> R) : Prop :=
  forall x y z l, 0 <= l <= 1 ->
    (forall i, (i < m)%nat -> z i = l * x i + (1 - l) * y i) ->
    f z <= l * f x + (1 - l) * f y.

(** A convex function on R^m reads only the coordinates 0..m-1. *)
Lemma convex_ext : forall m f x y, convex m f ->
  (forall i, (i < m)%nat -> x i = y i) -> f x = f y.
Proof.
  intros m f x y Hf H.
  assert (A : f x <= 1 * f y + (1 - 1) * f y).
  { apply Hf; [lra|]. intros i Hi. rewrite H by exact Hi. ring. }
  assert (B : f y <= 1 * f x + (1 - 1) * f x).
  { apply Hf; [lra|]. intros i Hi. rewrite H by exact Hi. ring. }
  lra.
Qed.

Definition in_box (m : nat) (b d : nat -> R) : Prop :=
  forall i, (i < m)%nat -> 0 <= d i <= b i.

(** The corner of the box chosen by S: d_i = b_i for i in S, 0 otherwise. *)
Definition corner (b : nat -> R) (S : nat -> bool) : nat -> R :=
  fun i => if S i then b i else 0.

(** The convex corner lemma, any dimension. *)
Theorem convex_box_corner :
  forall m f b c, convex m f ->
    (forall S, f (corner b S) <= c) ->
    forall d, in_box m b d -> f d <= c.
Proof.
  intros m f b c Hf Hc.
  (* Q k: boxed vectors whose coordinates k..m-1 are at corners. *)
  assert (Q : forall k d, in_box m b d ->
             (forall i, (k <= i < m)%nat -> d i = 0 \/ d i = b i) -> f d <= c).
  { induction k as [|k IH]; intros d Hd Hcor.
    - set (S := fun i => if Req_EM_T (d i) 0 then false else true).
      rewrite (convex_ext m f d (corner b S) Hf); [apply Hc|].
      intros i Hi. unfold corner, S. destruct (Req_EM_T (d i) 0) as [E|E]; [exact E|].
      destruct (Hcor i ltac:(lia)) as [E'|E']; [contradiction|exact E'].
    - destruct (le_lt_dec m k) as [Hk|Hk].
      { apply IH; [exact Hd|]. intros i Hi. lia. }
      set (d0 := fun i => if Nat.eqb i k then 0 else d i).
      set (d1 := fun i => if Nat.eqb i k then b k else d i).
      assert (Hdk := Hd k Hk).
      assert (H0 : f d0 <= c).
      { apply IH.
        - intros i Hi. unfold d0. destruct (Nat.eqb_spec i k); [subst; lra|apply Hd, Hi].
        - intros i Hi. unfold d0. destruct (Nat.eqb_spec i k); [left; reflexivity|].
          apply Hcor. lia. }
      assert (H1 : f d1 <= c).
      { apply IH.
        - intros i Hi. unfold d1. destruct (Nat.eqb_spec i k); [subst; lra|apply Hd, Hi].
        - intros i Hi. unfold d1. destruct (Nat.eqb_spec i k); [right; subst; reflexivity|].
          apply Hcor. lia. }
      destruct (Rle_lt_dec (b k) 0) as [Hb|Hb].
      + (* b_k = 0: d_k = 0 and d = d0 *)
        rewrite (convex_ext m f d d0 Hf); [exact H0|].
        intros i Hi. unfold d0. destruct (Nat.eqb_spec i k); [subst; lra|reflexivity].
      + set (l := 1 - d k / b k).
        assert (Hq : 0 <= d k / b k <= 1).
        { split; [unfold Rdiv; apply Rmult_le_pos; [lra|left; apply Rinv_0_lt_compat; lra]|].
          apply (Rmult_le_reg_r (b k)); [exact Hb|].
          unfold Rdiv. rewrite Rmult_assoc, Rinv_l by lra. lra. }
        assert (Hl : 0 <= l <= 1) by (unfold l; lra).
        assert (Hz : f d <= l * f d0 + (1 - l) * f d1).
        { apply Hf; [exact Hl|]. intros i Hi. unfold d0, d1, l.
          destruct (Nat.eqb_spec i k).
          - subst. field. lra.
          - ring. }
        assert (l * f d0 <= l * c) by (apply Rmult_le_compat_l; lra).
        assert ((1 - l) * f d1 <= (1 - l) * c) by (apply Rmult_le_compat_l; lra).
        lra. }
  intros d Hd. apply (Q m d Hd). intros i Hi. lia.
Qed.

(** The same, for the maximum of the corner values as an upper bound: the
    form "f <= 1 on every corner implies f <= 1 on the box". *)
Corollary convex_box_le_1 :
  forall m f b, convex m f -> (forall S, f (corner b S) <= 1) ->
    forall d, in_box m b d -> f d <= 1.
Proof. intros m f b Hf H d Hd. exact (convex_box_corner m f b 1 Hf H d Hd). Qed.

(* ------------------------------------------------------------------ *)
(** * Building convex loads *)

(** A linear map followed by a convex function is convex:
    d -> f (sum_{i<m} d_i g_i), g_i in R^n. *)
Definition lin_comb (m : nat) (g : nat -> nat -> R) (d : nat -> R) : nat -> R :=
  fun k => sumn m (fun i => d i * g i k).

Lemma convex_linear : forall n m f g, convex n f -> convex m (fun d => f (lin_comb m g d)).
Proof.
  intros n m f g Hf x y z l Hl Hz. apply Hf; [exact Hl|].
  intros k Hk. unfold lin_comb.
  rewrite (sumn_ext m (fun i => z i * g i k)
             (fun i => l * (x i * g i k) + (1 - l) * (y i * g i k))).
  - apply sumn_lin.
  - intros i Hi. rewrite Hz by exact Hi. ring.
Qed.

(** Quadratic forms g^T A g. *)
Definition qform (n : nat) (A : nat -> nat -> R) (x : nat -> R) : R :=
  sumn n (fun a => sumn n (fun b => A a b * x a * x b)).

Definition psd (n : nat) (A : nat -> nat -> R) : Prop := forall x, 0 <= qform n A x.

Lemma qform_convex : forall n A, psd n A -> convex n (qform n A).
Proof.
  intros n A HA x y z l Hl Hz.
  set (w := fun i => x i - y i).
  assert (E : qform n A z = l * qform n A x + (1 - l) * qform n A y - l * (1 - l) * qform n A w).
  { unfold qform.
    rewrite (sumn_ext n (fun a => sumn n (fun b => A a b * z a * z b))
               (fun a => (l * sumn n (fun b => A a b * x a * x b) +
                          (1 - l) * sumn n (fun b => A a b * y a * y b)) -
                         l * (1 - l) * sumn n (fun b => A a b * w a * w b))).
    - rewrite sumn_minus, sumn_lin, sumn_scale. ring.
    - intros a Ha.
      rewrite (sumn_ext n (fun b => A a b * z a * z b)
                 (fun b => (l * (A a b * x a * x b) + (1 - l) * (A a b * y a * y b)) -
                           (l * (1 - l)) * (A a b * w a * w b))).
      + rewrite sumn_minus, sumn_lin, sumn_scale. ring.
      + intros b Hb. rewrite (Hz a Ha), (Hz b Hb). unfold w. ring. }
  rewrite E. pose proof (HA w). assert (0 <= l * (1 - l)) by nra.
  assert (0 <= l * (1 - l) * qform n A w) by (apply Rmult_le_pos; assumption). lra.
Qed.

Lemma qform_homogeneous : forall n A a x, qform n A (fun k => a * x k) = a ^ 2 * qform n A x.
Proof.
  intros. unfold qform. rewrite <- sumn_scale. apply sumn_ext. intros i _.
  rewrite <- sumn_scale. apply sumn_ext. intros j _. ring.
Qed.

(** Diagonal forms sum_k w_k x_k^2 (w_k >= 0): isotropic cones,
    |g|^2 / s^2 with w_k = 1 / s^2. *)
Definition dform (n : nat) (w : nat -> R) (x : nat -> R) : R := sumn n (fun k => w k * x k * x k).

Lemma dform_convex : forall n w, (forall k, (k < n)%nat -> 0 <= w k) -> convex n (dform n w).
Proof.
  intros n w Hw x y z l Hl Hz. unfold dform.
  assert (E : sumn n (fun k => w k * z k * z k) =
              l * sumn n (fun k => w k * x k * x k) + (1 - l) * sumn n (fun k => w k * y k * y k)
              - l * (1 - l) * sumn n (fun k => w k * (x k - y k) * (x k - y k))).
  { rewrite (sumn_ext n (fun k => w k * z k * z k)
               (fun k => (l * (w k * x k * x k) + (1 - l) * (w k * y k * y k)) -
                         (l * (1 - l)) * (w k * (x k - y k) * (x k - y k)))).
    - rewrite sumn_minus, sumn_lin, sumn_scale. ring.
    - intros k Hk. rewrite (Hz k Hk). ring. }
  rewrite E.
  assert (0 <= sumn n (fun k => w k * (x k - y k) * (x k - y k))).
  { apply sumn_nonneg. intros k Hk. pose proof (Hw k Hk).
    rewrite Rmult_assoc. apply Rmult_le_pos; [exact H|]. apply Rle_0_sqr. }
  assert (0 <= l * (1 - l)) by nra.
  assert (0 <= l * (1 - l) * sumn n (fun k => w k * (x k - y k) * (x k - y k))) by
    (apply Rmult_le_pos; assumption). lra.
Qed.

Lemma dform_homogeneous : forall n w a x, dform n w (fun k => a * x k) = a ^ 2 * dform n w x.
Proof. intros. unfold dform. rewrite <- sumn_scale. apply sumn_ext. intros. ring. Qed.

(** The isotropic load |g|^2 / s^2. *)
Definition iso_load (n : nat) (s : R) : (nat -> R) -> R := dform n (fun _ => / (s * s)).

Lemma iso_load_convex : forall n s, s <> 0 -> convex n (iso_load n s).
Proof.
  intros n s Hs. apply dform_convex. intros. left. apply Rinv_0_lt_compat.
  assert (0 < s * s) by (destruct (Rlt_or_le s 0); nra). lra.
Qed.

(** The maximum of two convex functions is convex. *)
Lemma convex_max : forall m f h, convex m f -> convex m h -> convex m (fun x => Rmax (f x) (h x)).
Proof.
  intros m f h Hf Hh x y z l Hl Hz.
  pose proof (Hf x y z l Hl Hz). pose proof (Hh x y z l Hl Hz).
  pose proof (Rmax_l (f x) (h x)). pose proof (Rmax_r (f x) (h x)).
  pose proof (Rmax_l (f y) (h y)). pose proof (Rmax_r (f y) (h y)).
  apply Rmax_lub.
  - assert (l * f x <= l * Rmax (f x) (h x)) by (apply Rmult_le_compat_l; lra).
    assert ((1 - l) * f y <= (1 - l) * Rmax (f y) (h y)) by (apply Rmult_le_compat_l; lra). lra.
  - assert (l * h x <= l * Rmax (f x) (h x)) by (apply Rmult_le_compat_l; lra).
    assert ((1 - l) * h y <= (1 - l) * Rmax (f y) (h y)) by (apply Rmult_le_compat_l; lra). lra.
Qed.

Lemma Rmax_scale : forall c u v, 0 <= c -> Rmax (c * u) (c * v) = c * Rmax u v.
Proof.
  intros c u v Hc. destruct (Rle_dec u v) as [H|H].
  - rewrite (Rmax_right u v H). apply Rmax_right. apply Rmult_le_compat_l; lra.
  - rewrite (Rmax_left u v) by lra. apply Rmax_left. apply Rmult_le_compat_l; lra.
Qed.

(** load_T: the largest of the forms of T's cones (each a PSD matrix
    speed^2 M / slope^2), 0 for no cone. *)
Definition max_load (n : nat) (cones : list (nat -> nat -> R)) (x : nat -> R) : R :=
  fold_right (fun A acc => Rmax (qform n A x) acc) 0 cones.

Lemma max_load_convex : forall n cones, (forall A, In A cones -> psd n A) -> convex n (max_load n cones).
Proof.
  intros n cones. induction cones as [|A cones IH]; intro H.
  - intros x y z l Hl _. unfold max_load. simpl. lra.
  - unfold max_load. simpl.
    apply (convex_max n (qform n A) (fun x => fold_right (fun A acc => Rmax (qform n A x) acc) 0 cones)).
    + apply qform_convex, H. left. reflexivity.
    + apply IH. intros B HB. apply H. right. exact HB.
Qed.

Lemma max_load_homogeneous : forall n cones a x,
  max_load n cones (fun k => a * x k) = a ^ 2 * max_load n cones x.
Proof.
  intros n cones a x. unfold max_load. induction cones as [|A cones IH]; simpl; [ring|].
  rewrite IH, qform_homogeneous. apply Rmax_scale. nra.
Qed.

(* ------------------------------------------------------------------ *)
(** * Lemma B1 on one simplex, any dimension *)

Lemma exists_lowest : forall m (t : nat -> R),
  exists j, (j <= m)%nat /\ forall i, (i <= m)%nat -> t j <= t i.
Proof.
  induction m as [|m IH]; intro t.
  - exists 0%nat. split; [lia|]. intros i Hi. replace i with 0%nat by lia. lra.
  - destruct (IH t) as [j [Hj Hmin]].
    destruct (Rle_lt_dec (t j) (t (S m))) as [H|H].
    + exists j. split; [lia|]. intros i Hi. destruct (Nat.eq_dec i (S m)); [subst; exact H|].
      apply Hmin. lia.
    + exists (S m). split; [lia|]. intros i Hi. destruct (Nat.eq_dec i (S m)); [subst; lra|].
      pose proof (Hmin i ltac:(lia)). lra.
Qed.

Section BoxCausalLocal.
  (** A space simplex of dimension n with vertices 0..n: barycentric
      gradients g i (a vector of R^n, g i k its k-th coordinate). *)
  Variable n : nat.
  Variable g : nat -> nat -> R.
  Hypothesis Hsum : forall k, (k < n)%nat -> sumn (S n) (fun i => g i k) = 0.
  (** The load: convex, homogeneous of degree 2 (load_T of the kernel). *)
  Variable load : (nat -> R) -> R.
  Hypothesis Hconv : convex n load.
  Hypothesis Hhom : forall a x, load (fun k => a * x k) = a ^ 2 * load x.
  (** The box: r_i, theta with every proper corner causal; kappa_i <= theta r_i. *)
  Variables (r : nat -> R) (theta : R) (kappa : nat -> R).
  Hypothesis Hcorner : forall Sb : nat -> bool, (exists j, (j <= n)%nat /\ Sb j = false) ->
    theta ^ 2 * load (lin_comb (S n) g (corner r Sb)) <= 1.
  Hypothesis Hkappa : forall i, (i <= n)%nat -> kappa i <= theta * r i.

  (** The front's gradient on the simplex, times t_0..t_n at the vertices. *)
  Definition grad_local (t : nat -> R) : nat -> R := lin_comb (S n) g t.

  Theorem box_causal_local : forall t : nat -> R,
    (forall i j, (i <= n)%nat -> (j <= n)%nat -> i <> j -> t i <= t j + kappa i) ->
    load (grad_local t) <= 1.
  Proof.
    intros t HI.
    destruct (exists_lowest n t) as [j [Hj Hlow]].
    set (F := fun d => load (lin_comb (S n) g d)).
    assert (HF : convex (S n) F) by (apply convex_linear with n; exact Hconv).
    set (d := fun i => t i - t j).
    assert (Eg : load (grad_local t) = F d).
    { apply (convex_ext n load); [exact Hconv|]. intros k Hk.
      unfold grad_local, lin_comb, d.
      rewrite (sumn_ext (S n) (fun i => (t i - t j) * g i k)
                 (fun i => 1 * (t i * g i k) + (- t j) * g i k)) by (intros; ring).
      rewrite sumn_lin, Hsum by exact Hk. ring. }
    rewrite Eg.
    set (b := fun i => if Nat.eqb i j then 0 else theta * r i).
    apply (convex_box_le_1 (S n) F b HF).
    - intro Sb.
      set (S' := fun i => andb (Sb i) (negb (Nat.eqb i j))).
      assert (E : F (corner b Sb) = theta ^ 2 * load (lin_comb (S n) g (corner r S'))).
      { rewrite <- Hhom. apply (convex_ext n load); [exact Hconv|]. intros k Hk.
        unfold lin_comb. rewrite <- sumn_scale. apply sumn_ext. intros i Hi.
        unfold corner, b, S'. destruct (Sb i); destruct (Nat.eqb i j); simpl; ring. }
      rewrite E. apply Hcorner. exists j. split; [exact Hj|].
      unfold S'. rewrite Nat.eqb_refl. destruct (Sb j); reflexivity.
    - intros i Hi. unfold d, b. destruct (Nat.eqb_spec i j) as [E|E].
      + subst. lra.
      + pose proof (Hlow i ltac:(lia)). pose proof (HI i j ltac:(lia) Hj E).
        pose proof (Hkappa i ltac:(lia)). lra.
  Qed.
End BoxCausalLocal.
