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
# Real drawings (Debian's openclipart-svg): a playing card, whose columns of hearts are the
# rows a designer placed (its border, shadow copies and glyphs make none), and a wreath, whose
# sprigs of leaves and berries are one ring.
clipart=/usr/share/openclipart/svg
for pair in card:recreation/games/cards/bordered/bordered_h_6.svg wreath:decorations/wreath_of_evergreen_with_red_berries_01.svg; do
  name=${pair%%:*} file=$clipart/${pair#*:}
  [ -f "$file" ] || continue
  "$V" detect "$file" > "$tmp/$name.svg"
  # Cut to the drawing (the wreath's page is mostly blank), the same box before and after.
  rsvg-convert -b white -w 800 -o "$tmp/after.png" "$tmp/$name.svg"
  box=$(convert "$tmp/after.png" -trim -format '%wx%h%O' info:)
  rsvg-convert -b white -w 800 "$file" | convert - -crop "$box" +repage -resize 400x -bordercolor white -border 8 "$here/${name}_before.png"
  convert "$tmp/after.png" -crop "$box" +repage -resize 400x -bordercolor white -border 8 "$here/${name}_after.png"
done
rm -rf "$tmp"
