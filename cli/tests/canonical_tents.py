#!/usr/bin/env python3
"""Prints a `tents pitch --tents` file in a canonical form: one line per tent, sorted, with
tent ids (which follow the order of pitching) replaced by what identifies a tent whatever
the order (its base and bottom time), so that two runs that pitch the same tents in
another order print the same text.
Usage: canonical_tents.py TENTS_FILE"""
import sys


def main(path):
    tents = []
    for line in open(path):
        w = line.split()
        assert w[0] == "tent", line
        f = {"id": w[1], "base": w[3], "bottom": w[5], "top": w[7], "level": w[9]}
        e = w.index("elements")
        d = w.index("depends")
        f["elements"] = w[e + 1:d]
        f["depends"] = w[d + 1:]
        tents.append(f)
    key = {t["id"]: (t["base"], t["bottom"]) for t in tents}
    out = []
    for t in tents:
        deps = sorted("%s@%s" % key[x] for x in t["depends"])
        out.append("base %s bottom %s top %s level %s elements %s depends %s" %
                   (t["base"], t["bottom"], t["top"], t["level"], " ".join(t["elements"]),
                    " ".join(deps)))
    out.sort()
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
