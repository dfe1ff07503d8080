#pragma once
/// Geometry of the basic shapes and paths in their own user space (SVG 1.1 §8 "Paths",
/// §9 "Basic Shapes"; SVG 2 §10 for rx/ry "auto").
#include <2geom/pathvector.h>
#include <pugixml.hpp>

#include "svg_values.h"

namespace vecsym::svg {

struct ShapeGeometry {
  Geom::PathVector paths_;   ///< one entry per subpath, in source order (may hold empty subpaths)
  bool bad_data_ = false;    ///< path data or points had an error (geometry before it is kept)
  bool non_finite_ = false;  ///< an attribute was infinite or NaN: paths_ is empty
};

/// Geometry of `element` if it is path, rect, circle, ellipse, line, polyline or polygon (by
/// local name); empty for anything else. Percentages refer to `viewport`.
ShapeGeometry shape_geometry(pugi::xml_node element, const ViewportSize& viewport);

/// True for the element names shape_geometry draws.
bool is_shape(std::string_view local_name);

}  // namespace vecsym::svg
