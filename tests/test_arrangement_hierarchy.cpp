// Hierarchical arrangements (paper §4.5 future work, Fig. 13): groups of two different
// symbols at one relative pose become group elements; their arrangement is reported once.
// Past the paper, composites of more members (a sprig of leaves and berries) do as well.
#include <catch2/catch.hpp>

#include <cstdio>

#include "arrangement_limits.h"
#include "support/scenes_offset.h"
#include "support/synthetic_elements.h"

using namespace vecsym;

namespace {

/// Two classes: leads along a row, partners beside each lead at one pose (or, with `alternate`,
/// the two classes alternating at equal steps along the row: no pair is nearer than another).
Elements two_classes(int n, bool alternate) {
  std::vector<test::Pose> a, b;
  for (int k = 0; k < n; ++k) {
    a.push_back({Point(100.0 * k, 0.0), 10.0 * k, 1.0, false});
    const double t = 10.0 * k * kDegree;
    const Point beside = alternate ? Point(50.0, 0.0) : Point(10.0, 35.0);
    b.push_back({Point(100.0 * k, 0.0) + beside * Geom::Rotate(t), 10.0 * k + 70.0, 0.7, false});
  }
  Elements elements;
  test::add_class(elements, a, 100.0);
  test::add_class(elements, b, 80.0);
  return elements;
}

/// Sprigs: a lead at a random place and turn, two leaves of one class and three dots (free
/// rotation) at fixed poses in the lead's frame; `scatter` puts the leaves at random poses
/// instead, so that no slot repeats.
Elements sprigs(int n, bool scatter) {
  std::vector<test::Pose> leads, leaves, dots;
  std::uint64_t state = 7;
  auto next = [&]() {  // a fixed LCG: deterministic on every platform
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53);
  };
  for (int k = 0; k < n; ++k) {
    const Point at(400.0 * k, 300.0 * next());
    const double turn = 360.0 * next();
    const Geom::Rotate r(turn * kDegree);
    leads.push_back({at, turn, 1.0, false});
    for (const Point& o : {Point(0.0, 40.0), Point(-35.0, -20.0)}) {
      const Point off = scatter ? Point(120.0 * next() - 60.0, 120.0 * next() - 60.0) : o;
      leaves.push_back({at + off * r, turn + (scatter ? 360.0 * next() : 120.0), 0.8, false});
    }
    for (const Point& o : {Point(8.0, 5.0), Point(-6.0, 8.0), Point(0.0, -9.0)}) dots.push_back({at + o * r, 0.0, 0.1, false});
  }
  Elements elements;
  test::add_class(elements, leads, 100.0);
  test::add_class(elements, leaves, 100.0);
  for (std::size_t e : test::add_class(elements, dots, 100.0)) elements.elements_[e].free_rotation_ = true;
  return elements;
}

}  // namespace

TEST_CASE("a lead with leaves and dots at fixed poses is one composite per lead") {
  Elements elements = sprigs(8, false);
  add_groups(elements, {});
  REQUIRE(elements.classes_.size() == 4);
  const ElementClass& group = elements.classes_[3];
  REQUIRE(group.elements_.size() == 8);
  for (std::size_t k = 0; k < 8; ++k) {
    const Element& g = elements.elements_[group.elements_[k]];
    REQUIRE(g.members_.size() == 6);
    CHECK(g.members_[0] == k);  // the lead, whose frame the group takes
    std::vector<std::size_t> rest(g.members_.begin() + 1, g.members_.end());
    CHECK(rest == std::vector<std::size_t>{8 + 2 * k, 9 + 2 * k, 24 + 3 * k, 25 + 3 * k, 26 + 3 * k});
    CHECK(g.frame_.angle_deg_ == Approx(elements.elements_[k].frame_.angle_deg_).margin(1e-6));
  }
}

TEST_CASE("leaves at random poses beside the leads are no part of their composites") {
  Elements elements = sprigs(8, true);
  add_groups(elements, {});
  REQUIRE(elements.classes_.size() == 4);
  for (std::size_t k = 0; k < 8; ++k) {
    const Element& g = elements.elements_[elements.classes_[3].elements_[k]];
    CHECK(g.members_ == std::vector<std::size_t>{k, 24 + 3 * k, 25 + 3 * k, 26 + 3 * k});
  }
}

TEST_CASE("pairs of two classes at one relative pose become group elements") {
  Elements elements = two_classes(6, false);
  add_groups(elements, {});
  REQUIRE(elements.classes_.size() == 3);
  REQUIRE(elements.classes_[2].elements_.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    const Element& g = elements.elements_[elements.classes_[2].elements_[k]];
    REQUIRE(g.members_.size() == 2);
    CHECK(g.members_[0] == k);
    CHECK(g.members_[1] == 6 + k);
    CHECK(g.length_ == Approx(100.0 + 56.0));
    CHECK(g.frame_.angle_deg_ == Approx(10.0 * double(k)).margin(1e-6));
  }
  const auto found = find_arrangements(elements, {});
  REQUIRE(found.size() == 1);
  CHECK(found[0].elements_ == elements.classes_[2].elements_);
}

TEST_CASE("two classes alternating at equal steps are not groups") {
  Elements elements = two_classes(6, true);
  add_groups(elements, {});
  CHECK(elements.classes_.size() == 2);
}

TEST_CASE("groups of two symbols around rings (Fig. 13)") {
  const testing::ComparisonRow row = testing::compare({testing::offset_category("hierarchy-ring")}, {}).front();
  const testing::CategoryTally &on = row.on_, &off = row.off_;
  std::printf("%s\n", testing::comparison_line(row).c_str());
  CHECK(on.recall() >= 0.85);
  CHECK(on.false_ * 10 <= on.scenes_);
  CHECK(off.recall() < 0.5);
}

// Along S-curves the element stage may put both symbols (and a distractor) into one class, the
// smaller symbol as a scaled or mirrored copy of the other: add_groups tells the two kinds apart
// by scale and handedness.
TEST_CASE("groups of two symbols along curves (Fig. 13)") {
  const testing::ComparisonRow row = testing::compare({testing::offset_category("hierarchy-curve")}, {}).front();
  const testing::CategoryTally &on = row.on_, &off = row.off_;
  std::printf("%s\n", testing::comparison_line(row).c_str());
  CHECK(off.recall() < 0.5);
  CHECK(on.false_ * 10 <= on.scenes_);
  CHECK(on.recall() >= 0.85);
}
