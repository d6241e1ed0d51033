(* tents-refcert: the Coq reference certifier (proofs/refcert/RefCert.v, extracted) behind a
   reader for native .stm files and the command line of `tents certify`.

   This file is TRUSTED and not proved: it reads the numbers exactly (decimals, p/q and C99
   hex floats as the rationals they spell), builds the checker's input, and prints the
   checker's report as the JSON of `tents certify --report` (exit 0 CERTIFIED, 1 not
   certified, 2 bad input or an option tents-refcert does not support, 3 internal). The
   one figure computed here rather than in Coq is largest_slope_ratio: the square root of
   the checker's exact squared ratio, rounded to the nearest double by exact comparisons. *)

module E = Refcert_extracted

exception Bad of string * int * string (* file, line (0: none), message *)

let fail file line msg = raise (Bad (file, line, msg))

(* ---- numbers, as tents reads them (kernel/src/number/parse.cpp, meshes/src/numbers.cpp) *)

let is_digit c = c >= '0' && c <= '9'

let hex_value c =
  match c with
  | '0' .. '9' -> Char.code c - 48
  | 'a' .. 'f' -> Char.code c - 87
  | 'A' .. 'F' -> Char.code c - 55
  | _ -> -1

let all_digits s = String.length s > 0 && String.for_all is_digit s

(* [+-]digits[.digits][(e|E)[+-]digits], exponent within [-5000 - len, 5000] *)
let parse_decimal (t : string) : Q.t option =
  let n = String.length t in
  let i = ref 0 in
  let neg = n > 0 && t.[0] = '-' in
  if n > 0 && (t.[0] = '+' || t.[0] = '-') then incr i;
  let digits = Buffer.create 16 in
  let mant = ref 0 and frac = ref 0 in
  while !i < n && is_digit t.[!i] do
    Buffer.add_char digits t.[!i];
    incr mant;
    incr i
  done;
  if !i < n && t.[!i] = '.' then begin
    incr i;
    while !i < n && is_digit t.[!i] do
      Buffer.add_char digits t.[!i];
      incr mant;
      incr frac;
      incr i
    done
  end;
  if !mant = 0 then None
  else begin
    let ok = ref true and exp = ref 0 in
    if !i < n && (t.[!i] = 'e' || t.[!i] = 'E') then begin
      incr i;
      let eneg = !i < n && t.[!i] = '-' in
      if !i < n && (t.[!i] = '+' || t.[!i] = '-') then incr i;
      let ed = ref 0 in
      while !i < n && is_digit t.[!i] do
        if !exp < 50000 then exp := (!exp * 10) + (Char.code t.[!i] - 48);
        incr i;
        incr ed
      done;
      if !ed = 0 then ok := false;
      if eneg then exp := - !exp
    end;
    if (not !ok) || !i <> n then None
    else
      let e = !exp - !frac in
      if e < -5000 - n || e > 5000 then None
      else
        let m = Z.of_string (Buffer.contents digits) in
        let m = if neg then Z.neg m else m in
        if Z.sign m = 0 then Some Q.zero
        else if e >= 0 then Some (Q.of_bigint (Z.mul m (Z.pow (Z.of_int 10) e)))
        else Some (Q.make m (Z.pow (Z.of_int 10) (-e)))
  end

let scan_integer ~allow_sign s =
  let s', neg =
    if allow_sign && String.length s > 0 && (s.[0] = '+' || s.[0] = '-') then
      (String.sub s 1 (String.length s - 1), s.[0] = '-')
    else (s, false)
  in
  if all_digits s' then
    let v = Z.of_string s' in
    Some (if neg then Z.neg v else v)
  else None

let parse_rational (t : string) : Q.t option =
  match String.index_opt t '/' with
  | Some k -> (
      let a = String.sub t 0 k and b = String.sub t (k + 1) (String.length t - k - 1) in
      match (scan_integer ~allow_sign:true a, scan_integer ~allow_sign:false b) with
      | Some p, Some q when Z.sign q <> 0 -> Some (Q.make p q)
      | _ -> None)
  | None -> parse_decimal t

(* [+-]0xH[.H][p[+-]D] within the double range; None when it is not a hex float at all. *)
let parse_hex file line (t : string) : Q.t option =
  let n = String.length t in
  let neg = n > 0 && t.[0] = '-' in
  let i = ref (if n > 0 && (t.[0] = '-' || t.[0] = '+') then 1 else 0) in
  if n < !i + 2 || t.[!i] <> '0' || (t.[!i + 1] <> 'x' && t.[!i + 1] <> 'X') then None
  else begin
    i := !i + 2;
    let bad why = fail file line (Printf.sprintf "bad hexadecimal float '%s': %s" t why) in
    let digits = Buffer.create 16 in
    let frac = ref 0 and any = ref false in
    while !i < n && hex_value t.[!i] >= 0 do
      any := true;
      if Buffer.length digits > 0 || t.[!i] <> '0' then Buffer.add_char digits t.[!i];
      incr i
    done;
    if !i < n && t.[!i] = '.' then begin
      incr i;
      while !i < n && hex_value t.[!i] >= 0 do
        any := true;
        incr frac;
        if Buffer.length digits > 0 || t.[!i] <> '0' then Buffer.add_char digits t.[!i];
        incr i
      done
    end;
    if not !any then bad "no hexadecimal digits";
    let exp = ref 0 in
    if !i < n && (t.[!i] = 'p' || t.[!i] = 'P') then begin
      incr i;
      let eneg = !i < n && t.[!i] = '-' in
      if !i < n && (t.[!i] = '+' || t.[!i] = '-') then incr i;
      let first = !i in
      while !i < n && is_digit t.[!i] do
        if !exp < 100000000 then exp := (!exp * 10) + (Char.code t.[!i] - 48);
        incr i
      done;
      if !i = first then bad "no digits in the exponent";
      if eneg then exp := - !exp
    end;
    if !i <> n then bad (Printf.sprintf "unexpected '%c'" t.[!i]);
    let ds = Buffer.contents digits in
    if ds = "" then Some Q.zero
    else begin
      let e = !exp - (4 * !frac) in
      let top = hex_value ds.[0] in
      let top_bits = if top >= 8 then 4 else if top >= 4 then 3 else if top >= 2 then 2 else 1 in
      let leading = (4 * (String.length ds - 1)) + top_bits - 1 + e in
      if leading >= 1024 then
        fail file line (Printf.sprintf "hexadecimal float '%s' overflows (|x| >= 2^1024)" t);
      if leading < -1074 then
        fail file line (Printf.sprintf "hexadecimal float '%s' underflows" t);
      let m = Z.of_string_base 16 ds in
      let m = if neg then Z.neg m else m in
      if e >= 0 then Some (Q.of_bigint (Z.shift_left m e))
      else Some (Q.make m (Z.shift_left Z.one (-e)))
    end
  end

let parse_number file line t =
  match parse_rational t with
  | Some q -> q
  | None -> (
      match parse_hex file line t with
      | Some q -> q
      | None -> fail file line (Printf.sprintf "not a number: '%s'" t))

(* Counts and indices: decimal integers, one optional '+', within [lo, hi]. *)
let parse_integer file line what lo hi t =
  let s = if String.length t > 0 && t.[0] = '+' then String.sub t 1 (String.length t - 1) else t in
  let body, neg =
    if String.length s > 0 && s.[0] = '-' && String.length s = String.length t then
      (String.sub s 1 (String.length s - 1), true)
    else (s, false)
  in
  if not (all_digits body) then fail file line (Printf.sprintf "not an integer: '%s'" t);
  let v = Z.of_string body in
  let v = if neg then Z.neg v else v in
  if Z.gt v (Z.of_string "9223372036854775807") || Z.lt v (Z.of_string "-9223372036854775808")
  then fail file line (Printf.sprintf "%s '%s' is out of range" what t);
  if Z.lt v lo || Z.gt v hi then fail file line (Printf.sprintf "%s %s out of range" what t);
  v

(* ---- the .stm reader (meshes/src/native_reader.cpp) *)

type stm = {
  n : int;
  coords : Q.t list list;
  vertex_lines : int array;
  simplices : Z.t list list;
  slopes : Q.t list option;
  metrics : Q.t list list option;
}

let tokens_of line =
  String.split_on_char ' '
    (String.map (fun c -> if c = '\t' || c = '\r' || c = '\011' || c = '\012' then ' ' else c) line)
  |> List.filter (fun s -> s <> "")

let read_lines file =
  let ic = try open_in_bin file with Sys_error _ -> fail file 0 "cannot open file" in
  let rec go acc k =
    match input_line ic with
    | l -> go ((k, l) :: acc) (k + 1)
    | exception End_of_file ->
        close_in ic;
        List.rev acc
  in
  go [] 1

(* The significant lines: (line number, tokens), comments and blank lines dropped. *)
let significant file =
  List.filter_map
    (fun (k, l) ->
      match tokens_of l with
      | [] -> None
      | t :: _ when t.[0] = '#' -> None
      | ts -> Some (k, ts))
    (read_lines file)
  |> Array.of_list

let keywords = [ "vertices"; "simplices"; "times"; "slopes"; "metrics"; "tents" ]
let max_count = Z.of_string "9223372036854775807"

let read_stm file : stm =
  let lines = significant file in
  let pos = ref 0 in
  let last_line = ref 0 in
  let next what =
    if !pos >= Array.length lines then
      fail file (if !last_line = 0 then 1 else !last_line) ("unexpected end of file in " ^ what);
    let l = lines.(!pos) in
    incr pos;
    last_line := fst l;
    l
  in
  let keyword kw =
    let k, ts = next (Printf.sprintf "the '%s' line" kw) in
    match ts with
    | [ w; c ] when w = kw -> (k, parse_integer file k "count" Z.zero max_count c)
    | w :: _ when w = kw -> fail file k (Printf.sprintf "expected '%s COUNT'" kw)
    | _ -> fail file k (Printf.sprintf "expected '%s COUNT'" kw)
  in
  let entry section =
    let k, ts = next section in
    if List.mem (List.hd ts) keywords then
      fail file k (Printf.sprintf "unexpected '%s' in section '%s'" (List.hd ts) section);
    (k, ts)
  in
  let to_count k c =
    if Z.gt c (Z.of_int (Array.length lines)) then
      fail file k "the count announces more lines than the file holds";
    Z.to_int c
  in
  (match if Array.length lines > 0 then Some lines.(0) else None with
  | Some (_, [ "tents-spacetime"; "1" ]) -> pos := 1
  | Some (k, "tents-spacetime" :: _) -> fail file k "unsupported version: expected 'tents-spacetime 1'"
  | Some (k, _) -> fail file k "expected 'tents-spacetime 1' on the first line"
  | None -> fail file 1 "the file is empty");
  let dk, d = keyword "dimension" in
  if Z.lt d Z.one || Z.gt d (Z.of_int 3) then fail file dk "dimension must be 1, 2 or 3";
  let n = Z.to_int d in
  let numbers count per what section =
    List.init count (fun _ ->
        let k, ts = entry section in
        if List.length ts <> per then
          fail file k (Printf.sprintf "expected %d %ss, got %d" per what (List.length ts));
        (k, List.map (parse_number file k) ts))
  in
  let vk, vc = keyword "vertices" in
  let nv = to_count vk vc in
  let vs = numbers nv (n + 1) "coordinate" "vertices" in
  let sk, sc = keyword "simplices" in
  let ns = to_count sk sc in
  let simplices =
    List.init ns (fun _ ->
        let k, ts = entry "simplices" in
        if List.length ts <> n + 2 then
          fail file k (Printf.sprintf "expected %d vertex indices, got %d" (n + 2) (List.length ts));
        List.map (parse_integer file k "vertex index" Z.zero (Z.of_int (nv - 1))) ts)
  in
  let slopes = ref None and metrics = ref None and tents = ref false in
  while !pos < Array.length lines do
    let k, ts = lines.(!pos) in
    incr pos;
    last_line := k;
    let count expected items =
      match ts with
      | [ _; c ] ->
          let c = parse_integer file k "count" Z.zero max_count c in
          if not (Z.equal c (Z.of_int expected)) then
            fail file k (Printf.sprintf "section '%s' has count %s, the mesh has %d %s" (List.hd ts)
                 (Z.to_string c) expected items)
      | _ -> fail file k (Printf.sprintf "expected '%s COUNT'" (List.hd ts))
    in
    match List.hd ts with
    | "slopes" ->
        if !slopes <> None then fail file k "section 'slopes' appears twice";
        count nv "vertices";
        let v = numbers nv 1 "slope" "slopes" in
        List.iter (fun (k, x) -> if Q.sign (List.hd x) <= 0 then fail file k "slope must be positive") v;
        slopes := Some (List.map (fun (_, x) -> List.hd x) v)
    | "metrics" ->
        if !metrics <> None then fail file k "section 'metrics' appears twice";
        count nv "vertices";
        metrics := Some (List.map snd (numbers nv (n * (n + 1) / 2) "metric coefficient" "metrics"))
    | "tents" ->
        if !tents then fail file k "section 'tents' appears twice";
        tents := true;
        count ns "simplices";
        List.iter
          (fun _ ->
            let k, ts = entry "tents" in
            match ts with
            | [ t ] -> ignore (parse_integer file k "tent id" Z.zero max_count t)
            | _ -> fail file k "expected 1 tent id")
          (List.init ns Fun.id)
    | w -> fail file k (Printf.sprintf "unknown section '%s'" w)
  done;
  {
    n;
    coords = List.map snd vs;
    vertex_lines = Array.of_list (List.map fst vs);
    simplices;
    slopes = !slopes;
    metrics = !metrics;
  }

(* ---- numbers across the boundary *)

let to_e (x : Q.t) : E.q = { E.qnum = x.Q.num; E.qden = x.Q.den }
let of_e (x : E.q) : Q.t = Q.make x.E.qnum x.E.qden

let exactly_double (x : Q.t) =
  (* a dyadic whose odd part has at most 53 bits, within the double exponents *)
  if Q.sign x = 0 then true
  else
    let d = x.Q.den in
    Z.popcount d = 1
    &&
    let k = Z.trailing_zeros d in
    let num = Z.abs x.Q.num in
    let low = Z.trailing_zeros num - k and high = Z.numbits num - 1 - k in
    high - low < 53 && low >= -1074 && high <= 1023

(* ---- largest_slope_ratio: sqrt of an exact rational, to the nearest double *)

(* A start within a few ulps of sqrt(p/q), from an integer square root with about 64 bits
   (Q.to_float would overflow or underflow first: the campaign found a face whose squared
   ratio, near 10^600, sent the walk below down one ulp at a time from the largest double). *)
let sqrt_estimate (r : Q.t) : float =
  let p = r.Q.num and q = r.Q.den in
  let s = 64 - ((Z.numbits p - Z.numbits q) / 2) in
  let num = if s >= 0 then Z.shift_left p (2 * s) else p in
  let den = if s >= 0 then q else Z.shift_left q (-2 * s) in
  let a = Float.ldexp (Z.to_float (Z.sqrt (Z.div num den))) (-s) in
  if Float.is_nan a || a > max_float then max_float else a

let sqrt_nearest (r : Q.t) : float =
  if Q.sign r <= 0 then 0.0
  else
    let sq a = Q.mul (Q.of_float a) (Q.of_float a) in
    let a = ref (sqrt_estimate r) in
    while !a > 0.0 && Q.gt (sq !a) r do a := Float.pred !a done;
    while !a < max_float && Q.leq (sq (Float.succ !a)) r do a := Float.succ !a done;
    if !a >= max_float then max_float
    else
      let b = Float.succ !a in
      let mid = Q.div (Q.add (Q.of_float !a) (Q.of_float b)) (Q.of_int 2) in
      let c = Q.compare r (Q.mul mid mid) in
      if c < 0 then !a
      else if c > 0 then b
      else if Int64.rem (Int64.bits_of_float !a) 2L = 0L then !a
      else b

(* ---- JSON, as verify/certify/src/report.cpp writes it *)

let exact_text (x : Q.t) =
  if Z.equal x.Q.den Z.one then Z.to_string x.Q.num
  else Z.to_string x.Q.num ^ "/" ^ Z.to_string x.Q.den

(* 20 significant digits, for people; scripts compare "exact". *)
let decimal_text (x : Q.t) =
  if Q.sign x = 0 then "0"
  else
    let neg = Q.sign x < 0 in
    let a = Q.abs x in
    (* a = m * 10^e with 10^19 <= m < 10^20 *)
    let e = ref (int_of_float (Float.round (log10 (Q.to_float a))) - 19) in
    let scaled e = if e >= 0 then Q.div a (Q.of_bigint (Z.pow (Z.of_int 10) e))
      else Q.mul a (Q.of_bigint (Z.pow (Z.of_int 10) (-e))) in
    let lo = Q.of_bigint (Z.pow (Z.of_int 10) 19) and hi = Q.of_bigint (Z.pow (Z.of_int 10) 20) in
    while Q.lt (scaled !e) lo do decr e done;
    while Q.geq (scaled !e) hi do incr e done;
    let s = scaled !e in
    let m = Z.fdiv (Z.add (Z.mul s.Q.num (Z.of_int 2)) s.Q.den) (Z.mul s.Q.den (Z.of_int 2)) in
    let digits = Z.to_string m in
    let digits, e = if String.length digits > 20 then (String.sub digits 0 20, !e + 1) else (digits, !e) in
    let point = String.length digits + e in
    let body =
      if point <= 0 then "0." ^ String.make (-point) '0' ^ digits
      else if point >= String.length digits then digits ^ String.make (point - String.length digits) '0'
      else String.sub digits 0 point ^ "." ^ String.sub digits point (String.length digits - point)
    in
    let body =
      if String.contains body '.' then
        let b = ref body in
        while String.length !b > 0 && !b.[String.length !b - 1] = '0' do
          b := String.sub !b 0 (String.length !b - 1)
        done;
        if !b.[String.length !b - 1] = '.' then String.sub !b 0 (String.length !b - 1) else !b
      else body
    in
    (if neg then "-" else "") ^ body

let json_q x = Printf.sprintf "{\"exact\": \"%s\", \"decimal\": \"%s\"}" (exact_text x) (decimal_text x)
let json_b = function true -> "true" | false -> "false"
let json_ob = function None -> "null" | Some b -> json_b b
let zs = Z.to_string

let shortest_float f =
  if Float.is_integer f && Float.abs f < 1e16 then Printf.sprintf "%.0f" f
  else
    let rec go p = let s = Printf.sprintf "%.*g" p f in if float_of_string s = f || p >= 17 then s else go (p + 1) in
    go 1

let json_report (r : E.report) ~arithmetic ~max_group ~domain_volume =
  let b = Buffer.create 2048 in
  let add k v = Buffer.add_string b (Printf.sprintf "  \"%s\": %s,\n" k v) in
  Buffer.add_string b "{\n";
  add "lipschitz" "null";
  add "certified" (json_b r.E.r_certified);
  add "numbers" "\"exact\"";
  add "arithmetic" (Printf.sprintf "\"%s\"" arithmetic);
  add "vertices" (zs r.E.r_vertices);
  add "simplices" (zs r.E.r_simplices);
  add "welded_points" (zs r.E.r_welded);
  add "zero_volume" (zs r.E.r_zero_volume);
  add "smallest_volume" (json_q (of_e r.E.r_smallest_volume));
  add "interior_faces" (zs r.E.r_interior);
  add "boundary_faces" (zs r.E.r_boundary);
  add "nonconforming_faces" (zs r.E.r_nonconforming);
  add "causal_faces" (zs r.E.r_causal);
  add "noncausal_faces" (zs r.E.r_noncausal);
  add "largest_slope_ratio"
    (match r.E.r_ratio2 with None -> "0" | Some q -> shortest_float (sqrt_nearest (of_e q)));
  add "groups" (zs r.E.r_groups);
  add "k" (zs r.E.r_k);
  add "largest_group" (zs r.E.r_largest_group);
  add "max_group" (match max_group with None -> "null" | Some k -> zs k);
  add "k_ok" (json_ob r.E.r_k_ok);
  add "acyclic" (json_b r.E.r_acyclic);
  add "levels" (zs r.E.r_levels);
  add "total_volume" (json_q (of_e r.E.r_total_volume));
  add "slab_height" (json_q (of_e r.E.r_slab_height));
  add "domain_volume" (match domain_volume with None -> "null" | Some v -> json_q v);
  add "volume_ok" (json_ob r.E.r_volume_ok);
  add "coverage"
    (match r.E.r_coverage with E.NotAsked -> "\"not asked\"" | E.DomainVolume -> "\"domain-volume\"");
  add "coverage_ok" (json_ob r.E.r_coverage_ok);
  add "t0" (json_q (of_e r.E.r_t0));
  add "t1" (json_q (of_e r.E.r_t1));
  add "bottom_faces" (zs r.E.r_bottom);
  add "top_faces" (zs r.E.r_top);
  add "lateral_faces" (zs r.E.r_lateral);
  add "open_boundary_faces" (zs r.E.r_open);
  add "outside_domain" (zs r.E.r_outside);
  add "domain_components" "0";
  add "cracked_faces" (zs r.E.r_cracked);
  add "winding_faces" (zs r.E.r_winding);
  add "filter_decisions" "0";
  add "exact_decisions" "0";
  add "filter_share" "0";
  Buffer.add_string b "  \"violations\": []\n}\n";
  Buffer.contents b

(* ---- the command line *)

let usage =
  "usage: tents-refcert FILE.stm [--slope S | --wave-speed C | --slope-file F] [--k K]\n\
  \       [--domain-volume V] [--t0 A] [--t1 B] [--weld on|off] [--report R.json] [--order O]\n\
  \       [--numbers exact] [-q]\n\
   Not supported (exit 2): --field, --lipschitz, --domain, --numbers double, formats other than .stm"

let write_file path text =
  let tmp = path ^ ".refcert-tmp" in
  let oc = try open_out_bin tmp with Sys_error e -> fail path 0 e in
  output_string oc text;
  close_out oc;
  Sys.rename tmp path

let positive_option name text =
  match parse_rational text with
  | Some q when Q.sign q > 0 -> q
  | _ -> fail name 0 (Printf.sprintf "'%s' is not a positive number (decimal or p/q)" text)

let main () =
  let args = Array.to_list Sys.argv |> List.tl in
  let file = ref None and field = ref None and k = ref None and dv = ref None in
  let t0 = ref None and t1 = ref None and weld = ref true and report = ref None in
  let order = ref None and quiet = ref false in
  let set_field v = if !field <> None then fail "usage" 0 "give at most one field option"; field := Some v in
  let rec go = function
    | [] -> ()
    | ("--slope" | "--wave-speed" | "--slope-file") as o :: v :: rest -> set_field (o, v); go rest
    | "--k" :: v :: rest ->
        if not (all_digits v) then fail "--k" 0 (Printf.sprintf "'%s' is not a non-negative integer" v);
        k := Some (Z.of_string v); go rest
    | "--domain-volume" :: v :: rest -> dv := Some (positive_option "--domain-volume" v); go rest
    | ("--t0" | "--t1") as o :: v :: rest ->
        let q = match parse_rational v with Some q -> q | None -> fail o 0 (Printf.sprintf "'%s' is not a number" v) in
        (if o = "--t0" then t0 else t1) := Some q; go rest
    | "--weld" :: v :: rest ->
        (match v with "on" | "auto" -> weld := true | "off" -> weld := false
         | _ -> fail "--weld" 0 (Printf.sprintf "expected on or off, got '%s'" v));
        go rest
    | "--report" :: v :: rest -> report := Some v; go rest
    | "--order" :: v :: rest -> order := Some v; go rest
    | "--numbers" :: "exact" :: rest -> go rest
    | ("-q" | "--quiet") :: rest -> quiet := true; go rest
    | ("--field" | "--lipschitz" | "--domain" | "--numbers") as o :: _ ->
        fail o 0 (o ^ " is not supported by tents-refcert (" ^ "see proofs/refcert/README.md)")
    | o :: _ when String.length o > 0 && o.[0] = '-' -> fail o 0 ("unknown option or missing value\n" ^ usage)
    | f :: rest -> if !file <> None then fail f 0 usage; file := Some f; go rest
  in
  go args;
  let file = match !file with Some f -> f | None -> fail "usage" 0 usage in
  if not (Filename.check_suffix file ".stm") then
    fail file 0 "tents-refcert reads native .stm files only";
  let stm = read_stm file in
  let nv = List.length stm.coords in
  let iso s = { E.slope = to_e s; E.speed = to_e Q.one; E.metric = None } in
  let cones =
    match !field with
    | Some ("--slope", v) -> [ iso (positive_option "--slope" v) ]
    | Some ("--wave-speed", v) ->
        [ { E.slope = to_e Q.one; E.speed = to_e (positive_option "--wave-speed" v); E.metric = None } ]
    | Some (_, f) ->
        let s = significant f in
        if Array.length s <> nv then
          fail f (if Array.length s > 0 then fst s.(Array.length s - 1) else 0)
            (Printf.sprintf "slope file has %d values, the mesh has %d vertices" (Array.length s) nv);
        Array.to_list
          (Array.map
             (fun (k, ts) ->
               match ts with
               | [ t ] ->
                   let x = parse_number f k t in
                   if Q.sign x <= 0 then fail f k "slope must be positive";
                   iso x
               | _ -> fail f k "expected one slope per line")
             s)
    | None -> (
        match stm.slopes with
        | None -> fail file 0 "no cone: give --wave-speed, --slope or --slope-file, or a file with per-vertex slopes"
        | Some sl ->
            List.mapi
              (fun v s ->
                {
                  E.slope = to_e s;
                  E.speed = to_e Q.one;
                  E.metric = Option.map (fun m -> List.map to_e (List.nth m v)) stm.metrics;
                })
              sl)
  in
  let input =
    {
      E.dim = stm.n;
      E.coords = List.map (List.map to_e) stm.coords;
      E.simplices = stm.simplices;
      E.cones = cones;
      E.max_group = !k;
      E.domain_volume = Option.map to_e !dv;
      E.opt_t0 = Option.map to_e !t0;
      E.opt_t1 = Option.map to_e !t1;
      E.weld_on = !weld;
    }
  in
  let line v = if v >= 0 && v < Array.length stm.vertex_lines then stm.vertex_lines.(v) else 0 in
  match E.certify input with
  | E.Inl E.BadShape -> fail file 0 "the arrays do not match the counts"
  | E.Inl (E.BadCone v) ->
      let v = Z.to_int v in
      fail file (if List.length cones > 1 then line v else 0)
        (Printf.sprintf "the cone at vertex %d is not positive (slope, speed > 0, metric positive definite)" v)
  | E.Inl (E.WeldConflict (a, b)) ->
      fail file (line (Z.to_int b))
        (Printf.sprintf "vertices %s and %s have equal coordinates and are welded, but their cones differ"
           (zs a) (zs b))
  | E.Inl E.SlabWithoutDomain -> fail "--t0" 0 "--t0 / --t1 describe the slab for --domain or --domain-volume"
  | E.Inr r ->
      let all_doubles =
        List.for_all (List.for_all exactly_double) stm.coords
        && List.for_all
             (fun c ->
               exactly_double (of_e c.E.slope) && exactly_double (of_e c.E.speed)
               && match c.E.metric with None -> true | Some m -> List.for_all (fun x -> exactly_double (of_e x)) m)
             cones
        && List.for_all (fun o -> match o with None -> true | Some x -> exactly_double x) [ !t0; !t1 ]
      in
      let json =
        json_report r ~arithmetic:(if all_doubles then "filtered doubles" else "rationals") ~max_group:!k
          ~domain_volume:!dv
      in
      (match !order with
       | None -> ()
       | Some o ->
           let b = Buffer.create 4096 in
           Buffer.add_string b "# simplex group level\n";
           List.iteri (fun s (g, l) -> Buffer.add_string b (Printf.sprintf "%d %s %s\n" s (zs g) (zs l)))
             (List.combine r.E.r_group_of r.E.r_level_of);
           write_file o (Buffer.contents b));
      (match !report with None -> () | Some p -> write_file p json);
      if not !quiet then print_string json;
      exit (if r.E.r_certified then 0 else 1)

let () =
  try main () with
  | Bad (f, l, m) ->
      prerr_endline (Printf.sprintf "error: %s:%d: %s" f l m);
      exit 2
  | Out_of_memory | Stack_overflow ->
      prerr_endline "error: out of memory";
      exit 3
  | Failure m | Invalid_argument m ->
      prerr_endline ("error: internal: " ^ m);
      exit 3
