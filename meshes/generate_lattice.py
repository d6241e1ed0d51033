#!/usr/bin/python3
"""Writes patches of the equilateral triangle lattice as 2D space meshes.

Every triangle of the lattice is equilateral (all angles 60 degrees, so the mesh is acute)
as long as the patch is a union of whole lattice triangles: a parallelogram spanned by the
lattice directions, or a hexagon. A rectangle cut straight would leave half triangles.

Usage:
  generate_lattice.py COLUMNS ROWS OUT.sm [--spacing 0.2] [--shape parallelogram|hexagon]

  parallelogram: ROWS rows of COLUMNS points, each row shifted by half a spacing.
  hexagon:       ROWS (odd) rows; the first and last have COLUMNS points, the rows widen by
                 one point towards the middle (an elongated hexagon; COLUMNS = (ROWS+1)/2
                 gives a regular one).

The output format follows the extension: .sm (native), .msh (Gmsh 4.1 ASCII) or .off.
x coordinates are multiples of spacing/2 and printed as the shortest decimal of their
double; y = row * spacing * sqrt(3)/2 is rounded to a double (the triangles are then
equilateral to about 1e-16, still acute).
"""

import argparse
import math
import sys
from fractions import Fraction


def lattice_region(columns, rows, shape):
    """Lattice points (i, j) of the patch, row by row; x = i + j/2, y = j*sqrt(3)/2."""
    points = []
    for j in range(rows):
        if shape == "parallelogram":
            first, last = 0, columns - 1
        else:
            # Rows widen by one point (half a spacing on each side) towards the middle.
            middle = (rows - 1) // 2
            widening = min(j, rows - 1 - j)
            first = -min(j, middle)
            last = columns - 1 + widening + first
        for i in range(first, last + 1):
            points.append((i, j))
    return points


def triangles(points):
    """Upward (i,j)(i+1,j)(i,j+1) and downward (i+1,j)(i+1,j+1)(i,j+1) lattice triangles with
    all corners in the patch, counter-clockwise."""
    index = {p: k for k, p in enumerate(points)}
    result = []
    # A downward triangle's anchor (i, j) may lie outside the patch: try every anchor that
    # could touch it, row by row and left to right.
    anchors = sorted({(i + di, j) for (i, j) in points for di in (-1, 0)},
                     key=lambda p: (p[1], p[0]))
    for (i, j) in anchors:
        up = [(i, j), (i + 1, j), (i, j + 1)]
        down = [(i + 1, j), (i + 1, j + 1), (i, j + 1)]
        for triangle in (up, down):
            if all(corner in index for corner in triangle):
                result.append([index[corner] for corner in triangle])
    return result


def coordinates(points, spacing, shift):
    height = float(spacing) * math.sqrt(3.0) / 2.0
    out = []
    for (i, j) in points:
        x = float(spacing * (Fraction(2 * i + j, 2) + shift))
        out.append((repr(x), repr(j * height) if j else "0"))
    return out


def write_sm(out, xy, tris):
    out.write("tents-space 1\ndimension 2\n")
    out.write("vertices %d\n" % len(xy))
    for x, y in xy:
        out.write("%s %s\n" % (x, y))
    out.write("simplices %d\n" % len(tris))
    for t in tris:
        out.write("%d %d %d\n" % tuple(t))


def write_msh(out, xy, tris):
    n, m = len(xy), len(tris)
    out.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")
    out.write("$Nodes\n1 %d 1 %d\n2 1 0 %d\n" % (n, n, n))
    for k in range(n):
        out.write("%d\n" % (k + 1))
    for x, y in xy:
        out.write("%s %s 0\n" % (x, y))
    out.write("$EndNodes\n$Elements\n1 %d 1 %d\n2 1 2 %d\n" % (m, m, m))
    for k, t in enumerate(tris):
        out.write("%d %d %d %d\n" % (k + 1, t[0] + 1, t[1] + 1, t[2] + 1))
    out.write("$EndElements\n")


def write_off(out, xy, tris):
    out.write("OFF\n%d %d 0\n" % (len(xy), len(tris)))
    for x, y in xy:
        out.write("%s %s 0\n" % (x, y))
    for t in tris:
        out.write("3 %d %d %d\n" % tuple(t))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("columns", type=int)
    parser.add_argument("rows", type=int)
    parser.add_argument("output")
    parser.add_argument("--spacing", default="0.2", help="edge length (decimal or p/q)")
    parser.add_argument("--shape", choices=["parallelogram", "hexagon"], default="parallelogram")
    args = parser.parse_args()
    if args.columns < 2 or args.rows < 2:
        sys.exit("need at least 2 columns and 2 rows")
    if args.shape == "hexagon" and args.rows % 2 == 0:
        sys.exit("a hexagon needs an odd number of rows")
    spacing = Fraction(args.spacing)
    points = lattice_region(args.columns, args.rows, args.shape)
    # Shift so that the smallest x is 0.
    shift = -min(Fraction(2 * i + j, 2) for i, j in points)
    xy = coordinates(points, spacing, shift)
    tris = triangles(points)
    writers = {".sm": write_sm, ".msh": write_msh, ".off": write_off}
    extension = args.output[args.output.rfind("."):].lower()
    if extension not in writers:
        sys.exit("unknown output format %s (expected .sm, .msh, .off)" % extension)
    with open(args.output, "w") as out:
        writers[extension](out, xy, tris)


if __name__ == "__main__":
    main()
