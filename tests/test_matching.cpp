/// Matching (paper §4.3): signature candidates, Eq. 2 neighbourhood test, transform classes,
/// reversed path direction, corners, scaling, determinism. (Local look-alikes between unrelated
/// shapes do match here: rejecting them is verification's job, test_symmetry.)
#include <catch2/catch.hpp>

#include <2geom/transforms.h>

#include "support/scene_builder.h"
#include "support/scenes.h"
#include "vecsym/matching.h"

using namespace vecsym;

namespace {
std::vector<Match> matches_of(const std::vector<Geom::PathVector>& shapes, Samples* out = nullptr,
                              const MatchOptions& o = {}) {
  const Scene scene = vecsym::test::make_scene(shapes);
  Samples s = sample(scene);
  auto m = match(s, o);
  if (out) *out = s;
  return m;
}

/// Matches from the first node's run to the second's whose transform agrees with `t`.
int agreeing(const std::vector<Match>& ms, const Samples& s, SymmetryType type, const Affine& t) {
  int n = 0;
  for (const Match& m : ms) {
    if (m.type_ != type || s.run_[m.i_] != 0 || s.run_[m.j_] != 1) continue;
    const Point p = s.point(m.i_);
    if (Geom::L2(p * m.transform_ - p * t) < 0.01 * s.scale_.scene_size_) ++n;
  }
  return n;
}
}  // namespace

TEST_CASE("copies give matches of the right class and transform", "[matching]") {
  const Geom::PathVector a = vecsym::testing::motif("drop").paths_ * Geom::Scale(100) * Geom::Translate(100, 100);
  const Affine moves[] = {Geom::Translate(260, 40), Affine(Geom::Rotate(1.2) * Geom::Translate(300, -50)),
                          Affine(Geom::Scale(-1, 1) * Geom::Translate(450, 0)),
                          Affine(Geom::Scale(1.8) * Geom::Rotate(0.5) * Geom::Translate(200, 100))};
  const SymmetryType types[] = {SymmetryType::kTranslation, SymmetryType::kRotation, SymmetryType::kReflection,
                                SymmetryType::kScaling};
  for (int k = 0; k < 4; ++k) {
    Samples s;
    const auto ms = matches_of({a, a * moves[k]}, &s);
    INFO(to_string(types[k]));
    CHECK(agreeing(ms, s, types[k], moves[k]) >= 4);
    // Reversed path direction of the copy: still found, with reversed neighbour order.
    const auto rs = matches_of({a, (a * moves[k]).reversed()}, &s);
    CHECK(agreeing(rs, s, types[k], moves[k]) >= 4);
  }
}

TEST_CASE("straight-line art matches through corners", "[matching]") {
  const Geom::PathVector a = vecsym::testing::motif("bolt").paths_ * Geom::Scale(100) * Geom::Translate(100, 100);
  const Affine move = Geom::Rotate(2.0) * Geom::Translate(400, 300);
  Samples s;
  const auto ms = matches_of({a, a * move}, &s);
  CHECK(agreeing(ms, s, SymmetryType::kRotation, move) >= 4);
  for (const Match& m : ms) CHECK(m.corner_);
  MatchOptions no_corners;
  no_corners.corners_ = false;
  CHECK(matches_of({a, a * move}, nullptr, no_corners).empty());
}

TEST_CASE("matching is deterministic", "[matching]") {
  const Geom::PathVector a = vecsym::testing::motif("hook").paths_ * Geom::Scale(100);
  const Geom::PathVector b = vecsym::testing::motif("drop").paths_ * Geom::Scale(100) * Geom::Translate(300, 0);
  Samples s;
  const auto ms = matches_of({a, b}, &s);
  REQUIRE_FALSE(ms.empty());
  const auto again = matches_of({a, b});
  REQUIRE(again.size() == ms.size());
  for (std::size_t k = 0; k < ms.size(); ++k) CHECK((again[k].i_ == ms[k].i_ && again[k].j_ == ms[k].j_));
}
