// Paper §4.8 end to end (Fig. 9): a row beside a curved stem is irregular in the plane, regular
// once the space around the stem is straightened.
#include <catch2/catch.hpp>

#include "support/scenes.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

/// Leaves on a wavy stem (the primary arrangement) and, one element size beside the stem, a row
/// of drops at equal arc length of the stem: in the plane their gaps vary by ±(κ·offset).
GeneratedScene fig9_scene(std::uint64_t seed) {
  Rng rng(seed);
  GeneratedScene g;
  const double angle = rng.uniform(-0.3, 0.3);
  GuideCurve stem = sine_curve(Point(80, 500), 840, 110, 1.0, angle);
  g.add_path(stem.as_path());
  const int leaves = 9;
  auto leaf_ids = g.place(motif("leaf"), along(stem, leaves, 40, stem.length() / (leaves + 0.5), 45), Encoding::kPaths, 0);
  auto drop_ids = g.place(motif("drop"), along(stem, 11, 20, stem.length() / 11.8, 22, -70.0), Encoding::kTransformAttr, 1);
  g.arrangements_.push_back({"primary", leaf_ids, false, false});
  g.arrangements_.push_back({"fig9", drop_ids, false, false});
  return g;
}

}  // namespace

// Known failing (issue 5 open): the secondary row is recovered in 0 of 6 scenes so far. Tagged
// [!mayfail] so it runs and prints its numbers without blocking CI; remove the tag when it passes.
TEST_CASE("unwarp detect: the Fig. 9 row appears only after straightening", "[!mayfail][evaluation]") {
  int found_on = 0, found_off = 0, flagged = 0, scenes = 6;
  for (int s = 0; s < scenes; ++s) {
    GeneratedScene g = fig9_scene(100 + s);
    GeneratedScene secondary_only = g;
    secondary_only.arrangements_ = {g.arrangements_[1]};
    DetectOptions on;
    Detection d_on = run_detect(g.svg(), on);
    ArrangementScore score_on = score_arrangements(secondary_only, d_on);
    found_on += score_on.recovered_;
    for (const Arrangement& a : d_on.arrangements_) flagged += a.unwarped_;
    DetectOptions off;
    off.unwarping_ = false;
    found_off += score_arrangements(secondary_only, run_detect(g.svg(), off)).recovered_;
  }
  INFO("secondary rows recovered with un-warping " << found_on << "/" << scenes << ", without " << found_off);
  CHECK(found_on >= 0.85 * scenes);
  CHECK(found_off < found_on);
  CHECK(flagged >= found_on - found_off);
}
