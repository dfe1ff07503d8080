// Editing an arrangement in place (paper §5.1): slide, spacing, scale on open, closed and
// mirrored arrangements. Placements come from the scene generator's along(); each result is
// checked against the guide curve itself, not against the edit code's own path table.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/edit_checks.h"
#include "support/scenes.h"
#include "vecsym/edit.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

double size_of(const Affine& m) { return std::sqrt(std::abs(m.det())); }

/// The unit position (mean of the members' centroids) of unit k after `result`.
Point unit_point(const GeneratedArrangement& g, const EditResult& r, int k, bool mirrored) {
  if (!mirrored) return r.centroids_[k];
  return 0.5 * (r.centroids_[2 * k] + r.centroids_[2 * k + 1]);
}

}  // namespace

TEST_CASE("edit: spacing 1.5 on an open path multiplies every gap, anchor fixed") {
  GeneratedArrangement g = generate_arrangement(s_curve(Point(100, 400), 800, 120, 0.2), Layout{});
  for (std::size_t anchor : {std::size_t(0), std::size_t(3), std::size_t(6)}) {
    EditOptions o;
    o.anchor_ = anchor;
    o.spacing_ = 1.5;
    EditResult r = edit_arrangement(g.arrangement_, o);
    CHECK(Geom::distance(r.centroids_[anchor], g.arrangement_.elements_[anchor].centroid_) < 1e-6);
    for (int k = 0; k + 1 < 7; ++k) {
      // Measured on the guide curve from the moved centroids (past the ends: along the end tangent).
      const double old_gap = g.arc_[k + 1] - g.arc_[k];
      const double new_gap = r.positions_[k + 1] - r.positions_[k];
      CHECK(new_gap == Approx(1.5 * old_gap).epsilon(0.005));
      const double a = foot(g.curve_, r.centroids_[k]), b = foot(g.curve_, r.centroids_[k + 1]);
      if (a > 0 && b < g.curve_.length()) CHECK(b - a == Approx(1.5 * old_gap).epsilon(0.005));
    }
  }
}

TEST_CASE("edit: slide moves every element by the distance and keeps its angle to the tangent") {
  GeneratedArrangement g = generate_arrangement(sine_curve(Point(100, 500), 900, 80, 1.5, -0.1), Layout{});
  for (double slide : {35.0, -22.5}) {
    EditOptions o;
    o.slide_ = slide;
    EditResult r = edit_arrangement(g.arrangement_, o);
    for (int k = 0; k < 7; ++k) {
      CHECK(r.positions_[k] == Approx(g.arc_[k] + slide).margin(1e-9));
      CHECK(foot(g.curve_, r.centroids_[k]) == Approx(g.arc_[k] + slide).margin(0.5));
      CHECK(Geom::distance(r.centroids_[k], g.curve_.at(g.arc_[k] + slide)) < 0.2);
      const double before = relative_angle(g.curve_, g.frames_[k], g.arc_[k]);
      const double after = relative_angle(g.curve_, g.frames_[k] * r.transforms_[k], g.arc_[k] + slide);
      CHECK(std::abs(wrap_angle(after - before)) < 0.5 * kDegree);
      CHECK(size_of(r.transforms_[k]) == Approx(1.0).margin(1e-9));
    }
  }
  SECTION("as a fraction of the spacing") {
    EditOptions o;
    o.slide_ = 0.5;
    o.slide_fraction_ = true;
    EditResult r = edit_arrangement(g.arrangement_, o);
    for (int k = 0; k < 7; ++k) CHECK(r.positions_[k] == Approx(g.arc_[k] + 35).epsilon(1e-3));
  }
}

TEST_CASE("edit: scale 1.1 grows the k-th element from the anchor by 1.1^k about its centroid") {
  GeneratedArrangement g = generate_arrangement(s_curve(Point(100, 400), 800, 120, 0.2), Layout{});
  EditOptions o;
  o.anchor_ = 2;
  o.scale_ = 1.1;
  EditResult r = edit_arrangement(g.arrangement_, o);
  for (int k = 0; k < 7; ++k) {
    const double expect = std::pow(1.1, std::abs(k - 2));
    const Geom::PathVector before = g.motif_ * g.frames_[k];
    const Geom::PathVector after = before * r.transforms_[k];
    CHECK(length_of(after) / length_of(before) == Approx(expect).epsilon(1e-6));
    CHECK(r.sizes_[k] == Approx(g.arrangement_.elements_[k].size_ * expect));
    CHECK(Geom::distance(curve_centroid(after), g.arrangement_.elements_[k].centroid_) < 1e-3);
    CHECK(r.positions_[k] == Approx(g.arc_[k]));  // constant spacing: gaps unchanged
  }
}

TEST_CASE("edit: scale on a proportional arrangement keeps gap / size") {
  Layout l;
  l.proportional = true;
  l.scale_step = 1.08;
  l.spacing = 50;
  l.count = 6;
  GeneratedArrangement g = generate_arrangement(line_curve(Point(50, 500), Point(1000, 480)), l);
  EditOptions o;
  o.scale_ = 1.1;
  EditResult r = edit_arrangement(g.arrangement_, o);
  for (int k = 0; k + 1 < 6; ++k) {
    const double before = (g.arc_[k + 1] - g.arc_[k]) / g.arrangement_.elements_[k].size_;
    const double after = (r.positions_[k + 1] - r.positions_[k]) / r.sizes_[k];
    CHECK(after == Approx(before).epsilon(1e-3));
    CHECK(r.sizes_[k + 1] / r.sizes_[k] == Approx(1.08 * 1.1).epsilon(1e-3));
  }
  CHECK(r.scale_step_ == Approx(1.08 * 1.1));
}

TEST_CASE("edit: open paths continue along their end tangents") {
  GeneratedArrangement g = generate_arrangement(s_curve(Point(100, 400), 600, 100, 0.0), Layout{});
  const double L = g.curve_.length();
  EditOptions o;
  o.slide_ = L;  // every element past the end
  EditResult r = edit_arrangement(g.arrangement_, o);
  const Point end = g.curve_.points_.back();
  const Point t = g.curve_.tangent(L);
  for (int k = 0; k < 7; ++k) {
    const Point expect = end + t * (g.arc_[k] + L - L);
    CHECK(Geom::distance(r.centroids_[k], expect) < 0.5);
    const double before = relative_angle(g.curve_, g.frames_[k], g.arc_[k]);
    const double after = wrap_angle(std::atan2((g.frames_[k] * r.transforms_[k])[1],
                                               (g.frames_[k] * r.transforms_[k])[0]) - Geom::atan2(t));
    CHECK(std::abs(wrap_angle(after - before)) < 0.5 * kDegree);
  }
}

TEST_CASE("edit: closed paths wrap around") {
  Layout l;
  l.closed = true;
  l.count = 10;
  l.start = 0;
  const GuideCurve ring = circle_curve(Point(500, 500), 250);
  l.spacing = ring.length() / 10;
  GeneratedArrangement g = generate_arrangement(ring, l);
  const double L = ring.length();

  SECTION("slide past the start point") {
    EditOptions o;
    o.slide_ = 0.75 * L;
    EditResult r = edit_arrangement(g.arrangement_, o);
    for (int k = 0; k < 10; ++k) {
      const double s = std::fmod(g.arc_[k] + 0.75 * L, L);
      CHECK(r.positions_[k] >= 0);
      CHECK(r.positions_[k] < L + 1e-9);
      CHECK(r.positions_[k] == Approx(s).margin(0.5));
      CHECK(Geom::distance(r.centroids_[k], Point(500, 500)) == Approx(250).margin(0.5));
      CHECK(Geom::distance(r.centroids_[k], ring.at(s)) < 0.5);
      const double before = relative_angle(ring, g.frames_[k], g.arc_[k]);
      const double after = relative_angle(ring, g.frames_[k] * r.transforms_[k], s);
      CHECK(std::abs(wrap_angle(after - before)) < 0.5 * kDegree);
    }
  }
  SECTION("spacing 0.8 and 1.5: gaps outward from the anchor grow, the opposite gap takes the rest") {
    EditOptions o;
    o.anchor_ = 4;
    o.spacing_ = 0.8;
    EditResult r = edit_arrangement(g.arrangement_, o);
    CHECK(Geom::distance(r.centroids_[4], g.arrangement_.elements_[4].centroid_) < 1e-6);
    // Units 5..9 follow the anchor, 0..3 precede it; the gap from 9 to 0 is the remainder.
    for (int k = 0; k < 10; ++k) {
      if (k == 9) continue;
      const int next = (k + 1) % 10;
      double gap = std::fmod(r.positions_[next] - r.positions_[k] + 2 * L, L);
      CHECK(gap == Approx(0.8 * L / 10).epsilon(0.005));
      const double measured = std::fmod(foot(ring, r.centroids_[next]) - foot(ring, r.centroids_[k]) + 2 * L, L);
      CHECK(measured == Approx(0.8 * L / 10).epsilon(0.005));
    }
    o.spacing_ = 1.5;
    r = edit_arrangement(g.arrangement_, o);
    for (int k = 0; k < 9; ++k) {
      const double measured = std::fmod(foot(ring, r.centroids_[k + 1]) - foot(ring, r.centroids_[k]) + 2 * L, L);
      CHECK(measured == Approx(1.5 * L / 10).epsilon(0.005));
    }
  }
}

TEST_CASE("edit: mirrored pairs move as pairs, their midpoint on the path") {
  Layout l;
  l.mirrored = true;
  l.offset = 18;
  l.count = 6;
  l.spacing = 90;
  GeneratedArrangement g = generate_arrangement(sine_curve(Point(100, 500), 900, 90, 1.0, 0.15), l);

  SECTION("slide") {
    EditOptions o;
    o.slide_ = 41;
    EditResult r = edit_arrangement(g.arrangement_, o);
    for (int k = 0; k < 6; ++k) {
      const double s = g.arc_[2 * k] + 41;
      CHECK(Geom::distance(unit_point(g, r, k, true), g.curve_.at(s)) < 0.5);
      CHECK(Geom::distance(r.centroids_[2 * k], r.centroids_[2 * k + 1]) ==
            Approx(Geom::distance(g.arrangement_.elements_[2 * k].centroid_,
                                  g.arrangement_.elements_[2 * k + 1].centroid_)).epsilon(1e-9));
      for (int side = 0; side < 2; ++side) {
        const int e = 2 * k + side;
        CHECK(r.positions_[e] == Approx(s));
        const double before = relative_angle(g.curve_, g.frames_[e], g.arc_[e]);
        const double after = relative_angle(g.curve_, g.frames_[e] * r.transforms_[e], s);
        CHECK(std::abs(wrap_angle(after - before)) < 0.5 * kDegree);
      }
    }
  }
  SECTION("spacing and scale") {
    EditOptions o;
    o.anchor_ = 1;  // the right member of the first pair: the pair is the anchor
    o.spacing_ = 1.5;
    o.scale_ = 1.1;
    EditResult r = edit_arrangement(g.arrangement_, o);
    CHECK(Geom::distance(unit_point(g, r, 0, true), 0.5 * (g.arrangement_.elements_[0].centroid_ +
                                                            g.arrangement_.elements_[1].centroid_)) < 1e-6);
    for (int k = 0; k < 6; ++k) {
      const double width = Geom::distance(g.arrangement_.elements_[2 * k].centroid_,
                                          g.arrangement_.elements_[2 * k + 1].centroid_);
      CHECK(Geom::distance(r.centroids_[2 * k], r.centroids_[2 * k + 1]) ==
            Approx(width * std::pow(1.1, k)).epsilon(1e-6));
      CHECK(size_of(r.transforms_[2 * k]) == Approx(std::pow(1.1, k)));
      if (k + 1 < 6) {
        const double a = foot(g.curve_, unit_point(g, r, k, true));
        const double b = foot(g.curve_, unit_point(g, r, k + 1, true));
        if (b < g.curve_.length()) CHECK(b - a == Approx(1.5 * 90).epsilon(0.005));
      }
    }
  }
}

TEST_CASE("edit: a second edit starts from the state the first left") {
  GeneratedArrangement g = generate_arrangement(s_curve(Point(100, 400), 800, 120, 0.2), Layout{});
  EditOptions o;
  o.anchor_ = 3;
  o.spacing_ = 1.5;
  o.slide_ = 20;
  EditResult first = edit_arrangement(g.arrangement_, o);
  EditArrangement moved = apply_edit(g.arrangement_, first);
  EditOptions back;
  back.anchor_ = 3;
  back.slide_ = -20;
  EditResult undo_slide = edit_arrangement(moved, back);
  EditArrangement slid_back = apply_edit(moved, undo_slide);
  back.slide_ = 0;
  back.spacing_ = 1 / 1.5;
  EditResult second = edit_arrangement(slid_back, back);
  for (int k = 0; k < 7; ++k) {
    const Affine total = first.transforms_[k] * undo_slide.transforms_[k] * second.transforms_[k];
    CHECK(second.positions_[k] == Approx(g.arc_[k]).margin(1e-6));
    CHECK(Geom::distance(second.centroids_[k], g.arrangement_.elements_[k].centroid_) < 0.05);
    CHECK(Geom::distance(Point(1, 1) * g.frames_[k] * total, Point(1, 1) * g.frames_[k]) < 0.1);
  }
}

// --- on a tagged document (extension/edit_document.h) ---

#include <pugixml.hpp>

#include "edit_document.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace {

std::string edit_svg(const std::string& svg, const std::vector<std::string>& ids, EditOptions o) {
  auto doc = load_document(svg);
  REQUIRE(doc);
  Document d = *doc;
  EditDocumentOptions options;
  options.edit_ = o;
  auto edited = edit_document(d.xml_mutable(), ids, options);
  REQUIRE(edited);
  CHECK(*edited == 1);
  return serialize_document(d.xml());
}

}  // namespace

TEST_CASE("edit document: spacing rewrites transforms, not path data, and a second edit continues") {
  GeneratedArrangement g = generate_arrangement(s_curve(Point(100, 400), 800, 120, 0.2), Layout{});
  for (bool in_place : {false, true}) {
    TaggedSvgOptions t;
    t.in_place_ = in_place;
    const std::string before = tagged_svg(g, t);
    EditOptions o;
    o.spacing_ = 1.5;
    // The selected artwork node p3 is the anchor.
    const std::string after = edit_svg(before, {"p3"}, o);
    auto c = node_centroids(after);
    REQUIRE(c.size() == 7);
    CHECK(Geom::distance(c["p3"], g.arrangement_.elements_[2].centroid_) < 0.01);
    for (int k = 0; k + 1 < 7; ++k) {
      const double a = foot(g.curve_, c["p" + std::to_string(k + 1)]);
      const double b = foot(g.curve_, c["p" + std::to_string(k + 2)]);
      if (a > 0 && b < g.curve_.length()) CHECK(b - a == Approx(1.5 * 70).epsilon(0.005));
    }
    // Path data untouched.
    auto doc = load_document(after);
    REQUIRE(doc);
    auto before_doc = load_document(before);
    for (int k = 1; k <= 7; ++k) {
      const std::string xp = "//*[@id='p" + std::to_string(k) + "']";
      CHECK(std::string(doc->xml().select_node(xp.c_str()).node().attribute("d").value()) ==
            before_doc->xml().select_node(xp.c_str()).node().attribute("d").value());
    }
    // Second edit: slide by 25 from the new state.
    EditOptions slide;
    slide.slide_ = 25;
    const std::string again = edit_svg(after, {}, slide);
    auto c2 = node_centroids(again);
    for (int k = 1; k <= 7; ++k) {
      const std::string id = "p" + std::to_string(k);
      const double s0 = foot(g.curve_, c[id]), s1 = foot(g.curve_, c2[id]);
      if (s0 > 0 && s1 < g.curve_.length()) CHECK(s1 - s0 == Approx(25).margin(0.5));
    }
  }
}

TEST_CASE("edit document: mirrored pairs and a closed ring through the stored records") {
  Layout l;
  l.closed = true;
  l.count = 8;
  l.start = 0;
  l.mirrored = true;
  l.offset = 15;
  const GuideCurve ring = circle_curve(Point(600, 500), 300);
  l.spacing = ring.length() / 8;
  GeneratedArrangement g = generate_arrangement(ring, l);
  EditOptions o;
  o.slide_ = 0.5;
  o.slide_fraction_ = true;
  const std::string after = edit_svg(tagged_svg(g), {"vecsym-a1"}, o);
  auto c = node_centroids(after);
  REQUIRE(c.size() == 16);
  for (int k = 0; k < 8; ++k) {
    const Point mid = 0.5 * (c["p" + std::to_string(2 * k + 1)] + c["p" + std::to_string(2 * k + 2)]);
    const double s = std::fmod(g.arc_[2 * k] + ring.length() / 16, ring.length());
    CHECK(Geom::distance(mid, ring.at(s)) < 0.5);
  }
}
