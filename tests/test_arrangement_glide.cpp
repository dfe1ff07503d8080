// Glide reflections along paths (paper §4.5 future work): phantoms of consecutive
// mirrored elements, mirror-image classes joined, alternating leaves through the whole pipeline.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "arrangement_limits.h"
#include "support/scenes_offset.h"
#include "support/synthetic_elements.h"

using namespace vecsym;
using namespace vecsym::arrangement_detail;

namespace {


/// Leaves alternating sides of the x axis: left ones turned by +40°, right ones their mirror
/// images; every step of `step` is a glide reflection.
Elements alternating(int n, double step) {
  std::vector<test::Pose> poses;
  for (int k = 0; k < n; ++k)
    poses.push_back(k % 2 ? test::Pose{Point(step * k, -30.0), -40.0, 1.0, true}
                          : test::Pose{Point(step * k, 30.0), 40.0, 1.0, false});
  Elements elements;
  test::add_class(elements, poses, 30.0);
  return elements;
}


}  // namespace

TEST_CASE("glide phantoms sit between alternating elements, not between mirror pairs") {
  const Elements elements = alternating(8, 50.0);
  const auto phantoms = glide_phantoms(elements, elements.classes_[0], std::vector<bool>(8, false), {});
  REQUIRE(phantoms.size() == 4);  // (0, 1), (2, 3), … : evenly spaced, twice the step apart
  for (const Item& p : phantoms) {
    CHECK(std::abs(p.centroid_.y()) < 1e-6);
    CHECK(std::max(p.elements_[0], p.elements_[1]) - std::min(p.elements_[0], p.elements_[1]) == 1);
    CHECK(std::min(p.elements_[0], p.elements_[1]) % 2 == 0);
  }
  // Mirror pairs across the axis (§4.5) are involutions, not glides.
  std::vector<test::Pose> poses;
  for (int k = 0; k < 4; ++k) {
    poses.push_back({Point(100.0 * k, 30.0), 40.0, 1.0, false});
    poses.push_back({Point(100.0 * k, -30.0), -40.0, 1.0, true});
  }
  Elements pairs;
  test::add_class(pairs, poses, 30.0);
  for (const Item& p : glide_phantoms(pairs, pairs.classes_[0], std::vector<bool>(8, false), {}))
    CHECK(p.elements_[0] / 2 != p.elements_[1] / 2);
}

TEST_CASE("alternating mirrored elements are one glide arrangement, in order") {
  const Elements elements = alternating(10, 50.0);
  ArrangementOptions options;
  const auto found = find_arrangements(elements, options);
  REQUIRE(found.size() == 1);
  CHECK(found[0].glide_);
  CHECK_FALSE(found[0].mirrored_);
  REQUIRE(found[0].elements_.size() == 10);
  const bool forward = found[0].elements_.front() == 0;
  for (std::size_t k = 0; k < 10; ++k) CHECK(found[0].elements_[k] == (forward ? k : 9 - k));
  for (std::size_t k = 1; k < 10; ++k) CHECK(found[0].positions_[k] > found[0].positions_[k - 1]);
  CHECK(found[0].spacing_ == Approx(50.0).epsilon(0.01));
  options.glide_ = false;
  for (const Arrangement& a : find_arrangements(elements, options)) CHECK(a.elements_.size() < 8);
}

TEST_CASE("alternating mirrored leaves along curves and rings") {
  for (const char* name : {"glide-curve", "glide-ring"}) {
    const auto& c = testing::offset_category(name);
    const testing::ComparisonRow row = testing::compare({c}, {}).front();
    const testing::CategoryTally &on = row.on_, &off = row.off_;
    std::printf("%s\n", testing::comparison_line(row).c_str());
    INFO(name);
    CHECK(on.recall() >= 0.85);
    CHECK(on.false_ * 10 <= on.scenes_);
    CHECK(off.recall() < 0.5);
  }
}

TEST_CASE("a motif and its mirror image in two classes become one class with mirrored frames") {
  // Hooks alternating sides of a straight line: left and right ones are related by glides
  // only, which matching does not pair, so the element stage finds two classes.
  testing::GeneratedScene g;
  const testing::GuideCurve line = testing::line_curve(Point(100, 500), Point(900, 500));
  const testing::Motif hook = testing::motif("hook");
  g.place(hook, testing::along(line, 5, 80, 160, 45, 25), testing::Encoding::kPaths, 0);
  g.place(hook, testing::along(line, 5, 160, 160, 45, 25, 1.0, false, true), testing::Encoding::kPaths, 1);
  DetectOptions options;
  options.arrangement_.glide_ = false;
  options.unwarping_ = false;
  Detection d = testing::run_detect(g.svg(), options);
  REQUIRE(d.elements_.elements_.size() == 10);
  REQUIRE(d.elements_.classes_.size() == 2);
  join_mirrored_classes(d.samples_, d.elements_);
  REQUIRE(d.elements_.classes_.size() == 1);
  int mirrored = 0;
  for (const Element& e : d.elements_.elements_) {
    CHECK(e.class_ == 0);
    mirrored += e.frame_.mirrored_;
  }
  CHECK(mirrored == 5);
  const auto found = find_arrangements(d.elements_, {});
  REQUIRE(found.size() == 1);
  CHECK(found[0].glide_);
  CHECK(found[0].elements_.size() == 10);
  // detect() joins them when glide reflections are on.
  options.arrangement_.glide_ = true;
  const Detection with_glide = testing::run_detect(g.svg(), options);
  CHECK(with_glide.elements_.classes_.size() == 1);
}
