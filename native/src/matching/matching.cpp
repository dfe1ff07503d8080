/// Samples ─► Matches (paper §4.3): signature index, curvature-driven random skipping, the
/// neighbourhood test of Eq. 2, and classification into the four transformation spaces.
#include "vecsym/matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "match_candidates.h"
#include "match_classify.h"
#include "match_features.h"
#include "match_pairs.h"
#include "parallel.h"
#include "run_copies.h"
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


class Matcher {
 public:
  /// Sources matched per task: a list of n sources is cut into about kTasks chunks of
  /// kMinChunk to kChunk sources (chunk_size), so that a small drawing (the wreath's 93 tested
  /// and 993 matched sources) keeps both cores busy and a large one hands out few tasks. The
  /// chunks depend on n alone, never on the number of threads.
  static constexpr std::size_t kChunk = 256;
  static constexpr std::size_t kMinChunk = 8;
  static constexpr std::size_t kTasks = 32;
  static std::size_t chunk_size(std::size_t n) { return std::clamp((n + kTasks - 1) / kTasks, kMinChunk, kChunk); }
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
    f_ = match_features(s_, o_);
    if (o_.copies_) copies_ = find_run_copies(s_, kCopyTolerance * size_);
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
        if (!f_.usable_[i]) continue;
        const double r = uniform01(rng);
        if (!short_run && !f_.corner_[i] && r > keep_probability(i) && skipped < o_.max_skip_) {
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
    if (!copies_.any()) return concatenated(test(sources, threads, false).kept_);
    const std::vector<std::uint32_t> tested = tested_for(sources);
    Outcomes outcomes = test(tested, threads, true);
    // Under a match budget: the copies' matches are about their originals' in number, so the
    // outcomes predict the total without a pilot; over the budget, fewer candidates are
    // examined (as plan_budget does) and the originals are tested again with them.
    if (o_.max_matches_ > 0) {
      const double predicted = predicted_matches(sources, tested, outcomes);
      if (predicted > double(o_.max_matches_)) {
        candidates_ = std::max(1, int(double(candidates_) * double(o_.max_matches_) / predicted));
        pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
        earlier_ = nullptr;
        if (o_.degraded_) o_.degraded_->candidates_ = candidates_;
        outcomes = test(tested, threads, true);
      }
    }
    return concatenated(carried(sources, tested, outcomes, threads));
  }

 private:
  /// Positions and arc lengths of a copy (run_copies.h) agree with its original's within this
  /// fraction of the scene size.
  static constexpr double kCopyTolerance = 1e-5;

  /// match_source() of a list of samples, chunk by chunk (chunk_ of the list each): each chunk's
  /// matches in list order; with copies, also the rigid matches that no space took (side_: a
  /// copy's map may fall in one, run_copies.h) and where each listed sample's matches lie.
  struct Outcomes {
    std::size_t chunk_ = kChunk;  ///< listed samples per chunk (chunk_size)
    std::vector<std::vector<Match>> kept_, side_;
    std::vector<std::vector<std::uint64_t>> tried_;  ///< tried_key() of each pair tested, sorted per sample
    /// Per listed sample: its kept, side and tried ranges (begin, end each).
    std::vector<std::array<std::size_t, 6>> at_;
  };

  static std::uint64_t tried_key(int list, std::uint32_t j) { return std::uint64_t(list) << 32 | j; }

  /// Under a match budget no chunk keeps more than twice its even share, so that the matches
  /// stay within twice the budget whatever the pilot missed.
  std::size_t chunk_cap(std::size_t chunks) const {
    return o_.max_matches_ > 0 ? std::max<std::size_t>(1, 2 * o_.max_matches_ / std::max<std::size_t>(1, chunks))
                               : SIZE_MAX;
  }

  /// Matches list[k] into chunk c of `out`.
  void match_listed(const std::vector<std::uint32_t>& list, std::size_t k, std::size_t c, Outcomes& out) const {
    const std::uint32_t i = list[k];
    if (out.at_.empty()) {
      match_source(i, out.kept_[c], nullptr, nullptr);
      return;
    }
    std::vector<std::uint64_t>& tried = out.tried_[c];
    std::array<std::size_t, 6>& at = out.at_[k];
    at[0] = out.kept_[c].size();
    at[2] = out.side_[c].size();
    at[4] = tried.size();
    if (copies_.copied_[s_.run_[i]])
      match_source(i, out.kept_[c], &out.side_[c], &tried);
    else
      match_source(i, out.kept_[c], nullptr, nullptr);
    at[1] = out.kept_[c].size();
    at[3] = out.side_[c].size();
    at[5] = tried.size();
    std::sort(tried.begin() + long(at[4]), tried.end());
  }

  Outcomes test(const std::vector<std::uint32_t>& list, int threads, bool with_side) {
    // Matched in chunks whose results are concatenated in order: the same matches on any
    // number of threads.
    Outcomes out;
    out.chunk_ = chunk_size(list.size());
    const std::size_t chunks = chunk_count(list.size(), out.chunk_);
    out.kept_.resize(chunks);
    out.side_.resize(chunks);
    out.tried_.resize(chunks);
    if (with_side) out.at_.assign(list.size(), {0, 0, 0, 0, 0, 0});
    std::vector<char> done(chunks, 0), cut(chunks, 0);
    if (o_.max_matches_ > 0) plan_budget(list, out, done, threads);
    const std::size_t cap = chunk_cap(chunks);
    parallel_for_chunks(list.size(), out.chunk_, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      if (done[c]) return;
      // Room for every candidate of every source: growing by doubling copied each chunk's
      // matches several times into fresh pages (a tenth of matching); pages never written are
      // never touched, so the peak RSS does not grow.
      out.kept_[c].reserve((end - begin) * std::size_t(candidates_) * 2);
      for (std::size_t k = begin; k < end; ++k) {
        // Out of time: the sources not yet matched are left out (the pipeline names the stage).
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;
        match_listed(list, k, c, out);
        if (out.kept_[c].size() >= cap) {
          out.kept_[c].resize(cap);
          cut[c] = 1;
          return;
        }
      }
    });
    if (o_.degraded_ && std::find(cut.begin(), cut.end(), 1) != cut.end()) o_.degraded_->cut_ = true;
    return out;
  }

  static std::vector<Match> concatenated(std::vector<std::vector<Match>>&& found) {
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

  /// What is tested when runs repeat others: the sources off copies, and every usable sample of
  /// a run that is copied (a copy's source may sit where its original's does not), in order.
  std::vector<std::uint32_t> tested_for(const std::vector<std::uint32_t>& sources) const {
    std::vector<std::uint32_t> out;
    std::size_t next = 0;
    for (std::size_t r = 0; r < s_.runs_.size(); ++r) {
      const SampleRun& run = s_.runs_[r];
      const std::size_t first = next;
      while (next < sources.size() && sources[next] < run.end_) ++next;
      if (copies_.copied_[r]) {
        for (std::size_t i = run.begin_; i < run.end_; ++i)
          if (f_.usable_[i]) out.push_back(std::uint32_t(i));
      } else if (copies_.original_[r] < 0) {
        out.insert(out.end(), sources.begin() + long(first), sources.begin() + long(next));
      }
    }
    return out;
  }

  /// Where in `tested` source i's outcomes lie: its twin's on a copy, its own otherwise; −1 when
  /// that sample was not tested (a twin that is no usable sample).
  static long tested_entry(std::uint32_t i, long twin, const std::vector<std::uint32_t>& tested) {
    const auto from = std::uint32_t(twin >= 0 ? twin : long(i));
    const auto it = std::lower_bound(tested.begin(), tested.end(), from);
    return it == tested.end() || *it != from ? -1 : long(it - tested.begin());
  }

  /// The matches carried() gives: each source's, or its twin's, tested count.
  double predicted_matches(const std::vector<std::uint32_t>& sources, const std::vector<std::uint32_t>& tested,
                           const Outcomes& o) const {
    double total = 0.0;
    for (std::uint32_t i : sources) {
      const long t = tested_entry(i, copies_.twin(s_, i), tested);
      if (t < 0) continue;
      const auto& at = o.at_[std::size_t(t)];
      total += double(at[1] - at[0]);
    }
    return total;
  }

  /// The matches of every source, chunk by chunk: a tested source's own, and on a copy its
  /// original's twin's carried over (carry()); a source whose twin is no usable sample is tested.
  std::vector<std::vector<Match>> carried(const std::vector<std::uint32_t>& sources,
                                          const std::vector<std::uint32_t>& tested, const Outcomes& o,
                                          int threads) const {
    const std::size_t chunk = chunk_size(sources.size());
    const std::size_t chunks = chunk_count(sources.size(), chunk), cap = chunk_cap(chunks);
    std::vector<std::vector<Match>> found(chunks);
    std::vector<char> cut(chunks, 0);
    parallel_for_chunks(sources.size(), chunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::vector<Match>& out = found[c];
      out.reserve((end - begin) * std::size_t(candidates_) * 2);  // as in test(): no copies into fresh pages
      for (std::size_t k = begin; k < end && out.size() < cap; ++k) {
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;
        const std::uint32_t i = sources[k];
        const long twin = copies_.twin(s_, i);
        const long entry = tested_entry(i, twin, tested);
        if (entry < 0) {
          match_source(i, out, nullptr, nullptr);
          continue;
        }
        const auto t = std::size_t(entry);
        const std::vector<Match>& kept = o.kept_[t / o.chunk_];
        const auto& at = o.at_[t];
        const std::size_t kept_end = std::min(at[1], kept.size());
        if (twin < 0) {
          out.insert(out.end(), kept.begin() + long(std::min(at[0], kept_end)), kept.begin() + long(kept_end));
          continue;
        }
        carry_source(i, std::uint32_t(twin), o, t, out);
      }
      if (out.size() > cap) {
        out.resize(cap);
        cut[c] = 1;
      }
    });
    if (o_.degraded_ && std::find(cut.begin(), cut.end(), 1) != cut.end()) o_.degraded_->cut_ = true;
    return found;
  }

  /// The matches of copy sample b, whose original's sample `a` was tested (o, at listed index
  /// t): b's own candidates in order; a pair (b, x) is (a, x) moved, and a pair a did not test
  /// is tested. The copy's own sample is its original's identity: (b, a) unmirrored is (a, b)
  /// inverted, (b, b) mirrored is (a, b) mirrored moved.
  void carry_source(std::uint32_t b, std::uint32_t a, const Outcomes& o, std::size_t t, std::vector<Match>& out) const {
    const std::size_t c = t / o.chunk_;
    const auto& at = o.at_[t];
    const auto tried_begin = o.tried_[c].begin() + long(at[4]), tried_end = o.tried_[c].begin() + long(at[5]);
    auto tried = [&](List list, std::uint32_t j) { return std::binary_search(tried_begin, tried_end, tried_key(list, j)); };
    // a's matches, kept and side, by partner and kind: looked up for each of b's candidates.
    auto kind_key = [](std::uint32_t j, bool mirrored, bool scaled) {
      return std::uint64_t(j) << 2 | std::uint64_t(mirrored) << 1 | std::uint64_t(scaled);
    };
    std::vector<std::pair<std::uint64_t, const Match*>> by_kind;
    for (int part = 0; part < 2; ++part) {
      const std::vector<Match>& v = part == 0 ? o.kept_[c] : o.side_[c];
      const std::size_t end = std::min(at[2 * std::size_t(part) + 1], v.size());
      for (std::size_t q = at[2 * std::size_t(part)]; q < end; ++q)
        by_kind.push_back({kind_key(v[q].j_, is_mirrored(v[q].transform_), v[q].scale_ != 1.0), &v[q]});
    }
    std::sort(by_kind.begin(), by_kind.end());
    auto find = [&](std::uint32_t j, bool mirrored, bool scaled) -> const Match* {
      const std::uint64_t key = kind_key(j, mirrored, scaled);
      const auto it = std::lower_bound(by_kind.begin(), by_kind.end(), std::make_pair(key, static_cast<const Match*>(nullptr)));
      return it != by_kind.end() && it->first == key ? it->second : nullptr;
    };
    const Affine back = copies_.placement_[s_.run_[b]].inverse();
    auto emit = [&](const Match* m, bool inverse) {
      if (!m) return;
      Match d = *m;
      d.i_ = b;
      if (inverse) {
        d.j_ = a;
        d.transform_ = m->transform_.inverse();
      } else {
        d.transform_ = back * m->transform_;
      }
      if (classify(d, is_mirrored(d.transform_), d.scale_ != 1.0, eps_, o_)) out.push_back(d);
    };
    const Lists lists = candidate_lists(b);
    for (List list : {kByTurn, kByCurvature, kBySlope})
      for (std::uint32_t j : lists[list]) {
        if (list == kBySlope) {
          if (!tried(list, j)) {
            test_pair(list, b, j, out);
          } else {
            emit(find(j, false, true), false);
          }
          continue;
        }
        if (j == b && tried(list, b)) {
          emit(find(b, true, false), false);
        } else if (j == a && tried(list, b) && tried(list, a)) {
          emit(find(b, false, false), true);
          emit(find(a, true, false), false);
        } else if (j != a && j != b && tried(list, j)) {
          emit(find(j, false, false), false);
          emit(find(j, true, false), false);
        } else {
          pairs_.try_pair(b, j, 1.0, out);
        }
        if (list == kByTurn && o_.scaling_) {
          if (j != a && j != b && tried(list, j))
            emit(find(j, false, true), false);
          else
            pairs_.try_corner_scaling(b, j, out);
        }
      }
  }

  void plan_budget(const std::vector<std::uint32_t>& list, Outcomes& out, std::vector<char>& done, int threads) {
    const std::size_t chunks = out.kept_.size();
    if (chunks < kPilotMinChunks) return;
    const std::size_t stride = chunks / kPilotChunks;
    std::vector<std::size_t> pilot;
    for (std::size_t p = 0; p < kPilotChunks; ++p) pilot.push_back(stride / 2 + p * stride);
    parallel_for(pilot.size(), threads, [&](std::size_t p) {
      const std::size_t c = pilot[p];
      for (std::size_t k = c * out.chunk_; k < std::min(list.size(), (c + 1) * out.chunk_); ++k) match_listed(list, k, c, out);
    });
    std::size_t pilot_matches = 0, pilot_sources = 0;
    for (std::size_t c : pilot) {
      pilot_matches += out.kept_[c].size();
      pilot_sources += std::min(list.size(), (c + 1) * out.chunk_) - c * out.chunk_;
    }
    const double predicted = double(pilot_matches) * double(list.size()) / double(std::max<std::size_t>(1, pilot_sources));
    if (predicted <= double(o_.max_matches_)) {
      for (std::size_t c : pilot) done[c] = 1;
      return;
    }
    candidates_ = std::max(1, int(double(candidates_) * double(o_.max_matches_) / predicted));
    pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
    for (std::size_t c : pilot) {
      std::vector<Match>().swap(out.kept_[c]);
      std::vector<Match>().swap(out.side_[c]);
      std::vector<std::uint64_t>().swap(out.tried_[c]);
    }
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
  MatchFeatures f_;  ///< per-sample features and signature indices (prepare)
  RunCopies copies_;  ///< runs that repeat earlier ones (MatchOptions::copies_)
  PairTest pairs_{s_, o_, f_.corner_, f_.feature_angle_, f_.edge_};  ///< the test of one pair, reading the above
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

  double keep_probability(std::size_t i) const {
    return std::min(1.0, std::abs(s_.curvature_[i]) * size_ / f_.kappa_ref_);
  }

  std::vector<std::uint32_t> candidates(const std::vector<Keyed>& index, double key, double lo, double hi) const {
    return nearest_keys(index, key, lo, hi, static_cast<std::size_t>(candidates_));
  }

  Lists candidate_lists(std::uint32_t i) const {
    Lists lists;
    const double eps_s = o_.signature_tolerance_;
    if (f_.corner_[i]) {
      const double t = std::abs(s_.turn_[i]);
      const double tol = eps_s * t;
      lists[kByTurn] = candidates(f_.by_turn_, t, t - tol, t + tol);
      return lists;
    }
    const double k = std::abs(s_.curvature_[i]) * size_;
    // Dimensionless: relative to the curvature itself, plus a floor of ε_s/scene_size.
    const double tol = eps_s * k + eps_s;
    // q_j is the larger copy: |κ_j| = |κ_i| / s; the slope signature is similarity invariant.
    const double sigma = slope_signature(s_, i);
    const double stol = 2 * eps_s * sigma + eps_s;
    if (o_.reflection_ || o_.rotation_ || o_.translation_)
      lists[kByCurvature] = best_by_slope(s_, size_, nearest_keys(f_.by_curvature_, k, k - tol, k + tol, pool_),
                                          Signature{k, tol, sigma, stol}, std::size_t(candidates_));
    if (o_.scaling_) lists[kBySlope] = candidates(f_.by_slope_, sigma, sigma - stol, sigma + stol);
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

  /// Matches of source i onto its candidates; `side` and `tried`, when given, receive the rigid
  /// matches that no space took and the pairs tested (Outcomes), and the earlier pass, which
  /// kept neither, is not read.
  void match_source(std::uint32_t i, std::vector<Match>& out, std::vector<Match>* side,
                    std::vector<std::uint64_t>* tried) const {
    const Lists lists = candidate_lists(i);
    const Earlier e = side ? Earlier{} : earlier_of(i);
    for (List list : {kByTurn, kByCurvature, kBySlope})
      for (std::uint32_t j : lists[list]) {
        if (tried) tried->push_back(tried_key(list, j));
        test_pair(list, i, j, out, side, &e);
      }
  }

  /// The hypotheses of pair (i, j) from candidate list `list`; those the earlier pass `e` (when
  /// given) tested are read from it instead.
  void test_pair(List list, std::uint32_t i, std::uint32_t j, std::vector<Match>& out,
                 std::vector<Match>* side = nullptr, const Earlier* e = nullptr) const {
    const Earlier none;
    if (!e) e = &none;
    switch (list) {
      case kByTurn:
        if (!reused(*e, list, i, j, false, out)) pairs_.try_pair(i, j, 1.0, out, side);
        if (o_.scaling_ && !reused(*e, list, i, j, true, out)) pairs_.try_corner_scaling(i, j, out);
        return;
      case kByCurvature:
        if (!reused(*e, list, i, j, false, out)) pairs_.try_pair(i, j, 1.0, out, side);
        return;
      case kBySlope: {
        if (reused(*e, list, i, j, true, out)) return;
        const double scale = std::abs(s_.curvature_[i]) / std::abs(s_.curvature_[j]);
        if (scale > 1.0 + o_.rigid_scale_tolerance_ && scale <= o_.max_scale_) pairs_.try_pair(i, j, scale, out);
        return;
      }
      case kLists: return;
    }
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
