// Verified translations ─► lattices ─► frieze and wallpaper groups (patterns.h). The lattice
// tells which isometries are possible (Liu, Collins & Tsin, PAMI 2004); each is
// verified on the art (patterns_verify.cpp) and the isometries that hold name the group by the
// standard decision tree (rotation order, mirrors, glides that are not mirrors, whether the
// lattice is centred with respect to the axes).
#include "vecsym/patterns.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "patterns_detail.h"
#include "sample_index.h"

namespace vecsym {

using namespace patterns_detail;

namespace {

/// Translation parts tried per candidate linear part; closure bound (the largest point group,
/// of p6m, has 12 linear parts).
constexpr int kMaxCandidates = 3;
constexpr std::size_t kMaxClosure = 24;
/// Reported translations tested on the whole pattern, shortest first.
constexpr std::size_t kMaxTranslations = 16;
/// Parts of one translation group that lie apart, tried as patterns of their own.
constexpr std::size_t kMaxParts = 8;
/// Relative tolerance of lattice tests (a lattice vector within 4% of |t1|).
constexpr double kLatticeRel = 0.04;
/// Same linear part: entries within this.
constexpr double kLinearEps = 0.02;

/// One set of translations that share their art: union of the runs their patches lie on.
struct TranslationGroup {
  std::vector<std::size_t> symmetries_;
  std::set<std::uint32_t> runs_;
};

std::set<std::uint32_t> runs_of(const Symmetry& s, const Samples& samples) {
  std::set<std::uint32_t> runs;
  for (const auto* side : {&s.patch_a_, &s.patch_b_})
    for (std::uint32_t i : *side)
      if (i < samples.size()) runs.insert(samples.run_[i]);
  return runs;
}

/// Translations grouped by shared runs (union-find), in order of their first symmetry.
std::vector<TranslationGroup> group_translations(const Samples& samples, const std::vector<Symmetry>& symmetries) {
  std::vector<std::size_t> ids;
  std::vector<std::set<std::uint32_t>> runs;
  for (std::size_t i = 0; i < symmetries.size(); ++i)
    if (symmetries[i].type_ == SymmetryType::kTranslation && Geom::L2(symmetries[i].vector_) > 0) {
      ids.push_back(i);
      runs.push_back(runs_of(symmetries[i], samples));
    }
  std::vector<std::size_t> parent(ids.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = a + 1; b < ids.size(); ++b) {
      std::size_t shared = 0;
      for (std::uint32_t r : runs[a]) shared += runs[b].count(r);
      // Substantial overlap: a third of the smaller set.
      if (3 * shared >= std::min(runs[a].size(), runs[b].size()) && shared > 0) parent[root(b)] = root(a);
    }
  std::vector<TranslationGroup> groups;
  std::vector<long> group_of(ids.size(), -1);
  for (std::size_t a = 0; a < ids.size(); ++a) {
    const std::size_t r = root(a);
    if (group_of[r] < 0) {
      group_of[r] = long(groups.size());
      groups.emplace_back();
    }
    TranslationGroup& g = groups[std::size_t(group_of[r])];
    g.symmetries_.push_back(ids[a]);
    g.runs_.insert(runs[a].begin(), runs[a].end());
  }
  return groups;
}

/// The group's runs split into parts that lie apart (two patterns that share a translation
/// vector are reported as one translation): runs are linked through neighbouring grid cells a
/// little longer than the group's periods (its translations up to twice the shortest; consecutive
/// copies fall in neighbouring cells; parts more than 2√2 periods apart stay apart), and each part keeps
/// the group's translations; the largest kMaxParts parts, in order of their first run.
std::vector<TranslationGroup> apart(const TranslationGroup& tg, const std::vector<Symmetry>& symmetries, const Samples& samples) {
  double shortest = 0, period = 0;
  for (std::size_t i : tg.symmetries_) {
    const double len = Geom::L2(symmetries[i].vector_);
    if (shortest == 0 || len < shortest) shortest = len;
  }
  // The longest period up to twice the shortest (a rectangular lattice's second side), and a
  // little over it: copies one period apart never fall two cells apart by rounding.
  for (std::size_t i : tg.symmetries_) {
    const double len = Geom::L2(symmetries[i].vector_);
    if (len <= 2 * shortest) period = std::max(period, len);
  }
  const double cell = 1.01 * std::max(period, 2 * samples.spacing_);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (std::uint32_t r : tg.runs_)
    for (std::size_t i = samples.runs_[r].begin_; i < samples.runs_[r].end_; ++i)
      x0 = std::min(x0, samples.x_[i]), y0 = std::min(y0, samples.y_[i]), x1 = std::max(x1, samples.x_[i]), y1 = std::max(y1, samples.y_[i]);
  const long nx = std::min(4096L, long((x1 - x0) / cell) + 1), ny = std::min(4096L, long((y1 - y0) / cell) + 1);
  if (tg.runs_.empty() || nx * ny > 4'000'000) return {tg};
  const double cx = 1.0 / cell, cy = cx;  // cells of one size, not the extent spread over them
  // Union-find over cells: a run joins the cells its samples fall in; neighbouring occupied cells join.
  std::vector<long> parent(std::size_t(nx * ny), -1);
  auto root = [&](long a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  };
  auto join = [&](long a, long b) { parent[std::size_t(root(b))] = root(a); };
  auto cell_of = [&](std::size_t i) {
    const long x = std::min(nx - 1, long((samples.x_[i] - x0) * cx)), y = std::min(ny - 1, long((samples.y_[i] - y0) * cy));
    return y * nx + x;
  };
  for (std::uint32_t r : tg.runs_) {
    const long first = cell_of(samples.runs_[r].begin_);
    for (std::size_t i = samples.runs_[r].begin_; i < samples.runs_[r].end_; ++i) {
      const long c = cell_of(i);
      if (parent[std::size_t(c)] < 0) parent[std::size_t(c)] = c;
      if (parent[std::size_t(first)] < 0) parent[std::size_t(first)] = first;
      join(first, c);
    }
  }
  for (long y = 0; y < ny; ++y)
    for (long x = 0; x < nx; ++x) {
      const long c = y * nx + x;
      if (parent[std::size_t(c)] < 0) continue;
      for (const auto& [dx, dy] : {std::pair<long, long>{1, 0}, {0, 1}, {1, 1}, {-1, 1}}) {
        const long xx = x + dx, yy = y + dy;
        if (xx < 0 || xx >= nx || yy >= ny || parent[std::size_t(yy * nx + xx)] < 0) continue;
        join(c, yy * nx + xx);
      }
    }
  std::map<long, TranslationGroup> parts;
  for (std::uint32_t r : tg.runs_) parts[root(cell_of(samples.runs_[r].begin_))].runs_.insert(r);
  std::vector<TranslationGroup> out;
  for (auto& [key, part] : parts) {
    part.symmetries_ = tg.symmetries_;
    out.push_back(std::move(part));
  }
  // The largest parts (by runs; ties keep the order of the first run).
  std::stable_sort(out.begin(), out.end(), [](const TranslationGroup& a, const TranslationGroup& b) { return a.runs_.size() > b.runs_.size(); });
  if (out.size() > kMaxParts) out.resize(kMaxParts);
  std::sort(out.begin(), out.end(), [](const TranslationGroup& a, const TranslationGroup& b) { return *a.runs_.begin() < *b.runs_.begin(); });
  return out;
}

Point canonical(Point v) { return (v.x() < -1e-12 || (std::abs(v.x()) <= 1e-12 && v.y() < 0)) ? -v : v; }

/// The shortest vector t1 and the shortest t2 at least `min_angle` from its line, reduced.
bool initial_lattice(std::vector<Point> vectors, double min_angle_deg, Lattice& out) {
  if (vectors.empty()) return false;
  for (Point& v : vectors) v = canonical(v);
  std::sort(vectors.begin(), vectors.end(), [](Point a, Point b) {
    const double la = Geom::L2sq(a), lb = Geom::L2sq(b);
    if (la != lb) return la < lb;
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  out.t1_ = vectors.front();
  out.two_ = false;
  const double sin_min = std::sin(min_angle_deg * kDegree);
  for (const Point& v : vectors)
    if (std::abs(Geom::cross(out.t1_, v)) >= sin_min * Geom::L2(out.t1_) * Geom::L2(v)) {
      out.t2_ = v;
      out.two_ = true;
      break;
    }
  if (out.two_) gauss_reduce(out.t1_, out.t2_);
  out.t1_ = canonical(out.t1_);
  if (out.two_ && Geom::cross(out.t1_, out.t2_) < 0) out.t2_ = -out.t2_;
  return true;
}

/// The group's translations that map the whole pattern onto itself, shortest first (at most
/// kMaxTranslations tried): a lattice vector does, the repeat of one part of
/// a motif inside the cell (a flourish drawn twice) does not.
std::vector<Point> whole_translations(const TranslationGroup& tg, const std::vector<Symmetry>& symmetries,
                                      const Samples& samples, const SampleIndex& index,
                                      const std::vector<std::uint32_t>& members, const PatternOptions& options) {
  std::vector<Point> reported;
  for (std::size_t i : tg.symmetries_) reported.push_back(canonical(symmetries[i].vector_));
  std::sort(reported.begin(), reported.end(), [](Point a, Point b) {
    const double la = Geom::L2sq(a), lb = Geom::L2sq(b);
    if (la != lb) return la < lb;
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  std::vector<Point> out;
  for (std::size_t k = 0; k < reported.size() && k < kMaxTranslations && !options.deadline_.expired(); ++k) {
    Lattice along;
    along.t1_ = reported[k];
    const Verifier verifier(samples, index, members, along, options, kLatticeShare);
    Iso t;
    t.u = reported[k];
    if (verifier.holds(t)) out.push_back(reported[k]);
  }
  return out;
}

/// The detector may report multiples of the true periods: try the lattice vectors of index 2
/// and 3 (t/2, t/3, (t1+t2)/2, …) and keep those that hold, reducing again.
Lattice refined_lattice(Lattice lattice, const Samples& samples, const SampleIndex& index,
                        const std::vector<std::uint32_t>& members, const PatternOptions& options) {
  for (int round = 0; round < 4 && !options.deadline_.expired(); ++round) {
    const Verifier verifier(samples, index, members, lattice, options, kLatticeShare);
    bool changed = false;
    for (int k : {2, 3}) {
      for (int i = 0; i < k && !changed; ++i)
        for (int j = 0; j < (lattice.two_ ? k : 1) && !changed; ++j) {
          if (i == 0 && j == 0) continue;
          const Point v = (double(i) * lattice.t1_ + double(j) * lattice.t2_) / double(k);
          Iso t;
          t.u = v;
          const Iso fitted = verifier.refine(t);
          // The fit must stay near v: a drift to another map is no evidence for v.
          if (Geom::L2(fitted.u - v) > 2 * samples.spacing_ || !verifier.holds(fitted)) continue;
          if (!lattice.two_) {
            lattice.t1_ = canonical(lattice.t1_ / double(k));  // i and k are coprime here
          } else {
            // New basis: the shortest vector of the finer lattice and the shortest one that
            // spans a cell of area/k with it.
            std::vector<Point> finer;
            for (int m = 0; m < k; ++m)
              for (int a = -2; a <= 2; ++a)
                for (int b = -2; b <= 2; ++b) {
                  const Point w = double(m) * v + double(a) * lattice.t1_ + double(b) * lattice.t2_;
                  if (Geom::L2(w) > 1e-9 * Geom::L2(lattice.t1_)) finer.push_back(w);
                }
            std::sort(finer.begin(), finer.end(), [](Point a, Point b) { return Geom::L2sq(a) < Geom::L2sq(b); });
            const double area = lattice.area() / k;
            Point s1 = finer.front(), s2 = s1;
            for (const Point& w : finer)
              if (std::abs(std::abs(Geom::cross(s1, w)) - area) < 0.05 * area) {
                s2 = w;
                break;
              }
            if (s2 == s1) continue;
            gauss_reduce(s1, s2);
            lattice.t1_ = canonical(s1);
            lattice.t2_ = Geom::cross(lattice.t1_, s2) < 0 ? -s2 : s2;
          }
          changed = true;
        }
      if (changed) break;
    }
    if (!changed) break;
  }
  return lattice;
}

/// The detector may report the translations of one direction only (rows of a wallpaper pattern
/// then look like friezes): vote for translations u across t1 as for any other map (L = I), and
/// keep the shortest one that holds on the two-generator lattice it makes.
bool second_generator(Lattice& lattice, const Samples& samples, const SampleIndex& index,
                      const std::vector<std::uint32_t>& members, const PatternOptions& options) {
  const Verifier row(samples, index, members, lattice, options, kLatticeShare);
  const double period = Geom::L2(lattice.t1_);
  const double sin_min = std::sin(options.min_lattice_angle_deg_ * kDegree);
  std::vector<Point> across;
  for (const Iso& m : row.find(Iso{}, 2 * kMaxCandidates, false)) {
    const Point u = lattice.reduce(m.u);
    if (Geom::L2(u) > 0.2 * period && std::abs(Geom::cross(lattice.t1_, u)) >= sin_min * period * Geom::L2(u))
      across.push_back(u);
  }
  std::sort(across.begin(), across.end(), [](Point a, Point b) { return Geom::L2sq(a) < Geom::L2sq(b); });
  for (const Point& u : across) {
    if (options.deadline_.expired()) return false;
    Lattice two = lattice;
    two.t2_ = u;
    two.two_ = true;
    const Verifier verifier(samples, index, members, two, options, kLatticeShare);
    Iso t;
    t.u = u;
    const Iso fitted = verifier.refine(t);
    if (Geom::L2(fitted.u - u) > 2 * samples.spacing_ || !verifier.holds(fitted)) continue;
    two.t2_ = fitted.u;
    gauss_reduce(two.t1_, two.t2_);
    two.t1_ = canonical(two.t1_);
    if (Geom::cross(two.t1_, two.t2_) < 0) two.t2_ = -two.t2_;
    lattice = two;
    return true;
  }
  return false;
}

/// Direction angle (radians, in [0, π)) of the axis of a reflection's linear part.
double axis_angle(const Iso& r) {
  double a = 0.5 * std::atan2(r.m10, r.m00);
  if (a < 0) a += kPi;
  return a;
}

/// Is the reflection a mirror (its glide along the axis, reduced by the lattice, is zero) or a
/// proper glide?
bool is_mirror(const Iso& r, const Lattice& lattice) {
  const double a = axis_angle(r);
  const Point d(std::cos(a), std::sin(a));
  const double g = std::abs(Geom::dot(r.u, d));
  const double step = lattice.projection_step(d);
  if (step <= 0) return g < 0.25 * Geom::L2(lattice.t1_);
  const double rest = std::fmod(g, step);
  return std::min(rest, step - rest) < 0.25 * step;
}

/// Is the lattice centred with respect to the axis direction d (rhombic: lattice vectors project
/// on d in steps of half the shortest lattice vector along d)?
bool centred_along(double angle, const Lattice& lattice) {
  const Point d(std::cos(angle), std::sin(angle));
  const double along = lattice.length_along(d), step = lattice.projection_step(d);
  return along > 0 && step > 0 && along > 1.5 * step;
}

bool parallel(double a, double b, double period, double tol) {
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d) < tol;
}

/// All products of the verified maps, one per linear part (the point group with its
/// translation parts modulo the lattice).
std::vector<Iso> closure(std::vector<Iso> maps, const Verifier& verifier) {
  std::vector<Iso> group{Iso{}};
  auto add = [&](const Iso& m) {
    for (const Iso& g : group)
      if (g.same_linear(m, kLinearEps)) return false;
    group.push_back(verifier.centred(m));
    return true;
  };
  for (const Iso& m : maps) add(m);
  for (bool grew = true; grew && group.size() < kMaxClosure;) {
    grew = false;
    const std::size_t n = group.size();
    for (std::size_t a = 0; a < n && group.size() < kMaxClosure; ++a)
      for (std::size_t b = 0; b < n && group.size() < kMaxClosure; ++b) grew = add(group[a].after(group[b])) || grew;
  }
  return group;
}

/// The closure of the verified maps, each of its elements verified as well: a map that holds
/// by accident (curves of the art that happen to lie on other curves) generates products that do
/// not, and is dropped, the least agreeing first, until the group holds as a whole (a group is
/// closed, and Liu et al. name it by the set of isometries that hold together).
std::vector<Iso> consistent_closure(std::vector<Iso>& verified, const Verifier& verifier) {
  for (;;) {
    std::vector<Iso> group = closure(verified, verifier);
    bool holds = true;
    for (const Iso& g : group) {
      if (g.same_linear(Iso{}, kLinearEps)) continue;
      const bool known = std::any_of(verified.begin(), verified.end(), [&](const Iso& v) { return v.same_linear(g, kLinearEps); });
      if (!known && !verifier.holds(verifier.centred(verifier.refine(g)))) holds = false;
    }
    if (holds || verified.empty()) return group;
    std::size_t weakest = 0;
    double lowest = 2;
    for (std::size_t i = 0; i < verified.size(); ++i) {
      double tested = 0;
      const double a = verifier.agreement(verified[i], verifier.tolerance(), tested);
      if (a < lowest) lowest = a, weakest = i;
    }
    verified.erase(verified.begin() + long(weakest));
  }
}

std::string frieze_name(const std::vector<Iso>& group, const std::vector<Iso>& verified, const Lattice& lattice) {
  const double along = std::atan2(lattice.t1_.y(), lattice.t1_.x());
  bool rotation = false, across = false, h_mirror = false, h_glide = false;
  for (const Iso& g : group)
    if (g.det() > 0 && !g.same_linear(Iso{}, kLinearEps)) rotation = true;
  auto note = [&](const Iso& g) {
    if (g.det() > 0) return;
    if (parallel(axis_angle(g), along, kPi, 0.05)) {
      (is_mirror(g, lattice) ? h_mirror : h_glide) = true;
    } else {
      across = true;
    }
  };
  for (const Iso& g : group) note(g);
  for (const Iso& g : verified) note(g);
  if (rotation) return h_mirror ? "p2mm" : (h_glide || across) ? "p2mg" : "p2";
  if (h_mirror) return "p11m";
  if (h_glide) return "p11g";
  return across ? "p1m1" : "p1";
}

std::string wallpaper_name(const std::vector<Iso>& group, const std::vector<Iso>& verified, const Lattice& lattice) {
  int order = 0;
  std::vector<std::pair<double, bool>> axes;  // (angle, mirror) of every reflection known
  for (const Iso& g : group)
    if (g.det() > 0) ++order;
  for (const auto* list : {&group, &verified})
    for (const Iso& g : *list)
      if (g.det() < 0) axes.push_back({axis_angle(g), is_mirror(g, lattice)});
  static const char* kRotationOnly[] = {"p1", "p1", "p2", "p3", "p4", "p4", "p6"};
  if (axes.empty()) return order <= 6 ? kRotationOnly[order] : "p1";
  const double t1 = std::atan2(lattice.t1_.y(), lattice.t1_.x());
  if (order >= 6) return "p6m";
  if (order == 4) {
    // p4m has mirrors along the square's sides; p4g only glides there (its mirrors are diagonal).
    bool side_mirror = false;
    for (const auto& [a, m] : axes)
      if (parallel(a, t1, kPi / 2, 0.05) && m) side_mirror = true;
    return side_mirror ? "p4m" : "p4g";
  }
  if (order == 3) {
    // p31m: axes along lattice vectors (3-fold centres off them); p3m1: axes across them (every
    // 3-fold centre on a mirror).
    return parallel(axes.front().first, t1, kPi / 3, 0.1) ? "p31m" : "p3m1";
  }
  // Orders 1 and 2: mirror or glide per axis direction.
  std::vector<std::pair<double, bool>> directions;
  for (const auto& axis : axes) {  // not a structured binding: clang 14 cannot capture one
    const double a = axis.first;
    const bool m = axis.second;
    auto it = std::find_if(directions.begin(), directions.end(), [&](const auto& d) { return parallel(d.first, a, kPi, 0.05); });
    if (it == directions.end()) {
      directions.push_back({a, m});
    } else {
      it->second = it->second || m;
    }
  }
  const bool centred = centred_along(directions.front().first, lattice);
  if (order == 2) {
    int mirrors = 0;
    for (const auto& d : directions) mirrors += d.second;
    if (mirrors >= 2 || (mirrors == 1 && directions.size() == 1)) return centred ? "cmm" : "pmm";
    return mirrors == 1 ? "pmg" : "pgg";
  }
  if (directions.front().second) return centred ? "cm" : "pm";
  return "pg";
}

/// Candidate axis directions: along t1, t2, t1 ± t2 and across them (angles in [0, π)).
std::vector<double> axis_candidates(const Lattice& lattice) {
  std::vector<Point> dirs{lattice.t1_};
  if (lattice.two_) dirs.insert(dirs.end(), {lattice.t2_, lattice.t1_ + lattice.t2_, lattice.t1_ - lattice.t2_});
  std::vector<double> angles;
  for (const Point& d : dirs)
    for (double extra : {0.0, kPi / 2}) {
      double a = std::fmod(std::atan2(d.y(), d.x()) + extra + 2 * kPi, kPi);
      if (std::none_of(angles.begin(), angles.end(), [&](double b) { return parallel(a, b, kPi, kDegree); }))
        angles.push_back(a);
    }
  std::sort(angles.begin(), angles.end());
  return angles;
}

}  // namespace

std::vector<Pattern> find_patterns(const Scene& scene, const Samples& samples, const std::vector<Symmetry>& symmetries,
                                   const Elements& elements, const PatternOptions& options) {
  (void)scene;
  std::vector<Pattern> out;
  if (samples.size() == 0) return out;
  const SampleIndex index(samples);
  const double tol = samples.scale_.length(options.tolerance_);
  std::vector<TranslationGroup> parts;
  for (const TranslationGroup& whole : group_translations(samples, symmetries))
    for (TranslationGroup& part : apart(whole, symmetries, samples)) parts.push_back(std::move(part));
  for (const TranslationGroup& tg : parts) {
    if (options.deadline_.expired()) break;
    std::vector<std::uint32_t> members;
    for (std::uint32_t r : tg.runs_)
      for (std::size_t i = samples.runs_[r].begin_; i < samples.runs_[r].end_; ++i) members.push_back(std::uint32_t(i));
    const std::vector<Point> vectors = whole_translations(tg, symmetries, samples, index, members, options);
    Lattice lattice;
    if (!initial_lattice(vectors, options.min_lattice_angle_deg_, lattice)) continue;
    lattice = refined_lattice(lattice, samples, index, members, options);
    if (!lattice.two_ && second_generator(lattice, samples, index, members, options))
      lattice = refined_lattice(lattice, samples, index, members, options);
    // The elements whose samples lie (mostly) on the pattern's runs.
    std::vector<std::size_t> pattern_elements;
    for (std::size_t e = 0; e < elements.elements_.size(); ++e) {
      std::size_t in = 0, all = 0;
      for (const SampleRange& r : elements.elements_[e].ranges_) {
        const SampleRun& run = samples.runs_[r.run_];
        const std::size_t n = r.end_ >= r.begin_ ? r.end_ - r.begin_ : (run.end_ - r.begin_) + (r.end_ - run.begin_);
        all += n;
        if (tg.runs_.count(std::uint32_t(r.run_))) in += n;
      }
      if (all > 0 && 2 * in > all) pattern_elements.push_back(e);
    }
    Verifier verifier(samples, index, members, lattice, options, kIsometryShare);
    {
      std::vector<Point> centres;
      bool dots = !pattern_elements.empty();
      for (std::size_t e : pattern_elements) {
        const Element& el = elements.elements_[e];
        centres.push_back(el.centroid_);
        dots = dots && el.free_rotation_ && el.class_ == elements.elements_[pattern_elements.front()].class_;
      }
      verifier.set_centres(std::move(centres), dots);
    }
    if (!lattice.two_) {
      // A frieze needs min_periods_ periods along its translation.
      const Point d = lattice.t1_ / Geom::L2(lattice.t1_);
      double lo = 1e300, hi = -1e300;
      for (std::uint32_t i : members) lo = std::min(lo, Geom::dot(samples.point(i), d)), hi = std::max(hi, Geom::dot(samples.point(i), d));
      if (std::floor((hi - lo) / Geom::L2(lattice.t1_) + 1e-6) + 1 < options.min_periods_) continue;
    }
    // Candidate isometries the lattice allows, verified on the art.
    std::vector<Iso> verified;
    bool stopped = false;
    for (int n : {2, 3, 4, 6}) {
      if (!lattice.two_ && n != 2) continue;
      const Iso l = Iso::rotation(2 * kPi / n);
      if (!lattice.preserved_by(l, kLatticeRel)) continue;
      if ((stopped = options.deadline_.expired())) break;
      const std::vector<Iso> found = verifier.find(l, kMaxCandidates);
      if (!found.empty()) verified.push_back(found.front());
    }
    for (double a : axis_candidates(lattice)) {
      if (stopped) break;
      const Iso l = Iso::reflection(a);
      if (!lattice.preserved_by(l, kLatticeRel)) continue;
      if ((stopped = options.deadline_.expired())) break;
      for (const Iso& m : verifier.find(l, kMaxCandidates)) verified.push_back(m);
    }
    if (stopped) break;
    const std::vector<Iso> group = consistent_closure(verified, verifier);
    Pattern p;
    p.kind_ = lattice.two_ ? PatternKind::kWallpaper : PatternKind::kFrieze;
    p.group_ = lattice.two_ ? wallpaper_name(group, verified, lattice) : frieze_name(group, verified, lattice);
    p.vectors_.push_back(lattice.t1_);
    if (lattice.two_) p.vectors_.push_back(lattice.t2_);
    // Origin: the centre of the highest-order rotation nearest the pattern's centroid, else the centroid.
    p.origin_ = verifier.centroid();
    double best_angle = 7;
    for (const Iso& g : group) {
      const double angle = std::abs(std::atan2(g.m10, g.m00));
      if (g.det() < 0 || angle < 0.1 || angle >= best_angle - 1e-6) continue;
      // Fixed point c = (I − L)⁻¹ u.
      const double a = 1 - g.m00, b = -g.m01, c = -g.m10, d = 1 - g.m11, det = a * d - b * c;
      if (std::abs(det) < 1e-9) continue;
      best_angle = angle;
      p.origin_ = Point((d * g.u.x() - b * g.u.y()) / det, (a * g.u.y() - c * g.u.x()) / det);
    }
    // The reported symmetries the pattern is made of: its lattice translations, and rotations or
    // reflections on its art that agree with a group isometry modulo the lattice.
    for (std::size_t i = 0; i < symmetries.size(); ++i) {
      const Symmetry& s = symmetries[i];
      if (s.type_ == SymmetryType::kScaling) continue;
      if (s.type_ == SymmetryType::kTranslation) {
        if (std::find(tg.symmetries_.begin(), tg.symmetries_.end(), i) != tg.symmetries_.end() &&
            lattice.contains(s.vector_, 3 * tol))
          p.symmetries_.push_back(i);
        continue;
      }
      std::size_t shared = 0;
      const std::set<std::uint32_t> runs = runs_of(s, samples);
      for (std::uint32_t r : runs) shared += tg.runs_.count(r);
      if (runs.empty() || 2 * shared < runs.size()) continue;
      Iso m;
      const Affine& t = s.transform_;
      m.m00 = t[0], m.m10 = t[1], m.m01 = t[2], m.m11 = t[3], m.u = Point(t[4], t[5]);
      for (const Iso& g : group)
        if (g.same_linear(m, 0.05) && lattice.contains(m.u - g.u, 3 * tol)) {
          p.symmetries_.push_back(i);
          break;
        }
    }
    p.elements_ = std::move(pattern_elements);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace vecsym
