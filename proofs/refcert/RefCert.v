(* RefCert.v -- the certificate's rules (docs/certificate.md, checks 1-7 and the
   --domain-volume coverage), once, as executable functions over exact numbers.

   Paper: Üngör & Sheffer, "Pitching tents in space-time": a tent mesh is a set of
   space-time simplices whose interior faces are causal (Definition 2, read at the
   vertices' cones) except inside a tent; elements coupled across non-causal faces
   are solved together (k-satisfaction, Lemma 3), and the tents can be solved in a
   dependency order (Theorem 1).  This file does not restate a lemma of the paper: it
   is the reference implementation of the project's certifier, written in Coq so that
   (RefCertProofs.v) its outputs carry proofs and (Extract.v) it runs as `tents-refcert`.

   Numbers: the reader gives every number as a rational (Q); coordinates are scaled to
   integers by the least common multiple L of their denominators (and of --t0/--t1), so
   every orientation and face normal is an integer determinant; cones stay in Q.
   Indices are Z.  Maps are AVL trees keyed by Z (FMapAVL), lists are sorted by a merge
   sort: O(n log n) bookkeeping; determinants by Laplace expansion (dimension <= 4).

   Verdict: a computational definition, not a theorem; RefCertProofs.v proves what its
   outputs mean.  Every proof is closed (checked by check_assumptions.sh). *)

From Coq Require Import ZArith QArith Qminmax List Bool Lia.
From Coq Require Import FSets.FMapAVL Structures.OrderedTypeEx.
Import ListNotations.
Open Scope Z_scope.

Module ZM := FMapAVL.Make (Z_as_OT).

(* ------------------------------------------------------------------------------------- *)
(** * Lists *)

Section Sort.
  Context {A : Type} (le : A -> A -> bool).

  Fixpoint merge (l1 : list A) : list A -> list A :=
    fix merge_aux (l2 : list A) : list A :=
      match l1, l2 with
      | [], _ => l2
      | _, [] => l1
      | a1 :: l1', a2 :: l2' =>
          if le a1 a2 then a1 :: merge l1' l2 else a2 :: merge_aux l2'
      end.

  Fixpoint merge_pairs (ls : list (list A)) : list (list A) :=
    match ls with
    | a :: b :: rest => merge a b :: merge_pairs rest
    | _ => ls
    end.

  Fixpoint merge_all (fuel : nat) (ls : list (list A)) : list A :=
    match ls with
    | [] => []
    | [l] => l
    | _ => match fuel with O => concat ls | S f => merge_all f (merge_pairs ls) end
    end.

  Definition sort (l : list A) : list A := merge_all (length l) (map (fun x => [x]) l).

  (* Runs of equal elements (eq), in order. *)
  Fixpoint runs_acc (eq : A -> A -> bool) (cur : list A) (l : list A) : list (list A) :=
    match l with
    | [] => match cur with [] => [] | _ => [rev cur] end
    | x :: l' =>
        match cur with
        | [] => runs_acc eq [x] l'
        | y :: _ => if eq y x then runs_acc eq (x :: cur) l'
                    else rev cur :: runs_acc eq [x] l'
        end
    end.
  Definition runs (eq : A -> A -> bool) (l : list A) := runs_acc eq [] l.
End Sort.

Fixpoint lex (a b : list Z) : comparison :=
  match a, b with
  | [], [] => Eq
  | [], _ => Lt
  | _, [] => Gt
  | x :: a', y :: b' => match Z.compare x y with Eq => lex a' b' | c => c end
  end.
Definition lex_le a b := match lex a b with Gt => false | _ => true end.
Definition lex_eq a b := match lex a b with Eq => true | _ => false end.

Definition zsort (l : list Z) := sort Z.leb l.

Fixpoint remove_nth {A} (j : nat) (l : list A) : list A :=
  match l, j with
  | [], _ => []
  | _ :: l', O => l'
  | x :: l', S j' => x :: remove_nth j' l'
  end.

Definition vsub (a b : list Z) : list Z := map (fun p => fst p - snd p) (combine a b).
Definition zsum (l : list Z) : Z := fold_left Z.add l 0.
Definition count {A} (f : A -> bool) (l : list A) : Z := Z.of_nat (length (filter f l)).
Definition zmax (l : list Z) (d : Z) := fold_left Z.max l d.
Definition zmin (l : list Z) (d : Z) := fold_left Z.min l d.

(* Index pairs (i, j), i < j < n. *)
Definition pairs (n : nat) : list (nat * nat) :=
  flat_map (fun i => map (fun j => (i, j)) (seq (S i) (n - S i))) (seq 0 n).

(* Subsets of size k of a list, in order. *)
Fixpoint choose {A} (k : nat) (l : list A) : list (list A) :=
  match k with
  | O => [[]]
  | S k' => match l with
            | [] => []
            | x :: l' => map (cons x) (choose k' l') ++ choose k l'
            end
  end.

(* ------------------------------------------------------------------------------------- *)
(** * Determinants and orientation (check 1, and every side test) *)

Fixpoint det (fuel : nat) (m : list (list Z)) : Z :=
  match fuel, m with
  | O, _ => 1
  | _, [] => 1
  | S f, row :: rest =>
      let fix go (j : nat) (r : list Z) (sgn : Z) : Z :=
        match r with
        | [] => 0
        | x :: r' =>
            (if x =? 0 then 0 else sgn * x * det f (map (remove_nth j) rest))
            + go (S j) r' (- sgn)
        end in
      go O row 1
  end.

Definition determinant (m : list (list Z)) : Z := det (length m) m.

(* orientation of points p_0..p_d in R^d: the sign of det[p_1 - p_0; ...; p_d - p_0]. *)
Definition orient_det (ps : list (list Z)) : Z :=
  match ps with
  | [] => 0
  | p0 :: rest => determinant (map (fun p => vsub p p0) rest)
  end.
Definition orient (ps : list (list Z)) : Z := Z.sgn (orient_det ps).

(* The cofactor normal of the hyperplane through f_0..f_N in R^(N+1):
   n_j = (-1)^(N+j) det(E without column j), E the edge rows f_i - f_0. *)
Definition normal (face : list (list Z)) : list Z :=
  match face with
  | [] => []
  | f0 :: rest =>
      let e := map (fun p => vsub p f0) rest in
      let nn := length rest in
      map (fun j => (if Nat.even (nn + j) then 1 else -1) * determinant (map (remove_nth j) e))
          (seq 0 (S nn))
  end.

(* ------------------------------------------------------------------------------------- *)
(** * Cones and causality (check 5) *)

Record cone := { slope : Q; speed : Q; metric : option (list Q) (* packed upper triangle *) }.

Definition packed (i j : nat) : nat :=
  if Nat.leb i j then (j * (j + 1)) / 2 + i else (i * (i + 1)) / 2 + j.
Definition metric_entry (c : cone) (i j : nat) : Q :=
  match metric c with
  | None => if Nat.eqb i j then 1%Q else 0%Q
  | Some m => nth (packed i j) m 0%Q
  end.

(* n_x^T M n_x, in Q. *)
Definition quadratic (c : cone) (nx : list Z) : Q :=
  let k := length nx in
  fold_left Qplus
    (map (fun ij => (metric_entry c (fst ij) (snd ij) * inject_Z (nth (fst ij) nx 0%Z)
                      * inject_Z (nth (snd ij) nx 0%Z))%Q)
         (list_prod (seq 0 k) (seq 0 k))) 0%Q.

(* The cone at v holds for the face with normal (n_x, n_t):
   speed^2 n_x^T M n_x <= slope^2 n_t^2 (tent-pitching.md, cone_test.hpp). *)
Definition cone_holds (c : cone) (nx : list Z) (nt : Z) : bool :=
  Qle_bool (speed c * speed c * quadratic c nx)%Q (slope c * slope c * inject_Z (nt * nt))%Q.

(* The squared slope ratio at one vertex (for the report's largest_slope_ratio). *)
Definition ratio2 (c : cone) (nx : list Z) (nt : Z) : Q :=
  (speed c * speed c * quadratic c nx / (slope c * slope c * inject_Z (nt * nt)))%Q.

Definition split_last (l : list Z) : list Z * Z := (removelast l, last l 0).

(* Causal: a non-degenerate space projection (n_t <> 0) and every vertex's cone. *)
Definition causal_face (cones : list cone) (face : list (list Z)) : bool :=
  let '(nx, nt) := split_last (normal face) in
  negb (nt =? 0) && forallb (fun c => cone_holds c nx nt) cones.

(* Positive definite by Sylvester's criterion: every leading principal minor > 0. Exact in
   Q by scaling: the minors of the integer matrix L*M have the signs of M's. *)
Definition metric_matrix (c : cone) (n : nat) : list (list Q) :=
  map (fun i => map (fun j => metric_entry c i j) (seq 0 n)) (seq 0 n).
Definition q_lcm (l : list Q) : Z := fold_left (fun a x => Z.lcm a (Zpos (Qden x))) l 1.
Definition q_scale (l : Z) (x : Q) : Z := Qnum x * (l / Zpos (Qden x)).
Definition positive_definite (c : cone) (n : nat) : bool :=
  match metric c with
  | None => true
  | Some _ =>
      let m := metric_matrix c n in
      let l := q_lcm (concat m) in
      let mz := map (map (q_scale l)) m in
      forallb (fun k => 0 <? determinant (map (firstn k) (firstn k mz))) (seq 1 n)
  end.
Definition cone_valid (c : cone) (n : nat) : bool :=
  negb (Qle_bool (slope c) 0) && negb (Qle_bool (speed c) 0) && positive_definite c n.

Definition same_cone (n : nat) (a b : cone) : bool :=
  Qeq_bool (slope a) (slope b) && Qeq_bool (speed a) (speed b) &&
  forallb (fun ij => Qeq_bool (metric_entry a (fst ij) (snd ij)) (metric_entry b (fst ij) (snd ij)))
          (list_prod (seq 0 n) (seq 0 n)).

(* ------------------------------------------------------------------------------------- *)
(** * The input and the report *)

Record input := {
  dim : nat;                    (* space dimension n; points in R^(n+1), time last *)
  coords : list (list Q);       (* n + 1 per vertex *)
  simplices : list (list Z);    (* n + 2 vertex ids per simplex *)
  cones : list cone;            (* one (the same everywhere) or one per vertex *)
  max_group : option Z;         (* --k K *)
  domain_volume : option Q;     (* --domain-volume V *)
  opt_t0 : option Q; opt_t1 : option Q;
  weld_on : bool
}.

Inductive error :=
| BadShape                      (* counts, widths or ids do not match *)
| BadCone (v : Z)               (* slope or speed <= 0, or a metric not positive definite *)
| WeldConflict (kept merged : Z)
| SlabWithoutDomain.            (* --t0 / --t1 without --domain-volume *)

Inductive coverage_kind := NotAsked | DomainVolume.


(* ------------------------------------------------------------------------------------- *)
(** * The mesh as decided on *)

Record mesh := {
  m_n : nat;
  m_points : ZM.t (list Z);     (* vertex -> integer point (coordinates * L) *)
  m_scale : Z;                  (* L *)
  m_simplices : list (list Z);  (* welded ids *)
  m_cone : Z -> cone
}.

Definition point (m : mesh) (v : Z) : list Z :=
  match ZM.find v (m_points m) with Some p => p | None => [] end.
Definition time (m : mesh) (v : Z) : Z := last (point m v) 0.
Definition space (m : mesh) (v : Z) : list Z := removelast (point m v).

Fixpoint index_list {A} (i : Z) (l : list A) : list (Z * A) :=
  match l with [] => [] | x :: l' => (i, x) :: index_list (i + 1) l' end.

Definition zm_of_list {A} (l : list (Z * A)) : ZM.t A :=
  fold_left (fun m kv => ZM.add (fst kv) (snd kv) m) l (ZM.empty A).
Definition zfind {A} (m : ZM.t A) (k : Z) (d : A) : A :=
  match ZM.find k m with Some x => x | None => d end.

(* Welding: every vertex becomes the smallest id with exactly equal coordinates. *)
Definition weld_map (pts : list (Z * list Z)) : list (Z * Z) * Z :=
  let sorted := sort (fun a b => match lex (snd a) (snd b) with
                                 | Lt => true | Gt => false | Eq => fst a <=? fst b end) pts in
  let classes := runs (fun a b => lex_eq (snd a) (snd b)) sorted in
  (flat_map (fun cl => match cl with
                       | [] => []
                       | r :: _ => map (fun x => (fst x, fst r)) cl
                       end) classes,
   zsum (map (fun cl => Z.of_nat (length cl) - 1) classes)).

(* ------------------------------------------------------------------------------------- *)
(** * Volumes (check 1) *)

Definition simplex_points (m : mesh) (s : list Z) := map (point m) s.

Fixpoint fact (k : nat) : Z := match k with O => 1 | S k' => Z.of_nat k * fact k' end.

(* ------------------------------------------------------------------------------------- *)
(** * The face table (check 2) *)

(* A record: sorted key, simplex id, local index of the opposite vertex. *)
Definition face_records (ss : list (Z * list Z)) : list (list Z * Z * nat) :=
  flat_map
    (fun si =>
       let '(s, ids) := si in
       let corners := zsort ids in
       if negb (Nat.eqb (length (runs Z.eqb corners)) (length ids)) then []
       else map (fun skip => (zsort (remove_nth skip ids), s, skip)) (seq 0 (length ids)))
    ss.

Definition rec_le (a b : list Z * Z * nat) : bool :=
  let '(ka, sa, _) := a in let '(kb, sb, _) := b in
  match lex ka kb with Lt => true | Gt => false | Eq => sa <=? sb end.
Definition rec_same (a b : list Z * Z * nat) : bool :=
  let '(ka, _, _) := a in let '(kb, _, _) := b in lex_eq ka kb.

(* An interior face: key, simplex 0 with its opposite vertex's local index, simplex 1 with its. *)
Record iface := { f_key : list Z; f_s0 : Z; f_l0 : nat; f_s1 : Z; f_l1 : nat }.
Record bface := { b_key : list Z; b_s : Z; b_l : nat }.

Definition face_table (ss : list (Z * list Z)) : list iface * list bface * Z :=
  let rs := runs rec_same (sort rec_le (face_records ss)) in
  fold_right
    (fun run acc =>
       let '(ins, bs, bad) := acc in
       match run with
       | [(k, s, l)] => (ins, {| b_key := k; b_s := s; b_l := l |} :: bs, bad)
       | [(k, s0, l0); (_, s1, l1)] =>
           ({| f_key := k; f_s0 := s0; f_l0 := l0; f_s1 := s1; f_l1 := l1 |} :: ins, bs, bad)
       | _ => (ins, bs, bad + 1)
       end)
    ([], [], 0) rs.

(* ------------------------------------------------------------------------------------- *)
(** * Interior faces: conformity, causality, the side below (checks 2 and 5) *)

Record decision := { d_conforming : bool; d_causal : bool; d_below : option Z; d_above : option Z;
                     d_ratio2 : option Q }.

Definition simplex_of (sm : ZM.t (list Z)) (s : Z) : list Z := zfind sm s [].

Definition decide_face (m : mesh) (sm : ZM.t (list Z)) (f : iface) : decision :=
  let fp := map (point m) (f_key f) in
  let a := nth (f_l0 f) (simplex_of sm (f_s0 f)) 0 in
  let b := nth (f_l1 f) (simplex_of sm (f_s1 f)) 0 in
  let side_a := orient (fp ++ [point m a]) in
  let side_b := orient (fp ++ [point m b]) in
  let conforming := side_a * side_b <? 0 in
  let '(nx, nt) := split_last (normal fp) in
  let cs := map (m_cone m) (f_key f) in
  let causal := causal_face cs fp in
  let r2 := if nt =? 0 then None
            else Some (fold_left Qmax (map (fun c => ratio2 c nx nt) cs) 0%Q) in
  (* side(f_0 + e_t) = sign n_t: the simplex on that side lies above the face *)
  let below := if causal && conforming
               then Some (if side_a =? Z.sgn nt then f_s1 f else f_s0 f) else None in
  let above := if causal && conforming
               then Some (if side_a =? Z.sgn nt then f_s0 f else f_s1 f) else None in
  {| d_conforming := conforming; d_causal := causal; d_below := below; d_above := above;
     d_ratio2 := r2 |}.

(* ------------------------------------------------------------------------------------- *)
(** * Groups (check 6): the classes of simplices joined across non-causal interior faces *)

Definition label (lab : ZM.t Z) (s : Z) : Z := zfind lab s s.

(* One pass: across every joining pair both ends take the smaller label. *)
Definition label_pass (joins : list (Z * Z)) (lab : ZM.t Z) : ZM.t Z * bool :=
  fold_left (fun acc ab =>
               let '(l, changed) := acc in
               let la := label l (fst ab) in let lb := label l (snd ab) in
               if la =? lb then acc
               else let mn := Z.min la lb in
                    (ZM.add (fst ab) mn (ZM.add (snd ab) mn l), true))
            joins (lab, false).

Fixpoint propagate (fuel : nat) (joins : list (Z * Z)) (lab : ZM.t Z) : ZM.t Z :=
  match fuel with
  | O => lab
  | S f => let '(l, changed) := label_pass joins lab in
           if changed then propagate f joins l else l
  end.

(* Labels are stable: every joining pair has equal labels. *)
Definition labels_stable (joins : list (Z * Z)) (lab : ZM.t Z) : bool :=
  forallb (fun ab => label lab (fst ab) =? label lab (snd ab)) joins.

(* Every interior face with its decision; the pairs joined across non-causal faces. *)
Definition face_decisions (m : mesh) (sm : ZM.t (list Z)) (fs : list iface)
  : list (iface * decision) := map (fun f => (f, decide_face m sm f)) fs.
Definition joins_of (fd : list (iface * decision)) : list (Z * Z) :=
  flat_map (fun p => if d_causal (snd p) then [] else [(f_s0 (fst p), f_s1 (fst p))]) fd.
Definition group_labels (simplex_count : nat) (joins : list (Z * Z)) : ZM.t Z :=
  propagate (S simplex_count) joins (ZM.empty Z).

(* ------------------------------------------------------------------------------------- *)
(** * The group graph, acyclicity and levels (check 7) *)

(* Across every causal conforming face between two groups: the group below -> the group above. *)
Definition edges_of (lab : ZM.t Z) (fd : list (iface * decision)) : list (Z * Z) :=
  flat_map (fun p => match d_below (snd p), d_above (snd p) with
                     | Some b, Some a =>
                         let gb := label lab b in let ga := label lab a in
                         if gb =? ga then [] else [(gb, ga)]
                     | _, _ => []
                     end) fd.

Definition level (lev : ZM.t Z) (g : Z) : Z := zfind lev g 0.

(* Every edge goes up: the levels are a witness of acyclicity. *)
Definition edges_go_up (edges : list (Z * Z)) (lev : ZM.t Z) : bool :=
  forallb (fun e => level lev (fst e) <? level lev (snd e)) edges.

(* One Gauss-Seidel pass of the longest-path relaxation. *)
Definition relax (edges : list (Z * Z)) (lev : ZM.t Z) : ZM.t Z :=
  fold_left (fun l e => let h := level l (fst e) + 1 in
                        if level l (snd e) <? h then ZM.add (snd e) h l else l)
            edges lev.

(* The groups an edge touches (each once): no path without a repeated group is longer. *)
Definition graph_nodes (edges : list (Z * Z)) : list Z :=
  nodup Z.eq_dec (flat_map (fun e => [fst e; snd e]) edges).

(* Some levels once every edge goes up, within `fuel` passes; None (a cycle) otherwise. *)
Fixpoint levels_by (fuel : nat) (edges : list (Z * Z)) (lev : ZM.t Z) : option (ZM.t Z) :=
  if edges_go_up edges lev then Some lev
  else match fuel with
       | O => None
       | S f => levels_by f edges (relax edges lev)
       end.

(* ------------------------------------------------------------------------------------- *)
(** * Cracks (check 3): boundary faces in one hyperplane with overlapping relative interiors *)

Definition zgcd_list (l : list Z) : Z := fold_left Z.gcd l 0.

(* The plane through the face as a primitive integer vector (normal, offset) whose first
   non-zero entry is positive: two faces lie in one hyperplane iff their keys are equal. *)
Definition plane_key (fp : list (list Z)) : option (list Z) :=
  let nrm := normal fp in
  if forallb (fun x => x =? 0) nrm then None
  else
    let off := zsum (map (fun p => fst p * snd p) (combine nrm (hd [] fp))) in
    let v := nrm ++ [off] in
    let g := zgcd_list v in
    let lead := hd 0 (filter (fun x => negb (x =? 0)) v) in
    let sg := Z.sgn lead in
    Some (map (fun x => sg * (x / g)) v).

Fixpoint first_nonzero (l : list Z) (i : nat) : nat :=
  match l with [] => i | x :: l' => if x =? 0 then first_nonzero l' (S i) else i end.

(* Do two non-degenerate simplices in R^d (d + 1 points each) have overlapping interiors?
   d = 1: intervals; else no hyperplane through d of the 2(d + 1) vertices has them in
   opposite closed half-spaces (simplex_overlap.hpp). *)
Definition separates (through a b : list (list Z)) : bool :=
  let sa := map (fun q => orient (through ++ [q])) a in
  let sb := map (fun q => orient (through ++ [q])) b in
  let below l := forallb (fun s => s <=? 0) l in
  let above l := forallb (fun s => 0 <=? s) l in
  existsb (fun s => negb (s =? 0)) (sa ++ sb) &&
  ((below sa && above sb) || (above sa && below sb)).

Definition interiors_overlap (d : nat) (a b : list (list Z)) : bool :=
  match d with
  | 1%nat =>
      let xs l := map (fun p => hd 0 p) l in
      let lo := Z.max (zmin (xs a) (hd 0 (xs a))) (zmin (xs b) (hd 0 (xs b))) in
      let hi := Z.min (zmax (xs a) (hd 0 (xs a))) (zmax (xs b) (hd 0 (xs b))) in
      lo <? hi
  | _ => negb (existsb (fun th => separates th a b) (choose d (a ++ b)))
  end.

Definition crack_pairs (d : nat) (faces : list (list (list Z))) : Z :=
  let fix go (l : list (list (list Z))) : Z :=
    match l with
    | [] => 0
    | x :: l' => count (fun y => interiors_overlap d x y) l' + go l'
    end in
  go faces.

Definition cracks (m : mesh) (bs : list bface) : Z :=
  let keyed := flat_map (fun f => let fp := map (point m) (b_key f) in
                                  match plane_key fp with
                                  | None => [] | Some k => [(k, fp)] end) bs in
  let groups := runs (fun a b => lex_eq (fst a) (fst b))
                     (sort (fun a b => lex_le (fst a) (fst b)) keyed) in
  zsum (map (fun grp =>
               match grp with
               | [] | [_] => 0
               | (k, _) :: _ =>
                   let drop := first_nonzero k O in
                   crack_pairs (m_n m) (map (fun x => map (remove_nth drop) (snd x)) grp)
               end) groups).

(* ------------------------------------------------------------------------------------- *)
(** * Winding (check 4) around every interior codimension-2 face *)

Definition inversions (l : list nat) : nat :=
  length (filter (fun ij => Nat.ltb (nth (snd ij) l O) (nth (fst ij) l O)) (pairs (length l))).

(* Records (key, simplex, p, q): the face E = the simplex without locals i < j, its two
   rays ordered so that orient(E, p, q) has the simplex's sign. *)
Definition winding_records (m : mesh) (orientation : Z -> Z) (ss : list (Z * list Z))
  : list (list Z * Z * Z * Z) :=
  flat_map
    (fun si =>
       let '(s, ids) := si in
       let w := length ids in
       if (orientation s =? 0) || negb (Nat.eqb (length (runs Z.eqb (zsort ids))) w) then []
       else
         map (fun ij =>
                let '(i, j) := ij in
                let rest := filter (fun l => negb (Nat.eqb l i) && negb (Nat.eqb l j)) (seq 0 w) in
                let rest := sort (fun a b => nth a ids 0 <=? nth b ids 0) rest in
                let perm := rest ++ [i; j] in
                let sg := orientation s * (if Nat.even (inversions perm) then 1 else -1) in
                let key := map (fun l => nth l ids 0) rest in
                let vi := nth i ids 0 in let vj := nth j ids 0 in
                if 0 <? sg then (key, s, vi, vj) else (key, s, vj, vi))
             (pairs w))
    ss.

Definition wrec_le (a b : list Z * Z * Z * Z) : bool :=
  let '(ka, sa, _, _) := a in let '(kb, sb, _, _) := b in
  match lex ka kb with Lt => true | Gt => false | Eq => sa <=? sb end.
Definition wrec_same (a b : list Z * Z * Z * Z) : bool :=
  let '(ka, _, _, _) := a in let '(kb, _, _, _) := b in lex_eq ka kb.

(* Every ray appears exactly twice: the face lies inside the mesh. *)
Definition rays_paired (rays : list Z) : bool :=
  forallb (fun r => Nat.eqb (length r) 2) (runs Z.eqb (zsort rays)).

Definition sheets (m : mesh) (grp : list (list Z * Z * Z * Z)) : Z :=
  match grp with
  | [] => 0
  | (key, _, a, _) :: _ =>
      let ep := map (point m) key in
      let o x y := orient (ep ++ [point m x; point m y]) in
      count (fun r =>
               let '(_, _, p, q) := r in
               let cp := if p =? a then 1
                         else let c := o p a in
                              if negb (c =? 0) then c else if o q a <? 0 then 1 else -1 in
               let cq := if q =? a then -1
                         else let c := o q a in
                              if negb (c =? 0) then - c else if 0 <? o p a then -1 else 1 in
               (0 <? cp) && (0 <? cq)) grp
  end.

Definition winding_failures (m : mesh) (orientation : Z -> Z) (ss : list (Z * list Z)) : Z :=
  let groups := runs wrec_same (sort wrec_le (winding_records m orientation ss)) in
  count (fun grp =>
           let rays := flat_map (fun r => let '(_, _, p, q) := r in [p; q]) grp in
           rays_paired rays && negb (sheets m grp =? 1)) groups.

(* ------------------------------------------------------------------------------------- *)
(** * Coverage with --domain-volume (check 8, the weaker statement) *)

(* +1 when the face's simplex lies above the face, -1 below, 0 for a vertical face. *)
Definition side_of_face (m : mesh) (sm : ZM.t (list Z)) (f : bface) : Z :=
  let fp := map (point m) (b_key f) in
  let q := nth (b_l f) (simplex_of sm (b_s f)) 0 in
  orient (fp ++ [point m q]) * orient (map (fun p => removelast p) fp).

Inductive place := Bottom | Top | Lateral | Elsewhere.

Definition classify_slab (m : mesh) (sm : ZM.t (list Z)) (lo hi : Z) (f : bface) : place :=
  let ts := map (time m) (b_key f) in
  let sd := side_of_face m sm f in
  if forallb (fun t => t =? lo) ts && (0 <? sd) then Bottom
  else if forallb (fun t => t =? hi) ts && (sd <? 0) then Top
  else if sd =? 0 then Lateral else Elsewhere.

(* ------------------------------------------------------------------------------------- *)
(** * The whole certificate *)

Definition is_place (p : place) (x : place) : bool :=
  match p, x with
  | Bottom, Bottom | Top, Top | Lateral, Lateral | Elsewhere, Elsewhere => true
  | _, _ => false
  end.

Definition option_default {A} (o : option A) (d : A) := match o with Some x => x | None => d end.

Definition check_input (inp : input) : option error :=
  let n := dim inp in
  let nv := length (coords inp) in
  if negb (forallb (fun p => Nat.eqb (length p) (S n)) (coords inp)) ||
     negb (forallb (fun s => Nat.eqb (length s) (S (S n))
                             && forallb (fun v => (0 <=? v) && (v <? Z.of_nat nv)) s)
                   (simplices inp)) ||
     negb (Nat.eqb (length (cones inp)) 1 || Nat.eqb (length (cones inp)) nv) ||
     Nat.eqb n 0
  then Some BadShape
  else match find (fun vc => negb (cone_valid (snd vc) n)) (index_list 0 (cones inp)) with
       | Some (v, _) => Some (BadCone v)
       | None =>
           match opt_t0 inp, opt_t1 inp, domain_volume inp with
           | Some _, _, None | _, Some _, None => Some SlabWithoutDomain
           | _, _, _ => None
           end
       end.

Record report := {
  r_vertices : Z; r_simplices : Z; r_welded : Z;
  r_zero_volume : Z; r_smallest_volume : Q;
  r_interior : Z; r_boundary : Z; r_nonconforming : Z; r_cracked : Z; r_winding : Z;
  r_causal : Z; r_noncausal : Z; r_ratio2 : option Q;
  r_groups : Z; r_k : Z; r_largest_group : Z; r_k_ok : option bool;
  r_acyclic : bool; r_levels : Z;
  r_total_volume : Q; r_slab_height : Q;
  r_volume_ok : option bool; r_coverage : coverage_kind; r_coverage_ok : option bool;
  r_t0 : Q; r_t1 : Q;
  r_bottom : Z; r_top : Z; r_lateral : Z; r_open : Z; r_outside : Z;
  r_group_of : list Z; r_level_of : list Z;
  (* what the proofs speak of: each interior face with its decision, the group label of
     each simplex (its group's smallest simplex) and each group's level *)
  r_faces : list (iface * decision); r_labels : ZM.t Z; r_levelmap : ZM.t Z;
  r_places : list (bface * place);  (* --domain-volume: each boundary face and its place *)
  r_certified : bool
}.

Definition certify_raw (inp : input) : error + report :=
  match check_input inp with
  | Some e => inl e
  | None =>
  let n := dim inp in
  let d := S n in
  (* integers: every coordinate (and --t0 / --t1) times L *)
  let slabq := option_default (option_map (fun x => [x]) (opt_t0 inp)) [] ++
               option_default (option_map (fun x => [x]) (opt_t1 inp)) [] in
  let l := q_lcm (concat (coords inp) ++ slabq) in
  let pts := index_list 0 (map (map (q_scale l)) (coords inp)) in
  let pmap := zm_of_list pts in
  let cone_of v := if Nat.eqb (length (cones inp)) 1 then hd (Build_cone 1 1 None) (cones inp)
                   else nth (Z.to_nat v) (cones inp) (Build_cone 1 1 None) in
  let '(rep_list, welded) := if weld_on inp then weld_map pts else ([], 0) in
  let rep := zm_of_list rep_list in
  let conflict := if Nat.eqb (length (cones inp)) 1 then None
                  else find (fun vr => negb (same_cone n (cone_of (snd vr)) (cone_of (fst vr))))
                            rep_list in
  match conflict with
  | Some (v, r) => inl (WeldConflict r v)
  | None =>
  let ss0 := map (map (fun v => zfind rep v v)) (simplices inp) in
  let m := {| m_n := n; m_points := pmap; m_scale := l; m_simplices := ss0;
              m_cone := cone_of |} in
  let ss := index_list 0 ss0 in
  let sm := zm_of_list ss in
  let ns := Z.of_nat (length ss) in
  (* 1: volumes *)
  let dets := map (fun si => orient_det (simplex_points m (snd si))) ss in
  let orientation_map := zm_of_list (index_list 0 (map Z.sgn dets)) in
  let orientation s := zfind orientation_map s 0 in
  let zero := count (fun x => x =? 0) dets in
  let absd := map Z.abs dets in
  let unit := Qinv (inject_Z (fact d * l ^ Z.of_nat d)) in
  let smallest := Qmult (inject_Z (zmin absd (hd 0%Z absd))) unit in
  let total := Qmult (inject_Z (zsum absd)) unit in
  let times := map (time m) (concat ss0) in
  let tmin := zmin times (hd 0 times) in
  let tmax := zmax times (hd 0 times) in
  let height := Qdiv (inject_Z (tmax - tmin)) (inject_Z l) in
  (* 2: the face table *)
  let '(ifaces, bfaces, multi) := face_table ss in
  (* 3, 4: cracks and winding *)
  let cracked := cracks m bfaces in
  let winding := winding_failures m orientation ss in
  (* slab bounds *)
  let lo := option_default (option_map (q_scale l) (opt_t0 inp)) tmin in
  let hi := option_default (option_map (q_scale l) (opt_t1 inp)) tmax in
  (* 5: conformity and causality of interior faces *)
  let fd := face_decisions m sm ifaces in
  let decs := map snd fd in
  let nonconf := multi + cracked + count (fun x => negb (d_conforming x)) decs in
  let causal := count d_causal decs in
  let noncausal := count (fun x => negb (d_causal x)) decs in
  let r2s := flat_map (fun x => match d_ratio2 x with Some r => [r] | None => [] end) decs in
  let ratio := match r2s with [] => None | r :: _ => Some (fold_left Qmax r2s r) end in
  (* 6: groups *)
  let joins := joins_of fd in
  let lab := group_labels (length ss) joins in
  let groups_ok := labels_stable joins lab in
  let labels := map (fun si => label lab (fst si)) ss in
  let classes := runs Z.eqb (zsort labels) in
  let sizes := map (fun c => (hd 0 c, Z.of_nat (length c))) classes in
  let groups := Z.of_nat (length classes) in
  let k := zmax (map snd sizes) 0 in
  (* 7: the group graph and its levels *)
  (* (the same edge may repeat: the relaxation does not mind, and the proofs stay simple) *)
  let edges := edges_of lab fd in
  let lv := levels_by (S (length (graph_nodes edges))) edges (ZM.empty Z) in
  let acyclic := match lv with Some _ => true | None => false end in
  let levm := option_default lv (ZM.empty Z) in
  let levels := if acyclic then zmax (map (fun c => level levm (fst c) + 1) sizes) 0 else 0 in
  (* solve order: by level, then by smallest simplex (the label) *)
  let order := sort (fun a b => (level levm a <? level levm b) ||
                                ((level levm a =? level levm b) && (a <=? b)))
                    (map fst sizes) in
  let rank := zm_of_list (map (fun p => (snd p, fst p)) (index_list 0 order)) in
  let group_of := map (fun g => zfind rank g (-1)) labels in
  let level_of := map (fun g => if acyclic then level levm g else -1) labels in
  let largest := zmin (map (fun c => zfind rank (fst c) (-1))
                           (filter (fun c => snd c =? k) sizes)) (if ns =? 0 then -1 else ns) in
  let largest := if ns =? 0 then -1 else largest in
  let k_ok := option_map (fun kk => k <=? kk) (max_group inp) in
  (* 8: coverage, --domain-volume *)
  let cov :=
    match domain_volume inp with
    | None => None
    | Some v =>
        let outside_s := filter (fun si => existsb (fun x => (time m x <? lo) || (hi <? time m x))
                                                   (snd si)) ss in
        let outside_map := zm_of_list (map (fun si => (fst si, true)) outside_s) in
        let placed := map (fun f => (f, classify_slab m sm lo hi f))
                          (filter (fun f => negb (zfind outside_map (b_s f) false)) bfaces) in
        let places := map snd placed in
        let nb := count (is_place Bottom) places in
        let nt := count (is_place Top) places in
        let nl := count (is_place Lateral) places in
        let no := count (is_place Elsewhere) places in
        let nout := Z.of_nat (length outside_s) in
        let region := Qmult v (Qdiv (inject_Z (hi - lo)) (inject_Z l)) in
        let vol_ok := Qeq_bool total region in
        let ok := (no =? 0) && (nout =? 0) && (cracked =? 0) && (0 <? ns) && vol_ok && (lo <? hi) in
        Some (nb, nt, nl, no, nout, vol_ok, ok, placed)
    end in
  let cov_ok := match cov with
                | None => None
                | Some (_, _, _, _, _, _, ok, _) =>
                    Some (ok && (zero =? 0) && (nonconf =? 0) && (winding =? 0))
                end in
  let certified := (0 <? ns) && (zero =? 0) && (nonconf =? 0) && (winding =? 0) && acyclic &&
                   groups_ok &&
                   option_default k_ok true && option_default cov_ok true in
  let pick f := match cov with None => 0 | Some c => f c end in
  inr {| r_vertices := Z.of_nat (length (coords inp)); r_simplices := ns; r_welded := welded;
         r_zero_volume := zero; r_smallest_volume := smallest;
         r_interior := Z.of_nat (length ifaces); r_boundary := Z.of_nat (length bfaces);
         r_nonconforming := nonconf; r_cracked := cracked; r_winding := winding;
         r_causal := causal; r_noncausal := noncausal; r_ratio2 := ratio;
         r_groups := groups; r_k := k; r_largest_group := largest; r_k_ok := k_ok;
         r_acyclic := acyclic; r_levels := levels;
         r_total_volume := total; r_slab_height := height;
         r_volume_ok := option_map (fun c => let '(_, _, _, _, _, vo, _, _) := c in vo) cov;
         r_coverage := match domain_volume inp with None => NotAsked | Some _ => DomainVolume end;
         r_coverage_ok := cov_ok;
         r_t0 := Qdiv (inject_Z lo) (inject_Z l); r_t1 := Qdiv (inject_Z hi) (inject_Z l);
         r_bottom := pick (fun c => let '(x, _, _, _, _, _, _, _) := c in x);
         r_top := pick (fun c => let '(_, x, _, _, _, _, _, _) := c in x);
         r_lateral := pick (fun c => let '(_, _, x, _, _, _, _, _) := c in x);
         r_open := pick (fun c => let '(_, _, _, x, _, _, _, _) := c in x);
         r_outside := pick (fun c => let '(_, _, _, _, x, _, _, _) := c in x);
         r_places := match cov with None => [] | Some c => let '(_, _, _, _, _, _, _, x) := c in x end;
         r_group_of := group_of; r_level_of := level_of;
         r_faces := fd; r_labels := lab; r_levelmap := levm;
         r_certified := certified |}
  end
  end.

(* The verdict, read off the report's own figures (docs/certificate.md: CERTIFIED = a
   non-empty mesh, no zero volume, no non-conforming face, every interior codimension-2
   face wound once, an acyclic group graph, and k <= K and coverage where asked), and the
   witness of the order re-checked from the faces, labels and levels the report carries:
   labels agree across every non-causal face and levels go up along every group edge.
   RefCertProofs.v proves that levels_by's levels always pass the second check
   (levels_by_sound) and what the two together mean (certified_solve_order). *)
Definition verdict (r : report) : bool :=
  (0 <? r_simplices r) && (r_zero_volume r =? 0) && (r_nonconforming r =? 0) &&
  (r_winding r =? 0) && r_acyclic r && option_default (r_k_ok r) true &&
  option_default (r_coverage_ok r) true.

(* Coverage (--domain-volume), read off the report: every boundary face of a simplex inside
   the slab on the bottom, the top or vertical (its place), no simplex outside, no crack,
   the exact volume V (t1 - t0), t0 < t1, and checks 1-4. *)
Definition coverage_figures_ok (r : report) : bool :=
  forallb (fun p => negb (is_place Elsewhere (snd p))) (r_places r) &&
  (r_outside r =? 0) && (r_cracked r =? 0) &&
  match r_volume_ok r with Some true => true | _ => false end &&
  negb (Qle_bool (r_t1 r) (r_t0 r)) &&
  (r_zero_volume r =? 0) && (r_nonconforming r =? 0) && (r_winding r =? 0).

Definition witness_ok (r : report) : bool :=
  labels_stable (joins_of (r_faces r)) (r_labels r) &&
  edges_go_up (edges_of (r_labels r) (r_faces r)) (r_levelmap r).

Definition sealed_coverage (r : report) : option bool :=
  option_map (fun b => b && coverage_figures_ok r) (r_coverage_ok r).

Definition seal (r : report) : report :=
  {| r_vertices := r_vertices r; r_simplices := r_simplices r; r_welded := r_welded r;
     r_zero_volume := r_zero_volume r; r_smallest_volume := r_smallest_volume r;
     r_interior := r_interior r; r_boundary := r_boundary r;
     r_nonconforming := r_nonconforming r; r_cracked := r_cracked r; r_winding := r_winding r;
     r_causal := r_causal r; r_noncausal := r_noncausal r; r_ratio2 := r_ratio2 r;
     r_groups := r_groups r; r_k := r_k r; r_largest_group := r_largest_group r;
     r_k_ok := r_k_ok r; r_acyclic := r_acyclic r; r_levels := r_levels r;
     r_total_volume := r_total_volume r; r_slab_height := r_slab_height r;
     r_volume_ok := r_volume_ok r; r_coverage := r_coverage r;
     r_t0 := r_t0 r; r_t1 := r_t1 r;
     r_bottom := r_bottom r; r_top := r_top r; r_lateral := r_lateral r;
     r_open := r_open r; r_outside := r_outside r;
     r_group_of := r_group_of r; r_level_of := r_level_of r;
     r_faces := r_faces r; r_labels := r_labels r; r_levelmap := r_levelmap r;
     r_places := r_places r;
     r_coverage_ok := sealed_coverage r;
     r_certified := r_certified r && verdict r && witness_ok r &&
                    option_default (sealed_coverage r) true |}.

Definition certify (inp : input) : error + report :=
  match certify_raw inp with
  | inl e => inl e
  | inr r => inr (seal r)
  end.

