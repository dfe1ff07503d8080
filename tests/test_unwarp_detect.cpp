// Paper §4.8 end to end (Fig. 9): a row beside a curved stem is irregular in the plane, regular
// once the space around the stem is straightened.
#include <catch2/catch.hpp>

#include <cstdio>

#include "support/scenes_limits.h"

using namespace vecsym;
using namespace vecsym::testing;

TEST_CASE("unwarp detect: the Fig. 9 row appears only after straightening", "[evaluation]") {
  const ComparisonRow row = compare({fig9_category()}, {}).front();
  const CategoryTally &with = row.on_, &without = row.off_;
  std::printf("%s\n", comparison_line(row).c_str());
  INFO("secondary rows recovered with un-warping " << with.recovered_ << "/" << with.truth_ << ", without "
                                                   << without.recovered_);
  CHECK(with.recall() >= 0.85);
  // The capability does the work: without straightening the row is not found.
  CHECK(without.recall() < 0.5);
}

TEST_CASE("unwarp detect: findings in straightened space are flagged and mapped back", "[unwarp]") {
  const GeneratedScene g = fig9_scene(100);
  const Detection d = run_detect(g.svg());
  int flagged = 0;
  for (const Arrangement& a : d.arrangements_) {
    if (!a.unwarped_) continue;
    ++flagged;
    CHECK(a.kind_ == ArrangementKind::kCurvilinear);
    REQUIRE(a.positions_.size() == a.elements_.size());
    // Mapped back: every element's centroid lies close to a drop, and its frame carries the
    // class prototype onto it (what Edit and Brush rely on).
    for (std::size_t e : a.elements_) {
      const Element& el = d.elements_.elements_[e];
      const Element& proto = d.elements_.elements_[d.elements_.classes_[el.class_].prototype_];
      CHECK(Geom::distance(proto.centroid_ * el.from_prototype_, el.centroid_) < 0.005 * d.scene_.size_);
      const Point c = el.centroid_;
      double nearest = 1e300;
      for (const TruthElement& t : g.elements_) nearest = std::min(nearest, Geom::distance(t.centroid_, c));
      CHECK(nearest < 0.01 * d.scene_.size_);
    }
  }
  CHECK(flagged >= 1);
}

TEST_CASE("unwarp detect: re-detection in the band finds the Fig. 9 row too", "[unwarp]") {
  // UnwarpOptions::redetect_: sampling, matching, symmetries and elements again on the
  // straightened curves (the paper's procedure to the letter) instead of carrying the elements.
  SceneCategory one = fig9_category();
  one.scenes_ = 1;
  const CategoryTally redetected = run_category(one, [](DetectOptions& o) { o.unwarp_.redetect_ = true; });
  CHECK(redetected.recovered_ == 1);
}
