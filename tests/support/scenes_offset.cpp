// Generated scenes for offset paths, glide reflections and hierarchies (see scenes_offset.h).
#include <stdexcept>
#include "support/scenes_offset.h"

#include <2geom/transforms.h>

#include "vecsym/curve_length.h"

namespace vecsym::testing {
namespace {

/// Asymmetric curved motifs: no rotation maps them onto their mirror image.
std::string pick_motif(Rng& rng) {
  const std::vector<std::string> names = {"leaf", "hook", "drop", "paisley"};
  return names[std::size_t(rng.integer(0, int(names.size()) - 1))];
}

/// Curves whose curvature changes sign, so that a parallel curve has uneven spacing (§6).
GuideCurve bending_curve(Rng& rng) {
  if (rng.integer(0, 1)) return s_curve(Point(150, 500), 700, rng.uniform(60, 80), rng.uniform(-0.5, 0.5));
  return sine_curve(Point(120, 500), 760, rng.uniform(55, 70), 1.0, rng.uniform(-0.4, 0.4));
}

/// T shapes (stem along the path normal) at 1–2 element sizes to either side of a curve.
void place_tees(GeneratedScene& g, Rng& rng, Encoding enc, const std::string& category, const GuideCurve& c,
                bool closed, double spacing) {
  const double size = 40.0;
  const double offset = (rng.integer(0, 1) ? 1.0 : -1.0) * rng.uniform(1.0, 2.0) * size;
  const int n = closed ? int(c.length() / spacing) : std::min(int(c.length() / spacing) - 1, 9);
  const double step = closed ? c.length() / n : spacing;
  const double start = closed ? 0.0 : 0.5 * (c.length() - (n - 1) * step);
  auto ids = g.place(motif("tee"), along(c, n, start, step, size, offset), enc, 0);
  g.arrangements_.push_back({category, ids, closed, false});
}

/// Mirrored elements alternating sides of a curve: a glide reflection by one step.
void place_alternating(GeneratedScene& g, Rng& rng, Encoding enc, const std::string& category, const GuideCurve& c,
                       int count, bool closed) {
  const Motif m = motif(pick_motif(rng));
  const double size = 40.0, offset = rng.uniform(18, 30);
  const double step = closed ? c.length() / count : rng.uniform(55, 70);
  const double start = closed ? 0.0 : 0.5 * (c.length() - (count - 1) * step);
  const int left_count = (count + 1) / 2, right_count = count / 2;
  auto left = g.place(m, along(c, left_count, start, 2 * step, size, offset), enc, 0);
  auto right = g.place(m, along(c, right_count, start + step, 2 * step, size, offset, 1.0, false, true), enc, 0);
  std::vector<int> ids;
  for (int k = 0; k < count; ++k) ids.push_back(k % 2 ? right[std::size_t(k / 2)] : left[std::size_t(k / 2)]);
  g.arrangements_.push_back({category, ids, closed, false});
}

/// Groups of two different symbols at one relative pose, repeated along a curve (Fig. 13).
void place_groups(GeneratedScene& g, Rng& rng, Encoding enc, const std::string& category, const GuideCurve& c,
                  int count, bool closed) {
  // Two symbols the element stage tells apart at any scale (as in the arrangement suite's
  // "merged" category).
  const bool leaf_first = rng.integer(0, 1) == 1;
  const Motif a = motif(leaf_first ? "leaf" : "drop"), b = motif(leaf_first ? "drop" : "leaf");
  const double step = closed ? c.length() / count : rng.uniform(120, 140);
  const double start = closed ? 0.0 : 0.5 * (c.length() - (count - 1) * step);
  const auto leads = along(c, count, start, step, 40.0, 0.0);
  // The partner in the lead's frame: beside it, a little ahead or behind, turned, smaller.
  const double side = rng.integer(0, 1) ? 1.0 : -1.0;
  const Affine pose = Geom::Scale(rng.uniform(0.75, 0.9)) * Geom::Rotate(rng.uniform(-kPi, kPi)) *
                      Geom::Translate(rng.uniform(-0.2, 0.2), side * rng.uniform(1.1, 1.3));
  std::vector<Affine> partners;
  for (const Affine& t : leads) partners.push_back(pose * t);
  g.place(a, leads, enc, 0);
  g.place(b, partners, enc, 1);
  std::vector<int> ids;
  for (int k = 0; k < count; ++k) {
    ids.push_back(int(g.elements_.size()));
    g.elements_.push_back(group_truth(a, leads[std::size_t(k)], b, partners[std::size_t(k)], 2));
  }
  g.arrangements_.push_back({category, ids, closed, false});
}

double curve_length(const Geom::PathVector& pv) {
  double total = 0.0;
  for (const Geom::Path& p : pv)
    for (const Geom::Curve& c : p) total += vecsym::curve_length(c, 1e-4);
  return total;
}

}  // namespace

TruthElement group_truth(const Motif& a, const Affine& ta, const Motif& b, const Affine& tb, int group) {
  const Geom::PathVector pa = a.paths_ * ta, pb = b.paths_ * tb;
  const double la = curve_length(pa), lb = curve_length(pb);
  TruthElement e;
  e.transform_ = ta;
  e.centroid_ = (la * curve_centroid(pa) + lb * curve_centroid(pb)) / (la + lb);
  e.size_ = std::sqrt(std::abs(ta.det()));
  e.group_ = group;
  return e;
}

const std::vector<SceneCategory>& offset_categories() {
  auto offset_on = [](DetectOptions& o) { o.arrangement_.offset_paths_ = true; };
  auto offset_off = [](DetectOptions& o) { o.arrangement_.offset_paths_ = false; };
  // Without glides a ring of leaves alternating sides is still one class round a circle: rings off too.
  auto glide_off = [](DetectOptions& o) { o.arrangement_.glide_ = o.arrangement_.rings_ = false; };
  auto hierarchy_off = [](DetectOptions& o) { o.arrangement_.hierarchy_ = false; };
  static const std::vector<SceneCategory> kCategories = {
      placed_category(
          "offset-curve",
          [](GeneratedScene& g, Rng& r, Encoding e) { place_tees(g, r, e, "offset-curve", bending_curve(r), false, r.uniform(95, 115)); },
          offset_on, offset_off),
      placed_category(
          "offset-ring",
          [](GeneratedScene& g, Rng& r, Encoding e) {
            place_tees(g, r, e, "offset-ring", circle_curve(Point(500, 500), r.uniform(200, 260), r.uniform(0, 2 * kPi)),
                       true, r.uniform(95, 115));
          },
          offset_on, offset_off),
      placed_category(
          "glide-curve",
          [](GeneratedScene& g, Rng& r, Encoding e) {
            const GuideCurve stem = s_curve(Point(150, 500), 720, r.uniform(60, 110), r.uniform(-0.5, 0.5));
            if (r.integer(0, 1)) g.add_path(stem.as_path());  // with and without the stem drawn
            place_alternating(g, r, e, "glide-curve", stem, r.integer(8, 11), false);
          },
          {}, glide_off),
      placed_category(
          "glide-ring",
          [](GeneratedScene& g, Rng& r, Encoding e) {
            const int n = 2 * r.integer(5, 7);
            place_alternating(g, r, e, "glide-ring",
                              circle_curve(Point(500, 500), std::max(180.0, n * 62.0 / (2 * kPi)), r.uniform(0, 2 * kPi)),
                              n, true);
          },
          {}, glide_off),
      placed_category(
          "hierarchy-curve",
          [](GeneratedScene& g, Rng& r, Encoding e) {
            place_groups(g, r, e, "hierarchy-curve",
                         s_curve(Point(120, 500), 780, r.uniform(60, 120), r.uniform(-0.5, 0.5)), 5, false);
          },
          {}, hierarchy_off),
      placed_category(
          "hierarchy-ring",
          [](GeneratedScene& g, Rng& r, Encoding e) {
            const int n = r.integer(6, 9);
            place_groups(g, r, e, "hierarchy-ring",
                         circle_curve(Point(500, 500), std::max(220.0, n * 135.0 / (2 * kPi)), r.uniform(0, 2 * kPi)),
                         n, true);
          },
          {}, hierarchy_off),
  };
  return kCategories;
}

const SceneCategory& offset_category(const std::string& name) {
  for (const SceneCategory& c : offset_categories())
    if (c.name_ == name) return c;
  throw std::invalid_argument("no scene category " + name);
}

}  // namespace vecsym::testing
