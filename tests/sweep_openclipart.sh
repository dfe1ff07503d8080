#!/usr/bin/env bash
# The openclipart sweep (issue 8): `vecsym detect` over every SVG of Debian's openclipart-svg.
# For each file: exit status and stderr as specified (0 and empty stderr, or 2 with exactly one
# line and empty stdout), the output parses as XML (xmllint), the JSON report validates
# (tests/validate_report.py), clear(detect(x)) equals x after canonicalisation, and for a fixed
# random sample of 300 the rendering of input and tagged output (overlay hidden) is
# pixel-identical (rsvg-convert + compare -metric AE). 60 s limit per command.
#
# usage: tests/sweep_openclipart.sh [--exe PATH] [--limit N] [--shard K/M] [-j N] [--sample-only]
#                                   [--work DIR] [--dir DIR]
#   --limit N      the first N files of the (sorted, sharded) list
#   --shard K/M    files whose index mod M is K (0-based), for splitting the sweep across machines
#   --sample-only  only the fixed sample of 300 files (what CI runs)
# Full sweep: tests/sweep_openclipart.sh -j2 --exe build/vecsym   (hours on a small machine)
# Exit status 1 if any file failed a check.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$here/../build/vecsym dir=/usr/share/openclipart/svg limit=0 shard= jobs=2 sample_only=0
work=${TMPDIR:-/tmp}/vecsym-sweep
while [ $# -gt 0 ]; do
  case $1 in
    --exe) exe=$2; shift ;; --exe=*) exe=${1#*=} ;;
    --limit) limit=$2; shift ;; --limit=*) limit=${1#*=} ;;
    --shard) shard=$2; shift ;; --shard=*) shard=${1#*=} ;;
    -j) jobs=$2; shift ;; -j*) jobs=${1#-j} ;;
    --work) work=$2; shift ;; --work=*) work=${1#*=} ;;
    --dir) dir=$2; shift ;; --dir=*) dir=${1#*=} ;;
    --sample-only) sample_only=1 ;;
    *) echo "sweep: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
exe=$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")
[ -x "$exe" ] || { echo "sweep: no executable $exe" >&2; exit 2; }
rm -rf "$work"; mkdir -p "$work/files"
limit_s=60

find "$dir" -name '*.svg' -type f | LC_ALL=C sort > "$work/all.txt"
# The fixed random sample of 300 for the render check (seed 8: the issue number).
xargs -a "$work/all.txt" -d '\n' "$here/sweep_check.py" sample 300 8 | LC_ALL=C sort > "$work/sample.txt"
if [ "$sample_only" = 1 ]; then cp "$work/sample.txt" "$work/list.txt"; else cp "$work/all.txt" "$work/list.txt"; fi
if [ -n "$shard" ]; then
  k=${shard%/*} m=${shard#*/}
  awk -v k="$k" -v m="$m" '(NR - 1) % m == k' "$work/list.txt" > "$work/list.shard" && mv "$work/list.shard" "$work/list.txt"
fi
[ "$limit" -gt 0 ] && head -n "$limit" "$work/list.txt" > "$work/list.cut" && mv "$work/list.cut" "$work/list.txt"
total=$(wc -l < "$work/list.txt")
echo "sweep: $total files, -j$jobs, work dir $work" >&2

# One file: writes $work/files/N/result ("kind seconds detail").
check_one() {
  local n=$1 f=$2 d=$work/files/$1
  mkdir -p "$d"
  local start end secs rc
  start=$(date +%s.%N)
  timeout -k 5 $limit_s "$exe" detect --report="$d/report.json" "$f" > "$d/out.svg" 2> "$d/err" ; rc=$?
  end=$(date +%s.%N); secs=$(echo "$end - $start" | bc)
  local lines; lines=$(wc -l < "$d/err")
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then echo "hang $secs" > "$d/result"; return; fi
  if [ $rc -ne 0 ] && [ $rc -ne 2 ]; then echo "crash $secs exit $rc: $(head -c 200 "$d/err" | tr '\n' ' ')" > "$d/result"; return; fi
  if [ $rc -eq 2 ]; then
    if [ "$lines" -eq 1 ] && [ ! -s "$d/out.svg" ] && head -c 8 "$d/err" | grep -q '^vecsym: '; then
      echo "rejected $secs $(head -c 200 "$d/err")" > "$d/result"
    else
      echo "bad-stderr $secs exit 2 with $lines stderr lines / $(stat -c %s "$d/out.svg") stdout bytes" > "$d/result"
    fi
    return
  fi
  if [ -s "$d/err" ]; then echo "bad-stderr $secs $(head -c 200 "$d/err" | tr '\n' ' ')" > "$d/result"; return; fi
  if ! xmllint --noout --huge --nonet "$d/out.svg" 2> "$d/xmllint"; then
    # Only ours if the input itself parses.
    if xmllint --noout --huge --nonet "$f" 2>/dev/null; then
      echo "invalid-output $secs $(head -c 200 "$d/xmllint" | tr '\n' ' ')" > "$d/result"; return
    fi
  fi
  timeout -k 5 $limit_s "$exe" clear "$d/out.svg" > "$d/cleared.svg" 2> "$d/clear.err"; rc=$?
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then echo "hang $secs (clear)" > "$d/result"; return; fi
  if [ $rc -ne 0 ] || [ -s "$d/clear.err" ]; then echo "crash $secs clear exit $rc: $(head -c 200 "$d/clear.err")" > "$d/result"; return; fi
  if grep -qxF "$f" "$work/sample.txt"; then
    if timeout 60 rsvg-convert "$f" -o "$d/in.png" 2>/dev/null; then
      "$here/sweep_check.py" hide-overlay "$d/out.svg" "$d/hidden.svg"
      if ! timeout 60 rsvg-convert "$d/hidden.svg" -o "$d/out.png" 2> "$d/rsvg.err"; then
        echo "render-diff $secs tagged output does not render: $(head -c 200 "$d/rsvg.err")" > "$d/result"; return
      fi
      local ae; ae=$(compare -metric AE "$d/in.png" "$d/out.png" null: 2>&1)
      if [ "$ae" != 0 ]; then echo "render-diff $secs $ae pixels differ" > "$d/result"; return; fi
      echo rendered > "$d/rendered"
    fi
  fi
  echo "ok $secs" > "$d/result"
}
export -f check_one
export work exe limit_s here

awk '{ print NR "\t" $0 }' "$work/list.txt" | xargs -d '\n' -P "$jobs" -n 1 bash -c 'IFS=$'"'"'\t'"'"' read -r n f <<< "$0"; check_one "$n" "$f"'

# Reports and round trips, each checked in one batch.
: > "$work/reports.txt"; : > "$work/pairs.txt"
n=0
while IFS= read -r f; do
  n=$((n + 1)); d=$work/files/$n
  echo "$f" > "$d/name"
  read -r kind _ < "$d/result" 2>/dev/null || kind=missing
  if [ "$kind" = ok ]; then
    echo "$d/report.json" >> "$work/reports.txt"
    printf '%s\t%s\n' "$f" "$d/cleared.svg" >> "$work/pairs.txt"
  fi
done < "$work/list.txt"
xargs -a "$work/reports.txt" -d '\n' -r /usr/bin/python3 "$here/validate_report.py" > "$work/invalid_reports.txt"
/usr/bin/python3 "$here/sweep_check.py" roundtrip "$work/pairs.txt" > "$work/roundtrip_failures.txt"
# Fold the batch results into the per-file results.
while IFS= read -r line; do
  d=$(dirname "${line%%:*}"); secs=$(awk '{print $2}' "$d/result")
  echo "invalid-report $secs ${line#*: }" > "$d/result"
done < "$work/invalid_reports.txt"
while IFS=$'\t' read -r f detail; do
  d=$(grep -lxF "$f" "$work"/files/*/name | head -1); d=$(dirname "$d"); secs=$(awk '{print $2}' "$d/result")
  echo "roundtrip $secs $detail" > "$d/result"
done < "$work/roundtrip_failures.txt"

# Summary.
rendered=$(find "$work/files" -name rendered | wc -l)
{
  printf '| files | ok | rejected (one-line error) | crashes | hangs (>%ss) | bad stderr | invalid output | invalid report | round-trip failures | render differences | rendered (of sample) |\n' "$limit_s"
  printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
  count() { grep -l "^$1 " "$work"/files/*/result 2>/dev/null | wc -l; }
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$total" "$(count ok)" "$(count rejected)" \
    "$(count crash)" "$(count hang)" "$(count bad-stderr)" "$(count invalid-output)" "$(count invalid-report)" \
    "$(count roundtrip)" "$(count render-diff)" "$rendered"
  echo
  for kind in crash hang bad-stderr invalid-output invalid-report roundtrip render-diff rejected; do
    files=$(grep -l "^$kind " "$work"/files/*/result 2>/dev/null | head -5)
    [ -z "$files" ] && continue
    echo "$kind, examples:"
    for r in $files; do echo "  $(cat "$(dirname "$r")/name"): $(cut -d' ' -f2- "$r" | head -c 300)"; done
  done
  echo
  echo "slowest files (detect, seconds):"
  for r in "$work"/files/*/result; do echo "$(awk '{print $2}' "$r") $(cat "$(dirname "$r")/name")"; done | sort -rn | head -10 | sed 's/^/  /'
} | tee "$work/summary.md"
bad=$(grep -l -E '^(crash|hang|bad-stderr|invalid-output|invalid-report|roundtrip|render-diff) ' "$work"/files/*/result 2>/dev/null | wc -l)
[ "$bad" -eq 0 ]
