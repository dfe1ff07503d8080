#pragma once
/// Generated scenes past the paper's limits, built on the generator of scenes.h:
/// the Fig. 9 scene (a second row that is regular only once straightened, §4.8), straight-line
/// art (stars, arrows, chevrons along curves, in rings and rows), and the same scenes with gaps
/// cut into every outline and the pieces drawn in shuffled order and direction (§5, §6).
#include <string>
#include <vector>

#include "support/scene_table.h"

namespace vecsym::testing {

/// Leaves on a wavy stem (the primary arrangement, category "primary") and, beside the stem, a
/// row of drops at equal arc length of the stem (category "fig9"): in the plane their gaps vary
/// by ±κ·offset, once straightened they are equal.
GeneratedScene fig9_scene(std::uint64_t seed);
/// The Fig. 9 category ("fig9"): scene k is fig9_scene(100 + k) scored on its second row only;
/// off_ switches un-warping off.
SceneCategory fig9_category();

/// Straight-line art categories: "straight-curve" (along s and sine curves), "straight-ring"
/// (rotation truth), "straight-row" (translation truth), 12 scenes each. Motifs star, arrow,
/// chevron; encodings rotate over every Encoding including polygons (kShapes). Two curved
/// distractors. off_ switches corner features off.
std::vector<SceneCategory> straight_categories();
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

/// Gap categories: "gaps-curved" (leaf, hook, drop, paisley along curves and in rings),
/// "gaps-straight-curve", "gaps-straight-ring" (straight motifs, as above), 12 scenes each, with
/// gaps cut as GapCuts says. Encodings rotate over those that write each instance's own data
/// (not <use>); instances are also written in shuffled order. off_ switches gap bridging off.
std::vector<SceneCategory> gap_categories();
GeneratedScene gap_scene(const std::string& category, int seed, std::uint64_t order_seed = 1);

}  // namespace vecsym::testing
