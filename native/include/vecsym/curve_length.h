#pragma once
/// Arc length of one curve segment. Every length in vecsym goes through curve_length(), never
/// Geom::Curve::length(): for elliptical arcs (and any curve type without a length of its own)
/// lib2geom 1.2 integrates through GSL in Geom::length_integrating(), which never frees its
/// gsl_integration_workspace — about 1.5 KB leaked per call, per arc, per pass (shown by the
/// sanitizer build). Béziers keep lib2geom's own Bézier length (no GSL).
#include <2geom/curve.h>

namespace vecsym {

/// Length of `curve` to within about `tolerance` (absolute, in the curve's units).
double curve_length(const Geom::Curve& curve, double tolerance = 0.01);

}  // namespace vecsym
