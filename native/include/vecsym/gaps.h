#pragma once
/// Bridging short gaps between open curve ends for element detection (paper §5 and §6: "for each
/// segment we could search a neighborhood of its endpoints to see if there is another segment
/// within a certain distance and a certain range of directions near the tangent at each
/// endpoint"). Traced art breaks outlines into pieces; joined across their gaps the pieces are
/// one curve again, and elements are found on the joined curves.
#include <cstdint>
#include <vector>

#include "vecsym/elements.h"
#include "vecsym/matching.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"

namespace vecsym {

/// One end of an open sample run: its first (at_end_ false) or last sample.
struct RunEnd {
  std::uint32_t run_ = 0;
  bool at_end_ = false;
  bool operator==(const RunEnd&) const = default;
};

/// Two run ends treated as continuous.
struct GapBridge {
  RunEnd a_, b_;
  double length_ = 0.0;  ///< distance between the two end samples
};

/// The bridges between the open runs of `samples`: for each end, the other ends within
/// `max_distance` (rtree query) such that the gap continues both end tangents within
/// `max_angle_deg`, or the two tangent lines meet within `max_distance` of both ends (a corner
/// lost in the gap). Each end takes at most one bridge, shortest gaps first, so the result does
/// not depend on the order or direction in which the pieces were drawn (ties are broken by
/// position). Both ends of one run may bridge to each other (an outline with one gap).
std::vector<GapBridge> find_gap_bridges(const Samples& samples, double max_distance, double max_angle_deg);

/// Samples whose bridged runs are joined into one run each (chains of pieces, closed when the
/// chain comes back to its start), pieces traversed backwards reversed (normal, curvature and
/// turn change sign). Unbridged runs are copied. Keeps the map to the original samples.
struct BridgedSamples {
  Samples samples_;
  std::vector<std::uint32_t> original_;  ///< original index of each joined sample
  std::vector<std::uint32_t> joined_;    ///< joined index of each original sample

  /// Matches between original samples as matches between joined ones (transforms unchanged).
  std::vector<Match> carry(const std::vector<Match>& matches) const;
  /// Elements found on the joined samples described in terms of the original ones again:
  /// ranges per original run, sources per original subpath, whole_subpaths_.
  void restore(Elements& elements, const Scene& scene, const Samples& original) const;
};

BridgedSamples join_bridged(const Samples& samples, const std::vector<GapBridge>& bridges);

}  // namespace vecsym
