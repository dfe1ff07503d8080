#pragma once
/// Editing a detected arrangement as one thing (paper §5.1, Figs. 11–13): slide its elements
/// along the path, change their spacing, scale them away from a picked element, and brush the
/// learned rule along a new path. Pure geometry in root user space: the caller reads the stored
/// arrangement from the document and writes the returned transforms back.
///
/// Transforms use lib2geom's row-vector order (`p * A * B` applies A, then B): a returned
/// `Affine` M is applied after the element's current map to root user space, i.e. the element's
/// new root map is `old * M`.
#include <cstddef>
#include <utility>
#include <vector>

#include <2geom/path.h>

#include "vecsym/arrangement.h"
#include "vecsym/geometry.h"
#include "vecsym/unwarp.h"

namespace vecsym {

/// One element of an arrangement as editing sees it.
struct EditElement {
  Point centroid_;          ///< current centroid (Eq. 4), root user space
  double position_ = 0.0;   ///< arc length along the arrangement path
  double size_ = 1.0;       ///< curve length (Element::length_); only ratios matter
};

/// The editable state of an arrangement: the stored record (Arrangement or the tagged SVG).
struct EditArrangement {
  Geom::Path path_;                            ///< root user space
  bool closed_ = false;
  SpacingRule rule_ = SpacingRule::kConstant;
  double scale_step_ = 1.0;                    ///< size ratio between consecutive units (§4.6)
  std::vector<EditElement> elements_;          ///< in arrangement order
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;  ///< mirrored pairs, indices into elements_
};

/// The arrangement from detection (elements_ and positions_ of `a`, centroids and sizes from
/// `elements`; pairs_ re-indexed into the arrangement's own order).
EditArrangement edit_arrangement_of(const Arrangement& a, const Elements& elements);

/// What moves together along the path: one element, or a mirrored pair (§4.5) whose midpoint —
/// the phantom — is what sits on the path.
struct EditUnit {
  std::vector<std::size_t> members_;  ///< indices into EditArrangement::elements_
  double position_ = 0.0;             ///< mean arc length of the members
  Point reference_;                   ///< centroid, or midpoint of the pair's centroids
  double size_ = 1.0;                 ///< element size, or the pair's width (§4.5, §4.6)
};


/// Points and tangents along a path by arc length (lib2geom geometry on a dense arc-length
/// table, PathFrame). Closed paths wrap around; open paths continue along their end tangents.
class PathWalk {
 public:
  /// `resolution`: table spacing as a fraction of the path length.
  PathWalk(const Geom::Path& path, bool closed, double resolution);
  double length() const;
  bool closed() const { return closed_; }
  Point point(double s) const;
  Point tangent(double s) const;  ///< unit
  double angle(double s) const;   ///< of the tangent, radians
  /// s wrapped into [0, length) on closed paths; unchanged on open ones.
  double wrap(double s) const;

 private:
  PathFrame frame_;
  bool closed_ = false;
};

/// The units of `a`, sorted by position along the path (stable; closed: positions wrapped).
std::vector<EditUnit> edit_units(const EditArrangement& a, const PathWalk& walk);

/// The motion of a unit with reference point `reference` from arc length `s_from` on `from` to
/// `s_to` on `to`: the reference keeps its offset in the tangent frame, the unit turns with the
/// tangent and is scaled by `scale` about the reference.
Affine unit_motion(const PathWalk& from, double s_from, const PathWalk& to, double s_to,
                   Point reference, double scale);

struct EditOptions {
  /// Index into EditArrangement::elements_ of the picked element (default 0, the first).
  std::size_t anchor_ = 0;
  /// Move every element along the path by this much (default 0): user units, or with
  /// slide_fraction_ a fraction of the mean arc-length gap between consecutive units.
  double slide_ = 0.0;
  bool slide_fraction_ = false;
  /// Multiply every arc-length gap by this (default 1); the anchor stays where it is.
  double spacing_ = 1.0;
  /// The unit k steps from the anchor is scaled by scale_^k about its reference point
  /// (default 1). For proportional arrangements each gap follows the size of the unit it
  /// starts from (§4.6: d/w stays constant).
  double scale_ = 1.0;
  /// Arc-length table spacing as a fraction of the path length (default 1/8192).
  double resolution_ = 1.0 / 8192;
};

struct EditResult {
  std::vector<Affine> transforms_;   ///< per element: new root map = old root map * transform
  std::vector<double> positions_;    ///< new arc-length positions (closed: wrapped)
  std::vector<Point> centroids_;     ///< new centroids
  std::vector<double> sizes_;        ///< new sizes
  double scale_step_ = 1.0;          ///< the arrangement's scale step after the edit
};

/// Slide, spacing and scale, combinable (paper §5.1). Elements stay on the path with their
/// orientation relative to the tangent: moving by Δs rotates a unit by the tangent's turn.
/// Order: scale and spacing fix the new gaps outward from the anchor, then everything slides.
/// On closed paths the units after the anchor take the first half of the ring and the units
/// before it the second half; the gap opposite the anchor takes up the difference.
EditResult edit_arrangement(const EditArrangement& arrangement, const EditOptions& options);

/// The arrangement after `result`: positions and centroids updated, so that a second edit starts
/// from the new state.
EditArrangement apply_edit(const EditArrangement& arrangement, const EditResult& result);

struct BrushOptions {
  /// Index into the source's elements_: its unit (the element, or its mirrored pair) is copied
  /// (default 0).
  std::size_t prototype_ = 0;
  /// Number of copies (default 0: as many as fit on the new path).
  int count_ = 0;
  /// Arc length on the new path of the first copy (default 0, the path's start).
  double start_ = 0.0;
  /// Arc-length table spacing as a fraction of the path length (default 1/8192).
  double resolution_ = 1.0 / 8192;
};

/// One copy of one member of the prototype unit.
struct BrushCopy {
  std::size_t unit_ = 0;        ///< index of the copy unit along the new path
  std::size_t source_ = 0;      ///< index into the source's elements_ that this copies
  Affine transform_;            ///< source element's root map * transform_ = the copy's
  EditElement element_;         ///< the copy, on the new path
};

struct BrushResult {
  std::vector<BrushCopy> copies_;                           ///< unit by unit, members in order
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;  ///< mirrored pairs, indices into copies_
  double arc_gap_ = 0.0;  ///< learned gap: arc length (constant) or arc length ÷ size (proportional)
  EditArrangement arrangement_;  ///< the new arrangement (elements_ = copies_ in order)
};

/// Brush the rule learned from `source` along `path` (paper §5.1, Fig. 13): the gap (arc length,
/// or arc length ÷ size for proportional arrangements), the prototype's orientation and offset
/// relative to the tangent, mirrored pairs, and the scale step (copy k has scale_step^k the
/// prototype's size). On a closed path with `count_` 0, the ring gets an equal whole number of gaps.
BrushResult brush_along_path(const EditArrangement& source, const Geom::Path& path, bool closed,
                             const BrushOptions& options);

/// The mean arc-length gap between consecutive units of `a` (closed: length ÷ units) and, for
/// proportional arrangements, the mean of gap ÷ size of the unit the gap starts from.
struct LearnedSpacing {
  double gap_ = 0.0;
  double ratio_ = 0.0;
};
LearnedSpacing learned_spacing(const EditArrangement& a, const std::vector<EditUnit>& units,
                               const PathWalk& walk);

}  // namespace vecsym
