/// Verified symmetries ─► the symmetries a designer would name (past paper §4.3, which reports
/// every verified map): what each one maps onto itself, how much of the art it covers, and the
/// structure it belongs to (docs/design, "Symmetries a designer would name").
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "vecsym/elements.h"
#include "vecsym/symmetry.h"

namespace vecsym {

const char* to_string(SymmetryKind kind) {
  switch (kind) {
    case SymmetryKind::kIntrinsic: return "intrinsic";
    case SymmetryKind::kGroup: return "group";
    case SymmetryKind::kGlobal: return "global";
    case SymmetryKind::kPair: return "pair";
  }
  return "group";
}

namespace {

constexpr double kDeg = 180.0 / kPi;

/// Units of structure: every sample belongs to the element whose ranges hold it, or else to the
/// element drawn from the same subpath (the part of a subpath an element's ranges leave out),
/// or else to its curve (a shape that is no element). Units [0, elements) are elements.
class Units {
 public:
  Units(const Scene& scene, const Samples& samples, const Elements& elements)
      : elements_(elements.elements_.size()) {
    std::map<std::pair<std::size_t, int>, std::size_t> of_subpath;  // (node, subpath) -> element
    unit_.assign(samples.size(), kNone);
    for (std::size_t e = 0; e < elements.elements_.size(); ++e) {
      const Element& element = elements.elements_[e];
      if (!element.members_.empty()) continue;  // a group: its members hold its samples
      for (const SourceRef& src : element.sources_)
        for (int sp : src.subpaths_) of_subpath.emplace(std::make_pair(src.node_, sp), e);
      for (const SampleRange& r : element.ranges_) {
        if (r.run_ >= samples.runs_.size()) continue;
        const SampleRun& run = samples.runs_[r.run_];
        if (run.size() == 0) continue;
        std::size_t k = r.begin_;
        for (std::size_t step = 0; step < run.size(); ++step) {  // begin_ to end_, wrapping
          if (k < unit_.size() && unit_[k] == kNone) unit_[k] = e;
          if (++k == run.end_) k = run.begin_;
          if (k == r.end_) break;
        }
      }
    }
    for (std::size_t i = 0; i < unit_.size(); ++i) {
      if (unit_[i] != kNone) continue;
      const std::size_t c = samples.runs_[samples.run_[i]].curve_;
      const auto it = c < scene.curves_.size()
                          ? of_subpath.find({scene.curves_[c].node_, scene.curves_[c].subpath_})
                          : of_subpath.end();
      unit_[i] = it != of_subpath.end() ? it->second : elements_ + c;
    }
    for (std::size_t i = 0; i < unit_.size(); ++i) {
      length_[unit_[i]] += samples.weight_[i];
      total_ += samples.weight_[i];
    }
  }
  std::size_t of(std::uint32_t sample) const { return unit_[sample]; }
  bool is_element(std::size_t unit) const { return unit < elements_; }
  double length(std::size_t unit) const {
    const auto it = length_.find(unit);
    return it == length_.end() ? 0.0 : it->second;
  }
  double total() const { return total_; }

 private:
  static constexpr std::size_t kNone = std::size_t(-1);
  std::size_t elements_ = 0;
  std::vector<std::size_t> unit_;
  std::map<std::size_t, double> length_;
  double total_ = 0.0;
};

/// The structure of one symmetry's patches: which units it carries onto which.
struct Structure {
  std::set<std::pair<std::size_t, std::size_t>> pairs_;  ///< significant (from, to) units
  double coverage_ = 0.0;
};

Structure structure_of(const Symmetry& s, const Samples& samples, const Units& units,
                       const SymmetryOptions& o) {
  Structure out;
  std::map<std::pair<std::size_t, std::size_t>, double> carried;
  std::set<std::uint32_t> support;
  for (std::size_t k = 0; k < s.patch_a_.size() && k < s.patch_b_.size(); ++k) {
    const std::uint32_t a = s.patch_a_[k], b = s.patch_b_[k];
    if (a >= samples.size() || b >= samples.size()) continue;
    carried[{units.of(a), units.of(b)}] += samples.weight_[a];
    support.insert(a);
    support.insert(b);
  }
  for (const auto& [pair, w] : carried) {
    const double shorter = std::min(units.length(pair.first), units.length(pair.second));
    if (shorter > 0 && w >= o.min_pair_share_ * shorter) out.pairs_.insert(pair);
  }
  double covered = 0.0;
  for (std::uint32_t i : support) covered += samples.weight_[i];
  out.coverage_ = units.total() > 0 ? covered / units.total() : 0.0;
  return out;
}

SymmetryKind kind_of(const Structure& st, const SymmetryOptions& o) {
  std::set<std::size_t> from, to;
  std::size_t across = 0;
  for (const auto& [a, b] : st.pairs_) {
    if (a == b) continue;
    ++across;
    from.insert(a);
    to.insert(b);
  }
  // Elements carried onto other elements that it does not carry on in turn: one motif onto one
  // other (a leaf onto a leaf, or a sprig of leaves and berries onto another sprig), however
  // much it covers. A structure chains (a row: 1 → 2 → 3, a ring) or closes (a mirror swapping
  // two wings): some element is both carried and carried onto.
  if (across > 0) {
    bool chained = false;
    for (std::size_t u : from) chained = chained || to.count(u) > 0;
    if (!chained) return SymmetryKind::kPair;
  }
  if (st.coverage_ >= o.global_coverage_) return SymmetryKind::kGlobal;
  return across == 0 ? SymmetryKind::kIntrinsic : SymmetryKind::kGroup;
}

/// Distance between two maps on a disc of radius r about c (their largest parting at the disc's
/// centre and on two orthogonal radii).
double parting(const Affine& t, const Affine& u, Point c, double r) {
  double worst = 0.0;
  for (const Point p : {c, c + Point(r, 0), c + Point(0, r)})
    worst = std::max(worst, Geom::L2(p * t - p * u));
  return worst;
}

/// Distance from point p to the axis of reflection s.
double axis_distance(const Symmetry& s, Point p) {
  const Point nu = Geom::rot90(s.axis_direction_);
  return std::abs(Geom::dot(p - s.axis_point_, nu));
}

/// D_n: a rotation of order n whose centre carries one of the reported mirror axes carries n of
/// them (the rotation and one axis generate the group). The axes through the centre that belong
/// to that set, and are of the same kind and class, are folded into the rotation.
void fold_dihedral(std::vector<Symmetry>& syms, std::vector<char>& keep, const std::vector<std::size_t>& unit,
                   double tolerance) {
  for (std::size_t r = 0; r < syms.size(); ++r) {
    Symmetry& rot = syms[r];
    if (!keep[r] || rot.type_ != SymmetryType::kRotation || rot.order_ < 2) continue;
    const double step = 180.0 / rot.order_;
    std::vector<std::size_t> axes;
    for (std::size_t m = 0; m < syms.size(); ++m) {
      const Symmetry& mir = syms[m];
      const bool inner = mir.kind_ == SymmetryKind::kIntrinsic, rot_inner = rot.kind_ == SymmetryKind::kIntrinsic;
      if (!keep[m] || mir.type_ != SymmetryType::kReflection || inner != rot_inner || unit[m] != unit[r] ||
          axis_distance(mir, rot.center_) > tolerance)
        continue;
      axes.push_back(m);
    }
    if (axes.empty()) continue;
    // The first axis fixes the set: angle₀ + k·180/n.
    const double base = std::atan2(syms[axes[0]].axis_direction_[Geom::Y], syms[axes[0]].axis_direction_[Geom::X]) * kDeg;
    const double within = std::min(3.0, 0.25 * step);
    bool folded = false;
    for (std::size_t m : axes) {
      const Point d = syms[m].axis_direction_;
      const double a = std::atan2(d[Geom::Y], d[Geom::X]) * kDeg;
      const double k = (a - base) / step;
      if (std::abs(k - std::round(k)) * step > within) continue;
      keep[m] = 0;
      folded = true;
      for (std::size_t e : syms[m].elements_) rot.elements_.push_back(e);
      rot.coverage_ = std::max(rot.coverage_, syms[m].coverage_);
    }
    if (folded) {
      rot.dihedral_ = rot.order_;
      std::sort(rot.elements_.begin(), rot.elements_.end());
      rot.elements_.erase(std::unique(rot.elements_.begin(), rot.elements_.end()), rot.elements_.end());
    }
  }
}

}  // namespace

std::vector<Symmetry> name_symmetries(std::vector<Symmetry> syms, const Scene& scene, const Samples& samples,
                                      const Elements& elements, const SymmetryOptions& o) {
  if (syms.empty()) return syms;
  const Units units(scene, samples, elements);
  const double size = samples.scale_.scene_size_ > 0 ? samples.scale_.scene_size_ : 1.0;
  const double tolerance = 2 * o.distance_tolerance_ * size;
  std::vector<char> keep(syms.size(), 1);
  std::vector<std::size_t> intrinsic_unit(syms.size(), std::size_t(-1));
  std::vector<std::size_t> self_element(syms.size(), std::size_t(-1));  // an element it maps onto itself
  for (std::size_t k = 0; k < syms.size(); ++k) {
    Symmetry& s = syms[k];
    const Structure st = structure_of(s, samples, units, o);
    for (const auto& [a, b] : st.pairs_)
      if (a == b && units.is_element(a) && self_element[k] == std::size_t(-1)) self_element[k] = a;
    s.coverage_ = st.coverage_;
    s.elements_.clear();
    for (const auto& [a, b] : st.pairs_)
      for (std::size_t u : {a, b})
        if (units.is_element(u)) s.elements_.push_back(u);
    std::sort(s.elements_.begin(), s.elements_.end());
    s.elements_.erase(std::unique(s.elements_.begin(), s.elements_.end()), s.elements_.end());
    if (st.pairs_.empty()) {  // no unit carried in full: a crossing, not a structure
      keep[k] = 0;
      continue;
    }
    s.kind_ = kind_of(st, o);
    if (s.kind_ == SymmetryKind::kPair && !o.pair_symmetries_) keep[k] = 0;
    // An intrinsic symmetry of one element: a candidate for its class.
    if (s.kind_ == SymmetryKind::kIntrinsic && st.pairs_.size() == 1 && units.is_element(st.pairs_.begin()->first))
      intrinsic_unit[k] = st.pairs_.begin()->first;
  }

  // A row's translation carries its elements onto each other; a half turn or mirror that only
  // permutes the elements of that row (about a square's centre, between two of its squares) is
  // a consequence of the row and the elements' own symmetries, not a structure of its own: it
  // belongs to the row's frieze (patterns.h), and is not listed beside the translation.
  for (std::size_t t = 0; t < syms.size(); ++t) {
    if (!keep[t] || syms[t].type_ != SymmetryType::kTranslation || syms[t].kind_ == SymmetryKind::kPair) continue;
    const std::vector<std::size_t>& row = syms[t].elements_;
    for (std::size_t k = 0; k < syms.size(); ++k) {
      const Symmetry& s = syms[k];
      if (!keep[k] || k == t || s.type_ == SymmetryType::kTranslation || s.type_ == SymmetryType::kScaling ||
          s.kind_ == SymmetryKind::kIntrinsic || s.elements_.empty())
        continue;
      if (!std::includes(row.begin(), row.end(), s.elements_.begin(), s.elements_.end())) continue;
      // A mirror through one heart of a row also swaps its neighbours: what is left of it, once
      // the row holds the rest, is that element's own symmetry (merged into its class below).
      if (self_element[k] != std::size_t(-1)) {
        syms[k].kind_ = SymmetryKind::kIntrinsic;
        syms[k].elements_ = {self_element[k]};
        syms[k].coverage_ = units.length(self_element[k]) / std::max(units.total(), 1e-300);
        intrinsic_unit[k] = self_element[k];
      } else {
        keep[k] = 0;
      }
    }
  }

  // Per element: D_n first (the rotation and the axes about its centre), then per class.
  fold_dihedral(syms, keep, intrinsic_unit, tolerance);

  // Intrinsic symmetries of instances of one class that agree in the prototype's frame are one
  // symmetry of the class: the one on the prototype (or the lowest instance) stands for them.
  const auto& es = elements.elements_;
  std::vector<std::size_t> order(syms.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return intrinsic_unit[x] < intrinsic_unit[y];
  });
  std::vector<std::size_t> representatives;
  for (std::size_t k : order) {
    const std::size_t e = intrinsic_unit[k];
    if (!keep[k] || e >= es.size()) continue;
    const Element& element = es[e];
    if (element.class_ >= elements.classes_.size()) continue;
    const ElementClass& cls = elements.classes_[element.class_];
    const Element& proto = es[cls.prototype_ < es.size() ? cls.prototype_ : e];
    // The symmetry in the prototype's frame: F⁻¹ · T · F maps the prototype onto itself.
    const Affine in_proto = element.from_prototype_ * syms[k].transform_ * element.from_prototype_.inverse();
    const double radius = 0.5 * Geom::L2(proto.bbox_.dimensions());
    bool merged = false;
    for (std::size_t r : representatives) {
      Symmetry& rep = syms[r];
      const Element& re = es[intrinsic_unit[r]];
      if (re.class_ != element.class_ || rep.type_ != syms[k].type_ || rep.dihedral_ != syms[k].dihedral_ ||
          rep.order_ != syms[k].order_)
        continue;
      const Affine rep_proto = re.from_prototype_ * rep.transform_ * re.from_prototype_.inverse();
      if (parting(in_proto, rep_proto, proto.centroid_, radius) > 0.05 * std::max(radius, 1e-9)) continue;
      rep.elements_.push_back(e);
      rep.coverage_ += syms[k].coverage_;
      rep.score_ = std::min(rep.score_, syms[k].score_);
      keep[k] = 0;
      merged = true;
      break;
    }
    if (!merged) {
      representatives.push_back(k);
      if (cls.elements_.size() > 1) syms[k].class_ = long(element.class_);
    }
  }
  // A class's half turn or mirror that belongs to a larger rotation group of the same class
  // (about the same point of the prototype) is part of it: a square's half turn is in its D4.
  for (std::size_t k : representatives) {
    if (!keep[k] || syms[k].type_ == SymmetryType::kTranslation || syms[k].type_ == SymmetryType::kScaling) continue;
    const Element& ek = es[intrinsic_unit[k]];
    const Affine to_proto_k = ek.from_prototype_.inverse();
    const Element& proto = es[elements.classes_[ek.class_].prototype_];
    const double near = 0.05 * std::max(0.5 * Geom::L2(proto.bbox_.dimensions()), 1e-9);
    for (std::size_t r : representatives) {
      Symmetry& rot = syms[r];
      if (r == k || !keep[r] || rot.type_ != SymmetryType::kRotation || rot.order_ < 2) continue;
      const Element& er = es[intrinsic_unit[r]];
      if (er.class_ != ek.class_) continue;
      const Point centre = rot.center_ * er.from_prototype_.inverse();
      bool part = false;
      if (syms[k].type_ == SymmetryType::kRotation)
        part = syms[k].order_ >= 2 && rot.order_ % syms[k].order_ == 0 && rot.order_ > syms[k].order_ &&
               Geom::L2(syms[k].center_ * to_proto_k - centre) < near;
      else if (rot.dihedral_)
        part = Geom::L2(syms[k].axis_point_ * to_proto_k - centre) < near ||
               std::abs(Geom::dot(centre - syms[k].axis_point_ * to_proto_k,
                                  Geom::rot90(Geom::unit_vector(syms[k].axis_direction_ * to_proto_k.withoutTranslation())))) < near;
      if (!part) continue;
      keep[k] = 0;
      for (std::size_t e : syms[k].elements_) rot.elements_.push_back(e);
      std::sort(rot.elements_.begin(), rot.elements_.end());
      rot.elements_.erase(std::unique(rot.elements_.begin(), rot.elements_.end()), rot.elements_.end());
      break;
    }
  }

  std::vector<Symmetry> out;
  for (std::size_t k = 0; k < syms.size(); ++k)
    if (keep[k]) {
      std::sort(syms[k].elements_.begin(), syms[k].elements_.end());
      syms[k].coverage_ = std::min(1.0, syms[k].coverage_);
      out.push_back(std::move(syms[k]));
    }
  std::stable_sort(out.begin(), out.end(), [](const Symmetry& x, const Symmetry& y) {
    return x.coverage_ > y.coverage_;
  });
  return out;
}

}  // namespace vecsym
