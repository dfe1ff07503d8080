// Hand-placed rings (arrange_rings): a class set by eye all round one circle, at uneven steps,
// nearer and farther, at a few fixed turns or turned with the ring, is one closed arrangement;
// an arc, a disc and outline pieces at random turns are none.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "support/synthetic_elements.h"
#include "vecsym/arrangement.h"

using namespace vecsym;

namespace {

enum class Turns { kFew, kWithRing, kRandom };

/// n elements round (500, 500) at radius 250: steps between 0.5 and 1.5 mean steps over `sweep`
/// radians, radii alternately 15% in and out (with `spread`, anywhere from 0.2 to 1.0 radius).
Elements placed(int n, Turns turns, double sweep = 2 * kPi, bool spread = false) {
  std::uint64_t state = 11;
  auto next = [&]() {  // a fixed LCG: deterministic on every platform
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53);
  };
  std::vector<double> steps;
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += steps.emplace_back(0.5 + next());
  std::vector<test::Pose> poses;
  double at = 0.0;
  for (int k = 0; k < n; ++k) {
    const double polar = at / total * sweep;
    at += steps[std::size_t(k)];
    const double r = spread ? 250.0 * (0.2 + 0.8 * next()) : 250.0 * (k % 2 ? 1.15 : 0.85);
    double angle = 0.0;
    if (turns == Turns::kFew) angle = 30.0 * (k % 3) + 4.0 * (next() - 0.5);
    if (turns == Turns::kWithRing) angle = polar / kDegree + 90.0 + 16.0 * (next() - 0.5);
    if (turns == Turns::kRandom) angle = 360.0 * next();
    poses.push_back({Point(500, 500) + r * Point(std::cos(polar), std::sin(polar)), angle, 1.0, false});
  }
  Elements elements;
  test::add_class(elements, poses, 150.0);
  return elements;
}

}  // namespace

TEST_CASE("sprigs placed by eye round a ring at a few turns are one closed ring") {
  const Elements elements = placed(17, Turns::kFew);
  std::vector<Arrangement> found;
  arrange_rings(elements, {}, found);
  REQUIRE(found.size() == 1);
  const Arrangement& a = found[0];
  CHECK(a.closed_);
  CHECK(a.kind_ == ArrangementKind::kCircular);
  CHECK(a.id_ == "a1");
  REQUIRE(a.elements_.size() == 17);
  for (std::size_t k = 0; k < 17; ++k) CHECK(a.elements_[k] == k);  // in angular order from the first
  for (std::size_t k = 1; k < 17; ++k) CHECK(a.positions_[k] > a.positions_[k - 1]);
  CHECK(a.spacing_ == Approx(2 * kPi * 250.0 / 17).epsilon(0.05));
  CHECK(a.confidence_ >= 0.5);
  CHECK(a.confidence_ < 1.0);  // the steps are uneven
}

TEST_CASE("a turned, scaled and moved drawing gives the same ring, scaled (metamorphic)") {
  const Elements elements = placed(17, Turns::kFew);
  const Affine t = Geom::Translate(-500, -500) * Geom::Rotate(37.0 * kDegree) * Geom::Scale(2.0) * Geom::Translate(90, -40);
  const Elements moved = test::moved_by(elements, t);
  std::vector<Arrangement> before, after;
  arrange_rings(elements, {}, before);
  arrange_rings(moved, {}, after);
  REQUIRE(before.size() == 1);
  REQUIRE(after.size() == 1);
  CHECK(after[0].elements_ == before[0].elements_);  // from the first member, by growing angle
  CHECK(after[0].spacing_ == Approx(2.0 * before[0].spacing_));
  CHECK(after[0].confidence_ == Approx(before[0].confidence_));
}

TEST_CASE("rays turned with the ring, within 8 degrees, are one ring") {
  std::vector<Arrangement> found;
  arrange_rings(placed(12, Turns::kWithRing), {}, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].elements_.size() == 12);
}

TEST_CASE("pieces at random turns, an arc and a disc make no ring") {
  for (const Elements& elements : {placed(12, Turns::kRandom), placed(12, Turns::kFew, kPi),
                                   placed(12, Turns::kFew, 2 * kPi, true), placed(5, Turns::kFew)}) {
    std::vector<Arrangement> found;
    arrange_rings(elements, {}, found);
    CHECK(found.empty());
  }
}

TEST_CASE("a ring replaces the fragments of its class, and a class arranged whole is left") {
  const Elements elements = placed(17, Turns::kFew);
  Arrangement fragment;
  fragment.id_ = "a4";
  fragment.elements_ = {3, 4, 5, 6, 7};
  std::vector<Arrangement> found = {fragment};
  arrange_rings(elements, {}, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].elements_.size() == 17);
  CHECK(found[0].id_ == "a1");  // the ids after those still in use

  Arrangement whole = fragment;
  whole.elements_.clear();
  for (std::size_t k = 0; k < 17; ++k) whole.elements_.push_back(k);
  found = {whole};
  arrange_rings(elements, {}, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].id_ == "a4");
}
