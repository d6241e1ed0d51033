#!/usr/bin/python3
"""Checks that every constant of a filter bound in the C++ source is the one proved.

For each line NAME HEADER SCRIPT of constants.txt (paths from the repository root):
- HEADER defines `constexpr double NAME = EXPR;` (EXPR of hexadecimal or decimal literals,
  earlier constants of the same header, + - * / and parentheses), evaluated as C++ does,
  in binary64;
- SCRIPT defines the same name: `Definition NAME : R := EXPR.` in a Coq file (integers,
  `bpow radix2 (K)`, names defined by Definitions of the directory's .v files, + - * /), or
  `NAME = EXPR;` in a Gappa script, evaluated exactly;
- the two values are equal, and SCRIPT is one the proof tests run (listed in _CoqProject,
  or a .g file of the directory).
Every `constexpr double` of a header of the list, of every header of kernel/include/tents/
number and predicates and of SCAN_FILES (or of the headers given with --scan; those that must exist are named
by --require), must have a line: a new constant without a proof fails. Exit 0 when all holds, 1 with one line per problem otherwise.

Usage: check_constants.py [--root DIR] [--list FILE] [--scan HEADER]... [--require HEADER]...
"""
import argparse
import os
import re
import sys
from fractions import Fraction

# A constant listed with this instead of a script has no proof yet: it is named in the
# output on every run (and in proofs/gappa/README.md), never silently accepted.
UNPROVED = "UNPROVED"
HERE = os.path.dirname(os.path.abspath(__file__))
# Every header of the number types and predicates: a constexpr double there is a constant of
# a filter (filtered.hpp, the semi-static ones of predicates/filter_constants.hpp, ...).
SCAN_DIRS = ["kernel/include/tents/number", "kernel/include/tents/predicates"]
# Headers outside those directories that hold a filter constant (scanned the same way).
SCAN_FILES = ["verify/certify/src/fast_orientation.hpp"]
CPP_DECL = re.compile(r"\bconstexpr\s+double\s+([A-Za-z_]\w*)\s*=\s*([^;]*);")
COQ_DEF = re.compile(r"\bDefinition\s+([A-Za-z_]\w*)\s*:\s*R\s*:=\s*(.*?)\.(?:\s|$)", re.S)
GAPPA_DEF = re.compile(r"^\s*([A-Za-z_]\w*)\s*=\s*([^;]*);", re.M)
TOKEN = re.compile(r"\s*(0[xX][0-9a-fA-F]*\.?[0-9a-fA-F]*[pP][-+]?\d+|\d+\.?\d*(?:[eE][-+]?\d+)?"
                   r"|[A-Za-z_][\w.]*|\(|\)|\+|-|\*|/)")


def strip_comments(text, lang):
    if lang == "cpp":
        text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
        return re.sub(r"//[^\n]*", " ", text)
    if lang == "coq":
        while True:  # Coq comments nest
            new = re.sub(r"\(\*(?:(?!\(\*|\*\)).)*\*\)", " ", text, flags=re.S)
            if new == text:
                return text
            text = new
    return re.sub(r"#[^\n]*", " ", text)


def tokens(expr):
    out, pos = [], 0
    expr = expr.strip()
    while pos < len(expr):
        m = TOKEN.match(expr, pos)
        if not m or m.end() == pos:
            raise ValueError("cannot read %r" % expr[pos:])
        out.append(m.group(1))
        pos = m.end()
    return out


class Evaluator:
    """Recursive descent over + - * / with the usual priorities. `number` turns a literal
    into a value, `name` a name, `op` applies an operator (exact or rounded)."""

    def __init__(self, number, name, op, coq=False):
        self.number, self.name, self.op, self.coq = number, name, op, coq

    def run(self, expr):
        self.toks, self.i = tokens(expr), 0
        v = self.sum()
        if self.i != len(self.toks):
            raise ValueError("trailing %r in %r" % (self.toks[self.i:], expr))
        return v

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self):
        t = self.peek()
        if t is None:
            raise ValueError("unexpected end")
        self.i += 1
        return t

    def sum(self):
        v = self.product()
        while self.peek() in ("+", "-"):
            o = self.take()
            v = self.op(o, v, self.product())
        return v

    def product(self):
        v = self.unary()
        while self.peek() in ("*", "/"):
            o = self.take()
            v = self.op(o, v, self.unary())
        return v

    def unary(self):
        if self.peek() == "-":
            self.take()
            return -self.unary()
        if self.peek() == "+":
            self.take()
            return self.unary()
        return self.atom()

    def atom(self):
        t = self.take()
        if t == "(":
            v = self.sum()
            if self.take() != ")":
                raise ValueError("missing )")
            return v
        if self.coq and t == "bpow":
            if self.take() != "radix2":
                raise ValueError("bpow of a radix other than 2")
            return Fraction(2) ** self.integer()
        if t[0].isdigit():
            return self.number(t)
        return self.name(t)

    def integer(self):
        t = self.take()
        if t == "(":
            sign = -1 if self.peek() == "-" else 1
            if self.peek() in ("-", "+"):
                self.take()
            k = sign * int(self.take())
            if self.take() != ")":
                raise ValueError("missing ) after an exponent")
            return k
        return int(t)


def cpp_constants(path):
    """name -> (value as an exact Fraction of the binary64 C++ computes, line number)."""
    text = strip_comments(open(path, encoding="utf-8").read(), "cpp")
    values, found = {}, {}

    def name(n):
        n = n.split("::")[-1]
        if n not in values:
            raise ValueError("unknown name " + n)
        return values[n]

    def op(o, a, b):  # binary64, round to nearest: Python floats are IEEE doubles
        return {"+": a + b, "-": a - b, "*": a * b, "/": a / b}[o]

    def number(t):
        return float.fromhex(t) if t.lower().startswith("0x") else float(t)

    ev = Evaluator(number, name, op)
    for m in CPP_DECL.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        try:
            values[m.group(1)] = float(ev.run(m.group(2)))
        except (ValueError, OverflowError, ZeroDivisionError) as e:
            values[m.group(1)] = None
            found[m.group(1)] = (None, line, str(e))
            continue
        found[m.group(1)] = (Fraction(values[m.group(1)]), line, None)
    return found


def script_constants(path):
    """name -> exact value of the definitions of the proof scripts beside `path`."""
    directory = os.path.dirname(path)
    exprs = {}
    for f in sorted(os.listdir(directory)):
        full = os.path.join(directory, f)
        if f.endswith(".v"):
            text = strip_comments(open(full, encoding="utf-8").read(), "coq")
            for m in COQ_DEF.finditer(text):
                exprs.setdefault(m.group(1), (m.group(2), True, full))
    # The script's own definitions first: two headers may use one name for two constants
    # (each header's line names the proof that defines its value).
    if path.endswith(".g"):
        text = strip_comments(open(path, encoding="utf-8").read(), "gappa")
        for m in GAPPA_DEF.finditer(text):
            exprs[m.group(1)] = (m.group(2), False, path)
    elif path.endswith(".v") and os.path.exists(path):
        text = strip_comments(open(path, encoding="utf-8").read(), "coq")
        for m in COQ_DEF.finditer(text):
            exprs[m.group(1)] = (m.group(2), True, path)
    cache = {}

    def value(n, stack=()):
        if n in cache:
            return cache[n]
        if n not in exprs or n in stack:
            raise ValueError("no exact definition of " + n)
        expr, coq, _ = exprs[n]
        ev = Evaluator(lambda t: Fraction(t), lambda m: value(m, stack + (n,)),
                       lambda o, a, b: {"+": a + b, "-": a - b, "*": a * b, "/": a / b}[o],
                       coq=coq)
        cache[n] = ev.run(expr)
        return cache[n]

    return exprs, value


def proved_scripts(root):
    gappa = os.path.join(root, "proofs", "gappa")
    out = set()
    project = os.path.join(gappa, "_CoqProject")
    if os.path.exists(project):
        for line in open(project, encoding="utf-8"):
            line = line.strip()
            if line.endswith(".v"):
                out.add(os.path.normpath(os.path.join(gappa, line)))
    for f in os.listdir(gappa):
        if f.endswith(".g"):
            out.add(os.path.normpath(os.path.join(gappa, f)))
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--root", default=os.path.normpath(os.path.join(HERE, "..", "..")))
    p.add_argument("--list")
    p.add_argument("--scan", action="append")
    p.add_argument("--require", action="append", default=[])
    a = p.parse_args()
    root = a.root
    listing = a.list or os.path.join(root, "proofs", "gappa", "constants.txt")
    if a.scan is not None:
        scan = a.scan
    else:
        scan = []
        for d in SCAN_DIRS:
            full = os.path.join(root, d)
            if os.path.isdir(full):
                scan += [os.path.join(d, f) for f in sorted(os.listdir(full)) if f.endswith(".hpp")]
        scan += SCAN_FILES
    problems, entries, unproved = [], [], []
    for number, line in enumerate(open(listing, encoding="utf-8"), 1):
        line = line.split("#", 1)[0].split()
        if not line:
            continue
        if len(line) != 3:
            problems.append("%s:%d: expected NAME HEADER SCRIPT" % (listing, number))
            continue
        entries.append((number, *line))
    scripts = proved_scripts(root)
    headers = {}
    for number, name, header, script in entries:
        hpath, spath = os.path.join(root, header), os.path.normpath(os.path.join(root, script))
        where = "%s:%d: %s" % (os.path.relpath(listing, root), number, name)
        if not os.path.exists(hpath):
            problems.append("%s: no header %s" % (where, header))
            continue
        if hpath not in headers:
            headers[hpath] = cpp_constants(hpath)
        if name not in headers[hpath]:
            problems.append("%s: %s defines no constexpr double %s" % (where, header, name))
            continue
        cpp, cline, err = headers[hpath][name]
        if script == UNPROVED:
            unproved.append("%s:%d: %s" % (header, cline, name))
            continue
        if cpp is None:
            problems.append("%s:%d: cannot evaluate %s: %s" % (header, cline, name, err))
            continue
        if not os.path.exists(spath):
            problems.append("%s: no proof script %s" % (where, script))
            continue
        if spath not in scripts:
            problems.append("%s: %s is not run by the proof tests (not in _CoqProject)"
                            % (where, script))
        exprs, value = script_constants(spath)
        if name not in exprs:
            problems.append("%s: %s has no definition of %s" % (where, script, name))
            continue
        if os.path.normpath(exprs[name][2]) != spath:
            problems.append("%s: %s is defined in %s, not %s"
                            % (where, name, os.path.relpath(exprs[name][2], root), script))
        try:
            proved = value(name)
        except (ValueError, ZeroDivisionError) as e:
            problems.append("%s: cannot evaluate the proved %s: %s" % (where, name, e))
            continue
        if proved != cpp:
            problems.append("%s:%d: %s = %s in C++ but %s in %s (proved)"
                            % (header, cline, name, float(cpp).hex(),
                               float(proved).hex() if proved else proved, script))
    listed = {(os.path.join(root, h), n) for _, n, h, _ in entries}
    for header in sorted(set(scan) | {h for _, _, h, _ in entries}):
        hpath = os.path.join(root, header)
        if not os.path.exists(hpath):
            if header in a.require:
                problems.append("%s: missing" % header)
            continue
        found = headers.get(hpath) or cpp_constants(hpath)
        for name, (_, cline, _) in sorted(found.items()):
            if (hpath, name) not in listed:
                problems.append("%s:%d: constant %s has no proof: add it to %s"
                                % (header, cline, name, os.path.relpath(listing, root)))
    for problem in problems:
        print("check_constants: " + problem)
    for u in unproved:
        print("check_constants: NOT PROVED (listed as %s in %s): %s"
              % (UNPROVED, os.path.relpath(listing, root), u))
    if not problems:
        print("check_constants: %d constants, %d equal to their proved values, %d not proved yet"
              % (len(entries), len(entries) - len(unproved), len(unproved)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
