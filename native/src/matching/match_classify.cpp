// The transformation space of a refined match (match_classify.h).
#include "match_classify.h"

#include <cmath>

#include "transform_fit.h"

namespace vecsym {

bool classify(Match& m, bool mirrored, bool with_scale, double eps, const MatchOptions& options) {
  if (with_scale) {
    if (std::abs(m.scale_ - 1.0) <= options.rigid_scale_tolerance_ || m.scale_ > options.max_scale_ * 1.05)
      return false;
    m.type_ = SymmetryType::kScaling;
    return true;
  }
  if (mirrored) {
    // Pure reflection only: the translation has no component along the axis (no glide).
    const double two_alpha = rotation_angle(m.transform_);
    const Point axis(std::cos(two_alpha / 2), std::sin(two_alpha / 2));
    const Point t(m.transform_[4], m.transform_[5]);
    if (std::abs(Geom::dot(t, axis)) > 2 * eps) return false;
    m.type_ = SymmetryType::kReflection;
    return true;
  }
  const double phi = rotation_angle(m.transform_);
  if (std::abs(phi) < options.translation_angle_deg_ * kDegree) {
    if (!options.translation_) return false;
    m.type_ = SymmetryType::kTranslation;
  } else {
    if (!options.rotation_) return false;
    m.type_ = SymmetryType::kRotation;
  }
  return true;
}

}  // namespace vecsym
