#!/usr/bin/env python3
"""Where things are in an exported SVG, for the edit end-to-end script.

    edit_points.py FILE ID...   for each id: "ID x y angle" — the root-space image of the node's
                                own origin and the angle (degrees) of its x axis, through every
                                transform from the node up to the root.
"""
import math
import re
import sys
import xml.etree.ElementTree as ET


def parse_transform(text):
    m = [1.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    for name, args in re.findall(r"(\w+)\s*\(([^)]*)\)", text or ""):
        a = [float(v) for v in re.split(r"[\s,]+", args.strip()) if v]
        if name == "matrix":
            t = a
        elif name == "translate":
            t = [1, 0, 0, 1, a[0], a[1] if len(a) > 1 else 0]
        elif name == "scale":
            t = [a[0], 0, 0, a[1] if len(a) > 1 else a[0], 0, 0]
        elif name == "rotate":
            r = math.radians(a[0])
            c, s = math.cos(r), math.sin(r)
            t = [c, s, -s, c, 0, 0]
            if len(a) == 3:
                cx, cy = a[1], a[2]
                t[4] = cx - c * cx + s * cy
                t[5] = cy - s * cx - c * cy
        else:
            raise ValueError("transform " + name)
        m = compose(m, t)
    return m


def compose(outer, inner):
    """outer · inner as SVG matrices (inner applied first)."""
    a, b, c, d, e, f = outer
    A, B, C, D, E, F = inner
    return [a * A + c * B, b * A + d * B, a * C + c * D, b * C + d * D, a * E + c * F + e, b * E + d * F + f]


def main():
    root = ET.parse(sys.argv[1]).getroot()
    parent = {c: p for p in root.iter() for c in p}
    by_id = {e.get("id"): e for e in root.iter() if e.get("id")}
    for wanted in sys.argv[2:]:
        node = by_id[wanted]
        m = [1, 0, 0, 1, 0, 0]
        while node is not None and node is not root:
            m = compose(parse_transform(node.get("transform")), m)
            node = parent.get(node)
        print(wanted, "%.4f %.4f %.4f" % (m[4], m[5], math.degrees(math.atan2(m[1], m[0]))))


main()
