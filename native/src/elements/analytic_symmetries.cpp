// add_analytic_symmetries(): the translations of rows and lattices and the rotations of rings
// made of analytic elements (analytic_shapes.h), with patches as verification gives them (§4.3);
// circles' own symmetries dropped.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include <2geom/transforms.h>

#include "vecsym/analytic_shapes.h"

namespace vecsym {
namespace {

/// Nearest neighbours per element whose offsets are translation candidates.
constexpr std::size_t kNeighbours = 4;
/// Largest integer coefficient tried when a candidate is tested as a sum of accepted generators.
constexpr int kMaxMultiple = 4;
/// Generators kept per class: a lattice has two.
constexpr std::size_t kMaxGenerators = 2;

/// Translation candidates tried per class at most, shortest first.
constexpr std::size_t kMaxCandidates = 24;

/// Points on a uniform grid of `cell`-sized cells, for lookups within one cell's distance.
class PointGrid {
 public:
  PointGrid(const std::vector<Point>& points, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(points[i])].push_back(i);
  }
  /// Indices of the points in the 3×3 cells about p (ascending within each cell).
  template <class Visit>
  void near(Point p, Visit&& visit) const {
    const auto [cx, cy] = key(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find({cx + dx, cy + dy});
        if (it != cells_.end())
          for (std::size_t i : it->second) visit(i);
      }
  }

 private:
  std::pair<long, long> key(Point p) const {
    return {long(std::floor(p.x() / cell_)), long(std::floor(p.y() / cell_))};
  }
  double cell_;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells_;
};

/// Does t carry element a onto element b: centre onto centre, same size, and for strokes the
/// same direction (modulo a half turn, a stroke's own symmetry)?
bool carries(const Element& a, const Element& b, const Affine& t, double tolerance, double size_tolerance) {
  if (Geom::distance(a.centroid_ * t, b.centroid_) > tolerance) return false;
  if (std::abs(a.frame_.scale_ / b.frame_.scale_ - 1.0) > size_tolerance) return false;
  if (a.free_rotation_) return true;
  const double turn = std::atan2(t[1], t[0]) / kDegree;
  const double d = std::remainder(b.frame_.angle_deg_ - a.frame_.angle_deg_ - turn, 180.0);
  return std::abs(d) <= size_tolerance / kDegree;
}

/// Patches of t carrying a onto b: a's samples and, for each, b's sample nearest its image.
void add_patch(const Samples& s, const Element& a, const Element& b, const Affine& t, Symmetry& out) {
  for (const SampleRange& ra : a.ranges_)
    for (std::size_t i = ra.begin_; i < ra.end_; ++i) {
      const Point p = s.point(i) * t;
      std::size_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (const SampleRange& rb : b.ranges_)
        for (std::size_t j = rb.begin_; j < rb.end_; ++j) {
          const double d = Geom::distanceSq(p, s.point(j));
          if (d < best_d) best_d = d, best = j;
        }
      if (!std::isfinite(best_d)) continue;
      out.patch_a_.push_back(std::uint32_t(i));
      out.patch_b_.push_back(std::uint32_t(best));
    }
}

/// The symmetry t of one class's members when it carries at least min_pairs of them and chains (some element is both carried and
/// carried onto: a row 1 → 2 → 3, a ring), with its patches and support.
std::optional<Symmetry> chained(const Samples& s, const Elements& elements, const std::vector<std::size_t>& members,
                                const PointGrid& grid, const Affine& t, double tolerance, double size_tolerance,
                                std::size_t min_pairs) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::set<std::size_t> carried_onto;
  for (std::size_t a : members) {
    std::vector<std::size_t> hits;
    grid.near(elements.elements_[a].centroid_ * t, [&](std::size_t k) {
      const std::size_t b = members[k];
      if (a != b && carries(elements.elements_[a], elements.elements_[b], t, tolerance, size_tolerance)) hits.push_back(b);
    });
    std::sort(hits.begin(), hits.end());
    for (std::size_t b : hits) {
      pairs.emplace_back(a, b);
      carried_onto.insert(b);
    }
  }
  bool chain = false;
  for (const auto& [a, b] : pairs) chain = chain || carried_onto.count(a) > 0;
  if (!chain || pairs.size() < min_pairs) return std::nullopt;
  Symmetry sym;
  sym.kind_ = SymmetryKind::kGroup;
  sym.transform_ = t;
  sym.score_ = 1.0;
  std::map<std::size_t, std::set<int>> sources;
  for (const auto& [a, b] : pairs) {
    add_patch(s, elements.elements_[a], elements.elements_[b], t, sym);
    for (std::size_t e : {a, b})
      for (const SourceRef& src : elements.elements_[e].sources_) sources[src.node_].insert(src.subpaths_.begin(), src.subpaths_.end());
  }
  for (const auto& [node, subs] : sources) sym.support_.push_back({node, {subs.begin(), subs.end()}});
  return sym;
}

/// Is v an integer combination of the generators (coefficients up to kMaxMultiple)?
bool combination_of(Point v, const std::vector<Point>& generators, double tolerance) {
  const Point g0 = generators.empty() ? Point(0, 0) : generators[0];
  const Point g1 = generators.size() > 1 ? generators[1] : Point(0, 0);
  for (int a = -kMaxMultiple; a <= kMaxMultiple; ++a)
    for (int b = -kMaxMultiple; b <= kMaxMultiple; ++b)
      if ((a != 0 || b != 0) && Geom::distance(v, double(a) * g0 + double(b) * g1) <= tolerance) return true;
  return false;
}

std::vector<Point> centres_of(const Elements& elements, const std::vector<std::size_t>& members) {
  std::vector<Point> out;
  for (std::size_t e : members) out.push_back(elements.elements_[e].centroid_);
  return out;
}

/// Translations of one class: offsets to each member's nearest neighbours, clustered within the
/// tolerance, shortest first; each kept when it chains and is no sum of multiples of those kept
/// before. O(members · neighbours) with the grids.
void class_translations(const Samples& s, const Elements& elements, const std::vector<std::size_t>& members,
                        double tolerance, double size_tolerance, std::vector<Symmetry>& out) {
  const std::vector<Point> centres = centres_of(elements, members);
  const PointGrid grid(centres, tolerance);
  // Nearest neighbours through a grid of cells about as large as the class's mean spacing.
  Geom::Rect box(centres.front(), centres.front());
  for (const Point& c : centres) box.expandTo(c);
  const double spacing = std::max(std::sqrt(box.width() * box.height() / double(centres.size())),
                                  std::max(box.width(), box.height()) / double(centres.size()));
  const PointGrid coarse(centres, std::max(spacing, tolerance));
  std::vector<Point> offsets;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    std::vector<std::pair<double, std::size_t>> near;
    coarse.near(centres[i], [&](std::size_t j) {
      if (j != i) near.emplace_back(Geom::distanceSq(centres[i], centres[j]), j);
    });
    std::sort(near.begin(), near.end());
    for (std::size_t j = 0; j < std::min(kNeighbours, near.size()); ++j) {
      Point v = centres[near[j].second] - centres[i];
      if (v.x() < 0 || (v.x() == 0 && v.y() < 0)) v = -v;  // one sign: v and −v are one translation
      offsets.push_back(v);
    }
  }
  // Clusters of offsets within the tolerance (first fit through a grid), each as its mean.
  std::vector<Point> sums;
  std::vector<int> counts;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
  for (const Point& o : offsets) {
    const std::pair<long, long> key{long(std::floor(o.x() / tolerance)), long(std::floor(o.y() / tolerance))};
    long found = -1;
    for (long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long dy = -1; dy <= 1 && found < 0; ++dy) {
        const auto it = cells.find({key.first + dx, key.second + dy});
        if (it == cells.end()) continue;
        for (std::size_t c : it->second)
          if (Geom::distance(sums[c] / double(counts[c]), o) <= tolerance) {
            found = long(c);
            break;
          }
      }
    if (found < 0) {
      cells[key].push_back(sums.size());
      sums.push_back(o);
      counts.push_back(1);
    } else {
      sums[std::size_t(found)] += o;
      ++counts[std::size_t(found)];
    }
  }
  std::vector<Point> candidates;
  for (std::size_t c = 0; c < sums.size(); ++c) candidates.push_back(sums[c] / double(counts[c]));
  std::stable_sort(candidates.begin(), candidates.end(), [](Point x, Point y) {
    return std::make_tuple(Geom::L2sq(x), x.x(), x.y()) < std::make_tuple(Geom::L2sq(y), y.x(), y.y());
  });
  std::vector<Point> generators;
  for (std::size_t k = 0; k < std::min(candidates.size(), kMaxCandidates) && generators.size() < kMaxGenerators; ++k) {
    const Point v = candidates[k];
    if (combination_of(v, generators, tolerance)) continue;
    if (auto sym = chained(s, elements, members, grid, Geom::Translate(v), tolerance, size_tolerance, 2)) {
      sym->type_ = SymmetryType::kTranslation;
      sym->vector_ = v;
      generators.push_back(v);
      out.push_back(std::move(*sym));
    }
  }
}

/// Do a and b stand for one map: one translation (either sign) or one rotation about one centre?
bool same_map(const Symmetry& a, const Symmetry& b, double tolerance) {
  if (a.type_ != b.type_) return false;
  if (a.type_ == SymmetryType::kTranslation)
    return Geom::distance(a.vector_, b.vector_) <= tolerance || Geom::distance(a.vector_, -b.vector_) <= tolerance;
  return a.type_ == SymmetryType::kRotation && Geom::distance(a.center_, b.center_) <= tolerance &&
         (a.order_ == b.order_ || std::abs(std::remainder(std::abs(b.angle_deg_), a.angle_deg_)) < 1.0);
}

}  // namespace

void add_analytic_symmetries(const Samples& samples, const Elements& elements,
                             const std::vector<Arrangement>& arrangements, const AnalyticOptions& options,
                             double distance_tolerance, std::vector<Symmetry>& symmetries) {
  std::vector<Symmetry> out;
  if (!options.enabled_) return;
  // A circle's own continuous symmetry: what §4.3 verifies of it (a rotation of whatever order
  // its samples allow, mirrors through its centre) maps a circle onto itself. On circles alone,
  // such a map is that, or that composed with a row's or ring's map (a half turn about one dot
  // of a row), which the row or ring already reports: it is dropped.
  std::vector<long> circle_of(samples.size(), -1);
  for (std::size_t e = 0; e < elements.elements_.size(); ++e)
    if (elements.elements_[e].free_rotation_)
      for (const SampleRange& r : elements.elements_[e].ranges_)
        for (std::size_t k = r.begin_; k < r.end_; ++k) circle_of[k] = long(e);
  symmetries.erase(std::remove_if(symmetries.begin(), symmetries.end(), [&](const Symmetry& s) {
                     if (s.type_ == SymmetryType::kTranslation || s.patch_a_.empty() || s.patch_a_.size() != s.patch_b_.size())
                       return false;
                     bool onto_itself = false;
                     for (std::size_t k = 0; k < s.patch_a_.size(); ++k) {
                       const std::uint32_t a = s.patch_a_[k], b = s.patch_b_[k];
                       if (a >= samples.size() || b >= samples.size() || circle_of[a] < 0 || circle_of[b] < 0) return false;
                       onto_itself = onto_itself || circle_of[a] == circle_of[b];
                     }
                     return onto_itself;
                   }),
                   symmetries.end());
  for (const ElementClass& cls : elements.classes_)
    if (elements.elements_[cls.prototype_].analytic_)
      class_translations(samples, elements, cls.elements_, distance_tolerance, options.size_tolerance_, out);
  // A ring of n equal analytic elements: the rotation of order n about the ring's centre.
  for (const Arrangement& a : arrangements) {
    if (!a.closed_ || a.mirrored_ || a.elements_.size() < 3) continue;
    const Element& first = elements.elements_[a.elements_.front()];
    if (!first.analytic_) continue;
    bool one_class = true;
    Point centre(0, 0);
    for (std::size_t e : a.elements_) {
      one_class = one_class && elements.elements_[e].class_ == first.class_;
      centre += elements.elements_[e].centroid_;
    }
    if (!one_class) continue;
    centre /= double(a.elements_.size());
    const int order = int(a.elements_.size());
    const double angle = 360.0 / order;
    const Affine t = Geom::Translate(-centre) * Geom::Rotate(angle * kDegree) * Geom::Translate(centre);
    const PointGrid grid(centres_of(elements, a.elements_), distance_tolerance);
    if (auto sym = chained(samples, elements, a.elements_, grid, t, distance_tolerance, options.size_tolerance_,
                           a.elements_.size())) {
      sym->type_ = SymmetryType::kRotation;
      sym->center_ = centre;
      sym->angle_deg_ = angle;
      sym->order_ = order;
      out.push_back(std::move(*sym));
    }
  }
  for (const Symmetry& a : out)
    symmetries.erase(std::remove_if(symmetries.begin(), symmetries.end(),
                                    [&](const Symmetry& s) { return same_map(a, s, distance_tolerance); }),
                     symmetries.end());
  symmetries.insert(symmetries.end(), out.begin(), out.end());
}

void add_class_translations(const Samples& samples, const Elements& elements, double distance_tolerance,
                            double size_tolerance, std::vector<Symmetry>& symmetries) {
  std::vector<Symmetry> rows;
  for (const ElementClass& cls : elements.classes_)
    if (cls.elements_.size() >= 3 && !elements.elements_[cls.prototype_].analytic_)
      class_translations(samples, elements, cls.elements_, distance_tolerance, size_tolerance, rows);
  for (Symmetry& row : rows) {
    bool known = false;
    for (const Symmetry& s : symmetries) known = known || same_map(row, s, distance_tolerance);
    if (!known) symmetries.push_back(std::move(row));
  }
}

}  // namespace vecsym
