#!/usr/bin/python3
"""Helpers for tests/sweep_openclipart.sh.

  sweep_check.py sample N SEED LISTFILE     print a fixed random sample of N of the files listed in
                                            LISTFILE, one a line (sorted first)
  sweep_check.py hide-overlay IN OUT        copy IN with vecsym's overlay layer hidden (display:none)
  sweep_check.py roundtrip LISTFILE         each line "ORIGINAL<TAB>CLEARED": print the originals whose
                                            canonical form differs (C14N 2.0, whitespace-only text
                                            stripped, namespace declarations dropped)
"""
import random
import re
import sys
import xml.etree.ElementTree as ET


def canonical(path):
    # C14N 2.0 through the standard library; strip_text drops whitespace between elements.
    text = ET.canonicalize(from_file=path, strip_text=True)
    # Namespace declarations do not count (docs/design "SVG written back — invariants"):
    # drop them, prefixes stay as written.
    return re.sub(r'\sxmlns(:[\w.-]+)?="[^"]*"', "", text)


def roundtrip(listfile):
    bad = 0
    with open(listfile, encoding="utf-8") as f:
        for line in f:
            original, cleared = line.rstrip("\n").split("\t")
            try:
                a = canonical(original)
            except Exception:  # noqa: BLE001 - input that the standard parser cannot read: not ours
                continue
            try:
                b = canonical(cleared)
            except Exception as e:  # noqa: BLE001
                print(f"{original}\tunparsable cleared output: {e}")
                bad += 1
                continue
            if a != b:
                at = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
                print(f"{original}\tdiffers at {at}: {a[max(0, at - 40):at + 40]!r} vs {b[max(0, at - 40):at + 40]!r}")
                bad += 1
    return 1 if bad else 0


def hide_overlay(src, dst):
    data = open(src, "rb").read()
    m = re.search(rb'<([\w:]+)\s[^>]*vecsym:role="overlay"[^>]*>', data)
    if m:
        tag = m.group(0)
        if re.search(rb'\sstyle="', tag):
            new = re.sub(rb'(\sstyle="[^"]*)"', rb'\1;display:none"', tag, count=1)
        else:
            new = tag[:-1].rstrip(b"/") + b' style="display:none"' + (b"/>" if tag.endswith(b"/>") else b">")
        data = data[:m.start()] + new + data[m.end():]
    open(dst, "wb").write(data)
    return 0


def main(argv):
    if argv[0] == "sample":
        # The list comes from a file, not the command line: xargs would split 7,000 names into
        # several invocations, each printing its own sample.
        with open(argv[3], encoding="utf-8") as f:
            files = sorted(line.rstrip("\n") for line in f if line.strip())
        n, seed = int(argv[1]), int(argv[2])
        for f in random.Random(seed).sample(files, min(n, len(files))):
            print(f)
        return 0
    if argv[0] == "hide-overlay":
        return hide_overlay(argv[1], argv[2])
    if argv[0] == "roundtrip":
        return roundtrip(argv[1])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
