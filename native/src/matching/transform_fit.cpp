#include "transform_fit.h"

#include <cmath>

namespace vecsym {

TransformFit fit_similarity(std::span<const Point> from, std::span<const Point> to, bool mirrored,
                            bool with_scale, std::span<const double> weights) {
  TransformFit fit;
  const std::size_t n = std::min(from.size(), to.size());
  if (n == 0) return fit;
  auto w = [&](std::size_t k) { return weights.empty() ? 1.0 : weights[k]; };
  auto src = [&](std::size_t k) {
    return mirrored ? Point(from[k][Geom::X], -from[k][Geom::Y]) : from[k];
  };
  double wsum = 0.0;
  Point cp(0, 0), cq(0, 0);
  for (std::size_t k = 0; k < n; ++k) {
    wsum += w(k);
    cp += src(k) * w(k);
    cq += to[k] * w(k);
  }
  if (wsum <= 0) return fit;
  cp /= wsum;
  cq /= wsum;
  double a = 0.0, b = 0.0, norm = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Point p = src(k) - cp, q = to[k] - cq;
    a += w(k) * Geom::dot(p, q);
    b += w(k) * (p[Geom::X] * q[Geom::Y] - p[Geom::Y] * q[Geom::X]);
    norm += w(k) * Geom::dot(p, p);
  }
  // The rotation θ = atan2(b, a), as its cosine and sine (no trigonometry in the hot loop).
  const double r = std::sqrt(a * a + b * b);
  const double c = r > 0 ? a / r : 1.0, s = r > 0 ? b / r : 0.0;
  double scale = 1.0;
  if (with_scale) {
    if (norm <= 0) return fit;
    scale = (c * a + s * b) / norm;
    if (!(scale > 0)) return fit;
  }
  // Linear part L = scale·R(θ)·F.
  const double f = mirrored ? -1.0 : 1.0;
  const double l0 = scale * c, l1 = scale * s, l2 = -scale * s * f, l3 = scale * c * f;
  // t = cq − L·cp_original where cp (mirrored) = F·cp_original, so R·cp works directly.
  const Point rc(scale * (c * cp[Geom::X] - s * cp[Geom::Y]), scale * (s * cp[Geom::X] + c * cp[Geom::Y]));
  const Point t = cq - rc;
  fit.transform_ = Affine(l0, l1, l2, l3, t[Geom::X], t[Geom::Y]);
  fit.scale_ = scale;
  // The map written out (as Point * Affine computes it) rather than through lib2geom's
  // out-of-line operator: this loop runs for every phase of every match refinement (§4.3).
  double sq = 0.0, max2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Point p = from[k];
    const double ex = l0 * p[Geom::X] + l2 * p[Geom::Y] + t[Geom::X] - to[k][Geom::X];
    const double ey = l1 * p[Geom::X] + l3 * p[Geom::Y] + t[Geom::Y] - to[k][Geom::Y];
    const double e2 = ex * ex + ey * ey;
    sq += w(k) * e2;
    max2 = std::max(max2, e2);
  }
  fit.max_error_ = std::sqrt(max2);
  fit.rms_ = std::sqrt(sq / wsum);
  fit.ok_ = norm > 0;
  return fit;
}

double rotation_angle(const Affine& t) {
  // L = s·R(θ)·F: first column of L is s·(cos θ, sin θ) in both cases.
  return std::atan2(t[1], t[0]);
}

}  // namespace vecsym
