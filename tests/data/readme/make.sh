#!/usr/bin/env bash
# Regenerates the README's pictures (tests/data/readme/*.png): Detect on the bundled rosette
# example, Edit and Brush on the leaves example: bash tests/data/readme/make.sh BUILD/vecsym
set -euo pipefail
V=$1
here=$(cd "$(dirname "$0")" && pwd)
src=$here/../../..
tmp=$(mktemp -d)
facts="python3 $src/tests/e2e/svg_facts.py"
# Detect: the drawing, and the drawing with the overlay (rosette x12, star D7, the hearts' frieze).
rsvg-convert -b white -w 700 -o "$here/detect_before.png" "$src/tests/data/examples/rosette.svg"
"$V" detect "$src/tests/data/examples/rosette.svg" > "$tmp/rosette.svg"
rsvg-convert -b white -w 700 -o "$here/detect_after.png" "$tmp/rosette.svg"
# Edit: the wreath and the row of drops, spacing × 0.8 and scale 1.08 per step from leaf1 / drop1.
"$V" detect "$src/tests/data/examples/leaves.svg" > "$tmp/detected.svg"
"$V" edit --id=leaf1 --id=drop1 --spacing=0.8 --scale=1.08 "$tmp/detected.svg" > "$tmp/edited.svg"
# Brush: leaf1's arrangement rule along a drawn stroke.
sed 's#</svg>#  <path id="stroke" style="fill:none;stroke:\#999;stroke-width:2" d="M 440 560 C 520 420 640 640 780 470"/>\n</svg>#' \
  "$src/tests/data/examples/leaves.svg" > "$tmp/stroke.svg"
"$V" detect "$tmp/stroke.svg" > "$tmp/stroke_detected.svg"
"$V" brush --id=leaf1 --id=stroke "$tmp/stroke_detected.svg" > "$tmp/brushed.svg"
for pair in detected:edit_before edited:edit_after stroke_detected:brush_before brushed:brush_after; do
  $facts --hide-overlay "$tmp/${pair%%:*}.svg" "$tmp/hidden.svg"
  rsvg-convert -b white -w 800 -o "$here/${pair#*:}.png" "$tmp/hidden.svg"
done
# Real drawings (Debian's openclipart-svg): a playing card, whose hearts are the only repeats a
# designer placed; its border, shadow copies and glyphs make no arrangement.
card=/usr/share/openclipart/svg/recreation/games/cards/bordered/bordered_h_6.svg
if [ -f "$card" ]; then
  rsvg-convert -b white -w 400 -o "$here/card_before.png" "$card"
  "$V" detect "$card" > "$tmp/card.svg"
  rsvg-convert -b white -w 400 -o "$here/card_after.png" "$tmp/card.svg"
fi
rm -rf "$tmp"
