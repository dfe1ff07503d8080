// Straight-line art (issue 5): stars, arrows and chevrons, made only of straight segments, along
// curves, in rings and in rows, written as paths, polygons, <use>, groups. Their samples have no
// curvature (§4.2 discards them); corners (turning angle, adjacent edges) are the features. Every
// category recovers ≥ 85% of its arrangements and symmetries, and fails with corners off.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>

#include "support/scenes_limits.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

constexpr int kScenes = 12;  // per category: each motif and each encoding in turn

/// Results per category with corners on and off, computed once for both test cases.
const std::map<std::string, std::pair<CategoryResult, CategoryResult>>& results() {
  static const auto table = [] {
    std::map<std::string, std::pair<CategoryResult, CategoryResult>> out;
    DetectOptions on, off;
    off.match_.corners_ = false;
    for (const std::string& category : straight_categories()) {
      auto make = [&](int s) { return straight_scene(category, s); };
      out[category] = {evaluate(make, on, kScenes), evaluate(make, off, kScenes)};
      std::printf("%s\n", table_row(category, out[category].first, out[category].second).c_str());
    }
    return out;
  }();
  return table;
}

}  // namespace

TEST_CASE("straight-line art: arrangements and symmetries recovered with corner features", "[evaluation]") {
  for (const auto& [category, r] : results()) {
    INFO(category << ": arrangements " << r.first.recovered_ << "/" << r.first.truth_ << ", symmetries "
                  << r.first.symmetry_recalled_ << "/" << r.first.symmetry_truth_);
    CHECK(r.first.recall() >= 0.85);
    CHECK(r.first.symmetry_recall() >= 0.85);
    CHECK(r.first.false_ * 10 <= r.first.scenes_);
  }
}

TEST_CASE("straight-line art: without corner features the categories fail", "[evaluation]") {
  for (const auto& [category, r] : results()) {
    INFO(category << ": arrangements " << r.second.recovered_ << "/" << r.second.truth_);
    CHECK(r.second.recall() < 0.85);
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
