#pragma once
/// Bridging short gaps between open curve ends for element detection (paper §5 and §6: "for each
/// segment we could search a neighborhood of its endpoints to see if there is another segment
/// within a certain distance and a certain range of directions near the tangent at each
/// endpoint"). Traced art breaks outlines into pieces; joined across their gaps the pieces are
/// one curve again, and elements are found on the joined curves.
#include <cstdint>
#include <utility>
#include <vector>

#include "vecsym/elements.h"
#include "vecsym/matching.h"
#include "vecsym/sampling.h"
#include "vecsym/pipeline.h"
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
/// lost in the gap). Each end takes at most one bridge, cheapest first (the length of what fills
/// the gap: the gap, or the two legs to the lost corner), so the result does
/// not depend on the order or direction in which the pieces were drawn (ties are broken by
/// position). Both ends of one run may bridge to each other (an outline with one gap).
std::vector<GapBridge> find_gap_bridges(const Samples& samples, double max_distance, double max_angle_deg);

/// The bridges `options` ask for (gap_distance_, gap_angle_): none when bridge_gaps_ is off.
std::vector<GapBridge> gap_bridges(const Samples& samples, const ElementOptions& options);

/// The pairs of scene curves that the bridges join (the curves of the two runs of each bridge,
/// a curve with itself when both ends of one run meet), sorted: the outlines drawn in pieces
/// that symmetry detection treats as one shape (detect_symmetries).
std::vector<std::pair<std::size_t, std::size_t>> bridged_curves(const Samples& samples,
                                                                 const std::vector<GapBridge>& bridges);

/// The scene with every chain of bridged curves joined into one continuous curve: the pieces in
/// chain order, each traversed forwards or backwards as the chain runs, consecutive pieces joined
/// by a straight segment across their gap, closed when the chain comes back to its start.
/// Unbridged curves are kept as they are. Curves are ordered longest first (ties by position),
/// so that what is found on them does not depend on the drawing order.
struct JoinedScene {
  Scene scene_;
  /// Per curve of scene_: the curves of the original scene it is made of (one for kept curves).
  std::vector<std::vector<std::size_t>> pieces_;
};
JoinedScene join_gaps(const Scene& scene, const Samples& samples, const std::vector<GapBridge>& bridges);

/// Elements with short gaps bridged (paper §5, §6): when `options.element_.bridge_gaps_` finds
/// bridges between the open ends of `samples`, the joined scene is sampled, matched and split
/// into elements like any drawing (§4.1–4.4: the joined curves have whole neighbourhoods where
/// the pieces had a few samples each), and each element is then described by the original
/// samples and subpaths (ranges_, sources_, whole_subpaths_). Without bridges this is
/// find_elements() on the inputs.
Elements find_elements_across_gaps(const Scene& scene, const Samples& samples, const std::vector<Match>& matches,
                                   const DetectOptions& options);

}  // namespace vecsym
