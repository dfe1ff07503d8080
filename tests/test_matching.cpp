/// Matching (paper §4.3): signature candidates, Eq. 2 neighbourhood test, transform classes,
/// reversed path direction, corners, scaling, determinism, copies carried from their original.
/// (Local look-alikes between unrelated shapes do match here: rejecting them is verification's
/// job, test_symmetry.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <2geom/transforms.h>

#include "support/scene_builder.h"
#include "support/scenes.h"
#include "vecsym/matching.h"

#include "run_copies.h"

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

namespace {
bool same_match(const Match& a, const Match& b) {
  return a.i_ == b.i_ && a.j_ == b.j_ && a.type_ == b.type_ && a.transform_ == b.transform_ &&
         a.scale_ == b.scale_ && a.reversed_ == b.reversed_ && a.corner_ == b.corner_;
}

/// For each sample of `now`, the sample of `before` with the same position in a run of equal
/// positions, or −1.
std::vector<long> twins(const Samples& now, const Samples& before) {
  std::vector<long> out(now.size(), -1);
  for (const SampleRun& r : now.runs_)
    for (const SampleRun& o : before.runs_) {
      if (o.size() != r.size()) continue;
      bool equal = true;
      for (std::size_t k = 0; k < r.size() && equal; ++k)
        equal = now.x_[r.begin_ + k] == before.x_[o.begin_ + k] && now.y_[r.begin_ + k] == before.y_[o.begin_ + k];
      if (!equal) continue;
      for (std::size_t k = 0; k < r.size(); ++k) out[r.begin_ + k] = long(o.begin_ + k);
      break;
    }
  return out;
}
}  // namespace

TEST_CASE("matching that reads an earlier pass gives exactly the matches of a full pass", "[matching]") {
  // The first four curves are shared, in the same place in both scenes; the last differs. Rigid,
  // mirrored and scaled copies and corners, so that every candidate list is read.
  const Geom::PathVector drop = vecsym::testing::motif("drop").paths_ * Geom::Scale(100) * Geom::Translate(100, 100);
  const Geom::PathVector bolt = vecsym::testing::motif("bolt").paths_ * Geom::Scale(100) * Geom::Translate(100, 400);
  // A frame gives both scenes one size, so one sample spacing.
  const Geom::PathVector frame(Geom::Path(Geom::Rect(0, 0, 1000, 1000)));
  const std::vector<Geom::PathVector> shared = {frame, drop, drop * Geom::Scale(-1, 1) * Geom::Translate(500, 0),
                                                drop * Geom::Scale(1.7) * Geom::Rotate(0.4) * Geom::Translate(300, 200)};
  std::vector<Geom::PathVector> before_shapes = shared, now_shapes = shared;
  before_shapes.push_back(bolt);
  now_shapes.push_back(bolt * Geom::Rotate(2.0) * Geom::Translate(600, 500));
  now_shapes.push_back(drop * Geom::Rotate(1.0) * Geom::Translate(700, 100));
  const Samples before = sample(vecsym::test::make_scene(before_shapes));
  const Samples now = sample(vecsym::test::make_scene(now_shapes));
  REQUIRE(before.spacing_ == now.spacing_);
  const std::vector<Match> earlier_matches = match(before);
  EarlierMatch earlier{&before, &earlier_matches, twins(now, before)};
  REQUIRE(std::count(earlier.same_.begin(), earlier.same_.end(), -1L) > 0);

  const std::vector<Match> full = match(now);
  for (int threads : {1, 2}) {
    const std::vector<Match> read = match(now, {}, threads, earlier);
    REQUIRE(read.size() == full.size());
    for (std::size_t k = 0; k < full.size(); ++k) CHECK(same_match(read[k], full[k]));
  }
  // The outcomes really are read: marked in the earlier pass, the marks come through.
  std::vector<Match> marked = earlier_matches;
  for (Match& m : marked) m.reversed_ = !m.reversed_;
  const EarlierMatch marked_earlier{&before, &marked, earlier.same_};
  const std::vector<Match> read = match(now, {}, 1, marked_earlier);
  REQUIRE(read.size() == full.size());
  std::size_t flipped = 0;
  for (std::size_t k = 0; k < full.size(); ++k) flipped += read[k].reversed_ != full[k].reversed_;
  CHECK(flipped > 0);
  CHECK(flipped < full.size());  // the pairs with the new curves are tested again
}

namespace {
/// `t` with every coefficient rounded to six decimals, as transform attributes are written.
Affine rounded(const Affine& t) {
  Affine r;
  for (int k = 0; k < 6; ++k) r[k] = std::round(t[k] * 1e6) / 1e6;
  return r;
}
}  // namespace

TEST_CASE("runs pasted and turned take their original's matches, the same as testing them", "[matching]") {
  // A leaf (outline and open vein) and a bolt (corners), each with copies turned and moved by
  // rounded transforms; beside them shapes that are no copies: a mirrored and a scaled leaf.
  const Geom::PathVector leaf = vecsym::testing::motif("leaf").paths_ * Geom::Scale(100) * Geom::Translate(100, 100);
  const Geom::PathVector bolt = vecsym::testing::motif("bolt").paths_ * Geom::Scale(80) * Geom::Translate(150, 700);
  const Geom::PathVector frame(Geom::Path(Geom::Rect(0, 0, 1000, 1000)));
  std::vector<Geom::PathVector> shapes = {frame, leaf, bolt};
  for (int k = 1; k <= 4; ++k) {
    shapes.push_back(leaf * rounded(Geom::Rotate(0.9 * k) * Geom::Translate(180.0 * k, 60.0 * k)));
    shapes.push_back(bolt * rounded(Geom::Rotate(-1.3 * k) * Geom::Translate(150.0 * k, -40.0 * k)));
  }
  shapes.push_back(leaf * Geom::Scale(-1, 1) * Geom::Translate(900, 300));
  shapes.push_back(leaf * Geom::Scale(1.6) * Geom::Rotate(0.3) * Geom::Translate(300, 500));
  const Samples s = sample(vecsym::test::make_scene(shapes));

  // The copies are found, and only they: 4 of each leaf run and of the bolt.
  const RunCopies copies = find_run_copies(s, 1e-5 * s.scale_.scene_size_);
  const long found = std::count_if(copies.original_.begin(), copies.original_.end(), [](long o) { return o >= 0; });
  CHECK(found == 4 * long(leaf.size() + bolt.size()));

  MatchOptions tested;
  tested.copies_ = false;
  const std::vector<Match> all = match(s, tested);
  REQUIRE(all.size() > 100);
  for (int threads : {1, 2}) {
    const std::vector<Match> carried = match(s, {}, threads);
    REQUIRE(carried.size() == all.size());
    std::size_t far = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      const Match &a = carried[k], &b = all[k];
      CHECK((a.i_ == b.i_ && a.j_ == b.j_ && a.type_ == b.type_ && a.reversed_ == b.reversed_ && a.corner_ == b.corner_));
      for (int c = 0; c < 6; ++c) far += std::abs(a.transform_[c] - b.transform_[c]) > 1e-6 * (c < 4 ? 1 : s.scale_.scene_size_);
    }
    CHECK(far == 0);
  }
}
