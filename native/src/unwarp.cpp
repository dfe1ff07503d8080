// Un-warping around a path (paper §4.8): PathFrame and the straightened scene.
#include "vecsym/unwarp.h"

#include "vecsym/smooth_path.h"

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace vecsym {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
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
    const double len = c.length(0.01 * step);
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

bool PathFrame::near(const Geom::Rect& box, double distance) const {
  if (points_.size() < 2) return true;
  const BBox query(BPoint(box.left() - distance, box.top() - distance),
                   BPoint(box.right() + distance, box.bottom() + distance));
  return index_->tree_.qbegin(bgi::intersects(query)) != index_->tree_.qend();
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

Scene unwarp_scene(const Scene& scene, const PathFrame& frame, double band, double step) {
  Scene out;
  out.nodes_ = scene.nodes_;
  out.viewbox_ = scene.viewbox_;
  out.size_ = scene.size_;
  for (const SceneCurve& curve : scene.curves_) {
    // A point in the band lies within √2·band of the path (beyond the ends: of an end point), so
    // a curve whose bounds stay further away has none.
    const Geom::OptRect bounds = curve.path_.boundsFast();
    if (bounds && !frame.near(*bounds, 1.5 * band)) continue;
    // Dense points along the curve, mapped; runs of in-band points become curves.
    std::vector<Point> mapped;
    std::vector<bool> inside;
    for (const Geom::Curve& c : curve.path_) {
      const double len = c.length(0.01 * step);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = mapped.empty() ? 0 : 1; k <= n; ++k) {
        Point q = frame.to_straight(c.pointAt(double(k) / n));
        mapped.push_back(q);
        inside.push_back(std::abs(q.y()) <= band && q.x() >= -band && q.x() <= frame.length() + band);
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
