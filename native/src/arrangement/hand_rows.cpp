// Hand-placed rows (past paper §4.4–4.7): a card's pips, set by eye in columns of three or four,
// keep steps that differ by 10% to 25% from one to the next (the card's heart turned upside down
// moves its centroid too), so §4.4's clusters of steady steps find a column at best by chance.
// What shows the row is the class itself: members on one straight line, at steps near their
// mean, in one pose (a half turn allowed: the pips of a card's lower half).
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <2geom/path.h>

#include "arrangement_detail.h"
#include "vecsym/arrangement.h"

namespace vecsym {
namespace {

/// Classes with more members are chained by §4.4 (their rows hold steady steps).
constexpr std::size_t kMaxClass = 64;
/// Every member lies off the row's line by at most this share of the mean step.
constexpr double kRowBand = 0.1;
/// Every step lies within this share of the row's mean step.
constexpr double kStepTolerance = 0.2;
/// The mean step is at least this share of the members' box diagonal: motifs set apart, not
/// pieces that overlap.
constexpr double kMinStep = 1.0;
/// The rows hold at least this share of the free members of one size (rows_of()).
constexpr double kInRows = 0.75;
/// Members' frame angles agree within this, modulo a half turn (degrees).
constexpr double kPoseTolerance = 15.0;

bool same_pose(const Element& a, const Element& b) {
  if (a.free_rotation_ || b.free_rotation_) return true;
  return a.frame_.mirrored_ == b.frame_.mirrored_ &&
         std::abs(std::remainder(a.frame_.angle_deg_ - b.frame_.angle_deg_, 180.0)) <= kPoseTolerance;
}

/// The longest row among `free`: members on the line of a pair of them, each step between
/// neighbours within kStepTolerance of the mean, each member within kRowBand of the mean step
/// off the line. Empty when no three make a row.
std::vector<std::size_t> longest_row(const Elements& elements, const std::vector<std::size_t>& free) {
  std::vector<std::size_t> best;
  auto at = [&](std::size_t e) { return elements.elements_[e].centroid_; };
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = i + 1; j < free.size(); ++j) {
      const Point a = at(free[i]), b = at(free[j]);
      const double d = Geom::distance(a, b);
      if (d <= 0) continue;
      const Point u = (b - a) / d;
      // Members in one pose near the line through a and b (a first band of a tenth of their
      // distance); the band is then checked against the row's own mean step.
      std::vector<std::pair<double, std::size_t>> on;  // (position along u, element)
      for (std::size_t e : free) {
        const Point q = at(e) - a;
        if (std::abs(Geom::cross(u, q)) <= kRowBand * d && same_pose(elements.elements_[e], elements.elements_[free[i]]))
          on.push_back({Geom::dot(q, u), e});
      }
      if (on.size() < 3 || on.size() <= best.size()) continue;
      std::sort(on.begin(), on.end());
      const double mean = (on.back().first - on.front().first) / double(on.size() - 1);
      const Geom::Rect& box = elements.elements_[free[i]].bbox_;
      bool even = mean >= kMinStep * std::hypot(box.width(), box.height());
      for (std::size_t k = 0; even && k + 1 < on.size(); ++k)
        even = std::abs(on[k + 1].first - on[k].first - mean) <= kStepTolerance * mean;
      for (const auto& [s, e] : on) even = even && std::abs(Geom::cross(u, at(e) - a)) <= kRowBand * mean;
      if (!even) continue;
      best.clear();
      for (const auto& [s, e] : on) best.push_back(e);
    }
  return best;
}

/// The linear arrangement of `row` (in order along it) on the line fitted to its centroids.
Arrangement row_arrangement(const Elements& elements, const std::vector<std::size_t>& row) {
  Point mean(0, 0);
  for (std::size_t e : row) mean += elements.elements_[e].centroid_;
  mean /= double(row.size());
  const Point first = elements.elements_[row.front()].centroid_, last = elements.elements_[row.back()].centroid_;
  const Point u = (last - first) / std::max(Geom::distance(first, last), 1e-300);
  auto project = [&](Point q) { return mean + Geom::dot(q - mean, u) * u; };
  Arrangement a;
  a.kind_ = ArrangementKind::kLinear;
  a.path_ = Geom::Path(project(first));
  a.path_.appendNew<Geom::LineSegment>(project(last));
  for (std::size_t e : row) {
    a.elements_.push_back(e);
    a.positions_.push_back(Geom::dot(elements.elements_[e].centroid_ - first, u));
  }
  a.spacing_ = a.positions_.back() / double(row.size() - 1);
  return a;
}

/// The rows of one size of a class among `free` (in index order), when they hold kInRows of
/// them; else none.
std::vector<std::vector<std::size_t>> rows_of(const Elements& elements, std::size_t fewest, std::vector<std::size_t> free) {
  std::vector<std::vector<std::size_t>> rows;
  std::size_t in_rows = 0;
  const std::size_t candidates = free.size();
  for (;;) {
    const std::vector<std::size_t> row = longest_row(elements, free);
    if (row.size() < fewest) break;
    const std::set<std::size_t> used(row.begin(), row.end());
    free.erase(std::remove_if(free.begin(), free.end(), [&](std::size_t e) { return used.count(e) > 0; }), free.end());
    in_rows += row.size();
    rows.push_back(row);
  }
  // The class as a whole shows its rows: scattered stars line up in threes by chance, a
  // card's pips all stand in columns.
  if (double(in_rows) < kInRows * double(candidates)) rows.clear();
  return rows;
}

}  // namespace

void arrange_hand_rows(const Elements& elements, const Samples& samples, const ArrangementOptions& options,
                       std::vector<Arrangement>& arrangements) {
  const std::size_t fewest = std::size_t(std::max(options.min_elements_, 3));
  std::vector<bool> in_group(elements.elements_.size(), false);
  for (const Element& el : elements.elements_)
    for (std::size_t m : el.members_) in_group[m] = true;
  for (std::size_t c = 0; c < elements.classes_.size(); ++c) {
    const ElementClass& cls = elements.classes_[c];
    if (cls.elements_.size() < fewest || cls.elements_.size() > kMaxClass) continue;
    if (!elements.elements_[cls.prototype_].members_.empty() && !options.hierarchy_) continue;
    // The class's own fragments (arrangements of its elements alone) give way to rows that hold
    // more; elements arranged with others, or through their groups, stay where they are.
    std::vector<std::size_t> own;
    std::set<std::size_t> arranged;
    std::size_t in_own = 0;
    for (std::size_t k = 0; k < arrangements.size(); ++k) {
      const Arrangement& a = arrangements[k];
      const bool alone = std::all_of(a.elements_.begin(), a.elements_.end(), [&](std::size_t e) {
        return elements.elements_[e].class_ == c;
      });
      if (alone) {
        own.push_back(k);
        in_own += a.elements_.size();
        continue;
      }
      for (std::size_t e : a.elements_) {
        arranged.insert(e);
        for (std::size_t m : elements.elements_[e].members_) arranged.insert(m);
      }
    }
    std::vector<std::size_t> all;
    // Whole shapes only: pieces of longer outlines lie in rows by chance (a brick wall's).
    for (std::size_t e : cls.elements_)
      if (!arranged.count(e) && !in_group[e] && elements.elements_[e].whole_subpaths_) all.push_back(e);
    // One size at a time: a card's corner signs are its pips at another scale, in no row.
    std::sort(all.begin(), all.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(elements.elements_[a].frame_.scale_, a) < std::make_pair(elements.elements_[b].frame_.scale_, b);
    });
    std::vector<std::vector<std::size_t>> rows;
    std::size_t in_rows = 0;
    for (std::size_t begin = 0, end = 0; begin < all.size(); begin = end) {
      end = begin + 1;
      while (end < all.size() &&
             elements.elements_[all[end]].frame_.scale_ <= (1 + options.scale_tolerance_) * elements.elements_[all[end - 1]].frame_.scale_)
        ++end;
      std::vector<std::size_t> free(all.begin() + long(begin), all.begin() + long(end));
      std::sort(free.begin(), free.end());
      for (auto& row : rows_of(elements, fewest, free)) {
        in_rows += row.size();
        rows.push_back(std::move(row));
      }
    }
    if (in_rows <= in_own) continue;
    // The same evidence as every chain: a row whose gaps cross unrelated art is none.
    std::vector<Arrangement> found;
    for (const auto& row : rows) found.push_back(row_arrangement(elements, row));
    rate_arrangements(found, elements, samples, options);
    in_rows = 0;
    for (const Arrangement& a : found) in_rows += a.elements_.size();
    if (in_rows <= in_own) continue;
    for (auto k = own.rbegin(); k != own.rend(); ++k) arrangements.erase(arrangements.begin() + long(*k));
    for (Arrangement& a : found) {
      a.id_ = "a" + std::to_string(arrangement_detail::next_arrangement_id(arrangements));
      arrangements.push_back(std::move(a));
    }
  }
}

}  // namespace vecsym
