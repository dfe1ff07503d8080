#pragma once
/// Runs of samples that repeat an earlier run under a rotation and a translation: the same path
/// data placed again (pasted and turned, a wreath's sprigs, a border's tiles). Sampling is
/// congruence invariant (sampling.h: closed runs start at a corner or the largest curvature), so
/// the k-th sample of a copy is the image of the k-th sample of its original, and every test of
/// matching (§4.3) reads the same numbers moved. Matching tests each pair once as the pair of
/// originals it repeats and moves its outcomes onto the copies (matching.cpp). Private to matching.
#include <cstdint>
#include <vector>

#include "vecsym/geometry.h"
#include "vecsym/sampling.h"

namespace vecsym {

struct RunCopies {
  /// Per run: the earlier run it repeats, or −1. An original repeats no run.
  std::vector<long> original_;
  /// Per run: the map carrying its original onto it (x ↦ x · placement_); identity without one.
  std::vector<Affine> placement_;
  /// Per run: whether some later run repeats it.
  std::vector<char> copied_;
  /// True when some run repeats another.
  bool any() const;
  /// The sample of the original that sample i (on a copy) repeats, or −1.
  long twin(const Samples& s, std::size_t i) const;
};

/// Limits of "the same numbers moved": positions and arc lengths within `tolerance` (user
/// units), unit normals and tangents within kCopyNormal, turns within kCopyTurn radians,
/// curvatures and their slopes within kCopyCurvature of their size (plus that share of
/// 1/scene size and 1/scene size²).
inline constexpr double kCopyNormal = 1e-4;
inline constexpr double kCopyTurn = 1e-4;
inline constexpr double kCopyCurvature = 1e-4;

/// Each run, against the earlier originals with its sample count and closure and a length within
/// `tolerance` (at most kCopyTries of them): the least-squares rotation and translation from the original's samples,
/// kept when every sample agrees within the limits above. Mirrored and scaled copies are not
/// copies here (their samples are not the same numbers). O(samples · kCopyTries).
inline constexpr int kCopyTries = 4;
RunCopies find_run_copies(const Samples& s, double tolerance);

}  // namespace vecsym
