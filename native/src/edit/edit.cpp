// Editing an arrangement in place (edit.h, paper §5.1): slide, spacing, scale.
#include "vecsym/edit.h"

#include "vecsym/curve_length.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <numeric>

namespace vecsym {

namespace {

double path_length(const Geom::Path& path) {
  double sum = 0;
  for (const Geom::Curve& c : path) sum += curve_length(c, 1e-3);
  return sum;
}

/// Signed difference b − a, on closed paths the shorter way round.
double arc_difference(const PathWalk& walk, double a, double b) {
  double d = b - a;
  if (walk.closed() && walk.length() > 0) {
    const double L = walk.length();
    d = std::fmod(d, L);
    if (d > 0.5 * L) d -= L;
    if (d <= -0.5 * L) d += L;
  }
  return d;
}

/// (along, across) of `p` in the tangent frame at arc length s.
Point local_offset(const PathWalk& walk, double s, Point p) {
  const Point t = walk.tangent(s), v = p - walk.point(s);
  return Point(Geom::dot(v, t), Geom::cross(t, v));
}

Point from_local(const PathWalk& walk, double s, Point local) {
  const Point t = walk.tangent(s), n(-t.y(), t.x());
  return walk.point(s) + t * local.x() + n * local.y();
}

/// Consecutive arc-length gaps between sorted units; closed paths add the gap back to the first.
std::vector<double> unit_gaps(const std::vector<EditUnit>& units, const PathWalk& walk) {
  std::vector<double> gaps;
  for (std::size_t u = 0; u + 1 < units.size(); ++u) gaps.push_back(units[u + 1].position_ - units[u].position_);
  if (walk.closed() && !units.empty())
    gaps.push_back(units.front().position_ + walk.length() - units.back().position_);
  return gaps;
}

}  // namespace

Affine unit_motion(const PathWalk& from, double s_from, const PathWalk& to, double s_to,
                   Point reference, double scale) {
  const double turn = wrap_angle(to.angle(s_to) - from.angle(s_from));
  const Point target = from_local(to, s_to, local_offset(from, s_from, reference));
  return Geom::Translate(-reference) * Geom::Rotate(turn) * Geom::Scale(scale) * Geom::Translate(target);
}

EditArrangement edit_arrangement_of(const Arrangement& a, const Elements& elements) {
  EditArrangement out;
  out.path_ = a.path_;
  out.closed_ = a.closed_;
  out.rule_ = a.rule_;
  out.scale_step_ = a.scale_step_;
  std::map<std::size_t, std::size_t> entry;
  for (std::size_t k = 0; k < a.elements_.size(); ++k) {
    const Element& e = elements.elements_[a.elements_[k]];
    out.elements_.push_back({e.centroid_, k < a.positions_.size() ? a.positions_[k] : 0.0, e.length_});
    entry.emplace(a.elements_[k], k);
  }
  for (auto [x, y] : a.pairs_)
    if (entry.count(x) && entry.count(y)) out.pairs_.emplace_back(entry[x], entry[y]);
  return out;
}

PathWalk::PathWalk(const Geom::Path& path, bool closed, double resolution)
    : frame_(path, std::max(path_length(path) * resolution, 1e-9)), closed_(closed) {}

double PathWalk::length() const { return frame_.length(); }

double PathWalk::wrap(double s) const {
  const double L = length();
  if (!closed_ || L <= 0) return s;
  return s - L * std::floor(s / L);
}

Point PathWalk::point(double s) const { return frame_.to_plane(Point(wrap(s), 0)); }
Point PathWalk::tangent(double s) const { return frame_.tangent(wrap(s)); }
double PathWalk::angle(double s) const { return Geom::atan2(tangent(s)); }

std::vector<EditUnit> edit_units(const EditArrangement& a, const PathWalk& walk) {
  std::vector<long> partner(a.elements_.size(), -1);
  for (auto [x, y] : a.pairs_) {
    if (x >= a.elements_.size() || y >= a.elements_.size() || x == y) continue;
    partner[x] = static_cast<long>(y);
    partner[y] = static_cast<long>(x);
  }
  std::vector<EditUnit> units;
  std::vector<bool> used(a.elements_.size(), false);
  for (std::size_t i = 0; i < a.elements_.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    const EditElement& e = a.elements_[i];
    EditUnit u{{i}, walk.wrap(e.position_), e.centroid_, e.size_};
    if (partner[i] >= 0 && !used[static_cast<std::size_t>(partner[i])]) {
      const auto j = static_cast<std::size_t>(partner[i]);
      used[j] = true;
      const EditElement& f = a.elements_[j];
      u.members_.push_back(j);
      u.position_ = walk.wrap(e.position_ + 0.5 * arc_difference(walk, e.position_, f.position_));
      u.reference_ = 0.5 * (e.centroid_ + f.centroid_);
      u.size_ = Geom::distance(e.centroid_, f.centroid_);
    }
    units.push_back(std::move(u));
  }
  std::stable_sort(units.begin(), units.end(),
                   [](const EditUnit& x, const EditUnit& y) { return x.position_ < y.position_; });
  return units;
}

LearnedSpacing learned_spacing(const EditArrangement& a, const std::vector<EditUnit>& units,
                               const PathWalk& walk) {
  LearnedSpacing out;
  const std::vector<double> gaps = unit_gaps(units, walk);
  if (gaps.empty()) return out;
  out.gap_ = std::accumulate(gaps.begin(), gaps.end(), 0.0) / double(gaps.size());
  double ratio = 0;
  for (std::size_t i = 0; i < gaps.size(); ++i) ratio += gaps[i] / std::max(units[i].size_, 1e-12);
  out.ratio_ = ratio / double(gaps.size());
  return out;
}

EditResult edit_arrangement(const EditArrangement& a, const EditOptions& options) {
  EditResult result;
  const std::size_t count = a.elements_.size();
  result.transforms_.assign(count, Affine::identity());
  result.positions_.resize(count);
  result.centroids_.resize(count);
  result.sizes_.resize(count);
  result.scale_step_ = a.scale_step_;
  if (count == 0) return result;

  const PathWalk walk(a.path_, a.closed_, options.resolution_);
  const std::vector<EditUnit> units = edit_units(a, walk);
  const std::size_t n = units.size();
  const std::size_t anchor_element = std::min(options.anchor_, count - 1);
  std::size_t anchor = 0;
  for (std::size_t u = 0; u < n; ++u)
    for (std::size_t m : units[u].members_)
      if (m == anchor_element) anchor = u;

  // Steps from the anchor; closed rings split the others into a forward and a backward half.
  std::vector<int> steps(n, 0);
  const std::size_t ahead = a.closed_ ? (n - 1) - (n - 1) / 2 : n - 1 - anchor;
  const std::size_t behind = a.closed_ ? (n - 1) / 2 : anchor;
  for (std::size_t j = 1; j <= ahead; ++j) steps[(anchor + j) % n] = static_cast<int>(j);
  for (std::size_t j = 1; j <= behind; ++j) steps[(anchor + n - j) % n] = static_cast<int>(j);
  std::vector<double> factor(n);
  for (std::size_t u = 0; u < n; ++u) factor[u] = std::pow(options.scale_, steps[u]);

  // New gaps: gap u starts at unit u; proportional gaps follow that unit's new size (§4.6).
  const std::vector<double> gaps = unit_gaps(units, walk);
  auto new_gap = [&](std::size_t u) {
    const double follow = a.rule_ == SpacingRule::kProportional ? factor[u] : 1.0;
    return gaps[u] * options.spacing_ * follow;
  };
  std::vector<double> s(n);
  s[anchor] = units[anchor].position_;
  for (std::size_t j = 1; j <= ahead; ++j) {
    const std::size_t u = (anchor + j) % n, prev = (anchor + j - 1) % n;
    s[u] = s[prev] + new_gap(prev);
  }
  for (std::size_t j = 1; j <= behind; ++j) {
    const std::size_t u = (anchor + n - j) % n, next = (u + 1) % n;
    s[u] = s[next] - new_gap(u);
  }

  double slide = options.slide_;
  if (options.slide_fraction_) {
    const double mean_gap = gaps.empty() ? 0.0
                                         : std::accumulate(gaps.begin(), gaps.end(), 0.0) / double(gaps.size());
    slide *= mean_gap;
  }
  for (double& v : s) v += slide;

  for (std::size_t u = 0; u < n; ++u) {
    const EditUnit& unit = units[u];
    const Affine motion = unit_motion(walk, unit.position_, walk, s[u], unit.reference_, factor[u]);
    for (std::size_t m : unit.members_) {
      const EditElement& e = a.elements_[m];
      result.transforms_[m] = motion;
      result.centroids_[m] = e.centroid_ * motion;
      result.sizes_[m] = e.size_ * factor[u];
      result.positions_[m] = walk.wrap(s[u] + arc_difference(walk, unit.position_, e.position_));
    }
  }

  // Scale step after the edit: the mean growth between consecutive units (as detection, §4.6).
  if (n > 1 && options.scale_ != 1.0) {
    double log_growth = 0;
    std::size_t pairs = a.closed_ ? n : n - 1;
    for (std::size_t u = 0; u < pairs; ++u) {
      const std::size_t v = (u + 1) % n;
      log_growth += std::log(factor[v] / factor[u]);
    }
    result.scale_step_ = a.scale_step_ * std::exp(log_growth / double(pairs));
  }
  return result;
}

EditArrangement apply_edit(const EditArrangement& a, const EditResult& result) {
  EditArrangement out = a;
  for (std::size_t i = 0; i < out.elements_.size() && i < result.positions_.size(); ++i) {
    out.elements_[i].position_ = result.positions_[i];
    out.elements_[i].centroid_ = result.centroids_[i];
    out.elements_[i].size_ = result.sizes_[i];
  }
  out.scale_step_ = result.scale_step_;
  return out;
}

}  // namespace vecsym
