#pragma once
/// The symmetry detector of detect_symmetries() (paper §3, §4.3; clustering and patch growing
/// after Mitra et al. 2006), shared by its parts: the transformation spaces and their modes
/// (spaces.cpp), the verification of a mode on the art (verify.cpp), the merging of verified
/// candidates into symmetries (merge.cpp) and the phased run over all modes (symmetry.cpp).
/// Private to native/src.

#include <cstdint>
#include <utility>
#include <vector>

#include "sample_index.h"
#include "transform_fit.h"
#include "vecsym/symmetry.h"

namespace vecsym::symmetry_detail {

constexpr double kDeg = 180.0 / kPi;
/// Rotation groups up to this order verify every mode about their centre; above it (a star of
/// 97 spikes: 48 rotation modes, 97 mirror modes) one head implies its multiples and one mirror
/// the others (Detector::run).
constexpr int kVerifiedOrders = 12;
/// Weight of the point-to-point error against the point-to-plane one in refits.
constexpr double kPointToPoint = 0.05;

/// Canonical parameters of a symmetry (one parametrisation per transformation space, §3).
struct Params {
  SymmetryType type_ = SymmetryType::kReflection;
  double angle_ = 0.0;   ///< degrees: reflection axis [0,180); rotation (0,180]; scaling (−180,180]
  double offset_ = 0.0;  ///< reflection: signed distance of the axis from the reference point
  Point center_;         ///< rotation / scaling centre
  Point vector_;         ///< translation
  double log_scale_ = 0.0;
};

/// Fixed point of x ↦ L·x + t (L − I invertible).
Point fixed_point(const Affine& t);
Affine rotation_about(Point c, double angle_rad, double scale = 1.0);
Affine reflection_across(double angle_deg, double offset, Point ref);
/// Parameters of a transform of the given type. `ref`: reference point (scene centre).
Params params_of(SymmetryType type, const Affine& t, Point ref);
Affine transform_of(const Params& p, Point ref);

/// A verified candidate.
struct Candidate {
  Params params_;
  Affine transform_;
  std::vector<std::uint32_t> a_, b_;  ///< corresponding samples
  double length_ = 0.0;               ///< arc length of patch a
  double score_ = 0.0;
  std::vector<std::uint32_t> seeds_;
  int order_ = 0;
  bool intrinsic_ = false;  ///< from intrinsic_groups: no displacement test (score())
};

class Detector {
 public:
  Detector(const Scene& scene, const Samples& samples, const std::vector<Match>& matches,
           const SymmetryOptions& options, int threads,
           const std::vector<std::pair<std::size_t, std::size_t>>& outlines)
      : scene_(scene), s_(samples), matches_(matches), o_(options), index_(samples), threads_(threads) {
    size_ = samples.scale_.scene_size_ > 0 ? samples.scale_.scene_size_ : 1.0;
    eps_ = o_.distance_tolerance_ * size_;
    tight_ = std::min(eps_, o_.verify_tolerance_ * size_);
    ref_ = scene.bbox_ ? scene.bbox_->midpoint() : Point(0, 0);
    group_shapes(outlines);
    shape_length_.assign(scene.curves_.size(), 0.0);
    for (const SampleRun& run : samples.runs_) shape_length_[shape_[run.curve_]] += run.length_;
  }

  std::vector<Symmetry> run();

 private:
  const Scene& scene_;
  const Samples& s_;
  const std::vector<Match>& matches_;
  const SymmetryOptions& o_;
  SampleIndex index_;
  int threads_ = 1;
  double size_ = 1.0, eps_ = 0.01, tight_ = 0.001;
  Point ref_;
  std::vector<std::size_t> shape_;    ///< per scene curve: its shape (a representative curve)
  std::vector<double> shape_length_;  ///< sampled arc length per shape (indexed by representative)

  /// Shapes: the subpaths of one node whose bounding boxes overlap (transitively, boxes grown by
  /// d_ε). A leaf's outline and vein are one shape; instances written as subpaths of one path
  /// lie apart and are separate shapes. Sweep over boxes sorted by x per node (near-linear).
  /// Motifs, for patch growing: the shapes joined by `outlines`, the pieces of an outline drawn
  /// across gaps (§5, §6) in whatever nodes they were written. A patch that reaches one piece
  /// tries them all; scores still count each piece as its shape (a bridge between two curves
  /// that only touch end to end does not make them one shape).
  void group_shapes(const std::vector<std::pair<std::size_t, std::size_t>>& outlines);
  std::vector<long> curve_run_;                         ///< per scene curve: its sample run or −1
  std::vector<std::size_t> motif_;                      ///< per scene curve: its motif (a representative)
  std::vector<std::vector<std::size_t>> motif_curves_;  ///< per motif representative: its curves
  /// Generation marks for "visited" while growing patches, one set per task.
  struct Marks {
    explicit Marks(std::size_t n) : mark_(n, 0) {}
    std::vector<std::uint32_t> mark_;
    std::uint32_t generation_ = 0;
  };

  /// Points of one transformation space (in bandwidth units) with seam twins; mean-shift: the
  /// modes, to be verified.
  std::vector<Candidate> cluster(SymmetryType type) const;

  /// True when the canonical parameters of type `type` describe the inverse of `t` (rotations
  /// by −θ, translations by −v, shrinking scalings): the match then runs from j to i. A half
  /// turn (within the angle bandwidth of ±180°) is its own inverse, as a reflection is: the sign
  /// of its angle is rounding, and reading it would fold the matches of A onto B and of B onto
  /// A into one direction (a pair of copies turned by 180° then looks like one motif mapped onto
  /// another, one_pair).
  bool inverted(SymmetryType type, const Affine& t) const;

  /// A mode whose matches all carry shapes onto other shapes that it does not carry on in turn
  /// (in the direction of the canonical map: no chain, no swap) maps one motif onto another: not
  /// reported (SymmetryOptions::pair_symmetries_, name_symmetries), so not verified either. Shapes stand in for elements here, which are not known yet: a
  /// motif drawn as several shapes gives several pairs and is verified, and the naming stage
  /// (name_symmetries) decides. A pair whose matches are fewer than a tenth of the mode's (and
  /// than min_cluster_size_) is noise, not a second pair.
  bool one_pair(const std::vector<std::size_t>& members, const std::vector<std::size_t>& owner,
                const std::vector<char>& flipped) const;

  bool trivial(const Params& p) const;

  /// Grow patches from the seeds under T (Mitra et al. 2006): walk along each seed's run in both
  /// directions while samples map onto samples; stop after two misses in a row. False when the
  /// deadline passed first (looked at every kDeadlineSeeds seeds: one mode of a million repeated
  /// leaves has a million seeds); the patches are then partial and the mode is dropped.
  bool grow(const Affine& t, double tolerance, const std::vector<std::uint32_t>& seeds,
            std::vector<std::uint32_t>& a, std::vector<std::uint32_t>& b, std::vector<Point>& foot,
            Marks& marks) const;

  /// Refit T of the candidate's type to the patch correspondences (sample a_k ↦ foot point on
  /// the curve through sample b_k). Point-to-plane (Chen & Medioni): the mapped samples may slide
  /// along the curves, so one Gauss–Newton step removes the error that point-to-point fits to
  /// closest points only shrink slowly (a turn along a motif's long side). A small share of the
  /// point-to-point error keeps the step defined on straight patches. T is composed with a small
  /// similarity Δ about the centroid of the mapped samples: x ↦ x + α·⊥(x − c) + β·(x − c) + δ
  /// (β only for scalings, α not for translations); reflections are then made pure again.
  Affine refit(SymmetryType type, const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
               const std::vector<Point>& foot, const Affine& current) const;

  /// Verify a mode: grow, refit, regrow; fill patches, score and final parameters. The first
  /// growth uses `start` (0: d_ε), the tolerance the mode is known to hold within; each next one
  /// a third of it, down to the tight tolerance; a mode that holds within the tight tolerance
  /// (`start` ≤ it) is not refitted, and its patches are grown once.
  /// Could the candidate's patches, once grown tighter, still reach the score? (score() on them,
  /// against a share of min_score_.)
  bool could_score(Candidate& c) const;
  bool verify(Candidate& c, Marks& marks, double start = 0.0) const;
  /// Figures of high order (intrinsic.cpp): per closed shape, and for the whole art, the largest
  /// n ≥ 3 whose rotation by 360/n about the centroid maps the figure onto itself,
  /// verified, with order_ set, and a mirror through its centre when one holds. Their modes
  /// need no verification of their own (run()).
  std::vector<Candidate> intrinsic_groups(Marks& marks) const;
  /// Does `t` map every one of `probes` onto the art within `tolerance`?
  bool maps_all(const Affine& t, const std::vector<std::uint32_t>& probes, double tolerance) const;

  /// Score (§4.3 verification): how completely the patches cover the shapes they touch (see
  /// group_shapes), the mean of both sides' covered fractions of arc length (side b measured
  /// through the map, so a scaled copy counts its full length). Per shape, not per node:
  /// instances written as subpaths of one path still count in full, while a single stroke of a
  /// motif that happens to be symmetric does not make the motif symmetric. A shape touched on
  /// less than min_shape_share_ of its length is a crossing the image passes (a scaled copy
  /// drawn over the original), not a part of the patch: it counts on neither side.
  bool score(Candidate& c) const;

  std::size_t curve_of(std::uint32_t i) const { return s_.runs_[s_.run_[i]].curve_; }

  double strength(const Candidate& c) const { return c.length_ * c.score_; }

  /// Distance between two parameter sets of one type, in "tolerances" (≤ 1: same symmetry).
  double difference(const Params& p, const Params& q) const;

  /// difference(p, q) ≤ 1, with the square roots left out where a squared distance decides:
  /// deduplicate compares every pair of a space's candidates, and on the wreath the hypot calls
  /// of difference() were most of its serial tail. The shortcuts only answer "no" where
  /// difference() is certainly above 1 (a margin of 10⁻⁹ covers hypot's rounding), so the
  /// answers are difference()'s.
  bool same_symmetry(const Params& p, const Params& q) const;

  /// Keep the strongest of candidates that describe the same symmetry; merge their patches.
  std::vector<Candidate> deduplicate(std::vector<Candidate> in) const;

  /// Across types: a candidate whose map agrees with a stronger one's on its own patch (e.g. a
  /// rotation by 3° about a far centre that is really a translation) is the same finding.
  std::vector<Candidate> drop_equivalent(std::vector<Candidate> in) const;

  /// True when maps `t` and `u` send every point within `radius` of `centre` (which `t` maps to
  /// `centre_t`) further than `distance` apart: |(t − u)(x)| ≥ |(t − u)(centre)| − ‖t − u‖·radius,
  /// with the Frobenius norm of the linear parts' difference bounding its operator norm.
  static bool apart_on(const Affine& t, const Affine& u, Point centre, Point centre_t, double radius,
                       double distance);

  /// Fraction of the patch samples (weighted) that rotation `t` maps onto samples.
  double coverage(const Affine& t, const std::vector<std::uint32_t>& patch) const;

  static std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v);

  /// The smallest n with `angle` ≈ m·360/n, gcd(m, n) = 1, whose powers (rotations by k·360/n
  /// about `centre`) all map at least half of `patch` onto the art; 0 when there is none.
  int cyclic_order(Point centre, double angle, const std::vector<std::uint32_t>& whole_patch) const;
  /// Does the turn by `angle_deg` about `centre` map most of the patch (kRoundCoverage of at most
  /// 256 of its samples, evenly spread) onto the art? Asked of half a rotation's step, it tells
  /// a round patch, which every turn maps, from one of order n.
  bool round_about(Point centre, double angle_deg, const std::vector<std::uint32_t>& whole_patch) const;
  /// Every (size / about)-th entry of `v`: between about and 2·about of them, evenly spread.
  static std::vector<std::uint32_t> evenly(const std::vector<std::uint32_t>& v, std::size_t about) {
    std::vector<std::uint32_t> out;
    const std::size_t stride = std::max<std::size_t>(1, v.size() / about);
    for (std::size_t k = 0; k < v.size(); k += stride) out.push_back(v[k]);
    return out;
  }
  static constexpr double kRoundCoverage = 0.9;

  /// Angle tolerance of order n: the option, but at most a tenth of the step 360/n, so that
  /// n and n + 1 stay apart for any order (the verification of every power decides between them).
  double order_tolerance(int n) const { return std::min(o_.order_tolerance_deg_, 36.0 / n); }

  /// Rotations about one centre: the smallest angle generates the others; when some power of it
  /// closes the circle (m·360/n) and every power maps the patches onto the art, report order n.
  std::vector<Candidate> merge_rotations(std::vector<Candidate> in) const;

  /// Translations that are multiples k·v of a shorter verified one are its powers: keep v.
  std::vector<Candidate> merge_translations(std::vector<Candidate> in) const;

  Symmetry to_symmetry(const Candidate& c) const;
};

}  // namespace vecsym::symmetry_detail
