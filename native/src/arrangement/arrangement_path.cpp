// The path of an arrangement through its centroids and its kind (paper §4.4, §5.1): straight rows
// are lines (translational symmetry), rings are circles or arcs (rotational), everything else a
// Catmull-Rom spline written as cubic Béziers.
#include <algorithm>
#include <cmath>

#include <2geom/bezier-curve.h>
#include <2geom/elliptical-arc.h>

#include "vecsym/curve_length.h"
#include "arrangement_detail.h"
#include "circle_fit.h"

namespace vecsym::arrangement_detail {
namespace {

constexpr double kLengthTolerance = 1e-4;

double chain_length(const std::vector<Point>& p, bool closed) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += Geom::distance(p[i - 1], p[i]);
  if (closed && p.size() > 2) len += Geom::distance(p.back(), p.front());
  return len;
}

/// Straight row: principal axis of the centroids, every centroid within linear_tolerance_ of the
/// chain length from it, and the order monotone along it.
std::optional<FittedPath> fit_line(const std::vector<Point>& p, bool closed,
                                   const ArrangementOptions& options) {
  if (closed || p.size() < 2) return std::nullopt;
  Point mean(0, 0);
  for (const Point& q : p) mean += q;
  mean /= double(p.size());
  double cxx = 0, cxy = 0, cyy = 0;
  for (const Point& q : p) {
    const Point d = q - mean;
    cxx += d.x() * d.x();
    cxy += d.x() * d.y();
    cyy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  Point dir(std::cos(angle), std::sin(angle));
  if (Geom::dot(p.back() - p.front(), dir) < 0) dir = -dir;
  const double limit = options.linear_tolerance_ * chain_length(p, false);
  std::vector<double> t;
  for (const Point& q : p) {
    if (std::abs(Geom::cross(q - mean, dir)) > limit) return std::nullopt;
    t.push_back(Geom::dot(q - mean, dir));
    if (t.size() > 1 && t.back() <= t[t.size() - 2]) return std::nullopt;
  }
  FittedPath f;
  f.kind_ = ArrangementKind::kLinear;
  f.path_ = Geom::Path(mean + t.front() * dir);
  f.path_.appendNew<Geom::LineSegment>(mean + t.back() * dir);
  for (double ti : t) f.positions_.push_back(ti - t.front());
  return f;
}

/// Ring: algebraic circle fit (Kåsa), residual ÷ radius within circular_tolerance_, angles
/// monotone in path order (one full turn when closed). Open rings need 4 centroids (3 always
/// lie on a circle).
std::optional<FittedPath> fit_circle(const std::vector<Point>& p, bool closed,
                                     const ArrangementOptions& options) {
  if (p.size() < (closed ? 3u : 4u)) return std::nullopt;
  const auto fitted = vecsym::fit_circle(p);
  if (!fitted) return std::nullopt;
  const auto [c, r] = *fitted;
  std::vector<double> theta;  // unwrapped, in path order
  for (const Point& q : p) {
    if (std::abs(Geom::distance(q, c) - r) > options.circular_tolerance_ * r) return std::nullopt;
    const double th = std::atan2(q.y() - c.y(), q.x() - c.x());
    theta.push_back(theta.empty() ? th : theta.back() + wrap_angle(th - theta.back()));
  }
  const double sign = theta.back() > theta.front() ? 1.0 : -1.0;
  for (std::size_t i = 1; i < theta.size(); ++i)
    if ((theta[i] - theta[i - 1]) * sign <= 0) return std::nullopt;
  const double end = closed ? theta.front() + sign * 2 * kPi : theta.back();
  if (closed && (theta.back() - theta.front()) * sign >= 2 * kPi) return std::nullopt;
  auto at = [&](double th) { return c + r * Point(std::cos(th), std::sin(th)); };
  FittedPath f;
  f.kind_ = ArrangementKind::kCircular;
  const bool sweep = sign > 0;  // increasing angle = SVG sweep-flag 1
  f.path_ = Geom::Path(at(theta.front()));
  // Two arcs (a full circle cannot be one SVG arc); each spans at most half the turn.
  const double mid = 0.5 * (theta.front() + end);
  f.path_.appendNew<Geom::EllipticalArc>(r, r, 0.0, false, sweep, at(mid));
  f.path_.appendNew<Geom::EllipticalArc>(r, r, 0.0, false, sweep, at(end));
  if (closed) f.path_.close(true);
  for (double th : theta) f.positions_.push_back(r * std::abs(th - theta.front()));
  return f;
}

/// Catmull-Rom spline through the centroids (uniform, ghost end points mirrored), as cubic
/// Béziers; closed chains wrap around.
FittedPath fit_spline(const std::vector<Point>& p, bool closed) {
  FittedPath f;
  f.kind_ = ArrangementKind::kCurvilinear;
  f.path_ = Geom::Path(p.front());
  f.positions_.push_back(0.0);
  const std::size_t n = p.size();
  auto point = [&](long i) {
    if (closed) return p[std::size_t((i % long(n) + long(n)) % long(n))];
    if (i < 0) return 2 * p[0] - p[1];
    if (i >= long(n)) return 2 * p[n - 1] - p[n - 2];
    return p[std::size_t(i)];
  };
  const std::size_t segments = closed ? n : n - 1;
  double s = 0.0;
  for (std::size_t i = 0; i < segments; ++i) {
    const Point p0 = point(long(i) - 1), p1 = point(long(i)), p2 = point(long(i) + 1),
                p3 = point(long(i) + 2);
    f.path_.appendNew<Geom::CubicBezier>(p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0, p2);
    s += curve_length(f.path_.back(), kLengthTolerance);
    if (i + 1 < n) f.positions_.push_back(s);
  }
  if (closed) f.path_.close(true);
  return f;
}

}  // namespace

FittedPath fit_path(const std::vector<Point>& points, bool closed, const ArrangementOptions& options) {
  if (points.size() < 2) {
    FittedPath f;
    if (!points.empty()) f.path_ = Geom::Path(points.front());
    f.positions_.assign(points.size(), 0.0);
    return f;
  }
  if (auto line = fit_line(points, closed, options)) return *line;
  if (auto circle = fit_circle(points, closed, options)) return *circle;
  return fit_spline(points, closed);
}

}  // namespace vecsym::arrangement_detail
