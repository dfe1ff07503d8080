#!/usr/bin/env bash
# The openclipart sweep (docs/testing.md): `vecsym detect` over every SVG of Debian's openclipart-svg
# (7,458 distinct files; the other ~660 `.svg` paths are symlinks to these and are not run twice).
# For each file: exit status and stderr as specified (0 and empty stderr, or 2 with exactly one
# line and empty stdout), the output parses as XML (xmllint), the JSON report validates
# (tests/validate_report.py), clear(detect(x)) equals x after canonicalisation, and for a fixed
# random sample of 300 the rendering of input and tagged output (overlay hidden) is
# pixel-identical (rsvg-convert + compare -metric AE). 60 s limit per command.
#
# usage: tests/sweep_openclipart.sh [--exe PATH] [--limit N] [--shard K/M] [-j N] [--sample-only]
#                                   [--resume] [--summary-only] [--work DIR] [--dir DIR]
#   --limit N       the first N files of the (sorted, sharded) list
#   --shard K/M     files whose index mod M is K (0-based), for splitting the sweep across runs or
#                   machines. Shards may share one work dir (their per-file results do not overlap).
#   --sample-only   only the fixed sample of 300 files (what CI runs)
#   --resume        keep the work dir and skip files that already have a result (an interrupted
#                   run, or more shards into the same dir); without it the work dir is wiped
#   --summary-only  run nothing: the summary over the results in the work dir (e.g. after every
#                   shard has run, or after copying the shards' files/ dirs from other machines
#                   into one)
# Full sweep:  tests/sweep_openclipart.sh -j2 --exe build/vecsym --work /var/tmp/sweep   (hours)
#   in parts:  ... --shard 0/4 --resume; ... --shard 1/4 --resume; ...; then ... --summary-only
# Writes $work/summary.md (also printed): a Markdown table for docs/testing.md, failure
# examples and the slowest files. Exit status 1 if any file failed a check or has no result.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$here/../build/vecsym dir=/usr/share/openclipart/svg limit=0 shard= jobs=2 sample_only=0
resume=0 summary_only=0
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
    --resume) resume=1 ;;
    --summary-only) summary_only=1 resume=1 ;;
    *) echo "sweep: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
dir=$(cd "$dir" && pwd)
if [ "$summary_only" = 0 ]; then
  exe=$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")
  [ -x "$exe" ] || { echo "sweep: no executable $exe" >&2; exit 2; }
fi
[ "$resume" = 1 ] || rm -rf "$work"
mkdir -p "$work/files"
limit_s=60

# The run's own list files carry the shard in their name, so that shards can share a work dir.
tag=all; [ "$sample_only" = 1 ] && tag=sample
[ -n "$shard" ] && tag="$tag-shard${shard%/*}of${shard#*/}"
[ "$limit" -gt 0 ] && tag="$tag-limit$limit"
run=$work/run-$tag
mkdir -p "$run"
find "$dir" -name '*.svg' -type f | LC_ALL=C sort > "$run/all.txt"
# The fixed random sample of 300 for the render check (seed 8).
"$here/sweep_check.py" sample 300 8 "$run/all.txt" | LC_ALL=C sort > "$work/sample.txt"
if [ "$sample_only" = 1 ]; then cp "$work/sample.txt" "$run/list.txt"; else cp "$run/all.txt" "$run/list.txt"; fi
if [ -n "$shard" ]; then
  k=${shard%/*} m=${shard#*/}
  awk -v k="$k" -v m="$m" '(NR - 1) % m == k' "$run/list.txt" > "$run/list.shard" && mv "$run/list.shard" "$run/list.txt"
fi
[ "$limit" -gt 0 ] && head -n "$limit" "$run/list.txt" > "$run/list.cut" && mv "$run/list.cut" "$run/list.txt"
total=$(wc -l < "$run/list.txt")

# One directory per input file, named after its path below $dir ('/' becomes '__').
file_dir() { local r=${1#"$dir"/}; echo "$work/files/${r//\//__}"; }

# One file: writes $d/result ("kind seconds detail").
check_one() {
  local f=$1 d; d=$(file_dir "$f")
  [ -s "$d/result" ] && return  # --resume
  rm -rf "$d"; mkdir -p "$d"
  echo "$f" > "$d/name"
  local start end secs rc
  start=$(date +%s.%N)
  timeout -k 5 $limit_s "$exe" detect --report="$d/report.json" "$f" > "$d/out.svg" 2> "$d/err" ; rc=$?
  end=$(date +%s.%N); secs=$(printf '%.2f' "$(echo "$end - $start" | bc)")
  local lines; lines=$(wc -l < "$d/err")
  local result=$d/result.tmp
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then echo "hang $secs" > "$result"
  elif [ $rc -ne 0 ] && [ $rc -ne 2 ]; then echo "crash $secs exit $rc: $(head -c 200 "$d/err" | tr '\n' ' ')" > "$result"
  elif [ $rc -eq 2 ]; then
    if [ "$lines" -eq 1 ] && [ ! -s "$d/out.svg" ] && head -c 8 "$d/err" | grep -q '^vecsym: '; then
      echo "rejected $secs $(head -c 200 "$d/err")" > "$result"
    else
      echo "bad-stderr $secs exit 2 with $lines stderr lines / $(stat -c %s "$d/out.svg") stdout bytes" > "$result"
    fi
  elif [ -s "$d/err" ]; then echo "bad-stderr $secs $(head -c 200 "$d/err" | tr '\n' ' ')" > "$result"
  else
    check_output "$f" "$d" "$secs" > "$result"
  fi
  mv "$result" "$d/result"  # a result only once complete: an interrupted file runs again on --resume
}

# The checks of a successful detect's output; prints the result line.
check_output() {
  local f=$1 d=$2 secs=$3 rc
  if ! xmllint --noout --huge --nonet "$d/out.svg" 2> "$d/xmllint"; then
    # Only ours if the input itself parses.
    if xmllint --noout --huge --nonet "$f" 2>/dev/null; then
      echo "invalid-output $secs $(head -c 200 "$d/xmllint" | tr '\n' ' ')"; return
    fi
  fi
  timeout -k 5 $limit_s "$exe" clear "$d/out.svg" > "$d/cleared.svg" 2> "$d/clear.err"; rc=$?
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then echo "hang $secs (clear)"; return; fi
  if [ $rc -ne 0 ] || [ -s "$d/clear.err" ]; then echo "crash $secs clear exit $rc: $(head -c 200 "$d/clear.err")"; return; fi
  if grep -qxF "$f" "$work/sample.txt"; then
    if timeout 60 rsvg-convert "$f" -o "$d/in.png" 2>/dev/null; then
      "$here/sweep_check.py" hide-overlay "$d/out.svg" "$d/hidden.svg"
      if ! timeout 60 rsvg-convert "$d/hidden.svg" -o "$d/out.png" 2> "$d/rsvg.err"; then
        echo "render-diff $secs tagged output does not render: $(head -c 200 "$d/rsvg.err")"; return
      fi
      # Byte-identical PNGs have identical pixels; only others go to ImageMagick, which cannot
      # open the largest renderings (10562 x 16000 exhausts its pixel cache limits).
      local ae=0
      cmp -s "$d/in.png" "$d/out.png" || ae=$(compare -metric AE "$d/in.png" "$d/out.png" null: 2>&1 | tr '\n' ' ')
      if [ "$ae" != 0 ]; then echo "render-diff $secs $ae pixels differ"; return; fi
      echo rendered > "$d/rendered"
      rm -f "$d/in.png" "$d/out.png" "$d/hidden.svg"
    fi
  fi
  echo "ok $secs"
}
export -f check_one check_output file_dir
export work exe limit_s here dir

if [ "$summary_only" = 0 ]; then
  todo=0
  while IFS= read -r f; do [ -s "$(file_dir "$f")/result" ] || todo=$((todo + 1)); done < "$run/list.txt"
  echo "sweep: $total files ($todo to run), -j$jobs, work dir $work" >&2
  xargs -a "$run/list.txt" -d '\n' -P "$jobs" -n 1 bash -c 'check_one "$0"'

  # Reports and round trips of the files not yet batch-checked, each checked in one batch.
  : > "$run/reports.txt"; : > "$run/pairs.txt"
  while IFS= read -r f; do
    d=$(file_dir "$f")
    read -r kind _ < "$d/result" 2>/dev/null || kind=missing
    if [ "$kind" = ok ] && [ ! -e "$d/batch-checked" ]; then
      echo "$d/report.json" >> "$run/reports.txt"
      printf '%s\t%s\n' "$f" "$d/cleared.svg" >> "$run/pairs.txt"
    fi
  done < "$run/list.txt"
  xargs -a "$run/reports.txt" -d '\n' -r /usr/bin/python3 "$here/validate_report.py" > "$run/invalid_reports.txt"
  /usr/bin/python3 "$here/sweep_check.py" roundtrip "$run/pairs.txt" > "$run/roundtrip_failures.txt"
  # Fold the batch results into the per-file results.
  while IFS= read -r line; do
    d=$(dirname "${line%%:*}"); secs=$(awk '{print $2}' "$d/result")
    echo "invalid-report $secs ${line#*: }" > "$d/result"
  done < "$run/invalid_reports.txt"
  while IFS=$'\t' read -r f detail; do
    d=$(file_dir "$f"); secs=$(awk '{print $2}' "$d/result")
    echo "roundtrip $secs $detail" > "$d/result"
  done < "$run/roundtrip_failures.txt"
  while IFS= read -r r; do touch "$(dirname "$r")/batch-checked"; done < "$run/reports.txt"
fi

# Summary over this run's list: every file's result, or "missing" when it has none yet.
: > "$run/results.txt"
while IFS= read -r f; do
  d=$(file_dir "$f")
  if [ -s "$d/result" ]; then printf '%s\t%s\t%s\n' "$f" "$d" "$(head -1 "$d/result")"; else printf '%s\t%s\tmissing 0\n' "$f" "$d"; fi
done < "$run/list.txt" > "$run/results.txt"
count() { awk -F'\t' -v k="$1" '{ split($3, w, " ") } w[1] == k' "$run/results.txt" | wc -l; }
rendered=$(awk -F'\t' '{ print $2 "/rendered" }' "$run/results.txt" | xargs -d '\n' ls 2>/dev/null | wc -l)
{
  echo "openclipart sweep: $total files ($tag), $limit_s s limit per command, $(date -u +%Y-%m-%d), vecsym $("$exe" --version 2>/dev/null | awk '{print $2}')"
  echo
  printf '| files | ok | rejected (one-line error) | crashes | hangs (>%s s) | bad stderr | invalid output | invalid report | round-trip failures | render differences | rendered (of the sample) | not run |\n' "$limit_s"
  printf '|---|---|---|---|---|---|---|---|---|---|---|---|\n'
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$total" "$(count ok)" "$(count rejected)" \
    "$(count crash)" "$(count hang)" "$(count bad-stderr)" "$(count invalid-output)" "$(count invalid-report)" \
    "$(count roundtrip)" "$(count render-diff)" "$rendered" "$(count missing)"
  for kind in crash hang bad-stderr invalid-output invalid-report roundtrip render-diff missing rejected; do
    [ "$(count "$kind")" -eq 0 ] && continue
    echo
    echo "$kind, examples:"
    echo
    awk -F'\t' -v k="$kind" -v dir="$dir/" '{ split($3, w, " ") } w[1] == k {
        f = $1; sub(dir, "", f); d = $3; sub(/^[^ ]+ [^ ]+ ?/, "", d); print "- `" f "`: " substr(d, 1, 300) }' \
      "$run/results.txt" | head -5
  done
  echo
  echo "slowest files (detect, wall clock):"
  echo
  echo '| file | seconds | result |'
  echo '|---|---|---|'
  awk -F'\t' -v dir="$dir/" '{ split($3, w, " "); f = $1; sub(dir, "", f); print w[2] "\t" f "\t" w[1] }' "$run/results.txt" |
    sort -t$'\t' -k1,1rn | head -10 | awk -F'\t' '{ print "| `" $2 "` | " $1 " | " $3 " |" }'
} | tee "$work/summary.md" "$run/summary.md"
bad=$(awk -F'\t' '{ split($3, w, " ") } w[1] != "ok" && w[1] != "rejected"' "$run/results.txt" | wc -l)
[ "$bad" -eq 0 ]
