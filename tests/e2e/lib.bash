# Shared by the end-to-end scripts (sourced; not a test itself).
# Usage in a script:  source "$(dirname "$0")/lib.bash" "$@"
# Arguments: VECSYM_EXE SOURCE_DIR WORK_DIR
set -euo pipefail
VECSYM="$1"
SRC="$2"
WORK="$3"
rm -rf "$WORK"
mkdir -p "$WORK"
FACTS="python3 $SRC/tests/e2e/svg_facts.py"

fail() { echo "FAIL: $*" >&2; exit 1; }

# Install the extension (executable beside its .inx files) into a private Inkscape profile.
install_extension() {
  PROFILE="$WORK/profile"
  mkdir -p "$PROFILE/extensions/vecsym"
  cp "$VECSYM" "$PROFILE/extensions/vecsym/vecsym"
  cp "$SRC"/inx/*.inx "$PROFILE/extensions/vecsym/"
  export INKSCAPE_PROFILE_DIR="$PROFILE"
}

# inkscape_actions IN OUT ACTIONS… : run Inkscape with the GUI under Xvfb, never for more than
# 120 s, exporting the document to OUT as Inkscape SVG.
inkscape_actions() {
  local in="$1" out="$2" actions="$3"
  timeout 120 xvfb-run -a inkscape --with-gui --batch-process \
    --actions="${actions};export-filename:${out};export-do" "$in" >"$WORK/inkscape.log" 2>&1 ||
    { cat "$WORK/inkscape.log" >&2; fail "inkscape failed or timed out: $actions"; }
  [ -s "$out" ] || { cat "$WORK/inkscape.log" >&2; fail "inkscape wrote no $out"; }
}

# fact FILE KEY : the value of one svg_facts.py fact.
fact() { $FACTS "$1" | sed -n "s/^$2=//p" | head -1; }

expect() {  # expect FILE KEY OP VALUE   (OP: -eq -ge -gt …)
  local v
  v="$(fact "$1" "$2")"
  [ "$v" "$3" "$4" ] || fail "$1: $2=$v, expected $3 $4"
}
