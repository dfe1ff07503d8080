#!/usr/bin/env python3
"""Facts about a (vecsym-tagged) SVG for the end-to-end scripts, one `key=value` per line.

    svg_facts.py FILE              facts: overlays, element/arrangement groups, labels, nesting, ids
    svg_facts.py --canonical FILE  canonical XML (C14N 2.0, whitespace between elements stripped,
                                   comments kept, unused namespace declarations dropped), without
                                   Inkscape's per-session state (sodipodi:namedview, sodipodi:docname)
    svg_facts.py --hide-overlay IN OUT   copy IN with the overlay layer set to display:none
"""
import sys
import xml.etree.ElementTree as ET

VECSYM = "urn:vecsym:1"
INKSCAPE = "http://www.inkscape.org/namespaces/inkscape"
SODIPODI = "http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"


def q(ns, name):
    return "{%s}%s" % (ns, name)


def facts(path):
    root = ET.parse(path).getroot()
    parent = {c: p for p in root.iter() for c in p}
    role = lambda e: e.get(q(VECSYM, "role"))
    overlays = [e for e in root.iter() if role(e) == "overlay"]
    elements = [e for e in root.iter() if role(e) == "element"]
    arrangements = [e for e in root.iter() if role(e) == "arrangement"]
    nested = 0
    for e in elements + arrangements:
        p = parent.get(e)
        while p is not None:
            if role(p) == role(e):
                nested += 1
            p = parent.get(p)
    ids = [e.get("id") for e in root.iter() if e.get("id")]
    vecsym_attrs = sum(1 for e in root.iter() for k in e.attrib if k.startswith("{" + VECSYM + "}"))
    in_overlay = {d for o in overlays for d in o.iter()}
    in_place = [e for e in root.iter()
                if role(e) is None and e not in in_overlay and e.get(q(VECSYM, "element"))]
    out = {
        "overlays": len(overlays),
        "overlay_last": int(bool(overlays) and list(root)[-1] is overlays[0]),
        "overlay_locked": int(bool(overlays) and overlays[0].get(q(SODIPODI, "insensitive")) == "true"),
        "overlay_layer": int(bool(overlays) and overlays[0].get(q(INKSCAPE, "groupmode")) == "layer"),
        "overlay_label": overlays[0].get(q(INKSCAPE, "label")) if overlays else "",
        "overlay_items": len(list(overlays[0])) if overlays else 0,
        "overlay_items_showing": sum(1 for i in overlays[0] if i.get(q(VECSYM, "shows"))) if overlays else 0,
        "element_groups": len(elements),
        "arrangement_groups": len(arrangements),
        "nested_same_role": nested,
        "tagged_in_place": len(in_place),
        "vecsym_attributes": vecsym_attrs,
        "ids_unique": int(len(ids) == len(set(ids))),
        "element_labels_ok": int(all((e.get(q(INKSCAPE, "label")) or "").startswith("Element e") for e in elements)),
        "arrangement_labels_ok": int(all("elements · spacing" in (e.get(q(INKSCAPE, "label")) or "") for e in arrangements)),
    }
    for k, v in out.items():
        print("%s=%s" % (k, v))
    for e in elements:
        print("element_member=" + " ".join(c.get("id") or "?" for c in e))


def canonical(path):
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    tree = ET.parse(path, parser)
    root = tree.getroot()
    root.attrib.pop(q(SODIPODI, "docname"), None)
    for p in list(root.iter()):
        for c in list(p):
            if c.tag == q(SODIPODI, "namedview"):
                p.remove(c)
    data = ET.tostring(root, encoding="unicode")
    sys.stdout.write(ET.canonicalize(data, strip_text=True, with_comments=True))


def hide_overlay(src, dst):
    with open(src, "rb") as f:
        text = f.read().decode("utf-8")
    # The overlay element is written by vecsym as <g ... vecsym:role="overlay" ...>.
    marker = 'vecsym:role="overlay"'
    if marker not in text:
        sys.exit("no overlay in " + src)
    text = text.replace(marker, marker + ' style="display:none"', 1)
    with open(dst, "wb") as f:
        f.write(text.encode("utf-8"))


if __name__ == "__main__":
    if sys.argv[1] == "--canonical":
        canonical(sys.argv[2])
    elif sys.argv[1] == "--hide-overlay":
        hide_overlay(sys.argv[2], sys.argv[3])
    else:
        facts(sys.argv[1])
