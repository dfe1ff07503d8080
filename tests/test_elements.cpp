// find_elements() end to end on generated SVG scenes (paper §4.4, Eq. 3–4): one element per
// motif instance (outline and vein together), in every encoding; centroids within 1% of the
// scene size; one class per motif; frames relative to the prototype.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <set>

#include "support/scenes.h"
#include "transform_fit.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

/// Index of the detected element nearest to `c` within `tol`, or -1.
long nearest_element(const Detection& d, Point c, double tol) {
  long best = -1;
  for (std::size_t e = 0; e < d.elements_.elements_.size(); ++e) {
    const double dist = Geom::distance(c, d.elements_.elements_[e].centroid_);
    if (dist < tol) {
      tol = dist;
      best = long(e);
    }
  }
  return best;
}

struct Found {
  int truth = 0, found = 0, one_class = 0, frames_ok = 0;
  double worst = 0.0;  ///< centroid error, fraction of scene size
};

/// Each truth instance found as one element; the instances share one class; the frame of each
/// relative to the first instance's agrees with the truth transforms (angle 2°, scale 2%).
Found check_instances(const GeneratedScene& g, const Detection& d, const std::vector<int>& ids) {
  Found f;
  const double size = d.scene_.size_;
  std::vector<long> det;
  for (int t : ids) {
    ++f.truth;
    const long e = nearest_element(d, g.elements_[std::size_t(t)].centroid_, 0.01 * size);
    det.push_back(e);
    if (e < 0) continue;
    ++f.found;
    f.worst = std::max(f.worst, Geom::distance(g.elements_[std::size_t(t)].centroid_,
                                               d.elements_.elements_[std::size_t(e)].centroid_) / size);
  }
  if (det.empty() || det.front() < 0) return f;
  const Element& first = d.elements_.elements_[std::size_t(det.front())];
  const Affine truth_first = g.elements_[std::size_t(ids.front())].transform_;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (det[k] < 0) continue;
    const Element& e = d.elements_.elements_[std::size_t(det[k])];
    if (e.class_ != first.class_) continue;
    ++f.one_class;
    // first → e, detected and true.
    const Affine got = first.from_prototype_.inverse() * e.from_prototype_;
    const Affine want = truth_first.inverse() * g.elements_[std::size_t(ids[k])].transform_;
    const double dangle = std::abs(wrap_angle(rotation_angle(got) - rotation_angle(want))) / kDegree;
    const double dscale = std::abs(similarity_scale(got) / similarity_scale(want) - 1.0);
    if (is_mirrored(got) == is_mirrored(want) && dangle < 2.0 && dscale < 0.02) ++f.frames_ok;
  }
  return f;
}

GeneratedScene leaf_row(std::uint64_t seed, Encoding encoding, const std::string& name = "leaf") {
  Rng rng(seed);
  GeneratedScene g;
  const double angle = rng.uniform(-kPi, kPi);
  const Point dir(std::cos(angle), std::sin(angle));
  const int n = rng.integer(4, 8);
  const double spacing = rng.uniform(90, 130);
  GuideCurve line = line_curve(Point(500, 500) - 0.5 * n * spacing * dir, Point(500, 500) + 0.5 * n * spacing * dir);
  auto ids = g.place(motif(name), along(line, n, 0.5 * spacing, spacing, 60, 0.0), encoding, 0);
  g.arrangements_.push_back({"row", ids, false, false});
  return g;
}

}  // namespace

TEST_CASE("a row of leaves gives one element per leaf, in every encoding") {
  const std::vector<std::pair<Encoding, const char*>> encodings = {
      {Encoding::kPaths, "paths"}, {Encoding::kTransformAttr, "transform"}, {Encoding::kSubpaths, "subpaths"},
      {Encoding::kUse, "use"}, {Encoding::kNestedGroups, "nested groups"}};
  for (const auto& [encoding, name] : encodings) {
    Found total;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      GeneratedScene g = leaf_row(seed, encoding);
      const Detection d = run_detect(g.svg());
      const Found f = check_instances(g, d, g.arrangements_.front().elements_);
      total.truth += f.truth;
      total.found += f.found;
      total.one_class += f.one_class;
      total.frames_ok += f.frames_ok;
      total.worst = std::max(total.worst, f.worst);
      // The leaf's outline and vein are one element.
      for (const Element& e : d.elements_.elements_) CHECK(e.ranges_.size() >= 2);
    }
    std::printf("elements, %-14s %d/%d found, %d in one class, %d frames right, worst centroid %.4f\n",
                name, total.found, total.truth, total.one_class, total.frames_ok, total.worst);
    INFO(name);
    CHECK(total.found >= 0.9 * total.truth);
    CHECK(total.one_class >= 0.9 * total.truth);
    CHECK(total.frames_ok >= 0.9 * total.truth);
    CHECK(total.worst <= 0.01);
  }
}

TEST_CASE("mirrored and scaled instances keep their class, and frames say so") {
  Found total;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Rng rng(seed);
    GeneratedScene g;
    GuideCurve stem = s_curve(Point(150, 500), 700, rng.uniform(80, 140), rng.uniform(-0.4, 0.4));
    const int n = 5;
    auto left = g.place(motif("leaf"), along(stem, n, 60, 120, 50, 30.0), Encoding::kPaths, 0);
    auto right = g.place(motif("leaf"), along(stem, n, 60, 120, 50, 30.0, 1.0, false, true), Encoding::kPaths, 0);
    std::vector<int> both = left;
    both.insert(both.end(), right.begin(), right.end());
    const Found f = check_instances(g, run_detect(g.svg()), both);
    total.truth += f.truth;
    total.found += f.found;
    total.one_class += f.one_class;
    total.frames_ok += f.frames_ok;
  }
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    GeneratedScene g;
    GuideCurve line = line_curve(Point(100, 400), Point(900, 400));
    auto ids = g.place(motif("leaf"), along(line, 6, 40, 120, 40, 0.0, 1.15), Encoding::kPaths, 0);
    const Found f = check_instances(g, run_detect(g.svg()), ids);
    total.truth += f.truth;
    total.found += f.found;
    total.one_class += f.one_class;
    total.frames_ok += f.frames_ok;
  }
  std::printf("elements, mirrored+scaled %d/%d found, %d in one class, %d frames right\n", total.found,
              total.truth, total.one_class, total.frames_ok);
  CHECK(total.found >= 0.9 * total.truth);
  CHECK(total.one_class >= 0.9 * total.truth);
  CHECK(total.frames_ok >= 0.9 * total.truth);
}

TEST_CASE("a shape that repeats nowhere is no element") {
  GeneratedScene g;
  Rng rng(3);
  g.distractor(rng, Point(300, 300), 80);
  g.distractor(rng, Point(600, 500), 80);
  const Detection d = run_detect(g.svg());
  CHECK(d.elements_.elements_.empty());
}

TEST_CASE("leaves scaled along a path keep their vein (paper §4.6)") {
  // Steps of 1.08-1.16 match as rigid or with the rough scale of a curvature ratio; the element
  // is still the outline and the vein, and its frame has the step's scale.
  for (double step : {1.08, 1.12, 1.16}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Rng rng(seed);
      GeneratedScene g;
      g.jitter_ = 0.003;
      g.jitter_seed_ = seed;
      GuideCurve c = s_curve(Point(120, 500), 780, rng.uniform(60, 120), rng.uniform(-0.5, 0.5));
      auto ids = g.place(motif("leaf"), along(c, 6, 40, 120, 30, 0.0, step), Encoding::kPaths, 0);
      const Detection d = run_detect(g.svg());
      const Found f = check_instances(g, d, ids);
      INFO("step " << step << " seed " << seed);
      CHECK(f.found == f.truth);
      CHECK(f.one_class == f.truth);
      CHECK(f.frames_ok == f.truth);
      for (int id : ids) {
        const long e = nearest_element(d, g.elements_[std::size_t(id)].centroid_, 0.01 * d.scene_.size_);
        if (e >= 0) CHECK(d.elements_.elements_[std::size_t(e)].ranges_.size() == 2);
      }
    }
  }
}

TEST_CASE("pieces of one closed outline in one class leave its longest piece, and no scaled look-alike") {
  Samples samples;
  samples.runs_ = {SampleRun{0, 100, 0, true, 100.0}, SampleRun{100, 200, 1, true, 100.0},
                   SampleRun{200, 300, 2, false, 100.0}};
  Elements elements;
  auto add = [&](std::size_t cls, std::size_t run, std::size_t begin, std::size_t end, double length) {
    Element e;
    e.ranges_ = {SampleRange{run, begin, end}};
    e.whole_subpaths_ = end - begin == samples.runs_[run].size();
    e.length_ = length;
    e.centroid_ = Point(double(begin), 0.0);
    e.class_ = cls;
    elements.elements_.push_back(e);
    if (elements.classes_.size() <= cls) elements.classes_.resize(cls + 1);
    elements.classes_[cls].elements_.push_back(elements.elements_.size() - 1);
  };
  // A motif (the whole closed run 1) with three pieces of closed run 0 and two of open run 2.
  add(0, 1, 100, 200, 10.0);
  add(0, 0, 0, 20, 10.0);
  add(0, 0, 30, 52, 11.0);  // the longest piece of run 0
  add(0, 0, 60, 80, 10.0);
  add(0, 2, 200, 220, 10.0);
  add(0, 2, 230, 250, 10.0);
  // Two pieces of run 0 and nothing else: the outline's own repeat.
  add(1, 0, 0, 10, 5.0);
  add(1, 0, 50, 60, 5.0);
  drop_outline_pieces(elements, samples, 0.05);
  REQUIRE(elements.classes_.size() == 1);
  std::vector<double> kept;
  for (std::size_t e : elements.classes_[0].elements_) kept.push_back(elements.elements_[e].centroid_.x());
  CHECK(kept == std::vector<double>{100.0, 30.0, 200.0, 230.0});
  CHECK(elements.elements_.size() == 4);

  // A pair at two sizes: a piece of a closed outline and a whole curve is a scaled look-alike;
  // two whole curves are a motif at two sizes.
  add(1, 0, 0, 50, 50.0);
  add(1, 2, 200, 300, 100.0);
  elements.elements_.back().frame_.scale_ = 1.9;
  add(2, 1, 100, 200, 50.0);
  add(2, 2, 200, 300, 100.0);
  elements.elements_.back().frame_.scale_ = 1.9;
  drop_outline_pieces(elements, samples, 0.05);
  REQUIRE(elements.classes_.size() == 2);
  CHECK(elements.classes_[1].elements_.size() == 2);
  CHECK(elements.elements_[elements.classes_[1].elements_[0]].ranges_.front().run_ == 1);
}
