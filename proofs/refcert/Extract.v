(* Extract.v -- RefCert.certify to OCaml, with Coq's integers as Zarith's (through Zz,
   an alias of Zarith's Z that the extracted module Z cannot shadow) (not part of
   `make -C proofs`: CMake runs it in the build directory, where it writes
   refcert_extracted.ml).  What this trusts: Zarith's arithmetic agrees with Coq's Z on
   the operations mapped below (add, sub, mul, opp, compare, sign, abs, min, max, gcd,
   lcm, floor division, power), and OCaml's int with nat for list lengths and indices
   (no list here comes near 2^62 elements). *)

From Coq Require Import Extraction ExtrOcamlBasic ExtrOcamlNatInt ZArith QArith.
From Tents.refcert Require Import RefCert.

Extract Inductive positive => "Zz.t"
  [ "(fun p -> Zz.succ (Zz.shift_left p 1))" "(fun p -> Zz.shift_left p 1)" "Zz.one" ]
  "(fun f1 f2 f3 p -> if Zz.equal p Zz.one then f3 () else if Zz.is_odd p then f1 (Zz.shift_right p 1) else f2 (Zz.shift_right p 1))".
Extract Inductive Z => "Zz.t" [ "Zz.zero" "(fun p -> p)" "Zz.neg" ]
  "(fun f0 fp fn z -> let s = Zz.sign z in if s = 0 then f0 () else if s > 0 then fp z else fn (Zz.neg z))".
Extract Inductive N => "Zz.t" [ "Zz.zero" "(fun p -> p)" ]
  "(fun f0 fp n -> if Zz.sign n = 0 then f0 () else fp n)".

Extract Constant Pos.add => "Zz.add".
Extract Constant Pos.mul => "Zz.mul".
Extract Constant Pos.compare => "(fun a b -> let c = Zz.compare a b in if c < 0 then Lt else if c = 0 then Eq else Gt)".
Extract Constant Pos.eqb => "Zz.equal".
Extract Constant Z.add => "Zz.add".
Extract Constant Z.sub => "Zz.sub".
Extract Constant Z.mul => "Zz.mul".
Extract Constant Z.opp => "Zz.neg".
Extract Constant Z.compare => "(fun a b -> let c = Zz.compare a b in if c < 0 then Lt else if c = 0 then Eq else Gt)".
Extract Constant Z.eqb => "Zz.equal".
Extract Constant Z.eq_dec => "Zz.equal".
Extract Constant Z.leb => "Zz.leq".
Extract Constant Z.ltb => "Zz.lt".
Extract Constant Z.sgn => "(fun z -> Zz.of_int (Zz.sign z))".
Extract Constant Z.abs => "Zz.abs".
Extract Constant Z.min => "Zz.min".
Extract Constant Z.max => "Zz.max".
Extract Constant Z.gcd => "Zz.gcd".
Extract Constant Z.lcm => "Zz.lcm".
Extract Constant Z.div => "Zz.fdiv".
Extract Constant Z.pow => "(fun a b -> Zz.pow a (Zz.to_int b))".
Extract Constant Z.of_nat => "Zz.of_int".
Extract Constant Z.to_nat => "(fun z -> if Zz.sign z <= 0 then 0 else Zz.to_int z)".
Extract Constant Nat.leb => "(<=)".
Extract Constant Nat.ltb => "(<)".
Extract Constant Nat.even => "(fun n -> n mod 2 = 0)".
Extract Constant Nat.div => "(fun a b -> if b = 0 then 0 else a / b)".
Extract Constant Nat.sub => "(fun n m -> Stdlib.max 0 (n - m))".
Extract Constant Nat.add => "(+)".
Extract Constant Nat.mul => "( * )".

Extraction "refcert_extracted.ml" certify.
