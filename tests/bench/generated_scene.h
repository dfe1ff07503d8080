#pragma once
/// The SVG of a generated benchmark scene (layout: scene_layout.h). Each tile holds one
/// arrangement, cycling through a ring of leaves, hearts on a drawn sine stem, growing drops on
/// a spiral, a row of stars and mirrored pairs of ferns along a drawn S curve, written in
/// several encodings (paths, transform attributes, <use>, nested groups).
#include <string>

namespace vecsym::bench {

/// The scene with `n` elements (deterministic for a given n).
std::string generated_svg(int n);

}  // namespace vecsym::bench
