// Hand-placed rows (arrange_hand_rows): a card's pips, set by eye in columns at uneven steps,
// some turned upside down, are one row per column; scattered members, steps that jump, motifs
// that overlap and members at random turns make none.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "support/synthetic_elements.h"
#include "vecsym/arrangement.h"
#include "vecsym/sampling.h"

using namespace vecsym;

namespace {

/// Two columns of three pips at x = 50 and 90, steps 36 then 45 down the card, the lower pips
/// turned by a half turn; two corner signs at 1.7 times their size (the first pose is one).
Elements card(double column_step = 45.0, double angle_jitter = 0.0) {
  std::vector<test::Pose> poses{{Point(20, 25), 0.0, 1.7, false}};
  const double ys[] = {50.0, 86.0, 86.0 + column_step};
  int k = 0;
  for (double x : {50.0, 90.0})
    for (double y : ys) {
      const double turn = y > 80 ? 180.0 : 0.0;
      poses.push_back({Point(x + (k % 2) * 1.5, y), turn + angle_jitter * double(k * 37 % 11), 1.0, false});
      ++k;
    }
  poses.push_back({Point(120, 160), 180.0, 1.7, false});
  Elements elements;
  test::add_class(elements, poses, 30.0);
  return elements;
}

std::vector<Arrangement> rows(const Elements& elements, std::vector<Arrangement> found = {}) {
  arrange_hand_rows(elements, Samples{}, {}, found);
  return found;
}

}  // namespace

TEST_CASE("a card's pips placed by eye are one row per column, in order down it") {
  const std::vector<Arrangement> found = rows(card());
  REQUIRE(found.size() == 2);
  for (const Arrangement& a : found) {
    CHECK(a.kind_ == ArrangementKind::kLinear);
    CHECK_FALSE(a.closed_);
    REQUIRE(a.elements_.size() == 3);
    CHECK(a.spacing_ == Approx(40.5).epsilon(0.02));
    CHECK(a.positions_.front() == Approx(0.0).margin(1e-9));
    CHECK(a.positions_.back() == Approx(81.0).epsilon(0.01));
  }
  CHECK(found[0].elements_ == std::vector<std::size_t>{1, 2, 3});  // the first column, down the card
  CHECK(found[1].elements_ == std::vector<std::size_t>{4, 5, 6});
  CHECK(found[0].id_ == "a1");
  CHECK(found[1].id_ == "a2");
}

TEST_CASE("rows replace a fragment of their class, and leave arrangements with other classes") {
  Elements elements = card();
  Arrangement fragment;
  fragment.id_ = "a1";
  fragment.elements_ = {4, 5, 6};
  fragment.positions_ = {0, 36, 81};
  std::vector<Arrangement> found = rows(elements, {fragment});
  REQUIRE(found.size() == 2);
  std::multiset<std::size_t> seen;
  for (const Arrangement& a : found) seen.insert(a.elements_.begin(), a.elements_.end());
  CHECK(seen == std::multiset<std::size_t>{1, 2, 3, 4, 5, 6});  // each pip in one row
  CHECK(found[0].id_ != found[1].id_);

  // A column arranged with another class's element is told: the rest holds too few for rows.
  const std::size_t other = elements.elements_.size();
  test::add_class(elements, {{Point(300, 300), 0.0, 1.0, false}, {Point(400, 300), 0.0, 1.0, false}}, 10.0);
  Arrangement mixed;
  mixed.id_ = "a1";
  mixed.elements_ = {4, 5, 6, other};
  mixed.positions_ = {0, 36, 81, 200};
  found = rows(elements, {mixed});
  CHECK(found.size() == 2);  // the mixed one, and the first column
  CHECK(found[0].elements_ == mixed.elements_);
  CHECK(found[1].elements_ == std::vector<std::size_t>{1, 2, 3});
}

TEST_CASE("a turned, scaled and moved card gives the same rows, scaled (metamorphic)") {
  const Elements elements = card();
  const Affine t = Geom::Rotate(33.0 * kDegree) * Geom::Scale(2.5) * Geom::Translate(-70, 400);
  const Elements moved = test::moved_by(elements, t);
  const std::vector<Arrangement> before = rows(elements), after = rows(moved);
  REQUIRE(before.size() == after.size());
  for (std::size_t k = 0; k < before.size(); ++k) {
    CHECK(after[k].elements_ == before[k].elements_);
    CHECK(after[k].spacing_ == Approx(2.5 * before[k].spacing_).epsilon(1e-9));
  }
}

TEST_CASE("scattered members, a step that jumps, overlapping motifs and random turns make no row") {
  SECTION("a step 60% over the other") { CHECK(rows(card(58.0)).empty()); }
  SECTION("members at random turns") { CHECK(rows(card(45.0, 9.0)).empty()); }
  SECTION("motifs that overlap their neighbours") {
    std::vector<test::Pose> poses;
    for (int k = 0; k < 5; ++k) poses.push_back({Point(10.0 * k, 0), 0.0, 1.0, false});
    Elements elements;
    test::add_class(elements, poses, 30.0);  // box diagonal 25, steps 10
    CHECK(rows(elements).empty());
  }
  SECTION("stars scattered over a sky, a few in line by chance") {
    std::uint64_t state = 5;
    auto next = [&]() {  // a fixed LCG: deterministic on every platform
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return double(state >> 11) / double(1ULL << 53);
    };
    std::vector<test::Pose> poses;
    for (int k = 0; k < 40; ++k) poses.push_back({Point(1000 * next(), 600 * next()), 0.0, 1.0, false});
    for (int k = 0; k < 3; ++k) poses.push_back({Point(100 + 60.0 * k, 650), 0.0, 1.0, false});
    Elements elements;
    test::add_class(elements, poses, 20.0);
    CHECK(rows(elements).empty());
  }
}
