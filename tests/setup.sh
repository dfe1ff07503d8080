#!/usr/bin/env bash
# The README's two commands:
#   bash tests/setup.sh example   install dependencies, build, run vecsym on the bundled example
#   bash tests/setup.sh test      install dependencies, build, run the whole test suite (ctest)
#   bash tests/setup.sh quick     the same build, then only the unit tests that take seconds: a
#                                 check in minutes while working (no evaluation, e2e or sanitizer pass)
# Options through the environment: BUILD_DIR (default build). `test` also builds an ASan+UBSan
# tree ($BUILD_DIR-asan) and runs the tests there; VECSYM_SANITIZE=0 skips that second pass.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-test}
build=${BUILD_DIR:-build}

packages=(cmake ninja-build g++ pkg-config ccache
  lib2geom-dev libglib2.0-dev libcairo2-dev libgsl-dev libdouble-conversion-dev
  libpugixml-dev libeigen3-dev libboost-dev nlohmann-json3-dev libcli11-dev catch2)
if [ "$mode" = test ] || [ "$mode" = quick ]; then
  packages+=(inkscape xvfb xauth librsvg2-bin imagemagick libxml2-utils python3-jsonschema openclipart-svg
             clang libclang-rt-14-dev
             python3-lxml python3-cssselect python3-numpy)  # inkex (the bench's no-op effect)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
# ccache: the second build tree and later runs recompile only what changed.
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >/dev/null
# Build progress on stderr: `example` prints the report alone on stdout (> report.json works).
cmake --build "$build" -j"$jobs" >&2

case "$mode" in
  example)
    "$build/vecsym" detect --format=json tests/data/examples/leaves.svg
    ;;
  test)
    ctest --test-dir "$build" --output-on-failure -j"$jobs"
    # The same unit and end-to-end tests again in an ASan+UBSan build, -O1 with asserts
    # on (no NDEBUG). Excluded: the benchmark smoke run (the sanitizer tree builds no benchmarks)
    # and the openclipart sample (label `sweep`: 300 files, the release pass runs it).
    # Only our executable and test programs are instrumented; Inkscape and its Python run
    # uninstrumented and ignore these variables. Reports go to files, not stderr: a report on
    # stderr from the vecsym that Inkscape runs would open a dialog that blocks the batch run.
    # Any report file fails the pass, whichever process wrote it.
    if [ "${VECSYM_SANITIZE:-1}" = 1 ]; then
      cmake -S . -B "$build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DVECSYM_SANITIZE=ON -DVECSYM_BENCH=OFF >/dev/null
      cmake --build "$build-asan" -j"$jobs"
      logs=$(cd "$build-asan" && pwd)/sanitizer-logs
      rm -rf "$logs"; mkdir -p "$logs"
      status=0
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:log_path=$logs/asan \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan \
        ctest --test-dir "$build-asan" --output-on-failure -j"$jobs" -LE sweep -E '^e2e:bench_smoke$' || status=1
      if [ -n "$(ls -A "$logs")" ]; then
        echo "sanitizer reports in $logs:" >&2
        head -n 60 "$logs"/* >&2
        status=1
      fi
      [ $status -eq 0 ] || exit 1
    fi
    ;;
  quick)
    # Left out: the catalogue of bad and huge input (test_bad_input, about two minutes) and
    # the wallpaper of Inkscape's eastern-motive example (23 s); the full run has them.
    ctest --test-dir "$build" --output-on-failure -j"$jobs" -L unit \
      -E 'test_bad_input|eastern-motive'
    ;;
  *) echo "usage: bash tests/setup.sh example|test|quick" >&2; exit 2 ;;
esac
