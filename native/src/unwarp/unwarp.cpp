// Un-warping around a path (paper §4.8): PathFrame and the straightened scene.
#include "vecsym/unwarp.h"

#include "rtree.h"

#include "vecsym/curve_length.h"
#include "vecsym/smooth_path.h"

#include <2geom/transforms.h>

#include <algorithm>
#include <cmath>
#include <map>


namespace vecsym {

using SegmentEntry = std::pair<BBox, std::size_t>;

struct PathFrame::Index {
  bgi::rtree<SegmentEntry, bgi::rstar<16>> tree_;
};

namespace {

Point closest_on_segment(Point a, Point b, Point p, double* u) {
  Point d = b - a;
  double len2 = Geom::dot(d, d);
  double t = len2 > 0 ? std::clamp(Geom::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  *u = t;
  return a + d * t;
}

}  // namespace

PathFrame::PathFrame(const Geom::Path& path, double step) {
  // Dense polyline: each curve cut so that pieces are about `step` long.
  points_.push_back(path.initialPoint());
  for (const Geom::Curve& c : path) {
    const double len = curve_length(c, 0.01 * step);
    const int n = std::max(1, static_cast<int>(std::ceil(len / std::max(step, 1e-12))));
    for (int k = 1; k <= n; ++k) points_.push_back(c.pointAt(double(k) / n));
  }
  arclen_.assign(points_.size(), 0.0);
  for (std::size_t k = 1; k < points_.size(); ++k)
    arclen_[k] = arclen_[k - 1] + Geom::distance(points_[k - 1], points_[k]);
  auto index = std::make_shared<Index>();
  std::vector<SegmentEntry> entries;
  for (std::size_t k = 1; k < points_.size(); ++k) {
    Point a = points_[k - 1], b = points_[k];
    entries.emplace_back(BBox(BPoint(std::min(a.x(), b.x()), std::min(a.y(), b.y())),
                              BPoint(std::max(a.x(), b.x()), std::max(a.y(), b.y()))),
                         k - 1);
  }
  index->tree_ = bgi::rtree<SegmentEntry, bgi::rstar<16>>(entries.begin(), entries.end());
  index_ = index;
}

std::size_t PathFrame::segment_at(double s) const {
  auto it = std::upper_bound(arclen_.begin(), arclen_.end(), s);
  std::size_t k = it == arclen_.begin() ? 1 : static_cast<std::size_t>(it - arclen_.begin());
  return std::clamp<std::size_t>(k, 1, points_.size() - 1) - 1;
}

Point PathFrame::tangent(double s) const {
  if (points_.size() < 2) return Point(1, 0);
  std::size_t k = segment_at(s);
  Point d = points_[k + 1] - points_[k];
  return Geom::L2(d) > 0 ? Geom::unit_vector(d) : Point(1, 0);
}

Point PathFrame::to_straight(Point p) const {
  if (points_.size() < 2) return Point(0, 0);
  // The nearest segments by box distance, then the exact distance among a few candidates.
  std::vector<SegmentEntry> hits;
  index_->tree_.query(bgi::nearest(BPoint(p.x(), p.y()), 8), std::back_inserter(hits));
  std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  double best = INFINITY, best_s = 0;
  std::size_t best_k = 0;
  for (const auto& [box, k] : hits) {
    double u;
    Point q = closest_on_segment(points_[k], points_[k + 1], p, &u);
    double d = Geom::distance(p, q);
    if (d < best - 1e-12) {
      best = d;
      best_k = k;
      best_s = arclen_[k] + u * (arclen_[k + 1] - arclen_[k]);
    }
  }
  // Beyond the ends: continue along the end tangents.
  const Point t = Geom::unit_vector(points_[best_k + 1] - points_[best_k]);
  if (best_k == 0 && Geom::dot(p - points_.front(), t) < 0) {
    Point d = p - points_.front();
    return Point(Geom::dot(d, t), Geom::cross(t, d));
  }
  if (best_k + 2 == points_.size() && Geom::dot(p - points_.back(), t) > 0) {
    Point d = p - points_.back();
    return Point(length() + Geom::dot(d, t), Geom::cross(t, d));
  }
  Point foot = to_plane(Point(best_s, 0));
  double side = Geom::cross(t, p - foot);
  return Point(best_s, side >= 0 ? best : -best);
}

Point PathFrame::to_plane(Point q) const {
  if (points_.size() < 2) return points_.empty() ? Point(0, 0) : points_.front();
  const double s = q.x();
  Point base, t;
  if (s <= 0) {
    t = tangent(0);
    base = points_.front() + t * s;
  } else if (s >= length()) {
    t = tangent(length());
    base = points_.back() + t * (s - length());
  } else {
    std::size_t k = segment_at(s);
    double l0 = arclen_[k], l1 = arclen_[k + 1];
    double u = l1 > l0 ? (s - l0) / (l1 - l0) : 0.0;
    base = points_[k] * (1 - u) + points_[k + 1] * u;
    t = tangent(s);
  }
  // The side of to_straight(): Geom::cross(t, v) = t.x·v.y − t.y·v.x > 0 for v = (−t.y, t.x).
  const Point n(-t.y(), t.x());
  return base + n * q.y();
}

namespace {

/// Length-weighted centroid (Eq. 4) of curves, from points about `step` apart.
Point curves_centroid(const std::vector<const SceneCurve*>& curves, double step) {
  Point sum(0, 0);
  double total = 0;
  for (const SceneCurve* curve : curves)
    for (const Geom::Curve& c : curve->path_) {
      const double len = curve_length(c, 0.01 * step);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      Point prev = c.pointAt(0);
      for (int k = 1; k <= n; ++k) {
        const Point q = c.pointAt(double(k) / n);
        const double w = Geom::distance(prev, q);
        sum += w * 0.5 * (prev + q);
        total += w;
        prev = q;
      }
    }
  if (total > 0) return sum / total;
  return curves.empty() ? Point(0, 0) : curves.front()->path_.initialPoint();
}

double extent(const Geom::OptRect& box) { return box ? std::max(box->width(), box->height()) : 0.0; }

/// Groups of small curves whose boxes touch (the curves of one element: an outline and its
/// veins), each no wider than `rigid_extent`; a touching cluster wider than that splits into
/// its single curves. Curves wider than `rigid_extent` are in no group.
std::vector<std::vector<std::size_t>> rigid_groups(const Scene& scene, double rigid_extent) {
  std::vector<std::size_t> small;
  std::vector<SegmentEntry> boxes;
  for (std::size_t i = 0; i < scene.curves_.size(); ++i) {
    const Geom::OptRect b = scene.curves_[i].path_.boundsFast();
    if (!b || extent(b) > rigid_extent) continue;
    boxes.emplace_back(BBox(BPoint(b->left(), b->top()), BPoint(b->right(), b->bottom())), i);
    small.push_back(i);
  }
  bgi::rtree<SegmentEntry, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  std::vector<std::size_t> parent(scene.curves_.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [box, i] : boxes) {
    std::vector<SegmentEntry> hits;
    tree.query(bgi::intersects(box), std::back_inserter(hits));
    for (const auto& hit : hits) {
      const std::size_t a = root(i), b = root(hit.second);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> by_root;  // ordered: deterministic
  for (std::size_t i : small) by_root[root(i)].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [r, members] : by_root) {
    Geom::Rect box = *scene.curves_[members.front()].path_.boundsFast();  // small curves have bounds
    for (std::size_t i : members) box.unionWith(*scene.curves_[i].path_.boundsFast());
    if (std::max(box.width(), box.height()) <= rigid_extent) {
      out.push_back(members);
    } else {
      for (std::size_t i : members) out.push_back({i});
    }
  }
  return out;
}

}  // namespace

Scene unwarp_scene(const Scene& scene, const PathFrame& frame, double band, double step, double rigid_extent) {
  Scene out;
  out.nodes_ = scene.nodes_;
  out.viewbox_ = scene.viewbox_;
  out.size_ = scene.size_;
  auto in_band = [&](Point q) { return std::abs(q.y()) <= band && q.x() >= -band && q.x() <= frame.length() + band; };
  // Per curve: carried rigidly (with its move, or dropped outside the band) or mapped point by point.
  enum class Carry { kPointwise, kRigid, kOutside };
  std::vector<Carry> carry(scene.curves_.size(), Carry::kPointwise);
  std::vector<Affine> moves(scene.curves_.size());
  for (const std::vector<std::size_t>& group : rigid_groups(scene, rigid_extent)) {
    // The curves of one element move as a whole: its centroid goes to (s, d), its orientation
    // follows the tangent at s. Elements of an arrangement are not warped, only placed (§1).
    std::vector<const SceneCurve*> curves;
    for (std::size_t i : group) curves.push_back(&scene.curves_[i]);
    const Point c = curves_centroid(curves, step);
    const Point q = frame.to_straight(c);
    const Point t = frame.tangent(q.x());
    const Affine move = Geom::Translate(-c) * Geom::Rotate(Point(t.x(), -t.y())) * Geom::Translate(q);
    for (std::size_t i : group) {
      carry[i] = in_band(q) ? Carry::kRigid : Carry::kOutside;
      moves[i] = move;
    }
  }
  for (std::size_t ci = 0; ci < scene.curves_.size(); ++ci) {
    if (carry[ci] == Carry::kOutside) continue;
    if (carry[ci] == Carry::kRigid) {
      const SceneCurve& curve = scene.curves_[ci];
      out.curves_.push_back({curve.path_ * moves[ci], curve.node_, curve.subpath_, curve.closed_});
      continue;
    }
    const SceneCurve& curve = scene.curves_[ci];
    // Dense points along the curve, mapped; runs of in-band points become curves.
    std::vector<Point> mapped;
    std::vector<bool> inside;
    for (const Geom::Curve& c : curve.path_) {
      const double len = curve_length(c, 0.01 * step);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = mapped.empty() ? 0 : 1; k <= n; ++k) {
        Point q = frame.to_straight(c.pointAt(double(k) / n));
        mapped.push_back(q);
        inside.push_back(in_band(q));
      }
    }
    const bool all_inside = std::all_of(inside.begin(), inside.end(), [](bool b) { return b; });
    if (curve.closed_ && all_inside && mapped.size() > 4) {
      mapped.pop_back();  // the closing point repeats the first
      out.curves_.push_back({catmull_rom_path(mapped, true), curve.node_, curve.subpath_, true});
      continue;
    }
    std::vector<Point> run;
    auto flush = [&] {
      if (run.size() >= 4) out.curves_.push_back({catmull_rom_path(run, false), curve.node_, curve.subpath_, false});
      run.clear();
    };
    for (std::size_t k = 0; k < mapped.size(); ++k) {
      if (inside[k]) run.push_back(mapped[k]);
      else flush();
    }
    flush();
  }
  for (const SceneCurve& c : out.curves_) out.bbox_.unionWith(c.path_.boundsFast());
  return out;
}

}  // namespace vecsym
