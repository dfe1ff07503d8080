// The neighbourhood test of one pair and its refined transform (match_pairs.h).
#include "match_pairs.h"

#include <algorithm>
#include <cmath>

#include "match_classify.h"
#include "transform_fit.h"

namespace vecsym {

PairTest::PairTest(const Samples& samples, const MatchOptions& options, const std::vector<char>& corner,
                   const std::vector<double>& feature_angle, const std::vector<std::pair<double, double>>& edge)
    : s_(samples), o_(options), corner_(corner), feature_angle_(feature_angle), edge_(edge) {
  const double size = samples.scale_.scene_size_ > 0 ? samples.scale_.scene_size_ : 1.0;
  eps_ = o_.distance_tolerance_ * size;
  half_ = std::clamp(o_.neighbourhood_ / 2, 1, 31);
}

/// Straight-line art has no curvature ratio: a scaled corner is recognised by the ratio of the
/// edges on both sides (arc length to the previous and next corner), which must agree.
double PairTest::corner_scale(std::uint32_t i, std::uint32_t j) const {
  const double phi = feature_angle_[j] - feature_angle_[i];
  const Point ti = -Geom::rot90(s_.normal(i)), tj = -Geom::rot90(s_.normal(j));
  const bool forward = Geom::dot(ti * Geom::Rotate(phi), tj) >= 0;
  const double next_i = edge_[i].second, prev_i = edge_[i].first;
  const double next_j = forward ? edge_[j].second : edge_[j].first;
  const double prev_j = forward ? edge_[j].first : edge_[j].second;
  if (!(next_i > 0) || !(prev_i > 0) || !(next_j > 0) || !(prev_j > 0)) return 0.0;
  const double s1 = next_j / next_i, s2 = prev_j / prev_i;
  if (std::abs(s1 / s2 - 1) > o_.signature_tolerance_ * 0.5) return 0.0;
  const double scale = std::sqrt(s1 * s2);
  return scale > 1.0 + o_.rigid_scale_tolerance_ && scale <= o_.max_scale_ ? scale : 0.0;
}

void PairTest::try_corner_scaling(std::uint32_t i, std::uint32_t j, std::vector<Match>& out) const {
  if (const double scale = corner_scale(i, j); scale > 0) try_pair(i, j, scale, out);
}

void PairTest::try_pair(std::uint32_t i, std::uint32_t j, double scale, std::vector<Match>& out) const {
  std::array<Refined, 2> found;
  const int n = refined(i, j, scale, found);
  for (int k = 0; k < n; ++k)
    if (classify(found[std::size_t(k)].match_, found[std::size_t(k)].mirrored_, found[std::size_t(k)].scaled_, eps_, o_))
      out.push_back(found[std::size_t(k)].match_);
}

/// Rigid (or similarity with `scale`) and mirrored hypotheses aligning the feature directions.
int PairTest::refined(std::uint32_t i, std::uint32_t j, double scale, std::array<Refined, 2>& out,
                      bool identity) const {
  const double bi = feature_angle_[i], bj = feature_angle_[j];
  const Point ti = -Geom::rot90(s_.normal(i)), tj = -Geom::rot90(s_.normal(j));
  const bool rigid = scale == 1.0;
  int count = 0;
  for (int mirrored = 0; mirrored < 2; ++mirrored) {
    if (!mirrored && i == j && !identity) continue;
    if (mirrored && (!rigid || !o_.reflection_)) continue;
    if (!mirrored && rigid && !o_.rotation_ && !o_.translation_) continue;
    Hypothesis h;
    h.mirrored_ = mirrored;
    h.scale_ = scale;
    if (mirrored) {
      const double two_alpha = bi + bj;
      h.m_[0] = std::cos(two_alpha); h.m_[1] = std::sin(two_alpha);
      h.m_[2] = std::sin(two_alpha); h.m_[3] = -std::cos(two_alpha);
    } else {
      const double phi = bj - bi;
      h.m_[0] = scale * std::cos(phi); h.m_[1] = -scale * std::sin(phi);
      h.m_[2] = scale * std::sin(phi); h.m_[3] = scale * std::cos(phi);
    }
    const Point mt(h.m_[0] * ti[Geom::X] + h.m_[1] * ti[Geom::Y],
                   h.m_[2] * ti[Geom::X] + h.m_[3] * ti[Geom::Y]);
    h.direction_ = Geom::dot(mt, tj) >= 0 ? 1 : -1;
    if (!quick_test(i, j, h)) continue;
    Refined& r = out[std::size_t(count)];
    if (!refine(i, j, h, r.match_)) continue;
    r.mirrored_ = mirrored;
    r.scaled_ = !rigid;
    ++count;
  }
  return count;
}

Point PairTest::apply(const Hypothesis& h, std::size_t i, std::size_t j, Point x) const {
  const Point d = x - s_.point(i);
  return Point(h.m_[0] * d[Geom::X] + h.m_[1] * d[Geom::Y],
               h.m_[2] * d[Geom::X] + h.m_[3] * d[Geom::Y]) + s_.point(j);
}

/// Signed arc offsets from sample i to its neighbours i+k, k = −half..half (index k + half);
/// false when fewer than half_ neighbours exist on an open run.
bool PairTest::offsets(std::size_t i, std::array<double, 64>& off, std::array<long, 64>& idx) const {
  const SampleRun& run = s_.runs_[s_.run_[i]];
  int present = 0;
  for (int k = -half_; k <= half_; ++k) {
    const long nb = s_.neighbour(i, k);
    idx[std::size_t(k + half_)] = nb;
    if (nb >= 0 && k != 0) ++present;
  }
  // Accumulate gaps outward from i so that wrapping on small closed runs stays monotonic.
  off[std::size_t(half_)] = 0.0;
  for (int dir = -1; dir <= 1; dir += 2) {
    double acc = 0.0;
    long prev = static_cast<long>(i);
    for (int k = 1; k <= half_; ++k) {
      const long nb = idx[std::size_t(half_ + dir * k)];
      if (nb < 0) break;
      double gap = std::abs(s_.arclen_[nb] - s_.arclen_[prev]);
      if (run.closed_ && ((dir > 0 && nb == long(run.begin_)) || (dir < 0 && prev == long(run.begin_))))
        gap = run.length_ - s_.arclen_[dir > 0 ? prev : nb];
      acc += gap;
      off[std::size_t(half_ + dir * k)] = dir * acc;
      prev = nb;
    }
  }
  return present >= needed(i);
}

/// Neighbours the Eq. 2 test needs: N_nb/2, or all but one sample of a shorter open run (a
/// short stroke still matches; verification guards the result).
int PairTest::needed(std::size_t i) const {
  const SampleRun& run = s_.runs_[s_.run_[i]];
  if (run.closed_) return half_;
  return std::max(2, std::min(half_, int(run.size()) - 1));
}

/// Eq. 2 on the raw samples (rigid) or on q's curve resampled at d_s·s (scaling).
bool PairTest::quick_test(std::size_t i, std::size_t j, const Hypothesis& h) const {
  const double tol = eps_ * h.scale_;
  const double tol2 = tol * tol;  // squared distances: no square roots in the hottest test
  auto far = [tol2](Point a, Point b) {
    const double dx = a[Geom::X] - b[Geom::X], dy = a[Geom::Y] - b[Geom::Y];
    return dx * dx + dy * dy >= tol2;
  };
  int tested = 0;
  if (h.scale_ == 1.0) {
    for (int k = -half_; k <= half_; ++k) {
      if (k == 0) continue;
      const long a = s_.neighbour(i, k), b = s_.neighbour(j, h.direction_ * k);
      if (a < 0 || b < 0) continue;
      ++tested;
      if (far(apply(h, i, j, s_.point(a)), s_.point(b))) return false;
    }
    return tested >= needed(i);
  }
  std::array<double, 64> off{};
  std::array<long, 64> idx{};
  if (!offsets(i, off, idx)) return false;
  for (int k = -half_; k <= half_; ++k) {
    const long a = idx[std::size_t(k + half_)];
    if (k == 0 || a < 0) continue;
    Point q;
    if (!s_.point_along(j, h.direction_ * h.scale_ * off[std::size_t(k + half_)], q)) continue;
    ++tested;
    if (far(apply(h, i, j, s_.point(a)), q)) return false;
  }
  return tested >= needed(i);
}

/// Least-squares transform of the neighbourhood with the best sub-sample phase on q's curve:
/// samples of congruent curves are offset by up to d_s/2, which would otherwise tilt T. The
/// match is not classified yet (try_pair).
bool PairTest::refine(std::uint32_t i, std::uint32_t j, const Hypothesis& h, Match& m) const {
  std::array<double, 64> off{};
  std::array<long, 64> idx{};
  if (!offsets(i, off, idx)) return false;
  // Fixed buffers: refine runs for every pair that passes the quick test.
  std::array<Point, 64> from, f, to;
  std::array<double, 64> along;
  std::size_t count = 0;
  for (int k = -half_; k <= half_; ++k) {
    const long a = idx[std::size_t(k + half_)];
    if (a < 0) continue;
    from[count] = s_.point(a);
    along[count++] = h.direction_ * h.scale_ * off[std::size_t(k + half_)];
  }
  const bool with_scale = h.scale_ != 1.0;
  const double step = s_.spacing_ * h.scale_;
  std::array<Samples::Along, 64> along_j;  // per neighbour: its phases often share a piece
  for (std::size_t k = 0; k < count; ++k) along_j[k] = Samples::Along(s_, j);
  auto evaluate = [&](double phase, TransformFit& fit) {
    std::size_t used = 0;
    for (std::size_t k = 0; k < count; ++k) {
      Point q;
      if (!along_j[k].at(along[k] + phase, q)) continue;
      f[used] = from[k];
      to[used++] = q;
    }
    if (int(used) < needed(i) + 1) return false;
    fit = fit_similarity({f.data(), used}, {to.data(), used}, h.mirrored_, with_scale);
    return fit.ok_;
  };
  // The phase: the three at −½, 0 and ½ spacing, then the vertex of the parabola through their
  // squared errors (the targets move linearly with the phase, so the least-squares error is
  // close to quadratic in it), within ±¾. Where that parabola does not open upwards or a
  // phase fails, the quarter phases next to the best of the three are tried instead.
  constexpr std::array<double, 3> kCoarse = {-0.5, 0.0, 0.5};
  std::array<double, 3> sq;
  TransformFit best;
  bool found = false;
  auto consider = [&](const TransformFit& fit) {
    if (!found || fit.rms_ < best.rms_) best = fit;
    found = true;
  };
  int best_k = -1;
  for (int k = 0; k < 3; ++k) {
    TransformFit fit;
    sq[std::size_t(k)] = -1.0;
    if (!evaluate(kCoarse[std::size_t(k)] * step, fit)) continue;
    sq[std::size_t(k)] = fit.rms_ * fit.rms_;
    if (!found || fit.rms_ < best.rms_) best_k = k;
    consider(fit);
  }
  if (!found) return false;
  const double denom = sq[0] - 2 * sq[1] + sq[2];
  if (sq[0] >= 0 && sq[1] >= 0 && sq[2] >= 0 && denom > 0) {
    const double vertex = std::clamp(0.25 * (sq[0] - sq[2]) / denom, -0.75, 0.75);
    TransformFit fit;
    if (evaluate(vertex * step, fit)) consider(fit);
  } else {
    for (double phase : {kCoarse[std::size_t(best_k)] - 0.25, kCoarse[std::size_t(best_k)] + 0.25}) {
      TransformFit fit;
      if (evaluate(phase * step, fit)) consider(fit);
    }
  }
  if (best.max_error_ >= eps_ * h.scale_) return false;
  m.i_ = i;
  m.j_ = j;
  m.transform_ = best.transform_;
  m.scale_ = with_scale ? best.scale_ : 1.0;
  m.reversed_ = h.direction_ < 0;
  m.corner_ = corner_[i] != 0;
  return true;
}

}  // namespace vecsym
