#pragma once
/// Elements ─► Arrangements: centroid transformation spaces clustered in distance (or distance ÷
/// size), redundancy removal, path connection, phantoms for mirrored pairs, scaling along a path
/// and merging (paper §4.4–4.7).
#include <string>
#include <utility>
#include <vector>

#include <2geom/path.h>

#include "vecsym/elements.h"
#include "vecsym/geometry.h"
#include "vecsym/patterns.h"
#include "vecsym/sampling.h"

namespace vecsym {

enum class ArrangementKind { kLinear, kCircular, kCurvilinear };
enum class SpacingRule { kConstant, kProportional };
const char* to_string(ArrangementKind kind);
const char* to_string(SpacingRule rule);

struct Arrangement {
  std::string id_;                          ///< "a1", … (stable for the same input)
  ArrangementKind kind_ = ArrangementKind::kCurvilinear;
  std::vector<std::size_t> elements_;       ///< element indices in order along the path
  bool closed_ = false;
  SpacingRule rule_ = SpacingRule::kConstant;
  double spacing_ = 0.0;                    ///< distance, or distance ÷ size for proportional
  double scale_step_ = 1.0;                 ///< size ratio between consecutive elements
  bool mirrored_ = false;                   ///< §4.5 mirrored pairs along the path
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;  ///< element indices of the pairs
  Geom::Path path_;                         ///< smooth path through the centroids, root user space
  std::vector<double> positions_;           ///< arc length along path_ of each entry of elements_
  bool unwarped_ = false;                   ///< found after un-warping (§4.8)
  std::vector<std::string> merged_from_;    ///< ids of arrangements merged into this one (§4.7)
  /// Past §4.5 (its future work): mirrored elements alternating sides along the path, found
  /// through glide phantoms; path_ is the glide axis between the two sides.
  bool glide_ = false;
  /// Evidence that a designer laid the elements out this way, 0..1 (rate_arrangements()).
  double confidence_ = 1.0;
};

struct ArrangementOptions {
  /// Mean-shift window in the distance (and d/w) dimension (paper §5: ~1/10). Relative: a fraction
  /// of the distance, not of the scene, so that the base spacing and its chords (d_2 < 2 d_1)
  /// stay apart at any spacing.
  double cluster_window_ = 0.1;
  /// Relative tolerance on distance (and d/w) when assigning pairs to a cluster (default 0.1).
  double distance_tolerance_ = 0.1;
  /// Fewest elements in an arrangement (default 3).
  int min_elements_ = 3;
  /// Relative tolerance on the scale factor between consecutive elements (default 0.05).
  double scale_tolerance_ = 0.05;
  /// Largest turn (degrees) between consecutive steps of a path (default 80: a ring of 5 turns
  /// by 72° per step, the cross step between two parallel rows by 90°).
  double max_turn_deg_ = 80.0;
  /// Largest change of the turn (degrees) between consecutive steps: paths bend steadily; an end
  /// that breaks off more sharply is a stray and is cut off (default 45).
  double max_turn_change_deg_ = 60.0;
  /// Centroids paired with each centroid: its nearest neighbours of the same class (default 10).
  /// The base spacing is among the first few; farther pairs would be redundant chords (§4.4).
  int neighbours_ = 10;
  /// Straightness (max deviation ÷ length) under which a row is `linear` (default 0.01).
  double linear_tolerance_ = 0.01;
  /// Circle fit residual ÷ radius under which a ring is `circular` (default 0.02).
  double circular_tolerance_ = 0.02;
  /// §4.7: merge arrangements with similar paths (Eq. 5).
  bool merge_paths_ = true;
  /// Eq. 5 threshold, as a fraction of the spacing (default 0.1).
  double merge_tolerance_ = 0.1;
  bool mirrored_ = true;      ///< §4.5 phantoms
  bool scaling_ = true;       ///< §4.6
  /// §6 "T shapes": find arrangements whose centroids lie off the path they follow, on the path
  /// at a fixed offset from the centroids in each element's frame. Default off: on the Fig. 9
  /// scenes the offset chain replaces the leaves' own row along the stem and §4.8 then finds
  /// nothing (0/10 instead of 10/10); `--offset-paths=true` turns it on.
  bool offset_paths_ = false;
  /// Smallest estimated offset that is tried, as a fraction of the element's bounding-box
  /// diagonal (default 0.15): below it the centroids follow the path closely enough. The offset
  /// chains replace the plain ones only when they are longer.
  double min_path_offset_ = 0.15;
  /// §4.5 future work: glide reflections, mirrored elements alternating sides along a path, found
  /// through a phantom at the midpoint of each consecutive pair (default on).
  bool glide_ = true;
  /// §4.5 future work, Fig. 13: groups of elements of different classes repeated at one relative
  /// pose become group elements, and their arrangement is reported once (default on).
  bool hierarchy_ = true;
  /// A group's members are each other's nearest partners by this margin: the partner is nearer
  /// than this fraction of the next candidate (default 0.6).
  double group_margin_ = 0.6;
  /// Rows of a lattice (arrange_lattice_rows()): a wallpaper pattern's elements are arranged
  /// in its rows, not in the chains of §4.4, which fragment a grid (default on).
  bool lattice_rows_ = true;
  /// Hand-placed rings (arrange_rings()): a class all round one circle is one closed
  /// arrangement, whatever its steps and poses (default on).
  bool rings_ = true;
  /// Hand-placed rows (arrange_hand_rows()): three or more members of a class on one straight
  /// line at steps within 20% of their mean are one row (default on).
  bool hand_rows_ = true;
  /// Arrangements whose evidence (rate_arrangements()) is below this are not reported (default
  /// 0.5; 0 reports every chain found).
  double min_confidence_ = 0.5;
  /// Arrangement finding stops at the next class or cluster once this has passed (default: no
  /// limit); the pipeline sets it from DetectOptions::time_limit_.
  Deadline deadline_;
};

/// Arrangements of elements along paths (paper §4.4–4.7). Every tolerance is relative to the
/// spacing or size it applies to, so `scene_size` does not change the result (it is taken for
/// the uniform stage signature).
/// §4.5 future work (Fig. 13): pairs of elements (of two classes, or of one class when the
/// element stage could not tell two symbols apart: its kinds, members at one handedness and
/// scale, are then paired like classes; mirror pairs excluded) that are each other's
/// nearest partners by group_margin_ and repeat at one relative pose (offset and turn in the
/// first member's frame) are appended to `elements` as group elements (Element::members_ lists
/// the parts) of a new class, one class per repeated pose.
/// Before the pairs, composites of three or more elements (past the paper): a lead class with one
/// instance per composite, and slots, each a class at one relative pose to the lead (turn
/// ignored for dots) beside at least 80% of the leads; leads with at least 80% of the slots
/// filled become group elements of one class, the lead first in members_ (a sprig of three
/// leaves and three berries repeated round a wreath). Leads are tried from the class with the
/// fewest instances; neighbours lie within 1.5 lead diagonals.
/// find_arrangements() then finds the arrangement of the groups before that of their parts.
void add_groups(Elements& elements, const ArrangementOptions& options = {});

/// §4.5 future work (glide reflection): two classes whose prototypes are mirror images of each
/// other (an orientation-reversing similarity carries one onto the other within `tolerance`,
/// a fraction of the prototype's bounding-box diagonal) become one class with mirrored frames.
/// Matching pairs pure reflections only, so elements related by a glide reflection alone are
/// found as two classes.
void join_mirrored_classes(const Samples& samples, Elements& elements, double tolerance = 0.03);

/// With `samples` (those the elements were found on), the chains are rated (rate_arrangements())
/// before they are merged (§4.7), so that only confident fragments are joined.
std::vector<Arrangement> find_arrangements(const Elements& elements,
                                           const ArrangementOptions& options = {},
                                           double scene_size = 1.0, const Samples* samples = nullptr);

/// The evidence that each arrangement is one a designer drew (§4.4–4.6 read as tests of a
/// found chain): every consecutive step keeps the spacing rule (distance, or distance ÷ size)
/// and the scale step; the elements keep their orientation to the path or on the page; the
/// path turns smoothly (no zig-zag); consecutive elements do not lie on top of each other
/// (stacked copies, a drop shadow); the path between two elements crosses no art that belongs
/// to none of them; no element of the same class outside the arrangement crowds one inside it
/// (a chain picked out of clusters). Sets confidence_ (the product of the shares that pass each
/// test, times 1 − 2^−s for s steps: a row of three counts 0.75) and removes the arrangements
/// below options.min_confidence_.
void rate_arrangements(std::vector<Arrangement>& arrangements, const Elements& elements,
                       const Samples& samples, const ArrangementOptions& options = {});

/// Rows of a lattice, past §4.4–4.7 (whose chains fragment a grid, where every element has
/// neighbours at the base spacing in two directions): for each wallpaper pattern of one class
/// (one motif repeated; a tile of many classes keeps its chains), its elements
/// chained along its shortest lattice vector (a successor within 5% of that vector of c + t, of
/// the same class and frame) give one linear arrangement per row of at least min_elements_;
/// they replace the arrangements made of the pattern's elements alone. New ids continue after
/// the largest one still in use (an arrangement's, or one it merged). Rows are the verified lattice's, so their confidence is 1.
/// Past §4.4–4.7: a class of at least six elements (group classes first) whose centroids all lie
/// within 25% of the radius of their fitted circle, all round it (no angular gap wider than 2.5
/// mean steps, none narrower than a quarter step) is one closed `circular` arrangement along
/// that circle, in angular order: a wreath's sprigs placed by eye. It replaces the arrangements
/// made of its elements (or their parts) alone; a class that an arrangement holds whole, with
/// other elements, or through its groups is skipped.
/// Spacing is the mean arc; confidence_ is 1 − half the gaps' coefficient of variation, at
/// least 0.5. New ids follow the largest in use. O(classes · elements · arrangements).
void arrange_rings(const Elements& elements, const ArrangementOptions& options, std::vector<Arrangement>& arrangements);

/// Past §4.4–4.7: among the whole-shape elements of a class of at most 64 that no arrangement
/// with other classes holds (nor a group), one size at a time, the longest set on one straight
/// line (each within a tenth of the mean step of it), in one pose modulo a half turn, whose steps
/// all lie within 20% of their mean and are no shorter than a member's box diagonal, is one
/// `linear` arrangement along the line fitted to their centroids; then the next longest, while
/// three or more are left: a card's columns of pips placed by eye. The rows must hold three
/// quarters of those elements of one size, pass rate_arrangements(), and hold more elements than
/// the class's own arrangements (of its elements alone), which they then replace. Spacing is the
/// mean step. O(classes · n⁴) for n ≤ 64: n³ for each row found.
void arrange_hand_rows(const Elements& elements, const Samples& samples, const ArrangementOptions& options,
                       std::vector<Arrangement>& arrangements);

void arrange_lattice_rows(const std::vector<Pattern>& patterns, const Elements& elements,
                          const ArrangementOptions& options, std::vector<Arrangement>& arrangements);

}  // namespace vecsym
