// Glide reflections along paths (paper §4.5, its future work): mirrored elements that alternate
// sides of a path, found through a phantom at the midpoint of each consecutive pair; and the
// classes of a motif and its mirror image joined into one.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <2geom/transforms.h>

#include "vecsym/curve_length.h"
#include "arrangement_limits.h"
#include "transform_fit.h"

namespace vecsym {
namespace arrangement_detail {
namespace {

/// Neighbours examined per element: a glide's partners are an element's nearest neighbours (its
/// predecessor and successor), not farther elements that happen to be turned by as much.
constexpr int kGlideNeighbours = 2;
/// Phantoms per element: its predecessor and its successor along the path.
constexpr std::size_t kPartners = 2;
/// Mean |cos| between the pairs' chords and the chain direction (cos 60°): the pairs follow
/// the path, unlike §4.5's mirror pairs that straddle it.
constexpr double kChordAlignment = 0.5;

/// The map carrying element a onto element b (world coordinates). In a symmetric class only
/// between rotation frames: its mirrored frames are arbitrary (a symmetric motif's mirror image is
/// itself), so only a turn can flip there.
std::optional<Affine> element_map(const Elements& elements, const ElementClass& element_class, std::size_t a,
                                  std::size_t b) {
  const Affine& fa = elements.elements_[a].from_prototype_;
  const Affine& fb = elements.elements_[b].from_prototype_;
  if (element_class.symmetric_ && (fa.det() < 0 || fb.det() < 0)) return std::nullopt;
  return fa.inverse() * fb;
}

}  // namespace

std::vector<Item> glide_phantoms(const Elements& elements, const ElementClass& element_class,
                                 const std::vector<bool>& skip, const ArrangementOptions& options) {
  std::vector<std::size_t> members;
  for (std::size_t e : element_class.elements_)
    if (!skip[e]) members.push_back(e);
  if (members.size() < 2) return {};
  std::vector<Item> singles;
  for (std::size_t e : members) singles.push_back(element_item(elements, e));
  const double max_size_jump = std::log1p(options.scale_tolerance_);
  const double max_turn = options.max_turn_deg_ * kDegree;
  std::vector<std::vector<std::pair<double, std::uint32_t>>> near(members.size());
  for (const Pair& p : candidate_pairs(singles, kGlideNeighbours)) {
    const Element& a = elements.elements_[members[p.a_]];
    const Element& b = elements.elements_[members[p.b_]];
    if (std::abs(std::log(singles[p.a_].size_ / std::max(singles[p.b_].size_, 1e-300))) > max_size_jump)
      continue;
    const auto map = element_map(elements, element_class, members[p.a_], members[p.b_]);
    if (!map) continue;
    const Affine& t = *map;
    if (t.det() < 0) {
      // A mirror pair is an involution (§4.5 phantoms); a glide carries C(b) on past C(a).
      if (Geom::distance(b.centroid_ * t, a.centroid_) <= options.distance_tolerance_ * p.distance_) continue;
    } else if (std::abs(rotation_angle(t)) <= max_turn) {
      continue;  // turned no more than a path turns: neighbours of a plain arrangement
    }
    near[p.a_].push_back({p.distance_, p.b_});
    near[p.b_].push_back({p.distance_, p.a_});
  }
  for (auto& n : near) {
    std::stable_sort(n.begin(), n.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    if (n.size() > kPartners) n.resize(kPartners);
  }
  // Mutual partners: a graph of degree ≤ 2 whose paths and cycles are the alternating sequences.
  std::vector<std::vector<std::uint32_t>> adjacent(members.size());
  for (std::uint32_t a = 0; a < members.size(); ++a)
    for (const auto& [d, b] : near[a])
      if (std::any_of(near[b].begin(), near[b].end(), [&](const auto& x) { return x.second == a; }))
        adjacent[a].push_back(b);
  std::vector<bool> seen(members.size(), false);
  auto walk = [&](std::uint32_t start) {
    std::vector<std::uint32_t> seq{start};
    seen[start] = true;
    for (std::uint32_t cur = start;;) {
      const auto next = std::find_if(adjacent[cur].begin(), adjacent[cur].end(), [&](std::uint32_t x) { return !seen[x]; });
      if (next == adjacent[cur].end()) break;
      cur = *next;
      seen[cur] = true;
      seq.push_back(cur);
    }
    return seq;
  };
  std::vector<std::vector<std::uint32_t>> sequences;
  for (std::uint32_t a = 0; a < members.size(); ++a)
    if (!seen[a] && adjacent[a].size() == 1) sequences.push_back(walk(a));
  for (std::uint32_t a = 0; a < members.size(); ++a)
    if (!seen[a] && adjacent[a].size() == 2) sequences.push_back(walk(a));
  // One phantom per disjoint consecutive pair: the midpoints of (1st, 2nd), (3rd, 4th), … are
  // evenly spaced also where the path bends (those of (2nd, 3rd) shift the other way); of the two
  // ways to pair a sequence, the one with the steadier spacing.
  std::vector<Item> phantoms;
  for (const auto& seq : sequences) {
    std::vector<Item> best;
    double best_spread = std::numeric_limits<double>::infinity();
    for (std::size_t parity = 0; parity < 2 && parity + 1 < seq.size(); ++parity) {
      std::vector<Item> pairs;
      for (std::size_t k = parity; k + 1 < seq.size(); k += 2)
        pairs.push_back({0.5 * (singles[seq[k]].centroid_ + singles[seq[k + 1]].centroid_),
                         0.5 * (singles[seq[k]].size_ + singles[seq[k + 1]].size_),
                         {members[seq[k]], members[seq[k + 1]]}});
      std::vector<double> steps;
      for (std::size_t k = 1; k < pairs.size(); ++k) steps.push_back(std::log(Geom::distance(pairs[k - 1].centroid_, pairs[k].centroid_) + 1e-300));
      double spread = 0.0;
      if (!steps.empty()) {
        const double mean = std::accumulate(steps.begin(), steps.end(), 0.0) / double(steps.size());
        for (double x : steps) spread += (x - mean) * (x - mean);
        spread /= double(steps.size());
      }
      if (pairs.size() > best.size() || (pairs.size() == best.size() && spread < best_spread)) {
        best = std::move(pairs);
        best_spread = spread;
      }
    }
    phantoms.insert(phantoms.end(), best.begin(), best.end());
  }
  return phantoms;
}

bool glide_chain(const std::vector<Item>& phantoms, const Chain& chain, const Elements& elements) {
  const std::size_t n = chain.items_.size();
  if (n < 2) return false;
  double alignment = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Item& p = phantoms[chain.items_[k]];
    const Point prev = phantoms[chain.items_[k == 0 ? (chain.closed_ ? n - 1 : 0) : k - 1]].centroid_;
    const Point next = phantoms[chain.items_[k + 1 == n ? (chain.closed_ ? 0 : n - 1) : k + 1]].centroid_;
    const Point chord = elements.elements_[p.elements_[1]].centroid_ - elements.elements_[p.elements_[0]].centroid_;
    const double norm = Geom::L2(next - prev) * Geom::L2(chord);
    alignment += norm > 0 ? std::abs(Geom::dot(chord, next - prev)) / norm : 0.0;
  }
  return alignment / double(n) > kChordAlignment;
}

Arrangement build_glide_arrangement(const std::vector<Item>& units, bool closed, const Elements& elements,
                                    const ArrangementOptions& options) {
  // The path, kind and scale step are those of the phantoms (one element stands in for each).
  std::vector<Item> stand_ins = units;
  for (Item& u : stand_ins) u.elements_.resize(1);
  Arrangement a = build_arrangement(stand_ins, closed, elements, options);
  const std::vector<double> at = a.positions_;
  double length = 0.0;
  for (std::size_t k = 0; k < a.path_.size_default(); ++k) length += curve_length(a.path_[k], 1e-4);
  // Each phantom's two elements in path order: the one nearer the next phantom second.
  a.elements_.clear();
  a.positions_.clear();
  const std::size_t n = units.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::size_t> m = units[k].elements_;
    const bool last = k + 1 == n && !closed;
    const Point toward = last ? units[k - 1].centroid_ : units[(k + 1) % n].centroid_;
    const double d0 = Geom::distance(elements.elements_[m[0]].centroid_, toward);
    const double d1 = Geom::distance(elements.elements_[m[1]].centroid_, toward);
    if (last ? d1 < d0 : d0 < d1) std::swap(m[0], m[1]);  // nearer the next: second; on the last unit, nearer the previous: first
    const double step = k + 1 < n ? at[k + 1] - at[k] : (k > 0 ? at[k] - at[k - 1] : 0.0);
    a.elements_.push_back(m[0]);
    a.positions_.push_back(std::clamp(at[k] - 0.25 * step, 0.0, length));
    a.elements_.push_back(m[1]);
    a.positions_.push_back(std::clamp(at[k] + 0.25 * step, 0.0, length));
  }
  // Spacing between consecutive elements along the path: half the glide's period.
  a.spacing_ *= 0.5;
  a.pairs_.clear();
  a.mirrored_ = false;
  a.glide_ = true;
  return a;
}

}  // namespace arrangement_detail

namespace {

/// Refinement rounds of the mirror fit, start angles tried, subdivisions of a sample step.
constexpr int kFitRounds = 10;
constexpr int kStartAngles = 24;
constexpr int kDensify = 4;
/// Relative tolerance on the length ratio of two prototypes against the fitted scale.
constexpr double kLengthTolerance = 0.15;

/// Sample positions of an element, and the same densified along each run (for nearest points).
std::vector<Point> element_points(const Samples& samples, const Element& e, int densify) {
  std::vector<Point> out;
  for (const SampleRange& r : e.ranges_) {
    const SampleRun& run = samples.runs_[r.run_];
    std::vector<std::size_t> idx;
    if (r.end_ > r.begin_) {
      for (std::size_t i = r.begin_; i < r.end_; ++i) idx.push_back(i);
    } else {
      for (std::size_t i = r.begin_; i < run.end_; ++i) idx.push_back(i);
      for (std::size_t i = run.begin_; i < r.end_; ++i) idx.push_back(i);
    }
    const bool whole_closed = run.closed_ && idx.size() == run.size();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Point p = samples.point(idx[k]);
      out.push_back(p);
      if (densify <= 1 || (k + 1 == idx.size() && !whole_closed)) continue;
      const Point q = samples.point(idx[(k + 1) % idx.size()]);
      for (int j = 1; j < densify; ++j) out.push_back(p + (q - p) * (double(j) / densify));
    }
  }
  return out;
}

/// Root-mean-square distance from each of `from` to its nearest point of `to` (of equally near
/// ones, the first in `to`); fills `nearest`. `to` is sorted by x once and each query scans out
/// from its own x until the x gap alone exceeds the best distance: the same nearest points as
/// comparing every pair, in about n log n instead of n² (two densified elements of a few
/// thousand points each made this loop the largest cost of element growing on big drawings).
double nearest_rms(const std::vector<Point>& from, const std::vector<Point>& to, std::vector<Point>* nearest) {
  double sum = 0.0;
  if (nearest) nearest->clear();
  std::vector<std::size_t> by_x(to.size());
  std::iota(by_x.begin(), by_x.end(), std::size_t(0));
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return to[a][Geom::X] < to[b][Geom::X] || (to[a][Geom::X] == to[b][Geom::X] && a < b);
  });
  std::vector<double> xs(to.size());
  for (std::size_t k = 0; k < by_x.size(); ++k) xs[k] = to[by_x[k]][Geom::X];
  for (const Point& p : from) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_index = to.size();
    auto consider = [&](std::size_t k) {
      const std::size_t i = by_x[k];
      const double d = Geom::distanceSq(p, to[i]);
      if (d < best || (d == best && i < best_index)) {
        best = d;
        best_index = i;
      }
    };
    const std::size_t start = std::size_t(std::lower_bound(xs.begin(), xs.end(), p[Geom::X]) - xs.begin());
    // dx² ≤ distanceSq in floating point too, so a point past dx² > best is never nearer.
    for (std::size_t k = start; k < xs.size(); ++k) {
      const double dx = xs[k] - p[Geom::X];
      if (dx * dx > best) break;
      consider(k);
    }
    for (std::size_t k = start; k-- > 0;) {
      const double dx = p[Geom::X] - xs[k];
      if (dx * dx > best) break;
      consider(k);
    }
    sum += best;
    if (nearest) nearest->push_back(best_index < to.size() ? to[best_index] : p);
  }
  return from.empty() ? std::numeric_limits<double>::infinity() : std::sqrt(sum / double(from.size()));
}

/// An orientation-reversing similarity carrying element a's curves onto element b's, when one
/// fits within `limit` both ways (iterated closest points from evenly spread start angles).
std::optional<Affine> mirror_fit(const Samples& samples, const Element& a, const Element& b, double limit) {
  const std::vector<Point> pa = element_points(samples, a, 1), pb = element_points(samples, b, 1);
  const std::vector<Point> da = element_points(samples, a, kDensify), db = element_points(samples, b, kDensify);
  if (pa.size() < 3 || pb.size() < 3) return std::nullopt;
  const double s0 = b.length_ / std::max(a.length_, 1e-300);
  std::optional<Affine> best;
  double best_rms = limit;
  std::vector<Point> target;
  for (int k = 0; k < kStartAngles; ++k) {
    Affine t = Geom::Translate(-a.centroid_) * Geom::Scale(s0, -s0) * Geom::Rotate(2 * kPi * k / kStartAngles) *
               Geom::Translate(b.centroid_);
    for (int round = 0; round < kFitRounds; ++round) {
      std::vector<Point> mapped;
      for (const Point& p : pa) mapped.push_back(p * t);
      nearest_rms(mapped, db, &target);
      const TransformFit fit = fit_similarity(pa, target, true, true);
      if (!fit.ok_) break;
      t = fit.transform_;
    }
    std::vector<Point> mapped_a, mapped_dense;
    for (const Point& p : pa) mapped_a.push_back(p * t);
    for (const Point& p : da) mapped_dense.push_back(p * t);
    const double rms = std::max(nearest_rms(mapped_a, db, nullptr), nearest_rms(pb, mapped_dense, nullptr));
    if (rms < best_rms && std::abs(std::log(similarity_scale(t) / s0)) < std::log1p(kLengthTolerance)) {
      best_rms = rms;
      best = t;
    }
  }
  return best;
}

}  // namespace

void join_mirrored_classes(const Samples& samples, Elements& elements, double tolerance) {
  for (std::size_t ca = 0; ca < elements.classes_.size(); ++ca) {
    for (std::size_t cb = ca + 1; cb < elements.classes_.size(); ++cb) {
      const ElementClass& a = elements.classes_[ca];
      const ElementClass& b = elements.classes_[cb];
      if (a.symmetric_ || b.symmetric_) continue;  // a symmetric motif is its own mirror image
      const Element& pa = elements.elements_[a.prototype_];
      const Element& pb = elements.elements_[b.prototype_];
      if (std::abs(std::log(pb.length_ / std::max(pa.length_, 1e-300))) > std::log1p(kLengthTolerance)) continue;
      const double diagonal = std::hypot(pa.bbox_.width(), pa.bbox_.height());
      const auto t = mirror_fit(samples, pa, pb, tolerance * diagonal * std::sqrt(pb.length_ / pa.length_));
      if (!t) continue;
      // Class b joins class a: prototype a → prototype b (mirrored) → element.
      std::vector<std::size_t> moved = b.elements_;
      for (std::size_t e : moved) {
        Element& el = elements.elements_[e];
        el.from_prototype_ = *t * el.from_prototype_;
        el.frame_ = frame_from_affine(el.from_prototype_);
        el.class_ = ca;
      }
      ElementClass& joined = elements.classes_[ca];
      joined.elements_.insert(joined.elements_.end(), moved.begin(), moved.end());
      std::sort(joined.elements_.begin(), joined.elements_.end());
      elements.classes_.erase(elements.classes_.begin() + long(cb));
      for (Element& el : elements.elements_)
        if (el.class_ > cb) --el.class_;
      --cb;
    }
  }
}

}  // namespace vecsym
