#pragma once
/// Generated scenes with ground truth past the paper's limits:
/// T shapes offset from the path they follow by 1–2 element sizes (§6), mirrored elements that
/// alternate sides along a path (glide reflection, §4.5 future work) and groups of two different
/// symbols repeated along a path (hierarchies, Fig. 13; the truth elements are the groups).
#include <vector>

#include "support/scene_table.h"

namespace vecsym::testing {

/// "offset-curve" (S-curves, sine waves, spirals), "offset-ring", "glide-curve", "glide-ring",
/// "hierarchy-curve", "hierarchy-ring", each with the switch of its own capability in off_.
const std::vector<SceneCategory>& offset_categories();
/// The category of offset_categories() with this name (std::invalid_argument when there is none).
const SceneCategory& offset_category(const std::string& name);

/// The truth element of a group: the length-weighted centroid (Eq. 4) of its members' curves.
TruthElement group_truth(const Motif& a, const Affine& ta, const Motif& b, const Affine& tb, int group);

}  // namespace vecsym::testing
