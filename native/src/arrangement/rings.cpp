// Hand-placed rings (past paper §4.4–4.7): the sprigs of a wreath, set by eye round the band
// at steps of 10° to 30° and alternately nearer its inner and outer edge, keep no spacing or
// pose from one to the next, so §4.4's clusters of steady steps give at most a fragment of a few.
// The class as a whole shows the ring: every member near one circle, and the members all round
// it with no wide gap.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <set>
#include <string>

#include <2geom/elliptical-arc.h>

#include "arrangement_detail.h"
#include "circle_fit.h"
#include "vecsym/arrangement.h"

namespace vecsym {
namespace {

/// Fewest members of a hand-placed ring (fewer close no ring a designer would name).
constexpr std::size_t kMinRing = 6;
/// Every member's distance from the centre lies within this share of the radius.
constexpr double kRingBand = 0.25;
/// The widest angular gap between neighbours, and the narrowest, in mean steps (2π/n): a ring
/// goes all round, and two members at one angle make two rings, not one.
constexpr double kWidestGap = 2.5;
constexpr double kNarrowestGap = 0.25;
/// Poses a designer sets: members turned with the ring (a frame angle less the polar angle that
/// agrees within kPoseTolerance, modulo a half turn, for kTurnedShare of them: rays, whose half
/// turn maps them onto themselves, and petals), or set at a few angles (at most one per
/// kPosesPerAngle members, each angle within kPoseTolerance: sprigs at three turns). Pieces of
/// outlines that only happen to lie round a centre keep neither. Placed by eye, rays and sprigs
/// stray up to about 10°.
constexpr double kPoseTolerance = 15.0 * kDegree;
constexpr double kTurnedShare = 0.8;
constexpr double kPosesPerAngle = 3.0;

struct Circle {
  Point centre_;
  double radius_ = 0.0;
};

/// Do the members' frames (by polar angle) keep a designed pose, turned with the ring or at a
/// few angles? Dots, whose frames turn freely, always do.
bool designed_poses(const Elements& elements, const std::vector<std::pair<double, std::size_t>>& by_angle) {
  struct Pose {
    double angle_;  ///< radians
    bool mirrored_;
  };
  std::vector<Pose> turned, fixed;  // frame angle less the polar angle, and the frame angle
  for (const auto& [polar, e] : by_angle) {
    const Element& el = elements.elements_[e];
    if (el.free_rotation_) return true;
    turned.push_back({el.frame_.angle_deg_ * kDegree - polar, el.frame_.mirrored_});
    fixed.push_back({el.frame_.angle_deg_ * kDegree, el.frame_.mirrored_});
  }
  auto near_modulo = [](const Pose& x, const Pose& y, double period) {
    return x.mirrored_ == y.mirrored_ && std::abs(std::remainder(x.angle_ - y.angle_, period)) <= kPoseTolerance;
  };
  auto near = [&](const Pose& x, const Pose& y) { return near_modulo(x, y, 2 * kPi); };
  std::size_t best = 0;
  for (const Pose& t : turned)
    best = std::max<std::size_t>(best, std::size_t(std::count_if(turned.begin(), turned.end(), [&](const Pose& u) {
                                   return near_modulo(t, u, kPi);
                                 })));
  if (double(best) >= kTurnedShare * double(turned.size())) return true;
  std::vector<bool> told(fixed.size(), false);  // greedy clusters of the frame angles
  std::size_t clusters = 0;
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    if (told[k]) continue;
    ++clusters;
    for (std::size_t j = k; j < fixed.size(); ++j) told[j] = told[j] || near(fixed[k], fixed[j]);
  }
  return double(clusters) * kPosesPerAngle <= double(fixed.size());
}

/// The members of `cls` in angular order round their circle from its first member, when they
/// make a ring.
std::vector<std::size_t> ring_of(const Elements& elements, const ElementClass& cls, Circle& circle) {
  std::vector<Point> centroids;
  for (std::size_t e : cls.elements_) centroids.push_back(elements.elements_[e].centroid_);
  const auto fitted = fit_circle(centroids);
  if (!fitted) return {};
  circle = {fitted->first, fitted->second};
  std::vector<std::pair<double, std::size_t>> by_angle;
  for (std::size_t e : cls.elements_) {
    const Point d = elements.elements_[e].centroid_ - circle.centre_;
    if (std::abs(Geom::L2(d) - circle.radius_) > kRingBand * circle.radius_) return {};
    by_angle.push_back({std::atan2(d.y(), d.x()), e});
  }
  std::sort(by_angle.begin(), by_angle.end());
  const double step = 2 * kPi / double(by_angle.size());
  for (std::size_t k = 0; k < by_angle.size(); ++k) {
    const double next = k + 1 < by_angle.size() ? by_angle[k + 1].first : by_angle.front().first + 2 * kPi;
    const double gap = next - by_angle[k].first;
    if (gap > kWidestGap * step || gap < kNarrowestGap * step) return {};
  }
  std::vector<std::size_t> out;
  for (const auto& [angle, e] : by_angle) out.push_back(e);
  std::rotate(out.begin(), std::min_element(out.begin(), out.end()), out.end());  // from the first member
  return designed_poses(elements, by_angle) ? out : std::vector<std::size_t>{};
}

/// The closed arrangement of `ring` along `circle`, from its first entry, by growing angle in
/// root user space; the spacing is the mean arc between neighbours.
Arrangement ring_arrangement(const Elements& elements, const std::vector<std::size_t>& ring, const Circle& circle) {
  Arrangement a;
  a.kind_ = ArrangementKind::kCircular;
  a.closed_ = true;
  const Point first = elements.elements_[ring.front()].centroid_ - circle.centre_;
  const double start = std::atan2(first.y(), first.x());
  auto at = [&](double th) { return circle.centre_ + circle.radius_ * Point(std::cos(th), std::sin(th)); };
  a.path_ = Geom::Path(at(start));
  a.path_.appendNew<Geom::EllipticalArc>(circle.radius_, circle.radius_, 0.0, false, true, at(start + kPi));
  a.path_.appendNew<Geom::EllipticalArc>(circle.radius_, circle.radius_, 0.0, false, true, at(start + 2 * kPi));
  a.path_.close(true);
  for (std::size_t e : ring) {
    const Point d = elements.elements_[e].centroid_ - circle.centre_;
    double th = std::atan2(d.y(), d.x()) - start;
    if (th < 0) th += 2 * kPi;
    a.elements_.push_back(e);
    a.positions_.push_back(circle.radius_ * th);
  }
  a.spacing_ = 2 * kPi * circle.radius_ / double(ring.size());
  // The evidence: how evenly the members share the turn (1 for equal steps).
  std::vector<double> gaps;
  for (std::size_t k = 0; k < a.positions_.size(); ++k)
    gaps.push_back((k + 1 < a.positions_.size() ? a.positions_[k + 1] : 2 * kPi * circle.radius_) - a.positions_[k]);
  double spread = 0.0;
  for (double g : gaps) spread += (g - a.spacing_) * (g - a.spacing_);
  spread = std::sqrt(spread / double(gaps.size())) / a.spacing_;
  a.confidence_ = std::clamp(1.0 - 0.5 * spread, 0.5, 1.0);
  return a;
}

}  // namespace

void arrange_rings(const Elements& elements, const ArrangementOptions& options, std::vector<Arrangement>& arrangements) {
  const std::size_t fewest = std::max<std::size_t>(kMinRing, std::size_t(std::max(options.min_elements_, 1)));
  // Groups first: a wreath's ring is of sprigs, not of the leaves in them.
  std::vector<std::size_t> order(elements.classes_.size());
  std::iota(order.begin(), order.end(), 0);
  auto is_group = [&](std::size_t c) { return !elements.elements_[elements.classes_[c].prototype_].members_.empty(); };
  std::stable_partition(order.begin(), order.end(), is_group);
  std::set<std::size_t> in_ring;  // elements, and the members of groups, in a ring found here
  for (std::size_t c : order) {
    const ElementClass& cls = elements.classes_[c];
    if (cls.elements_.size() < fewest || (is_group(c) && !options.hierarchy_) ||
        std::any_of(cls.elements_.begin(), cls.elements_.end(), [&](std::size_t e) { return in_ring.count(e) > 0; }))
      continue;
    // A class already arranged, itself or in groups, is told: only fragments of its own
    // elements alone give way (they are what a ring of them replaces).
    const std::set<std::size_t> members(cls.elements_.begin(), cls.elements_.end());
    if (std::any_of(arrangements.begin(), arrangements.end(), [&](const Arrangement& a) {
          const bool own = std::all_of(a.elements_.begin(), a.elements_.end(), [&](std::size_t e) { return members.count(e) > 0; });
          return std::any_of(a.elements_.begin(), a.elements_.end(), [&](std::size_t e) {
            const auto& parts = elements.elements_[e].members_;
            return (members.count(e) > 0 && (!own || a.elements_.size() == members.size())) ||
                   std::any_of(parts.begin(), parts.end(), [&](std::size_t m) { return members.count(m) > 0; });
          });
        }))
      continue;
    Circle circle;
    const std::vector<std::size_t> ring = ring_of(elements, cls, circle);
    if (ring.empty()) continue;
    std::set<std::size_t> covered = members;
    for (std::size_t e : ring)
      for (std::size_t m : elements.elements_[e].members_) covered.insert(m);
    // The ring replaces the fragments made of its members (or of their parts) alone.
    arrangements.erase(std::remove_if(arrangements.begin(), arrangements.end(),
                                      [&](const Arrangement& a) {
                                        return std::all_of(a.elements_.begin(), a.elements_.end(),
                                                           [&](std::size_t e) { return covered.count(e) > 0; });
                                      }),
                       arrangements.end());
    Arrangement a = ring_arrangement(elements, ring, circle);
    a.id_ = "a" + std::to_string(arrangement_detail::next_arrangement_id(arrangements));
    arrangements.push_back(std::move(a));
    in_ring.insert(covered.begin(), covered.end());
  }
}

}  // namespace vecsym
