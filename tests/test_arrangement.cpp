// find_arrangements() on synthetic Elements with known arrangements (paper §4.4–4.7).
#include <catch2/catch.hpp>

#include <cstdio>
#include <set>

#include "support/synthetic_elements.h"
#include "vecsym/curve_length.h"
#include "vecsym/arrangement.h"

using namespace vecsym;
using namespace vecsym::test;

namespace {

constexpr int kScenesPerCategory = 30;

ScoreBoard run_all(const ArrangementOptions& options) {
  ScoreBoard board;
  for (const std::string& category : scene_categories()) {
    for (int seed = 1; seed <= kScenesPerCategory; ++seed) {
      const SyntheticScene scene = make_scene(category, std::uint64_t(seed));
      board.add(category, score_arrangements(
                              find_arrangements(scene.elements_, options, scene.scene_size_), scene.truth_));
    }
  }
  return board;
}

const Arrangement* recovering(const std::vector<Arrangement>& found, const TruthArrangement& truth) {
  for (const Arrangement& a : found)
    if (recovers(a, truth)) return &a;
  return nullptr;
}

}  // namespace

TEST_CASE("arrangements are recovered in every category of synthetic scenes") {
  const ScoreBoard board = run_all({});
  std::printf("find_arrangements on synthetic elements (%d scenes per category)\n%s", kScenesPerCategory,
              board.table().c_str());
  for (const std::string& category : scene_categories()) {
    INFO(category);
    CHECK(board.recovered_fraction(category) >= 0.9);
  }
  CHECK(board.false_arrangements() * 10 <= board.scenes());
}

TEST_CASE("kinds, closure, mirroring and spacing rules follow the layout") {
  const ArrangementOptions options;
  auto check_category = [&](const std::string& category, auto&& check) {
    int seen = 0;
    for (int seed = 1; seed <= 10; ++seed) {
      const SyntheticScene scene = make_scene(category, std::uint64_t(seed));
      const auto found = find_arrangements(scene.elements_, options, scene.scene_size_);
      for (const TruthArrangement& t : scene.truth_)
        if (const Arrangement* a = recovering(found, t)) {
          check(*a);
          ++seen;
        }
    }
    CHECK(seen >= 9);
  };
  SECTION("rows are linear") {
    check_category("row", [](const Arrangement& a) {
      CHECK(a.kind_ == ArrangementKind::kLinear);
      CHECK_FALSE(a.closed_);
    });
  }
  SECTION("rings are circular and closed") {
    check_category("ring", [](const Arrangement& a) {
      CHECK(a.kind_ == ArrangementKind::kCircular);
      CHECK(a.closed_);
      CHECK(a.path_.closed());
    });
  }
  SECTION("sine waves are curvilinear") {
    check_category("sine", [](const Arrangement& a) { CHECK(a.kind_ == ArrangementKind::kCurvilinear); });
  }
  SECTION("mirrored pairs report their pairs") {
    check_category("mirrored-stem", [](const Arrangement& a) {
      CHECK(a.mirrored_);
      CHECK(a.pairs_.size() * 2 == a.elements_.size());
    });
  }
  SECTION("constant spacing with growing elements") {
    check_category("scaled-constant", [](const Arrangement& a) {
      CHECK(a.rule_ == SpacingRule::kConstant);
      CHECK(std::abs(std::log(a.scale_step_)) > std::log(1.05));
    });
  }
  SECTION("spacing proportional to size") {
    check_category("scaled-proportional", [](const Arrangement& a) {
      CHECK(a.rule_ == SpacingRule::kProportional);
      CHECK(std::abs(std::log(a.scale_step_)) > std::log(1.05));
    });
  }
  SECTION("two element types along one path are merged") {
    check_category("merged", [](const Arrangement& a) { CHECK(a.merged_from_.size() == 2); });
  }
}

TEST_CASE("positions increase along the path and lie on it") {
  for (const std::string& category : scene_categories()) {
    const SyntheticScene scene = make_scene(category, 3);
    for (const Arrangement& a : find_arrangements(scene.elements_, {}, scene.scene_size_)) {
      INFO(category << " " << a.id_);
      REQUIRE(a.positions_.size() == a.elements_.size());
      for (std::size_t k = 1; k < a.positions_.size(); ++k) CHECK(a.positions_[k] >= a.positions_[k - 1]);
      double length = 0.0;
      for (const Geom::Curve& c : a.path_) length += vecsym::curve_length(c, 1e-4);
      CHECK(a.positions_.back() <= length * (1 + 1e-6) + 1e-6);
    }
  }
}

TEST_CASE("merging is switched off by merge_paths_") {
  ArrangementOptions options;
  options.merge_paths_ = false;
  int apart = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const SyntheticScene scene = make_scene("merged", std::uint64_t(seed));
    const auto found = find_arrangements(scene.elements_, options, scene.scene_size_);
    for (const Arrangement& a : found) CHECK(a.merged_from_.empty());
    std::set<std::size_t> classes;
    for (const Arrangement& a : found) classes.insert(scene.elements_.elements_[a.elements_.front()].class_);
    apart += classes.size() >= 2;
  }
  CHECK(apart >= 9);
}

TEST_CASE("ids are a1, a2, … and stable, and merged parts are named") {
  const SyntheticScene scene = make_scene("merged", 2);
  const auto first = find_arrangements(scene.elements_, {}, scene.scene_size_);
  const auto second = find_arrangements(scene.elements_, {}, scene.scene_size_);
  REQUIRE(first.size() == second.size());
  std::set<std::string> ids;
  for (std::size_t k = 0; k < first.size(); ++k) {
    CHECK(first[k].id_ == second[k].id_);
    CHECK(first[k].elements_ == second[k].elements_);
    CHECK(first[k].id_.rfind("a", 0) == 0);
    ids.insert(first[k].id_);
    for (const std::string& part : first[k].merged_from_) {
      CHECK(part.rfind("a", 0) == 0);
      CHECK(part != first[k].id_);
    }
  }
  CHECK(ids.size() == first.size());
}

TEST_CASE("fewer than min_elements_ make no arrangement") {
  Elements elements;
  add_class(elements, {{Point(0, 0)}, {Point(50, 0)}}, 30.0);
  CHECK(find_arrangements(elements, {}, 100.0).empty());
  add_class(elements, {{Point(0, 100)}, {Point(50, 100)}, {Point(100, 100)}}, 30.0);
  const auto found = find_arrangements(elements, {}, 200.0);
  REQUIRE(found.size() == 1);
  CHECK(found[0].elements_.size() == 3);
  ArrangementOptions four;
  four.min_elements_ = 4;
  CHECK(find_arrangements(elements, four, 200.0).empty());
}
