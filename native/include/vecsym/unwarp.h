#pragma once
/// Un-warping the space around an arrangement path (paper §4.8): x is the arc length of the
/// closest point on the path from its head, y the signed distance to the path. Detection runs
/// again in the straightened space and what it finds is mapped back into the document.
#include <vector>

#include <2geom/path.h>

#include "vecsym/geometry.h"
#include "vecsym/scene.h"

namespace vecsym {

/// The arc-length frame of a path: maps the plane near the path to (arc length, signed
/// distance) and back. Beyond the ends the path is extended along its end tangents.
class PathFrame {
 public:
  /// `step` is the spacing of the dense polyline that stands for the path (user units).
  PathFrame(const Geom::Path& path, double step);
  /// (s, d): arc length of the closest point and signed distance (positive to the left of the
  /// direction of travel, i.e. along the normal (−t.y, t.x)).
  Point to_straight(Point p) const;
  /// The inverse map: the point at arc length s, distance d.
  Point to_plane(Point straight) const;
  /// Unit tangent at arc length s (constant beyond the ends).
  Point tangent(double s) const;
  double length() const { return arclen_.empty() ? 0.0 : arclen_.back(); }

 private:
  std::vector<Point> points_;
  std::vector<double> arclen_;
  struct Index;
  std::shared_ptr<const Index> index_;  ///< rtree over the polyline's segments
  std::size_t segment_at(double s) const;
};

struct UnwarpOptions {
  /// Half width of the band around the path that is straightened, as a multiple of the mean
  /// element size of the arrangement (default 2: a row whose elements are centred up to two
  /// element sizes beside the path, Fig. 9). Element-sized curves take part when their centroid
  /// lies in the band, longer curves with the stretches that do.
  double band_ = 2.0;
  /// Curves, and groups of curves whose boxes touch, up to this many element sizes across
  /// (default 1.5) are carried into straightened space rigidly: centroid to (s, d), orientation
  /// along the tangent at s. Pointwise straightening would stretch an element at distance d by
  /// 1/(1 − κd) along the path and break its congruence with the others; the paper's elements
  /// are "not warped, only their position and orientation is adjusted to follow the path" (§1).
  double rigid_ = 1.5;
  /// Dense-point spacing used to carry curves into straightened space, as a fraction of the
  /// sample spacing (default 1/3).
  double resolution_ = 1.0 / 3.0;
  /// Sample, match and find symmetries and elements again on the straightened curves of the band,
  /// the paper's procedure to the letter (default false). Off, the document's elements that lie
  /// in the band are carried into straightened space rigidly and arrangements are detected among
  /// them: a rigid move keeps every shape, so these are the elements re-detection finds on the
  /// rigidly carried curves, the only findings that map back into the document; and re-detection
  /// per path would be most of the detection time.
  bool redetect_ = false;
};

/// The curves of `scene` in the band of half width `band` around the path, carried into the
/// path's straightened space (§4.8): curves and touching groups up to `rigid_extent` across move
/// rigidly (see UnwarpOptions::rigid_), longer curves are mapped point by point (Catmull-Rom
/// through dense mapped points `step` apart) and cut to the band. Curves keep node_ and
/// subpath_; scene size and tolerances stay those of the input scene.
Scene unwarp_scene(const Scene& scene, const PathFrame& frame, double band, double step, double rigid_extent);

}  // namespace vecsym
