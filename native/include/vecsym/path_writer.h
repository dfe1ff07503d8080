#pragma once
/// Geom::PathVector ─► SVG path data (SVG 1.1 §8.3), the text lib2geom's
/// `Geom::write_svg_path(paths, precision, false, shorthands)` gives, byte for byte, in a tenth of
/// its time: lib2geom formats every coordinate through an std::ostringstream and copies it out
/// (that way the 35 arrangement paths of the wreath's report take 79 M instructions, this 17 M).
/// lib2geom still walks the curves (PathSink::feed), so every curve type is written as it would.
#include <string>

#include <2geom/pathvector.h>

namespace vecsym {

/// Path data for `paths`: coordinates with `precision` significant digits (printf's %.Ng),
/// one space between commands and numbers, every command written out (never implicit).
/// With `shorthands`, H, V, S and T are used where lib2geom uses them: within 10^−precision.
/// Precondition: precision ≥ 1 (lib2geom's "exact" mode, precision < 0, is not reproduced).
std::string write_path_data(const Geom::PathVector& paths, int precision, bool shorthands = true);

}  // namespace vecsym
