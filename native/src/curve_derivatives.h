#pragma once
/// A curve's point and derivatives at t, without allocating. For Bézier segments (lines, quadratics
/// and cubics: all of an SVG path once its arcs are read) this is the arithmetic of lib2geom's
/// Bezier::valueAndDerivatives (Bernstein evaluation of the repeated differences), so the values
/// are bit for bit those of Curve::pointAndDerivatives; other curves call that. Sampling evaluates
/// the speed millions of times for its arc-length tables (§4.1), and each pointAndDerivatives call
/// allocates two valarrays and three vectors.
#include <2geom/bezier-curve.h>
#include <2geom/curve.h>

#include "vecsym/geometry.h"

namespace vecsym {

/// out[0] = point, out[k] = k-th derivative, k = 1..n (n ≤ kMaxDerivatives).
inline constexpr unsigned kMaxDerivatives = 3;
inline void derivatives_at(const Geom::Curve& curve, double t, unsigned n, Point* out) {
  constexpr unsigned kMaxOrder = 7;
  const auto* bezier = dynamic_cast<const Geom::BezierCurve*>(&curve);
  if (!bezier || bezier->order() > kMaxOrder || n > kMaxDerivatives) {
    const std::vector<Point> d = curve.pointAndDerivatives(t, n);
    for (unsigned k = 0; k <= n; ++k) out[k] = d[k];
    return;
  }
  const unsigned order = bezier->order();
  double c[2][kMaxOrder + 1];
  for (unsigned i = 0; i <= order; ++i) {
    const Point p = (*bezier)[i];
    c[0][i] = p[Geom::X];
    c[1][i] = p[Geom::Y];
  }
  for (unsigned k = 0; k <= n; ++k) out[k] = Point(0, 0);
  const unsigned count = n > order ? order + 1 : n + 1;  // the non-zero ones
  for (unsigned di = 0; di < count; ++di) {
    for (int dim = 0; dim < 2; ++dim) {
      out[di][dim] = Geom::bernstein_value_at(t, c[dim], order - di);
      for (unsigned i = 0; i < order - di; ++i) c[dim][i] = (order - di) * (c[dim][i + 1] - c[dim][i]);
    }
  }
}

}  // namespace vecsym
