#!/usr/bin/python3
"""Space meshes (and slope files) for the paper cases of docs/paper-cases.md.

Every coordinate is written as the C99 hexadecimal float of the double it is (the readers
take hex exactly), so the domain the certifier is given is the one the kernel pitched on.

Subcommands:
  interval N OUT.sm [--grading G] [--slope-file F --slope S0,S1] [--zigzag D]
      N + 1 points on [0, 1]. Spacing proportional to 1 + (G - 1) x^2 (G = 1: uniform,
      h = 1/N exactly; G > 1: graded, the right end G times coarser than the left).
      --slope-file writes one slope per vertex, S0 at x = 0 to S1 at x = 1 linearly (a
      non-uniform cone, Lipschitz |S1 - S0|), as p/q read exactly.
      --zigzag D adds a times section: odd vertices at D times their shorter edge (rounded
      down), even ones at 0 (a non-flat initial front, causal for D below every slope).
  holes COLUMNS ROWS OUT.sm [--spacing H] [--hole I,J,R]...
      A parallelogram patch of the equilateral lattice (acute: every angle 60 degrees up to
      rounding) with hexagonal holes: the lattice triangles within lattice distance R of
      the lattice point (I, J) are removed. Holes must keep two lattice rows from each other
      and from the border (checked: every vertex's star stays one fan).
  sector COLUMNS ROWS OUT.sm [--spacing H] [--r0 R0]
      A graded mesh: the lattice parallelogram mapped by the conformal map
      (u, v) -> R0 exp(u) (cos v, sin v); element size grows like the radius. Conformal maps
      keep angles to first order, so the small equilateral triangles stay acute (checked:
      every angle below 90 degrees, exactly on the doubles written).
  annulus SEGMENTS RINGS OUT.sm [--r0 R0]
      The same map on a lattice strip periodic in v (SEGMENTS points around): a graded
      annulus (a domain with a hole), fine at the inner circle, coarse outside.
"""

import argparse
import math
import sys
from fractions import Fraction


def hexf(x):
    x = float(x)
    if x == 0.0:
        return "0"
    if x == int(x) and abs(x) < 2**53:
        return str(int(x))
    return x.hex()


def write_sm(path, dimension, points, simplices, times=None):
    with open(path, "w") as out:
        out.write("tents-space 1\ndimension %d\nvertices %d\n" % (dimension, len(points)))
        for p in points:
            out.write(" ".join(hexf(c) for c in p) + "\n")
        out.write("simplices %d\n" % len(simplices))
        for s in simplices:
            out.write(" ".join(str(v) for v in s) + "\n")
        if times is not None:
            out.write("times %d\n" % len(times))
            for t in times:
                out.write(hexf(t) + "\n")


def interval(args):
    n = args.n
    if n < 2:
        sys.exit("need at least 2 intervals")
    if args.grading == 1.0:
        xs = [Fraction(i, n) for i in range(n + 1)]
        xs = [float(x) for x in xs]
    else:
        # Cumulative spacing w(x) = 1 + (G - 1) x^2 at the interval midpoints of a uniform
        # parameter, normalised to end at 1; then rounded to doubles (monotone).
        g = args.grading
        w = [1.0 + (g - 1.0) * ((i + 0.5) / n) ** 2 for i in range(n)]
        total = sum(w)
        xs, acc = [0.0], 0.0
        for k in range(n - 1):
            acc += w[k]
            xs.append(acc / total)
        xs.append(1.0)
    points = [(x,) for x in xs]
    simplices = [(i, i + 1) for i in range(n)]
    times = None
    if args.zigzag is not None:
        d = Fraction(args.zigzag)
        times = []
        for i, x in enumerate(xs):
            if i % 2 == 0:
                times.append(0.0)
            else:
                # D times the shorter adjacent spacing, rounded down: causal for D < slope.
                gap = min(Fraction(x) - Fraction(xs[i - 1]), Fraction(xs[i + 1]) - Fraction(x))
                t = float(d * gap)
                if Fraction(t) > d * gap:
                    t = math.nextafter(t, 0.0)
                times.append(t)
        if n % 2 == 1:
            sys.exit("--zigzag needs an even N (both ends at the flat time 0)")
    write_sm(args.output, 1, points, simplices, times)
    if args.slope_file:
        s0, s1 = (Fraction(s) for s in args.slope.split(","))
        with open(args.slope_file, "w") as out:
            for x in xs:
                s = s0 + (s1 - s0) * Fraction(x)
                # A short rational close to the linear field (a slope is a per-vertex datum).
                out.write("%s\n" % s.limit_denominator(1 << 20))


def lattice(columns, rows):
    pts = [(i, j) for j in range(rows) for i in range(columns)]
    tris = []
    for j in range(rows - 1):
        for i in range(columns - 1):
            tris.append(((i, j), (i + 1, j), (i, j + 1)))
            tris.append(((i + 1, j), (i + 1, j + 1), (i, j + 1)))
    return pts, tris


def lattice_distance(a, b):
    # Hexagonal (lattice) distance between lattice points in axial coordinates.
    di, dj = a[0] - b[0], a[1] - b[1]
    return max(abs(di), abs(dj), abs(di + dj))


def compact(pts, tris):
    used = sorted({v for t in tris for v in t}, key=lambda p: (p[1], p[0]))
    index = {p: k for k, p in enumerate(used)}
    return used, [tuple(index[v] for v in t) for t in tris]


def check_stars(points, tris):
    """Every vertex's star is one edge-connected fan (the domain is a manifold)."""
    star = {}
    for t in tris:
        for v in t:
            star.setdefault(v, []).append(t)
    for v, ts in star.items():
        seen, todo = {ts[0]}, [ts[0]]
        while todo:
            t = todo.pop()
            for u in ts:
                if u not in seen and len(set(t) & set(u)) == 2:
                    seen.add(u)
                    todo.append(u)
        if len(seen) != len(ts):
            sys.exit("vertex %s: its star is pinched (move the holes apart)" % (v,))


def check_acute(points, tris):
    for t in tris:
        p = [tuple(Fraction(c) for c in points[v]) for v in t]
        for k in range(3):
            a, b, c = p[k], p[(k + 1) % 3], p[(k + 2) % 3]
            dot = (b[0] - a[0]) * (c[0] - a[0]) + (b[1] - a[1]) * (c[1] - a[1])
            if dot <= 0:
                sys.exit("triangle %s is not acute (the grading is too strong)" % (t,))


def holes(args):
    pts, tris = lattice(args.columns, args.rows)
    for spec in args.hole:
        i, j, r = (int(x) for x in spec.split(","))
        if min(i - r, j - r, args.columns - 1 - (i + r), args.rows - 1 - (j + r)) < 2:
            sys.exit("hole %s comes within two rows of the border" % spec)
        # A triangle goes when its centroid is within the hexagon of radius R: all three
        # corners within lattice distance R.
        tris = [t for t in tris if not all(lattice_distance(c, (i, j)) <= r for c in t)]
    used, simplices = compact(pts, tris)
    h = float(Fraction(args.spacing))
    height = h * math.sqrt(3.0) / 2.0
    points = [(h * (i + j / 2.0), j * height) for (i, j) in used]
    check_stars(points, simplices)
    check_acute(points, simplices)
    write_sm(args.output, 2, points, simplices)


def conformal(u, v, r0):
    r = r0 * math.exp(u)
    return (r * math.cos(v), r * math.sin(v))


def sector(args):
    pts, tris = lattice(args.columns, args.rows)
    h = float(Fraction(args.spacing))
    height = h * math.sqrt(3.0) / 2.0
    used, simplices = compact(pts, tris)
    # Lattice rows along u (the radius), so each row is one ring of equal element size.
    points = [conformal(h * (i + j / 2.0), j * height, args.r0) for (i, j) in used]
    check_acute(points, simplices)
    write_sm(args.output, 2, points, simplices)


def annulus(args):
    n, rings = args.segments, args.rings
    if n < 12 or rings < 2:
        sys.exit("need at least 12 segments and 2 rings")
    h = 2.0 * math.pi / n
    height = h * math.sqrt(3.0) / 2.0
    # Point (i, j): angle (i + j/2) h, log-radius j height; i wraps around modulo n.
    index = lambda i, j: j * n + (i % n)
    points = [conformal(j * height, h * (i + j / 2.0), args.r0)
              for j in range(rings) for i in range(n)]
    simplices = []
    for j in range(rings - 1):
        for i in range(n):
            simplices.append((index(i, j), index(i + 1, j), index(i, j + 1)))
            simplices.append((index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)))
    check_acute(points, simplices)
    write_sm(args.output, 2, points, simplices)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("interval")
    p.add_argument("n", type=int)
    p.add_argument("output")
    p.add_argument("--grading", type=float, default=1.0)
    p.add_argument("--slope-file")
    p.add_argument("--slope", default="1,1")
    p.add_argument("--zigzag")
    p.set_defaults(run=interval)
    p = sub.add_parser("holes")
    p.add_argument("columns", type=int)
    p.add_argument("rows", type=int)
    p.add_argument("output")
    p.add_argument("--spacing", default="1/16")
    p.add_argument("--hole", action="append", default=[])
    p.set_defaults(run=holes)
    p = sub.add_parser("sector")
    p.add_argument("columns", type=int)
    p.add_argument("rows", type=int)
    p.add_argument("output")
    p.add_argument("--spacing", default="1/16")
    p.add_argument("--r0", type=float, default=0.25)
    p.set_defaults(run=sector)
    p = sub.add_parser("annulus")
    p.add_argument("segments", type=int)
    p.add_argument("rings", type=int)
    p.add_argument("output")
    p.add_argument("--r0", type=float, default=0.25)
    p.set_defaults(run=annulus)
    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    main()
