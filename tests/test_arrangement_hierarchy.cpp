// Hierarchical arrangements (paper §4.5 future work, Fig. 13): groups of two different
// symbols at one relative pose become group elements; their arrangement is reported once.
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


}  // namespace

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
