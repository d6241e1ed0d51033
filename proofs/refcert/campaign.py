#!/usr/bin/python3
"""Writes the differential campaign's cases (fuzz/refcert_campaign.sh runs it): one
compare.py CASE per line on stdout, the .stm files in OUTDIR.

usage: campaign.py SOURCE_DIR OUTDIR MUTATIONS [SEED]

1. Every input of the certifier's fuzz corpus (fuzz/corpus/certifier) decoded as
   fuzz/fuzz_certifier.cpp decodes it (1D x TIME, up to 7 points and 6 triangles, integer,
   quarter or third coordinates; one cone as an option, per-vertex slopes, or slopes and
   metrics; welding on or off), and MUTATIONS byte-level mutations of it, decoded the same
   way; the unmutated input also with --k 2 --domain-volume 1. --numbers double (the fuzz input's second flag) is not read: tents-refcert decides
   on the exact numbers only.
2. Every file of the .stm reader's fuzz corpus (fuzz/corpus/native_spacetime) as it is
   (bad input included), with its stored cones and with --slope 1, and MUTATIONS text
   mutations of each (a number replaced by another, an index changed, a line dropped or
   repeated, a token cut).
"""
import os
import random
import sys
from fractions import Fraction


class FuzzInput:
    def __init__(self, data):
        self.data, self.pos = data, 0

    def byte(self):
        if self.pos >= len(self.data):
            return 0
        self.pos += 1
        return self.data[self.pos - 1]

    def u16(self):
        low = self.byte()
        high = self.byte()
        return low | (high << 8)

    def range(self, lo, hi):
        return lo + self.u16() % (hi - lo + 1)

    def flag(self):
        return self.byte() & 1 != 0


POSITIVE = [Fraction(1), Fraction(1, 2), Fraction(2), Fraction(1, 3), Fraction(3, 2), Fraction(3),
            Fraction(1, 4), Fraction(4)]


def text(x):
    return str(x.numerator) if x.denominator == 1 else "%d/%d" % (x.numerator, x.denominator)


def decode_certifier(data):
    """(stm text, options) as fuzz_certifier.cpp builds its mesh and options."""
    f = FuzzInput(data)
    kind = f.byte() % 3
    nv = f.range(3, 7)
    ns = f.range(1, 6)
    cone_mode = f.byte() % 3
    weld = f.flag()
    f.flag()  # --numbers double: not read here

    def coordinate():
        k = f.range(-3, 3)
        return Fraction(k) if kind == 0 else Fraction(k, 4) if kind == 1 else Fraction(k, 3)

    points = []
    for _ in range(nv):
        x = coordinate()
        t = coordinate()
        points.append((x, t))
    simplices = [[f.byte() % nv for _ in range(3)] for _ in range(ns)]
    options = [] if weld else ["--weld", "off"]
    lines = ["tents-spacetime 1", "dimension 1", "vertices %d" % nv]
    lines += ["%s %s" % (text(x), text(t)) for x, t in points]
    lines.append("simplices %d" % ns)
    lines += [" ".join(map(str, s)) for s in simplices]
    if cone_mode == 0:
        speed = POSITIVE[f.byte() % 8]
        slope = POSITIVE[f.byte() % 8]
        options += ["--slope", text(slope / speed)]  # the cone {speed, slope} as one slope
    else:
        slopes, metrics = [], []
        for _ in range(nv):
            slopes.append(POSITIVE[f.byte() % 8])
            if cone_mode == 2:
                metrics.append(POSITIVE[f.byte() % 8])
        lines.append("slopes %d" % nv)
        lines += [text(s) for s in slopes]
        if cone_mode == 2:
            lines.append("metrics %d" % nv)
            lines += [text(m) for m in metrics]
    return "\n".join(lines) + "\n", options


def mutate_bytes(data, rng):
    data = bytearray(data or b"\0")
    for _ in range(rng.randint(1, 4)):
        what = rng.randrange(4)
        i = rng.randrange(len(data))
        if what == 0:
            data[i] = rng.randrange(256)
        elif what == 1:
            data[i] ^= 1 << rng.randrange(8)
        elif what == 2:
            data.insert(i, rng.randrange(256))
        elif len(data) > 1:
            del data[i]
    return bytes(data)


NUMBERS = ["0", "1", "-1", "2", "1/3", "-1/2", "0.5", "1e-30", "0x1p-3", "0x1.8p1", "3",
           "0x1p-1074", "1e300", "-0", "7/0", "1..2", "0x", "nan", "+1", "4", "5", "-3"]


def mutate_text(content, rng):
    lines = content.split("\n")
    for _ in range(rng.randint(1, 3)):
        if not lines:
            break
        i = rng.randrange(len(lines))
        tokens = lines[i].split()
        what = rng.randrange(6)
        if what <= 2 and tokens:
            j = rng.randrange(len(tokens))
            if what == 0:
                tokens[j] = rng.choice(NUMBERS)
            elif what == 1 and tokens[j].lstrip("-").isdigit():
                tokens[j] = str(int(tokens[j]) + rng.choice([-1, 1, 2]))
            else:
                tokens[j] = tokens[j][: rng.randrange(len(tokens[j]) + 1)]
            lines[i] = " ".join(tokens)
        elif what == 3:
            del lines[i]
        elif what == 4:
            lines.insert(i, lines[i])
        else:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


def main():
    source, out, mutations = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 13)
    os.makedirs(out, exist_ok=True)
    corpus = os.path.join(source, "fuzz", "corpus", "certifier")
    for name in sorted(os.listdir(corpus)):
        with open(os.path.join(corpus, name), "rb") as f:
            data = f.read()
        variants = [data] + [mutate_bytes(data, rng) for _ in range(mutations)]
        for k, variant in enumerate(variants):
            content, options = decode_certifier(variant)
            path = os.path.join(out, "certifier-%s-%d.stm" % (name[:12], k))
            with open(path, "w") as f:
                f.write(content)
            print("::".join([path] + options))
            if k == 0:  # and with the weaker coverage and a bound on k
                print("::".join([path] + options + ["--k", "2", "--domain-volume", "1"]))
    corpus = os.path.join(source, "fuzz", "corpus", "native_spacetime")
    for name in sorted(os.listdir(corpus)):
        with open(os.path.join(corpus, name), "rb") as f:
            content = f.read().decode("latin-1")
        variants = [content] + [mutate_text(content, rng) for _ in range(mutations)]
        for k, variant in enumerate(variants):
            path = os.path.join(out, "native-%s-%d.stm" % (name[:12].replace(".", "_"), k))
            with open(path, "w", encoding="latin-1") as f:
                f.write(variant)
            print(path)
            print("::".join([path, "--slope", "1"]))


if __name__ == "__main__":
    main()
