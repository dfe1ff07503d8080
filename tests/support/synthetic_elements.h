#pragma once
/// Synthetic Elements with known arrangements, for testing the arrangement stage on its own
/// (no SVG, no matching): rows, rings, curves, mirrored pairs along stems, scaled elements,
/// parallel rows, several element types along one path; distractors and jitter.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "support/arrangement_truth.h"
#include "vecsym/elements.h"

namespace vecsym::test {

/// Pose of an element in the canonical frame of its motif (motif centred at the origin,
/// pointing along +x, mirror-symmetric about the x axis when the class is symmetric).
struct Pose {
  Point centroid_;
  double angle_deg_ = 0.0;
  double scale_ = 1.0;
  bool mirrored_ = false;
};

/// The canonical map of a pose: mirror about x, scale, rotate, move to the centroid.
Affine pose_affine(const Pose& pose);

/// Append one class whose prototype is the first pose. `motif_length`: length of the motif at
/// scale 1. Returns the new elements' indices.
std::vector<std::size_t> add_class(Elements& elements, const std::vector<Pose>& poses,
                                   double motif_length, bool symmetric = false);

/// The elements, every one carried by `t` (centroid, box and frame): a drawing moved, turned
/// and scaled, for metamorphic tests.
Elements moved_by(const Elements& elements, const Affine& t);

/// A point at a given arc length along a parametric curve, and the tangent direction there.
struct CurvePoint {
  Point point_;
  double tangent_ = 0.0;  ///< radians
};
/// Points of f (t in [t0, t1]) at the given arc lengths from f(t0) (dense polyline).
std::vector<CurvePoint> along_curve(const std::function<Point(double)>& f, double t0, double t1,
                                    const std::vector<double>& arc_lengths);
double curve_length(const std::function<Point(double)>& f, double t0, double t1);

struct SyntheticScene {
  std::string category_;
  Elements elements_;
  std::vector<TruthArrangement> truth_;
  double scene_size_ = 1.0;
};

/// Categories of make_scene, in a fixed order.
const std::vector<std::string>& scene_categories();

/// A random scene of one category (deterministic for a seed): the arrangement(s), a few
/// distractor elements, centroid jitter of 0.3% of the motif size.
SyntheticScene make_scene(const std::string& category, std::uint64_t seed);

}  // namespace vecsym::test
