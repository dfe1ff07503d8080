#!/usr/bin/env bash
# CI run of the openclipart sweep (docs/testing.md): the fixed sample of 300 files, every check of
# tests/sweep_openclipart.sh. The full sweep is a documented command, not a ctest test.
# Labelled `sweep` (tests/CMakeLists.txt): the sanitizer pass skips it.
# Arguments (tests/CMakeLists.txt): VECSYM_EXE SOURCE_DIR WORK_DIR
set -euo pipefail
exe=$1 src=$2 work=$3
if [ ! -d /usr/share/openclipart/svg ]; then
  echo "sweep_sample: /usr/share/openclipart/svg missing (apt-get install openclipart-svg)" >&2
  exit 1
fi
bash "$src/tests/sweep_openclipart.sh" --exe "$exe" --sample-only -j2 --work "$work" > "$work.log" 2>&1 || {
  cat "$work.log" >&2
  exit 1
}
cat "$work/summary.md"
