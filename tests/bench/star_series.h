#pragma once
/// The star series: regular star polygons {N/k}, for the plain polygon (k = 1) and the spikiest
/// star (k = N/2 rounded down to a step coprime with N), each drawn as one closed path through
/// the N corners, as N one-edge paths and as N <use> clones of one spike, each run once through
/// `vecsym detect` with the default options.
#include <optional>
#include <ostream>
#include <string>

#include "measure.h"

namespace vecsym::bench {

struct StarSeriesResult {
  int runs_ = 0;                  ///< shapes run
  int failed_ = 0;                ///< runs without a report
  std::optional<double> max_ms_;  ///< slowest wall time
  std::string slowest_;           ///< "{N/k}" of the slowest
};

/// Writes {N/k} for N = first … last with `scene_exe --star N K FILE DRAWING` into the config's scratch
/// folder, runs each and prints one line per N.
StarSeriesResult run_star_series(int first, int last, const std::string& scene_exe, const BenchConfig& config,
                                 std::ostream& out);

}  // namespace vecsym::bench
