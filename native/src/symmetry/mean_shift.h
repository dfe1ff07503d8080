#pragma once
/// Mean-shift clustering (flat kernel) of weighted points in 1–4 dimensions, accelerated by a
/// uniform grid of cell size = bandwidth (Mitra et al. 2006 as used in paper §4.3; the
/// arrangement stage clusters 1-D distances with it, §4.4). Deterministic: seeds, neighbour
/// lists and merges follow a fixed order.
#include <cstddef>
#include <vector>

#include "vecsym/deadline.h"

namespace vecsym {

struct MeanShiftOptions {
  /// Kernel radius per dimension (coordinates are divided by it; default 1 for every dimension
  /// when empty or shorter than the dimension).
  std::vector<double> bandwidth_;
  /// Iterations per seed at most (default 100) and convergence step, in bandwidths (1e-4).
  int max_iterations_ = 100;
  double tolerance_ = 1e-4;
  /// Modes closer than this (in bandwidths) are merged; the heavier one is kept (default 0.5).
  double merge_radius_ = 0.5;
  /// Modes whose window holds less weight are dropped (default 0: keep all).
  double min_weight_ = 0.0;
  /// Seeds not yet shifted once this has passed are dropped (default: no limit).
  Deadline deadline_;
};

struct MeanShiftMode {
  std::vector<double> center_;          ///< in the input coordinates
  double weight_ = 0.0;                 ///< total weight inside the window at the mode
  std::vector<std::size_t> members_;    ///< points assigned to this mode (nearest mode, within
                                        ///< one bandwidth), ascending
};

/// Cluster `points` (row-major, `dim` values per point) with optional per-point `weights`
/// (empty: all 1). Modes are returned heaviest first (ties: smaller first coordinate).
std::vector<MeanShiftMode> mean_shift(const std::vector<double>& points, std::size_t dim,
                                      const std::vector<double>& weights,
                                      const MeanShiftOptions& options = {});

}  // namespace vecsym
