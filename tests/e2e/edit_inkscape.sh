# End to end through real Inkscape 1.2: install into a private profile, detect on the
# example drawing, then Edit Arrangement with parameters (spacing, slide) on a selected leaf of
# the wreath, export, and check where the leaves are in the exported SVG: the anchor stays, the
# gaps between neighbours follow the spacing, and each leaf keeps its angle to the ring.
source "$(dirname "$0")/lib.bash" "$@"
install_extension
IN="$SRC/tests/data/examples/leaves.svg"
POINTS="python3 $SRC/tests/e2e/edit_points.py"
LEAVES="leaf1 leaf2 leaf3 leaf4 leaf5 leaf6 leaf7 leaf8 leaf9 leaf10"

# Edit parameters live in the profile's preferences, as the dialog leaves them.
set_preferences() {  # set_preferences "name=value ..."
  local attrs=""
  for kv in $1; do attrs="$attrs org.vecsym.edit.${kv%%=*}=\"${kv#*=}\""; done
  cat > "$PROFILE/preferences.xml" <<XML
<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<inkscape xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" version="1">
  <group id="extensions"$attrs />
</inkscape>
XML
}

inkscape_actions "$IN" "$WORK/detected.svg" "org.vecsym.detect.noprefs"
expect "$WORK/detected.svg" arrangement_groups -ge 1

# Spacing 0.8 about leaf3 (angles about the wreath centre; the ring has 10 leaves, 36° apart).
set_preferences "spacing=0.8 slide=0 slide-unit=user scale=1"
inkscape_actions "$WORK/detected.svg" "$WORK/spaced.svg" "select-by-id:leaf3;org.vecsym.edit.noprefs"
$POINTS "$WORK/detected.svg" $LEAVES > "$WORK/before.txt"
$POINTS "$WORK/spaced.svg" $LEAVES > "$WORK/after.txt"
python3 - "$WORK/before.txt" "$WORK/after.txt" <<'PY' || fail "spacing edit: positions in the export"
import math, sys
def load(p):
    return {w[0]: tuple(map(float, w[1:])) for w in (l.split() for l in open(p))}
b, a = load(sys.argv[1]), load(sys.argv[2])
cx, cy = 250.0, 300.0
ang = lambda p: math.degrees(math.atan2(p[1] - cy, p[0] - cx))
wrap = lambda d: (d + 180) % 360 - 180
ok = True
if math.dist(a["leaf3"][:2], b["leaf3"][:2]) > 0.05: print("anchor moved", b["leaf3"], a["leaf3"]); ok = False
# Leaves 4..8 follow leaf3, leaves 2, 1, 10, 9 precede it: every gap in those chains is 0.8 × 36°.
order = ["leaf%d" % k for k in (9, 10, 1, 2, 3, 4, 5, 6, 7, 8)]
for u, v in zip(order, order[1:]):
    gap = wrap(ang(a[v]) - ang(a[u]))
    print(u, v, "gap %.3f" % gap)
    if abs(abs(gap) - 28.8) > 0.5: ok = False
for k in b:
    r0, r1 = math.dist(b[k][:2], (cx, cy)), math.dist(a[k][:2], (cx, cy))
    turn = wrap(a[k][2] - b[k][2]) - wrap(ang(a[k]) - ang(b[k]))
    if abs(r1 - r0) > 1.0 or abs(wrap(turn)) > 0.5: print(k, "radius", r0, r1, "turn", turn); ok = False
sys.exit(0 if ok else 1)
PY

# A second edit on the export: slide by half a gap; the stored positions carried over.
set_preferences "spacing=1 slide=0.5 slide-unit=spacing scale=1"
inkscape_actions "$WORK/spaced.svg" "$WORK/slid.svg" "select-by-id:leaf3;org.vecsym.edit.noprefs"
$POINTS "$WORK/slid.svg" $LEAVES > "$WORK/slid.txt"
python3 - "$WORK/after.txt" "$WORK/slid.txt" <<'PY' || fail "slide edit: positions in the export"
import math, sys
def load(p):
    return {w[0]: tuple(map(float, w[1:])) for w in (l.split() for l in open(p))}
b, a = load(sys.argv[1]), load(sys.argv[2])
ang = lambda p: math.degrees(math.atan2(p[1] - 300.0, p[0] - 250.0))
wrap = lambda d: (d + 180) % 360 - 180
moves = [wrap(ang(a[k]) - ang(b[k])) for k in b]
print("moves", ["%.2f" % m for m in moves])
sys.exit(0 if all(abs(abs(m) - 18.0) < 0.6 for m in moves) else 1)
PY

# Brush: leaf1's rule along a drawn stroke (default parameters: as many plain copies as fit).
sed 's#</svg>#  <path id="stroke" style="fill:none;stroke:\#999;stroke-width:2" d="M 440 560 C 520 420 640 640 780 470"/>\n</svg>#' \
  "$IN" > "$WORK/stroke.svg"
inkscape_actions "$WORK/stroke.svg" "$WORK/stroke_detected.svg" "org.vecsym.detect.noprefs"
inkscape_actions "$WORK/stroke_detected.svg" "$WORK/brushed.svg" "select-by-id:leaf1,stroke;org.vecsym.brush.noprefs"
python3 - "$WORK/brushed.svg" <<'PY' || fail "brush: copies in the export"
import math, re, sys
import xml.etree.ElementTree as ET
V = "{urn:vecsym:1}"
root = ET.parse(sys.argv[1]).getroot()
groups = {g.get(V + "arrangement"): g for g in root.iter() if g.get(V + "role") == "arrangement"}
ring = next(g for g in groups.values() if g.get(V + "kind") == "circular")
radius = float(re.search(r"A\s*([\d.]+)", ring.get(V + "path")).group(1))
brushed = [g for g in groups.values() if "brushed" in (g.get("{http://www.inkscape.org/namespaces/inkscape}label") or "")]
assert len(brushed) == 1, "one brushed arrangement"
s = [float(v) for v in brushed[0].get(V + "positions").split()]
copies = [e for e in brushed[0] if e.get(V + "role") == "element"]
gap = 2 * math.pi * radius / 10
print("copies", len(copies), "positions", s, "ring gap %.3f" % gap)
assert len(copies) == len(s) >= 3
assert all(abs((b - a) / gap - 1) < 0.005 for a, b in zip(s, s[1:]))
PY

# Clone: every leaf but the prototype, every drop but the prototype becomes a <use>.
inkscape_actions "$WORK/detected.svg" "$WORK/cloned.svg" "org.vecsym.clone.noprefs"
uses=$(grep -o '<use' "$WORK/cloned.svg" | wc -l)
[ "$uses" -eq 14 ] || fail "clone: $uses <use> elements, expected 14"
echo "edit_inkscape: ok"
