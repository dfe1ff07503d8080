#pragma once
/// Samples ─► Matches: signature-compatible sample pairs whose neighbourhoods agree under the
/// pair's transform (paper §4.3, Eq. 2), each classified into one transformation space.
#include <cstdint>
#include <vector>

#include "vecsym/deadline.h"
#include "vecsym/geometry.h"
#include "vecsym/sampling.h"

namespace vecsym {

enum class SymmetryType : std::uint8_t { kReflection, kRotation, kTranslation, kScaling };
const char* to_string(SymmetryType type);

/// One accepted correspondence p_i -> q_j (paper §3: T = (d, θ, φ, s)).
struct Match {
  std::uint32_t i_ = 0, j_ = 0;   ///< sample indices
  Affine transform_;              ///< similarity mapping the neighbourhood of i onto that of j
  double scale_ = 1.0;            ///< s (ratio of signatures; 1 for rigid types)
  SymmetryType type_ = SymmetryType::kTranslation;  ///< last, with the flags: 72 bytes in all
  bool reversed_ = false;         ///< neighbour order reverses (i+k ↔ j−k)
  bool corner_ = false;           ///< matched as corner features (straight-line art)
};

/// What match() gave up to stay within MatchOptions::max_matches_.
struct MatchDegraded {
  int candidates_ = 0;  ///< max_candidates_ used instead of the option's, or 0 when not lowered
  bool cut_ = false;    ///< some sources stopped matching at their share of max_matches_
};

struct MatchOptions {
  /// ε_s, dimensionless: |s_i − s_j| · scene_size < ε_s… applied as a relative tolerance so that
  /// scaling the drawing changes nothing (paper §4.2: 0.1).
  double signature_tolerance_ = 0.1;
  /// N_nb, neighbourhood size of the Eq. 2 test (paper §4.3: 10); at most 62.
  int neighbourhood_ = 10;
  /// d_ε as a fraction of scene size (paper §4.3: 1/100).
  double distance_tolerance_ = 0.01;
  /// Most consecutive samples skipped by curvature-driven random skipping (paper §4.3: n = 10).
  int max_skip_ = 10;
  /// Seed of the skipping RNG (deterministic output).
  std::uint64_t seed_ = 1;
  /// |s − 1| below this counts as rigid (reflection/rotation/translation); above, scaling.
  double rigid_scale_tolerance_ = 0.05;
  /// Rigid matches rotating by less than this (degrees, default 1) count as translations (§3:
  /// "normal vectors have the same orientation").
  double translation_angle_deg_ = 1.0;
  /// Largest scale factor considered for scaling symmetries (default 8).
  double max_scale_ = 8.0;
  /// Candidates examined per sample at most (default 40), nearest signature first.
  int max_candidates_ = 40;
  /// Rigid candidates are the best max_candidates_ of the candidate_pool_ · max_candidates_
  /// nearest by curvature, ranked by curvature and curvature slope together, each in units of
  /// its tolerance (default 3; 1 ranks by curvature alone, §4.3). Where many shapes share a
  /// curvature, the slope tells a copy's own point from others'.
  int candidate_pool_ = 3;
  bool reflection_ = true, rotation_ = true, translation_ = true, scaling_ = true;
  /// Use corners (tangent discontinuities) as features for straight-line art.
  bool corners_ = true;
  /// Runs that repeat an earlier run under a rotation and a translation (the same path data
  /// placed again) take their original's outcomes moved, instead of being tested again: the
  /// tests read the same numbers moved, so the matches are the same up to rounding (default on).
  bool copies_ = true;
  /// Matching stops at the next chunk of sources once this has passed (default: no limit); the
  /// pipeline sets it from DetectOptions::time_limit_.
  Deadline deadline_;
  /// Most matches kept (default 0: no limit); the pipeline sets it from
  /// DetectOptions::max_memory_mb_. A pilot over a spread of the sources predicts the count; when
  /// the prediction is over, fewer candidates per sample are examined, and no chunk of sources
  /// keeps more than its share (twice the even share).
  std::size_t max_matches_ = 0;
  /// When set, receives what max_matches_ degraded (default: none).
  MatchDegraded* degraded_ = nullptr;
};

/// Find all valid matches (paper §4.3). Deterministic for a given seed.
/// `threads`: sources are matched in chunks on that many threads; the result is the same.
std::vector<Match> match(const Samples& samples, const MatchOptions& options = {}, int threads = 1);

/// An earlier match() with the same options of samples that share whole runs with the ones
/// being matched (the scene with its gaps bridged keeps every curve no bridge touches, gaps.h).
/// same_[k] is the sample of *samples_ that sample k equals in every field, its whole run
/// likewise, or −1.
struct EarlierMatch {
  const Samples* samples_ = nullptr;
  const std::vector<Match>* matches_ = nullptr;
  std::vector<long> same_;
};

/// match(samples, options, threads), reading the outcome of each pair of shared samples that
/// the earlier pass tested from its matches instead of testing it again: the test reads only
/// the two samples' runs (§4.3), so the outcome is the same. The result is exactly that of
/// match(samples, options, threads).
std::vector<Match> match(const Samples& samples, const MatchOptions& options, int threads,
                         const EarlierMatch& earlier);

}  // namespace vecsym
