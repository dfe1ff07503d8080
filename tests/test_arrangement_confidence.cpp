// The evidence an arrangement needs before it is reported (rate_arrangements): a clean row is
// confident; the same row with unrelated strokes across every gap, and copies of one shape
// stacked as a drop shadow, are chains the arrangement stage finds but a designer never drew.
#include <catch2/catch.hpp>

#include "support/scenes.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

GuideCurve row_line() { return line_curve(Point(150, 500), Point(850, 500)); }

/// Six leaves along a horizontal row, 100 apart.
GeneratedScene leaf_row() {
  GeneratedScene g;
  g.place(motif("leaf"), along(row_line(), 6, 100, 100, 45, 0.0), Encoding::kPaths, 0);
  return g;
}

DetectOptions every_chain() {
  DetectOptions o;
  o.arrangement_.min_confidence_ = 0.0;
  return o;
}

}  // namespace

TEST_CASE("a clean row is reported with high confidence") {
  const Detection d = run_detect(leaf_row().svg());
  REQUIRE(d.arrangements_.size() == 1);
  CHECK(d.arrangements_[0].elements_.size() == 6);
  CHECK(d.arrangements_[0].confidence_ >= 0.9);
}

TEST_CASE("a row whose every gap is crossed by unrelated strokes is not reported") {
  GeneratedScene g = leaf_row();
  // A stroke midway between each pair of leaves, each 1.7 times as long as the last: unrelated
  // (equal strokes in a row would be a row of their own, hatching).
  const double lengths[] = {60, 100, 170, 290, 490};
  for (int k = 0; k < 5; ++k) {
    const double x = 300 + 100 * k, half = lengths[k] / 2;
    Geom::Path p(Point(x, 500 - half));
    p.appendNew<Geom::LineSegment>(Point(x + 8, 500 + half));
    g.add_path(Geom::PathVector(p));
  }
  const std::string svg = g.svg();
  const Detection all = run_detect(svg, every_chain());
  REQUIRE(!all.arrangements_.empty());  // the chain is there to be found
  for (const Arrangement& a : all.arrangements_) CHECK(a.confidence_ < 0.5);
  CHECK(run_detect(svg).arrangements_.empty());
}

TEST_CASE("copies of one shape stacked as a shadow make no arrangement") {
  // A large rounded card outline drawn four times, each one unit down and right of the last.
  GeneratedScene g;
  Geom::Path card(Point(100, 100));
  card.appendNew<Geom::LineSegment>(Point(700, 100));
  card.appendNew<Geom::CubicBezier>(Point(760, 100), Point(800, 140), Point(800, 200));
  card.appendNew<Geom::LineSegment>(Point(800, 900));
  card.appendNew<Geom::CubicBezier>(Point(800, 960), Point(760, 1000), Point(700, 1000));
  card.appendNew<Geom::LineSegment>(Point(100, 1000));
  card.close(true);
  for (int k = 0; k < 4; ++k) g.add_path(Geom::PathVector(card * Geom::Translate(3.0 * k, 3.0 * k)));
  const std::string svg = g.svg();
  for (const Arrangement& a : run_detect(svg, every_chain()).arrangements_) CHECK(a.confidence_ < 0.5);
  CHECK(run_detect(svg).arrangements_.empty());
}
