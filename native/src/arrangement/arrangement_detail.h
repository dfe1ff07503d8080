#pragma once
/// Building blocks of the arrangement stage (paper §4.4–4.7), private to native/src and the
/// tests: candidate pairs and their clustering in distance or distance ÷ size, redundancy
/// removal, path connection, path fitting, phantoms for mirrored pairs and merging.
#include <cstdint>
#include <vector>

#include <2geom/path.h>

#include "rtree.h"
#include "vecsym/arrangement.h"
#include "vecsym/elements.h"

namespace vecsym::arrangement_detail {

/// What an arrangement is found on: one element, or a phantom for a mirrored pair (§4.5).
struct Item {
  Point centroid_;
  double size_ = 0.0;                  ///< element length, or phantom width (§4.6)
  std::vector<std::size_t> elements_;  ///< one element, or the pair (a, b) of a phantom
};

/// §4.6 size of an element: the length of its curves, taken as the prototype's length times the
/// frame's scale (the fitted scale is steadier than a measured length when an element's ends
/// were matched short).
double element_size(const Elements& elements, std::size_t e);
/// The item of one element.
Item element_item(const Elements& elements, std::size_t e);

/// A candidate pair of items (a_ < b_) at centroid distance distance_.
struct Pair {
  std::uint32_t a_ = 0, b_ = 0;
  double distance_ = 0.0;
};

/// A pair inside one cluster. forward_: the pair is in the cluster read from a_ to b_ (for
/// distance ÷ size: distance / size(a_)), backward_: read from b_ to a_. Distance clusters set
/// both.
struct Edge {
  std::uint32_t a_ = 0, b_ = 0;
  bool forward_ = true, backward_ = true;
};

/// One mode of a 1-D transformation space and the pairs that fall in its window.
struct Cluster {
  double mode_ = 0.0;  ///< distance, or distance ÷ size
  std::vector<Edge> edges_;
};

/// An ordered sequence of item indices along a path; closed_ when it is a cycle.
struct Chain {
  std::vector<std::uint32_t> items_;
  bool closed_ = false;
};

/// Element centroids in an rtree, each with its position in `which` (every element, by index,
/// when `which` is null): nearest and nearby elements in log time where a scan of every element
/// per element is quadratic.
using CentroidTree = bgi::rtree<std::pair<BPoint, std::size_t>, bgi::quadratic<16>>;
CentroidTree centroid_tree(const Elements& elements, const std::vector<std::size_t>* which = nullptr);

/// Every item paired with its `neighbours` nearest items (Boost.Geometry rtree), each pair once,
/// sorted by (a_, b_). Near-linear: the base spacing of an arrangement is among the first few
/// neighbours, and farther pairs are chains of it (§4.4 redundancy) that would be removed anyway.
std::vector<Pair> candidate_pairs(const std::vector<Item>& items, int neighbours);

/// §4.4: cluster pair distances with 1-D mean-shift in log-distance. The window is relative,
/// cluster_window_ (the paper's 1/10) of the distance rather than of the scene: an absolute
/// window merges the base spacing d_1 with the chord clusters d_2 < 2 d_1 whenever the spacing is
/// below a tenth of the scene. A cluster holds the pairs within distance_tolerance_ of its mode
/// (a pair may be in two neighbouring clusters). Sorted by mode.
std::vector<Cluster> distance_clusters(const std::vector<Pair>& pairs, const ArrangementOptions& options);

/// §4.6 case 2: the same in d / w, with two points per pair (d / size(a) and d / size(b)).
std::vector<Cluster> ratio_clusters(const std::vector<Item>& items, const std::vector<Pair>& pairs,
                                    const ArrangementOptions& options);

/// §4.4 redundancy removal: drop the edges formed by items of chains found at a smaller spacing
/// (pairs E_i, E_{i+k} that combine the base spacing, and pairs from an arranged item to a stray
/// one far off). `chain_of[item]` is the index of the chain holding the item, or -1.
std::vector<Edge> remove_redundant(const std::vector<Edge>& edges, const std::vector<int>& chain_of);

/// §4.4 "Connecting centroids" (Fig. 5): link the edges of one cluster into chains. Every item
/// continues through at most one pair of its edges; candidate continuations (u, a, v) are taken
/// smoothest first (smallest turn, equal scale factor §4.6, consistent direction for d / w), and
/// none turns more than max_turn_deg_. Two parallel rows at about the spacing distance therefore
/// stay two chains instead of zig-zagging. Paths bend steadily: ends whose turn changes by more
/// than max_turn_change_deg_ are cut off, and an open chain whose ends are a pair closes into a
/// ring when the closing turns are as smooth.
/// Chains are ordered and start deterministically (the end, or for cycles the item, with the
/// smallest index).
std::vector<Chain> connect_chains(const std::vector<Item>& items, const std::vector<Edge>& edges,
                                  const ArrangementOptions& options);

/// The path through a chain's centroids and what kind it is (§4.4, §5.1): a line for straight
/// rows, a circle or arc for rings, else a Catmull-Rom spline as cubic Béziers.
struct FittedPath {
  ArrangementKind kind_ = ArrangementKind::kCurvilinear;
  Geom::Path path_;
  std::vector<double> positions_;  ///< arc length along path_ of each point
};
FittedPath fit_path(const std::vector<Point>& points, bool closed, const ArrangementOptions& options);

/// One more than the largest number of an id "aN" in use, by an arrangement or as one it merged:
/// arrangements added late take the ids after it.
int next_arrangement_id(const std::vector<Arrangement>& arrangements);

/// An arrangement made from items in path order (§4.4–4.6): the fitted path and kind, the
/// elements (both members of each phantom's pair, the one left of the path first), positions,
/// and the spacing rule: `proportional` when distance ÷ size varies less along the chain than
/// distance does and the size changes, else `constant`.
Arrangement build_arrangement(const std::vector<Item>& units, bool closed, const Elements& elements,
                              const ArrangementOptions& options);

/// The items an arrangement was built from, in path order: one per element, or one phantom per
/// pair when it is mirrored.
std::vector<Item> arrangement_items(const Arrangement& arrangement, const Elements& elements);

/// §4.5: reflected pairs of one class (a reflection maps one onto the other; glide reflections
/// are not pairs) become phantoms at the midpoint of the centroids, size = their distance.
/// Each element is in at most one pair; closest pairs first.
std::vector<Item> mirrored_phantoms(const Elements& elements, const ElementClass& element_class,
                                    const ArrangementOptions& options, int neighbours);

/// §4.7 Eq. 5 on two point sequences in path order: each p_i corresponds to its nearest q_j; the
/// root mean square of the change of |p_i q_j| between consecutive p_i, as a fraction of
/// `spacing`, over the p_i within `spacing` of Q. Infinity when they do not run side by side
/// (fewer than 2/3 of P near Q, or corresponding points that do not advance together).
double path_dissimilarity(const std::vector<Point>& p, const std::vector<Point>& q, double spacing);

/// §4.7: merge arrangements (of different classes) whose paths are similar by Eq. 5. Ids must
/// already be assigned; merged arrangements get ids continuing after `next_id` and name their
/// parts in merged_from_. The parts are replaced by the merged arrangement.
std::vector<Arrangement> merge_arrangements(std::vector<Arrangement> arrangements,
                                            const Elements& elements,
                                            const ArrangementOptions& options, std::size_t next_id);

}  // namespace vecsym::arrangement_detail
