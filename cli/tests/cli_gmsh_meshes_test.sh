#!/usr/bin/env bash
# Issue 11: meshes that Gmsh makes at test time from meshes/geo/*.geo (2D square with holes,
# graded L-shape; 3D cube, ball, box with a cylindrical hole) pitch to T in auto mode and
# certify with the exact domain volume. Real Gmsh output carries points, boundary lines and
# (in 3D) boundary triangles besides the top-dimensional simplices; the space mesh must be
# the top-dimensional simplices alone. So an independent reading of the .msh here (Python,
# exact fractions of the coordinates' nearest doubles) gives the simplex count, the vertices
# they use, the exact measure and whether every simplex is acute, and the report must agree:
# the same counts and measure, mode paper on an acute mesh and box otherwise, the certified
# total volume = measure x T exactly, and for the polygonal domains the measure they have in
# closed form. Then `tents certify` of the output alone, with the Gmsh mesh as the domain,
# proves coverage. Both .msh versions the reader takes (4.1 and 2.2) read the same mesh.
# Usage: cli_gmsh_meshes_test.sh TENTS_BINARY GMSH_BINARY GEO_DIR
set -u
tents=$1
gmsh=$2
geo=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}
pass() { passes=$((passes + 1)); }

# Gmsh reads and may write option files in $HOME: keep it inside the work folder.
mesh() {  # GEO DIMENSION FORMAT OUT
  HOME=$work "$gmsh" "-$2" -format "$3" "$1" -o "$4" >"$4.log" 2>&1
}

# The .msh read independently: "simplices vertices measure acute" of the top dimension.
msh_facts() {  # MSH
  /usr/bin/python3 - "$1" <<'PY'
import sys
from fractions import Fraction
from itertools import combinations
from math import factorial

lines = open(sys.argv[1]).read().split("\n")
pos = 0
def line():
    global pos
    pos += 1
    return lines[pos - 1].split()

nodes, elements = {}, []  # tag -> point; (dimension, node tags)
dim_of_type = {1: 1, 2: 2, 4: 3, 15: 0}
version = None
while pos < len(lines):
    head = line()
    if head == ["$MeshFormat"]:
        version = line()[0]
    elif head == ["$Nodes"]:
        if version.startswith("4"):
            blocks = int(line()[0])
            for _ in range(blocks):
                count = int(line()[3])
                tags = [int(line()[0]) for _ in range(count)]
                for tag in tags:
                    nodes[tag] = [Fraction(float(x)) for x in line()[:3]]
        else:
            for _ in range(int(line()[0])):
                parts = line()
                nodes[int(parts[0])] = [Fraction(float(x)) for x in parts[1:4]]
    elif head == ["$Elements"]:
        if version.startswith("4"):
            for _ in range(int(line()[0])):
                _, _, kind, count = map(int, line())
                for _ in range(count):
                    elements.append((dim_of_type[kind], [int(t) for t in line()[1:]]))
        else:
            for _ in range(int(line()[0])):
                parts = [int(t) for t in line()]
                elements.append((dim_of_type[parts[1]], parts[3 + parts[2]:]))

top = max(d for d, _ in elements)
simplices = [[nodes[t][:top] for t in tags] for d, tags in elements if d == top]
used = {t for d, tags in elements if d == top for t in tags}

def det(m):
    if len(m) == 1:
        return m[0][0]
    return sum((-1) ** j * m[0][j] * det([row[:j] + row[j + 1:] for row in m[1:]])
               for j in range(len(m)))

def adjugate(m):  # adj(m)[j][i] = cofactor(i, j)
    n = len(m)
    return [[(-1) ** (i + j) * det([row[:j] + row[j + 1:] for k, row in enumerate(m) if k != i])
             for i in range(n)] for j in range(n)]

measure, acute = Fraction(0), True
for p in simplices:
    edges = [[a - b for a, b in zip(q, p[0])] for q in p[1:]]
    d = det(edges)
    measure += abs(d) / factorial(top)
    # Gradients of the barycentric coordinates, up to the factor 1/det: the columns of the
    # adjugate, and minus their sum for vertex 0. The dihedral angle between the facets
    # opposite i and j is acute exactly when the two gradients make an obtuse angle.
    adj = adjugate(edges)
    grads = [[-sum(adj[r][c] for c in range(top)) for r in range(top)]]
    grads += [[adj[r][c] for r in range(top)] for c in range(top)]
    if d == 0 or any(sum(a * b for a, b in zip(g, h)) >= 0 for g, h in combinations(grads, 2)):
        acute = False
print(len(simplices), len(used), measure, "acute" if acute else "non-acute")
PY
}

# NAME DIMENSION UNTIL SLOPE EXACT_MEASURE ("-" when the boundary is curved)
check() {
  local name=$1 dim=$2 until=$3 slope=$4 exact=$5
  local msh=$work/$name.msh out=$work/$name.stm report=$work/$name.json
  if ! mesh "$geo/$name.geo" "$dim" msh41 "$msh"; then
    fail "$name: gmsh failed: $(tail -3 "$msh.log")"
    return
  fi
  local facts
  if ! facts=$(msh_facts "$msh"); then
    fail "$name: cannot read Gmsh's output independently"
    return
  fi
  local code=0
  "$tents" pitch "$msh" --until "$until" --slope "$slope" -o "$out" --certify \
    --report "$report" --quiet 2>"$work/err" || code=$?
  if [ "$code" -ne 0 ]; then
    fail "$name: pitch --certify exit $code: $(head -3 "$work/err")"
    return
  fi
  local simplices vertices measure acute
  read -r simplices vertices measure acute <<<"$facts"
  if /usr/bin/python3 - "$report" "$until" "$exact" "$simplices" "$vertices" "$measure" "$acute" <<'PY'; then
import json, sys
from fractions import Fraction
r = json.load(open(sys.argv[1]))
until, exact = Fraction(sys.argv[2]), sys.argv[3]
simplices, vertices, measure, acute = int(sys.argv[4]), int(sys.argv[5]), Fraction(sys.argv[6]), sys.argv[7]
assert r["certified"] is True, r
assert Fraction(r["until"]) == until, r["until"]
assert r["mode"] == ("paper" if acute == "acute" else "box"), (r["mode"], acute)
assert r["space_simplices"] == simplices, (r["space_simplices"], simplices)
assert r["space_vertices"] == vertices, (r["space_vertices"], vertices)
assert Fraction(r["space_measure"]) == measure, (r["space_measure"], measure)
if exact != "-":
    assert measure == Fraction(exact), (measure, exact)
assert Fraction(r["certificate"]["total_volume"]) == measure * until, r["certificate"]
assert r["certificate"]["k"] == r["k"] and r["certificate"]["levels"] == r["levels"], r
PY
    pass
  else
    fail "$name: the report disagrees (mesh: $facts)"
  fi

  # The output alone covers the Gmsh mesh x [0, T] exactly once. Gmsh prints 16 significant
  # digits, which need not spell a double; pitch used their nearest doubles.
  code=0
  "$tents" certify "$out" --domain "$msh" --t0 0 --t1 "$until" --numbers double --quiet \
    --report "$work/$name.certify.json" 2>"$work/err" || code=$?
  if [ "$code" -eq 0 ] && /usr/bin/python3 - "$work/$name.certify.json" <<'PY'; then
import json, sys
c = json.load(open(sys.argv[1]))
assert c["certified"] is True and c["coverage"] == "domain" and c["coverage_ok"] is True, c
assert c["volume_ok"] is True and c["open_boundary_faces"] == 0, c
PY
    pass
  else
    fail "$name: certify --domain exit $code: $(head -3 "$work/err")"
  fi

  # Version 2.2 of the same mesh: the same space mesh for tents (a short slab is enough to
  # say so) and for the independent reading.
  if ! mesh "$geo/$name.geo" "$dim" msh22 "$work/$name.22.msh"; then
    fail "$name: gmsh (msh22) failed: $(tail -3 "$work/$name.22.msh.log")"
    return
  fi
  code=0
  "$tents" pitch "$work/$name.22.msh" --until 1/32 --slope "$slope" -o "$work/$name.22.stm" \
    --report "$work/$name.22.json" --quiet 2>"$work/err" || code=$?
  local facts22
  facts22=$(msh_facts "$work/$name.22.msh")
  if [ "$code" -eq 0 ] && [ "$facts22" = "$facts" ] &&
     /usr/bin/python3 - "$report" "$work/$name.22.json" <<'PY'; then
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
keys = ("space_vertices", "space_simplices", "space_measure", "mode")
assert all(a[k] == b[k] for k in keys), [(k, a[k], b[k]) for k in keys if a[k] != b[k]]
PY
    pass
  else
    fail "$name: the msh22 version differs or fails (exit $code, mesh $facts22): $(head -3 "$work/err")"
  fi
}

check square_with_holes 2 0.5 1 7/8
check l_shape_graded 2 0.5 1 3
check cube 3 0.125 1 1
check ball 3 0.125 1 -
check box_with_hole 3 0.125 1 -

echo "cli-gmsh-meshes: $passes passed, $failures failed"
[ "$failures" -eq 0 ] && [ "$passes" -gt 0 ]
