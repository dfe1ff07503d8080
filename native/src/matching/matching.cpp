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
    if (!copies_.any()) return concatenated(test(sources, threads));
    Originals tested = test_originals(sources, threads);
    // Under a match budget: the pairs of originals tested tell how many matches the sources
    // take; over the budget, fewer candidates are examined (as plan_budget does) and the
    // originals are tested again for them.
    if (o_.max_matches_ > 0 && tested.predicted_ > double(o_.max_matches_)) {
      candidates_ = std::max(1, int(double(candidates_) * double(o_.max_matches_) / tested.predicted_));
      pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
      earlier_ = nullptr;
      if (o_.degraded_) o_.degraded_->candidates_ = candidates_;
      tested = test_originals(sources, threads);
    }
    return concatenated(moved(sources, tested, threads));
  }

 private:
  /// Positions and arc lengths of a copy (run_copies.h) agree with its original's within this
  /// fraction of the scene size.
  static constexpr double kCopyTolerance = 1e-5;

  /// Under a match budget no chunk keeps more than twice its even share, so that the matches
  /// stay within twice the budget whatever the pilot missed.
  std::size_t chunk_cap(std::size_t chunks) const {
    return o_.max_matches_ > 0 ? std::max<std::size_t>(1, 2 * o_.max_matches_ / std::max<std::size_t>(1, chunks))
                               : SIZE_MAX;
  }

  /// match_source() of every source, chunk by chunk (chunk_size() of them each): each chunk's
  /// matches in source order.
  std::vector<std::vector<Match>> test(const std::vector<std::uint32_t>& list, int threads) {
    // Matched in chunks whose results are concatenated in order: the same matches on any
    // number of threads.
    const std::size_t chunk = chunk_size(list.size()), chunks = chunk_count(list.size(), chunk);
    std::vector<std::vector<Match>> out(chunks);
    std::vector<char> done(chunks, 0), cut(chunks, 0);
    if (o_.max_matches_ > 0) plan_budget(list, chunk, out, done, threads);
    const std::size_t cap = chunk_cap(chunks);
    parallel_for_chunks(list.size(), chunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      if (done[c]) return;
      // Room for every candidate of every source: growing by doubling copied each chunk's
      // matches several times into fresh pages (a tenth of matching); pages never written are
      // never touched, so the peak RSS does not grow.
      out[c].reserve(std::min(cap, (end - begin) * std::size_t(candidates_) * 2));  // a budget bounds it
      for (std::size_t k = begin; k < end; ++k) {
        // Out of time: the sources not yet matched are left out (the pipeline names the stage).
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;
        match_source(list[k], out[c]);
        if (out[c].size() >= cap) {
          out[c].resize(cap);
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

  /// Copies (run_copies.h): sample i of a run that repeats another is o(i)·P_i, the sample o(i)
  /// of the original moved by the placement P_i, and every test of a pair (i, j) reads the
  /// numbers of the pair (o(i), o(j)) moved: its refined transforms are P_i⁻¹·T·P_j. A pair
  /// with a sample on a run that repeats another or is repeated is tested once as its pair of
  /// originals, every refined hypothesis kept before classification (a map that no space takes
  /// between the originals may fall in one once moved: a turn of the leaf onto itself is the
  /// identity, which no space takes, and between two of its copies the map from one to the
  /// other); each source's candidates then take, in their order, their pairs' outcomes moved and
  /// classified. The wreath's 100 leaves and veins are 9 path data: its 993 sources name 75
  /// pairs of originals.
  struct Originals {
    std::vector<std::uint64_t> keys_;   ///< pair_key() of each pair of originals tested, sorted
    std::vector<std::size_t> first_;    ///< where each one's outcomes begin in refined_ (one more at the end)
    std::vector<Refined> refined_;
    double predicted_ = 0.0;            ///< matches the sources would take (under a budget)
    /// Per chunk of sources, their candidate lists as named_pairs() read them (per source the
    /// three lengths, then the lists), when they fit in kListCacheBytes; empty otherwise, and
    /// moved() reads them again.
    std::vector<std::vector<std::uint32_t>> lists_;
  };
  static constexpr std::size_t kListCacheBytes = std::size_t(64) << 20;

  /// Does sample i lie on a run that repeats another or is repeated?
  bool in_family(std::uint32_t i) const {
    const std::size_t r = s_.run_[i];
    return copies_.original_[r] >= 0 || copies_.copied_[r];
  }
  /// o(i): the original's sample that i repeats, i itself on an original.
  std::uint32_t original_of(std::uint32_t i) const {
    const long twin = copies_.twin(s_, i);
    return twin >= 0 ? std::uint32_t(twin) : i;
  }
  static std::uint64_t pair_key(int list, std::uint32_t i, std::uint32_t j) {
    return std::uint64_t(list) << 60 | std::uint64_t(i) << 30 | j;  // samples < 2^30 (max_samples_)
  }

  /// The pairs of originals that the sources' candidates name, each with how many candidates
  /// name it, and how many candidates name a pair outside every family (tested as they are).
  std::vector<std::pair<std::uint64_t, std::size_t>> named_pairs(const std::vector<std::uint32_t>& sources, int threads,
                                                               std::size_t& direct,
                                                               std::vector<std::vector<std::uint32_t>>& cache) const {
    const std::size_t chunk = chunk_size(sources.size()), chunks = chunk_count(sources.size(), chunk);
    std::vector<std::vector<std::pair<std::uint64_t, std::size_t>>> named(chunks);
    std::vector<std::size_t> others(chunks, 0);
    const bool keep = sources.size() * (kLists + kLists * std::size_t(candidates_)) * sizeof(std::uint32_t) <= kListCacheBytes;
    cache.assign(keep ? chunks : 0, {});
    parallel_for_chunks(sources.size(), chunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      std::vector<std::uint64_t> keys;
      for (std::size_t k = begin; k < end; ++k) {
        const std::uint32_t i = sources[k], oi = original_of(i);
        const Lists lists = candidate_lists(i);
        if (keep) {
          for (List list : {kByTurn, kByCurvature, kBySlope}) cache[c].push_back(std::uint32_t(lists[list].size()));
          for (List list : {kByTurn, kByCurvature, kBySlope})
            cache[c].insert(cache[c].end(), lists[list].begin(), lists[list].end());
        }
        for (List list : {kByTurn, kByCurvature, kBySlope})
          for (std::uint32_t j : lists[list]) {
            if (in_family(i) || in_family(j)) keys.push_back(pair_key(list, oi, original_of(j)));
            else ++others[c];
          }
      }
      std::sort(keys.begin(), keys.end());
      for (std::uint64_t key : keys)
        if (named[c].empty() || named[c].back().first != key) named[c].push_back({key, 1});
        else ++named[c].back().second;
    });
    std::vector<std::pair<std::uint64_t, std::size_t>> all;
    for (const auto& n : named) all.insert(all.end(), n.begin(), n.end());
    std::sort(all.begin(), all.end());
    std::vector<std::pair<std::uint64_t, std::size_t>> out;
    for (const auto& [key, count] : all)
      if (out.empty() || out.back().first != key) out.push_back({key, count});
      else out.back().second += count;
    direct = 0;
    for (std::size_t n : others) direct += n;
    return out;
  }

  /// The scale a pair from the slope list is tested at (the ratio of curvatures: j is the larger
  /// copy), or 0 when it is rigid or beyond max_scale_.
  double slope_scale(std::uint32_t i, std::uint32_t j) const {
    const double scale = std::abs(s_.curvature_[i]) / std::abs(s_.curvature_[j]);
    return scale > 1.0 + o_.rigid_scale_tolerance_ && scale <= o_.max_scale_ ? scale : 0.0;
  }

  /// The hypotheses of one pair of originals that pass the test, refined, in the order
  /// test_pair() classifies them.
  void test_original_pair(std::uint64_t key, std::vector<Refined>& out) const {
    const auto list = List(key >> 60);
    const auto i = std::uint32_t(key >> 30 & ((std::uint64_t(1) << 30) - 1)), j = std::uint32_t(key & ((std::uint64_t(1) << 30) - 1));
    std::array<Refined, 2> found;
    auto add = [&](int n) { out.insert(out.end(), found.begin(), found.begin() + n); };
    switch (list) {
      case kByTurn:
        add(pairs_.refined(i, j, 1.0, found, true));
        if (o_.scaling_)
          if (const double scale = pairs_.corner_scale(i, j); scale > 0) add(pairs_.refined(i, j, scale, found));
        return;
      case kByCurvature: add(pairs_.refined(i, j, 1.0, found, true)); return;
      case kBySlope:
        if (const double scale = slope_scale(i, j); scale > 0) add(pairs_.refined(i, j, scale, found));
        return;
      case kLists: return;
    }
  }

  /// Every pair of originals the sources name, tested once (in chunks of pairs, concatenated in
  /// order), and the matches predicted: each pair's hypotheses times the candidates naming it,
  /// and the pairs outside every family at the mean rate of those.
  Originals test_originals(const std::vector<std::uint32_t>& sources, int threads) const {
    std::size_t direct = 0;
    Originals out;
    const std::vector<std::pair<std::uint64_t, std::size_t>> named = named_pairs(sources, threads, direct, out.lists_);
    const std::size_t chunk = chunk_size(named.size()), chunks = chunk_count(named.size(), chunk);
    std::vector<std::vector<Refined>> found(chunks);
    std::vector<std::vector<std::size_t>> counts(chunks);
    parallel_for_chunks(named.size(), chunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;  // the rest find nothing
        const std::size_t before = found[c].size();
        test_original_pair(named[k].first, found[c]);
        counts[c].push_back(found[c].size() - before);
      }
    });
    double hypotheses = 0.0, naming = 0.0;
    for (std::size_t c = 0; c < chunks; ++c) {
      std::size_t at = 0;  // in found[c]; the pairs after a deadline cut were not tested
      for (std::size_t n = 0; n < counts[c].size(); ++n) {
        const auto& [key, naming_it] = named[c * chunk + n];
        out.keys_.push_back(key);
        out.first_.push_back(out.refined_.size());
        out.refined_.insert(out.refined_.end(), found[c].begin() + long(at), found[c].begin() + long(at + counts[c][n]));
        at += counts[c][n];
        hypotheses += double(counts[c][n]) * double(naming_it);
        naming += double(naming_it);
      }
    }
    out.first_.push_back(out.refined_.size());
    out.predicted_ = hypotheses + (naming > 0 ? double(direct) * hypotheses / naming : 0.0);
    return out;
  }

  /// The matches of every source, chunk by chunk: a candidate in a family takes its pair of
  /// originals' outcomes moved and classified; any other is tested (reading an earlier pass).
  std::vector<std::vector<Match>> moved(const std::vector<std::uint32_t>& sources, const Originals& tested,
                                        int threads) const {
    const std::size_t chunk = chunk_size(sources.size());
    const std::size_t chunks = chunk_count(sources.size(), chunk), cap = chunk_cap(chunks);
    std::vector<std::vector<Match>> found(chunks);
    std::vector<char> cut(chunks, 0);
    parallel_for_chunks(sources.size(), chunk, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
      // Out of time: nothing is reserved either (the pairs tested before the deadline predict
      // fewer matches than the sources take, and the budget may not have lowered candidates_).
      if (o_.deadline_.expired()) return;
      std::vector<Match>& out = found[c];
      out.reserve(std::min(cap, (end - begin) * std::size_t(candidates_) * 2));  // as in test()
      std::size_t read = 0;  // in tested.lists_[c]
      for (std::size_t k = begin; k < end && out.size() < cap; ++k) {
        if ((k - begin) % kDeadlineStride == 0 && o_.deadline_.expired()) return;
        const std::uint32_t i = sources[k], oi = original_of(i);
        const Affine back = copies_.placement_[s_.run_[i]].inverse();
        Lists lists;
        if (tested.lists_.empty()) {
          lists = candidate_lists(i);
        } else {
          const std::vector<std::uint32_t>& cached = tested.lists_[c];
          std::array<std::size_t, kLists> sizes{};
          for (List list : {kByTurn, kByCurvature, kBySlope}) sizes[list] = cached[read++];
          for (List list : {kByTurn, kByCurvature, kBySlope}) {
            lists[list].assign(cached.begin() + long(read), cached.begin() + long(read + sizes[list]));
            read += sizes[list];
          }
        }
        const Earlier e = earlier_of(i);
        for (List list : {kByTurn, kByCurvature, kBySlope})
          for (std::uint32_t j : lists[list]) {
            if (!in_family(i) && !in_family(j)) {
              test_pair(list, i, j, out, &e);
              continue;
            }
            const std::uint64_t key = pair_key(list, oi, original_of(j));
            const auto it = std::lower_bound(tested.keys_.begin(), tested.keys_.end(), key);
            if (it == tested.keys_.end() || *it != key) continue;  // cut by the deadline
            const auto at = std::size_t(it - tested.keys_.begin());
            const Affine& place = copies_.placement_[s_.run_[j]];
            for (std::size_t r = tested.first_[at]; r < tested.first_[at + 1]; ++r) {
              const Refined& h = tested.refined_[r];
              if (i == j && !h.mirrored_ && !h.scaled_) continue;  // the identity
              Match m = h.match_;
              m.i_ = i;
              m.j_ = j;
              m.transform_ = back * m.transform_ * place;
              if (classify(m, h.mirrored_, h.scaled_, eps_, o_)) out.push_back(m);
            }
          }
      }
      if (out.size() > cap) {
        out.resize(cap);
        cut[c] = 1;
      }
    });
    if (o_.degraded_ && std::find(cut.begin(), cut.end(), 1) != cut.end()) o_.degraded_->cut_ = true;
    return found;
  }

  void plan_budget(const std::vector<std::uint32_t>& list, std::size_t chunk, std::vector<std::vector<Match>>& out,
                   std::vector<char>& done, int threads) {
    const std::size_t chunks = out.size();
    if (chunks < kPilotMinChunks) return;
    const std::size_t stride = chunks / kPilotChunks;
    std::vector<std::size_t> pilot;
    for (std::size_t p = 0; p < kPilotChunks; ++p) pilot.push_back(stride / 2 + p * stride);
    parallel_for(pilot.size(), threads, [&](std::size_t p) {
      const std::size_t c = pilot[p];
      for (std::size_t k = c * chunk; k < std::min(list.size(), (c + 1) * chunk); ++k) match_source(list[k], out[c]);
    });
    std::size_t pilot_matches = 0, pilot_sources = 0;
    for (std::size_t c : pilot) {
      pilot_matches += out[c].size();
      pilot_sources += std::min(list.size(), (c + 1) * chunk) - c * chunk;
    }
    const double predicted = double(pilot_matches) * double(list.size()) / double(std::max<std::size_t>(1, pilot_sources));
    if (predicted <= double(o_.max_matches_)) {
      for (std::size_t c : pilot) done[c] = 1;
      return;
    }
    candidates_ = std::max(1, int(double(candidates_) * double(o_.max_matches_) / predicted));
    pool_ = std::size_t(candidates_) * std::size_t(std::max(1, o_.candidate_pool_));
    for (std::size_t c : pilot) std::vector<Match>().swap(out[c]);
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

  /// Matches of source i onto its candidates, reading the earlier pass where it tested a pair.
  void match_source(std::uint32_t i, std::vector<Match>& out) const {
    const Lists lists = candidate_lists(i);
    const Earlier e = earlier_of(i);
    for (List list : {kByTurn, kByCurvature, kBySlope})
      for (std::uint32_t j : lists[list]) test_pair(list, i, j, out, &e);
  }

  /// The hypotheses of pair (i, j) from candidate list `list`; those the earlier pass `e` tested
  /// are read from it instead.
  void test_pair(List list, std::uint32_t i, std::uint32_t j, std::vector<Match>& out, const Earlier* e) const {
    switch (list) {
      case kByTurn:
        if (!reused(*e, list, i, j, false, out)) pairs_.try_pair(i, j, 1.0, out);
        if (o_.scaling_ && !reused(*e, list, i, j, true, out)) pairs_.try_corner_scaling(i, j, out);
        return;
      case kByCurvature:
        if (!reused(*e, list, i, j, false, out)) pairs_.try_pair(i, j, 1.0, out);
        return;
      case kBySlope:
        if (reused(*e, list, i, j, true, out)) return;
        if (const double scale = slope_scale(i, j); scale > 0) pairs_.try_pair(i, j, scale, out);
        return;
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
