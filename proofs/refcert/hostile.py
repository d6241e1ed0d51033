#!/usr/bin/python3
"""Writes the certifier's hostile cases (verify/certify/tests/attacks_test.cpp,
mutation_test.cpp, test_meshes.hpp) as .stm files, and prints one compare.py CASE per line
(file::option::option...). usage: hostile.py OUTDIR"""
import os
import sys
from fractions import Fraction


def num(x):
    if isinstance(x, str):
        return x
    if isinstance(x, float):
        return x.hex()
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else "%d/%d" % (x.numerator, x.denominator)


def stm(n, points, simplices, slopes=None, metrics=None):
    out = ["tents-spacetime 1", "dimension %d" % n, "vertices %d" % len(points)]
    out += [" ".join(num(x) for x in p) for p in points]
    out.append("simplices %d" % len(simplices))
    out += [" ".join(str(i) for i in s) for s in simplices]
    if slopes is not None:
        out.append("slopes %d" % len(slopes))
        out += [num(s) for s in slopes]
    if metrics is not None:
        out.append("metrics %d" % len(metrics))
        out += [" ".join(num(x) for x in m) for m in metrics]
    return "\n".join(out) + "\n"


F = Fraction
CAPPED = ([[0, 0], [1, 0], [2, 0], [1, 1], [0, 1], [2, 1]],
          [[0, 1, 3], [1, 2, 3], [0, 3, 4], [2, 5, 3]])
TWO_TENTS = ([[0, 0], [1, 0], [2, 0], [1, 1], [0, 2]], [[0, 1, 3], [1, 2, 3], [0, 3, 4]])
PRISM = ([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, F(1, 4)], [1, 0, F(1, 4)], [0, 1, F(1, 4)]],
         [[0, 1, 2, 3], [1, 2, 3, 4], [2, 3, 4, 5]])
TENT2D = ([[0, 0, 0], [0, 0, F(1, 2)], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]],
          [[0, 1, 2, 3], [0, 1, 3, 4], [0, 1, 4, 5], [0, 1, 5, 2]])
CYCLE = ([[0, 0], [2, F(-1, 2)], [2, F(1, 2)], [F(-1, 8), -1], [F(-1, 8), 1]],
         [[0, 1, 3], [0, 1, 2], [0, 2, 4], [0, 3, 4]])


def scaled(mesh, s):
    return ([[x * s for x in p] for p in mesh[0]], mesh[1])


def reversed_time(mesh):
    return ([p[:-1] + [-p[-1]] for p in mesh[0]], mesh[1])


def cases():
    w1 = ["--wave-speed", "1"]
    yield "capped", stm(1, *CAPPED), [w1 + ["--k", "2", "--domain-volume", "2"], w1, w1 + ["--k", "1"]]
    yield "two-tents", stm(1, *TWO_TENTS), [["--slope", "1"], ["--slope", "1", "--domain-volume", "2"]]
    pts, sim = [list(p) for p in CAPPED[0]], [list(s) for s in CAPPED[1]]
    pts += [[F(1, 3), F(-1, 2)], [F(-1, 2), F(1, 3)]]
    yield "fins-face-in-four", stm(1, pts, sim + [[0, 3, 6], [3, 0, 7]]), [w1]
    pts = [list(p) for p in TENT2D[0]] + [[F(-1, 2), F(1, 2), F(1, 4)]]
    yield "fin-2d-face-in-three", stm(2, pts, TENT2D[1] + [[0, 1, 3, 6]]), [w1]
    yield "both-above-flat-face-2d", stm(2, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [F(1, 4), F(1, 4), F(1, 2)],
                                            [F(1, 5), F(1, 5), F(1, 3)]], [[0, 1, 2, 3], [0, 1, 2, 4]]), [w1]
    yield "fold-over-pole", stm(1, [[0, 0], [1, 0], [F(1, 2), 0], [1, 1]], [[0, 1, 3], [1, 2, 3]]), [w1]
    pts = [list(p) for p in TENT2D[0]]
    pts[4] = [F(1, 2), 1, 0]
    yield "fold-over-pole-2d", stm(2, pts, TENT2D[1][:2]), [w1]
    yield "repeated-id", stm(1, CAPPED[0], CAPPED[1] + [[0, 3, 3]]), [w1]
    yield "repeated-id-2d", stm(2, TENT2D[0], TENT2D[1] + [[0, 2, 1, 2]]), [w1]
    yield "mixed-orientation", stm(1, CAPPED[0], [[0, 1, 3], [2, 1, 3], [0, 3, 4], [5, 2, 3]]), [w1 + ["--k", "2"]]
    yield "mixed-orientation-2d", stm(2, PRISM[0], [[0, 1, 2, 3], [2, 1, 3, 4], [2, 3, 4, 5]]), [w1]
    yield "capped-time-reversed", stm(1, *reversed_time(CAPPED)), [w1 + ["--domain-volume", "2"]]
    yield "prism", stm(2, *PRISM), [w1, w1 + ["--domain-volume", "1/2"]]
    yield "prism-time-reversed", stm(2, *reversed_time(PRISM)), [w1]
    yield "cycle", stm(1, *CYCLE), [w1]
    yield "cycle-time-reversed", stm(1, *reversed_time(CYCLE)), [w1]
    yield "tent-2d", stm(2, *TENT2D), [w1, ["--slope", "1/2"]]
    for tag, d in (("above", 1), ("below", -1)):
        pts = [list(p) for p in CAPPED[0]]
        pts[3] = [1, 1 + d * F(1, 10 ** 40)]
        yield "apex-1e-40-" + tag, stm(1, pts, CAPPED[1]), [w1 + ["--k", "2"]]
    for tt, st in (("0.1", "0.1"), ("0x1.999999999999ap-4", "0.1"),
                   ("0x1.999999999999ap-4", "0x1.999999999999ap-4"), ("0.1", "0x1.999999999999ap-4")):
        yield ("tenth-t%s-s%s" % (tt, st)).replace("/", "_"), stm(
            1, [[0, 0], [1, 0], [1, tt], [0, 1]], [[0, 1, 2], [0, 2, 3]], slopes=[st] * 4), [["--k", "1"]]
    for tag, s in (("2^-1000", 2.0 ** -1000), ("2^1000", 2.0 ** 1000)):
        pts = [[num(x * s) for x in p] for p in CAPPED[0]]
        yield "capped-scaled-" + tag, stm(1, pts, CAPPED[1]), [w1 + ["--k", "2", "--domain-volume", num(2 * F(s))]]
        pts = [[num(x * s) for x in p] for p in PRISM[0]]
        yield "prism-scaled-" + tag, stm(2, pts, PRISM[1]), [w1]
    for tag, s in (("1e-300", F(1, 10 ** 300)), ("1e300", F(10 ** 300))):
        yield "capped-scaled-" + tag, stm(1, *scaled(CAPPED, s)), [w1 + ["--k", "2", "--domain-volume", num(2 * s)]]
    import math
    for e in (-1020, 970):
        s = math.ldexp(1.0, e)
        for tag, t in (("on", s), ("off", math.nextafter(s, math.inf))):
            yield "ulp-%s-%d" % (tag, e), stm(1, [[0.0, 0.0], [s, 0.0], [s, t], [0.0, s]],
                                              [[0, 1, 2], [0, 2, 3]]), [w1 + ["--k", "1"]]
            t2 = 4 * s if tag == "on" else math.nextafter(4 * s, math.inf)
            yield "ulp-2d-%s-%d" % (tag, e), stm(2, [[0.0, 0.0, 0.0], [5 * s, 0.0, 3 * s], [0.0, 5 * s, t2],
                                                     [s, s, -s], [s, s, 10 * s]],
                                                 [[0, 1, 2, 3], [0, 1, 2, 4]]), [w1 + ["--k", "1"]]
    # A hanging node: simplex 1 of the capped slab split at (3/2, 1/2) on its edge 2-3 only on
    # one side: the face 2-3 of simplex 3 faces two boundary faces (a crack).
    pts = [list(p) for p in CAPPED[0]] + [[F(3, 2), F(1, 2)]]
    yield "hanging-node", stm(1, pts, [[0, 1, 3], [1, 2, 6], [1, 6, 3], [0, 3, 4], [2, 5, 3]]), [w1, w1 + ["--domain-volume", "2"]]
    # The same point under two ids, welding off: a crack; on: welded.
    pts = [list(p) for p in CAPPED[0]] + [[1, 1]]
    yield "repeated-point", stm(1, pts, [[0, 1, 3], [1, 2, 6], [0, 3, 4], [2, 5, 6]]), [w1, w1 + ["--weld", "off"], w1 + ["--weld", "off", "--domain-volume", "2"]]
    # Welded points with different slopes: bad input.
    yield "weld-conflict", stm(1, pts, [[0, 1, 3], [1, 2, 6], [0, 3, 4], [2, 5, 6]],
                               slopes=[1, 1, 1, 1, 1, 1, F(1, 2)]), [[]]
    # A fan winding twice around its centre: five wedges of 144 degrees, every edge shared and
    # conforming, 720 degrees in all.
    import cmath
    ray = [cmath.rect(1, math.radians(a)) for a in (0, 144, 288, 72, 216)]
    pts = [[0, 0]] + [[F(round(z.real * 8)), F(round(z.imag * 8))] for z in ray]
    yield "winding-twice", stm(1, pts, [[0, 1 + i, 1 + (i + 1) % 5] for i in range(5)]), [w1, ["--slope", "1/100"]]
    # The same in 2D x TIME: five tetrahedra around the vertical edge (0,0,0)-(0,0,1), their
    # outer vertices at 144-degree steps, wound twice around the edge.
    pts = [[0, 0, 0], [0, 0, 1]] + [[F(round(z.real * 8)), F(round(z.imag * 8)), F(1, 2)] for z in ray]
    yield "winding-twice-2d", stm(2, pts, [[0, 1, 2 + i, 2 + (i + 1) % 5] for i in range(5)]), [w1]
    # Two 4-simplices (3D x TIME) on either side of a causal face, and the same with the
    # upper apex moved below the face (both on one side: not conforming).
    base = [[0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    yield "pair-3d", stm(3, base + [[F(1, 5), F(1, 5), F(1, 5), F(-1, 2)], [F(1, 5), F(1, 5), F(1, 5), F(1, 2)]],
                         [[0, 1, 2, 3, 4], [0, 1, 2, 3, 5]]), [w1, ["--slope", "1/10"], w1 + ["--k", "1"]]
    yield "pair-3d-same-side", stm(3, base + [[F(1, 5), F(1, 5), F(1, 5), F(1, 3)], [F(1, 5), F(1, 5), F(1, 5), F(1, 2)]],
                                   [[0, 1, 2, 3, 4], [0, 1, 2, 3, 5]]), [w1]
    # A vertex with an overlapping extra sheet: a capped slab plus a copy of simplex 0 moved.
    yield "overlap-sheet", stm(1, CAPPED[0] + [[F(1, 2), F(1, 2)]], CAPPED[1] + [[0, 1, 6]]), [w1, w1 + ["--domain-volume", "2"]]
    # A zero-volume simplex (collinear points) and the empty mesh.
    yield "collinear", stm(1, CAPPED[0] + [[3, 0]], CAPPED[1] + [[1, 2, 6]]), [w1]
    yield "empty", stm(1, [[0, 0]], []), [w1, w1 + ["--domain-volume", "1"]]
    # Coverage: a missing simplex (a hole), a vertex outside the slab, --t0/--t1.
    yield "hole", stm(1, CAPPED[0], CAPPED[1][:3]), [w1 + ["--domain-volume", "2"]]
    yield "capped-slab-options", stm(1, *CAPPED), [w1 + ["--domain-volume", "2", "--t0", "0", "--t1", "1"],
                                                   w1 + ["--domain-volume", "2", "--t0", "-1"],
                                                   w1 + ["--domain-volume", "2", "--t1", "1/2"],
                                                   w1 + ["--domain-volume", "3"],
                                                   w1 + ["--t0", "0"]]
    # Anisotropic cones: the metric diag(1, 4) halves the allowed gradient along y.
    pts, sim = PRISM
    yield "prism-aniso", stm(2, pts, sim, slopes=[1] * 6, metrics=[[1, 0, 4]] * 6), [[]]
    yield "prism-aniso-strict", stm(2, pts, sim, slopes=[F(1, 10)] * 6, metrics=[[1, F(1, 2), 4]] * 6), [[]]
    yield "prism-aniso-not-pd", stm(2, pts, sim, slopes=[1] * 6, metrics=[[1, 3, 4]] * 6), [[]]
    yield "tent-2d-aniso", stm(2, TENT2D[0], TENT2D[1], slopes=[2] * 6, metrics=[[4, F(-1, 3), 1]] * 6), [[]]
    # Per-vertex slopes that differ: the strictest vertex decides the face.
    yield "capped-slopes", stm(1, CAPPED[0], CAPPED[1], slopes=[1, 1, 1, F(1, 2), 1, 1]), [[], ["--slope", "2"]]
    # A face steeper than 10^300 (its squared slope ratio beyond the doubles) next to one of
    # ordinary slope: largest_slope_ratio is capped at the largest double. (The campaign's
    # one disagreement: tents-refcert's rounding walked down from the largest double one ulp
    # at a time.) And a ratio below the smallest positive double.
    yield "ratio-beyond-doubles", stm(1, [[0, 5], [1, 5], [5, "1e300"], [1, 7]], [[0, 1, 2], [2, 1, 3]]), [["--slope", "1"]]
    yield "ratio-tiny", stm(1, [[0, 0], [1, 0], [1, "1e-400"], [0, 1]], [[0, 1, 2], [0, 2, 3]]), [["--slope", "1"], ["--slope", "1e-300"]]
    # Bad input, both must refuse: NaN, infinity, hex overflow and underflow, zero slope.
    for tag, x in (("nan", "nan"), ("inf", "inf"), ("hex-overflow", "0x1p1024"), ("hex-underflow", "0x1p-1075"),
                   ("hex-bad", "0x1.g"), ("hex-no-exp", "0x1p"), ("exp-large", "1e5001")):
        pts = [[num(c) for c in p] for p in CAPPED[0]]
        pts[4][0] = x
        yield "bad-" + tag, stm(1, pts, CAPPED[1]), [w1]
    yield "bad-slope", stm(1, CAPPED[0], CAPPED[1], slopes=[1, 1, 0, 1, 1, 1]), [[]]
    yield "bad-no-cone", stm(1, *CAPPED), [[], ["--k", "-1"] + w1, ["--k", "1.5"] + w1, ["--slope", "0"], ["--wave-speed", "-1"]]


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, text, option_sets in cases():
        path = os.path.join(out, name + ".stm")
        with open(path, "w") as f:
            f.write(text)
        for options in option_sets:
            print("::".join([path] + options))


if __name__ == "__main__":
    main()
