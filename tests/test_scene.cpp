/// Scene stage: path grammar (SVG 1.1 §8.3), basic shapes (§9), transforms and viewports
/// (§7), use/symbol (§5.6), what is skipped, --id selection, limits and hostile input.
#include <catch2/catch.hpp>

#include <2geom/bezier-curve.h>
#include <2geom/elliptical-arc.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scene_fixture.h"
#include "vecsym/scene.h"

using namespace vecsym;
using test::scan_svg;

namespace {

/// element_geometry of the first element of `body` (wrapped in an svg root).
struct Parsed {
  Document document;
  Geom::PathVector paths;
  bool bad = false;
};

Parsed geometry(std::string_view body) {
  Parsed p{test::load_ok(test::svg_document(body)), {}, false};
  p.paths = element_geometry(p.document.root().first_child(), &p.bad);
  return p;
}

Geom::PathVector path_data(std::string_view d, bool* bad = nullptr) {
  Parsed p = geometry("<path d='" + std::string(d) + "'/>");
  if (bad) *bad = p.bad;
  return p.paths;
}

void check_point(Point got, Point expected, double margin = 1e-9) {
  INFO("got (" << got[0] << ", " << got[1] << ") expected (" << expected[0] << ", " << expected[1] << ")");
  CHECK(got[0] == Approx(expected[0]).margin(margin));
  CHECK(got[1] == Approx(expected[1]).margin(margin));
}

void check_bbox(const Geom::OptRect& box, double x0, double y0, double x1, double y1) {
  REQUIRE(box);
  check_point(box->min(), {x0, y0}, 1e-6);
  check_point(box->max(), {x1, y1}, 1e-6);
}

template <class T>
const T* as(const Geom::Curve& c) {
  return dynamic_cast<const T*>(&c);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------- path data

TEST_CASE("path: arc flags without separators") {
  bool bad = true;
  const auto pv = path_data("M0 0 a1 1 0 011 1", &bad);
  CHECK_FALSE(bad);
  REQUIRE(pv.size() == 1);
  REQUIRE(pv[0].size_default() == 1);
  const auto* arc = as<Geom::EllipticalArc>(pv[0][0]);
  REQUIRE(arc);
  CHECK_FALSE(arc->largeArc());
  CHECK(arc->sweep());
  check_point(arc->finalPoint(), {1, 1});
  // Quarter circle of radius 1 centred at (0, 1) (sweep = positive angle direction).
  check_point(arc->center(), {0, 1});
  // Flags packed with the end point, large arc set.
  const auto packed = path_data("M0 0a2 2 0 1 0 4 0A2,2,0,1,1,0,0");
  REQUIRE(packed[0].size_default() == 2);
  CHECK(as<Geom::EllipticalArc>(packed[0][0])->largeArc());
  CHECK_FALSE(as<Geom::EllipticalArc>(packed[0][0])->sweep());
}

TEST_CASE("path: numbers 1e-3, -.5.5 and signs as separators") {
  const auto pv = path_data("M1e-3-.5.5 1L2E1,3e+0");
  REQUIRE(pv.size() == 1);
  check_point(pv[0].initialPoint(), {0.001, -0.5});
  REQUIRE(pv[0].size_default() == 2);  // implicit lineto after the moveto, then L
  check_point(pv[0][0].finalPoint(), {0.5, 1});
  check_point(pv[0][1].finalPoint(), {20, 3});
}

TEST_CASE("path: implicit repeated commands, absolute and relative") {
  auto pv = path_data("M0 0 L1 1 2 2 3 3");
  REQUIRE(pv[0].size_default() == 3);
  check_point(pv[0].finalPoint(), {3, 3});
  pv = path_data("m1 1 2 2 3 3");  // relative moveto: the pairs after it are relative linetos
  REQUIRE(pv[0].size_default() == 2);
  check_point(pv[0].initialPoint(), {1, 1});
  check_point(pv[0][0].finalPoint(), {3, 3});
  check_point(pv[0][1].finalPoint(), {6, 6});
  pv = path_data("M10 10 l5 0 L 0 0 l 1 1");
  check_point(pv[0][0].finalPoint(), {15, 10});
  check_point(pv[0][1].finalPoint(), {0, 0});
  check_point(pv[0][2].finalPoint(), {1, 1});
}

TEST_CASE("path: H, V, h, v and Z") {
  const auto pv = path_data("M0 0 H5 V5 h-5 Z");
  REQUIRE(pv.size() == 1);
  CHECK(pv[0].closed());
  REQUIRE(pv[0].size_closed() == 4);
  check_point(pv[0][1].finalPoint(), {5, 5});
  check_point(pv[0][2].finalPoint(), {0, 5});
  const auto v = path_data("M1 1 v3 h2 V0");
  check_point(v[0][0].finalPoint(), {1, 4});
  check_point(v[0][1].finalPoint(), {3, 4});
  check_point(v[0][2].finalPoint(), {3, 0});
}

TEST_CASE("path: S reflects the previous cubic control point") {
  const auto pv = path_data("M0 0 C 1 1 2 1 3 0 S 5 -1 6 0");
  REQUIRE(pv[0].size_default() == 2);
  const auto* second = as<Geom::CubicBezier>(pv[0][1]);
  REQUIRE(second);
  check_point((*second)[1], {4, -1});
  check_point((*second)[2], {5, -1});
  // s after a non-curve: the first control point is the current point.
  const auto plain = path_data("M0 0 L 1 0 s 1 1 2 0");
  const auto* c = as<Geom::CubicBezier>(plain[0][1]);
  REQUIRE(c);
  check_point((*c)[1], {1, 0});
  check_point((*c)[3], {3, 0});
}

TEST_CASE("path: Q, q and T reflect the quadratic control point") {
  const auto pv = path_data("M0 0 Q 1 1 2 0 T 4 0 t 2 0");
  REQUIRE(pv[0].size_default() == 3);
  const auto* t = as<Geom::QuadraticBezier>(pv[0][1]);
  REQUIRE(t);
  check_point((*t)[1], {3, -1});
  const auto* t2 = as<Geom::QuadraticBezier>(pv[0][2]);
  REQUIRE(t2);
  check_point((*t2)[1], {5, 1});
  check_point((*t2)[2], {6, 0});
  const auto q = path_data("M1 1 q 1 1 2 0");
  check_point((*as<Geom::QuadraticBezier>(q[0][0]))[1], {2, 2});
  check_point(q[0].finalPoint(), {3, 1});
}

TEST_CASE("path: after Z the next subpath starts at the closed subpath's start") {
  const auto pv = path_data("M0 0 L 1 0 L 1 1 Z l 2 2");
  REQUIRE(pv.size() == 2);
  check_point(pv[1].initialPoint(), {0, 0});
  check_point(pv[1].finalPoint(), {2, 2});
}

TEST_CASE("path: errors keep every complete command before them") {
  bool bad = false;
  auto pv = path_data("M0 0 L 10 0 L 10 10 X 5 5", &bad);
  CHECK(bad);
  REQUIRE(pv.size() == 1);
  CHECK(pv[0].size_default() == 2);
  check_point(pv[0].finalPoint(), {10, 10});

  pv = path_data("M0 0 L 10 0 20 0 30", &bad);  // incomplete repetition at the end
  CHECK(bad);
  REQUIRE(pv.size() == 1);
  CHECK(pv[0].size_default() == 2);

  pv = path_data("M 0 0 L 10 10 M", &bad);
  CHECK(bad);
  REQUIRE(pv.size() >= 1);
  CHECK(pv[0].size_default() == 1);

  pv = path_data("M0 0 L 1e-3 -.5.5", &bad);
  CHECK(bad);
  REQUIRE(pv[0].size_default() == 1);
  check_point(pv[0].finalPoint(), {0.001, -0.5});

  pv = path_data("M0 0 C 1 1 2 2 3 3 C 4 4", &bad);
  CHECK(bad);
  CHECK(pv[0].size_default() == 1);

  pv = path_data("M0 0 A 1 1 0 2 1 5 5", &bad);  // a flag must be 0 or 1
  CHECK(bad);
  CHECK(pv[0].size_default() == 0);

  pv = path_data("L 1 1", &bad);  // must start with a moveto
  CHECK(bad);
  CHECK(pv.empty());

  pv = path_data("M 0 0 L 1 1 Z 3", &bad);
  CHECK(bad);
  REQUIRE(pv.size() == 1);
  CHECK(pv[0].closed());

  pv = path_data("", &bad);
  CHECK_FALSE(bad);
  CHECK(pv.empty());
}

TEST_CASE("path: degenerate arcs") {
  // Zero radius: a straight line (SVG 1.1 §F.6.2).
  auto pv = path_data("M 0 0 A 0 5 0 0 1 5 5");
  REQUIRE(pv[0].size_default() == 1);
  CHECK(as<Geom::LineSegment>(pv[0][0]) != nullptr);
  check_point(pv[0].finalPoint(), {5, 5});
  // Same end points: the arc is omitted.
  pv = path_data("M 0 0 A 5 5 0 0 1 0 0 L 1 1");
  REQUIRE(pv[0].size_default() == 1);
  check_point(pv[0].finalPoint(), {1, 1});
  // Radii too small are scaled up (SVG 1.1 §F.6.6): a half circle of radius 5.
  pv = path_data("M 0 0 A 1 1 0 0 1 10 0");
  const auto* arc = as<Geom::EllipticalArc>(pv[0][0]);
  REQUIRE(arc);
  CHECK(arc->ray(Geom::X) == Approx(5));
}

TEST_CASE("scene: lone movetos are dropped but subpath numbers follow the source") {
  const auto scene = scan_svg("<path d='M 5 5 M 0 0 L 1 1 M 7 7 M 0 0 L 0 0 M 2 2 L 3 3'/>");
  REQUIRE(scene.curves_.size() == 2);
  CHECK(scene.curves_[0].subpath_ == 1);
  CHECK(scene.curves_[1].subpath_ == 4);
  CHECK(scene.curves_[0].node_ == 0);
  CHECK(scene.curves_[1].node_ == 0);
  CHECK(scene.nodes_.size() == 1);
}

TEST_CASE("scene: bad path data is counted and the part before it used") {
  const auto scene = scan_svg("<path d='M0 0 L 10 0 L 10 10 oops'/><path d='M0 0 L 1 1'/>");
  CHECK(scene.skipped_.bad_path_data_ == 1);
  REQUIRE(scene.curves_.size() == 2);
  CHECK(scene.curves_[0].path_.size_default() == 2);
}

TEST_CASE("path: a million segments") {
  std::string d = "M0 0";
  d.reserve(6'000'000);
  for (int i = 0; i < 1'000'000; ++i) d += (i % 2) ? " l1 0" : " l0 1";
  const auto scene = scan_svg("<path d='" + d + "'/>");
  REQUIRE(scene.curves_.size() == 1);
  CHECK(scene.curves_[0].path_.size_default() == 1'000'000);
  check_bbox(scene.bbox_, 0, 0, 500'000, 500'000);
}

// ---------------------------------------------------------------- shapes

TEST_CASE("rect without rounding") {
  const auto p = geometry("<rect x='1' y='2' width='10' height='5'/>").paths;
  REQUIRE(p.size() == 1);
  CHECK(p[0].closed());
  CHECK(p[0].size_closed() == 4);
  check_bbox(p.boundsExact(), 1, 2, 11, 7);
  check_point(p[0].initialPoint(), {1, 2});
}

TEST_CASE("rect rx/ry: auto rules and clamping") {
  auto corner = [](std::string_view attrs) {
    const auto p = geometry("<rect width='20' height='10' " + std::string(attrs) + "/>").paths;
    REQUIRE(p.size() == 1);
    const Geom::EllipticalArc* arc = nullptr;
    for (std::size_t i = 0; i < p[0].size_default() && !arc; ++i) arc = as<Geom::EllipticalArc>(p[0][i]);
    REQUIRE(arc);
    return std::pair<double, double>(arc->ray(Geom::X), arc->ray(Geom::Y));
  };
  CHECK(corner("rx='2'") == std::pair(2.0, 2.0));         // ry auto takes rx
  CHECK(corner("ry='3'") == std::pair(3.0, 3.0));         // rx auto takes ry
  CHECK(corner("rx='2' ry='4'") == std::pair(2.0, 4.0));
  CHECK(corner("rx='30'") == std::pair(10.0, 5.0));       // each clamped to half its side
  CHECK(corner("rx='4' ry='-1'") == std::pair(4.0, 4.0)); // negative is invalid: auto
  CHECK(corner("rx='auto' ry='3'") == std::pair(3.0, 3.0));
  // Full rounding leaves no straight parts: four arcs.
  const auto pill = geometry("<rect width='20' height='10' rx='10' ry='5'/>").paths;
  CHECK(pill[0].size_default() == 4);
  check_bbox(pill.boundsExact(), 0, 0, 20, 10);
  // Rounded rect with straight parts: four arcs and four lines, same bounding box.
  const auto rounded = geometry("<rect x='5' y='5' width='20' height='10' rx='2'/>").paths;
  CHECK(rounded[0].size_default() == 8);
  check_bbox(rounded.boundsExact(), 5, 5, 25, 15);
  // rx='0' and ry given: no rounding.
  CHECK(geometry("<rect width='20' height='10' rx='0' ry='3'/>").paths[0].size_closed() == 4);
}

TEST_CASE("rect: zero, negative or missing sizes draw nothing, and units convert at 96 dpi") {
  CHECK(geometry("<rect width='0' height='5'/>").paths.empty());
  CHECK(geometry("<rect width='-3' height='5'/>").paths.empty());
  CHECK(geometry("<rect width='3'/>").paths.empty());
  CHECK(geometry("<rect width='junk' height='5'/>").paths.empty());
  check_bbox(geometry("<rect width='1in' height='2.54cm'/>").paths.boundsExact(), 0, 0, 96, 96);
  check_bbox(geometry("<rect width='25.4mm' height='72pt'/>").paths.boundsExact(), 0, 0, 96, 96);
  // Percentages refer to the viewport (here the root viewBox 200 × 100).
  Parsed p{test::load_ok(test::svg_document("<rect width='50%' height='50%'/>", "viewBox='0 0 200 100'")), {}, false};
  check_bbox(element_geometry(p.document.root().first_child()).boundsExact(), 0, 0, 100, 50);
}

TEST_CASE("circle and ellipse are elliptical arcs") {
  const auto c = geometry("<circle cx='10' cy='20' r='5'/>").paths;
  REQUIRE(c.size() == 1);
  CHECK(c[0].closed());
  REQUIRE(c[0].size_default() == 4);
  for (const auto& curve : c[0]) {
    const auto* arc = as<Geom::EllipticalArc>(curve);
    REQUIRE(arc);
    check_point(arc->center(), {10, 20});
    CHECK(arc->ray(Geom::X) == Approx(5));
  }
  check_point(c[0].initialPoint(), {15, 20});
  check_point(c[0][0].finalPoint(), {10, 25});  // positive angle direction first
  check_bbox(c.boundsExact(), 5, 15, 15, 25);
  CHECK(geometry("<circle r='0'/>").paths.empty());
  CHECK(geometry("<circle r='-1'/>").paths.empty());

  check_bbox(geometry("<ellipse cx='0' cy='0' rx='4' ry='2'/>").paths.boundsExact(), -4, -2, 4, 2);
  check_bbox(geometry("<ellipse rx='3'/>").paths.boundsExact(), -3, -3, 3, 3);  // ry auto
  check_bbox(geometry("<ellipse ry='2'/>").paths.boundsExact(), -2, -2, 2, 2);  // rx auto
  CHECK(geometry("<ellipse rx='0' ry='2'/>").paths.empty());
  CHECK(geometry("<ellipse/>").paths.empty());
}

TEST_CASE("line, polyline and polygon") {
  const auto l = geometry("<line x1='1' y1='2' x2='3' y2='4'/>").paths;
  REQUIRE(l.size() == 1);
  CHECK_FALSE(l[0].closed());
  REQUIRE(l[0].size_default() == 1);
  check_point(l[0].finalPoint(), {3, 4});

  const auto pl = geometry("<polyline points='0,0 10,0 10,10'/>").paths;
  REQUIRE(pl.size() == 1);
  CHECK_FALSE(pl[0].closed());
  CHECK(pl[0].size_default() == 2);

  const auto pg = geometry("<polygon points='0 0,10 0 10 10'/>").paths;
  REQUIRE(pg.size() == 1);
  CHECK(pg[0].closed());
  CHECK(pg[0].size_closed() == 3);

  Parsed odd = geometry("<polyline points='0,0 10,0 10'/>");
  CHECK(odd.bad);
  CHECK(odd.paths[0].size_default() == 1);
  Parsed junk = geometry("<polygon points='0,0 10,0 x 10,10'/>");
  CHECK(junk.bad);
  CHECK(junk.paths[0].size_closed() == 2);
}

TEST_CASE("scene: every shape kind contributes, in document order") {
  const auto scene = scan_svg(
      "<path id='a' d='M0 0 L 1 0'/><rect id='b' width='1' height='1'/><circle id='c' r='1'/>"
      "<ellipse id='d' rx='1' ry='2'/><line id='e' x2='1'/><polyline id='f' points='0 0 1 1'/>"
      "<polygon id='g' points='0 0 1 1 1 0'/>");
  REQUIRE(scene.nodes_.size() == 7);
  std::string ids;
  for (const auto& n : scene.nodes_) ids += n.id_;
  CHECK(ids == "abcdefg");
  REQUIRE(scene.curves_.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) CHECK(scene.curves_[i].node_ == i);
}

TEST_CASE("sodipodi:type arcs and Inkscape shapes are read from their d") {
  const auto scene = scan_svg(
      "<path sodipodi:type='arc' sodipodi:cx='100' sodipodi:cy='100' sodipodi:rx='50' sodipodi:ry='50' "
      "d='M 10 0 A 10 10 0 0 1 0 10'/>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 0, 0, 10, 10);
}

// ---------------------------------------------------------------- transforms and viewports

TEST_CASE("nested transforms compose from the element up to the root") {
  const auto scene = scan_svg(
      "<g transform='translate(10 0)'><g transform='scale(2)'>"
      "<rect id='r' x='1' y='1' width='1' height='1' transform='rotate(90)'/></g></g>");
  REQUIRE(scene.curves_.size() == 1);
  // rotate(90): (1..2, 1..2) -> (-2..-1, 1..2); scale(2): (-4..-2, 2..4); translate: (6..8, 2..4).
  check_bbox(scene.bbox_, 6, 2, 8, 4);
  check_point(Point(1, 1) * scene.nodes_[0].to_root_, {8, 2});
  CHECK_FALSE(scene.nodes_[0].through_use_);
}

TEST_CASE("an invalid transform is ignored, not the element") {
  const auto scene = scan_svg("<rect width='1' height='1' transform='translate(5,'/>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 0, 0, 1, 1);
}

TEST_CASE("the root viewBox is reported but not applied") {
  const auto scene = scan(test::load_ok(test::svg_document(
      "<rect x='1' y='2' width='3' height='4'/>", "width='1000' height='1000' viewBox='0 0 10 20'")));
  check_bbox(scene.bbox_, 1, 2, 4, 6);
  CHECK(scene.size_ == Approx(5));
  REQUIRE(scene.viewbox_);
  CHECK(*scene.viewbox_ == std::array<double, 4>{0, 0, 10, 20});
  CHECK_FALSE(scan_svg("<rect width='1' height='1'/>").viewbox_);
}

TEST_CASE("nested svg: x/y and viewBox with preserveAspectRatio") {
  auto box = [](std::string_view attrs) {
    return scan_svg("<svg " + std::string(attrs) + "><rect width='10' height='10'/></svg>").bbox_;
  };
  check_bbox(box("x='10' y='20'"), 10, 20, 20, 30);
  check_bbox(box("x='10' y='20' width='100' height='100' viewBox='0 0 10 10'"), 10, 20, 110, 120);
  check_bbox(box("width='200' height='100' viewBox='0 0 10 10'"), 50, 0, 150, 100);  // xMidYMid meet
  check_bbox(box("width='200' height='100' viewBox='0 0 10 10' preserveAspectRatio='xMinYMin'"), 0, 0, 100, 100);
  check_bbox(box("width='200' height='100' viewBox='0 0 10 10' preserveAspectRatio='xMaxYMax meet'"), 100, 0,
             200, 100);
  check_bbox(box("width='200' height='100' viewBox='0 0 10 10' preserveAspectRatio='none'"), 0, 0, 200, 100);
  check_bbox(box("width='200' height='100' viewBox='0 0 10 10' preserveAspectRatio='xMidYMid slice'"), 0, -50,
             200, 150);
  check_bbox(box("width='20' height='20' viewBox='5 5 10 10'"), -10, -10, 10, 10);
  CHECK(scan_svg("<svg width='0' height='10'><rect width='10' height='10'/></svg>").curves_.empty());
}

TEST_CASE("singular and non-finite transforms draw nothing and are counted") {
  for (const char* t : {"scale(0)", "matrix(1 2 2 4 0 0)", "scale(1e999)", "translate(1e999)", "scale(0 1)"}) {
    INFO(t);
    const auto scene = scan_svg("<g transform='" + std::string(t) + "'><rect width='1' height='1'/></g>"
                                "<rect x='5' width='1' height='1'/>");
    CHECK(scene.curves_.size() == 1);
    CHECK(scene.skipped_.non_finite_ == 1);
    check_bbox(scene.bbox_, 5, 0, 6, 1);
  }
  // Finite transform, finite geometry, overflowing product.
  const auto overflow = scan_svg("<rect width='1e300' height='1e300' transform='scale(1e300)'/>");
  CHECK(overflow.curves_.empty());
  CHECK(overflow.skipped_.non_finite_ == 1);
}

TEST_CASE("NaN and infinite coordinates are ignored and counted") {
  const auto scene = scan_svg(
      "<path d='M 1e999 0 L 1 1'/><path d='M 0 0 L 1 1 M 1e999 5 L 2 2'/>"
      "<rect width='1e999' height='1'/><circle r='1e999'/><line x2='-1e999'/>"
      "<polygon points='0 0 1e999 0 1 1'/><path d='M 1e999 0 l -1e999 0 l 1 1'/>"
      "<rect width='nan' height='1'/><path d='M nan 0 L 1 1'/>");
  for (const auto& c : scene.curves_) CHECK(std::isfinite(c.path_.boundsExact()->width()));
  CHECK(scene.skipped_.non_finite_ == 7);
  REQUIRE(scene.curves_.size() == 1);  // the finite subpath of the second path
  CHECK(scene.curves_[0].subpath_ == 0);
  check_bbox(scene.bbox_, 0, 0, 1, 1);
  CHECK(scene.skipped_.bad_path_data_ >= 1);  // "nan" is not a number in path data
}

TEST_CASE("overflowing numbers: only their subpath is dropped, numbering stays the source's") {
  const auto scene = scan_svg("<path d='M 0 0 L 1 1 Z l 1e999 0 l -1e999 1 M 2 2 L 3 3 M 1 1 L 2e400 0'/>");
  CHECK(scene.skipped_.non_finite_ == 1);
  CHECK(scene.skipped_.bad_path_data_ == 0);
  REQUIRE(scene.curves_.size() == 2);
  CHECK(scene.curves_[0].subpath_ == 0);
  CHECK(scene.curves_[1].subpath_ == 2);
  check_bbox(scene.bbox_, 0, 0, 3, 3);
}

TEST_CASE("numbers: -0 and tiny numbers are ordinary coordinates") {
  const auto scene = scan_svg("<path d='M -0 -0 L 1e-999 1 L 1 -0'/>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 0, 0, 1, 1);
}

TEST_CASE("10,000 nested groups: no stack overflow, transforms compose") {
  std::string body;
  for (int i = 0; i < 10000; ++i) body += "<g transform='translate(1 0)'>";
  body += "<rect width='1' height='1'/>";
  for (int i = 0; i < 10000; ++i) body += "</g>";
  const auto scene = scan_svg(body);
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 10000, 0, 10001, 1);
  ScanOptions shallow;
  shallow.max_depth_ = 100;
  const auto cut = scan_svg(body, shallow);
  CHECK(cut.curves_.empty());
  CHECK(cut.skipped_.not_rendered_ == 1);
}

// ---------------------------------------------------------------- use and symbol

TEST_CASE("use: href and xlink:href, x/y after the use's transform") {
  for (const char* attr : {"href", "xlink:href"}) {
    INFO(attr);
    const auto scene = scan_svg(std::string("<defs><rect id='r' width='1' height='1'/></defs>") + "<use id='u' " +
                                attr + "='#r' x='10' y='5' transform='scale(2)'/>");
    REQUIRE(scene.curves_.size() == 1);
    // p -> translate(10 5) -> scale(2)
    check_bbox(scene.bbox_, 20, 10, 22, 12);
    REQUIRE(scene.nodes_.size() == 1);
    CHECK(scene.nodes_[0].through_use_);
    CHECK(scene.nodes_[0].id_ == "u");
    CHECK(std::string(scene.nodes_[0].xml_.attribute("id").value()) == "r");
    CHECK(std::string(scene.nodes_[0].instance_.attribute("id").value()) == "u");
  }
  // Whitespace around the reference is ignored.
  CHECK(scan_svg("<defs><rect id='r' width='1' height='1'/></defs><use href=' #r\n'/>").curves_.size() == 1);
  // href wins over xlink:href (SVG 2).
  const auto both = scan_svg(
      "<defs><rect id='a' width='1' height='1'/><rect id='b' x='5' width='1' height='1'/></defs>"
      "<use href='#b' xlink:href='#a'/>");
  check_bbox(both.bbox_, 5, 0, 6, 1);
}

TEST_CASE("use of a drawn element draws it twice") {
  const auto scene = scan_svg("<rect id='r' width='1' height='1'/><use href='#r' x='3'/>");
  REQUIRE(scene.curves_.size() == 2);
  CHECK_FALSE(scene.nodes_[0].through_use_);
  CHECK(scene.nodes_[1].through_use_);
  CHECK(scene.nodes_[0].xml_ == scene.nodes_[1].xml_);
  check_bbox(scene.bbox_, 0, 0, 4, 1);
}

TEST_CASE("use of a group keeps the group's transform") {
  const auto scene = scan_svg(
      "<defs><g id='g' transform='translate(100 0)'><rect width='1' height='1'/><circle cx='5' r='1'/></g></defs>"
      "<use href='#g' y='10'/>");
  REQUIRE(scene.curves_.size() == 2);
  check_bbox(scene.bbox_, 100, 9, 106, 11);
}

TEST_CASE("use of a symbol: viewBox into the use's width and height") {
  const auto scene = scan_svg(
      "<symbol id='s' viewBox='0 0 10 10'><rect width='10' height='10'/></symbol>"
      "<use href='#s' x='5' y='5' width='100' height='100'/>");
  CHECK(scene.skipped_.not_rendered_ == 1);  // the symbol itself, outside use
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 5, 5, 105, 105);
  // Without width/height the viewport is 100% of the use's viewport.
  const auto full = scan(test::load_ok(test::svg_document(
      "<symbol id='s' viewBox='0 0 10 10'><rect width='10' height='10'/></symbol><use href='#s'/>",
      "viewBox='0 0 50 50'")));
  check_bbox(full.bbox_, 0, 0, 50, 50);
  // Without a viewBox no scaling.
  const auto plain = scan_svg("<symbol id='s'><rect width='3' height='3'/></symbol><use href='#s' x='1'/>");
  check_bbox(plain.bbox_, 1, 0, 4, 3);
}

TEST_CASE("use of a use: the outermost use is the instance") {
  const auto scene = scan_svg(
      "<defs><rect id='r' width='1' height='1'/><use id='u1' href='#r' x='10'/></defs>"
      "<use id='u2' href='#u1' y='10'/>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 10, 10, 11, 11);
  CHECK(scene.nodes_[0].id_ == "u2");
  CHECK(std::string(local_name(scene.nodes_[0].xml_)) == "rect");
}

TEST_CASE("use cycles and self-references are cut and counted") {
  SECTION("self") {
    const auto scene = scan_svg("<use id='u' href='#u'/><rect width='1' height='1'/>");
    CHECK(scene.curves_.size() == 1);
    CHECK(scene.skipped_.use_limit_ == 1);
  }
  SECTION("referencing its own ancestor") {
    const auto scene = scan_svg("<g id='g'><rect width='1' height='1'/><use href='#g' x='5'/></g>");
    CHECK(scene.curves_.size() == 1);  // the use is in error: it draws nothing
    CHECK(scene.skipped_.use_limit_ == 1);
  }
  SECTION("mutual") {
    const auto scene = scan_svg(
        "<defs><g id='a'><rect width='1' height='1'/><use href='#b'/></g><g id='b'><use href='#a'/></g></defs>"
        "<use href='#a'/>");
    CHECK(scene.curves_.size() == 1);
    CHECK(scene.skipped_.use_limit_ == 1);
  }
  SECTION("the root") {
    const auto scene = scan(test::load_ok(test::svg_document("<rect width='1' height='1'/><use href='#root'/>",
                                                              "id='root'")));
    CHECK(scene.curves_.size() == 1);
    CHECK(scene.skipped_.use_limit_ == 1);
  }
  SECTION("missing and external targets draw nothing") {
    const auto scene = scan_svg("<use href='#nothing'/><use href='other.svg#r'/><use/>");
    CHECK(scene.curves_.empty());
  }
}

TEST_CASE("use chains that multiply are bounded") {
  // Level k holds 10 uses of level k-1: 10^12 rects if nothing stopped it.
  std::string body = "<defs><rect id='l0' width='1' height='1'/>";
  for (int k = 1; k <= 12; ++k) {
    body += "<g id='l" + std::to_string(k) + "'>";
    for (int i = 0; i < 10; ++i)
      body += "<use href='#l" + std::to_string(k - 1) + "' x='" + std::to_string(i) + "'/>";
    body += "</g>";
  }
  body += "</defs><use href='#l12'/>";
  ScanOptions options;
  options.max_use_elements_ = 100'000;
  const auto scene = scan_svg(body, options);
  CHECK(scene.skipped_.use_limit_ > 0);
  CHECK(scene.curves_.size() > 1000);
  CHECK(scene.curves_.size() <= 100'000);
  // With the defaults it also stops (by the element budget of 1,000,000).
  const auto defaults = scan_svg(body);
  CHECK(defaults.skipped_.use_limit_ > 0);
}

TEST_CASE("use depth and curve limits") {
  std::string body = "<defs><rect id='u0' width='1' height='1'/>";
  for (int i = 1; i <= 40; ++i)
    body += "<use id='u" + std::to_string(i) + "' href='#u" + std::to_string(i - 1) + "'/>";
  body += "</defs><use href='#u40'/><use href='#u20'/>";
  const auto scene = scan_svg(body);  // default depth 32: only the shorter chain arrives
  CHECK(scene.curves_.size() == 1);
  CHECK(scene.skipped_.use_limit_ == 1);

  std::string many;
  for (int i = 0; i < 100; ++i) many += "<rect x='" + std::to_string(i * 2) + "' width='1' height='1'/>";
  ScanOptions options;
  options.max_curves_ = 10;
  const auto capped = scan_svg(many, options);
  CHECK(capped.curves_.size() == 10);
  CHECK(capped.skipped_.use_limit_ == 90);
}

// ---------------------------------------------------------------- what is skipped

TEST_CASE("display:none as attribute or style hides the subtree") {
  const auto scene = scan_svg(
      "<g display='none'><rect width='1' height='1'/><g display='inline'><rect width='1' height='1'/></g></g>"
      "<rect style='fill:red; display : none' width='1' height='1'/>"
      "<rect style='display:none' display='inline' width='1' height='1'/>"
      "<rect style='display:inline' display='none' x='3' width='1' height='1'/>"
      "<rect x='10' width='1' height='1'/>");
  CHECK(scene.skipped_.hidden_ == 3);
  REQUIRE(scene.curves_.size() == 2);
  check_bbox(scene.bbox_, 3, 0, 11, 1);
}

TEST_CASE("visibility is inherited and can be overridden") {
  const auto scene = scan_svg(
      "<g visibility='hidden'><rect width='1' height='1'/><rect style='visibility:visible' x='5' width='1' "
      "height='1'/></g>");
  CHECK(scene.skipped_.hidden_ == 1);
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 5, 0, 6, 1);
}

TEST_CASE("defs, clipPath, mask, marker, pattern, metadata, title, desc, namedview are skipped") {
  const auto scene = scan_svg(
      "<sodipodi:namedview pagecolor='#fff'/><metadata><rect width='9' height='9'/></metadata>"
      "<title>t</title><desc>d</desc>"
      "<defs><rect width='9' height='9'/><linearGradient id='lg'/></defs>"
      "<clipPath id='c'><rect width='9' height='9'/></clipPath><mask id='m'><rect width='9' height='9'/></mask>"
      "<marker id='mk'><path d='M0 0 L 9 9'/></marker><pattern id='p'><rect width='9' height='9'/></pattern>"
      "<rect x='20' width='1' height='1' clip-path='url(#c)'/>");
  CHECK(scene.skipped_.not_rendered_ == 9);
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 20, 0, 21, 1);
}

TEST_CASE("text, flowRoot and images are counted, not analysed") {
  const auto scene = scan_svg(
      "<text x='0' y='0'>hi<tspan>there</tspan></text><flowRoot><flowRegion><rect width='5' height='5'/>"
      "</flowRegion></flowRoot><image width='10' height='10' href='data:,'/><rect width='1' height='1'/>");
  CHECK(scene.skipped_.text_ == 2);
  CHECK(scene.skipped_.images_ == 1);
  CHECK(scene.curves_.size() == 1);
}

TEST_CASE("switch draws its first child without requiredExtensions") {
  const auto scene = scan_svg(
      "<switch><foreignObject requiredExtensions='http://ns.adobe.com/x'><rect width='9' height='9'/>"
      "</foreignObject><g><rect x='1' width='1' height='1'/></g><rect x='5' width='1' height='1'/></switch>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 1, 0, 2, 1);
}

TEST_CASE("elements of other namespaces are not SVG, prefixed SVG elements are") {
  const auto scene = scan_svg(
      "<foo:rect xmlns:foo='urn:foo' width='9' height='9'/><inkscape:path-effect/>"
      "<s:rect xmlns:s='http://www.w3.org/2000/svg' x='1' width='1' height='1'/>"
      "<g xmlns='urn:other'><rect width='7' height='7'/></g>");
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 1, 0, 2, 1);

  const auto prefixed = scan(test::load_ok(
      "<svg:svg xmlns:svg='http://www.w3.org/2000/svg'><svg:g transform='translate(2)'>"
      "<svg:rect width='1' height='1'/></svg:g></svg:svg>"));
  REQUIRE(prefixed.curves_.size() == 1);
  check_bbox(prefixed.bbox_, 2, 0, 3, 1);
  // No namespace declaration at all: read as SVG.
  CHECK(scan(test::load_ok("<svg><rect width='1' height='1'/></svg>")).curves_.size() == 1);
}

TEST_CASE("vecsym's overlay layer from an earlier run is not artwork") {
  const auto scene = scan_svg(
      "<rect width='1' height='1'/><g xmlns:v='urn:vecsym:1' v:role='overlay' inkscape:groupmode='layer'>"
      "<path d='M0 0 L 100 100'/></g><g xmlns:w='urn:not-vecsym' w:role='overlay'><rect x='5' width='1' "
      "height='1'/></g>");
  CHECK(scene.curves_.size() == 2);
  CHECK(scene.skipped_.not_rendered_ == 1);
  check_bbox(scene.bbox_, 0, 0, 6, 1);
}

TEST_CASE("the scene keeps its document alive") {
  Scene scene;
  {
    Document document = test::load_ok(test::svg_document("<rect id='r' width='1' height='1'/>"));
    scene = scan(document);
  }
  REQUIRE(scene.nodes_.size() == 1);
  CHECK(std::string(scene.nodes_[0].xml_.attribute("id").value()) == "r");
  CHECK(scene.document_.root() == scene.nodes_[0].xml_.parent());
}

TEST_CASE("an empty document gives an empty scene") {
  const auto scene = scan_svg("");
  CHECK(scene.curves_.empty());
  CHECK(scene.nodes_.empty());
  CHECK_FALSE(scene.bbox_);
  CHECK(scene.size_ == 0.0);
  CHECK(scan(Document()).curves_.empty());
}

// ---------------------------------------------------------------- --id selection

TEST_CASE("option --id selects objects and their descendants, with their ancestors' transforms") {
  const std::string body =
      "<g id='outer' transform='translate(100 0)'><rect id='a' width='1' height='1'/>"
      "<g id='inner' transform='scale(2)'><rect id='b' width='1' height='1'/><rect id='c' y='5' width='1' "
      "height='1'/></g></g><rect id='d' width='1' height='1'/><text id='t'>x</text>"
      "<defs><rect id='r' width='3' height='3'/></defs><use id='u' href='#r' y='50'/>";
  ScanOptions options;
  options.ids_ = {"b"};
  auto scene = scan_svg(body, options);
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 100, 0, 102, 2);
  CHECK(scene.skipped_.text_ == 0);  // only what is selected is counted

  options.ids_ = {"inner", "d"};
  scene = scan_svg(body, options);
  REQUIRE(scene.curves_.size() == 3);
  check_bbox(scene.bbox_, 0, 0, 102, 12);

  options.ids_ = {"u"};
  scene = scan_svg(body, options);
  REQUIRE(scene.curves_.size() == 1);
  check_bbox(scene.bbox_, 0, 50, 3, 53);
  CHECK(scene.nodes_[0].id_ == "u");

  options.ids_ = {"r"};  // inside defs: not drawn, and not selectable through someone else's use
  CHECK(scan_svg(body, options).curves_.empty());

  options.ids_ = {"nope"};
  CHECK(scan_svg(body, options).curves_.empty());
}

// ---------------------------------------------------------------- real files

TEST_CASE("openclipart: scan never crashes and finds plausible geometry") {
  const std::filesystem::path root = "/usr/share/openclipart/svg";
  if (!std::filesystem::exists(root)) {
    WARN("openclipart-svg is not installed; skipping");
    return;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".svg") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 200);
  const std::size_t step = files.size() / 200;
  int loaded = 0, with_curves = 0;
  std::size_t total_curves = 0;
  for (std::size_t i = 0; i < 200; ++i) {
    const auto& file = files[i * step];
    INFO(file.string());
    const std::string bytes = read_file(file);
    auto document = load_document(bytes);
    if (!document) continue;
    ++loaded;
    const Scene scene = scan(*document);
    total_curves += scene.curves_.size();
    if (!scene.curves_.empty()) ++with_curves;
    for (const auto& curve : scene.curves_) {
      REQUIRE(curve.node_ < scene.nodes_.size());
      REQUIRE(curve.subpath_ >= 0);
    }
    if (scene.bbox_) {
      CHECK(std::isfinite(scene.size_));
      CHECK(scene.size_ > 0);
    }
  }
  INFO("loaded " << loaded << ", with curves " << with_curves << ", curves " << total_curves);
  CHECK(loaded >= 195);
  CHECK(with_curves >= 190);
  CHECK(total_curves > 200 * 20);
}

// ---------------------------------------------------------------- robustness

TEST_CASE("mutated documents never crash load or scan") {
  // A seed with every construct scan handles; bytes are flipped, deleted, duplicated and
  // truncated with a fixed-seed generator, so a failure is reproducible.
  const std::string seed = test::svg_document(
      "<defs><symbol id='s' viewBox='0 0 10 10'><circle cx='5' cy='5' r='4'/></symbol>"
      "<g id='g' transform='rotate(30 5 5)'><rect width='3' height='2' rx='1'/><use href='#s'/></g></defs>"
      "<g transform='matrix(1 0 0 1 5 5) scale(2,1) skewX(10)'><path d='M0 0 a1 1 0 011 1 c1 2 3 4 5 6 s1 1 2 2 "
      "q1 1 2 0 t2 0 h3 v-3 z m 5 5 l -.5.5e1'/><use xlink:href='#g' x='3' y='4' width='20' height='20'/>"
      "<use href='#s' width='30' height='30'/><ellipse rx='3' ry='2'/><line x2='4' y2='4'/>"
      "<polyline points='0,0 1,1 2,0'/><polygon points='0 0 4 0 4 4'/>"
      "<svg x='1' y='1' width='50' height='20' viewBox='0 0 10 10' preserveAspectRatio='xMaxYMin slice'>"
      "<rect width='10' height='10'/></svg></g><text>t</text><g style='display:none'><rect width='1' "
      "height='1'/></g><switch><rect width='1' height='1'/></switch>");
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&state]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  static constexpr std::string_view kInteresting = "<>/='\"#-.e0123456789,() :;&MmLlAaZz";
  int loaded = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string doc = seed;
    const int edits = 1 + static_cast<int>(next() % 8);
    for (int e = 0; e < edits && !doc.empty(); ++e) {
      const std::size_t at = next() % doc.size();
      switch (next() % 4) {
        case 0: doc[at] = kInteresting[next() % kInteresting.size()]; break;
        case 1: doc.erase(at, 1 + next() % 8); break;
        case 2: doc.insert(at, doc.substr(next() % doc.size(), 1 + next() % 40)); break;
        // Any printable ASCII byte: bytes that are not UTF-8 are refused at load (test_document
        // covers that) and would keep the mutated documents from reaching scan.
        case 3: doc[at] = static_cast<char>(0x20 + next() % 0x5F); break;
      }
    }
    if (next() % 10 == 0) doc.resize(next() % (doc.size() + 1));
    auto document = load_document(doc);
    if (!document) continue;
    ++loaded;
    const Scene scene = scan(*document);
    for (const auto& curve : scene.curves_) {
      REQUIRE(curve.node_ < scene.nodes_.size());
      const auto box = curve.path_.boundsExact();
      REQUIRE(box);
      REQUIRE(std::isfinite(box->width()));
      REQUIRE(std::isfinite(box->height()));
    }
    if (scene.bbox_) REQUIRE(std::isfinite(scene.size_));
  }
  CHECK(loaded > 300);  // the mutations must reach scan, not only the XML parser
}

TEST_CASE("bounding boxes agree with Inkscape 1.2.2") {
  // Expected values: `inkscape --query-all tests/data/scene/inkscape_bboxes.svg` (fill only, no
  // stroke, viewBox = viewport, so Inkscape's visual boxes are the geometric ones). Inkscape draws
  // rect corners as cubic Béziers, hence the 0.01 margin for u1.
  const std::string bytes = read_file(std::filesystem::path(VECSYM_TEST_DATA) / "scene/inkscape_bboxes.svg");
  const Scene scene = scan(test::load_ok(bytes));
  struct Expected {
    const char* id;
    double x, y, w, h;
  };
  for (const Expected& e : {Expected{"p1", 50, 49.9917, 320.792, 115.008}, Expected{"u1", 118.762, 89.9956, 65.436, 28.669},
                            Expected{"u2", 280.806, 62, 32.4937, 16}, Expected{"e1", 150.904, 370.6, 56.795, 27.8268}}) {
    INFO(e.id);
    Geom::OptRect box;
    for (const auto& c : scene.curves_)
      if (scene.nodes_[c.node_].id_ == e.id) box.unionWith(c.path_.boundsExact());
    REQUIRE(box);
    CHECK(box->left() == Approx(e.x).margin(0.01));
    CHECK(box->top() == Approx(e.y).margin(0.01));
    CHECK(box->width() == Approx(e.w).margin(0.02));
    CHECK(box->height() == Approx(e.h).margin(0.02));
  }
  // The rect inside the nested svg (no id of its own; Inkscape reports its viewport n1's box).
  Geom::OptRect nested;
  for (const auto& c : scene.curves_)
    if (std::string(scene.nodes_[c.node_].xml_.parent().attribute("id").value()) == "n1")
      nested.unionWith(c.path_.boundsExact());
  REQUIRE(nested);
  CHECK(nested->left() == Approx(105.265).margin(0.01));
  CHECK(nested->top() == Approx(150).margin(0.01));
  CHECK(nested->width() == Approx(117.633).margin(0.01));
  CHECK(nested->height() == Approx(50).margin(0.01));
  // The whole drawing.
  REQUIRE(scene.bbox_);
  CHECK(scene.bbox_->left() == Approx(50).margin(0.01));
  CHECK(scene.bbox_->top() == Approx(49.9917).margin(0.01));
  CHECK(scene.bbox_->width() == Approx(320.792).margin(0.01));
  CHECK(scene.bbox_->height() == Approx(348.436).margin(0.01));
}
