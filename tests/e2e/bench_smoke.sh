#!/usr/bin/env bash
# CI smoke run of the benchmark (docs/performance.md): builds vecsym_bench and runs it once with --quick
# (N <= 100, 5 real drawings, stars N <= 8, one run each). Asserts nothing about time: only that it
# exits 0 and prints its tables.
# Arguments (tests/CMakeLists.txt): VECSYM_EXE SOURCE_DIR WORK_DIR
set -euo pipefail
exe=$1 work=$3
build=$(dirname "$exe")
mkdir -p "$work"
bench=$build/tests/bench/vecsym_bench
if ! cmake --build "$build" --target vecsym_bench >"$work/build.log" 2>&1; then
  echo "bench_smoke: building vecsym_bench failed:" >&2
  tail -20 "$work/build.log" >&2
  exit 1
fi
rc=0
"$bench" --quick --exe="$exe" --workdir="$work/scenes" >"$work/table.txt" 2>"$work/progress.txt" || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "bench_smoke: vecsym_bench exited $rc" >&2
  cat "$work/progress.txt" >&2
  exit 1
fi
cat "$work/table.txt"
headings=("median ms" "Stage times" "Log-log slope" "Star series" "Targets")
command -v dpkg >/dev/null && dpkg -L openclipart-svg >/dev/null 2>&1 && headings+=("Real-drawing series" "slowest")
for heading in "${headings[@]}"; do
  grep -q "$heading" "$work/table.txt" || { echo "bench_smoke: no '$heading' in the output" >&2; exit 1; }
done
grep -q "gen N=100 defaults" "$work/table.txt" || { echo "bench_smoke: no N=100 row" >&2; exit 1; }
