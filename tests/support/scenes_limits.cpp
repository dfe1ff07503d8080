// Generated scenes past the paper's limits (see scenes_limits.h).
#include "support/scenes_limits.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace vecsym::testing {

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

SceneCategory fig9_category() {
  auto secondary_row = [](int k) {
    GeneratedScene g = fig9_scene(std::uint64_t(100 + k));
    g.arrangements_ = {g.arrangements_[1]};
    return g;
  };
  return {"fig9", secondary_row, {}, [](DetectOptions& o) { o.unwarping_ = false; }};
}

namespace {

/// Arc length → path time of one subpath, from a dense table.
class ArcTable {
 public:
  explicit ArcTable(const Geom::Path& path) {
    const double end = double(path.size_default());
    const int n = 100 * int(path.size_default());
    Point prev = path.pointAt(0.0);
    times_.push_back(0.0);
    lengths_.push_back(0.0);
    for (int k = 1; k <= n; ++k) {
      const double t = end * k / n;
      const Point p = path.pointAt(t);
      times_.push_back(t);
      lengths_.push_back(lengths_.back() + Geom::distance(prev, p));
      prev = p;
    }
  }
  double length() const { return lengths_.back(); }
  double time_at(double s) const {
    s = std::clamp(s, 0.0, length());
    const auto it = std::upper_bound(lengths_.begin(), lengths_.end(), s);
    if (it == lengths_.end()) return times_.back();
    const std::size_t k = std::size_t(it - lengths_.begin());
    const double l0 = lengths_[k - 1], l1 = lengths_[k];
    const double u = l1 > l0 ? (s - l0) / (l1 - l0) : 0.0;
    return times_[k - 1] + u * (times_[k] - times_[k - 1]);
  }

 private:
  std::vector<double> times_, lengths_;
};

/// The stretch [a, b] of arc length of `path`; on a closed path b may pass its length (wraps).
Geom::Path stretch(const Geom::Path& path, const ArcTable& table, double a, double b) {
  const double length = table.length();
  if (b <= length) return path.portion(table.time_at(a), table.time_at(b));
  Geom::Path first = path.portion(table.time_at(a), double(path.size_default()));
  first.append(path.portion(0.0, table.time_at(b - length)));
  return first;
}

void shuffle(std::vector<Geom::Path>& items, Rng& rng) {
  for (std::size_t k = items.size(); k > 1; --k) std::swap(items[k - 1], items[std::size_t(rng.integer(0, int(k) - 1))]);
}

}  // namespace

Geom::PathVector cut_gaps(const Geom::PathVector& paths, const GapCuts& cuts, int instance) {
  Rng cut_rng(cuts.cut_seed_ * 1000003 + std::uint64_t(instance));
  Rng order_rng(cuts.order_seed_ * 7777 + std::uint64_t(instance));
  std::vector<Geom::Path> pieces;
  for (const Geom::Path& path : paths) {
    const ArcTable table(path);
    const double length = table.length();
    if (!(length > 0)) continue;
    if (path.closed()) {
      const int n = cut_rng.integer(1, 3);
      const double offset = cut_rng.uniform(0, length);
      std::vector<std::pair<double, double>> gaps;  // [start, end] in arc length, increasing
      for (int k = 0; k < n; ++k) {
        const double centre = offset + length * (k + cut_rng.uniform(-0.15, 0.15)) / n;
        const double half = 0.5 * length * cut_rng.uniform(cuts.gap_min_, cuts.gap_max_);
        gaps.push_back({centre - half, centre + half});
      }
      for (int k = 0; k < n; ++k) {
        double a = gaps[std::size_t(k)].second, b = k + 1 < n ? gaps[std::size_t(k) + 1].first : gaps[0].first + length;
        a = std::fmod(a + 2 * length, length);
        b = a + (b - gaps[std::size_t(k)].second);
        pieces.push_back(stretch(path, table, a, b));
      }
    } else {
      const double centre = length * cut_rng.uniform(0.3, 0.7);
      const double half = 0.5 * length * cut_rng.uniform(cuts.gap_min_, cuts.gap_max_);
      pieces.push_back(stretch(path, table, 0.0, centre - half));
      pieces.push_back(stretch(path, table, centre + half, length));
    }
  }
  for (Geom::Path& p : pieces)
    if (order_rng.uniform(0, 1) < 0.5) p = p.reversed();
  shuffle(pieces, order_rng);
  Geom::PathVector out;
  for (const Geom::Path& p : pieces) out.push_back(p);
  return out;
}

namespace {

const std::vector<std::string> kStraight = {"star", "arrow", "chevron"};
const std::vector<std::string> kCurved = {"leaf", "hook", "drop", "paisley"};

using Reshape = std::function<Geom::PathVector(const Geom::PathVector&, int)>;

/// Places the instances in an order shuffled by `order` (when given), each reshaped (when
/// given) by its position along the path; returns the truth indices in the order of `transforms`.
std::vector<int> place_in_order(GeneratedScene& g, const Motif& m, const std::vector<Affine>& transforms,
                                Encoding encoding, const Reshape& reshape, Rng* order) {
  std::vector<std::size_t> perm(transforms.size());
  std::iota(perm.begin(), perm.end(), 0);
  if (order)
    for (std::size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[std::size_t(order->integer(0, int(k) - 1))]);
  std::vector<Affine> shuffled;
  for (std::size_t p : perm) shuffled.push_back(transforms[p]);
  const int base = int(g.elements_.size());
  if (reshape)
    g.reshape_ = [&](const Geom::PathVector& pv, int truth) { return reshape(pv, int(perm[std::size_t(truth - base)])); };
  const std::vector<int> ids = g.place(m, shuffled, encoding, 0);
  g.reshape_ = nullptr;
  std::vector<int> out(ids.size());
  for (std::size_t k = 0; k < perm.size(); ++k) out[perm[k]] = ids[k];
  return out;
}

/// One arrangement of `motif_name` by `layout` ("ring", "row", "curve") with its truth, two
/// distractors; `order` shuffles the drawing order of the instances.
GeneratedScene layout_scene(const std::string& category, const std::string& layout, const std::string& motif_name,
                            Rng& rng, Encoding encoding, const Reshape& reshape, Rng* order) {
  GeneratedScene g;
  // Control-point jitter is drawn in drawing order: shuffled scenes would differ in more than order.
  g.jitter_ = order ? 0.0 : 0.003;
  const Motif m = motif(motif_name);
  if (layout == "ring") {
    const int n = rng.integer(6, 12);
    const double radius = std::max(170.0, n * 90.0 / (2 * kPi));
    GuideCurve c = circle_curve(Point(500, 500), radius, rng.uniform(0, 2 * kPi));
    auto ids = place_in_order(g, m, along(c, n, 0.0, c.length() / n, 45), encoding, reshape, order);
    g.arrangements_.push_back({category, ids, true, false});
    g.add_rotation(Point(500, 500), n);
  } else if (layout == "row") {
    const double angle = rng.uniform(-kPi, kPi), spacing = rng.uniform(80, 110);
    const int n = rng.integer(5, 9);
    const Point dir(std::cos(angle), std::sin(angle));
    GuideCurve line = line_curve(Point(500, 500) - 0.5 * n * spacing * dir, Point(500, 500) + 0.5 * n * spacing * dir);
    auto ids = place_in_order(g, m, along(line, n, 0.5 * spacing, spacing, 45), encoding, reshape, order);
    g.arrangements_.push_back({category, ids, false, false});
    g.add_translation(dir * spacing);
  } else {
    const GuideCurve curve = rng.integer(0, 1)
                                 ? s_curve(Point(150, 500), 750, rng.uniform(100, 180), rng.uniform(-0.5, 0.5))
                                 : sine_curve(Point(100, 500), 800, rng.uniform(60, 100), 1.0, rng.uniform(-0.3, 0.3));
    const double spacing = rng.uniform(85, 110);
    const int n = std::min(int(curve.length() / spacing) - 1, 10);
    auto ids = place_in_order(g, m, along(curve, n, 0.5 * (curve.length() - (n - 1) * spacing), spacing, 45), encoding, reshape, order);
    g.arrangements_.push_back({category, ids, false, false});
  }
  g.distractor(rng, Point(rng.uniform(80, 200), rng.uniform(80, 200)), 70);
  g.distractor(rng, Point(rng.uniform(800, 920), rng.uniform(800, 920)), 70);
  return g;
}

/// Categories of 12 scenes (each motif and encoding in turn), scene k of `name` being
/// scene(name, k), with their capability switched off by `off`.
std::vector<SceneCategory> twelve_scene_categories(const std::vector<std::string>& names,
                                                   const std::function<GeneratedScene(const std::string&, int)>& scene,
                                                   const OptionsTweak& off) {
  std::vector<SceneCategory> out;
  for (const std::string& name : names) out.push_back({name, [name, scene](int k) { return scene(name, k); }, {}, off, 12});
  return out;
}

std::uint64_t category_seed(const std::string& category, int seed) {
  return std::uint64_t(1000 + seed) * 31 + std::hash<std::string>{}(category) % 1000;
}

}  // namespace

std::vector<SceneCategory> straight_categories() {
  return twelve_scene_categories({"straight-curve", "straight-ring", "straight-row"},
                                 [](const std::string& name, int k) { return straight_scene(name, k); },
                                 [](DetectOptions& o) { o.match_.corners_ = false; });
}

GeneratedScene straight_scene(const std::string& category, int seed) {
  static const std::vector<Encoding> kEncodings = {Encoding::kShapes, Encoding::kPaths, Encoding::kSubpaths,
                                                   Encoding::kUse, Encoding::kNestedGroups, Encoding::kTransformAttr};
  Rng rng(category_seed(category, seed));
  const std::string name = kStraight[std::size_t(seed) % kStraight.size()];
  const std::string layout = category.substr(category.find('-') + 1);
  return layout_scene(category, layout, name, rng, kEncodings[std::size_t(seed) % kEncodings.size()], nullptr, nullptr);
}

std::vector<SceneCategory> gap_categories() {
  return twelve_scene_categories({"gaps-curved", "gaps-straight-curve", "gaps-straight-ring"},
                                 [](const std::string& name, int k) { return gap_scene(name, k); },
                                 [](DetectOptions& o) { o.element_.bridge_gaps_ = false; });
}

GeneratedScene gap_scene(const std::string& category, int seed, std::uint64_t order_seed) {
  static const std::vector<Encoding> kEncodings = {Encoding::kShapes, Encoding::kPaths, Encoding::kSubpaths,
                                                   Encoding::kNestedGroups, Encoding::kTransformAttr};
  Rng rng(category_seed(category, seed));
  Rng order(order_seed * 104729 + std::uint64_t(seed));
  GapCuts cuts;
  cuts.cut_seed_ = std::uint64_t(seed) + 1;
  cuts.order_seed_ = order_seed;
  auto reshape = [cuts](const Geom::PathVector& pv, int instance) { return cut_gaps(pv, cuts, instance); };
  const Encoding encoding = kEncodings[std::size_t(seed) % kEncodings.size()];
  if (category == "gaps-curved") {
    const std::string name = kCurved[std::size_t(seed) % kCurved.size()];
    return layout_scene(category, seed % 3 == 2 ? "ring" : "curve", name, rng, encoding, reshape, &order);
  }
  const std::string name = kStraight[std::size_t(seed) % kStraight.size()];
  const std::string layout = category == "gaps-straight-ring" ? "ring" : "curve";
  return layout_scene(category, layout, name, rng, encoding, reshape, &order);
}

}  // namespace vecsym::testing
