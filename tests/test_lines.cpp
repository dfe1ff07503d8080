// Straight-line art (past the paper's limits): stars, arrows and chevrons, made only of straight
// segments, along curves, in rings and in rows, written as paths, polygons, <use>, groups. Their
// samples have no curvature (§4.2 discards them); corners (turning angle, adjacent edges) are the
// features. Every category recovers ≥ 85% of its arrangements and symmetries, and fails with
// corners off.
#include <catch2/catch.hpp>

#include <cstdio>

#include "support/scenes_limits.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

/// Results per category (12 scenes: each motif and each encoding in turn) with corners on and
/// off, computed once for both test cases.
const std::vector<ComparisonRow>& results() {
  static const auto table = [] {
    const std::vector<ComparisonRow> rows = compare(straight_categories(), {});
    std::printf("%s", comparison_table(rows).c_str());
    return rows;
  }();
  return table;
}

}  // namespace

TEST_CASE("straight-line art: arrangements and symmetries recovered with corner features", "[evaluation]") {
  for (const ComparisonRow& r : results()) {
    INFO(comparison_line(r));
    CHECK(r.on_.recall() >= 0.85);
    CHECK(r.on_.symmetry_recall() >= 0.85);
    CHECK(r.on_.false_ * 10 <= r.on_.scenes_);
  }
}

TEST_CASE("straight-line art: without corner features the categories fail", "[evaluation]") {
  for (const ComparisonRow& r : results()) {
    INFO(comparison_line(r));
    CHECK(r.off_.recall() < 0.85);
  }
}

TEST_CASE("straight-line art: polygons and polylines are read as their path equivalents", "[lines]") {
  // The same ring written as <path> and as <polygon> gives the same elements and arrangement.
  auto scene = [](Encoding e) {
    GeneratedScene g;
    GuideCurve c = circle_curve(Point(500, 500), 200, 0.3);
    auto ids = g.place(motif("arrow"), along(c, 8, 0.0, c.length() / 8, 45), e, 0);
    g.arrangements_.push_back({"ring", ids, true, false});
    return g;
  };
  const GeneratedScene as_path = scene(Encoding::kPaths), as_polygon = scene(Encoding::kShapes);
  REQUIRE(as_polygon.svg().find("<polygon") != std::string::npos);
  const Detection a = run_detect(as_path.svg()), b = run_detect(as_polygon.svg());
  CHECK(score_arrangements(as_path, a).recovered_ == 1);
  CHECK(score_arrangements(as_polygon, b).recovered_ == 1);
  CHECK(a.elements_.elements_.size() == b.elements_.elements_.size());
}

TEST_CASE("straight-line art: a ring of <rect> elements is an arrangement with its rotation", "[lines]") {
  // Rectangles drawn as <rect> with a transform each (the bars of a sun wheel), 10 in a ring.
  const int n = 10;
  GeneratedScene truth;
  GuideCurve c = circle_curve(Point(500, 500), 220, 0.2);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"1000\" viewBox=\"0 0 1000 1000\">\n";
  std::vector<int> ids;
  for (const Affine& t : along(c, n, 0.0, c.length() / n, 50)) {
    TruthElement e;
    e.transform_ = t;
    e.centroid_ = Point(0, 0) * t;
    ids.push_back(int(truth.elements_.size()));
    truth.elements_.push_back(e);
    char rect[256];
    std::snprintf(rect, sizeof rect,
                  "<rect x=\"-0.5\" y=\"-0.15\" width=\"1\" height=\"0.3\" transform=\"matrix(%.9g,%.9g,%.9g,%.9g,%.9g,%.9g)\" "
                  "style=\"fill:none;stroke:#000\"/>\n", t[0], t[1], t[2], t[3], t[4], t[5]);
    svg += rect;
  }
  svg += "</svg>\n";
  truth.arrangements_.push_back({"ring", ids, true, false});
  TruthSymmetry rotation;
  rotation.type_ = SymmetryType::kRotation;
  rotation.center_ = Point(500, 500);
  rotation.order_ = n;
  truth.symmetries_.push_back(rotation);
  const Detection d = run_detect(svg);
  CHECK(score_arrangements(truth, d).recovered_ == 1);
  CHECK(score_symmetries(truth, d).recalled_[int(SymmetryType::kRotation)] == 1);
  DetectOptions off;
  off.match_.corners_ = false;
  CHECK(score_arrangements(truth, run_detect(svg, off)).recovered_ == 0);
}
