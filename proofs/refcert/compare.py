#!/usr/bin/python3
"""Differential check: `tents certify` against `tents-refcert` (the extracted Coq checker).

usage: compare.py TENTS REFCERT [--quiet] CASE...
A CASE is a .stm file, optionally followed by options for both certifiers after a '::'
separator, e.g.  mesh.stm::--slope::1/2::--k::4  (options split on '::').
A directory CASE stands for every .stm file under it (with no options); @FILE reads one CASE
per line from FILE.

Both must agree on the exit code (0 CERTIFIED, 1 not, 2 bad input) and, when they ran, on
the verdict and every decided figure of the JSON report (counts, k, groups, levels, the
exact volumes and slab) and on the order file (each simplex's group and level) when the
group graph is acyclic. Exit 0 when every case agrees, 1 otherwise (the differences listed).
"""
import json
import os
import signal
import subprocess
import sys
import tempfile

KEYS = [
    "certified", "vertices", "simplices", "welded_points", "zero_volume", "interior_faces",
    "boundary_faces", "nonconforming_faces", "causal_faces", "noncausal_faces",
    "largest_slope_ratio", "groups", "k", "max_group", "k_ok", "acyclic", "levels",
    "volume_ok", "coverage", "coverage_ok", "bottom_faces", "top_faces", "lateral_faces",
    "open_boundary_faces", "outside_domain", "cracked_faces", "winding_faces", "arithmetic",
]
EXACT = ["smallest_volume", "total_volume", "slab_height", "domain_volume", "t0", "t1"]
ACYCLIC_ONLY = ["largest_group"]


def run(program, mesh, options, tmp, tag):
    report = os.path.join(tmp, tag + ".json")
    order = os.path.join(tmp, tag + ".order")
    for path in (report, order):
        if os.path.exists(path):
            os.remove(path)
    command = [program] + ([] if tag == "ref" else ["certify"]) + [mesh] + options + [
        "--report", report, "--order", order, "-q"]
    try:
        result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                timeout=300)
    except subprocess.TimeoutExpired:
        return 124, None, None, "timeout"
    data = None
    if os.path.exists(report):
        with open(report) as f:
            data = json.load(f)
    lines = None
    if os.path.exists(order):
        with open(order) as f:
            lines = [line.split() for line in f if not line.startswith("#")]
    return result.returncode, data, lines, result.stderr.decode(errors="replace").strip()


def compare(tents, refcert, mesh, options, tmp):
    rc_c, c, order_c, err_c = run(tents, mesh, options, tmp, "cpp")
    rc_r, r, order_r, err_r = run(refcert, mesh, options, tmp, "ref")
    problems = []
    if rc_c != rc_r:
        problems.append("exit code: tents %d (%s), refcert %d (%s)" % (rc_c, err_c, rc_r, err_r))
        return problems
    if rc_c not in (0, 1):
        return problems
    if c is None or r is None:
        return ["a report is missing"]
    for key in KEYS:
        if c.get(key) != r.get(key):
            problems.append("%s: tents %r, refcert %r" % (key, c.get(key), r.get(key)))
    for key in EXACT:
        a = c.get(key) and c[key]["exact"]
        b = r.get(key) and r[key]["exact"]
        if a != b:
            problems.append("%s: tents %r, refcert %r" % (key, a, b))
    if c.get("acyclic") and r.get("acyclic"):
        for key in ACYCLIC_ONLY:
            if c.get(key) != r.get(key):
                problems.append("%s: tents %r, refcert %r" % (key, c.get(key), r.get(key)))
        if order_c != order_r:
            problems.append("order files differ")
    missing = set(c) ^ set(r)
    if missing:
        problems.append("JSON keys present in one report only: %s" % sorted(missing))
    return problems


def expand(arguments):
    for arg in arguments:
        if arg.startswith("@"):
            with open(arg[1:]) as f:
                for line in f:
                    if line.strip():
                        yield line.strip()
        else:
            yield arg


def cases(arguments):
    for arg in expand(arguments):
        parts = arg.split("::")
        if os.path.isdir(parts[0]):
            for root, _, files in os.walk(parts[0]):
                for name in sorted(files):
                    if name.endswith(".stm"):
                        yield os.path.join(root, name), parts[1:]
        else:
            yield parts[0], parts[1:]


def stop(signum, frame):
    raise KeyboardInterrupt


def main():
    tents, refcert = sys.argv[1], sys.argv[2]
    quiet = "--quiet" in sys.argv
    arguments = [a for a in sys.argv[3:] if a != "--quiet"]
    counts = {"total": 0, "agree": 0}
    signal.signal(signal.SIGTERM, stop)  # a stopped campaign still says how far it got
    with tempfile.TemporaryDirectory() as tmp:
        try:
            for mesh, options in cases(arguments):
                problems = compare(tents, refcert, mesh, options, tmp)
                counts["total"] += 1
                if problems:
                    print("DISAGREE %s %s" % (mesh, " ".join(options)), flush=True)
                    for p in problems:
                        print("    " + p, flush=True)
                    continue
                counts["agree"] += 1
                if not quiet:
                    print("agree    %s %s" % (mesh, " ".join(options)))
        except KeyboardInterrupt:
            print("interrupted")
    print("%d of %d cases agree" % (counts["agree"], counts["total"]))
    return 0 if counts["agree"] == counts["total"] else 1


if __name__ == "__main__":
    sys.exit(main())
