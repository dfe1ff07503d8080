#pragma once
/// Generated scenes past the paper's limits (issue 5), built on the generator of scenes.h:
/// the Fig. 9 scene (a second row that is regular only once straightened, §4.8), straight-line
/// art (stars, arrows, chevrons along curves, in rings and rows), and the same scenes with gaps
/// cut into every outline and the pieces drawn in shuffled order and direction (§5, §6).
#include <functional>
#include <string>
#include <vector>

#include "support/scenes.h"

namespace vecsym::testing {

/// Leaves on a wavy stem (the primary arrangement, category "primary") and, beside the stem, a
/// row of drops at equal arc length of the stem (category "fig9"): in the plane their gaps vary
/// by ±κ·offset, once straightened they are equal.
GeneratedScene fig9_scene(std::uint64_t seed);

/// Straight-line art categories: "straight-ring" (rotation truth), "straight-row" (translation
/// truth), "straight-curve" (along s and sine curves). Motifs star, arrow, chevron; encodings
/// rotate over every Encoding including polygons (kShapes). Two curved distractors.
std::vector<std::string> straight_categories();
GeneratedScene straight_scene(const std::string& category, int seed);

/// How gaps are cut: each closed outline gets 1–3 gaps and each open curve one, every gap
/// 1–3% of its subpath's length at a random place; the pieces are written as separate subpaths
/// in random order, each reversed with probability 1/2. `order_seed` drives only the order and
/// direction, so two seeds give the same pieces drawn differently.
struct GapCuts {
  double gap_min_ = 0.01, gap_max_ = 0.03;  ///< fraction of the subpath's length
  std::uint64_t cut_seed_ = 1, order_seed_ = 1;
};
Geom::PathVector cut_gaps(const Geom::PathVector& paths, const GapCuts& cuts, int instance);

/// Gap categories: "gaps-straight-ring", "gaps-straight-curve" (straight motifs, as above) and
/// "gaps-curved" (leaf, hook, drop, paisley along curves and in rings), with gaps cut as
/// `cuts` says. Encodings rotate over those that write each instance's own data (not <use>);
/// instances are also written in shuffled order.
std::vector<std::string> gap_categories();
GeneratedScene gap_scene(const std::string& category, int seed, std::uint64_t order_seed = 1);

/// Recovery of one category over generated scenes: arrangements by the rules of issue 3
/// (score_arrangements), symmetries by recall (score_symmetries, all types together).
struct CategoryResult {
  int scenes_ = 0, truth_ = 0, recovered_ = 0, false_ = 0;
  int symmetry_truth_ = 0, symmetry_recalled_ = 0;
  double recall() const { return truth_ ? double(recovered_) / truth_ : 1.0; }
  double symmetry_recall() const { return symmetry_truth_ ? double(symmetry_recalled_) / symmetry_truth_ : 1.0; }
};
CategoryResult evaluate(const std::function<GeneratedScene(int)>& make, const DetectOptions& options, int scenes);

/// One line of the on/off table: "category  on: arrangements x/y (p%), symmetries …  off: …".
std::string table_row(const std::string& category, const CategoryResult& on, const CategoryResult& off);

}  // namespace vecsym::testing
