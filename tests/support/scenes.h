#pragma once
/// Generated test scenes with ground truth (issues 2, 3, 5): motifs placed by known transforms,
/// written as SVG in several encodings, plus the symmetries and arrangements they form.
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <2geom/pathvector.h>

#include "vecsym/geometry.h"
#include "vecsym/pipeline.h"

namespace vecsym::testing {

/// Deterministic RNG for generated scenes (own uniform mapping: std distributions differ by library).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform(0, 1) * (hi - lo + 1 - 1e-9)); }

 private:
  std::mt19937_64 engine_;
};

/// A motif: curves in a local frame of about unit size, centred near the origin.
struct Motif {
  std::string name_;
  Geom::PathVector paths_;
  bool self_symmetric_ = false;  ///< has a mirror axis of its own (hearts)
  bool straight_ = false;        ///< made of straight segments only
};

/// Motif by name: curved asymmetric "leaf" (outline + vein), "hook", "drop", "paisley", "wave",
/// "fern"; symmetric "heart"; straight "star", "arrow", "chevron", "tee", "bolt"; the analytic
/// shapes (analytic_shapes.h) "dot-arc", "dot-bezier" (a circle of diameter 1 as arcs and as four
/// Béziers), "ring-dot-arc", "ring-dot-bezier" (a dot inside a ring), "rung" (an upright stroke)
/// and "hatch" (a slanted one).
Motif motif(const std::string& name);
std::vector<std::string> curved_motifs();    ///< asymmetric curved motifs
std::vector<std::string> straight_motifs();  ///< asymmetric or symmetric straight ones

/// Length-weighted centroid (paper Eq. 4) of a path vector, by dense sampling.
Point curve_centroid(const Geom::PathVector& pv);

/// How the instances of a motif are written into the SVG.
enum class Encoding {
  kPaths,          ///< one <path> per instance, coordinates transformed
  kTransformAttr,  ///< one <path> per instance with the motif's data and a transform attribute
  kSubpaths,       ///< all instances of a group as subpaths of one <path>
  kUse,            ///< the motif in <defs>, instances as <use transform=…>
  kNestedGroups,   ///< each instance inside two nested transformed <g>
  kShapes,         ///< straight subpaths as <polygon> (closed) or <polyline> (open), one per
                   ///< subpath, coordinates transformed; curved subpaths as <path>; circles made
                   ///< of arcs as <circle>, single straight segments as <line>
};

struct TruthElement {
  Affine transform_;   ///< motif frame → root user space
  Point centroid_;
  double size_ = 1.0;  ///< scale of the instance
  int group_ = -1;     ///< which placement group it belongs to
};

struct TruthSymmetry {
  SymmetryType type_;
  Point point_, direction_;  ///< reflection axis
  Point center_;             ///< rotation / scaling centre
  int order_ = 0;            ///< rotation order
  Point vector_;             ///< translation
  double factor_ = 1.0;      ///< scaling factor
};

struct TruthArrangement {
  std::string category_;
  std::vector<int> elements_;  ///< indices into elements_, in order along the path
  bool closed_ = false;
  bool mirrored_ = false;
};

/// An SVG document under construction plus its ground truth.
struct GeneratedScene {
  std::vector<TruthElement> elements_;
  std::vector<TruthSymmetry> symmetries_;
  std::vector<TruthArrangement> arrangements_;
  double size_ = 1000.0;       ///< nominal canvas size (the real scene_size comes from detection)
  std::string last_motif_;     ///< name of the motif place() placed last

  /// Add instances of a motif; returns the indices of the new truth elements.
  std::vector<int> place(const Motif& m, const std::vector<Affine>& transforms, Encoding encoding,
                         int group, const std::string& style = "fill:none;stroke:#000;stroke-width:1");
  /// Add an unrelated random shape (a distractor) near `where`.
  void distractor(Rng& rng, Point where, double size);
  /// Add a truth translation by `vector`, or a truth rotation of `order` about `centre`.
  void add_translation(Point vector);
  void add_rotation(Point centre, int order);
  /// Add a plain path (e.g. a drawn stem) that is not part of any motif.
  void add_path(const Geom::PathVector& pv, const std::string& style = "fill:none;stroke:#070;stroke-width:2");
  /// Jitter control points of every later placement by this fraction of the motif size.
  double jitter_ = 0.0;
  std::uint64_t jitter_seed_ = 7;
  /// Applied to each later instance's paths in the motif frame, after the jitter (e.g. cutting
  /// gaps and shuffling subpaths, scenes_limits.h); the argument is the instance's truth index.
  std::function<Geom::PathVector(const Geom::PathVector&, int)> reshape_;

  std::string svg() const;  ///< the whole document

 private:
  std::string body_, defs_;
  int next_id_ = 1;
  std::string new_id(const char* prefix);
};

/// A planar curve, parametrised by arc length (for placing elements along it).
struct GuideCurve {
  std::vector<Point> points_;   ///< dense polyline
  std::vector<double> arclen_;
  double length() const { return arclen_.empty() ? 0.0 : arclen_.back(); }
  Point at(double s) const;
  Point tangent(double s) const;  ///< unit
  Geom::PathVector as_path() const;
};
GuideCurve line_curve(Point a, Point b);
GuideCurve circle_curve(Point c, double r, double start_angle = 0.0);
GuideCurve s_curve(Point origin, double length, double amplitude, double angle);
GuideCurve sine_curve(Point origin, double length, double amplitude, double waves, double angle);
GuideCurve spiral_curve(Point c, double r0, double r1, double turns);

/// Transforms putting `count` instances along a curve at equal arc-length `spacing`, starting at
/// `start`, each rotated with the tangent, at distance `offset` to the left of the curve, of size
/// `size`·scale^k. With `proportional` the k-th gap is spacing·scale^k.
std::vector<Affine> along(const GuideCurve& c, int count, double start, double spacing, double size,
                          double offset = 0.0, double scale_step = 1.0, bool proportional = false,
                          bool mirror = false);

/// Scoring detected arrangements against the truth (arrangement_truth.h).
struct ArrangementScore {
  int truth_ = 0, recovered_ = 0, false_ = 0;
  int detected_ = 0;                            ///< detected arrangements
  int elements_truth_ = 0, elements_found_ = 0;  ///< truth elements, and those with a detected one within 1%
  double worst_centroid_error_ = 0.0;  ///< fraction of scene size, over matched elements
};
ArrangementScore score_arrangements(const GeneratedScene& truth, const Detection& d);

/// Scoring detected symmetries (axis 3° and 1%, centre 1% + order,
/// translation 1%, scaling centre 1% and factor 2%). Per type: [truth, found, detected, correct].
struct SymmetryScore {
  int truth_[4] = {0, 0, 0, 0}, recalled_[4] = {0, 0, 0, 0};
  int detected_[4] = {0, 0, 0, 0}, correct_[4] = {0, 0, 0, 0};
  void add(const SymmetryScore& o);
  double recall(SymmetryType t) const;
  double precision(SymmetryType t) const;
};
SymmetryScore score_symmetries(const GeneratedScene& truth, const Detection& d);

/// Run the whole pipeline on an SVG string (fails the test on a load error).
Detection run_detect(const std::string& svg, const DetectOptions& options = {});

}  // namespace vecsym::testing
