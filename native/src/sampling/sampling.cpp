/// Scene ─► Samples (paper §4.1–4.2): equal arc-length samples with normals, the curvature
/// signature of Eq. 1, arc-length weights and line/corner flags.
#include "vecsym/sampling.h"

#include "curve_derivatives.h"
#include "memory_budget.h"
#include "parallel.h"

#include "vecsym/curve_length.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <2geom/bezier-curve.h>
#include <2geom/curve.h>
#include <2geom/transforms.h>

namespace vecsym {
namespace {

/// 5-point Gauss–Legendre nodes and weights on [0, 1].
constexpr std::array<double, 5> kGaussNodes = {0.04691007703066800, 0.23076534494715845, 0.5,
                                               0.76923465505284155, 0.95308992296933200};
constexpr std::array<double, 5> kGaussWeights = {0.11846344252809454, 0.23931433524968324,
                                                 0.28444444444444444, 0.23931433524968324,
                                                 0.11846344252809454};

double speed(const Geom::Curve& curve, double t) {
  Point d[2];
  derivatives_at(curve, t, 1, d);
  return Geom::L2(d[1]);
}

/// ∫_a^b |B'(t)| dt by Gauss–Legendre.
double integrate_speed(const Geom::Curve& curve, double a, double b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < kGaussNodes.size(); ++k)
    sum += kGaussWeights[k] * speed(curve, a + (b - a) * kGaussNodes[k]);
  return sum * (b - a);
}

/// Arc length ↔ time for one segment: cumulative length at `divisions` equal time steps.
struct SegmentTable {
  const Geom::Curve* curve_ = nullptr;
  double start_ = 0.0;             ///< arc length of the path at the segment start
  std::vector<double> cumulative_; ///< cumulative_[k] = length over t ∈ [0, k/m]
  bool straight_ = false;          ///< a line segment: time is proportional to arc length
  double length() const { return cumulative_.back(); }

  /// Time t at arc length s ∈ [0, length()] from the segment start.
  double time_at(double s) const {
    const std::size_t m = cumulative_.size() - 1;
    s = std::clamp(s, 0.0, length());
    if (straight_) return length() > 0 ? s / length() : 0.0;
    std::size_t k = std::upper_bound(cumulative_.begin(), cumulative_.end(), s) -
                    cumulative_.begin();
    k = std::clamp<std::size_t>(k, 1, m) - 1;
    const double t0 = double(k) / double(m), t1 = double(k + 1) / double(m);
    const double span = cumulative_[k + 1] - cumulative_[k];
    double t = span > 0 ? t0 + (t1 - t0) * (s - cumulative_[k]) / span : t0;
    for (int it = 0; it < 3; ++it) {  // Newton on ∫_{t0}^{t} |B'| = s − cumulative_[k]
      const double v = speed(*curve_, t);
      if (v <= 0) break;
      const double f = integrate_speed(*curve_, t0, t) - (s - cumulative_[k]);
      t = std::clamp(t - f / v, t0, t1);
    }
    return t;
  }
};

SegmentTable make_table(const Geom::Curve& curve, double start, double spacing) {
  SegmentTable table;
  table.curve_ = &curve;
  table.start_ = start;
  if (dynamic_cast<const Geom::LineSegment*>(&curve)) {  // exact, and the common case of straight-line art
    table.straight_ = true;
    table.cumulative_ = {0.0, Geom::L2(curve.finalPoint() - curve.initialPoint())};
    return table;
  }
  const double rough = curve_length(curve, spacing * 0.01);
  const std::size_t m =
      std::clamp<std::size_t>(std::size_t(std::ceil(4.0 * rough / spacing)), 8, 1u << 16);
  table.cumulative_.assign(m + 1, 0.0);
  for (std::size_t k = 0; k < m; ++k)
    table.cumulative_[k + 1] =
        table.cumulative_[k] + integrate_speed(curve, double(k) / m, double(k + 1) / m);
  return table;
}

/// Position, unit tangent, curvature and dκ/ds of a curve at time t (Eq. 1 and its derivative).
struct LocalFrame {
  Point point_, tangent_;
  double curvature_ = 0.0, slope_ = 0.0;
};

LocalFrame frame_at(const Geom::Curve& curve, double t) {
  Point d[kMaxDerivatives + 1];
  derivatives_at(curve, t, 3, d);
  double v = Geom::L2(d[1]);
  if (v < 1e-12 * (1.0 + Geom::L2(d[2]))) {  // degenerate handle: look just inside the segment
    const double tn = t < 0.5 ? std::min(t + 1e-4, 1.0) : std::max(t - 1e-4, 0.0);
    Point dn[kMaxDerivatives + 1];
    derivatives_at(curve, tn, 3, dn);
    d[1] = dn[1];
    d[2] = dn[2];
    d[3] = dn[3];
    v = Geom::L2(d[1]);
  }
  LocalFrame f;
  f.point_ = d[0];
  if (v <= 0) return f;
  f.tangent_ = d[1] / v;
  const double cross = d[1][Geom::X] * d[2][Geom::Y] - d[1][Geom::Y] * d[2][Geom::X];  // Eq. 1
  f.curvature_ = cross / (v * v * v);
  const double dcross = d[1][Geom::X] * d[3][Geom::Y] - d[1][Geom::Y] * d[3][Geom::X];
  const double dv = Geom::dot(d[1], d[2]) / v;
  f.slope_ = (dcross / (v * v * v) - 3.0 * cross * dv / (v * v * v * v)) / v;
  return f;
}

double signed_angle(Point a, Point b) {
  return std::atan2(a[Geom::X] * b[Geom::Y] - a[Geom::Y] * b[Geom::X], Geom::dot(a, b));
}

/// A breakpoint of the sampling: arc position, turn (0: not a corner), segment starting there.
struct Break {
  double s_ = 0.0;
  double turn_ = 0.0;
  long segment_ = -1;
};

/// A point along the path given by arc length: segment index and time.
struct PathPosition {
  std::size_t segment_ = 0;
  double t_ = 0.0;
};

class PathSampler {
 public:
  PathSampler(const Geom::Path& path, bool closed, double spacing) : spacing_(spacing) {
    closed_ = closed || path.closed();
    const std::size_t count = closed_ ? path.size_closed() : path.size_open();
    double start = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const Geom::Curve& curve = path[k];
      if (curve.isDegenerate()) continue;
      SegmentTable table = make_table(curve, start, spacing);
      if (table.length() <= 1e-12 * spacing) continue;
      start += table.length();
      tables_.push_back(std::move(table));
    }
    length_ = start;
  }

  double length() const { return length_; }
  bool closed() const { return closed_; }
  bool empty() const { return tables_.empty() || length_ <= 0; }

  PathPosition position(double s) const {
    if (closed_) {
      s = std::fmod(s, length_);
      if (s < 0) s += length_;
    }
    std::size_t k = std::upper_bound(tables_.begin(), tables_.end(), s,
                                     [](double v, const SegmentTable& t) { return v < t.start_; }) -
                    tables_.begin();
    k = k == 0 ? 0 : k - 1;
    return {k, tables_[k].time_at(s - tables_[k].start_)};
  }

  /// Segment joins whose tangent turns by more than `min_turn`: arc position, turn, index of the
  /// segment that starts there.
  std::vector<Break> corners(double min_turn) const {
    std::vector<Break> out;
    const std::size_t n = tables_.size();
    const std::size_t joins = closed_ ? n : (n == 0 ? 0 : n - 1);
    for (std::size_t k = 0; k < joins; ++k) {
      const std::size_t next = (k + 1) % n;
      const Point in = tables_[k].curve_->unitTangentAt(1.0);
      const Point out_t = tables_[next].curve_->unitTangentAt(0.0);
      const double turn = signed_angle(in, out_t);
      if (std::abs(turn) > min_turn)
        out.push_back({next == 0 ? 0.0 : tables_[next].start_, turn, long(next)});
    }
    std::sort(out.begin(), out.end(), [](const Break& a, const Break& b) { return a.s_ < b.s_; });
    return out;
  }

  /// Arc position of the largest |curvature| (canonical start of a smooth closed subpath).
  double max_curvature_position() const {
    double best = -1.0, best_s = 0.0;
    for (const SegmentTable& table : tables_) {
      const std::size_t m = table.cumulative_.size() - 1;
      for (std::size_t k = 0; k < m; ++k) {
        const double t = double(k) / double(m);
        const double kappa = std::abs(frame_at(*table.curve_, t).curvature_);
        // Relative margin: near-ties resolve to the first occurrence, not to rounding noise.
        if (kappa > best * (1.0 + 1e-9) + 1e-300) {
          best = kappa;
          best_s = table.start_ + table.cumulative_[k];
        }
      }
    }
    return best_s;
  }

  LocalFrame frame(const PathPosition& pos) const {
    return frame_at(*tables_[pos.segment_].curve_, pos.t_);
  }

  /// One-sided frames at the corner where segment `segment` starts.
  std::pair<LocalFrame, LocalFrame> corner_frames(std::size_t segment) const {
    const std::size_t prev = segment == 0 ? tables_.size() - 1 : segment - 1;
    LocalFrame in = frame_at(*tables_[prev].curve_, 1.0);
    LocalFrame out = frame_at(*tables_[segment].curve_, 0.0);
    in.tangent_ = tables_[prev].curve_->unitTangentAt(1.0);
    out.tangent_ = tables_[segment].curve_->unitTangentAt(0.0);
    out.point_ = tables_[segment].curve_->initialPoint();
    return {in, out};
  }

 private:
  double spacing_;
  bool closed_ = false;
  double length_ = 0.0;
  std::vector<SegmentTable> tables_;
};

void push_sample(Samples& out, const LocalFrame& f, Point normal, double arclen, double weight,
                 double turn, std::uint8_t flags, std::uint32_t run) {
  out.x_.push_back(f.point_[Geom::X]);
  out.y_.push_back(f.point_[Geom::Y]);
  out.nx_.push_back(normal[Geom::X]);
  out.ny_.push_back(normal[Geom::Y]);
  out.curvature_.push_back(f.curvature_);
  out.curvature_slope_.push_back(f.slope_);
  out.weight_.push_back(weight);
  out.arclen_.push_back(arclen);
  out.turn_.push_back(turn);
  // Tangent = −rot90(normal) (normal is left of the tangent). Corner samples carry the bisector
  // normal; their one-sided tangents are the bisector turned by ∓turn/2 (incoming / outgoing).
  const Point tangent = -Geom::rot90(normal);
  const Point in = (flags & kCornerFlag) ? tangent * Geom::Rotate(-0.5 * turn) : tangent;
  const Point outgoing = (flags & kCornerFlag) ? tangent * Geom::Rotate(0.5 * turn) : tangent;
  out.in_x_.push_back(in[Geom::X]);
  out.in_y_.push_back(in[Geom::Y]);
  out.out_x_.push_back(outgoing[Geom::X]);
  out.out_y_.push_back(outgoing[Geom::Y]);
  out.flags_.push_back(flags);
  out.run_.push_back(run);
}

/// Sample one subpath as one run (see sample()).
void sample_path(const Geom::Path& path, bool closed_flag, std::size_t curve_index, double spacing,
                 const SampleOptions& options, double scene_size, Samples& out) {
  if (!(spacing > 0) || !std::isfinite(spacing)) return;
  PathSampler sampler(path, closed_flag, spacing);
  if (sampler.empty()) return;
  const double length = sampler.length();
  const bool closed = sampler.closed();
  const double line_kappa = options.line_curvature_ / (scene_size > 0 ? scene_size : 1.0);
  const auto corners = sampler.corners(options.corner_angle_ * kDegree);

  // Breakpoints (arc positions): corners, plus the ends of an open subpath or the canonical
  // start of a smooth closed one. Pieces between breakpoints are sampled evenly.
  std::vector<Break> breaks;
  if (!closed) breaks.push_back({0.0, 0.0, -1});
  for (const Break& c : corners)
    if (closed || (c.s_ > 0 && c.s_ < length)) breaks.push_back(c);
  if (closed && breaks.empty()) breaks.push_back({sampler.max_curvature_position(), 0.0, -1});
  if (!closed) breaks.push_back({length, 0.0, -1});

  SampleRun run;
  run.begin_ = out.size();
  run.curve_ = curve_index;
  run.closed_ = closed;
  run.length_ = length;
  const auto run_index = static_cast<std::uint32_t>(out.runs_.size());

  // Arc positions of all samples (relative to the first breakpoint) and which are corners.
  struct Planned {
    double s_;       // arc position on the path
    double along_;   // arc length from the run's first sample
    int corner_;     // index into breaks, or -1
  };
  std::vector<Planned> planned;
  const std::size_t pieces = closed ? breaks.size() : breaks.size() - 1;
  double along = 0.0;
  for (std::size_t p = 0; p < pieces; ++p) {
    const double a = breaks[p].s_;
    double b = closed ? breaks[(p + 1) % breaks.size()].s_ : breaks[p + 1].s_;
    if (closed && b <= a) b += length;
    const double piece = b - a;
    if (piece <= 0) continue;
    const auto n = std::max<long>(1, std::lround(piece / spacing));
    for (long k = 0; k < n; ++k)
      planned.push_back({a + piece * double(k) / double(n), along + piece * double(k) / double(n),
                         k == 0 ? int(p) : -1});
    along += piece;
  }
  if (!closed) planned.push_back({length, length, int(breaks.size()) - 1});

  for (std::size_t k = 0; k < planned.size(); ++k) {
    const Planned& pl = planned[k];
    double prev_gap = k > 0 ? pl.along_ - planned[k - 1].along_ : (closed ? length - planned.back().along_ : 0.0);
    double next_gap = k + 1 < planned.size() ? planned[k + 1].along_ - pl.along_
                                             : (closed ? length - pl.along_ : 0.0);
    const double weight = 0.5 * (prev_gap + next_gap);
    const bool is_corner = pl.corner_ >= 0 && breaks[pl.corner_].segment_ >= 0;
    std::uint8_t flags = 0;
    LocalFrame f;
    Point normal;
    double turn = 0.0;
    if (is_corner) {
      auto [in, outf] = sampler.corner_frames(std::size_t(breaks[pl.corner_].segment_));
      turn = breaks[pl.corner_].turn_;
      Point mean_tangent = in.tangent_ + outf.tangent_;
      if (Geom::L2(mean_tangent) < 1e-9) mean_tangent = outf.tangent_;  // cusp: turns back
      mean_tangent = mean_tangent / Geom::L2(mean_tangent);
      f = outf;
      f.curvature_ = 0.5 * (in.curvature_ + outf.curvature_);
      f.slope_ = 0.0;
      normal = Geom::rot90(mean_tangent);
      flags |= kCornerFlag;
    } else {
      f = sampler.frame(sampler.position(pl.s_));
      normal = Geom::rot90(f.tangent_);
    }
    if (std::abs(f.curvature_) < line_kappa) flags |= kLineFlag;
    if (!std::isfinite(f.point_[Geom::X]) || !std::isfinite(f.point_[Geom::Y]) ||
        !std::isfinite(f.curvature_))
      continue;
    if (!std::isfinite(f.slope_)) f.slope_ = 0.0;
    push_sample(out, f, normal, pl.along_, weight, turn, flags, run_index);
  }
  run.end_ = out.size();
  if (run.end_ > run.begin_) out.runs_.push_back(run);
}

}  // namespace

bool Samples::point_along(std::size_t i, double offset, Point& out) const {
  return Along(*this, i).at(offset, out);
}

Samples::Along::Along(const Samples& samples, std::size_t i, std::size_t from) : s_(&samples) {
  const SampleRun& run = samples.runs_[samples.run_[i]];
  begin_ = run.begin_;
  end_ = run.end_;
  closed_ = run.closed_;
  length_ = run.length_;
  last_ = samples.arclen_[run.end_ - 1];
  origin_ = samples.arclen_[i];
  slack_ = std::max(1e-9 * length_, kOpenEndSlack * samples.spacing_);
  cursor_ = from;
  s0_ = 1.0;
  s1_ = 0.0;
  h_ = 0.0;
  cusp_ = false;
}

double Samples::Along::wrapped(double target) const {
  target = std::fmod(target, length_);
  if (target < 0) target += length_;
  return target;
}

bool Samples::Along::locate(double target, Point& out) {
  const std::vector<double>& arclen = s_->arclen_;
  // Samples a, b around the target (b wraps to the run start on closed runs): the upper bound of
  // the target in the run, galloping outwards from the cursor first since offsets are mostly a
  // few spacings (a binary search over the whole run was a hot spot of matching, §4.3).
  const long begin = static_cast<long>(begin_), end = static_cast<long>(end_);
  const long from = std::clamp(static_cast<long>(cursor_), begin, end - 1);
  long lo, hi;  // the bound lies in [lo, hi]
  if (arclen[std::size_t(from)] <= target) {
    lo = hi = from + 1;
    for (long step = 1; hi < end && arclen[std::size_t(hi)] <= target;) {
      lo = hi + 1;
      step *= 2;
      hi = std::min(end, from + step);
    }
  } else {
    hi = from;
    lo = from - 1;
    for (long step = 1; lo >= begin && arclen[std::size_t(lo)] > target;) {
      hi = lo;
      step *= 2;
      lo = from - step;
      if (lo < begin && hi > begin) lo = begin;
    }
    lo = std::max(lo + 1, begin);
  }
  std::size_t b = static_cast<std::size_t>(
      std::upper_bound(arclen.begin() + lo, arclen.begin() + hi, target) - arclen.begin());
  cursor_ = b;
  if (b == begin_) {
    out = s_->point(begin_);
    return true;
  }
  const std::size_t a = b - 1;
  const double s0 = arclen[a];
  double s1;
  if (b == end_) {
    if (!closed_) {
      out = s_->point(a);
      return true;
    }
    b = begin_;
    s1 = length_;
  } else {
    s1 = arclen[b];
  }
  const double h = s1 - s0;
  if (h <= 0) {
    out = s_->point(a);
    return true;
  }
  // Every target in [s0, s1) has this upper bound again: the piece is kept for the next query.
  // The piece after a corner starts with its outgoing and the piece before one ends with its
  // incoming tangent (tangent_out, tangent_in). Cusps (turning back) have no usable bisector:
  // interpolate linearly there.
  constexpr double kCusp = 170.0 * kDegree;
  s0_ = s0;
  s1_ = s1;
  h_ = h;
  cusp_ = ((s_->flags_[a] & kCornerFlag) && std::abs(s_->turn_[a]) > kCusp) ||
          ((s_->flags_[b] & kCornerFlag) && std::abs(s_->turn_[b]) > kCusp);
  pa_ = s_->point(a);
  pb_ = s_->point(b);
  t0_ = s_->tangent_out(a) * h;
  t1_ = s_->tangent_in(b) * h;
  evaluate(target, out);
  return true;
}

double curvature_at(const Geom::Curve& curve, double t) { return frame_at(curve, t).curvature_; }

void sample_curve(const Geom::Path& path, std::size_t curve_index, double spacing,
                  const SampleOptions& options, Samples& out) {
  double size = out.scale_.scene_size_;
  if (!(size > 0)) {
    Geom::OptRect box = path.boundsFast();
    size = box ? Geom::L2(box->dimensions()) : 1.0;
  }
  sample_path(path, path.closed(), curve_index, spacing, options, size, out);
}

namespace {

/// Appends run `r` of `from` to `out` as a run of scene curve `curve`.
void copy_run(const Samples& from, std::size_t r, std::size_t curve, Samples& out) {
  SampleRun run = from.runs_[r];
  const auto at = static_cast<std::uint32_t>(out.runs_.size());
  auto extend = [&](auto& to, const auto& source) {
    to.insert(to.end(), source.begin() + long(run.begin_), source.begin() + long(run.end_));
  };
  const std::size_t offset = out.size();
  extend(out.x_, from.x_);
  extend(out.y_, from.y_);
  extend(out.nx_, from.nx_);
  extend(out.ny_, from.ny_);
  extend(out.curvature_, from.curvature_);
  extend(out.curvature_slope_, from.curvature_slope_);
  extend(out.weight_, from.weight_);
  extend(out.arclen_, from.arclen_);
  extend(out.turn_, from.turn_);
  extend(out.in_x_, from.in_x_);
  extend(out.in_y_, from.in_y_);
  extend(out.out_x_, from.out_x_);
  extend(out.out_y_, from.out_y_);
  extend(out.flags_, from.flags_);
  out.run_.insert(out.run_.end(), run.size(), at);
  run.end_ = offset + run.size();
  run.begin_ = offset;
  run.curve_ = curve;
  out.runs_.push_back(run);
}

/// Appends `part` (the samples of some curves, indexed from 0, every sample in a run) to `out`.
void append(Samples& out, const Samples& part) {
  for (std::size_t r = 0; r < part.runs_.size(); ++r) copy_run(part, r, part.runs_[r].curve_, out);
}

}  // namespace

Samples sample(const Scene& scene, const SampleOptions& options, int threads) {
  return sample(scene, options, threads, EarlierSamples{});
}

Samples sample(const Scene& scene, const SampleOptions& options, int threads, const EarlierSamples& earlier) {
  Samples out;
  out.scale_.scene_size_ = scene.size_;
  if (!(scene.size_ > 0) || !std::isfinite(scene.size_)) return out;
  double spacing = options.spacing_ * scene.size_;
  // The curves are measured and sampled in chunks on the threads; lengths are summed and the
  // chunks appended in curve order, so the samples do not depend on the number of threads.
  const std::size_t n = scene.curves_.size();
  constexpr std::size_t kChunk = 32;
  std::vector<std::vector<double>> lengths(n);
  // Out of time: the chunks not yet begun are left out (a chunk is 32 curves).
  auto expired = [&options] { return options.deadline_.expired(); };
  parallel_for_chunks(n, kChunk, threads, [&](std::size_t, std::size_t begin, std::size_t end) {
    if (expired()) return;
    for (std::size_t k = begin; k < end; ++k) {
      const Geom::Path& path = scene.curves_[k].path_;
      for (std::size_t seg = 0; seg < path.size_closed(); ++seg) lengths[k].push_back(curve_length(path[seg], spacing));
    }
  });
  // Respect max_samples_: estimate total length and widen the spacing if needed.
  double total = 0.0;
  for (const std::vector<double>& curve : lengths)
    for (double length : curve) total += length;
  if (options.max_samples_ > 0 && total / spacing > double(options.max_samples_))
    spacing = total / double(options.max_samples_);
  // The memory budget likewise, and it is reported when it widened the spacing. Samples that do
  // not depend on the spacing (the corners and the ends of each piece between them) are counted
  // by the estimate's floor of two per curve; the rest of the share goes to the spacing.
  if (options.max_bytes_ > 0) {
    const double most = double(options.max_bytes_ / kBytesPerSample) - 2.0 * double(n);
    if (total / spacing > most) {
      out.unbudgeted_spacing_ = spacing;
      spacing = most > 1 ? total / most : std::max(spacing, total);
    }
  }
  if (expired()) return out;
  out.spacing_ = spacing;
  const bool reuse = earlier.samples_ && earlier.run_of_curve_.size() == n && earlier.samples_->spacing_ == spacing &&
                     earlier.samples_->scale_.scene_size_ == scene.size_;
  std::vector<Samples> parts(chunk_count(n, kChunk));
  parallel_for_chunks(n, kChunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
    if (expired()) return;
    for (std::size_t k = begin; k < end; ++k) {
      if (reuse && earlier.run_of_curve_[k] >= 0)
        copy_run(*earlier.samples_, std::size_t(earlier.run_of_curve_[k]), k, parts[c]);
      else
        sample_path(scene.curves_[k].path_, scene.curves_[k].closed_, k, spacing, options, scene.size_, parts[c]);
    }
  });
  for (const Samples& part : parts) append(out, part);
  return out;
}

}  // namespace vecsym
