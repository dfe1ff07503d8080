// Hierarchical arrangements (paper §4.5 future work, Fig. 13): groups of elements of two classes
// that repeat at one relative pose become group elements of their own class.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "arrangement_limits.h"

namespace vecsym {
namespace {

/// Tolerances of "one relative pose": offset within this share of its length (or of the lead
/// prototype's diagonal, for members that nearly coincide), turn within kTurnTolerance.
constexpr double kOffsetTolerance = 0.1;
constexpr double kTurnTolerance = 10.0 * kDegree;
/// Members of one class whose scales differ by more than this ratio are two kinds.
constexpr double kKindScaleGap = 1.1;

/// Where b sits relative to a: its centroid in a's frame (prototype units) and its turn.
struct RelativePose {
  std::size_t a_, b_;
  Point offset_;
  double turn_ = 0.0;
  bool mirrored_ = false;  ///< a and b are mirrored against each other
};

RelativePose relative_pose(const Elements& elements, std::size_t a, std::size_t b) {
  const ElementClass& ca = elements.classes_[elements.elements_[a].class_];
  const ElementClass& cb = elements.classes_[elements.elements_[b].class_];
  const Eigen::Matrix2d ra = arrangement_detail::unit_frame(elements, ca, a);
  const Eigen::Matrix2d rb = arrangement_detail::unit_frame(elements, cb, b);
  const Point chord = elements.elements_[b].centroid_ - elements.elements_[a].centroid_;
  const Eigen::Vector2d o = ra.transpose() * Eigen::Vector2d(chord.x(), chord.y()) /
                            std::max(elements.elements_[a].frame_.scale_, 1e-300);
  const Eigen::Matrix2d m = ra.transpose() * rb;
  return {a, b, Point(o.x(), o.y()), std::atan2(m(1, 0), m(0, 0)), m.determinant() < 0};
}

/// Nearest and second-nearest distance from `from` to the elements of `to` (index of the nearest).
struct Nearest {
  std::size_t index_ = 0;
  double first_ = std::numeric_limits<double>::infinity(), second_ = std::numeric_limits<double>::infinity();
};
Nearest nearest(const Elements& elements, std::size_t from, const std::vector<std::size_t>& to) {
  Nearest n;
  for (std::size_t e : to) {
    if (e == from) continue;
    const double d = Geom::distance(elements.elements_[from].centroid_, elements.elements_[e].centroid_);
    if (d < n.first_) {
      n.second_ = n.first_;
      n.first_ = d;
      n.index_ = e;
    } else if (d < n.second_) {
      n.second_ = d;
    }
  }
  return n;
}

/// The group element of a and b: their curves together (Fig. 13, "merging the underlying curves").
Element group_element(const Elements& elements, std::size_t a, std::size_t b) {
  const Element& ea = elements.elements_[a];
  const Element& eb = elements.elements_[b];
  Element g;
  g.ranges_ = ea.ranges_;
  g.ranges_.insert(g.ranges_.end(), eb.ranges_.begin(), eb.ranges_.end());
  std::map<std::size_t, std::set<int>> sources;
  for (const Element* e : {&ea, &eb})
    for (const SourceRef& s : e->sources_) sources[s.node_].insert(s.subpaths_.begin(), s.subpaths_.end());
  for (const auto& [node, subs] : sources) g.sources_.push_back({node, {subs.begin(), subs.end()}});
  g.length_ = ea.length_ + eb.length_;
  g.centroid_ = (ea.length_ * ea.centroid_ + eb.length_ * eb.centroid_) / std::max(g.length_, 1e-300);
  g.bbox_ = ea.bbox_;
  g.bbox_.unionWith(eb.bbox_);
  g.signature_min_ = std::min(ea.signature_min_, eb.signature_min_);
  g.signature_max_ = std::max(ea.signature_max_, eb.signature_max_);
  g.normal_sum_ = ea.normal_sum_ + eb.normal_sum_;
  g.whole_subpaths_ = ea.whole_subpaths_ && eb.whole_subpaths_;
  g.members_ = {a, b};
  return g;
}

/// The kinds of a class: its members split by handedness and, within one handedness, at every
/// gap between sorted scales wider than kKindScaleGap. Two symbols the element stage put into
/// one class as scaled or mirrored copies of each other (a drop read as a smaller leaf) are two
/// kinds, each a candidate side of a group as a class is; one symbol at one size is one kind.
std::vector<std::vector<std::size_t>> kinds_of(const Elements& elements, const ElementClass& cls) {
  std::vector<std::vector<std::size_t>> out;
  for (bool mirrored : {false, true}) {
    std::vector<std::size_t> side;
    for (std::size_t e : cls.elements_)
      if (elements.elements_[e].frame_.mirrored_ == mirrored) side.push_back(e);
    std::stable_sort(side.begin(), side.end(), [&](std::size_t x, std::size_t y) {
      return elements.elements_[x].frame_.scale_ < elements.elements_[y].frame_.scale_;
    });
    for (std::size_t k = 0; k < side.size(); ++k) {
      const double scale = elements.elements_[side[k]].frame_.scale_;
      if (k == 0 || scale > kKindScaleGap * elements.elements_[side[k - 1]].frame_.scale_) out.emplace_back();
      out.back().push_back(side[k]);
    }
  }
  for (std::vector<std::size_t>& kind : out) std::sort(kind.begin(), kind.end());
  return out;
}

}  // namespace

void add_groups(Elements& elements, const ArrangementOptions& options) {
  const std::size_t classes = elements.classes_.size();
  const std::size_t min_groups = std::size_t(std::max(options.min_elements_, 2));
  std::vector<bool> grouped(elements.elements_.size(), false);
  // Sides of candidate groups: whole classes against each other, and inside one class its kinds
  // (two symbols in one class) against each other and themselves.
  struct Sides {
    std::vector<std::size_t> a_, b_;
    bool same_class_, same_side_;
  };
  std::vector<Sides> sides;
  for (std::size_t ca = 0; ca < classes; ++ca) {
    const auto kinds = kinds_of(elements, elements.classes_[ca]);
    if (kinds.size() < 2) {
      sides.push_back({elements.classes_[ca].elements_, elements.classes_[ca].elements_, true, true});
    } else {
      for (std::size_t ka = 0; ka < kinds.size(); ++ka)
        for (std::size_t kb = ka; kb < kinds.size(); ++kb) sides.push_back({kinds[ka], kinds[kb], true, ka == kb});
    }
    for (std::size_t cb = ca + 1; cb < classes; ++cb)
      sides.push_back({elements.classes_[ca].elements_, elements.classes_[cb].elements_, false, false});
  }
  for (const Sides& pair : sides) {
    {
      const std::size_t ca = elements.elements_[pair.a_.front()].class_;
      const auto& am = pair.a_;
      const auto& bm = pair.b_;
      const bool same = pair.same_side_;
      if (am.size() < (same ? 2 : 1) * min_groups || bm.size() < min_groups) continue;
      // Candidate groups: mutual nearest partners, clearly nearer than any other. Inside one
      // side (two symbols the element stage could not tell apart, or two copies of one at a
      // fixed pose) both readings are candidates; mirror pairs are §4.5's, not groups.
      std::vector<RelativePose> poses;
      for (std::size_t a : am) {
        if (grouped[a]) continue;
        const Nearest nb = nearest(elements, a, bm);
        if (grouped[nb.index_] || !(nb.first_ < options.group_margin_ * nb.second_)) continue;
        const Nearest na = nearest(elements, nb.index_, am);
        if (na.index_ != a || !(na.first_ < options.group_margin_ * na.second_)) continue;
        if (pair.same_class_) {
          const Affine t = elements.elements_[a].from_prototype_.inverse() * elements.elements_[nb.index_].from_prototype_;
          if (t.det() < 0 && Geom::distance(elements.elements_[nb.index_].centroid_ * t, elements.elements_[a].centroid_) <=
                                 options.distance_tolerance_ * nb.first_)
            continue;
        }
        if (!same) {
          poses.push_back(relative_pose(elements, a, nb.index_));
          continue;
        }
        if (nb.index_ < a) continue;  // each pair once
        poses.push_back(relative_pose(elements, a, nb.index_));
        poses.push_back(relative_pose(elements, nb.index_, a));
      }
      if (poses.size() < min_groups) continue;
      const Geom::Rect& box = elements.elements_[elements.classes_[ca].prototype_].bbox_;
      const double floor = 0.2 * std::hypot(box.width(), box.height()) /
                           std::max(elements.elements_[elements.classes_[ca].prototype_].frame_.scale_, 1e-300);
      auto agree = [&](const RelativePose& p, const RelativePose& q) {
        return p.mirrored_ == q.mirrored_ && std::abs(wrap_angle(p.turn_ - q.turn_)) <= kTurnTolerance &&
               Geom::distance(p.offset_, q.offset_) <= kOffsetTolerance * std::max(Geom::L2(p.offset_), floor);
      };
      // The pose most candidates share (first of the best, for determinism).
      std::size_t best = 0, best_count = 0;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        const std::size_t c = std::size_t(std::count_if(poses.begin(), poses.end(),
                                                        [&](const RelativePose& q) { return agree(poses[k], q); }));
        if (c > best_count) {
          best = k;
          best_count = c;
        }
      }
      std::vector<RelativePose> chosen;
      std::vector<bool> taken(elements.elements_.size(), false);
      for (const RelativePose& p : poses) {
        if (!agree(poses[best], p) || taken[p.a_] || taken[p.b_]) continue;
        taken[p.a_] = taken[p.b_] = true;
        chosen.push_back(p);
      }
      if (chosen.size() < min_groups) continue;
      ElementClass group_class;
      const std::size_t class_index = elements.classes_.size();
      Affine lead_inverse;
      for (const RelativePose& p : chosen) {
        Element g = group_element(elements, p.a_, p.b_);
        const Affine& lead = elements.elements_[p.a_].from_prototype_;
        if (group_class.elements_.empty()) {
          group_class.prototype_ = elements.elements_.size();
          lead_inverse = lead.inverse();
        }
        g.from_prototype_ = lead_inverse * lead;  // prototype group → this group, through the leads
        g.frame_ = frame_from_affine(g.from_prototype_);
        g.class_ = class_index;
        group_class.elements_.push_back(elements.elements_.size());
        grouped[p.a_] = grouped[p.b_] = true;
        elements.elements_.push_back(std::move(g));
      }
      elements.classes_.push_back(std::move(group_class));
    }
  }
}

}  // namespace vecsym
