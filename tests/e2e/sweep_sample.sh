#!/usr/bin/env bash
# CI smoke run of the openclipart sweep (issue 8): the first 20 files of the fixed sample of 300,
# every check of tests/sweep_openclipart.sh. The full sweep and the full sample are documented
# commands, not ctest tests. Arguments (tests/CMakeLists.txt): VECSYM_EXE SOURCE_DIR WORK_DIR
set -euo pipefail
exe=$1 src=$2 work=$3
if [ ! -d /usr/share/openclipart/svg ]; then
  echo "sweep_smoke: /usr/share/openclipart/svg missing (apt-get install openclipart-svg)" >&2
  exit 1
fi
bash "$src/tests/sweep_openclipart.sh" --exe "$exe" --sample-only --limit 20 -j2 --work "$work" > "$work.log" 2>&1 || {
  cat "$work.log" >&2
  exit 1
}
