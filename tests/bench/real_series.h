#pragma once
/// The real-drawing series: a fixed, seeded sample of the SVG files of Debian's openclipart-svg,
/// each run once through `vecsym detect` with the default options; wall-time percentiles, the
/// runs the time limit stopped (the report's document.stopped_at) and the slowest files' stages.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "measure.h"

namespace vecsym::bench {

/// What the series measured, for the targets table.
struct RealSeriesResult {
  int files_ = 0;       ///< files in the sample
  int ok_ = 0;          ///< runs that wrote a report
  int stopped_ = 0;     ///< reports whose document.stopped_at is set
  std::optional<double> p50_ms_, p90_ms_, p99_ms_, max_ms_;  ///< wall time of the ok runs
};

/// The package's .svg files as `dpkg -L PACKAGE` lists them, sorted; empty (and `error`) when
/// dpkg lists none.
std::vector<std::string> package_svgs(const std::string& package, std::string& error);

/// `count` files of `files` (sorted first) chosen by a partial Fisher–Yates shuffle on
/// std::mt19937_64 with `seed` (the engine's output is fixed by the standard, so the same seed
/// picks the same files on every platform), returned sorted.
std::vector<std::string> seeded_sample(std::vector<std::string> files, int count, std::uint64_t seed);

/// Runs each file once (`vecsym detect --format=json --timing FILE`) and prints the series:
/// percentiles, time-limit stops, and the `slowest` files with their per-stage timing_ms.
/// `root` is cut from the front of the paths shown.
RealSeriesResult run_real_series(const std::vector<std::string>& files, const BenchConfig& config,
                                 const std::string& root, int slowest, std::ostream& out);

}  // namespace vecsym::bench
