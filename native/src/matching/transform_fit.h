#pragma once
/// Least-squares fits of 2-D similarity transforms to point correspondences (closed form, the
/// 2-D case of Umeyama 1991). Matching (§4.3) fits each neighbourhood; verification refits each
/// symmetry to its grown patches.
#include <span>
#include <vector>

#include "vecsym/geometry.h"

namespace vecsym {

struct TransformFit {
  Affine transform_;        ///< maps `from` onto `to`
  double scale_ = 1.0;
  double rms_ = 0.0;        ///< root-mean-square residual
  double max_error_ = 0.0;  ///< largest residual
  bool ok_ = false;         ///< false when the points are degenerate (fewer than 2 distinct)
};

/// Best map from → to of the form x ↦ s·R·[F]·x + t, F = mirror (x, −y) when `mirrored`, s fixed to
/// 1 unless `with_scale`. Optional weights (empty: all 1). Spans, so that hot callers can fit
/// from fixed buffers without allocating.
TransformFit fit_similarity(std::span<const Point> from, std::span<const Point> to, bool mirrored,
                            bool with_scale, std::span<const double> weights = {});

/// p · m, the same sums in the same order as lib2geom's out-of-line Point::operator*=, inline
/// for the hot loops (patch growing, §4.3).
inline Point transformed(Point p, const Affine& m) {
  return Point(p[Geom::X] * m[0] + p[Geom::Y] * m[2] + m[4], p[Geom::X] * m[1] + p[Geom::Y] * m[3] + m[5]);
}
/// The linear part of m applied to v (a direction); as v · m.withoutTranslation() up to the sign of zeros.
inline Point transformed_direction(Point v, const Affine& m) {
  return Point(v[Geom::X] * m[0] + v[Geom::Y] * m[2], v[Geom::X] * m[1] + v[Geom::Y] * m[3]);
}

/// Rotation angle (radians) of the linear part of a similarity; for a mirrored one, the angle of
/// R in R·F.
double rotation_angle(const Affine& t);
/// True when the linear part reverses orientation.
inline bool is_mirrored(const Affine& t) { return t[0] * t[3] - t[1] * t[2] < 0; }
/// Scale factor of a similarity.
inline double similarity_scale(const Affine& t) {
  return std::sqrt(std::abs(t[0] * t[3] - t[1] * t[2]));
}

}  // namespace vecsym
