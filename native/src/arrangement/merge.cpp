// Merging arrangements that run along the same path (paper §4.7, Eq. 5).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "arrangement_detail.h"

namespace vecsym::arrangement_detail {
namespace {

/// Two arrangements whose mean steps differ by more than this ratio are not one row (§4.7).
constexpr double kMergeSpacingRatio = 2.0;

double mean_step(const std::vector<Point>& p) {
  if (p.size() < 2) return 0.0;
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += Geom::distance(p[i - 1], p[i]);
  return s / double(p.size() - 1);
}

Geom::Rect bounds(const std::vector<Point>& p) {
  Geom::Rect r(p.front(), p.front());
  for (const Point& q : p) r.expandTo(q);
  return r;
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

double path_dissimilarity(const std::vector<Point>& p, const std::vector<Point>& q, double spacing) {
  constexpr double kApart = std::numeric_limits<double>::infinity();
  if (p.size() < 2 || q.empty() || !(spacing > 0)) return kApart;
  std::vector<double> dist;
  long last_j = -1, direction = 0;
  for (const Point& pi : p) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < q.size(); ++j)
      if (Geom::distance(pi, q[j]) < Geom::distance(pi, q[best])) best = j;
    const double d = Geom::distance(pi, q[best]);
    if (d > spacing) continue;  // beyond the end of Q
    // Corresponding points advance together along both paths.
    if (last_j >= 0 && long(best) != last_j) {
      const long step = long(best) > last_j ? 1 : -1;
      if (direction != 0 && step != direction) return kApart;
      direction = step;
    }
    last_j = long(best);
    dist.push_back(d);
  }
  // Side by side along most of P.
  if (dist.size() < 2 || 3 * dist.size() < 2 * p.size()) return kApart;
  double e = 0.0;  // Eq. 5
  for (std::size_t i = 1; i < dist.size(); ++i) e += (dist[i - 1] - dist[i]) * (dist[i - 1] - dist[i]);
  return std::sqrt(e / double(dist.size() - 1)) / spacing;
}

std::vector<Arrangement> merge_arrangements(std::vector<Arrangement> arrangements,
                                            const Elements& elements,
                                            const ArrangementOptions& options, std::size_t next_id) {
  const std::size_t n = arrangements.size();
  std::vector<std::vector<Item>> items(n);
  std::vector<std::vector<Point>> points(n);
  std::vector<double> spacing(n);
  std::vector<Geom::Rect> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    items[i] = arrangement_items(arrangements[i], elements);
    for (const Item& it : items[i]) points[i].push_back(it.centroid_);
    spacing[i] = mean_step(points[i]);
    box[i] = bounds(points[i]);
  }
  auto class_of = [&](std::size_t i) { return elements.elements_[arrangements[i].elements_.front()].class_; };
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (class_of(i) == class_of(j)) continue;  // one class along two paths stays two arrangements
      // One designed row has one rhythm: a chain stepping several times as far is another one.
      if (std::max(spacing[i], spacing[j]) > kMergeSpacingRatio * std::min(spacing[i], spacing[j])) continue;
      const double s = std::max(spacing[i], spacing[j]);
      Geom::Rect grown = box[i];
      grown.expandBy(s);
      if (!grown.intersects(box[j])) continue;
      const double e = std::max(path_dissimilarity(points[i], points[j], s),
                                path_dissimilarity(points[j], points[i], s));
      if (e <= options.merge_tolerance_) parent[find_root(parent, j)] = find_root(parent, i);
    }
  }
  std::vector<std::vector<std::size_t>> groups(n);
  for (std::size_t i = 0; i < n; ++i) groups[find_root(parent, i)].push_back(i);

  std::vector<Arrangement> out;
  for (std::size_t root = 0; root < n; ++root) {
    const auto& group = groups[root];
    if (group.empty()) continue;
    if (group.size() == 1) {
      out.push_back(std::move(arrangements[group.front()]));
      continue;
    }
    // Order every part's items along the path of the part with the most items.
    std::size_t ref = group.front();
    for (std::size_t g : group)
      if (items[g].size() > items[ref].size()) ref = g;
    std::vector<std::pair<double, Item>> along;
    for (std::size_t g : group)
      for (const Item& it : items[g])
        along.emplace_back(arrangements[ref].path_.nearestTime(it.centroid_).asFlatTime(), it);
    std::stable_sort(along.begin(), along.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Item> units;
    for (auto& [t, it] : along) units.push_back(std::move(it));
    Arrangement merged = build_arrangement(units, arrangements[ref].closed_, elements, options);
    // Sizes of different element types are not comparable: the merged spacing is the distance.
    std::vector<Point> merged_points;
    for (const Item& u : units) merged_points.push_back(u.centroid_);
    merged.rule_ = SpacingRule::kConstant;
    merged.spacing_ = mean_step(merged_points);
    merged.scale_step_ = 1.0;
    for (std::size_t g : group) merged.merged_from_.push_back(arrangements[g].id_);
    merged.id_ = "a" + std::to_string(++next_id);
    out.push_back(std::move(merged));
  }
  return out;
}

}  // namespace vecsym::arrangement_detail
