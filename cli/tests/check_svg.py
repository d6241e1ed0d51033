#!/usr/bin/python3
"""Checks a picture of `tents render` (issue 16): a well-formed SVG whose root has a
viewBox, with axes (ticks and labels), a legend, a scale bar, and the expected number of
drawn elements.

Usage: check_svg.py FILE.svg [CONDITION...]
Each CONDITION is a Python expression over:
  count(group_id, tag)  the number of <tag> elements inside <g id="group_id">
  classes(name)         the number of elements with class="name"
  text()                all the text of the document, joined by blanks
  root                  the root element (xml.etree)
Exit 0 when the document is valid and every condition holds.
"""
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def main():
    path = sys.argv[1]
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        print(f"  {path}: not well-formed XML: {e}")
        return 1
    problems = []
    if root.tag != NS + "svg":
        problems.append(f"root is {root.tag}, not svg")
    view_box = root.get("viewBox", "").split()
    if len(view_box) != 4 or not all(float(v) >= 0 for v in view_box) or float(view_box[2]) <= 0:
        problems.append(f"bad viewBox {root.get('viewBox')!r}")
    groups = {g.get("id"): g for g in root.iter(NS + "g") if g.get("id")}

    def count(group_id, tag):
        group = groups.get(group_id)
        return 0 if group is None else sum(1 for _ in group.iter(NS + tag))

    def classes(name):
        return sum(1 for e in root.iter() if e.get("class") == name)

    def text():
        return " ".join(t.text or "" for t in root.iter(NS + "text"))

    for required in ("axes", "legend", "scale", "title", "caption"):
        if required not in groups:
            problems.append(f"no <g id={required!r}>")
    # Axes: two axis lines and ticks at least, each tick labelled.
    if count("axes", "line") < 6 or count("axes", "text") < 5:
        problems.append(f"axes: {count('axes', 'line')} lines, {count('axes', 'text')} labels")
    if count("legend", "text") < 2:
        problems.append("legend without entries")
    env = {"count": count, "classes": classes, "text": text, "root": root}
    for condition in sys.argv[2:]:
        try:
            ok = eval(condition, env)
        except Exception as e:  # a broken condition is a failure too
            ok = False
            condition += f" raised {e!r}"
        if not ok:
            problems.append("failed: " + condition)
    for p in problems:
        print(f"  {path}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
