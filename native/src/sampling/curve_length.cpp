// Arc length without lib2geom's leaking GSL integration (curve_length.h).
#include "vecsym/curve_length.h"

#include <2geom/bezier-curve.h>
#include <2geom/elliptical-arc.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace vecsym {
namespace {

using Speed = std::function<double(double)>;

/// Five-point Gauss-Legendre quadrature of `speed` over [a, b].
double gauss5(const Speed& speed, double a, double b) {
  static constexpr std::array<double, 5> kNodes{0.0, 0.5384693101056831, -0.5384693101056831, 0.9061798459386640,
                                                -0.9061798459386640};
  static constexpr std::array<double, 5> kWeights{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                                  0.2369268850561891, 0.2369268850561891};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) sum += kWeights[i] * speed(mid + half * kNodes[i]);
  return half * sum;
}

/// Adaptive: halve [a, b] until the halves agree with the whole to within `tolerance`.
double integrate(const Speed& speed, double a, double b, double whole, double tolerance, int depth) {
  const double mid = 0.5 * (a + b);
  const double left = gauss5(speed, a, mid), right = gauss5(speed, mid, b);
  const double both = left + right;
  if (depth <= 0 || !std::isfinite(both) || std::abs(both - whole) <= std::max(tolerance, 1e-12 * std::abs(both)))
    return both;
  return integrate(speed, a, mid, left, 0.5 * tolerance, depth - 1) +
         integrate(speed, mid, b, right, 0.5 * tolerance, depth - 1);
}

/// ∫ speed over [0, 1]: four panels to start (an arc may turn a whole circle), each refined.
double integrate(const Speed& speed, double tolerance) {
  constexpr int kPanels = 4, kDepth = 16;
  const double tol = std::max(std::abs(tolerance), 1e-12) / kPanels;
  double sum = 0;
  for (int k = 0; k < kPanels; ++k) {
    const double a = double(k) / kPanels, b = double(k + 1) / kPanels;
    sum += integrate(speed, a, b, gauss5(speed, a, b), tol, kDepth);
  }
  return sum;
}

}  // namespace

double curve_length(const Geom::Curve& curve, double tolerance) {
  if (dynamic_cast<const Geom::BezierCurve*>(&curve)) return curve.length(tolerance);
  if (curve.isDegenerate()) return 0.0;
  if (const auto* arc = dynamic_cast<const Geom::EllipticalArc*>(&curve)) {
    if (arc->isChord()) return Geom::distance(arc->initialPoint(), arc->finalPoint());
    const double rx = std::abs(arc->ray(Geom::X)), ry = std::abs(arc->ray(Geom::Y));
    const double sweep = arc->sweepAngle(), start = arc->initialAngle().radians();
    if (rx == ry) return rx * std::abs(sweep);
    // The ellipse's own parameter θ = start + t·sweep; the rotation does not change the speed.
    return integrate(
        [&](double t) {
          const double th = start + t * sweep;
          return std::abs(sweep) * std::hypot(rx * std::sin(th), ry * std::cos(th));
        },
        tolerance);
  }
  // Any other curve type: its derivative in its own parameter.
  return integrate([&](double t) { return Geom::L2(curve.pointAndDerivatives(t, 1)[1]); }, tolerance);
}

}  // namespace vecsym
