# End to end through real Inkscape 1.2: install into a private profile, run
# org.vecsym.detect on the whole document, on a selection, twice, then org.vecsym.clear;
# check groups, labels and overlay in the exported SVG.
source "$(dirname "$0")/lib.bash" "$@"
install_extension
IN="$SRC/tests/data/examples/leaves.svg"

# The whole document.
inkscape_actions "$IN" "$WORK/whole.svg" "org.vecsym.detect.noprefs"
$FACTS "$WORK/whole.svg" > "$WORK/whole.facts"
expect "$WORK/whole.svg" overlays -eq 1
expect "$WORK/whole.svg" overlay_last -eq 1
expect "$WORK/whole.svg" overlay_locked -eq 1
expect "$WORK/whole.svg" overlay_layer -eq 1
[ "$(fact "$WORK/whole.svg" overlay_label)" = "vecsym detections" ] || fail "overlay label"
expect "$WORK/whole.svg" overlay_items -ge 1
[ "$(fact "$WORK/whole.svg" overlay_items)" = "$(fact "$WORK/whole.svg" overlay_items_showing)" ] ||
  fail "an overlay item does not say what it shows"
expect "$WORK/whole.svg" element_groups -ge 3
expect "$WORK/whole.svg" element_labels_ok -eq 1
expect "$WORK/whole.svg" arrangement_groups -ge 1
expect "$WORK/whole.svg" arrangement_labels_ok -eq 1
expect "$WORK/whole.svg" nested_same_role -eq 0
expect "$WORK/whole.svg" ids_unique -eq 1

# Twice on one document: the second run replaces the first.
inkscape_actions "$IN" "$WORK/twice.svg" "org.vecsym.detect.noprefs;org.vecsym.detect.noprefs"
expect "$WORK/twice.svg" overlays -eq 1
expect "$WORK/twice.svg" nested_same_role -eq 0
[ "$(fact "$WORK/twice.svg" element_groups)" = "$(fact "$WORK/whole.svg" element_groups)" ] ||
  fail "second run changed the number of element groups"
# ...and on the exported, already tagged document.
inkscape_actions "$WORK/whole.svg" "$WORK/again.svg" "org.vecsym.detect.noprefs"
expect "$WORK/again.svg" overlays -eq 1
expect "$WORK/again.svg" nested_same_role -eq 0
[ "$(fact "$WORK/again.svg" element_groups)" = "$(fact "$WORK/whole.svg" element_groups)" ] ||
  fail "re-running on the tagged export changed the number of element groups"

# A selection: only the wreath's leaves (not the drops) are analysed and tagged.
SEL="select-by-id:leaf1,leaf2,leaf3,leaf4,leaf5,leaf6,leaf7,leaf8"
inkscape_actions "$IN" "$WORK/selection.svg" "${SEL};org.vecsym.detect.noprefs"
expect "$WORK/selection.svg" overlays -eq 1
expect "$WORK/selection.svg" element_groups -ge 3
if grep -q '^element_member=.*drop' <($FACTS "$WORK/selection.svg"); then
  fail "an unselected drop was tagged"
fi

# Clear: nothing of vecsym is left, and the document equals Inkscape's own export of the input.
inkscape_actions "$WORK/whole.svg" "$WORK/cleared.svg" "org.vecsym.clear.noprefs"
expect "$WORK/cleared.svg" overlays -eq 0
expect "$WORK/cleared.svg" element_groups -eq 0
expect "$WORK/cleared.svg" vecsym_attributes -eq 0
inkscape_actions "$IN" "$WORK/plain.svg" "select-clear"
$FACTS --canonical "$WORK/plain.svg" > "$WORK/plain.c14n"
$FACTS --canonical "$WORK/cleared.svg" > "$WORK/cleared.c14n"
cmp -s "$WORK/plain.c14n" "$WORK/cleared.c14n" || { diff <(tr '>' '\n' < "$WORK/plain.c14n") <(tr '>' '\n' < "$WORK/cleared.c14n") | head -20 >&2; fail "detect then clear through Inkscape differs from the input"; }
echo "inkscape_detect: ok"
