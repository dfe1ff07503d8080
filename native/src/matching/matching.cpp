/// Samples ─► Matches (paper §4.3): signature index, curvature-driven random skipping, the
/// neighbourhood test of Eq. 2, and classification into the four transformation spaces.
#include "vecsym/matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "match_candidates.h"
#include "match_classify.h"
#include "parallel.h"
#include "transform_fit.h"

namespace vecsym {

const char* to_string(SymmetryType type) {
  switch (type) {
    case SymmetryType::kReflection: return "reflection";
    case SymmetryType::kRotation: return "rotation";
    case SymmetryType::kTranslation: return "translation";
    case SymmetryType::kScaling: return "scaling";
  }
  return "unknown";
}

namespace {

/// Uniform double in [0, 1) from 53 random bits (portable, unlike std distributions).
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }


/// A candidate transform from one pair before the neighbourhood test: x ↦ M·(x − p) + q.
struct Hypothesis {
  double m_[4];      ///< linear part, row-major (m00 m01 m10 m11)
  bool mirrored_ = false;
  double scale_ = 1.0;
  int direction_ = 1;  ///< +1: neighbour i+k ↔ j+k; −1: i+k ↔ j−k
};

class Matcher {
 public:
  /// Sources matched per task.
  static constexpr std::size_t kChunk = 256;
  /// Sources matched between two looks at the deadline.
  static constexpr std::size_t kDeadlineStride = 32;
  /// Under a match budget: chunks of sources matched first, spread evenly, to predict the count
  /// (only when there are at least kPilotMinChunks chunks; fewer cannot pass a budget by much).
  static constexpr std::size_t kPilotChunks = 16;
  static constexpr std::size_t kPilotMinChunks = 64;

  Matcher(const Samples& samples, const MatchOptions& options)
      : s_(samples), o_(options), size_(samples.scale_.scene_size_ > 0 ? samples.scale_.scene_size_ : 1.0) {
    eps_ = o_.distance_tolerance_ * size_;
    half_ = std::clamp(o_.neighbourhood_ / 2, 1, 31);
    candidates_ = std::max(1, o_.max_candidates_);
    pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
  }

  /// Classification, corner edges and the signature indices: what match_source() reads.
  void prepare() {
    classify_samples();
    measure_edges();
    build_indices();
  }

  /// The sources, in order (the random skipping is sequential): curvature-driven random
  /// skipping (§4.3) keeps a sample with probability ~ normalised curvature, never skipping
  /// more than max_skip_ in a row. Corners are rare and always kept.
  std::vector<std::uint32_t> sources() const {
    std::vector<std::uint32_t> out;
    std::mt19937_64 rng(o_.seed_);
    for (const SampleRun& run : s_.runs_) {
      int skipped = 0;
      // Short curves (fewer than 2·N_nb samples) have too few sources to spare: never skipped.
      const bool short_run = run.size() < std::size_t(2 * o_.neighbourhood_);
      for (std::size_t i = run.begin_; i < run.end_; ++i) {
        if (!usable_[i]) continue;
        const double r = uniform01(rng);
        if (!short_run && !corner_[i] && r > keep_probability(i) && skipped < o_.max_skip_) {
          ++skipped;
          continue;
        }
        skipped = 0;
        out.push_back(static_cast<std::uint32_t>(i));
      }
    }
    return out;
  }

  /// Takes the outcomes of the pairs `earlier` tested from it (EarlierMatch); `earlier` must be
  /// prepared and outlive run().
  void reuse(const Matcher& earlier, const std::vector<Match>& matches, const std::vector<long>& same) {
    for (std::size_t k = 1; k < matches.size(); ++k)
      if (matches[k].i_ < matches[k - 1].i_) return;  // not in source order: nothing to read
    earlier_ = &earlier;
    earlier_matches_ = &matches;
    same_ = &same;
    earlier_first_.assign(earlier.s_.size() + 1, 0);
    for (const Match& m : matches) ++earlier_first_[m.i_ + 1];
    for (std::size_t k = 1; k < earlier_first_.size(); ++k) earlier_first_[k] += earlier_first_[k - 1];
    earlier_source_.assign(earlier.s_.size(), 0);
    for (std::uint32_t i : earlier.sources()) earlier_source_[i] = 1;
  }

  std::vector<Match> run(int threads) {
    prepare();
    const std::vector<std::uint32_t> sources = this->sources();
    // Matched in chunks whose results are concatenated in order: the same matches on any
    // number of threads.
    const std::size_t chunks = chunk_count(sources.size(), kChunk);
    std::vector<std::vector<Match>> found(chunks);
    std::vector<char> done(chunks, 0), cut(chunks, 0);
    if (o_.max_matches_ > 0) plan_budget(sources, found, done, threads);
    // Under a budget no chunk keeps more than twice its even share, so that the matches stay
    // within twice the budget whatever the pilot missed.
    const std::size_t chunk_cap =
        o_.max_matches_ > 0 ? std::max<std::size_t>(1, 2 * o_.max_matches_ / std::max<std::size_t>(1, chunks))
                            : SIZE_MAX;
    parallel_for_chunks(sources.size(), kChunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      if (done[c]) return;
      // Room for every candidate of every source: growing by doubling copied each chunk's
      // matches several times into fresh pages (a tenth of matching); pages never written are
      // never touched, so the peak RSS does not grow.
      found[c].reserve((end - begin) * std::size_t(candidates_) * 2);
      for (std::size_t k = begin; k < end; ++k) {
        // Out of time: the sources not yet matched are left out (the pipeline names the stage).
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;
        match_source(sources[k], found[c]);
        if (found[c].size() >= chunk_cap) {
          found[c].resize(chunk_cap);
          cut[c] = 1;
          return;
        }
      }
    });
    if (o_.degraded_ && std::find(cut.begin(), cut.end(), 1) != cut.end()) o_.degraded_->cut_ = true;
    std::vector<Match> out;
    std::size_t total = 0;
    for (const auto& f : found) total += f.size();
    out.reserve(total);
    for (auto& f : found) {  // each chunk freed once copied: the matches are not held twice
      out.insert(out.end(), f.begin(), f.end());
      std::vector<Match>().swap(f);
    }
    return out;
  }

 private:
  /// Under MatchOptions::max_matches_: matches kPilotChunks chunks spread over the sources (marked
  /// done, their matches kept) and predicts the total from them. When the prediction passes the
  /// budget, candidates_ shrinks in proportion (matches of repeated shapes grow with the
  /// candidates examined), the pilot chunks are matched again with it, and the earlier pass is
  /// not read (its candidate lists were longer).
  void plan_budget(const std::vector<std::uint32_t>& sources, std::vector<std::vector<Match>>& found,
                   std::vector<char>& done, int threads) {
    const std::size_t chunks = found.size();
    if (chunks < kPilotMinChunks) return;
    const std::size_t stride = chunks / kPilotChunks;
    std::vector<std::size_t> pilot;
    for (std::size_t p = 0; p < kPilotChunks; ++p) pilot.push_back(stride / 2 + p * stride);
    parallel_for(pilot.size(), threads, [&](std::size_t p) {
      const std::size_t c = pilot[p];
      for (std::size_t k = c * kChunk; k < std::min(sources.size(), (c + 1) * kChunk); ++k)
        match_source(sources[k], found[c]);
    });
    std::size_t pilot_matches = 0, pilot_sources = 0;
    for (std::size_t c : pilot) {
      pilot_matches += found[c].size();
      pilot_sources += std::min(sources.size(), (c + 1) * kChunk) - c * kChunk;
    }
    const double predicted = double(pilot_matches) * double(sources.size()) / double(std::max<std::size_t>(1, pilot_sources));
    if (predicted <= double(o_.max_matches_)) {
      for (std::size_t c : pilot) done[c] = 1;
      return;
    }
    candidates_ = std::max(1, int(double(candidates_) * double(o_.max_matches_) / predicted));
    pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
    for (std::size_t c : pilot) std::vector<Match>().swap(found[c]);
    earlier_ = nullptr;
    if (o_.degraded_) o_.degraded_->candidates_ = candidates_;
  }

  const Samples& s_;
  const MatchOptions& o_;
  double size_;
  double eps_;
  int half_;
  int candidates_ = 1;  ///< max_candidates_, or fewer under a match budget (plan_budget)
  std::size_t pool_ = 1;  ///< rigid candidates ranked (candidate_pool_ · candidates_)
  std::vector<char> usable_, corner_;
  std::vector<Point> feature_;        ///< unit direction: curvature vector, or corner bisector
  std::vector<double> feature_angle_; ///< its angle, radians (atan2 once per sample, not per pair)
  std::vector<Keyed> by_curvature_;   ///< |κ|·size of usable curve samples
  std::vector<Keyed> by_turn_;        ///< |turn| of corners
  std::vector<Keyed> by_slope_;       ///< |dκ/ds|/κ², similarity invariant, for scaling
  double kappa_ref_ = 1.0;
  /// Corners: arc length to the previous and the next corner of the run (0 when there is none).
  std::vector<std::pair<double, double>> edge_;
  /// An earlier pass to read outcomes from (reuse()): its matcher and matches, the twin of each
  /// sample there (or −1), where each of its sources' matches begin, and which were sources.
  const Matcher* earlier_ = nullptr;
  const std::vector<Match>* earlier_matches_ = nullptr;
  const std::vector<long>* same_ = nullptr;
  std::vector<std::size_t> earlier_first_;
  std::vector<char> earlier_source_;

  /// The three candidate lists of a source (§4.3): by curvature for the rigid spaces, by the
  /// slope signature for scaling, by turning angle for a corner (rigid and scaled).
  enum List { kByCurvature, kBySlope, kByTurn, kLists };
  using Lists = std::array<std::vector<std::uint32_t>, kLists>;

  void measure_edges() {
    edge_.assign(s_.size(), {0.0, 0.0});
    for (const SampleRun& run : s_.runs_) {
      std::vector<std::size_t> corners;
      for (std::size_t i = run.begin_; i < run.end_; ++i)
        if (corner_[i]) corners.push_back(i);
      const std::size_t n = corners.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t c = corners[k];
        auto gap = [&](std::size_t from, std::size_t to) {  // arc length from → to, forward
          double d = s_.arclen_[to] - s_.arclen_[from];
          return d <= 0 ? d + run.length_ : d;
        };
        if (run.closed_) {
          edge_[c].first = gap(corners[(k + n - 1) % n], c);
          edge_[c].second = gap(c, corners[(k + 1) % n]);
        } else {
          if (k > 0) edge_[c].first = s_.arclen_[c] - s_.arclen_[corners[k - 1]];
          if (k + 1 < n) edge_[c].second = s_.arclen_[corners[k + 1]] - s_.arclen_[c];
        }
      }
    }
  }

  double keep_probability(std::size_t i) const {
    return std::min(1.0, std::abs(s_.curvature_[i]) * size_ / kappa_ref_);
  }

  /// Usable sources: corners, and curve samples that are neither straight nor on a circular arc
  /// spanning the whole neighbourhood (both leave the transform undetermined, §4.2).
  void classify_samples() {
    const std::size_t n = s_.size();
    usable_.assign(n, 0);
    corner_.assign(n, 0);
    feature_.assign(n, Point(0, 0));
    std::vector<double> kappas;
    for (std::size_t i = 0; i < n; ++i) {
      const Point normal = s_.normal(i);
      if (o_.corners_ && (s_.flags_[i] & kCornerFlag)) {
        corner_[i] = 1;
        usable_[i] = 1;
        feature_[i] = s_.turn_[i] > 0 ? normal : -normal;
        continue;
      }
      if (s_.flags_[i] & (kLineFlag | kCornerFlag)) continue;
      const double k = s_.curvature_[i];
      bool arc = true;
      for (int d = -half_; d <= half_ && arc; ++d) {
        const long nb = s_.neighbour(i, d);
        if (nb < 0) continue;
        if ((s_.flags_[nb] & kCornerFlag) || std::abs(s_.curvature_[nb] - k) > 0.01 * std::abs(k))
          arc = false;
      }
      if (arc) continue;
      usable_[i] = 1;
      feature_[i] = k > 0 ? normal : -normal;
      kappas.push_back(std::abs(k) * size_);
    }
    feature_angle_.resize(n);
    for (std::size_t i = 0; i < n; ++i) feature_angle_[i] = std::atan2(feature_[i][Geom::Y], feature_[i][Geom::X]);
    if (!kappas.empty()) {
      std::sort(kappas.begin(), kappas.end());
      kappa_ref_ = std::max(1e-9, kappas[std::min(kappas.size() - 1, kappas.size() * 9 / 10)]);
    }
  }

  void build_indices() {
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (!usable_[i]) continue;
      const auto idx = static_cast<std::uint32_t>(i);
      if (corner_[i]) {
        by_turn_.push_back({std::abs(s_.turn_[i]), idx});
      } else {
        const double k = s_.curvature_[i];
        by_curvature_.push_back({std::abs(k) * size_, idx});
        by_slope_.push_back({std::abs(s_.curvature_slope_[i]) / (k * k), idx});
      }
    }
    std::sort(by_curvature_.begin(), by_curvature_.end());
    std::sort(by_turn_.begin(), by_turn_.end());
    std::sort(by_slope_.begin(), by_slope_.end());
  }

  std::vector<std::uint32_t> candidates(const std::vector<Keyed>& index, double key, double lo, double hi) const {
    return nearest_keys(index, key, lo, hi, static_cast<std::size_t>(candidates_));
  }

  Lists candidate_lists(std::uint32_t i) const {
    Lists lists;
    const double eps_s = o_.signature_tolerance_;
    if (corner_[i]) {
      const double t = std::abs(s_.turn_[i]);
      const double tol = eps_s * t;
      lists[kByTurn] = candidates(by_turn_, t, t - tol, t + tol);
      return lists;
    }
    const double k = std::abs(s_.curvature_[i]) * size_;
    // Dimensionless: relative to the curvature itself, plus a floor of ε_s/scene_size.
    const double tol = eps_s * k + eps_s;
    // q_j is the larger copy: |κ_j| = |κ_i| / s; the slope signature is similarity invariant.
    const double sigma = slope_signature(s_, i);
    const double stol = 2 * eps_s * sigma + eps_s;
    if (o_.reflection_ || o_.rotation_ || o_.translation_)
      lists[kByCurvature] = best_by_slope(s_, size_, nearest_keys(by_curvature_, k, k - tol, k + tol, pool_),
                                          Signature{k, tol, sigma, stol}, std::size_t(candidates_));
    if (o_.scaling_) lists[kBySlope] = candidates(by_slope_, sigma, sigma - stol, sigma + stol);
    return lists;
  }

  /// What the earlier pass (reuse()) knows of source i: its twin there, and the twin's candidate
  /// lists, sorted; twin −1 when the twin was no source there (or there is none).
  struct Earlier {
    long twin_ = -1;
    Lists lists_;
  };
  Earlier earlier_of(std::uint32_t i) const {
    Earlier e;
    if (!earlier_ || (*same_)[i] < 0 || !earlier_source_[std::size_t((*same_)[i])]) return e;
    e.twin_ = (*same_)[i];
    e.lists_ = earlier_->candidate_lists(std::uint32_t(e.twin_));
    for (auto& list : e.lists_) std::sort(list.begin(), list.end());
    return e;
  }

  /// When the earlier pass tested the pair (i, j) from list `list`, appends its outcome for the
  /// rigid (scaled false) or the scaling hypotheses, renamed to i and j, and returns true. The
  /// test reads only the two samples' runs, which are the same there: so is its outcome.
  bool reused(const Earlier& e, List list, std::uint32_t i, std::uint32_t j, bool scaled,
              std::vector<Match>& out) const {
    if (e.twin_ < 0 || (*same_)[j] < 0) return false;
    const auto twin_j = std::uint32_t((*same_)[j]);
    const auto& tried = e.lists_[list];
    if (!std::binary_search(tried.begin(), tried.end(), twin_j)) return false;
    const std::vector<Match>& matches = *earlier_matches_;
    for (std::size_t k = earlier_first_[std::size_t(e.twin_)]; k < earlier_first_[std::size_t(e.twin_) + 1]; ++k) {
      const Match& m = matches[k];
      if (m.j_ != twin_j || (m.type_ == SymmetryType::kScaling) != scaled) continue;
      out.push_back(m);
      out.back().i_ = i;
      out.back().j_ = j;
    }
    return true;
  }

  void match_source(std::uint32_t i, std::vector<Match>& out) const {
    const Lists lists = candidate_lists(i);
    const Earlier e = earlier_of(i);
    if (corner_[i]) {
      for (std::uint32_t j : lists[kByTurn]) {
        if (!reused(e, kByTurn, i, j, false, out)) try_pair(i, j, 1.0, out);
        if (o_.scaling_ && !reused(e, kByTurn, i, j, true, out)) try_corner_scaling(i, j, out);
      }
      return;
    }
    for (std::uint32_t j : lists[kByCurvature])
      if (!reused(e, kByCurvature, i, j, false, out)) try_pair(i, j, 1.0, out);
    const double ki = std::abs(s_.curvature_[i]);
    for (std::uint32_t j : lists[kBySlope]) {
      if (reused(e, kBySlope, i, j, true, out)) continue;
      const double scale = ki / std::abs(s_.curvature_[j]);
      if (scale > 1.0 + o_.rigid_scale_tolerance_ && scale <= o_.max_scale_) try_pair(i, j, scale, out);
    }
  }

  /// Straight-line art has no curvature ratio: a scaled corner is recognised by the ratio of the
  /// edges on both sides (arc length to the previous and next corner), which must agree.
  void try_corner_scaling(std::uint32_t i, std::uint32_t j, std::vector<Match>& out) const {
    const double phi = feature_angle_[j] - feature_angle_[i];
    const Point ti = -Geom::rot90(s_.normal(i)), tj = -Geom::rot90(s_.normal(j));
    const bool forward = Geom::dot(ti * Geom::Rotate(phi), tj) >= 0;
    const double next_i = edge_[i].second, prev_i = edge_[i].first;
    const double next_j = forward ? edge_[j].second : edge_[j].first;
    const double prev_j = forward ? edge_[j].first : edge_[j].second;
    if (!(next_i > 0) || !(prev_i > 0) || !(next_j > 0) || !(prev_j > 0)) return;
    const double s1 = next_j / next_i, s2 = prev_j / prev_i;
    if (std::abs(s1 / s2 - 1) > o_.signature_tolerance_ * 0.5) return;
    const double scale = std::sqrt(s1 * s2);
    if (scale > 1.0 + o_.rigid_scale_tolerance_ && scale <= o_.max_scale_) try_pair(i, j, scale, out);
  }

  /// Rigid (or similarity with `scale`) and mirrored hypotheses aligning the feature directions.
  void try_pair(std::uint32_t i, std::uint32_t j, double scale, std::vector<Match>& out) const {
    const double bi = feature_angle_[i], bj = feature_angle_[j];
    const Point ti = -Geom::rot90(s_.normal(i)), tj = -Geom::rot90(s_.normal(j));
    const bool rigid = scale == 1.0;
    for (int mirrored = 0; mirrored < 2; ++mirrored) {
      if (!mirrored && i == j) continue;  // identity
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
      Match m;
      if (refine(i, j, h, m)) out.push_back(m);
    }
  }

  Point apply(const Hypothesis& h, std::size_t i, std::size_t j, Point x) const {
    const Point d = x - s_.point(i);
    return Point(h.m_[0] * d[Geom::X] + h.m_[1] * d[Geom::Y],
                 h.m_[2] * d[Geom::X] + h.m_[3] * d[Geom::Y]) + s_.point(j);
  }

  /// Signed arc offsets from sample i to its neighbours i+k, k = −half..half (index k + half);
  /// false when fewer than half_ neighbours exist on an open run.
  bool offsets(std::size_t i, std::array<double, 64>& off, std::array<long, 64>& idx) const {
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
  int needed(std::size_t i) const {
    const SampleRun& run = s_.runs_[s_.run_[i]];
    if (run.closed_) return half_;
    return std::max(2, std::min(half_, int(run.size()) - 1));
  }

  /// Eq. 2 on the raw samples (rigid) or on q's curve resampled at d_s·s (scaling).
  bool quick_test(std::size_t i, std::size_t j, const Hypothesis& h) const {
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
  /// samples of congruent curves are offset by up to d_s/2, which would otherwise tilt T.
  bool refine(std::uint32_t i, std::uint32_t j, const Hypothesis& h, Match& m) const {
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
    return classify(m, h.mirrored_, with_scale, eps_, o_);
  }
};

}  // namespace

std::vector<Match> match(const Samples& samples, const MatchOptions& options, int threads) {
  if (samples.size() == 0) return {};
  return Matcher(samples, options).run(threads);
}

std::vector<Match> match(const Samples& samples, const MatchOptions& options, int threads,
                         const EarlierMatch& earlier) {
  if (samples.size() == 0) return {};
  Matcher matcher(samples, options);
  if (!earlier.samples_ || !earlier.matches_ || earlier.same_.size() != samples.size())
    return matcher.run(threads);
  Matcher before(*earlier.samples_, options);
  before.prepare();
  matcher.reuse(before, *earlier.matches_, earlier.same_);
  return matcher.run(threads);
}

}  // namespace vecsym
