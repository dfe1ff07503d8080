// Measurements for the edit and brush tests (edit_checks.h).
#include "support/edit_checks.h"

#include <algorithm>
#include <cmath>

namespace vecsym::testing {

double foot(const GuideCurve& c, Point p) {
  double best = INFINITY, best_s = 0;
  for (std::size_t k = 1; k < c.points_.size(); ++k) {
    const Point a = c.points_[k - 1], b = c.points_[k], d = b - a;
    const double u = std::clamp(Geom::dot(p - a, d) / Geom::dot(d, d), 0.0, 1.0);
    const double dist = Geom::distance(p, a + d * u);
    if (dist < best) best = dist, best_s = c.arclen_[k - 1] + u * (c.arclen_[k] - c.arclen_[k - 1]);
  }
  return best_s;
}

double relative_angle(const GuideCurve& c, const Affine& m, double s) {
  return wrap_angle(std::atan2(m[1], m[0]) - Geom::atan2(c.tangent(s)));
}

double length_of(const Geom::PathVector& pv) {
  double sum = 0;
  for (const auto& p : pv)
    for (const auto& c : p) sum += c.length(1e-6);
  return sum;
}

namespace {
Geom::PathVector centred_motif(const std::string& name) {
  Geom::PathVector pv = motif(name).paths_;
  return pv * Geom::Translate(-curve_centroid(pv));
}
}  // namespace

GeneratedArrangement generate_arrangement(const GuideCurve& curve, const Layout& l) {
  GeneratedArrangement g;
  g.curve_ = curve;
  g.motif_ = centred_motif("leaf");
  std::vector<Affine> left = along(curve, l.count, l.start, l.spacing, l.size, l.offset, l.scale_step,
                                   l.proportional, false);
  std::vector<Affine> right;
  if (l.mirrored)
    right = along(curve, l.count, l.start, l.spacing, l.size, l.offset, l.scale_step, l.proportional, true);
  double s = l.start, w = l.size;
  EditArrangement& a = g.arrangement_;
  a.path_ = curve.as_path()[0];
  a.closed_ = l.closed;
  if (l.closed) a.path_.close(true);
  a.rule_ = l.proportional ? SpacingRule::kProportional : SpacingRule::kConstant;
  a.scale_step_ = l.scale_step;
  for (int k = 0; k < l.count; ++k) {
    for (int side = 0; side < (l.mirrored ? 2 : 1); ++side) {
      const Affine f = side == 0 ? left[k] : right[k];
      const Geom::PathVector placed = g.motif_ * f;
      g.frames_.push_back(f);
      g.arc_.push_back(s);
      a.elements_.push_back({curve_centroid(placed), s, length_of(placed)});
    }
    if (l.mirrored) a.pairs_.emplace_back(a.elements_.size() - 2, a.elements_.size() - 1);
    s += l.proportional ? l.spacing * (w / l.size) : l.spacing;
    w *= l.scale_step;
  }
  return g;
}

}  // namespace vecsym::testing
