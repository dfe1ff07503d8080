#pragma once
/// Smooth paths through point sequences (arrangement paths, un-warped curves).
#include <vector>

#include <2geom/path.h>

#include "vecsym/geometry.h"

namespace vecsym {

/// Uniform Catmull-Rom spline through `points` as cubic Béziers (C1, interpolating; the end
/// tangents use the end points twice). Needs at least two points.
Geom::Path catmull_rom_path(const std::vector<Point>& points, bool closed);

}  // namespace vecsym
