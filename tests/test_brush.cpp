// Brushing a learned arrangement along a new path (paper §5.1, Fig. 13): the copies follow the
// source's spacing rule, orientation to the tangent, mirrored pairs and scale step on a path of
// another shape.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/edit_checks.h"
#include "support/scenes.h"
#include "vecsym/edit.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

/// `count` leaves from arc length 30 along `curve` (pairs when mirrored), gaps `spacing`
/// (× size ratio when proportional), sizes growing by `step`.
GeneratedArrangement make_source(const GuideCurve& curve, int count, double spacing, double size,
                                 bool mirrored, double offset, double step, bool proportional) {
  Layout l;
  l.count = count;
  l.start = 30;
  l.spacing = spacing;
  l.size = size;
  l.mirrored = mirrored;
  l.offset = offset;
  l.scale_step = step;
  l.proportional = proportional;
  return generate_arrangement(curve, l);
}

}  // namespace

TEST_CASE("brush: constant spacing and orientation carry from a sine onto a spiral") {
  GeneratedArrangement src = make_source(sine_curve(Point(100, 300), 700, 60, 1.0, 0.0), 8, 75, 28, false, 0, 1.0, false);
  GuideCurve target = spiral_curve(Point(500, 600), 120, 330, 1.25);
  BrushOptions o;
  o.prototype_ = 3;
  BrushResult r = brush_along_path(src.arrangement_, target.as_path()[0], false, o);
  const int expect = static_cast<int>(std::floor(target.length() / 75)) + 1;
  REQUIRE(static_cast<int>(r.copies_.size()) == expect);
  CHECK(r.arc_gap_ == Approx(75).epsilon(0.005));
  const double proto_angle = relative_angle(src.curve_, src.frames_[3], 30 + 3 * 75);
  for (std::size_t k = 0; k < r.copies_.size(); ++k) {
    const BrushCopy& c = r.copies_[k];
    CHECK(c.source_ == 3);
    const double s = foot(target, c.element_.centroid_);
    CHECK(s == Approx(75.0 * k).margin(0.75));
    CHECK(Geom::distance(c.element_.centroid_, target.at(75.0 * k)) < 0.5);
    const double angle = relative_angle(target, src.frames_[3] * c.transform_, 75.0 * k);
    CHECK(std::abs(wrap_angle(angle - proto_angle)) < 0.5 * kDegree);
    CHECK(std::sqrt(std::abs(c.transform_.det())) == Approx(1.0));
  }
}

TEST_CASE("brush: a closed target gets a whole number of equal gaps, and count may be given") {
  GeneratedArrangement src = make_source(line_curve(Point(100, 100), Point(900, 200)), 6, 60, 25, false, 0, 1.0, false);
  GuideCurve ring = circle_curve(Point(500, 500), 200, 0.3);
  BrushResult r = brush_along_path(src.arrangement_, ring.as_path()[0], true, {});
  const int n = static_cast<int>(std::lround(ring.length() / 60));
  REQUIRE(static_cast<int>(r.copies_.size()) == n);
  for (int k = 0; k < n; ++k) {
    const double L = ring.length(), s = foot(ring, r.copies_[k].element_.centroid_);
    CHECK(std::abs(std::remainder(s - L * k / n, L)) < 0.75);
    CHECK(Geom::distance(r.copies_[k].element_.centroid_, Point(500, 500)) == Approx(200).margin(0.5));
  }
  BrushOptions o;
  o.count_ = 5;
  CHECK(brush_along_path(src.arrangement_, ring.as_path()[0], true, o).copies_.size() == 5);
}

TEST_CASE("brush: mirrored pairs stay pairs with their width and side") {
  GeneratedArrangement src = make_source(s_curve(Point(100, 400), 700, 80, 0.1), 6, 90, 30, true, 16, 1.0, false);
  GuideCurve target = sine_curve(Point(50, 800), 900, 50, 2.0, -0.05);
  BrushOptions o;
  o.prototype_ = 4;  // left member of the third pair
  BrushResult r = brush_along_path(src.arrangement_, target.as_path()[0], false, o);
  REQUIRE(r.copies_.size() >= 8);
  REQUIRE(r.pairs_.size() * 2 == r.copies_.size());
  const double width = Geom::distance(src.arrangement_.elements_[4].centroid_, src.arrangement_.elements_[5].centroid_);
  for (std::size_t p = 0; p < r.pairs_.size(); ++p) {
    const BrushCopy& a = r.copies_[r.pairs_[p].first];
    const BrushCopy& b = r.copies_[r.pairs_[p].second];
    CHECK(a.source_ == 4);
    CHECK(b.source_ == 5);
    CHECK(Geom::distance(a.element_.centroid_, b.element_.centroid_) == Approx(width).epsilon(1e-6));
    const Point mid = 0.5 * (a.element_.centroid_ + b.element_.centroid_);
    CHECK(Geom::distance(mid, target.at(90.0 * double(p))) < 0.75);
    // The left member stays on the left of the direction of travel.
    CHECK(Geom::cross(target.tangent(90.0 * double(p)), a.element_.centroid_ - mid) *
              Geom::cross(src.curve_.tangent(30 + 2 * 90), src.arrangement_.elements_[4].centroid_ -
                                                               0.5 * (src.arrangement_.elements_[4].centroid_ +
                                                                      src.arrangement_.elements_[5].centroid_)) > 0);
  }
}

TEST_CASE("brush: proportional spacing and scale step") {
  GeneratedArrangement src = make_source(line_curve(Point(50, 300), Point(1000, 300)), 6, 45, 20, false, 0, 1.1, true);
  GuideCurve target = s_curve(Point(100, 700), 1200, 150, 0.0);
  BrushOptions o;
  o.prototype_ = 0;
  BrushResult r = brush_along_path(src.arrangement_, target.as_path()[0], false, o);
  REQUIRE(r.copies_.size() >= 5);
  const double ratio = 45 / src.arrangement_.elements_[0].size_;
  for (std::size_t k = 0; k + 1 < r.copies_.size(); ++k) {
    const auto& a = r.copies_[k].element_;
    const auto& b = r.copies_[k + 1].element_;
    CHECK(b.size_ / a.size_ == Approx(1.1).epsilon(1e-6));
    const double gap = foot(target, b.centroid_) - foot(target, a.centroid_);
    CHECK(gap / a.size_ == Approx(ratio).epsilon(0.01));
  }
  CHECK(r.arrangement_.rule_ == SpacingRule::kProportional);
  CHECK(r.arrangement_.scale_step_ == Approx(1.1));
}

TEST_CASE("brush: the brushed arrangement is editable") {
  GeneratedArrangement src = make_source(sine_curve(Point(100, 300), 700, 60, 1.0, 0.0), 8, 75, 28, false, 0, 1.0, false);
  GuideCurve target = circle_curve(Point(500, 600), 250);
  BrushResult r = brush_along_path(src.arrangement_, target.as_path()[0], true, {});
  EditOptions e;
  e.slide_ = 0.5;
  e.slide_fraction_ = true;
  EditResult moved = edit_arrangement(r.arrangement_, e);
  const double gap = target.length() / double(r.copies_.size());
  for (std::size_t k = 0; k < r.copies_.size(); ++k) {
    const double s = foot(target, moved.centroids_[k]);
    CHECK(std::abs(std::remainder(s - gap * (double(k) + 0.5), target.length())) < 0.75);
  }
}

// --- on a tagged document (extension/edit_document.h) ---

#include <2geom/svg-path-writer.h>

#include "edit_document.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace {

std::string run_brush(const std::string& svg, const std::vector<std::string>& ids, bool clones) {
  auto doc = load_document(svg);
  REQUIRE(doc);
  Document d = *doc;
  BrushDocumentOptions o;
  o.clones_ = clones;
  auto placed = brush_document(d.xml_mutable(), ids, o);
  REQUIRE(placed);
  CHECK(*placed > 0);
  return serialize_document(d.xml());
}

/// Centroids of the copies of node `source` (ids "source-N" for copies, "source-clone…" for clones).
std::vector<Point> copies_of(const std::string& svg, const std::string& source) {
  std::vector<std::pair<std::size_t, Point>> found;
  for (const auto& [id, c] : node_centroids(svg))
    if (id.rfind(source + "-", 0) == 0) found.emplace_back(found.size(), c);
  std::vector<Point> out;
  for (const auto& [k, c] : found) out.push_back(c);
  return out;
}

}  // namespace

TEST_CASE("brush document: copies and clones along a drawn path, then Edit on them") {
  GeneratedArrangement src = make_source(sine_curve(Point(100, 200), 700, 60, 1.0, 0.0), 8, 75, 28, false, 0, 1.0, false);
  GuideCurve target = s_curve(Point(150, 650), 800, 120, 0.0);
  const std::string stroke = "<path id=\"stroke\" style=\"fill:none;stroke:#888\" d=\"" +
                             Geom::write_svg_path(target.as_path(), 10, false, false) + "\"/>\n";
  TaggedSvgOptions t;
  t.extra_ = stroke;
  const std::string svg = tagged_svg(src, t);
  for (bool clones : {false, true}) {
    const std::string out = run_brush(svg, {"p4", "stroke"}, clones);
    std::vector<Point> copies = copies_of(out, "p4");
    const int expect = static_cast<int>(std::floor(target.length() / 75)) + 1;
    REQUIRE(static_cast<int>(copies.size()) == expect);
    std::vector<double> s;
    for (Point c : copies) s.push_back(foot(target, c));
    std::sort(s.begin(), s.end());
    for (int k = 0; k < expect; ++k) CHECK(s[k] == Approx(75.0 * k).margin(0.75));
    // Originals untouched, drawn path kept.
    CHECK(node_centroids(out).count("stroke") == 1);
    CHECK(out.find(clones ? "<use" : "p4-2") != std::string::npos);

    // The brushed arrangement carries records: Edit slides it.
    auto doc = load_document(out);
    REQUIRE(doc);
    Document d = *doc;
    EditDocumentOptions eo;
    eo.edit_.slide_ = 30;
    auto edited = edit_document(d.xml_mutable(), {"vecsym-a2"}, eo);
    REQUIRE(edited);
    CHECK(*edited == 1);
    std::vector<Point> moved = copies_of(serialize_document(d.xml()), "p4");
    std::vector<double> s2;
    for (Point c : moved) s2.push_back(foot(target, c));
    std::sort(s2.begin(), s2.end());
    for (int k = 0; k + 1 < expect; ++k) CHECK(s2[k] == Approx(75.0 * k + 30).margin(0.75));
  }
}
