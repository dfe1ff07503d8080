// add_analytic_elements(): circles and straight strokes among the free curves, their composites
// about one centre, classes of one make-up split at size jumps, and their frames (§4.4);
// orient_free_frames(): circles' frames turned to their arrangement's path.
#include "vecsym/analytic_shapes.h"

#include "vecsym/curve_length.h"
#include "vecsym/unwarp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <limits>
#include <optional>
#include <set>


#include <2geom/transforms.h>

#include "circle_fit.h"

namespace vecsym {
namespace {

/// Points evaluated per path segment when a curve is tested against a model.
constexpr int kPointsPerSegment = 8;

enum class PartKind { kCircle = 0, kStroke = 1 };

/// One recognised shape: a circle (centre, radius) or a stroke (midpoint, unit direction,
/// length). size_ is the radius or the length.
struct Part {
  PartKind kind_;
  Point centre_;
  double size_ = 0.0;
  double angle_ = 0.0;  ///< a stroke's direction in radians, in [0, π)
  double length_ = 0.0; ///< curve length
  std::uint32_t run_ = 0;
};

/// Parts about one centre, largest first; signature_ is its make-up (kinds, sizes relative to
/// the largest part, strokes' angles relative to the first stroke).
struct Composite {
  std::vector<Part> parts_;
  Point centre_;
  double size_ = 0.0;   ///< size of the largest part
  double angle_ = 0.0;  ///< the first stroke's angle (0 without strokes)
  bool free_rotation_ = true;
};

std::vector<Point> points_on(const Geom::Path& path, bool closed) {
  std::vector<Point> out;
  const std::size_t n = closed ? path.size_closed() : path.size_open();
  for (std::size_t k = 0; k < n; ++k) {
    const Geom::Curve& c = path[k];
    for (int j = 0; j < kPointsPerSegment; ++j) out.push_back(c.pointAt(double(j) / kPointsPerSegment));
  }
  if (!closed && n > 0) out.push_back(path[n - 1].finalPoint());
  return out;
}

/// The circle or stroke a free run is, if any.
std::optional<Part> recognise(const Scene& scene, const Samples& s, std::uint32_t r, double tolerance) {
  const SampleRun& run = s.runs_[r];
  const Geom::Path& path = scene.curves_[run.curve_].path_;
  const std::vector<Point> pts = points_on(path, run.closed_);
  if (pts.size() < 2) return std::nullopt;
  // The curve's own length (curve_length.h), measured only once the points pass (it integrates
  // every segment): sample runs of elliptical arcs measure theirs through lib2geom's
  // EllipticalArc::pointAndDerivatives, which leaves out the sweep's factor.
  auto length_of = [&] {
    double length = 0.0;
    const std::size_t segments = run.closed_ ? path.size_closed() : path.size_open();
    for (std::size_t k = 0; k < segments; ++k) length += curve_length(path[k], 1e-6);
    return length;
  };
  if (run.closed_) {
    // Every point lies at r from the centre, and the curve goes round once: its length is 2πr.
    const auto fit = fit_circle(pts);
    if (!fit) return std::nullopt;
    const auto [c, radius] = *fit;
    for (const Point& p : pts)
      if (std::abs(Geom::distance(p, c) - radius) > tolerance * radius) return std::nullopt;
    const double length = length_of();
    if (!(length > 0) || std::abs(length / (2 * kPi) - radius) > tolerance * radius) return std::nullopt;
    return Part{PartKind::kCircle, c, radius, 0.0, length, r};
  }
  const Point a = pts.front(), b = pts.back();
  const double chord = Geom::distance(a, b);
  if (!(chord > 0)) return std::nullopt;
  const Point u = (b - a) / chord;
  for (const Point& p : pts)
    if (std::abs(Geom::cross(u, p - a)) > tolerance * chord) return std::nullopt;
  const double length = length_of();
  if (!(length > 0) || length > (1 + tolerance) * chord) return std::nullopt;  // turns back
  double angle = std::atan2(u.y(), u.x());
  if (angle < 0) angle += kPi;
  if (angle >= kPi) angle -= kPi;
  return Part{PartKind::kStroke, 0.5 * (a + b), chord, angle, length, r};
}

/// Difference of two stroke angles modulo π, in (−π/2, π/2].
double stroke_turn(double a, double b) {
  double d = std::fmod(a - b, kPi);
  if (d <= -0.5 * kPi) d += kPi;
  if (d > 0.5 * kPi) d -= kPi;
  return d;
}

Composite make_composite(std::vector<Part> parts) {
  std::stable_sort(parts.begin(), parts.end(), [](const Part& x, const Part& y) {
    if (x.kind_ != y.kind_) return x.kind_ < y.kind_;
    return x.size_ > y.size_;
  });
  Composite c;
  double w = 0.0;
  Point sum(0, 0);
  for (const Part& p : parts) {
    sum += p.length_ * p.centre_;  // Eq. 4: length weighted
    w += p.length_;
    c.size_ = std::max(c.size_, p.size_);
  }
  c.centre_ = sum / w;
  for (const Part& p : parts)
    if (p.kind_ == PartKind::kStroke) {
      c.angle_ = p.angle_;
      c.free_rotation_ = false;
      break;
    }
  c.parts_ = std::move(parts);
  return c;
}

/// Are a and b of one make-up?
bool same_make_up(const Composite& a, const Composite& b, const AnalyticOptions& o) {
  if (a.parts_.size() != b.parts_.size()) return false;
  for (std::size_t k = 0; k < a.parts_.size(); ++k) {
    const Part& p = a.parts_[k];
    const Part& q = b.parts_[k];
    if (p.kind_ != q.kind_) return false;
    if (std::abs(p.size_ / a.size_ - q.size_ / b.size_) > o.size_tolerance_) return false;
    if (p.kind_ == PartKind::kStroke &&
        std::abs(stroke_turn(stroke_turn(p.angle_, a.angle_), stroke_turn(q.angle_, b.angle_))) > o.shape_tolerance_)
      return false;
  }
  return true;
}

/// Groups of one make-up (indices into `all`, ascending), by first fit in index order.
std::vector<std::vector<std::size_t>> make_up_groups(const std::vector<Composite>& all, const AnalyticOptions& o) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < all.size(); ++i) {
    bool placed = false;
    for (auto& g : groups)
      if (same_make_up(all[g.front()], all[i], o)) {
        g.push_back(i);
        placed = true;
        break;
      }
    if (!placed) groups.push_back({i});
  }
  return groups;
}

/// Parts whose centres lie within `tolerance` of each other, by union-find over a grid of cells
/// of that size; each group in ascending part order.
std::vector<std::vector<std::size_t>> concentric(const std::vector<Part>& parts, double tolerance) {
  std::vector<std::size_t> parent(parts.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
  auto cell = [&](Point p) { return std::make_pair(long(std::floor(p.x() / tolerance)), long(std::floor(p.y() / tolerance))); };
  for (std::size_t i = 0; i < parts.size(); ++i) grid[cell(parts[i].centre_)].push_back(i);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto [cx, cy] = cell(parts[i].centre_);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (std::size_t j : it->second)
          if (j > i && Geom::distance(parts[i].centre_, parts[j].centre_) <= tolerance) {
            const std::size_t ri = root(i), rj = root(j);
            if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
          }
      }
  }
  std::map<std::size_t, std::vector<std::size_t>> by_root;
  for (std::size_t i = 0; i < parts.size(); ++i) by_root[root(i)].push_back(i);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [r, g] : by_root) out.push_back(std::move(g));
  return out;
}

/// The composites: parts about one centre together when that make-up recurs, else each part alone.
std::vector<Composite> composites_of(const std::vector<Part>& parts, double tolerance, const AnalyticOptions& o) {
  std::vector<Composite> together;
  const auto groups = concentric(parts, tolerance);
  for (const auto& g : groups) {
    std::vector<Part> members;
    for (std::size_t i : g) members.push_back(parts[i]);
    together.push_back(make_composite(std::move(members)));
  }
  std::vector<bool> recurs(together.size(), false);
  for (const auto& g : make_up_groups(together, o))
    if (g.size() > 1)
      for (std::size_t i : g) recurs[i] = true;
  std::vector<Composite> out;
  for (std::size_t k = 0; k < together.size(); ++k) {
    if (recurs[k] || together[k].parts_.size() == 1) {
      out.push_back(together[k]);
      continue;
    }
    for (const Part& p : together[k].parts_) out.push_back(make_composite({p}));
  }
  // In order of their first curve: the result does not depend on the grid's order.
  std::stable_sort(out.begin(), out.end(), [](const Composite& a, const Composite& b) {
    return a.parts_.front().run_ < b.parts_.front().run_;
  });
  return out;
}

Element describe(const Scene& scene, const Samples& s, const Composite& c) {
  Element e;
  e.centroid_ = c.centre_;
  e.signature_min_ = std::numeric_limits<double>::infinity();
  e.signature_max_ = -std::numeric_limits<double>::infinity();
  std::map<std::size_t, std::set<int>> sources;
  bool first = true;
  std::vector<std::uint32_t> runs;
  for (const Part& p : c.parts_) {
    runs.push_back(p.run_);
    e.length_ += p.length_;
  }
  std::sort(runs.begin(), runs.end());
  for (std::uint32_t r : runs) {
    const SampleRun& run = s.runs_[r];
    e.ranges_.push_back({r, run.begin_, run.end_});
    const SceneCurve& curve = scene.curves_[run.curve_];
    sources[curve.node_].insert(curve.subpath_);
    if (const Geom::OptRect box = curve.path_.boundsFast()) {
      if (first) e.bbox_ = *box;
      else e.bbox_.unionWith(*box);
      first = false;
    }
    for (std::size_t k = run.begin_; k < run.end_; ++k) {
      e.normal_sum_ += s.normal(k);
      e.signature_min_ = std::min(e.signature_min_, s.curvature_[k]);
      e.signature_max_ = std::max(e.signature_max_, s.curvature_[k]);
    }
  }
  for (const auto& [node, subs] : sources) e.sources_.push_back({node, {subs.begin(), subs.end()}});
  e.analytic_ = true;
  e.free_rotation_ = c.free_rotation_;
  return e;
}

/// prototype → element: about the prototype's centre, turned by the strokes' angle and scaled by
/// the size, then onto the element's centre.
Affine map_between(const Composite& proto, const Composite& c) {
  const double turn = c.free_rotation_ ? 0.0 : stroke_turn(c.angle_, proto.angle_);
  return Geom::Translate(-proto.centre_) * Geom::Rotate(turn) * Geom::Scale(c.size_ / proto.size_) *
         Geom::Translate(c.centre_);
}

/// Drops the elements that are whole runs `parts` recognises (circles that §4.3 matched after
/// all, at times into one class with a look-alike), and the classes left with one element;
/// their runs go back to `held` as free (remove_elements()).
void drop_analytic_elements(const std::vector<std::optional<Part>>& parts, Elements& elements, std::vector<bool>& held) {
  std::vector<bool> drop(elements.elements_.size(), false);
  bool any = false;
  for (std::size_t e = 0; e < elements.elements_.size(); ++e) {
    const Element& el = elements.elements_[e];
    bool all = el.members_.empty() && el.whole_subpaths_ && !el.ranges_.empty();
    for (const SampleRange& r : el.ranges_) all = all && parts[r.run_].has_value();
    drop[e] = all;
    any = any || all;
  }
  if (!any) return;
  for (const ElementClass& cls : elements.classes_) {
    std::size_t left = 0;
    for (std::size_t e : cls.elements_) left += !drop[e];
    if (left < 2)
      for (std::size_t e : cls.elements_) drop[e] = true;
  }
  for (std::size_t e = 0; e < elements.elements_.size(); ++e)
    if (drop[e])
      for (const SampleRange& r : elements.elements_[e].ranges_) held[r.run_] = false;
  remove_elements(elements, drop);
}

}  // namespace

bool is_circle(const Scene& scene, const Samples& samples, std::uint32_t r, double tolerance) {
  if (!samples.runs_[r].closed_ || samples.runs_[r].size() == 0) return false;
  const std::optional<Part> part = recognise(scene, samples, r, tolerance);
  return part && part->kind_ == PartKind::kCircle;
}

void add_analytic_elements(const Scene& scene, const Samples& samples, const AnalyticOptions& options,
                           double distance_tolerance, double min_length, Elements& elements) {
  if (!options.enabled_ || samples.runs_.empty()) return;
  std::vector<bool> held(samples.runs_.size(), false);
  for (const Element& e : elements.elements_)
    for (const SampleRange& r : e.ranges_) held[r.run_] = true;
  std::vector<std::optional<Part>> recognised(samples.runs_.size());
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r)
    if (samples.runs_[r].size() > 0) recognised[r] = recognise(scene, samples, r, options.shape_tolerance_);
  drop_analytic_elements(recognised, elements, held);
  std::vector<Part> parts;
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r)
    if (!held[r] && recognised[r]) parts.push_back(*recognised[r]);
  if (parts.size() < 2) return;
  const std::vector<Composite> all = composites_of(parts, std::max(distance_tolerance, 1e-12), options);
  for (auto group : make_up_groups(all, options)) {
    // Classes split where the size jumps.
    std::stable_sort(group.begin(), group.end(), [&](std::size_t a, std::size_t b) { return all[a].size_ < all[b].size_; });
    std::vector<std::vector<std::size_t>> classes;
    for (std::size_t k = 0; k < group.size(); ++k) {
      if (k == 0 || all[group[k]].size_ > options.size_gap_ * all[group[k - 1]].size_) classes.emplace_back();
      classes.back().push_back(group[k]);
    }
    for (auto& members : classes) {
      std::sort(members.begin(), members.end());
      double length = 0.0;
      for (const Part& p : all[members.front()].parts_) length += p.length_;
      if (members.size() < 2 || length < min_length) continue;
      ElementClass cls;
      const Composite& proto = all[members.front()];
      for (std::size_t m : members) {
        Element e = describe(scene, samples, all[m]);
        e.class_ = elements.classes_.size();
        e.from_prototype_ = map_between(proto, all[m]);
        e.frame_ = frame_from_affine(e.from_prototype_);
        cls.elements_.push_back(elements.elements_.size());
        elements.elements_.push_back(std::move(e));
      }
      cls.prototype_ = cls.elements_.front();
      elements.classes_.push_back(std::move(cls));
    }
  }
}

void orient_free_frames(const std::vector<Arrangement>& arrangements, Elements& elements) {
  std::vector<std::optional<double>> tangent(elements.elements_.size());
  for (const Arrangement& a : arrangements) {
    if (a.path_.empty() || a.positions_.size() != a.elements_.size()) continue;
    bool any = false;
    for (std::size_t e : a.elements_) any = any || (elements.elements_[e].free_rotation_ && !tangent[e]);
    if (!any) continue;
    double length = 0.0;
    for (std::size_t k = 0; k < a.path_.size_default(); ++k) length += curve_length(a.path_[k], 1e-6);
    // A polyline of 64 points per element stands for the path: its tangents are within 0.2° on a ring.
    const PathFrame frame(a.path_, std::max(length / double(64 * a.elements_.size() + 256), 1e-9));
    for (std::size_t k = 0; k < a.elements_.size(); ++k) {
      const std::size_t e = a.elements_[k];
      if (!elements.elements_[e].free_rotation_ || tangent[e]) continue;
      const Point d = frame.tangent(a.positions_[k]);
      if (std::isfinite(d.x()) && std::isfinite(d.y()) && Geom::L2(d) > 0) tangent[e] = std::atan2(d.y(), d.x());
    }
  }
  for (const ElementClass& cls : elements.classes_) {
    const double base = tangent[cls.prototype_].value_or(0.0);
    const Point c0 = elements.elements_[cls.prototype_].centroid_;
    for (std::size_t e : cls.elements_) {
      Element& el = elements.elements_[e];
      if (!el.free_rotation_ || !tangent[e]) continue;
      el.from_prototype_ = Geom::Translate(-c0) * Geom::Rotate(*tangent[e] - base) * Geom::Scale(el.frame_.scale_) *
                           Geom::Translate(el.centroid_);
      el.frame_ = frame_from_affine(el.from_prototype_);
    }
  }
}

}  // namespace vecsym
