#pragma once
/// The transformation space of a refined match (paper §3, §4.3): scaling when its scale differs
/// from 1 by more than MatchOptions::rigid_scale_tolerance_ (and stays below max_scale_), a pure
/// reflection for a mirrored hypothesis (no glide along the axis beyond 2·d_ε), else translation
/// or rotation by its turn (MatchOptions::translation_angle_deg_). Private to matching.
#include "vecsym/matching.h"

namespace vecsym {

/// Sets m.type_; false when the match belongs to no space that is looked for. `eps`: d_ε in user
/// units.
bool classify(Match& m, bool mirrored, bool with_scale, double eps, const MatchOptions& options);

}  // namespace vecsym
