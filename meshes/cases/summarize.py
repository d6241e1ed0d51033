#!/usr/bin/python3
"""The JSON summary of one paper case (docs/paper-cases.md), from the files the case wrote.

Usage: summarize.py CASE SPACE_MESH PITCH_REPORT CERTIFICATE SLAB.stm TENTS_FILE OUT.json

Everything the pitch and certify reports say is copied; the rest is measured here, exactly
(fractions of the doubles in the files):
- average_degree: 2 E / V of the space mesh (the paper's Lemma 4: at most 6 in 2D).
- faces_at_cone: of the tents' outer faces (e, p') (p' the apex, e a facet of the base's
  star opposite the base), the share that is causal with p' where it is and NOT causal with
  p' one double higher: the face follows the cone to the last bit. Tents capped at T are
  left out (the cap, not the cone, held them down). faces_exactly_on_cone: the share whose
  gradient has |g| = s exactly at one of its vertices (rational equality).
- interior_faces_at_cone: the same faces counted once each, over all interior faces of the
  slab (vertical and diagonal faces included): the paper's "faces that exactly follow the
  cone constraint".
- grading: per space vertex v, h_v = its shortest incident edge and n_v = its tents;
  height_size_exponent is the least-squares slope of log(T / n_v) (the mean tent height at
  v) against log(h_v): 1 when tent heights follow element size, 0 for a layer method.
  layer_equivalent_tents = V x max n_v: the tents if every vertex advanced like the finest.
- lower_bound_tents (1D): sum over v of T / (2 min_q min(s_v, s_q) |x_v - x_q|), the most a
  tent at v can rise is twice the slope times its shortest edge.
"""

import json
import math
import sys
from fractions import Fraction


def number(s):
    if "/" in s:
        return Fraction(s)
    if s.startswith(("0x", "-0x", "+0x", "0X", "-0X")):
        return float.fromhex(s)
    return float(s)


def read_sm(path):
    lines = [l.split("#")[0].split() for l in open(path)]
    lines = [l for l in lines if l]
    pos = 0
    dim, points, simplices = None, [], []
    while pos < len(lines):
        head = lines[pos]
        pos += 1
        if head[0] == "dimension":
            dim = int(head[1])
        elif head[0] == "vertices":
            for _ in range(int(head[1])):
                points.append([number(x) for x in lines[pos]])
                pos += 1
        elif head[0] == "simplices":
            for _ in range(int(head[1])):
                simplices.append([int(x) for x in lines[pos]])
                pos += 1
    return dim, points, simplices


def read_msh(path):
    lines = [l.split() for l in open(path)]
    pos, nodes, elements = 0, {}, []
    dim_of_type = {1: 1, 2: 2, 4: 3}
    while pos < len(lines):
        head = lines[pos]
        pos += 1
        if head == ["$Nodes"]:
            blocks = int(lines[pos][0])
            pos += 1
            for _ in range(blocks):
                count = int(lines[pos][3])
                pos += 1
                tags = [int(lines[pos + k][0]) for k in range(count)]
                pos += count
                for tag in tags:
                    nodes[tag] = [float(x) for x in lines[pos]]
                    pos += 1
        elif head == ["$Elements"]:
            blocks = int(lines[pos][0])
            pos += 1
            for _ in range(blocks):
                _, _, kind, count = map(int, lines[pos])
                pos += 1
                for _ in range(count):
                    if kind in dim_of_type:
                        elements.append((dim_of_type[kind], [int(t) for t in lines[pos][1:]]))
                    pos += 1
    top = max(d for d, _ in elements)
    used = sorted({t for d, tags in elements if d == top for t in tags})
    index = {t: k for k, t in enumerate(used)}
    points = [nodes[t][:top] for t in used]
    simplices = [[index[t] for t in tags] for d, tags in elements if d == top]
    return top, points, simplices


def read_stm(path):
    lines = [l.split() for l in open(path)]
    pos = 0
    dim, points, simplices, slopes, tents = None, [], [], [], []
    while pos < len(lines):
        head = lines[pos]
        pos += 1
        if not head:
            continue
        if head[0] == "dimension":
            dim = int(head[1])
        elif head[0] in ("vertices", "simplices", "slopes", "tents"):
            rows = lines[pos:pos + int(head[1])]
            pos += int(head[1])
            if head[0] == "vertices":
                points = [[number(x) for x in r] for r in rows]
            elif head[0] == "simplices":
                simplices = [[int(x) for x in r] for r in rows]
            elif head[0] == "slopes":
                slopes = [Fraction(number(r[0])) for r in rows]
            else:
                tents = [int(r[0]) for r in rows]
    return dim, points, simplices, slopes, tents


def read_tents(path):
    out = []
    for line in open(path):
        w = line.split()
        if not w or w[0] != "tent":
            continue
        out.append({"id": int(w[1]), "base": int(w[3]), "bottom": Fraction(w[5]),
                    "top": Fraction(w[7])})
    return out


def gradient_terms(face):
    """(N, M) with |g|^2 = N / M, integers, for a face whose coordinates are Fractions of
    doubles (power-of-two denominators: scaled to integers, the gradient does not change),
    or None when its space projection is degenerate."""
    scale = max(c.denominator for p in face for c in p)
    rows = [[c.numerator * (scale // c.denominator) for c in p] for p in face]
    n = len(face) - 1
    d = [[rows[i][k] - rows[0][k] for k in range(n)] for i in range(1, n + 1)]
    b = [rows[i][n] - rows[0][n] for i in range(1, n + 1)]
    if n == 1:
        return (b[0] * b[0], d[0][0] * d[0][0]) if d[0][0] else None
    if n == 2:
        det = d[0][0] * d[1][1] - d[0][1] * d[1][0]
        if det == 0:
            return None
        g0 = b[0] * d[1][1] - b[1] * d[0][1]
        g1 = d[0][0] * b[1] - d[1][0] * b[0]
        return (g0 * g0 + g1 * g1, det * det)
    raise ValueError("faces_at_cone is measured for n = 1, 2 only")


def gradient_norm2(face):
    """|g|^2 of the affine time function on the face (rows (x..., t) as Fractions), or None
    when its space projection is degenerate."""
    n = len(face) - 1
    d = [[face[i][k] - face[0][k] for k in range(n)] for i in range(1, n + 1)]
    b = [face[i][n] - face[0][n] for i in range(1, n + 1)]
    if n == 1:
        if d[0][0] == 0:
            return None
        return (b[0] / d[0][0]) ** 2
    if n == 2:
        det = d[0][0] * d[1][1] - d[0][1] * d[1][0]
        if det == 0:
            return None
        g0 = (b[0] * d[1][1] - b[1] * d[0][1]) / det
        g1 = (d[0][0] * b[1] - d[1][0] * b[0]) / det
        return g0 * g0 + g1 * g1
    raise ValueError("faces_at_cone is measured for n = 1, 2 only")


def main():
    case, space, pitch_path, cert_path, stm_path, tents_path, out_path = sys.argv[1:8]
    pitch = json.load(open(pitch_path))
    cert = json.load(open(cert_path))
    dim, spoints, ssimplices = (read_msh if space.endswith(".msh") else read_sm)(space)
    edges = set()
    for s in ssimplices:
        for i in range(len(s)):
            for j in range(i + 1, len(s)):
                edges.add((min(s[i], s[j]), max(s[i], s[j])))
    nv = len({v for s in ssimplices for v in s})
    until = Fraction(pitch["until"])

    sdim, points, simplices, slopes, simplex_tent = read_stm(stm_path)
    tents = read_tents(tents_path)
    exact = [[Fraction(c) for c in p] for p in points]
    by_tent = {}
    for k, t in enumerate(simplex_tent):
        by_tent.setdefault(t, []).append(k)

    def near_cone(face_pts, face_ids):
        # A double screen: far from every vertex's cone (relative 1e-6), the exact answers
        # below are known (causal, not at the cone, still causal one double up).
        try:
            g2 = float(gradient_norm2([[float(c) for c in p] for p in face_pts]))
        except (TypeError, ZeroDivisionError):
            return True
        return any(g2 > float(slopes[v]) ** 2 * (1 - 1e-6) for v in face_ids)

    def causal(face_pts, face_ids):
        terms = gradient_terms(face_pts)
        if terms is None:
            return False, False
        num, den = terms
        cmp = [num * slopes[v].denominator ** 2 - slopes[v].numerator ** 2 * den for v in face_ids]
        return all(c <= 0 for c in cmp), any(c == 0 for c in cmp)

    outer, tight, on_cone, tight_faces = 0, 0, 0, set()
    n_at = {}
    single = {"first": 0, "capped": 0, "other": 0}  # two-simplex tents not split, by where
    counts = {}
    for line in open(tents_path):
        w = line.split()
        if w and w[0] == "tent":
            counts[int(w[1])] = int(w[w.index("simplices") + 2])
    for tent in tents:
        n_at[tent["base"]] = n_at.get(tent["base"], 0) + 1
        if sdim == 1 and counts.get(tent["id"]) == 2 and pitch.get("split_tents", 0) > 0:
            pair = [simplices[k] for k in by_tent.get(tent["id"], [])]
            base_x = exact[tent["base"]][0]
            if any(sum(1 for v in q if exact[v][0] == base_x) == 2 for q in pair):
                # a triangle on the vertical edge: not split
                where = ("first" if tent["bottom"] == exact[0][1] and tent["bottom"] == 0
                         else "capped" if tent["top"] == until else "other")
                single[where] += 1
        if tent["top"] == until:
            continue
        ids = {v for k in by_tent.get(tent["id"], []) for v in simplices[k]}
        base_x = exact[tent["base"]][:sdim]
        apex = [v for v in ids if exact[v][:sdim] == base_x and exact[v][sdim] == tent["top"]]
        bottom = [v for v in ids if exact[v][:sdim] == base_x and exact[v][sdim] == tent["bottom"]]
        if len(apex) != 1:
            continue
        a = apex[0]
        raised = Fraction(math.nextafter(points[a][sdim], math.inf))
        for k in by_tent[tent["id"]]:
            s = simplices[k]
            if a not in s:
                continue
            for drop in s:
                face = [v for v in s if v != drop]
                if a not in face or (bottom and bottom[0] in face):
                    continue
                pts = [exact[v] for v in face]
                up = [p if v != a else p[:sdim] + [raised] for v, p in zip(face, pts)]
                if not near_cone(up, face):
                    outer += 1
                    continue
                ok, on = causal(pts, face)
                if not ok:
                    continue
                outer += 1
                on_cone += 1 if on else 0
                ok_up, _ = causal(up, face)
                if not ok_up:
                    tight += 1
                    tight_faces.add(tuple(sorted(face)))

    face_count = {}
    for s in simplices:
        for drop in range(len(s)):
            f = tuple(sorted(s[:drop] + s[drop + 1:]))
            face_count[f] = face_count.get(f, 0) + 1
    interior = sum(1 for c in face_count.values() if c == 2)

    # Grading: tent heights against element size, per space vertex.
    shortest = {}
    for (u, v) in edges:
        length = math.dist(spoints[u], spoints[v])
        for w in (u, v):
            shortest[w] = min(shortest.get(w, math.inf), length)
    xs, ys = [], []
    for v, n in n_at.items():
        if v in shortest and n > 0:
            xs.append(math.log(shortest[v]))
            ys.append(math.log(float(until) / n))
    slope = None
    if len(xs) > 2 and max(xs) - min(xs) > 1e-9:
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        sxx = sum((x - mx) ** 2 for x in xs)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    sizes = list(shortest.values())

    lower_bound = None
    if dim == 1:
        field = slopes[:len(spoints)]
        lower_bound = 0.0
        for v in range(len(spoints)):
            rise = min(2 * float(min(field[v], field[q])) * abs(spoints[v][0] - spoints[q][0])
                       for (a, b) in edges if v in (a, b) for q in ((b,) if a == v else (a,)))
            lower_bound += float(until) / rise

    summary = {
        "case": case,
        "space_mesh": space,
        "dimension": dim,
        "space_vertices": nv,
        "space_simplices": len(ssimplices),
        "mode": pitch.get("mode"),
        "heuristic": pitch.get("heuristic"),
        "field": pitch.get("field"),
        "until": pitch["until"],
        "certified": bool(cert.get("certified")),
        "coverage": cert.get("coverage"),
        "coverage_ok": cert.get("coverage_ok"),
        "tents": pitch["tents"],
        "simplices": pitch["simplices"],
        "k": cert.get("k"),
        "largest_star": pitch.get("largest_star"),
        "levels": cert.get("levels"),
        "split_tents": pitch.get("split_tents", 0),
        "split_share": pitch.get("split_tents", 0) / pitch["tents"] if pitch["tents"] else 0,
        # 1D with --split: the tents left as two triangles on the vertical edge (a group of
        # 2), by where they are: first tents on the flat start, capped at T, elsewhere.
        "coupled_tents": single if pitch.get("split_tents", 0) > 0 else None,
        "single_group_share": (1 - sum(single.values()) / pitch["tents"])
        if sdim == 1 and pitch.get("split_tents", 0) > 0 else None,
        "tents_per_vertex_per_unit_time": pitch.get("tents_per_vertex_per_unit_time"),
        "average_degree": 2 * len(edges) / nv if dim == 2 else None,
        "faces_at_cone": tight / outer if outer else None,
        "faces_exactly_on_cone": on_cone / outer if outer else None,
        "interior_faces_at_cone": len(tight_faces) / interior if interior else None,
        "size_ratio": max(sizes) / min(sizes) if sizes else None,
        "height_size_exponent": slope,
        "tents_at_finest_vertex": max(n_at.values()) if n_at else None,
        "layer_equivalent_tents": nv * max(n_at.values()) if n_at else None,
        "lower_bound_tents": lower_bound,
        "wall_seconds": pitch.get("wall_seconds"),
    }
    with open(out_path, "w") as out:
        json.dump(summary, out, indent=2)
        out.write("\n")


if __name__ == "__main__":
    main()
