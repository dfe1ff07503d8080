/// The basic shapes as paths, following the equivalent path data each one is defined by
/// (SVG 1.1 §9.2–9.7, SVG 2 §10.2–10.7), and `path` through svg_path_data.h.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <2geom/elliptical-arc.h>

#include "svg_path_data.h"
#include "svg_shapes.h"
#include "svg_viewport.h"
#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym::svg {

namespace {

using Geom::Path;
using Geom::Point;

/// A length attribute, or nullopt when missing or unreadable (the caller applies the default).
std::optional<double> length(pugi::xml_node e, const char* name, Axis axis, const ViewportSize& vp) {
  pugi::xml_attribute a = e.attribute(name);
  if (!a) return std::nullopt;
  return parse_length(a.value(), axis, vp);
}

double length_or(pugi::xml_node e, const char* name, Axis axis, const ViewportSize& vp, double fallback) {
  return length(e, name, axis, vp).value_or(fallback);
}

bool all_finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

/// rx/ry of a rect or ellipse: a valid non-negative length, or nullopt for "auto" (missing,
/// "auto", negative or unreadable: SVG 2 §10.2 treats an invalid value as auto).
std::optional<double> radius(pugi::xml_node e, const char* name, Axis axis, const ViewportSize& vp) {
  auto r = length(e, name, axis, vp);
  if (r && std::isnan(*r)) return r;
  if (r && *r < 0) return std::nullopt;
  return r;
}

/// Four quarter arcs, starting at (cx + rx, cy) and running in the positive angle direction
/// (SVG 2 §10.3, §10.4).
Path ellipse_path(double cx, double cy, double rx, double ry) {
  Path p(Point(cx + rx, cy));
  p.appendNew<Geom::EllipticalArc>(rx, ry, 0.0, false, true, Point(cx, cy + ry));
  p.appendNew<Geom::EllipticalArc>(rx, ry, 0.0, false, true, Point(cx - rx, cy));
  p.appendNew<Geom::EllipticalArc>(rx, ry, 0.0, false, true, Point(cx, cy - ry));
  p.appendNew<Geom::EllipticalArc>(rx, ry, 0.0, false, true, Point(cx + rx, cy));
  p.close();
  return p;
}

ShapeGeometry rect(pugi::xml_node e, const ViewportSize& vp) {
  ShapeGeometry g;
  const double x = length_or(e, "x", Axis::kX, vp, 0), y = length_or(e, "y", Axis::kY, vp, 0);
  const auto w = length(e, "width", Axis::kX, vp), h = length(e, "height", Axis::kY, vp);
  auto rx = radius(e, "rx", Axis::kX, vp), ry = radius(e, "ry", Axis::kY, vp);
  if (!w || !h) return g;  // width/height auto or unreadable: zero, not rendered
  // SVG 2 §10.2: one of rx/ry auto takes the other; both auto is 0; then clamp to half the side.
  if (!rx && !ry) rx = ry = 0.0;
  if (!rx) rx = ry;
  if (!ry) ry = rx;
  if (!all_finite({x, y, *w, *h, *rx, *ry})) {
    g.non_finite_ = true;
    return g;
  }
  if (*w <= 0 || *h <= 0) return g;  // SVG 1.1 §9.2: a zero width or height disables rendering
  const double rxc = std::min(*rx, *w / 2), ryc = std::min(*ry, *h / 2);
  if (rxc <= 0 || ryc <= 0) {
    Path p(Point(x, y));
    p.appendNew<Geom::LineSegment>(Point(x + *w, y));
    p.appendNew<Geom::LineSegment>(Point(x + *w, y + *h));
    p.appendNew<Geom::LineSegment>(Point(x, y + *h));
    p.close();
    g.paths_.push_back(p);
    return g;
  }
  // SVG 2 §10.2 step list; straight parts of zero length (rx = w/2, ry = h/2) are left out.
  Path p(Point(x + rxc, y));
  if (*w > 2 * rxc) p.appendNew<Geom::LineSegment>(Point(x + *w - rxc, y));
  p.appendNew<Geom::EllipticalArc>(rxc, ryc, 0.0, false, true, Point(x + *w, y + ryc));
  if (*h > 2 * ryc) p.appendNew<Geom::LineSegment>(Point(x + *w, y + *h - ryc));
  p.appendNew<Geom::EllipticalArc>(rxc, ryc, 0.0, false, true, Point(x + *w - rxc, y + *h));
  if (*w > 2 * rxc) p.appendNew<Geom::LineSegment>(Point(x + rxc, y + *h));
  p.appendNew<Geom::EllipticalArc>(rxc, ryc, 0.0, false, true, Point(x, y + *h - ryc));
  if (*h > 2 * ryc) p.appendNew<Geom::LineSegment>(Point(x, y + ryc));
  p.appendNew<Geom::EllipticalArc>(rxc, ryc, 0.0, false, true, Point(x + rxc, y));
  p.close();
  g.paths_.push_back(p);
  return g;
}

ShapeGeometry circle(pugi::xml_node e, const ViewportSize& vp) {
  ShapeGeometry g;
  const double cx = length_or(e, "cx", Axis::kX, vp, 0), cy = length_or(e, "cy", Axis::kY, vp, 0);
  const double r = length_or(e, "r", Axis::kDiagonal, vp, 0);
  if (!all_finite({cx, cy, r})) {
    g.non_finite_ = true;
    return g;
  }
  if (r > 0) g.paths_.push_back(ellipse_path(cx, cy, r, r));  // r <= 0 disables rendering
  return g;
}

ShapeGeometry ellipse(pugi::xml_node e, const ViewportSize& vp) {
  ShapeGeometry g;
  const double cx = length_or(e, "cx", Axis::kX, vp, 0), cy = length_or(e, "cy", Axis::kY, vp, 0);
  auto rx = radius(e, "rx", Axis::kX, vp), ry = radius(e, "ry", Axis::kY, vp);
  // SVG 2 §10.4: an auto radius takes the other one.
  if (!rx) rx = ry;
  if (!ry) ry = rx;
  if (!rx || !ry) return g;
  if (!all_finite({cx, cy, *rx, *ry})) {
    g.non_finite_ = true;
    return g;
  }
  if (*rx > 0 && *ry > 0) g.paths_.push_back(ellipse_path(cx, cy, *rx, *ry));
  return g;
}

ShapeGeometry line(pugi::xml_node e, const ViewportSize& vp) {
  ShapeGeometry g;
  const double x1 = length_or(e, "x1", Axis::kX, vp, 0), y1 = length_or(e, "y1", Axis::kY, vp, 0);
  const double x2 = length_or(e, "x2", Axis::kX, vp, 0), y2 = length_or(e, "y2", Axis::kY, vp, 0);
  if (!all_finite({x1, y1, x2, y2})) {
    g.non_finite_ = true;
    return g;
  }
  Path p(Point(x1, y1));
  p.appendNew<Geom::LineSegment>(Point(x2, y2));
  g.paths_.push_back(p);
  return g;
}

/// polyline and polygon (SVG 1.1 §9.6–9.7): an odd coordinate count or a syntax error is
/// rendered up to the error, like path data.
ShapeGeometry poly(pugi::xml_node e, bool closed) {
  ShapeGeometry g;
  std::vector<double> v;
  g.bad_data_ = !parse_number_list(e.attribute("points").value(), v);
  if (v.size() % 2 != 0) {
    g.bad_data_ = true;
    v.pop_back();
  }
  if (v.empty()) return g;
  if (!std::all_of(v.begin(), v.end(), [](double c) { return std::isfinite(c); })) {
    g.non_finite_ = true;
    return g;
  }
  Path p(Point(v[0], v[1]));
  for (std::size_t i = 2; i + 1 < v.size(); i += 2) p.appendNew<Geom::LineSegment>(Point(v[i], v[i + 1]));
  if (closed) p.close();
  g.paths_.push_back(p);
  return g;
}

ShapeGeometry path(pugi::xml_node e) {
  ShapeGeometry g;
  g.paths_ = parse_path_data(e.attribute("d").value(), &g.bad_data_);
  return g;
}

}  // namespace

bool is_shape(std::string_view name) {
  return name == "path" || name == "rect" || name == "circle" || name == "ellipse" || name == "line" ||
         name == "polyline" || name == "polygon";
}

ShapeGeometry shape_geometry(pugi::xml_node element, const ViewportSize& viewport) {
  const std::string_view name = local_name(element);
  if (name == "path") return path(element);
  if (name == "rect") return rect(element, viewport);
  if (name == "circle") return circle(element, viewport);
  if (name == "ellipse") return ellipse(element, viewport);
  if (name == "line") return line(element, viewport);
  if (name == "polyline") return poly(element, false);
  if (name == "polygon") return poly(element, true);
  return {};
}

}  // namespace vecsym::svg

namespace vecsym {

Geom::PathVector element_geometry(pugi::xml_node element, bool* bad_data) {
  // Percentages refer to the nearest enclosing viewport: its viewBox, else its width/height.
  svg::ViewportSize viewport;
  for (pugi::xml_node p = element.parent(); p && p.type() == pugi::node_element; p = p.parent()) {
    if (local_name(p) != "svg") continue;
    if (const auto box = svg::parse_viewbox(p.attribute("viewBox").value())) {
      viewport = {(*box)[2], (*box)[3]};
    } else {
      const svg::ViewportSize fallback;
      viewport.width_ = svg::parse_length(p.attribute("width").value(), svg::Axis::kX, fallback).value_or(100);
      viewport.height_ = svg::parse_length(p.attribute("height").value(), svg::Axis::kY, fallback).value_or(100);
    }
    break;
  }
  svg::ShapeGeometry geometry = svg::shape_geometry(element, viewport);
  if (bad_data) *bad_data = geometry.bad_data_;
  return std::move(geometry.paths_);
}

}  // namespace vecsym
