#include "sample_index.h"

#include <algorithm>
#include <cmath>

namespace vecsym {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

SampleIndex::SampleIndex(const Samples& samples) : s_(samples) {
  std::vector<Value> values;
  values.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    values.emplace_back(BPoint(samples.x_[i], samples.y_[i]), static_cast<std::uint32_t>(i));
  tree_ = decltype(tree_)(values.begin(), values.end());  // packing: deterministic layout
}

namespace {
Point closest_on_segment(Point a, Point b, Point p) {
  const Point d = b - a;
  const double len2 = Geom::dot(d, d);
  if (len2 <= 0) return a;
  const double u = std::clamp(Geom::dot(p - a, d) / len2, 0.0, 1.0);
  return a + d * u;
}
}  // namespace

bool SampleIndex::maps_onto(std::size_t i, const Affine& t, double tol, std::uint32_t& hit,
                            Point& foot) const {
  const Point q = s_.point(i) * t;
  const Point n = s_.normal(i) * t.withoutTranslation();
  const double nlen = Geom::L2(n);
  std::vector<Value> hits;
  tree_.query(bgi::nearest(BPoint(q[Geom::X], q[Geom::Y]), 4), std::back_inserter(hits));
  // A sample up to one spacing further away can still have the curve pass within tol of q.
  const double reach = tol + s_.spacing_;
  std::vector<std::pair<double, std::uint32_t>> sorted;
  for (const Value& v : hits) {
    const double d = std::hypot(bg::get<0>(v.first) - q[Geom::X], bg::get<1>(v.first) - q[Geom::Y]);
    if (d < reach) sorted.emplace_back(d, v.second);
  }
  std::sort(sorted.begin(), sorted.end());
  constexpr double kCos30 = 0.8660254037844386;
  for (const auto& [d, j] : sorted) {
    const bool corner = ((s_.flags_[i] | s_.flags_[j]) & kCornerFlag) != 0;
    if (!corner && nlen > 0 && std::abs(Geom::dot(n / nlen, s_.normal(j))) < kCos30) continue;
    Point f = s_.point(j);
    double best = d;
    for (long k : {-1L, 1L}) {
      const long nb = s_.neighbour(j, k);
      if (nb < 0) continue;
      const Point g = closest_on_segment(s_.point(j), s_.point(std::size_t(nb)), q);
      const double e = Geom::L2(g - q);
      if (e < best) {
        best = e;
        f = g;
      }
    }
    // Allow for the chord error of the polyline between samples (sagitta h²κ/8).
    const double sagitta = std::min(0.25 * s_.spacing_, s_.spacing_ * s_.spacing_ * std::abs(s_.curvature_[j]) / 8);
    if (best >= tol + sagitta) continue;
    hit = j;
    foot = f;
    return true;
  }
  return false;
}

}  // namespace vecsym
