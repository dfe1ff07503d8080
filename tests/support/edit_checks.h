#pragma once
/// Independent measurements for the edit and brush tests: arc length of a point's foot
/// on a guide curve by brute force, orientation relative to the tangent, curve length.
#include <map>
#include <string>

#include <2geom/pathvector.h>

#include "support/scenes.h"
#include "vecsym/edit.h"

namespace vecsym::testing {

/// Arc length of the point of `c` nearest to `p` (brute force over the dense polyline).
double foot(const GuideCurve& c, Point p);

/// Angle of the x axis after `m` relative to the tangent of `c` at arc length s (radians).
double relative_angle(const GuideCurve& c, const Affine& m, double s);

/// Total length of all curves of `pv`.
double length_of(const Geom::PathVector& pv);

/// A generated arrangement of leaves along a guide curve: motif frames (the motif's centroid
/// moved to its origin, so element centroids sit at known arc lengths) and the EditArrangement
/// describing them.
struct GeneratedArrangement {
  GuideCurve curve_;
  std::vector<Affine> frames_;     ///< motif → root, one per element
  std::vector<double> arc_;        ///< guide arc length of each element's unit
  EditArrangement arrangement_;
  Geom::PathVector motif_;         ///< the motif with its centroid at the origin
};

struct Layout {
  int count = 7;
  double start = 40, spacing = 70, size = 30, offset = 0, scale_step = 1.0;
  bool proportional = false, mirrored = false, closed = false;
};

/// along() placements of `l`; mirrored layouts add a mirrored twin of every element (pairs).
GeneratedArrangement generate_arrangement(const GuideCurve& curve, const Layout& l);

/// The SVG that detect's tagging writes for `g` (tag_schema.h): one `<path id="pK">` per element
/// (the motif's data under a `transform`), wrapped in element groups and an arrangement group
/// (or, with `in_place`, tagged with attributes on the paths), and the overlay's records.
/// `extra` goes before the artwork; `baked` writes transformed coordinates instead of a
/// transform; `style` paints every path.
struct TaggedSvgOptions {
  bool in_place_ = false;
  bool baked_ = false;
  std::string extra_;
  std::string style_ = "fill:#2a7;stroke:#063;stroke-width:1";
};
std::string tagged_svg(const GeneratedArrangement& g, const TaggedSvgOptions& options = {});

/// Length-weighted centroid (Eq. 4) of every drawn node with an id, in root user space, as the
/// scene stage reads the document.
std::map<std::string, Point> node_centroids(const std::string& svg);
}  // namespace vecsym::testing
