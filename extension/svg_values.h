#pragma once
/// Numbers, points and paths as text in attribute values vecsym writes (fixed precision, so the
/// output is deterministic and readable).
#include <string>
#include <vector>

#include <2geom/path.h>

#include "vecsym/geometry.h"

namespace vecsym {

/// At most 4 decimals, trailing zeros dropped, no "-0".
std::string format_number(double value);
/// "x y".
std::string format_point(Point p);
/// "matrix(a,b,c,d,e,f)".
std::string format_matrix(const Affine& m);
/// SVG path data of one path (lib2geom's writer, 6 significant digits).
std::string format_path(const Geom::Path& path);
/// Words joined by `separator`.
std::string join(const std::vector<std::string>& words, const char* separator = " ");

}  // namespace vecsym
