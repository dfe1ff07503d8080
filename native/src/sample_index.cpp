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
  // The curve passing closest wins, not the nearest sample: between two samples of a short
  // stroke the image can lie nearer a sample of another curve. Candidates stop at a foot this
  // close (a fraction of tol), the common case.
  constexpr double kExact = 0.1;
  double found = tol;
  for (const auto& [d, j] : sorted) {
    const bool corner = ((s_.flags_[i] | s_.flags_[j]) & kCornerFlag) != 0;
    if (!corner && nlen > 0 && std::abs(Geom::dot(n / nlen, s_.normal(j))) < kCos30) continue;
    // Foot of q on the curve through j: project on the chords to the neighbours, then refine on
    // the Hermite interpolant (exact repeats then land within a tiny tolerance).
    double offset = 0.0, best = d;
    for (long k : {-1L, 1L}) {
      const long nb = s_.neighbour(j, k);
      if (nb < 0) continue;
      const Point a = s_.point(j), b = s_.point(std::size_t(nb));
      const Point g = closest_on_segment(a, b, q);
      const double e = Geom::L2(g - q);
      if (e < best) {
        best = e;
        const double chord = Geom::L2(b - a);
        offset = chord > 0 ? k * chord * Geom::L2(g - a) / chord : 0.0;
      }
    }
    Point f = s_.point(j);
    if (!s_.point_along(j, offset, f)) f = s_.point(j);
    for (int it = 0; it < 2; ++it) {
      Point g;
      const double h = 1e-3 * s_.spacing_;
      if (!s_.point_along(j, offset + h, g)) break;
      const Point tangent = (g - f) / h;
      const double len2 = Geom::dot(tangent, tangent);
      if (len2 <= 0) break;
      const double step = Geom::dot(q - f, tangent) / len2;
      Point next;
      if (!s_.point_along(j, offset + step, next)) break;
      offset += step;
      f = next;
    }
    best = Geom::L2(f - q);
    if (best >= found) continue;
    found = best;
    hit = j;
    foot = f;
    if (found < kExact * tol) break;
  }
  return found < tol;
}

}  // namespace vecsym
