#pragma once
/// The per-sample features of matching (paper §4.2–4.3): which samples can be sources, corners,
/// feature directions, the arc lengths between corners, and the signature indices the
/// candidates are read from. Private to matching.
#include <cstdint>
#include <utility>
#include <vector>

#include "match_candidates.h"
#include "vecsym/matching.h"

namespace vecsym {

struct MatchFeatures {
  /// Usable sources: corners, and curve samples neither straight nor on a circular arc spanning
  /// the whole neighbourhood (both leave the transform undetermined, §4.2).
  std::vector<char> usable_, corner_;
  std::vector<Point> feature_;        ///< unit direction: curvature vector, or corner bisector
  std::vector<double> feature_angle_; ///< its angle, radians (atan2 once per sample, not per pair)
  std::vector<Keyed> by_curvature_;   ///< |κ|·size of usable curve samples
  std::vector<Keyed> by_turn_;        ///< |turn| of corners
  std::vector<Keyed> by_slope_;       ///< |dκ/ds|/κ², similarity invariant, for scaling
  /// The 90th percentile of |κ|·size over usable curve samples: the curvature that random
  /// skipping always keeps (§4.3).
  double kappa_ref_ = 1.0;
  /// Corners: arc length to the previous and the next corner of the run (0 when there is none).
  std::vector<std::pair<double, double>> edge_;
};

MatchFeatures match_features(const Samples& samples, const MatchOptions& options);

}  // namespace vecsym
