// Arrangements end to end: generated SVG scenes with ground truth through
// the whole pipeline (vecsym::detect). Per category at least 90% of the true arrangements are
// recovered, at most one false arrangement per ten scenes, element centroids within 1% of the
// scene size. Prints the table. Then the on/off comparison of the capabilities past the paper on
// every category.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

#include "support/scene_table.h"
#include "support/scenes_clutter.h"
#include "support/scenes_limits.h"
#include "support/scenes_offset.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

constexpr int kScenes = 10;  // per category

/// Motifs that no rotation maps onto their mirror image (mirrored pairs must be told apart).
std::string pick_motif(Rng& rng) {
  const std::vector<std::string> names = {"leaf", "hook", "drop", "paisley"};
  return names[std::size_t(rng.integer(0, int(names.size()) - 1))];
}

using Maker = SceneMaker;

void place_row(GeneratedScene& g, Rng& rng, Encoding enc, const std::string& category) {
  const double angle = rng.uniform(-kPi, kPi);
  const int n = rng.integer(5, 9);
  const double spacing = rng.uniform(80, 110);
  const Point dir(std::cos(angle), std::sin(angle));
  GuideCurve line = line_curve(Point(500, 500) - 0.5 * n * spacing * dir, Point(500, 500) + 0.5 * n * spacing * dir);
  auto ids = g.place(motif(pick_motif(rng)), along(line, n, 0.5 * spacing, spacing, 50, 0.0), enc, 0);
  g.arrangements_.push_back({category, ids, false, false});
}

void place_curve(GeneratedScene& g, Rng& rng, Encoding enc, const std::string& category,
                 const GuideCurve& curve) {
  const double spacing = rng.uniform(85, 110);
  const int n = std::min(int(curve.length() / spacing) - 1, 10);
  auto ids = g.place(motif(pick_motif(rng)),
                     along(curve, n, 0.5 * (curve.length() - (n - 1) * spacing), spacing, 45, 0.0), enc, 0);
  g.arrangements_.push_back({category, ids, false, false});
}

const std::map<std::string, Maker>& makers() {
  static const std::map<std::string, Maker> m = {
      {"row", [](GeneratedScene& g, Rng& r, Encoding e) { place_row(g, r, e, "row"); }},
      {"ring",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         const int n = r.integer(5, 16);
         const double radius = std::max(150.0, n * 85.0 / (2 * kPi));
         GuideCurve c = circle_curve(Point(500, 500), radius, r.uniform(0, 2 * kPi));
         auto ids = g.place(motif(pick_motif(r)), along(c, n, 0.0, c.length() / n, 45, 0.0), e, 0);
         g.arrangements_.push_back({"ring", ids, true, false});
       }},
      {"s-curve",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         place_curve(g, r, e, "s-curve", s_curve(Point(150, 500), 750, r.uniform(100, 180), r.uniform(-0.5, 0.5)));
       }},
      {"sine",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         place_curve(g, r, e, "sine", sine_curve(Point(100, 500), 800, r.uniform(60, 100), 1.0, r.uniform(-0.3, 0.3)));
       }},
      {"spiral",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         place_curve(g, r, e, "spiral", spiral_curve(Point(500, 500), r.uniform(150, 200), r.uniform(330, 400), 0.6));
       }},
      {"mirrored-stem",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         GuideCurve stem = s_curve(Point(150, 500), 750, r.uniform(80, 150), r.uniform(-0.5, 0.5));
         if (r.integer(0, 1)) g.add_path(stem.as_path());  // with and without the stem drawn
         const int n = r.integer(4, 7);
         const double spacing = stem.length() / (n + 1);
         const Motif m = motif(pick_motif(r));
         auto left = g.place(m, along(stem, n, spacing, spacing, 45, 30.0), e, 0);
         auto right = g.place(m, along(stem, n, spacing, spacing, 45, 30.0, 1.0, false, true), e, 0);
         std::vector<int> ids;
         for (int k = 0; k < n; ++k) {
           ids.push_back(left[std::size_t(k)]);
           ids.push_back(right[std::size_t(k)]);
         }
         g.arrangements_.push_back({"mirrored-stem", ids, false, true});
       }},
      {"scaled-constant",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         GuideCurve c = s_curve(Point(120, 500), 780, r.uniform(60, 120), r.uniform(-0.5, 0.5));
         auto ids = g.place(motif(pick_motif(r)), along(c, 7, 40, 110, 30, 0.0, r.uniform(1.08, 1.14)), e, 0);
         g.arrangements_.push_back({"scaled-constant", ids, false, false});
       }},
      {"scaled-proportional",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         GuideCurve c = s_curve(Point(120, 500), 780, r.uniform(60, 120), r.uniform(-0.5, 0.5));
         auto ids = g.place(motif(pick_motif(r)), along(c, 7, 40, 70, 30, 0.0, r.uniform(1.12, 1.18), true), e, 0);
         g.arrangements_.push_back({"scaled-proportional", ids, false, false});
       }},
      {"merged",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         // Two element types alternating along one path: one arrangement once merged (§4.7).
         GuideCurve c = s_curve(Point(120, 500), 780, r.uniform(60, 120), r.uniform(-0.5, 0.5));
         const int n = 5;
         const double step = r.uniform(60, 70), start = 0.5 * (c.length() - (2 * n - 1) * step);
         auto a = g.place(motif("leaf"), along(c, n, start, 2 * step, 40, 0.0), e, 0);
         auto b = g.place(motif("drop"), along(c, n, start + step, 2 * step, 35, 0.0), e, 1);
         std::vector<int> ids;
         for (int k = 0; k < n; ++k) {
           ids.push_back(a[std::size_t(k)]);
           ids.push_back(b[std::size_t(k)]);
         }
         g.arrangements_.push_back({"merged", ids, false, false});
       }},
      {"parallel-rows",
       [](GeneratedScene& g, Rng& r, Encoding e) {
         const double angle = r.uniform(-kPi, kPi), spacing = r.uniform(85, 105);
         const Point u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
         const int n = r.integer(5, 7);
         const Motif m = motif(pick_motif(r));
         const double gap = r.uniform(0.9, 1.1) * spacing, shift = r.uniform(0.0, 0.3) * spacing;
         for (int row = 0; row < 2; ++row) {
           const Point a = Point(500, 500) - 0.5 * n * spacing * u + (row ? gap * 0.5 : -gap * 0.5) * v + (row ? shift : 0.0) * u;
           GuideCurve line = line_curve(a, a + n * spacing * u);
           auto ids = g.place(m, along(line, n, 0.5 * spacing, spacing, 45, 0.0), e, row);
           g.arrangements_.push_back({"parallel-rows", ids, false, false});
         }
       }},
  };
  return m;
}

/// The paper's categories as rows of the scene table (defaults, no capability of their own).
std::vector<SceneCategory> earlier_categories() {
  std::vector<SceneCategory> rows;
  for (const auto& [name, make] : makers()) rows.push_back(placed_category(name, make));
  return rows;
}

}  // namespace

TEST_CASE("arrangements end to end on generated scenes") {
  int scenes = 0, false_total = 0;
  double worst = 0.0;
  std::vector<std::pair<std::string, CategoryTally>> tally;
  for (const SceneCategory& c : earlier_categories()) {
    tally.emplace_back(c.name_, run_category(c));
    const CategoryTally& t = tally.back().second;
    scenes += t.scenes_;
    false_total += t.false_;
    worst = std::max(worst, t.worst_);
  }
  std::printf("arrangements end to end (%d scenes per category, encodings rotate, jitter 0.3%%, 2 distractors)\n",
              kScenes);
  std::printf("category              truth  recovered  false  worst centroid/scene\n");
  for (const auto& [category, t] : tally)
    std::printf("%-20s %6d %8.1f%% %6d %10.4f\n", category.c_str(), t.truth_, 100.0 * t.recall(), t.false_, t.worst_);
  std::printf("false arrangements per 10 scenes: %.2f; worst centroid error %.4f of scene size\n",
              10.0 * false_total / scenes, worst);
  for (const auto& [category, t] : tally) {
    INFO(category);
    CHECK(t.recovered_ >= 0.9 * t.truth_);
  }
  CHECK(false_total * 10 <= scenes);
  CHECK(worst <= 0.01);
}

// The same categories among harder distractors (scenes_clutter.h): congruent decoys at random
// poses, a second class of a similar size and clutter beside each step of the path. A false
// arrangement costs more than a missed one: F1 at least 0.95 per category.
TEST_CASE("arrangements among congruent decoys and a similar class with clutter beside the path", "[evaluation]") {
  std::printf("arrangements among harder distractors (%d scenes per category)\n", kScenes);
  std::printf("category              truth  recovered  false     F1   (every chain: false     F1)\n");
  for (const auto& [name, make] : makers()) {
    const SceneCategory category = cluttered_category(name, make);
    const CategoryTally t = run_category(category);
    const CategoryTally all = run_category(category, [](DetectOptions& o) { o.arrangement_.min_confidence_ = 0.0; });
    std::printf("%-20s %6d %8.1f%% %6d %6.3f %20d %6.3f\n", name.c_str(), t.truth_, 100.0 * t.recall(), t.false_,
                arrangement_f1(t), all.false_, arrangement_f1(all));
    INFO(name);
    CHECK(arrangement_f1(t) >= 0.95);
  }
}

// The comparison, the complete table in one run: every category above and every category past
// the paper's limits (Fig. 9, straight-line art, gaps, offset paths, glide reflections,
// hierarchies), with every capability past the paper on (the defaults and the row's options) and
// off (capabilities_off). A row is a name, a scene factory and the options it runs with
// (SceneCategory); more categories are more rows. The categories above must not get worse with
// the capabilities on; the categories past the paper recover at least 85% of their arrangements
// and symmetries and fail with the capabilities off.
TEST_CASE("un-warping, corners, gaps, offset, glide and hierarchy on and off per category", "[evaluation]") {
  std::vector<SceneCategory> rows = earlier_categories();
  const std::size_t earlier = rows.size();
  rows.push_back(fig9_category());
  for (const SceneCategory& c : straight_categories()) rows.push_back(c);
  for (const SceneCategory& c : gap_categories()) rows.push_back(c);
  for (const SceneCategory& c : offset_categories()) rows.push_back(c);
  const std::vector<ComparisonRow> table = compare(rows);
  std::printf("un-warping, corners, gaps, offset, glide and hierarchy on / off"
              " (scenes per category: 10, straight and gaps 12)\n%s",
              comparison_table(table).c_str());
  for (std::size_t k = 0; k < table.size(); ++k) {
    const ComparisonRow& r = table[k];
    INFO(comparison_line(r));
    if (k < earlier) {
      CHECK(r.on_.recovered_ >= r.off_.recovered_);
      CHECK(r.on_.false_ <= r.off_.false_);
      CHECK(r.on_.symmetry_recalled_ >= r.off_.symmetry_recalled_);
    } else {
      CHECK(r.on_.recall() >= 0.85);
      CHECK(r.on_.symmetry_recall() >= 0.85);
      CHECK(r.off_.recall() < 0.85);
    }
  }
}
