#pragma once
/// Matches ─► Elements: greedy element definition (paper §4.4, Eq. 3), classes of congruent
/// elements, centroids (Eq. 4) and frames relative to each class prototype.
#include <string>
#include <vector>

#include "vecsym/deadline.h"
#include "vecsym/geometry.h"
#include "vecsym/matching.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"
#include "vecsym/symmetry.h"

namespace vecsym {

/// Pose of an element relative to its class prototype: element = R(angle)·S(scale)·[mirror]·prototype.
struct Frame {
  double angle_deg_ = 0.0;
  double scale_ = 1.0;
  bool mirrored_ = false;
};

/// A contiguous range of samples [begin_, end_) inside one SampleRun (may wrap on closed runs:
/// then end_ < begin_ means begin_..run end, run begin..end_).
struct SampleRange {
  std::size_t run_ = 0;
  std::size_t begin_ = 0, end_ = 0;
};

struct Element {
  std::vector<SampleRange> ranges_;   ///< the curves (runs of samples) that make up the element
  std::vector<SourceRef> sources_;    ///< document nodes/subpaths it came from
  Point centroid_;                    ///< Eq. 4, length weighted
  double length_ = 0.0;               ///< total curve length
  Geom::Rect bbox_;
  double signature_min_ = 0.0, signature_max_ = 0.0;  ///< §4.4 centroid signature
  Point normal_sum_;                  ///< §4.4: sum of sample normals
  std::size_t class_ = 0;             ///< index into Elements::classes_
  Frame frame_;                       ///< relative to the class prototype
  Affine from_prototype_;             ///< maps the prototype onto this element
  bool whole_subpaths_ = true;        ///< true when every range covers whole subpaths
  /// A group element (§4.5 future work, Fig. 13): the elements it is made of, the lead (whose
  /// frame the group takes) first;
  /// empty for elements found on the curves directly.
  std::vector<std::size_t> members_;
  /// Recognised analytically as circles and straight strokes (analytic_shapes.h), not grown
  /// from matches.
  bool analytic_ = false;
  /// A circle, or circles about one centre: it has no orientation of its own, and its frame's
  /// angle comes from the arrangement it lies in (orient_free_frames()).
  bool free_rotation_ = false;
};

struct ElementClass {
  std::vector<std::size_t> elements_;  ///< indices into Elements::elements_
  std::size_t prototype_ = 0;          ///< index of the prototype element
  /// The prototype is mirror-symmetric itself: self_reflection_ maps it onto itself. Then every
  /// element has a second, mirrored frame, and §4.5 pairs may use either.
  bool symmetric_ = false;
  Affine self_reflection_;
};

struct Elements {
  std::vector<Element> elements_;
  std::vector<ElementClass> classes_;
};

struct ElementOptions {
  /// Element growing stops at the next match once this has passed (default: no limit); the
  /// pipeline sets it from DetectOptions::time_limit_ (never hang).
  Deadline deadline_;
  /// d_ε of Eq. 3 as a fraction of scene size (paper: 1/100).
  double distance_tolerance_ = 0.01;
  /// |E| > N / min_fraction_denominator_ (paper: N/3).
  double min_fraction_ = 1.0 / 3.0;
  /// Elements shorter than this fraction of the scene size are ignored (default 0.005).
  double min_length_ = 0.005;
  /// Bridge short gaps between open curve ends (paper §5, §6; gaps.h): elements are found as
  /// if bridged ends were continuous. Default on.
  bool bridge_gaps_ = true;
  /// Longest gap bridged, as a fraction of scene size (default 0.01, the paper's d_ε).
  double gap_distance_ = 0.01;
  /// Largest angle in degrees between an end's tangent and the gap it bridges (default 30).
  double gap_angle_ = 30.0;
  /// Congruent pieces of one closed outline (a star's spikes, a gear's teeth, a rounded
  /// rectangle's corners) are the outline's own symmetry, not repeated elements (default off:
  /// matches within one closed subpath make no elements).
  bool outline_pieces_ = false;
  /// Closed curves that are circles within this share of their radius (analytic_shapes.h) join
  /// no grown element: a berry beside a leaf, or inside its box, stays a dot of its own, which
  /// add_analytic_elements() then classes. 0 lets circles grow into elements as any curve
  /// (default 0.02, AnalyticOptions::shape_tolerance_; the pipeline sets 0 when analytic shapes
  /// are off).
  double circle_tolerance_ = 0.02;
  /// Classes whose elements all lie stacked at one place, within this share of their size
  /// (drop_stacked_copies()), are no motif and are dropped (default 0.05; 0 keeps them).
  double stack_distance_ = 0.05;
};

/// The frame (angle, scale, mirrored) of a map from the prototype: mirrored when it reverses
/// orientation; angle and scale of its linear part after the mirror about the x axis.
Frame frame_from_affine(const Affine& from_prototype);

/// Removes the elements marked in `drop`, and the classes left with fewer than two elements; the
/// rest are renumbered. A class whose prototype goes is based on its first element left.
void remove_elements(Elements& elements, std::vector<bool> drop);

/// Drops the classes whose elements are all copies stacked at one place: anchors within
/// `stack_distance` of the box diagonal, box diagonals within the same share (a card's
/// background drawn four times, each a pixel off, for its shadow). Such copies repeat nowhere;
/// a class at two places or more is kept whole. 0 keeps every class.
void drop_stacked_copies(Elements& elements, double stack_distance);

/// Without ElementOptions::outline_pieces_, no two pieces of one closed outline are paired
/// (§4.4), yet each may pair with a third curve, and so both join its class: the class then
/// holds the outline's own repeats (the scallops of a wreath's band) beside the motif. Keeps in
/// each class the longest piece of every closed run it holds pieces of, and removes the others,
/// and the classes left with fewer than two elements. A class of two, one a piece of a closed
/// outline and the other larger or smaller by more than `rigid_scale_tolerance`, is one scaled
/// look-alike (half a heart and a stroke twice its size), and is removed too.
void drop_outline_pieces(Elements& elements, const Samples& samples, double rigid_scale_tolerance);

/// Elements of the scene from the verified matches (paper §4.4). The correspondences are
/// refitted on up to `threads` threads; the result does not depend on it.
Elements find_elements(const Scene& scene, const Samples& samples,
                       const std::vector<Match>& matches, const ElementOptions& options = {},
                       int threads = 1);

}  // namespace vecsym
