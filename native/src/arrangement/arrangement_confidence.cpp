// rate_arrangements(): the evidence that a found chain is an arrangement a designer drew, read
// from the chain's steps (§4.4 spacing, §4.6 scale step and spacing rule, §4.4 smooth paths) and
// from the art between its elements.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>

#include "arrangement_detail.h"
#include "vecsym/curve_length.h"

namespace vecsym {

namespace {

using arrangement_detail::CentroidTree;
using arrangement_detail::Item;

/// A step keeps the spacing rule when it is within this fraction of the chain's median step.
constexpr double kSpacingTolerance = 0.2;
/// The single turn of a row of three, or the two of a Z-shaped row of four, stays within this
/// (degrees).
constexpr double kSmoothTurnChangeDeg = 35.0;
/// Rows of at most this many units must keep their elements' orientation.
constexpr std::size_t kOrientationUnits = 4;
/// Consecutive elements keep their orientation within this (degrees).
constexpr double kOrientationToleranceDeg = 25.0;
/// Turns sharper than this (degrees), alternating in sign, make a zig-zag.
constexpr double kZigZagTurnDeg = 15.0;
/// Consecutive elements whose boxes overlap by more than this share of the smaller box lie on
/// top of each other: copies stacked as a shadow or an outline, not elements along a path.
constexpr double kStackedOverlap = 0.8;
/// Unrelated art crosses the path when it meets it at more than this angle (degrees); art that
/// runs along the path (a stem the elements sit on) does not cross it.
constexpr double kCrossingAngleDeg = 30.0;
/// An element of the arrangement's classes outside it, nearer a unit than this share of the
/// unit's shorter step, means the chain picks elements out of a cluster (leaves of neighbouring
/// sprigs) instead of following a row.
constexpr double kCrowding = 0.6;
/// Boxes of the arrangement's elements are grown by this share of their size before the path
/// between them is searched for crossings (the element's own outline ends there).
constexpr double kBoxMargin = 0.1;

/// The units an arrangement steps through, in path order: one per element, one phantom per
/// mirrored pair (§4.5), or for a glide reflection the midpoint of each pair of consecutive
/// elements (one on each side of the axis).
std::vector<Item> step_units(const Arrangement& a, const Elements& elements) {
  if (!a.glide_) return arrangement_detail::arrangement_items(a, elements);
  std::vector<Item> units;
  for (std::size_t k = 0; k + 1 < a.elements_.size(); k += 2) {
    const std::size_t e = a.elements_[k], f = a.elements_[k + 1];
    units.push_back({0.5 * (elements.elements_[e].centroid_ + elements.elements_[f].centroid_),
                     arrangement_detail::element_size(elements, e), {e, f}});
  }
  return units;
}

/// The median; of an even count, the mean of the middle two (two steps of 36 and 45 have the
/// reference 40.5, not 45, which would put the 36 at the tolerance's edge).
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + long(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

double share(std::size_t good, std::size_t total) { return total == 0 ? 1.0 : double(good) / double(total); }

/// Every element of a unit, group elements with their parts.
std::vector<std::size_t> unit_elements(const Item& unit, const Elements& elements) {
  std::vector<std::size_t> out;
  for (std::size_t e : unit.elements_) {
    out.push_back(e);
    for (std::size_t m : elements.elements_[e].members_) out.push_back(m);
  }
  return out;
}

/// The segments between consecutive samples of every run, in a uniform grid for the crossing
/// queries of all arrangements.
class SegmentGrid {
 public:
  explicit SegmentGrid(const Samples& samples) : s_(samples) {
    if (samples.size() == 0) return;
    Geom::Rect box(samples.point(0), samples.point(0));
    for (std::size_t i = 0; i < samples.size(); ++i) box.expandTo(samples.point(i));
    origin_ = box.min();
    cell_ = std::max({4.0 * samples.spacing_, std::max(box.width(), box.height()) / 512.0, 1e-9});
    nx_ = long(box.width() / cell_) + 1;
    ny_ = long(box.height() / cell_) + 1;
    std::vector<std::vector<std::uint32_t>> cells(std::size_t(nx_ * ny_));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const long j = samples.neighbour(i, 1);
      if (j < 0) continue;
      for_cells(Geom::Rect(samples.point(i), samples.point(std::size_t(j))),
                [&](std::size_t c) { cells[c].push_back(std::uint32_t(i)); });
    }
    start_.push_back(0);
    for (const auto& c : cells) {
      items_.insert(items_.end(), c.begin(), c.end());
      start_.push_back(std::uint32_t(items_.size()));
    }
  }

  /// Does a segment of art not owned (owned[sample] == 0) cross a→b steeply, at a point outside
  /// every box of `clear`?
  bool crossed(Point a, Point b, const std::vector<char>& owned, const std::vector<Geom::Rect>& clear) const {
    if (items_.empty()) return false;
    const Point d = b - a;
    const double len = Geom::L2(d);
    if (len <= 0) return false;
    const double min_sin = std::sin(kCrossingAngleDeg * M_PI / 180.0);
    bool hit = false;
    for_cells(Geom::Rect(a, b), [&](std::size_t c) {
      for (std::uint32_t k = start_[c]; k < start_[c + 1] && !hit; ++k) {
        const std::size_t i = items_[k];
        const std::size_t j = std::size_t(s_.neighbour(i, 1));
        if (owned[i] || owned[j]) continue;
        const Point p = s_.point(i), e = s_.point(j) - p;
        const double denom = Geom::cross(d, e);
        const double elen = Geom::L2(e);
        if (elen <= 0 || std::abs(denom) < min_sin * len * elen) continue;  // parallel or shallow
        const double t = Geom::cross(p - a, e) / denom, u = Geom::cross(p - a, d) / denom;
        if (t < 0 || t > 1 || u < 0 || u > 1) continue;
        const Point x = a + t * d;
        if (std::none_of(clear.begin(), clear.end(), [&](const Geom::Rect& r) { return r.contains(x); })) hit = true;
      }
    });
    return hit;
  }

 private:
  template <class F>
  void for_cells(const Geom::Rect& r, F&& f) const {
    const long x0 = clamp_x(r.left()), x1 = clamp_x(r.right());
    const long y0 = clamp_y(r.top()), y1 = clamp_y(r.bottom());
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) f(std::size_t(y * nx_ + x));
  }
  long clamp_x(double v) const { return std::clamp(long(std::floor((v - origin_.x()) / cell_)), 0L, nx_ - 1); }
  long clamp_y(double v) const { return std::clamp(long(std::floor((v - origin_.y()) / cell_)), 0L, ny_ - 1); }

  const Samples& s_;
  Point origin_;
  double cell_ = 1.0;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, items_;
};

/// The samples of every element of the arrangements (group elements with their parts): art that
/// belongs to an arrangement is not unrelated to another one along the same path (the classes
/// of a merged arrangement, §4.7, alternate along it).
std::vector<char> arranged_samples(const std::vector<Arrangement>& arrangements, const Elements& elements,
                                   const Samples& samples) {
  std::vector<char> owned(samples.size(), 0);
  for (const Arrangement& a : arrangements)
    for (const Item& u : step_units(a, elements))
      for (std::size_t e : unit_elements(u, elements))
        for (const SampleRange& r : elements.elements_[e].ranges_) {
          const SampleRun& run = samples.runs_[r.run_];
          if (r.end_ > r.begin_) {
            std::fill(owned.begin() + long(r.begin_), owned.begin() + long(r.end_), 1);
          } else {
            std::fill(owned.begin() + long(r.begin_), owned.begin() + long(run.end_), 1);
            std::fill(owned.begin() + long(run.begin_), owned.begin() + long(r.end_), 1);
          }
        }
  return owned;
}

/// The units of each class, in path order (one sequence for an arrangement of one class).
std::vector<std::vector<std::size_t>> class_sequences(const std::vector<Item>& units, const Elements& elements) {
  std::vector<std::vector<std::size_t>> by_class;
  std::vector<std::size_t> class_ids;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const std::size_t c = elements.elements_[units[k].elements_.front()].class_;
    const auto at = std::find(class_ids.begin(), class_ids.end(), c);
    if (at == class_ids.end()) {
      class_ids.push_back(c);
      by_class.push_back({k});
    } else {
      by_class[std::size_t(at - class_ids.begin())].push_back(k);
    }
  }
  return by_class;
}

/// The share of steps along which the elements keep their orientation, either to the path (a
/// ring of leaves turning with it) or on the page (a row along a curve, all upright), taken
/// modulo a half turn (a card's pips stand alternately upright and upside down). Elements
/// copied at random poses (decoys) rarely agree. Glide reflections flip every other element and
/// are left to their own test (glide_chain).
double orientation_share(const Arrangement& a, const std::vector<Item>& units, const Elements& elements) {
  if (a.glide_) return 1.0;
  auto half_turn_gap = [](double x) { return std::abs(std::remainder(x, 180.0)); };
  std::size_t to_path = 0, on_page = 0, total = 0;
  for (const auto& seq : class_sequences(units, elements)) {
    const std::size_t m = seq.size();
    if (m < 2) continue;
    // The path's direction at each unit: the chord through its neighbours; at an open end,
    // extrapolated from the end step as far again as the next unit's direction lies from it.
    auto dir = [&](std::size_t i, std::size_t j) {
      const Point d = units[seq[j]].centroid_ - units[seq[i]].centroid_;
      return std::atan2(d.y(), d.x()) * 180.0 / M_PI;
    };
    std::vector<double> tangent(m);
    for (std::size_t k = 0; k < m; ++k) {
      if (a.closed_) tangent[k] = dir((k + m - 1) % m, (k + 1) % m);
      else if (k > 0 && k + 1 < m) tangent[k] = dir(k - 1, k + 1);
    }
    if (!a.closed_) {
      tangent[0] = m > 2 ? dir(0, 1) + std::remainder(dir(0, 1) - tangent[1], 360.0) : dir(0, 1);
      tangent[m - 1] = m > 2 ? dir(m - 2, m - 1) + std::remainder(dir(m - 2, m - 1) - tangent[m - 2], 360.0) : dir(0, 1);
    }
    std::vector<double> page, path;
    for (std::size_t k = 0; k < m; ++k) {
      const double angle = elements.elements_[units[seq[k]].elements_.front()].frame_.angle_deg_;
      page.push_back(angle);
      path.push_back(angle - tangent[k]);
    }
    for (std::size_t k = 0; k + 1 < m; ++k, ++total) {
      // An open end's direction is extrapolated: twice the tolerance on the steps at the ends.
      const bool at_end = !a.closed_ && (k == 0 || k + 2 == m);
      if (half_turn_gap(path[k + 1] - path[k]) <= (at_end ? 2.0 : 1.0) * kOrientationToleranceDeg) ++to_path;
      if (half_turn_gap(page[k + 1] - page[k]) <= kOrientationToleranceDeg) ++on_page;
    }
  }
  return share(std::max(to_path, on_page), total);
}

/// Each unit's arc length along the path (positions_; a pair's, or a glide unit's mean), or
/// none when the arrangement does not give one per element.
std::vector<double> unit_positions(const Arrangement& a, std::size_t units) {
  if (a.positions_.size() != a.elements_.size()) return {};
  const std::size_t per = a.mirrored_ || a.glide_ ? 2 : 1;
  if (units * per != a.positions_.size()) return {};
  std::vector<double> at;
  for (std::size_t k = 0; k < units; ++k)
    at.push_back(a.glide_ ? 0.5 * (a.positions_[2 * k] + a.positions_[2 * k + 1]) : a.positions_[per * k]);
  return at;
}

/// The share of steps that keep the spacing rule (distance, or distance ÷ size, within
/// kSpacingTolerance of the median step) and the scale step (§4.4, §4.6). Steps are taken
/// between consecutive units of one class: the classes of a merged arrangement (§4.7) alternate
/// along one path, each with its own offset from it.
double spacing_share(const Arrangement& a, const std::vector<Item>& units, const Elements& elements) {
  const std::vector<std::vector<std::size_t>> by_class = class_sequences(units, elements);
  const std::vector<double> at = unit_positions(a, units.size());
  double length = 0.0;
  for (std::size_t k = 0; k < a.path_.size_default(); ++k) length += curve_length(a.path_[k], 1e-4);
  // Along the path where it runs through the units' points (an offset path, §6, runs beside the
  // centroids); else between the centroids.
  auto distance = [&](std::size_t i, std::size_t j) {
    if (at.empty()) return Geom::distance(units[i].centroid_, units[j].centroid_);
    return at[j] > at[i] ? at[j] - at[i] : at[j] - at[i] + length;
  };
  const double log_step = std::log(std::max(a.scale_step_, 1e-300));
  std::size_t good = 0, total = 0;
  for (const auto& seq : by_class) {
    const std::size_t m = seq.size();
    const std::size_t steps = a.closed_ && m > 2 ? m : m - 1;
    // Merged classes step over the others: their scale step is the arrangement's to that power.
    const double power = double(units.size()) / double(m);
    std::vector<double> measure, growth;
    for (std::size_t k = 0; k < steps; ++k) {
      const Item& u = units[seq[k]];
      const Item& v = units[seq[(k + 1) % m]];
      const double d = distance(seq[k], seq[(k + 1) % m]);
      measure.push_back(a.rule_ == SpacingRule::kProportional ? d / std::max(u.size_, 1e-300) : d);
      growth.push_back(std::log(std::max(v.size_, 1e-300) / std::max(u.size_, 1e-300)));
    }
    const double ref = median(measure);
    for (std::size_t k = 0; k < steps; ++k, ++total)
      if (ref > 0 && std::abs(measure[k] / ref - 1.0) <= kSpacingTolerance &&
          std::abs(growth[k] - power * log_step) <= 2.0 * kSpacingTolerance)
        ++good;
  }
  return share(good, total);
}

/// The share of the path's turns that are not a zig-zag: a turn between two turns of the other
/// sign, all three sharper than kZigZagTurnDeg. An S-curve changes the sign of its turn once.
/// Rows of three and four have too few turns for that test: their single turn, or a Z of two,
/// must stay within kSmoothTurnChangeDeg. Mirror images that alternate are exempt.
double smooth_share(const Arrangement& a, const std::vector<Item>& units, const Elements& elements) {
  const std::size_t n = units.size();
  // Mirror images alternating sides zig-zag by design (a glide reflection, §4.5 future work).
  bool alternate = n > 2;
  for (std::size_t k = 0; k + 1 < n && alternate; ++k)
    alternate = elements.elements_[units[k].elements_.front()].frame_.mirrored_ !=
                elements.elements_[units[k + 1].elements_.front()].frame_.mirrored_;
  if (alternate) return 1.0;
  std::vector<double> turns;
  for (std::size_t k = 1; k < (a.closed_ ? n + 1 : n - 1); ++k) {
    const Point u = units[k % n].centroid_ - units[k - 1].centroid_;
    const Point v = units[(k + 1) % n].centroid_ - units[k % n].centroid_;
    turns.push_back(std::atan2(Geom::cross(u, v), Geom::dot(u, v)) * 180.0 / M_PI);
  }
  const std::size_t t = turns.size();
  auto sharp = [&](double x) { return std::abs(x) > kZigZagTurnDeg; };
  if (!a.closed_ && t == 1) return std::abs(turns[0]) <= kSmoothTurnChangeDeg ? 1.0 : 0.0;
  if (!a.closed_ && t == 2) {
    const bool z = turns[0] * turns[1] < 0 && std::abs(turns[0]) > kSmoothTurnChangeDeg &&
                   std::abs(turns[1]) > kSmoothTurnChangeDeg;
    return z ? 0.0 : 1.0;
  }
  std::size_t rough = 0, tested = 0;
  for (std::size_t k = a.closed_ ? 0 : 1; k < (a.closed_ ? t : t - 1); ++k, ++tested) {
    const double p = turns[(k + t - 1) % t], q = turns[k], r = turns[(k + 1) % t];
    if (sharp(p) && sharp(q) && sharp(r) && p * q < 0 && q * r < 0) ++rough;
  }
  return 1.0 - share(rough, tested);
}

double confidence(const Arrangement& a, const Elements& elements, const SegmentGrid& grid,
                  const std::vector<char>& owned, const CentroidTree& centroids) {
  const std::vector<Item> units = step_units(a, elements);
  const std::size_t n = units.size();
  if (n < 2) return 0.0;
  const std::size_t steps = a.closed_ ? n : n - 1;
  auto next = [&](std::size_t k) { return (k + 1) % n; };
  // Un-warped arrangements kept their spacing rule in the straightened band (§4.8), not on the
  // page, where a row beside a bending path is unevenly spaced.
  const double spaced = a.unwarped_ ? 1.0 : spacing_share(a, units, elements);
  const double smooth = smooth_share(a, units, elements);
  // Orientation tells decoys apart where few steps say little else (a row of three or four);
  // on longer rows spacing and turning are evidence enough, and frames of pieced-together or
  // symmetric elements are less certain than their centroids.
  const double oriented = n <= kOrientationUnits ? orientation_share(a, units, elements) : 1.0;
  // Stacked copies and crossings of unrelated art between consecutive units.
  std::vector<Geom::Rect> boxes;
  for (const Item& u : units) {
    for (std::size_t e : unit_elements(u, elements)) {
      Geom::Rect b = elements.elements_[e].bbox_;
      b.expandBy(kBoxMargin * std::max(b.width(), b.height()));
      boxes.push_back(b);
    }
  }
  std::size_t apart = 0, clear = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const Geom::Rect& p = elements.elements_[units[k].elements_.front()].bbox_;
    const Geom::Rect& q = elements.elements_[units[next(k)].elements_.front()].bbox_;
    const auto both = p & q;
    const double smaller = std::min(p.area(), q.area());
    if (!both || smaller <= 0 || both->area() <= kStackedOverlap * smaller) ++apart;
    if (!grid.crossed(units[k].centroid_, units[next(k)].centroid_, owned, boxes)) ++clear;
  }
  // Crowding: no element of the arrangement's classes outside it near a unit.
  std::vector<char> inside(elements.elements_.size(), 0), in_class(elements.classes_.size(), 0);
  for (const Item& u : units)
    for (std::size_t e : unit_elements(u, elements)) inside[e] = 1;
  for (std::size_t e : a.elements_) in_class[elements.elements_[e].class_] = 1;
  std::size_t uncrowded = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double step = std::numeric_limits<double>::infinity();
    if (a.closed_ || k + 1 < n) step = std::min(step, Geom::distance(units[k].centroid_, units[next(k)].centroid_));
    if (a.closed_ || k > 0) step = std::min(step, Geom::distance(units[k].centroid_, units[(k + n - 1) % n].centroid_));
    const Point c = units[k].centroid_;
    const double reach = kCrowding * step;
    std::vector<std::pair<BPoint, std::size_t>> near;
    if (std::isfinite(reach))
      centroids.query(bgi::intersects(BBox(BPoint(c.x() - reach, c.y() - reach), BPoint(c.x() + reach, c.y() + reach))),
                      std::back_inserter(near));
    else
      near.assign(centroids.begin(), centroids.end());
    bool crowded = false;
    for (const auto& [at, e] : near)
      crowded = crowded || (!inside[e] && in_class[elements.elements_[e].class_] &&
                            Geom::distance(elements.elements_[e].centroid_, c) < reach);
    if (!crowded) ++uncrowded;
  }
  const double evidence = 1.0 - std::pow(0.5, double(steps));
  return spaced * smooth * oriented * share(apart, steps) * share(clear, steps) * share(uncrowded, n) * evidence;
}

}  // namespace

void rate_arrangements(std::vector<Arrangement>& arrangements, const Elements& elements,
                       const Samples& samples, const ArrangementOptions& options) {
  if (arrangements.empty()) return;
  const SegmentGrid grid(samples);
  const std::vector<char> owned = arranged_samples(arrangements, elements, samples);
  const CentroidTree centroids = arrangement_detail::centroid_tree(elements);  // crowding
  for (Arrangement& a : arrangements) a.confidence_ = confidence(a, elements, grid, owned, centroids);
  arrangements.erase(std::remove_if(arrangements.begin(), arrangements.end(),
                                    [&](const Arrangement& a) { return a.confidence_ < options.min_confidence_; }),
                     arrangements.end());
}

}  // namespace vecsym
