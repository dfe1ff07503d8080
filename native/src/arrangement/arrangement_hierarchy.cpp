// Hierarchical arrangements (paper §4.5 future work, Fig. 13): groups of elements of two classes
// that repeat at one relative pose become group elements of their own class.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include "arrangement_detail.h"
#include "arrangement_limits.h"

namespace vecsym {
namespace {

/// Tolerances of "one relative pose": offset within this share of its length (or of the lead
/// prototype's diagonal, for members that nearly coincide), turn within kTurnTolerance.
constexpr double kOffsetTolerance = 0.1;
constexpr double kTurnTolerance = 10.0 * kDegree;
/// Members of one class whose scales differ by more than this ratio are two kinds.
constexpr double kKindScaleGap = 1.1;
/// Composites: share of a lead's instances that hold a slot, and of its slots that make one.
constexpr double kSlotShare = 0.8;
/// Composites: neighbours of a lead lie within this many of its diagonals, the nearest of them.
constexpr double kReach = 1.5;
constexpr std::size_t kMaxAround = 32;
/// Composites: instances whose neighbours propose slots.
constexpr std::size_t kProposers = 8;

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

/// The centroids of a list of elements in an rtree, for nearest() in log time: the mutual
/// nearest partners of every pair of classes were a scan of one class per element.
class NearestIndex {
 public:
  NearestIndex(const Elements& elements, const std::vector<std::size_t>& to)
      : elements_(elements), to_(&to), tree_(arrangement_detail::centroid_tree(elements, &to)) {}

  /// As a scan of `to` in order (a nearer one replaces the nearest, strictly): the three nearest
  /// (`from` may be one of them) taken in that order.
  Nearest nearest(std::size_t from) const {
    const Point p = elements_.elements_[from].centroid_;
    std::vector<Entry> near;
    tree_.query(bgi::nearest(BPoint(p.x(), p.y()), 3), std::back_inserter(near));
    std::sort(near.begin(), near.end(), [](const Entry& a, const Entry& b) { return a.second < b.second; });
    Nearest n;
    for (const Entry& entry : near) {
      const std::size_t e = (*to_)[entry.second];
      if (e == from) continue;
      const double d = Geom::distance(p, elements_.elements_[e].centroid_);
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

 private:
  using Entry = std::pair<BPoint, std::size_t>;  // centroid, position in to_
  const Elements& elements_;
  const std::vector<std::size_t>* to_ = nullptr;
  arrangement_detail::CentroidTree tree_;
};

/// The group element of `members` (the lead first): their curves together (Fig. 13, "merging the
/// underlying curves").
Element group_element(const Elements& elements, const std::vector<std::size_t>& members) {
  Element g;
  std::map<std::size_t, std::set<int>> sources;
  g.bbox_ = elements.elements_[members.front()].bbox_;
  g.signature_min_ = std::numeric_limits<double>::infinity();
  g.signature_max_ = -std::numeric_limits<double>::infinity();
  g.whole_subpaths_ = true;
  Point weighted(0, 0);
  for (std::size_t m : members) {
    const Element& e = elements.elements_[m];
    g.ranges_.insert(g.ranges_.end(), e.ranges_.begin(), e.ranges_.end());
    for (const SourceRef& s : e.sources_) sources[s.node_].insert(s.subpaths_.begin(), s.subpaths_.end());
    g.length_ += e.length_;
    weighted += e.length_ * e.centroid_;
    g.bbox_.unionWith(e.bbox_);
    g.signature_min_ = std::min(g.signature_min_, e.signature_min_);
    g.signature_max_ = std::max(g.signature_max_, e.signature_max_);
    g.normal_sum_ += e.normal_sum_;
    g.whole_subpaths_ = g.whole_subpaths_ && e.whole_subpaths_;
  }
  for (const auto& [node, subs] : sources) g.sources_.push_back({node, {subs.begin(), subs.end()}});
  g.centroid_ = weighted / std::max(g.length_, 1e-300);
  g.members_ = members;
  return g;
}

/// Appends one group class: each entry of `groups` (its lead first) becomes a group element
/// whose frame is its lead's relative to the first group's lead.
void append_group_class(Elements& elements, const std::vector<std::vector<std::size_t>>& groups,
                        std::vector<bool>& grouped) {
  ElementClass group_class;
  const std::size_t class_index = elements.classes_.size();
  const Affine lead_inverse = elements.elements_[groups.front().front()].from_prototype_.inverse();
  group_class.prototype_ = elements.elements_.size();
  for (const std::vector<std::size_t>& members : groups) {
    Element g = group_element(elements, members);
    g.from_prototype_ = lead_inverse * elements.elements_[members.front()].from_prototype_;  // through the leads
    g.frame_ = frame_from_affine(g.from_prototype_);
    g.class_ = class_index;
    group_class.elements_.push_back(elements.elements_.size());
    for (std::size_t m : members) grouped[m] = true;
    elements.elements_.push_back(std::move(g));
  }
  elements.classes_.push_back(std::move(group_class));
}

/// Do two relative poses agree: handedness, turn (unless the partner turns freely, a dot) and
/// offset within kOffsetTolerance of its length, or of `floor` for near ones?
bool same_pose(const RelativePose& p, const RelativePose& q, double floor, bool turn) {
  return p.mirrored_ == q.mirrored_ && (!turn || std::abs(wrap_angle(p.turn_ - q.turn_)) <= kTurnTolerance) &&
         Geom::distance(p.offset_, q.offset_) <= kOffsetTolerance * std::max(Geom::L2(p.offset_), floor);
}

/// The prototype diagonal of a class in prototype units, times 0.2: the offset floor.
double offset_floor(const Elements& elements, const ElementClass& cls) {
  const Element& proto = elements.elements_[cls.prototype_];
  return 0.2 * std::hypot(proto.bbox_.width(), proto.bbox_.height()) / std::max(proto.frame_.scale_, 1e-300);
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

/// Composites of three or more elements (past Fig. 13's pairs): a sprig of three leaves and three
/// berries repeated round a wreath. A lead class has one instance per composite; a slot is a
/// class at one relative pose to the lead, found beside at least kSlotShare of its instances;
/// a composite is a lead with at least kSlotShare of the slots filled. Leads are tried from the
/// class with the fewest instances; classes of group elements and of dots (whose frames turn
/// freely) lead none. Neighbours lie within kReach lead diagonals, the nearest kMaxAround; slots
/// are proposed by the poses about the first kProposers instances. O(n · kMaxAround ·
/// kProposers · kMaxAround) per lead class of n instances.
void add_composites(Elements& elements, const ArrangementOptions& options, std::vector<bool>& grouped) {
  const std::size_t min_groups = std::size_t(std::max(options.min_elements_, 3));
  const std::size_t parts = elements.elements_.size();
  std::vector<std::size_t> leads;
  for (std::size_t c = 0; c < elements.classes_.size(); ++c) {
    const Element& proto = elements.elements_[elements.classes_[c].prototype_];
    if (proto.members_.empty() && !proto.free_rotation_ && elements.classes_[c].elements_.size() >= min_groups)
      leads.push_back(c);
  }
  std::stable_sort(leads.begin(), leads.end(), [&](std::size_t x, std::size_t y) {
    return elements.classes_[x].elements_.size() < elements.classes_[y].elements_.size();
  });
  for (std::size_t lead : leads) {
    std::vector<std::size_t> ins;
    for (std::size_t a : elements.classes_[lead].elements_)
      if (!grouped[a]) ins.push_back(a);
    if (ins.size() < min_groups) continue;
    const double floor = offset_floor(elements, elements.classes_[lead]);
    std::vector<std::vector<RelativePose>> around(ins.size());
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const Element& a = elements.elements_[ins[i]];
      const double reach = kReach * std::hypot(a.bbox_.width(), a.bbox_.height());
      std::vector<std::pair<double, std::size_t>> near;
      for (std::size_t b = 0; b < parts; ++b) {
        const Element& eb = elements.elements_[b];
        if (grouped[b] || !eb.members_.empty() || eb.class_ == lead) continue;
        const double d = Geom::distance(a.centroid_, eb.centroid_);
        if (d <= reach) near.push_back({d, b});
      }
      std::sort(near.begin(), near.end());
      if (near.size() > kMaxAround) near.resize(kMaxAround);
      for (const auto& [d, b] : near) around[i].push_back(relative_pose(elements, ins[i], b));
    }
    auto agree = [&](const RelativePose& p, const RelativePose& q) {
      return elements.elements_[p.b_].class_ == elements.elements_[q.b_].class_ &&
             same_pose(p, q, floor, !elements.elements_[q.b_].free_rotation_);
    };
    const std::size_t needed = std::size_t(std::ceil(kSlotShare * double(ins.size())));
    std::vector<bool> taken(parts, false);
    std::vector<std::vector<std::size_t>> filled(ins.size());  // per instance, its slots' elements
    std::size_t slots = 0;
    for (;;) {
      // The proposed pose most instances share, first of the best.
      const RelativePose* best = nullptr;
      std::size_t best_support = 0;
      for (std::size_t i = 0; i < std::min(ins.size(), kProposers); ++i)
        for (const RelativePose& p : around[i]) {
          if (taken[p.b_]) continue;
          std::size_t support = 0;
          for (std::size_t j = 0; j < ins.size(); ++j)
            support += std::any_of(around[j].begin(), around[j].end(),
                                   [&](const RelativePose& q) { return !taken[q.b_] && agree(p, q); });
          if (support > best_support) {
            best = &p;
            best_support = support;
          }
        }
      if (!best || best_support < needed) break;
      const RelativePose slot = *best;
      for (std::size_t j = 0; j < ins.size(); ++j) {
        const RelativePose* fill = nullptr;
        for (const RelativePose& q : around[j])
          if (!taken[q.b_] && agree(slot, q) &&
              (!fill || Geom::distance(q.offset_, slot.offset_) < Geom::distance(fill->offset_, slot.offset_)))
            fill = &q;
        if (!fill) continue;
        taken[fill->b_] = true;
        filled[j].push_back(fill->b_);
      }
      ++slots;
    }
    if (slots < 2) continue;  // a lead and one partner: a pair (below)
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      if (double(filled[i].size()) < kSlotShare * double(slots)) continue;
      std::vector<std::size_t> members = {ins[i]};
      std::vector<std::size_t> rest = filled[i];
      std::sort(rest.begin(), rest.end());
      members.insert(members.end(), rest.begin(), rest.end());
      groups.push_back(std::move(members));
    }
    if (groups.size() >= min_groups) append_group_class(elements, groups, grouped);
  }
}

}  // namespace

void add_groups(Elements& elements, const ArrangementOptions& options) {
  const std::size_t classes = elements.classes_.size();
  const std::size_t min_groups = std::size_t(std::max(options.min_elements_, 2));
  std::vector<bool> grouped(elements.elements_.size(), false);
  add_composites(elements, options, grouped);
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
      const NearestIndex near_a(elements, am), near_b(elements, bm);
      for (std::size_t a : am) {
        if (grouped[a]) continue;
        const Nearest nb = near_b.nearest(a);
        if (grouped[nb.index_] || !(nb.first_ < options.group_margin_ * nb.second_)) continue;
        const Nearest na = near_a.nearest(nb.index_);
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
      const double floor = offset_floor(elements, elements.classes_[ca]);
      auto agree = [&](const RelativePose& p, const RelativePose& q) { return same_pose(p, q, floor, true); };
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
      std::vector<std::vector<std::size_t>> groups;
      for (const RelativePose& p : chosen) groups.push_back({p.a_, p.b_});
      append_group_class(elements, groups, grouped);
    }
  }
}

}  // namespace vecsym
