#!/usr/bin/env python3
"""Class recall and motif precision on real drawings with known structure (tests/data/real).

    python3 tests/real_drawings.py BUILD/vecsym [--min-recall 0.9] [--min-precision 0.8]

For every drawing of truth.json it runs `vecsym detect --format=json` and matches each reported
element to the true instances (node sets, Jaccard >= 0.5; see tests/data/real/README.md).
- A true class is recalled when one reported class holds matches of at least 80% of its instances.
- A reported element is a true motif when it matches an instance of any true class.
It prints one line per drawing and the totals, and exits 1 when class recall or motif precision
over all drawings is under its bound. Drawings whose package is not installed are skipped.
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOTS = {"": "/usr/share/openclipart/svg", "inkscape:": "/usr/share/inkscape/examples"}
RECALLED_SHARE = 0.8
JACCARD = 0.5


def resolve(name):
    if name.startswith("inkscape:"):
        return os.path.join(ROOTS["inkscape:"], name[len("inkscape:"):])
    return os.path.join(ROOTS[""], name)


def parse_instance(items):
    """{node: None (whole node) or set of subpaths}"""
    out = {}
    for item in items:
        node, _, subs = item.partition(":")
        out[node] = None if not subs else {int(s) for s in subs.split(",")}
    return out


def jaccard(element_sources, instance):
    """element_sources: {node: set of subpaths}; instance: parse_instance()."""
    a, b = set(), set()
    for node, subs in instance.items():
        if subs is None:
            b.add((node, None))
        else:
            b.update((node, s) for s in subs)
    for node, subs in element_sources.items():
        if node in instance and instance[node] is not None:
            a.update((node, s) for s in subs)
        else:
            a.add((node, None))
    union = len(a | b)
    return len(a & b) / union if union else 0.0


def evaluate(vecsym, drawing):
    path = resolve(drawing["file"])
    run = subprocess.run([vecsym, "detect", "--format=json", path], capture_output=True, text=True, timeout=600)
    if run.returncode != 0 or run.stderr:
        raise RuntimeError(f"{drawing['file']}: vecsym failed: {run.stderr.strip()}")
    report = json.loads(run.stdout)
    classes = {c["id"]: c for c in report.get("classes", [])}
    elements = report.get("elements", [])
    truth = [[parse_instance(i) for i in c["instances"]] for c in drawing["classes"]]
    sources = {e["id"]: {s["node"]: set(s.get("subpaths", [])) for s in e.get("sources", [])} for e in elements}
    # matched[e] = set of (true class, instance) pairs element e matches
    matched = {e["id"]: {(ci, ii) for ci, cls in enumerate(truth) for ii, inst in enumerate(cls)
                         if jaccard(sources[e["id"]], inst) >= JACCARD} for e in elements}
    recalled = []
    for ci, cls in enumerate(truth):
        best = 0
        for c in classes.values():
            hit = {ii for e in c["elements"] for (cj, ii) in matched.get(e, ()) if cj == ci}
            best = max(best, len(hit))
        recalled.append(best >= RECALLED_SHARE * len(cls))
    true_motifs = sum(1 for e in elements if matched[e["id"]])
    return recalled, true_motifs, len(elements)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vecsym")
    ap.add_argument("--truth", default=os.path.join(HERE, "data", "real", "truth.json"))
    ap.add_argument("--min-recall", type=float, default=0.9)
    ap.add_argument("--min-precision", type=float, default=0.8)
    args = ap.parse_args()
    drawings = json.load(open(args.truth))["drawings"]
    total_classes = total_recalled = total_true = total_reported = 0
    for d in drawings:
        if not os.path.exists(resolve(d["file"])):
            print(f"skip {d['file']}: not installed")
            continue
        recalled, true_motifs, reported = evaluate(args.vecsym, d)
        missed = [c["name"] for c, r in zip(d["classes"], recalled) if not r]
        total_classes += len(recalled)
        total_recalled += sum(recalled)
        total_true += true_motifs
        total_reported += reported
        print(f"{d['file']}: classes {sum(recalled)}/{len(recalled)}, true motifs {true_motifs}/{reported} elements"
              + (f"; missed: {', '.join(missed)}" if missed else ""))
    if total_classes == 0:
        print("no drawing installed: nothing measured")
        return 0
    recall = total_recalled / total_classes
    precision = total_true / total_reported if total_reported else 1.0
    print(f"class recall {total_recalled}/{total_classes} = {recall:.3f} (bound {args.min_recall}); "
          f"true motifs {total_true}/{total_reported} = {precision:.3f} (bound {args.min_precision})")
    return 0 if recall >= args.min_recall and precision >= args.min_precision else 1


if __name__ == "__main__":
    sys.exit(main())
