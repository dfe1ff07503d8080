// find_elements(): the greedy element definition (paper §4.4, Eq. 3) grown to every curve the
// same transform carries onto the partner, classes of congruent elements by union-find, frames
// relative to each class prototype, centroids (Eq. 4), signatures and normals.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <limits>


#include "parallel.h"
#include "rtree.h"
#include "sample_index.h"
#include "transform_fit.h"
#include "vecsym/analytic_shapes.h"
#include "vecsym/elements.h"
#include "element_classes.h"

namespace vecsym {
namespace {


/// Consecutive samples that may fail the Eq. 3 test inside a run (noise, jitter) before it ends.
constexpr int kMaxGap = 2;
/// A further curve joins an element when it lies in the element's box grown by this share.
constexpr double kInsideMargin = 0.1;
/// Share of a further curve's samples that must map for the curve to join the element.
constexpr double kWholeCurveShare = 0.7;
/// Share of an element's samples that must map for an element pair to correspond.
constexpr double kCorrespondShare = 0.8;

/// Refit-and-regrow rounds of an element's transform.
constexpr int kRefits = 2;
/// Relative tolerance on an element pair's length ratio against the transform's scale.
constexpr double kLengthTolerance = 0.15;
/// Elements whose fitted scale differs from the prototype's by more than this take their scale
/// from the ratio of curve lengths.
constexpr double kScaledClass = 0.02;
/// Iterations of the closest-point refit of a correspondence.
constexpr int kRefitRounds = 3;
/// Factor on a mirrored correspondence's misfit when ranked against rigid ones, and a floor (a
/// share of the tolerance): exact copies of a symmetric motif fit both ways to rounding.
constexpr double kMirrorBias = 1.5;
constexpr double kMirrorFloor = 1e-6;
/// Samples carried within this share of the tolerance onto their counterparts: in place.
constexpr double kExactShare = 1e-3;
/// Failed growths tried from one sample at most (later matches of it are skipped).
constexpr int kMaxAttempts = 4;
/// Failed growths onto one element at most: later ones onto it are skipped (a star drawn as clones
/// of spikes whose edges lie on each other's makes hundreds, each mapping every curve nearby).
constexpr int kMaxPartnerFailures = 32;
/// Samples that make an element of a stretch of a longer curve, whatever its share of the curve.
constexpr std::size_t kLongCurveSamples = 16;

/// An element under construction: its samples, sorted.
using SampleSet = std::vector<std::uint32_t>;

using Link = Correspondence;

class ElementFinder {
 public:
  ElementFinder(const Scene& scene, const Samples& samples, const ElementOptions& options, int threads)
      : scene_(scene), s_(samples), options_(options), threads_(threads), index_(samples),
        tol_(options.distance_tolerance_ * samples.scale_.scene_size_),
        owner_(samples.size(), -1) {
    std::vector<std::pair<BBox, std::uint32_t>> boxes;
    for (std::uint32_t r = 0; r < s_.runs_.size(); ++r) {
      const SampleRun& run = s_.runs_[r];
      if (run.size() == 0) continue;
      Geom::Rect b(s_.point(run.begin_), s_.point(run.begin_));
      for (std::size_t k = run.begin_; k < run.end_; ++k) b.expandTo(s_.point(k));
      boxes.emplace_back(BBox(BPoint(b.left(), b.top()), BPoint(b.right(), b.bottom())), r);
      circle_[r] = options.circle_tolerance_ > 0 && is_circle(scene, samples, r, options.circle_tolerance_);
    }
    run_tree_ = decltype(run_tree_)(boxes.begin(), boxes.end());
  }

  Elements run(const std::vector<Match>& matches) {
    std::vector<std::size_t> order(matches.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return std::tie(matches[x].i_, matches[x].j_) < std::tie(matches[y].i_, matches[y].j_);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (k % 64 == 0 && options_.deadline_.expired()) break;
      const Match& m = matches[order[k]];
      if (circle_[s_.run_[m.i_]] || circle_[s_.run_[m.j_]]) continue;  // dots are classed analytically
      consider(m);
    }
    return finish();
  }

 private:
  /// Does t carry sample k onto the art, and onto which sample?
  bool maps(std::uint32_t k, const Affine& t, std::uint32_t& hit) const {
    Point foot;
    return index_.maps_onto(k, t, tol_, hit, foot);
  }

  /// Eq. 3: the run of consecutive samples through i that t maps onto the run of j, grown both
  /// ways over gaps of at most kMaxGap failures, stopping at samples of other elements. The
  /// match's transform fits only a neighbourhood: it is refitted to the grown run and the run
  /// grown again (as patches are grown in §4.3 after Mitra et al.), so `t` is updated.
  SampleSet grow(std::uint32_t i, std::uint32_t j, Affine& t, SampleSet& hits) const {
    SampleSet p = grow_once(i, j, t, hits);
    for (int round = 0; round < kRefits && p.size() >= 3; ++round) {
      std::size_t used = 0;
      const TransformFit fit = fit_on(p, t, is_scaled(t), used);
      if (!fit.ok_) break;
      SampleSet again_hits;
      SampleSet again = grow_once(i, j, fit.transform_, again_hits);
      if (again.size() <= p.size()) break;
      t = fit.transform_;
      p = std::move(again);
      hits = std::move(again_hits);
    }
    return p;
  }

  static bool is_scaled(const Affine& t) { return std::abs(similarity_scale(t) - 1.0) > 1e-3; }

  SampleSet grow_once(std::uint32_t i, std::uint32_t j, const Affine& t, SampleSet& hits) const {
    const SampleRun& run = s_.runs_[s_.run_[i]];
    const std::uint32_t target_run = s_.run_[j];
    const long n = long(run.size());
    std::set<std::uint32_t> in;
    in.insert(i);
    hits.push_back(j);
    for (int dir : {1, -1}) {
      int gap = 0;
      for (long k = 1; k < n && gap <= kMaxGap; ++k) {
        const long q = s_.neighbour(i, dir * k);
        if (q < 0 || owner_[std::size_t(q)] >= 0 || in.count(std::uint32_t(q))) break;
        std::uint32_t hit = 0;
        if (maps(std::uint32_t(q), t, hit) && s_.run_[hit] == target_run) {
          for (long g = k - gap; g <= k; ++g) in.insert(std::uint32_t(s_.neighbour(i, dir * g)));
          hits.push_back(hit);
          gap = 0;
        } else {
          ++gap;
        }
      }
    }
    return {in.begin(), in.end()};
  }

  /// The samples of a run spanned by `hits` on it: the shortest (cyclic, when closed) stretch
  /// holding all of them, or the whole run when that is most of it.
  SampleSet span(std::uint32_t run_index, std::vector<std::uint32_t> hits) const {
    const SampleRun& run = s_.runs_[run_index];
    std::vector<std::size_t> pos;
    for (std::uint32_t h : hits) pos.push_back(h - run.begin_);
    std::sort(pos.begin(), pos.end());
    pos.erase(std::unique(pos.begin(), pos.end()), pos.end());
    std::size_t first = pos.front(), last = pos.back();
    if (run.closed_ && pos.size() > 1) {  // the complement of the largest cyclic gap
      std::size_t best_gap = pos.front() + run.size() - pos.back(), at = 0;
      for (std::size_t k = 1; k < pos.size(); ++k)
        if (pos[k] - pos[k - 1] > best_gap) best_gap = pos[k] - pos[k - 1], at = k;
      first = pos[at];
      last = pos[(at + pos.size() - 1) % pos.size()];
    }
    SampleSet out;
    // Most of a curve is the whole curve: a rough scale in the match (a ratio of curvatures,
    // §4.3) leaves the ends of a scaled partner unmatched.
    const std::size_t covered = (last + run.size() - first) % run.size() + 1;
    if (3 * covered >= 2 * run.size()) first = 0, last = run.size() - 1;
    for (std::size_t p = first;; p = (p + 1) % run.size()) {
      out.push_back(std::uint32_t(run.begin_ + p));
      if (p == last) break;
    }
    return out;
  }

  /// Every further free curve overlapping the element that t carries (almost) wholly onto one
  /// other curve joins it (a leaf's veins). With a new partner (`partner` < 0) the image must be
  /// free and joins `q`; with an existing one, the image must belong to it.
  /// Do p (sorted) and q share a sample (a curve mapped onto itself is a symmetry of one element,
  /// not a pair of elements), or does q overlap an element already made?
  bool overlap_or_owned(const SampleSet& p, SampleSet q) const {
    std::sort(q.begin(), q.end());  // a span across the start of a closed run wraps
    SampleSet common;
    std::set_intersection(p.begin(), p.end(), q.begin(), q.end(), std::back_inserter(common));
    if (!common.empty()) return true;
    for (std::uint32_t k : q)
      if (owner_[k] >= 0) return true;
    return false;
  }

  void add_curves(SampleSet& p, SampleSet& q, const Affine& t, long partner) const {
    Geom::Rect b(s_.point(p.front()), s_.point(p.front()));
    for (std::uint32_t k : p) b.expandTo(s_.point(k));
    std::vector<std::pair<BBox, std::uint32_t>> hits;
    run_tree_.query(bgi::intersects(BBox(BPoint(b.left(), b.top()), BPoint(b.right(), b.bottom()))),
                    std::back_inserter(hits));
    std::vector<std::uint32_t> runs;
    for (const auto& h : hits) runs.push_back(h.second);
    std::sort(runs.begin(), runs.end());
    // Only curves inside the element's box join it (veins inside an outline), not a neighbour
    // that happens to repeat with it.
    Geom::Rect inside = b;
    inside.expandBy(kInsideMargin * std::max(b.width(), b.height()));
    std::set<std::uint32_t> taken_runs;
    for (std::uint32_t k : p) taken_runs.insert(s_.run_[k]);
    for (std::uint32_t k : q) taken_runs.insert(s_.run_[k]);
    for (std::uint32_t r : runs) {
      if (taken_runs.count(r) || circle_[r]) continue;
      const SampleRun& run = s_.runs_[r];
      bool contained = true;
      for (std::size_t k = run.begin_; k < run.end_ && contained; ++k) contained = inside.contains(s_.point(k));
      if (!contained) continue;
      std::map<std::uint32_t, std::vector<std::uint32_t>> targets;  // image run -> hits
      std::size_t mapped = 0, missed = 0;
      const double may_miss = (1.0 - kWholeCurveShare) * double(run.size());
      bool ok = true;
      for (std::size_t k = run.begin_; k < run.end_ && ok; ++k) {
        if (owner_[k] >= 0) ok = false;
        std::uint32_t hit = 0;
        if (maps(std::uint32_t(k), t, hit)) {
          ++mapped;
          targets[s_.run_[hit]].push_back(hit);
          if (owner_[hit] != partner || targets.size() > 1) ok = false;
        } else if (double(++missed) > may_miss) {
          ok = false;  // too few can map now
        }
      }
      if (!ok || targets.size() != 1 || mapped < kWholeCurveShare * double(run.size())) continue;
      const auto& [image_run, image_hits] = *targets.begin();
      if (taken_runs.count(image_run) || image_run == r) continue;
      for (std::size_t k = run.begin_; k < run.end_; ++k) p.push_back(std::uint32_t(k));
      taken_runs.insert(r);
      taken_runs.insert(image_run);
      if (partner < 0)
        for (std::uint32_t k : span(image_run, image_hits)) q.push_back(k);
    }
    std::sort(p.begin(), p.end());
    std::sort(q.begin(), q.end());
    q.erase(std::unique(q.begin(), q.end()), q.end());
  }

  /// Two stretches of one curve are two elements only with curve between them (leaves on a stem
  /// drawn in one outline) and most of the curve left out: neighbouring bumps of one shape are
  /// not, and two halves that map onto each other are a symmetry of the shape itself.
  bool apart_on_run(const SampleSet& p, const SampleSet& q) const {
    const SampleRun& run = s_.runs_[s_.run_[p.front()]];
    const long n = long(run.size());
    if (3 * (p.size() + q.size()) > 2 * run.size()) return false;
    std::size_t gap = std::numeric_limits<std::size_t>::max();
    for (std::uint32_t a : p) {
      if (s_.run_[a] != s_.run_[p.front()]) continue;
      for (std::uint32_t b : q) {
        if (s_.run_[b] != s_.run_[p.front()]) continue;
        long d = std::abs(long(a) - long(b));
        if (run.closed_) d = std::min(d, n - d);
        gap = std::min(gap, std::size_t(d));
      }
    }
    return gap >= std::max<std::size_t>(3, p.size() / 4);
  }

  /// A correspondence must carry the whole element: lengths in the ratio of the scale.
  bool lengths_agree(const SampleSet& a, const SampleSet& b, const Affine& t) const {
    const double ratio = length_of(b) / std::max(length_of(a), 1e-300);
    return std::abs(std::log(ratio / similarity_scale(t))) <= std::log1p(kLengthTolerance);
  }

  /// One closest-point fit of t's kind (a similarity with scale when `scaled`) of the samples of
  /// `set` that t maps onto the art to their foot points; `used` is how many mapped.
  TransformFit fit_on(const SampleSet& set, const Affine& t, bool scaled, std::size_t& used) const {
    std::vector<Point> from, to;
    from.reserve(set.size());
    to.reserve(set.size());
    for (std::uint32_t k : set) {
      std::uint32_t hit = 0;
      Point foot;
      if (index_.maps_onto(k, t, tol_, hit, foot)) {
        from.push_back(s_.point(k));
        to.push_back(foot);
      }
    }
    used = from.size();
    return fit_similarity(from, to, is_mirrored(t), scaled);
  }

  /// kRefitRounds closest-point fits of t on `set`; the samples that mapped in the last round
  /// go to `used`, its rms residual to `rms`.
  Affine closest_point_fit(const SampleSet& set, Affine t, bool scaled, std::size_t& used, double& rms) const {
    used = 0;
    rms = tol_;
    for (int round = 0; round < kRefitRounds; ++round) {
      std::size_t mapped = 0;
      const TransformFit fit = fit_on(set, t, scaled, mapped);
      if (!fit.ok_) break;
      t = fit.transform_;
      used = mapped;
      rms = fit.rms_;
    }
    return t;
  }

  /// A start for fitting the map of curves a onto curves b with scale: the linear part of t
  /// scaled to the ratio of their lengths (the size of the elements, §4.6), centroid onto centroid.
  Affine length_scaled(const SampleSet& a, const SampleSet& b, const Affine& t) const {
    const double s = length_of(b) / std::max(length_of(a), 1e-300);
    Affine linear = t.withoutTranslation();
    linear *= Geom::Scale(s / similarity_scale(t));
    return Geom::Translate(-centroid_of(a)) * linear * Geom::Translate(centroid_of(b));
  }

  /// The map of the curve p onto q, refitted on all of p before the element's further curves
  /// are tried (add_curves): a match's transform fits a neighbourhood, and is rigid for a pair
  /// scaled by less than the rigid tolerance of matching, or has the rough scale of a ratio of
  /// curvatures (§4.3). It maps the curve it was grown on, not the further curves (a leaf's vein
  /// lands on the partner's outline). When the curves' lengths disagree with t's scale, the fit
  /// is a similarity started from their ratio (the size of the elements, §4.6). t is kept when
  /// the fit carries less of p.
  Affine refined(const SampleSet& p, const SampleSet& q, const Affine& t) const {
    const double ratio = length_of(q) / std::max(length_of(p), 1e-300);
    const bool off = std::abs(std::log(ratio / similarity_scale(t))) > std::log1p(kScaledClass);
    std::size_t used = 0;
    double rms = 0.0;
    const Affine fitted = closest_point_fit(p, off ? length_scaled(p, q, t) : t, off || is_scaled(t), used, rms);
    return double(used) >= kCorrespondShare * double(p.size()) ? fitted : t;
  }

  /// The samples of element `e` on the runs that `hits` lie on.
  SampleSet on_runs_of(std::size_t e, const SampleSet& hits) const {
    std::set<std::uint32_t> runs;
    for (std::uint32_t h : hits) runs.insert(s_.run_[h]);
    SampleSet out;
    for (std::uint32_t k : sets_[e])
      if (runs.count(s_.run_[k])) out.push_back(k);
    return out;
  }

  /// The rms distance at which rigid `t` carries each sample of `a` onto the sample in the same
  /// place of `b`, when every one lies within kExactShare of the tolerance (the same path data
  /// placed again); −1 otherwise.
  double in_place(const SampleSet& a, const SampleSet& b, const Affine& t) const {
    if (a.size() != b.size() || a.empty() || is_scaled(t)) return -1.0;
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Point d = s_.point(a[k]) * t - s_.point(b[k]);
      if (!(Geom::dot(d, d) <= kExactShare * kExactShare * tol_ * tol_)) return -1.0;
      sum += Geom::dot(d, d);
    }
    return std::sqrt(sum / double(a.size()));
  }

  /// Does t carry at least kCorrespondShare of `set`'s samples onto samples of element
  /// `target`? The samples are tested until the answer is settled either way; a set that t
  /// carries in place onto the target's samples is (in_place).
  bool carries_onto(const SampleSet& set, const Affine& t, std::size_t target) const {
    if (set.empty()) return false;
    if (in_place(set, sets_[target], t) >= 0) return true;
    const double n = double(set.size());
    std::size_t ok = 0;
    for (std::size_t k = 0; k < set.size(); ++k) {
      if (double(ok) / n >= kCorrespondShare) return true;
      if (double(ok + set.size() - k) / n < kCorrespondShare) return false;
      std::uint32_t hit = 0;
      if (maps(set[k], t, hit) && owner_[hit] == long(target)) ++ok;
    }
    return double(ok) / n >= kCorrespondShare;
  }

  std::size_t add_element(const SampleSet& set) {
    for (std::uint32_t k : set) owner_[k] = long(sets_.size());
    sets_.push_back(set);
    return sets_.size() - 1;
  }

  void consider(const Match& m) {
    const long oi = owner_[m.i_], oj = owner_[m.j_];
    if (oi >= 0 && oi == oj) {  // a reflection of one element onto itself: its class is symmetric
      if (is_mirrored(m.transform_) && self_checked_.insert(oi).second &&
          carries_onto(sets_[std::size_t(oi)], m.transform_, std::size_t(oi)))
        self_maps_.push_back({sets_[std::size_t(oi)], m.transform_});
      return;
    }
    if (!options_.outline_pieces_ && s_.run_[m.i_] == s_.run_[m.j_] && s_.runs_[s_.run_[m.i_]].closed_)
      return;  // two pieces of one closed outline: its own symmetry, not two elements
    if (oi >= 0 && oj >= 0) {
      // One rigid and one mirrored correspondence per pair at most; the better fit wins later.
      if (!checked_.insert({std::min(oi, oj), std::max(oi, oj), is_mirrored(m.transform_)}).second) return;
      if (lengths_agree(sets_[std::size_t(oi)], sets_[std::size_t(oj)], m.transform_) &&
          carries_onto(sets_[std::size_t(oi)], m.transform_, std::size_t(oj)))
        links_.push_back({std::size_t(oi), std::size_t(oj), m.transform_});
      return;
    }
    if (oi >= 0) {  // grow the free side instead
      Match back = m;
      std::swap(back.i_, back.j_);
      back.transform_ = m.transform_.inverse();
      consider(back);
      return;
    }
    if (attempts_[m.i_]++ >= kMaxAttempts) return;
    if (oj >= 0) {
      const auto it = partner_failures_.find(std::size_t(oj));
      if (it != partner_failures_.end() && it->second >= kMaxPartnerFailures) return;
    }
    SampleSet hits;
    Affine t = m.transform_;
    SampleSet p = grow(m.i_, m.j_, t, hits);
    const SampleRun& run = s_.runs_[s_.run_[m.i_]];
    // |E| > N/3 (Eq. 3); a stretch of a much longer curve (leaves drawn with their stem in one
    // outline) counts once it holds kLongCurveSamples.
    const bool same_run = s_.run_[m.i_] == s_.run_[m.j_];
    if (p.size() < kLongCurveSamples &&
        (same_run || double(p.size()) <= options_.min_fraction_ * double(run.size())))
      return;
    if (oj >= 0) {  // the partner exists: p must map onto it
      int& failures = partner_failures_[std::size_t(oj)];
      if (!carries_onto(p, t, std::size_t(oj))) {
        ++failures;
        return;
      }
      const Affine grown = t;  // the lengths are checked against the match's own scale
      // add_curves only lengthens p: one already too long for its partner stays so.
      if (length_of(p) * similarity_scale(grown) > (1 + kLengthTolerance) * length_of(sets_[std::size_t(oj)])) return;
      t = refined(p, on_runs_of(std::size_t(oj), hits), t);
      SampleSet none;
      add_curves(p, none, t, oj);
      if (!lengths_agree(p, sets_[std::size_t(oj)], grown)) {
        ++failures;
        return;
      }
      links_.push_back({add_element(p), std::size_t(oj), t});
      return;
    }
    SampleSet q = span(s_.run_[m.j_], hits);
    if (same_run && !apart_on_run(p, q)) return;
    // add_curves below only adds to p and q: a pair that overlaps already, or whose image lies
    // on an element made, is refused before the refit and the search for curves.
    if (overlap_or_owned(p, q)) return;
    const Affine grown = t;  // the lengths are checked against the match's own scale
    t = refined(p, q, t);
    add_curves(p, q, t, -1);
    if (overlap_or_owned(p, q)) return;
    if (length_of(p) < options_.min_length_ * s_.scale_.scene_size_ || !lengths_agree(p, q, grown)) return;
    const std::size_t a = add_element(p);
    const std::size_t b = add_element(q);
    links_.push_back({a, b, t});
  }

  double length_of(const SampleSet& set) const {
    double len = 0.0;
    for (std::uint32_t k : set) len += s_.weight_[k];
    return len;
  }

  /// Least-squares refit of a correspondence's transform on the samples it carries, and how
  /// badly it fits: rms residual plus the tolerance times the share of samples it misses. One
  /// that carries its element in place (in_place: the fit would only return it) is kept.
  std::pair<Affine, double> refit(const Link& link) const {
    if (const double rms = in_place(sets_[link.a_], sets_[link.b_], link.t_); rms >= 0) return {link.t_, rms};
    // A match's scale comes from a ratio of curvatures (§4.3) and is rough; the lengths of the
    // two elements give it better. Start from that scale, the match's rotation, and the map of
    // centroid onto centroid.
    const Affine start = is_scaled(link.t_) ? length_scaled(sets_[link.a_], sets_[link.b_], link.t_) : link.t_;
    std::size_t used = 0;
    double rms = 0.0;
    const Affine t = closest_point_fit(sets_[link.a_], start, is_scaled(link.t_), used, rms);
    const double missed = 1.0 - double(used) / double(std::max<std::size_t>(sets_[link.a_].size(), 1));
    return {t, rms + tol_ * missed};
  }

  Point centroid_of(const SampleSet& set) const {
    Point c(0, 0);
    double w = 0.0;
    for (std::uint32_t k : set) {
      c += s_.weight_[k] * s_.point(k);
      w += s_.weight_[k];
    }
    return w > 0 ? c / w : s_.point(set.front());
  }

  Element describe(const SampleSet& set) const {
    Element e;
    double wsum = 0.0;
    Point nsum(0, 0);
    e.signature_min_ = std::numeric_limits<double>::infinity();
    e.signature_max_ = -std::numeric_limits<double>::infinity();
    Geom::Rect box(s_.point(set.front()), s_.point(set.front()));
    std::map<std::size_t, std::set<int>> sources;
    std::map<std::uint32_t, std::size_t> per_run;
    for (std::uint32_t k : set) {
      const double w = s_.weight_[k];
      wsum += w;
      nsum += s_.normal(k);
      e.signature_min_ = std::min(e.signature_min_, s_.curvature_[k]);
      e.signature_max_ = std::max(e.signature_max_, s_.curvature_[k]);
      box.expandTo(s_.point(k));
      const SceneCurve& curve = scene_.curves_[s_.runs_[s_.run_[k]].curve_];
      sources[curve.node_].insert(curve.subpath_);
      ++per_run[s_.run_[k]];
    }
    e.centroid_ = centroid_of(set);  // Eq. 4
    e.length_ = wsum;
    e.normal_sum_ = nsum;
    e.bbox_ = box;
    for (const auto& [node, subs] : sources) e.sources_.push_back({node, {subs.begin(), subs.end()}});
    // Ranges: maximal (cyclic) stretches of consecutive samples per run.
    e.whole_subpaths_ = true;
    for (const auto& [r, count] : per_run) {
      const SampleRun& run = s_.runs_[r];
      const std::size_t n = run.size();
      if (count == n) {
        e.ranges_.push_back({r, run.begin_, run.end_});
        continue;
      }
      e.whole_subpaths_ = false;
      std::vector<bool> in(n, false);
      for (std::uint32_t k : set)
        if (s_.run_[k] == r) in[k - run.begin_] = true;
      std::size_t start = 0;  // on closed runs begin outside, so no stretch is cut in two
      if (run.closed_)
        while (in[start]) ++start;
      for (std::size_t step = 0; step < n;) {
        const std::size_t p = (start + step) % n;
        if (!in[p]) {
          ++step;
          continue;
        }
        std::size_t len = 0;
        while (step + len < n && in[(start + step + len) % n]) ++len;
        const std::size_t end = p + len;  // past n: wraps around a closed run
        e.ranges_.push_back({r, run.begin_ + p, run.begin_ + (end <= n ? end : end - n)});
        step += len;
      }
    }
    return e;
  }

  /// Classes by union-find over correspondences (build_classes), best fits first so that frames
  /// are mirrored only where no rotation explains the element; frames by composing refitted
  /// transforms from the prototype (the element with the smallest index) outwards.
  Elements finish() {
    Elements out;
    for (const SampleSet& set : sets_) out.elements_.push_back(describe(set));
    // Best fitting correspondences first; a mirrored one must fit clearly better than a rigid
    // one to win (a symmetric motif is a rotated copy, not a mirrored one).
    // The refits are independent (N = 3000: about 100,000 of them): chunks on the threads, each
    // writing its own slots.
    std::vector<std::pair<double, Link>> ranked(links_.size());
    constexpr std::size_t kChunk = 64;
    parallel_for_chunks(links_.size(), kChunk, threads_, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        const Link& l = links_[k];
        auto [t, cost] = refit(l);
        ranked[k] = {is_mirrored(t) ? cost * kMirrorBias + kMirrorFloor * tol_ : cost, {l.a_, l.b_, t}};
      }
    });
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<Correspondence> links;
    for (const auto& r : ranked) links.push_back(r.second);
    build_classes(out, links, kScaledClass);
    // A reflection of one element onto itself makes its class symmetric (§4.5 pairs may then
    // use either frame): in prototype terms, S = F_e · t · F_e⁻¹.
    for (const auto& [set, t] : self_maps_) {
      const long o = owner_[set.front()];
      if (o < 0) continue;
      ElementClass& cls = out.classes_[out.elements_[std::size_t(o)].class_];
      if (cls.symmetric_) continue;
      const Affine& f = out.elements_[std::size_t(o)].from_prototype_;
      cls.symmetric_ = true;
      cls.self_reflection_ = f * t * f.inverse();
    }
    return out;
  }

  const Scene& scene_;
  const Samples& s_;
  const ElementOptions& options_;
  int threads_ = 1;
  SampleIndex index_;
  double tol_;
  std::vector<long> owner_;  ///< element of each sample, or -1
  std::vector<bool> circle_ = std::vector<bool>(s_.runs_.size(), false);  ///< runs that grow into no element
  std::vector<SampleSet> sets_;
  std::vector<Link> links_;
  std::set<std::tuple<long, long, bool>> checked_;
  std::set<long> self_checked_;
  std::vector<int> attempts_ = std::vector<int>(s_.size(), 0);
  std::map<std::size_t, int> partner_failures_;  ///< per element: failed growths onto it
  std::vector<std::pair<SampleSet, Affine>> self_maps_;
  bgi::rtree<std::pair<BBox, std::uint32_t>, bgi::rstar<16>> run_tree_;
};

}  // namespace

Elements find_elements(const Scene& scene, const Samples& samples, const std::vector<Match>& matches,
                       const ElementOptions& options, int threads) {
  if (samples.size() == 0) return {};
  return ElementFinder(scene, samples, options, threads).run(matches);
}

}  // namespace vecsym
