#pragma once
/// Elements the curvature signature cannot tell apart, recognised analytically (past the paper).
///
/// Every sample of a circle has the same curvature and the map between two circles has a free
/// rotation, so their votes smear along a line of transformation space and form no cluster
/// (§4.3); a straight stroke has zero curvature, which the signature of Eq. 1 drops, and only
/// its two ends are corners. Dots, rings, rungs and hatching therefore make no elements through
/// §4.4. Here each free curve is tested against two models instead: a closed curve of constant
/// radius about its centroid is a circle (centre, radius), whatever it is drawn as (`<circle>`,
/// arcs, Inkscape's four-Bézier approximation); an open curve that stays on its chord is a
/// straight segment (midpoint, direction, length). Shapes that share a centre (a dot inside a
/// ring, a cross of two strokes) are one composite when that composite recurs, else its parts
/// stand alone. Composites of the same make-up form classes, split where their sizes jump, with
/// frames like the other elements' (§4.4): scale from the size, angle from the first stroke, and
/// for a shape with a free rotation (only circles) angle 0 until orient_free_frames() turns it
/// to its arrangement's path.
#include <vector>

#include "vecsym/arrangement.h"
#include "vecsym/elements.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"
#include "vecsym/symmetry.h"

namespace vecsym {

struct AnalyticOptions {
  /// Recognise circles and straight strokes (default on).
  bool enabled_ = true;
  /// Largest deviation from the model, as a fraction of the shape's size: of the radius for a
  /// circle, of the length for a stroke (default 0.02; Inkscape's four-Bézier circle is within
  /// 0.0003 of its radius).
  double shape_tolerance_ = 0.02;
  /// Two composites are of one make-up when every part's size relative to the largest part
  /// agrees within this share and strokes' relative angles within shape_tolerance_ radians
  /// (default 0.05).
  double size_tolerance_ = 0.05;
  /// A class of one make-up is split where consecutive sizes grow by more than this factor
  /// (default 1.5: dots growing along a path stay one class, dots and large circles do not).
  double size_gap_ = 1.5;
};

/// Is run `r` a closed curve of constant radius `tolerance` (share of the radius) about its
/// centre whose length is 2πr, whatever it is drawn as? O(segments of the curve).
bool is_circle(const Scene& scene, const Samples& samples, std::uint32_t r, double tolerance);

/// Adds to `elements` the circles, strokes and their composites found among the curves that no
/// element holds yet, and among the elements that are whole circles and strokes (identical
/// Bézier circles may match through §4.3: such elements are replaced); `distance_tolerance` (user units) is d_ε, below which two centres are one.
/// Curves shorter than `min_length` (user units) are ignored. O(curves · segments).
void add_analytic_elements(const Scene& scene, const Samples& samples, const AnalyticOptions& options,
                           double distance_tolerance, double min_length, Elements& elements);

/// Adds to `symmetries` those of analytic elements, which §4.3's voting cannot find (circles'
/// votes smear): per class the translations between neighbours that chain (a row 1 → 2 → 3; the
/// two generators of a lattice), and per closed arrangement of one analytic class the rotation of
/// order n about its centre. Each carries patches of corresponding samples, as verified
/// symmetries do, so that name_symmetries() and find_patterns() treat them alike; one already in
/// `symmetries` with the same map (within `distance_tolerance`, user units) gives way to it.
void add_analytic_symmetries(const Samples& samples, const Elements& elements,
                             const std::vector<Arrangement>& arrangements, const AnalyticOptions& options,
                             double distance_tolerance, std::vector<Symmetry>& symmetries);

/// Rows of a class from its frames (past §4.3, which verifies every map on the samples): the
/// translations that carry members onto members, centre onto centre with the same frame angle and
/// size (within `size_tolerance`), in a chain of at least two pairs, found as for analytic
/// classes and with patches, for the classes of three or more elements that are not analytic.
/// Added only where no symmetry in `symmetries` has the same map: they stand in where patch
/// growing stopped short of a row that the elements show (an open motif whose patches fall
/// below the score).
void add_class_translations(const Samples& samples, const Elements& elements, double distance_tolerance,
                            double size_tolerance, std::vector<Symmetry>& symmetries);

/// Turns the frame of each element with a free rotation (a circle, or circles about one centre)
/// that lies in an arrangement to the arrangement path's tangent at the element, relative to the
/// tangent at its class prototype's place when that is in an arrangement too, so that editing,
/// brushing and clones carry dots along a path as they carry leaves.
void orient_free_frames(const std::vector<Arrangement>& arrangements, Elements& elements);

}  // namespace vecsym
