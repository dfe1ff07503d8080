#pragma once
/// Scene ─► Samples: arc-length spaced points with normal, curvature signature, weight and
/// line/corner flags (paper §4.1–4.2). Stored as a structure of arrays.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "vecsym/deadline.h"
#include "vecsym/geometry.h"
#include "vecsym/scene.h"

namespace vecsym {

/// Sample flags (bit set).
enum SampleFlag : std::uint8_t {
  kLineFlag = 1,      ///< zero curvature (paper §4.2 LineFlag): no unique transform
  kCornerFlag = 2,    ///< tangent discontinuity at this sample (a segment join that turns)
};

/// A maximal run of consecutive samples along one continuous subpath (one SceneCurve).
struct SampleRun {
  std::size_t begin_ = 0;    ///< first sample index
  std::size_t end_ = 0;      ///< one past the last
  std::size_t curve_ = 0;    ///< index into Scene::curves_
  bool closed_ = false;      ///< samples wrap around (closed subpath)
  double length_ = 0.0;      ///< arc length of the subpath
  std::size_t size() const { return end_ - begin_; }
};

/// All samples of a scene, structure-of-arrays; index i is one sample in every array.
struct Samples {
  std::vector<double> x_, y_;        ///< position, root user space
  std::vector<double> nx_, ny_;      ///< unit normal from the parametric curve (left of the tangent)
  std::vector<double> curvature_;    ///< signed curvature, Eq. 1 (analytic, from derivatives)
  /// dκ/ds, analytic from third derivatives. |dκ/ds|/κ² is invariant under similarity and indexes
  /// scaling candidates (paper §4.3 "Scaling").
  std::vector<double> curvature_slope_;
  std::vector<double> weight_;       ///< arc length this sample stands for (Eq. 4's w_j)
  /// Arc length from the first sample of its run: the subpath start for open subpaths; for closed
  /// ones the run starts at a corner or, without corners, at the point of largest |curvature|,
  /// so that congruent shapes get congruent samples whichever node their path data starts at.
  std::vector<double> arclen_;
  std::vector<double> turn_;         ///< turning angle at a corner (radians, signed); 0 elsewhere
  /// One-sided unit tangents, before (in) and after (out) the sample: at a corner the bisector
  /// tangent turned by ∓turn/2, elsewhere both −rot90(normal). The Hermite pieces of
  /// point_along() start and end with them.
  std::vector<double> in_x_, in_y_, out_x_, out_y_;
  std::vector<std::uint8_t> flags_;  ///< SampleFlag bits
  std::vector<std::uint32_t> run_;   ///< index into runs_
  std::vector<SampleRun> runs_;
  double spacing_ = 0.0;             ///< d_s actually used, user units
  SceneScale scale_;                 ///< scene size the fractions refer to
  /// The spacing SampleOptions::max_bytes_ widened into spacing_ (user units); 0 when it did not.
  double unbudgeted_spacing_ = 0.0;

  std::size_t size() const { return x_.size(); }
  Point point(std::size_t i) const { return {x_[i], y_[i]}; }
  Point normal(std::size_t i) const { return {nx_[i], ny_[i]}; }
  Point tangent_in(std::size_t i) const { return {in_x_[i], in_y_[i]}; }
  Point tangent_out(std::size_t i) const { return {out_x_[i], out_y_[i]}; }
  /// Neighbour k steps along the run of sample i (wrapping on closed runs); -1 when off the end.
  /// Inline: every neighbourhood test and patch walk asks for it.
  long neighbour(std::size_t i, long k) const {
    const SampleRun& run = runs_[run_[i]];
    const long n = static_cast<long>(run.size());
    long pos = static_cast<long>(i - run.begin_) + k;
    if (run.closed_) {
      pos %= n;
      if (pos < 0) pos += n;
    } else if (pos < 0 || pos >= n) {
      return -1;
    }
    return static_cast<long>(run.begin_) + pos;
  }
  /// Position on the run of sample i at arc distance `offset` from it (negative: backwards),
  /// by cubic Hermite interpolation between samples (positions and tangents). Wraps on closed
  /// runs; false when it falls off an open run. Used to resample a curve at d_s·s (§4.3).
  bool point_along(std::size_t i, double offset, Point& out) const;

  /// point_along() for one sample i, query after query: the same arithmetic, so the same points,
  /// remembering the piece between two samples that the last query fell in. The queries of one
  /// foot-point search (SampleIndex::maps_onto) or of one neighbour's phases (matching, §4.3)
  /// mostly fall in the same piece again, and then cost a Hermite evaluation and nothing else.
  /// A query past an open run's end by at most this fraction of the spacing lands on the end
  /// (an error of a thousandth of d_s): copies of a stroke placed by rounded transforms differ
  /// in arc length by far less, and whether their neighbourhoods reach the ends of each other's
  /// runs (§4.3) must not depend on that rounding.
  static constexpr double kOpenEndSlack = 1e-3;

  class Along {
   public:
    /// Queries from sample i; the first piece is searched for from sample `from` of i's run.
    Along(const Samples& samples, std::size_t i, std::size_t from);
    Along(const Samples& samples, std::size_t i) : Along(samples, i, i) {}
    /// Uninitialised (so that arrays of them cost nothing): assign one of the above before use.
    Along() {}
    /// As point_along(i, offset, out).
    bool at(double offset, Point& out) {
      double target = origin_ + offset;
      if (closed_) {
        // fmod is exact, and the identity, inside (−length, length); one length above, the
        // subtraction is exact too (Sterbenz) and gives the same value without the call.
        if (target >= length_ && target < 2 * length_) {
          target -= length_;
        } else if (target < 0 && target > -length_) {  // fmod would return it unchanged
          target += length_;
        } else if (target < 0 || target >= length_) {
          target = wrapped(target);
        }
      } else if (target < -slack_ || target > last_ + slack_) {
        return false;
      } else {
        target = std::clamp(target, 0.0, last_);
      }
      if (!(target >= s0_ && target < s1_)) return locate(target, out);
      evaluate(target, out);
      return true;
    }

   private:
    double wrapped(double target) const;
    /// Finds the piece of `target` from cursor_, keeps it when it has a length, and evaluates.
    bool locate(double target, Point& out);
    /// The Hermite piece between samples a_ and b_ (linear at cusps, §4.3 resampling).
    void evaluate(double target, Point& out) const {
      const double u = (target - s0_) / h_;
      if (cusp_) {
        out = pa_ * (1 - u) + pb_ * u;
        return;
      }
      const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
      const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
      out = pa_ * h00 + t0_ * h10 + pb_ * h01 + t1_ * h11;
    }

    const Samples* s_;
    std::size_t begin_, end_, cursor_;
    bool closed_;
    double length_, last_, origin_;
    double slack_;  ///< past an open run's ends by at most this, a query lands on the end (kOpenEndSlack)
    // The piece [s0_, s1_): empty (s0_ > s1_) until one with a length is found.
    double s0_, s1_, h_;
    bool cusp_;
    Point pa_, pb_, t0_, t1_;  ///< ends, and end tangents scaled by the piece's arc length
  };
};

struct SampleOptions {
  /// d_s as a fraction of the scene size (paper §4.1: ~1/100).
  double spacing_ = 0.01;
  /// |curvature| · scene_size below this sets kLineFlag (dimensionless; default 1e-3).
  double line_curvature_ = 1e-3;
  /// Segment joins whose tangent turns by more than this (degrees, default 10) set kCornerFlag.
  double corner_angle_ = 10.0;
  /// Upper bound on the number of samples (default 4,000,000); spacing grows to respect it.
  std::size_t max_samples_ = 4'000'000;
  /// Sampling stops at the next chunk of curves once this has passed (default: no limit); the
  /// pipeline sets it from DetectOptions::time_limit_.
  Deadline deadline_;
  /// Most memory the samples may take, in bytes (default 0: no limit); the pipeline sets it from
  /// DetectOptions::max_memory_mb_. Like max_samples_, the spacing grows to stay below
  /// (Samples::unbudgeted_spacing_ then keeps the spacing it grew from).
  std::size_t max_bytes_ = 0;
};

/// Place samples at equal arc length along every curve of the scene (paper §4.1–4.2).
/// Each subpath is cut at its corners (tangent discontinuities) and every piece between corners
/// gets round(length / d_s) equal intervals, so corners always carry a sample (kCornerFlag,
/// turn_, normal along the bisector) and sample positions do not depend on how the curve is
/// split into segments. Curves are measured and sampled on up to `threads` threads; the
/// samples do not depend on it.
Samples sample(const Scene& scene, const SampleOptions& options = {}, int threads = 1);

/// The samples of an earlier sample() of curves that recur in the scene being sampled (the scene
/// with its gaps bridged keeps every curve no bridge touches, gaps.h): run_of_curve_[c] is the
/// run of *samples_ sampled from a curve equal to curve c (same path, same closure), or −1.
struct EarlierSamples {
  const Samples* samples_ = nullptr;
  std::vector<long> run_of_curve_;
};

/// sample(scene, options, threads), copying the runs of recurring curves from the earlier
/// samples instead of sampling them again when the spacing and scene size are theirs (a curve's
/// samples depend on nothing else): the result is exactly that of sample(scene, options, threads).
Samples sample(const Scene& scene, const SampleOptions& options, int threads, const EarlierSamples& earlier);

/// Samples of one curve at an explicit spacing (used when a scaled copy must be resampled at
/// d_s·s, paper §4.3 "Scaling"). Appends to `out` as one run for `curve_index`.
void sample_curve(const Geom::Path& path, std::size_t curve_index, double spacing,
                  const SampleOptions& options, Samples& out);

/// Curvature of a curve at time t from its derivatives (Eq. 1).
double curvature_at(const Geom::Curve& curve, double t);

}  // namespace vecsym
