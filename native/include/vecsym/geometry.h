#pragma once
/// Small value types and the one tolerance vocabulary shared by every stage.
/// Points and affine maps are lib2geom's (`Geom::Point`, `Geom::Affine`), so that path data,
/// curve evaluation and transforms follow Inkscape exactly.
#include <2geom/affine.h>
#include <2geom/point.h>
#include <2geom/rect.h>

#include <cmath>
#include <numbers>

namespace vecsym {

using Point = Geom::Point;
using Affine = Geom::Affine;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

/// Numerical epsilon for "is this zero" questions on unit-scale quantities (angles, unit vectors).
constexpr double kEpsilon = 1e-9;

/// Wrap an angle (radians) to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a <= -kPi) a += 2 * kPi;
  if (a > kPi) a -= 2 * kPi;
  return a;
}

/// Lengths that the paper gives as fractions of the scene size (paper §5: d_s = d_eps = 1/100,
/// cluster window = 1/10). Every stage converts its fractional options through this.
struct SceneScale {
  double scene_size_ = 1.0;  ///< diagonal of the bounding box of all geometry taking part
  double length(double fraction) const { return fraction * scene_size_; }
};

}  // namespace vecsym
