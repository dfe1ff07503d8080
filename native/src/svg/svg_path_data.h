#pragma once
/// SVG path data (`d`, SVG 1.1 §8.3) read by lib2geom's parser, the one Inkscape uses.
#include <string_view>

#include <2geom/pathvector.h>

namespace vecsym::svg {

/// Parse path data into subpaths, one per moveto, in source order (a lone moveto gives an empty
/// subpath, so indices match the source). On an error the geometry up to the last complete
/// command before it is returned and `*bad_data` is set (SVG 1.1 §F.2 "render up to the error").
/// Elliptical arcs with a zero radius become line segments (SVG 1.1 §F.6.2). A subpath with a
/// number too large for a double comes back as one point at infinity (non-finite geometry).
Geom::PathVector parse_path_data(std::string_view d, bool* bad_data);

}  // namespace vecsym::svg
