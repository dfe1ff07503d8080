/// Matches ─► points of the four transformation spaces ─► mean-shift modes (paper §3, §4.3),
/// and the shapes and motifs that patch growing and scoring work on.
#include "symmetry_detector.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <Eigen/Dense>

#include "mean_shift.h"
#include "parallel.h"

namespace vecsym::symmetry_detail {

Point fixed_point(const Affine& t) {
  const double a = 1 - t[0], b = -t[2], c = -t[1], d = 1 - t[3];
  const double det = a * d - b * c;
  if (std::abs(det) < 1e-15) return Point(0, 0);
  return Point((d * t[4] - b * t[5]) / det, (-c * t[4] + a * t[5]) / det);
}

Affine rotation_about(Point c, double angle_rad, double scale) {
  const double co = scale * std::cos(angle_rad), si = scale * std::sin(angle_rad);
  const Point t = c - Point(co * c[Geom::X] - si * c[Geom::Y], si * c[Geom::X] + co * c[Geom::Y]);
  return Affine(co, si, -si, co, t[Geom::X], t[Geom::Y]);
}

Affine reflection_across(double angle_deg, double offset, Point ref) {
  const double a = angle_deg / kDeg;
  const Point nu(-std::sin(a), std::cos(a));
  const double c2 = std::cos(2 * a), s2 = std::sin(2 * a);
  // Axis {x : (x − ref)·ν = offset}; reflection x ↦ A x + 2ρν with ρ = offset + ref·ν.
  const double rho = offset + Geom::dot(ref, nu);
  return Affine(c2, s2, s2, -c2, 2 * rho * nu[Geom::X], 2 * rho * nu[Geom::Y]);
}

Params params_of(SymmetryType type, const Affine& t, Point ref) {
  Params p;
  p.type_ = type;
  switch (type) {
    case SymmetryType::kReflection: {
      double a = 0.5 * rotation_angle(t);
      a = std::fmod(a, kPi);
      if (a < 0) a += kPi;
      const Point nu(-std::sin(a), std::cos(a));
      const double rho = 0.5 * (t[4] * nu[Geom::X] + t[5] * nu[Geom::Y]);
      p.angle_ = a * kDeg;
      if (p.angle_ >= 180.0) p.angle_ -= 180.0;
      p.offset_ = rho - Geom::dot(ref, nu);
      break;
    }
    case SymmetryType::kRotation: {
      double a = rotation_angle(t) * kDeg;
      p.center_ = fixed_point(t);
      p.angle_ = std::abs(a);  // θ and −θ about one centre are the same symmetry
      break;
    }
    case SymmetryType::kTranslation: {
      Point v(t[4], t[5]);
      if (v[Geom::X] < 0 || (v[Geom::X] == 0 && v[Geom::Y] < 0)) v = -v;
      p.vector_ = v;
      break;
    }
    case SymmetryType::kScaling: {
      p.center_ = fixed_point(t);
      p.angle_ = rotation_angle(t) * kDeg;
      p.log_scale_ = std::log(similarity_scale(t));
      if (p.log_scale_ < 0) {  // canonical: enlarging
        p.log_scale_ = -p.log_scale_;
        p.angle_ = -p.angle_;
      }
      break;
    }
  }
  return p;
}

Affine transform_of(const Params& p, Point ref) {
  switch (p.type_) {
    case SymmetryType::kReflection: return reflection_across(p.angle_, p.offset_, ref);
    case SymmetryType::kRotation: return rotation_about(p.center_, p.angle_ / kDeg);
    case SymmetryType::kTranslation: return Geom::Translate(p.vector_);
    case SymmetryType::kScaling:
      return rotation_about(p.center_, p.angle_ / kDeg, std::exp(p.log_scale_));
  }
  return Affine::identity();
}

void Detector::group_shapes(const std::vector<std::pair<std::size_t, std::size_t>>& outlines) {
  const std::size_t n = scene_.curves_.size();
  shape_.resize(n);
  std::iota(shape_.begin(), shape_.end(), std::size_t{0});
  std::vector<Geom::Rect> box(n);
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < n; ++c) {
    const Geom::OptRect b = scene_.curves_[c].path_.boundsFast();
    if (!b) continue;
    box[c] = *b;
    box[c].expandBy(eps_);
    order.push_back(c);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const std::size_t na = scene_.curves_[a].node_, nb = scene_.curves_[b].node_;
    return na < nb || (na == nb && box[a].left() < box[b].left());
  });
  auto find = [&](std::size_t c) {
    while (shape_[c] != c) c = shape_[c] = shape_[shape_[c]];
    return c;
  };
  std::vector<std::size_t> active;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t c = order[k];
    if (k > 0 && scene_.curves_[order[k - 1]].node_ != scene_.curves_[c].node_) active.clear();
    std::size_t keep = 0;
    for (std::size_t a : active) {
      if (box[a].right() < box[c].left()) continue;  // passed: no later box reaches it
      active[keep++] = a;
      if (box[a].intersects(box[c])) {
        const std::size_t ra = find(a), rc = find(c);
        if (ra != rc) shape_[std::max(ra, rc)] = std::min(ra, rc);
      }
    }
    active.resize(keep);
    active.push_back(c);
  }
  for (std::size_t c = 0; c < n; ++c) shape_[c] = find(c);
  motif_ = shape_;
  auto motif_of = [&](std::size_t c) {
    while (motif_[c] != c) c = motif_[c] = motif_[motif_[c]];
    return c;
  };
  for (const auto& [a, b] : outlines) {
    if (a >= n || b >= n) continue;
    const std::size_t ra = motif_of(a), rb = motif_of(b);
    if (ra != rb) motif_[std::max(ra, rb)] = std::min(ra, rb);
  }
  for (std::size_t c = 0; c < n; ++c) motif_[c] = motif_of(c);
  curve_run_.assign(n, -1);
  for (std::size_t r = 0; r < s_.runs_.size(); ++r) curve_run_[s_.runs_[r].curve_] = long(r);
  motif_curves_.assign(n, {});
  for (std::size_t c = 0; c < n; ++c)
    if (curve_run_[c] >= 0) motif_curves_[motif_[c]].push_back(c);
}

std::vector<Candidate> Detector::cluster(SymmetryType type) const {
  const double bp = o_.bandwidth_position_ * size_, ba = o_.bandwidth_angle_,
               bl = o_.bandwidth_log_scale_;
  std::vector<double> pts;
  std::vector<std::size_t> owner;  // match index per point
  std::vector<char> flipped;       // per point: the canonical parameters invert the match
  std::size_t dim = 0;
  bool flip = false;
  auto add = [&](std::initializer_list<double> v, std::size_t m) {
    pts.insert(pts.end(), v.begin(), v.end());
    owner.push_back(m);
    flipped.push_back(flip);
  };
  // Room for every match of the space and its seam twins (at most two, in up to 4 dimensions):
  // growing by doubling copied the points into fresh pages; pages never written are never touched.
  const auto of_type = std::size_t(std::count_if(matches_.begin(), matches_.end(), [type](const Match& m) { return m.type_ == type; }));
  pts.reserve(3 * 4 * of_type);
  owner.reserve(3 * of_type);
  flipped.reserve(3 * of_type);
  for (std::size_t m = 0; m < matches_.size(); ++m) {
    const Match& match = matches_[m];
    if (match.type_ != type) continue;
    const Params p = params_of(type, match.transform_, ref_);
    flip = inverted(type, match.transform_);
    switch (type) {
      case SymmetryType::kReflection:
        dim = 2;
        add({p.angle_ / ba, p.offset_ / bp}, m);
        if (p.angle_ > 180 - 3 * ba) add({(p.angle_ - 180) / ba, -p.offset_ / bp}, m);
        if (p.angle_ < 3 * ba) add({(p.angle_ + 180) / ba, -p.offset_ / bp}, m);
        break;
      case SymmetryType::kRotation:
        dim = 3;
        add({p.center_[Geom::X] / bp, p.center_[Geom::Y] / bp, p.angle_ / ba}, m);
        break;
      case SymmetryType::kTranslation:
        dim = 2;
        add({p.vector_[Geom::X] / bp, p.vector_[Geom::Y] / bp}, m);
        if (p.vector_[Geom::X] < 3 * bp) add({-p.vector_[Geom::X] / bp, -p.vector_[Geom::Y] / bp}, m);
        break;
      case SymmetryType::kScaling:
        dim = 4;
        add({p.center_[Geom::X] / bp, p.center_[Geom::Y] / bp, p.log_scale_ / bl, p.angle_ / ba}, m);
        if (p.angle_ > 180 - 3 * ba)
          add({p.center_[Geom::X] / bp, p.center_[Geom::Y] / bp, p.log_scale_ / bl, (p.angle_ - 360) / ba}, m);
        if (p.angle_ < -180 + 3 * ba)
          add({p.center_[Geom::X] / bp, p.center_[Geom::Y] / bp, p.log_scale_ / bl, (p.angle_ + 360) / ba}, m);
        break;
    }
  }
  std::vector<Candidate> out;
  if (owner.empty()) return out;
  MeanShiftOptions ms;
  ms.min_weight_ = o_.min_cluster_size_;
  ms.deadline_ = o_.deadline_;
  const auto modes = mean_shift(pts, dim, {}, ms);
  for (const MeanShiftMode& mode : modes) {
    Params p;
    p.type_ = type;
    const auto& c = mode.center_;
    switch (type) {
      case SymmetryType::kReflection:
        p.angle_ = c[0] * ba;
        p.offset_ = c[1] * bp;
        if (p.angle_ < 0 || p.angle_ >= 180) continue;  // its twin inside [0,180) stands for it
        break;
      case SymmetryType::kRotation:
        p.center_ = Point(c[0] * bp, c[1] * bp);
        p.angle_ = c[2] * ba;
        break;
      case SymmetryType::kTranslation:
        p.vector_ = Point(c[0] * bp, c[1] * bp);
        if (p.vector_[Geom::X] < -1e-12) continue;
        break;
      case SymmetryType::kScaling:
        p.center_ = Point(c[0] * bp, c[1] * bp);
        p.log_scale_ = c[2] * bl;
        p.angle_ = c[3] * ba;
        if (p.angle_ <= -180 || p.angle_ > 180) continue;
        break;
    }
    if (trivial(p)) continue;
    std::vector<std::uint32_t> seeds;
    for (std::size_t k : mode.members_) seeds.push_back(matches_[owner[k]].i_);
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    if (int(seeds.size()) < o_.min_cluster_size_) continue;
    if (!o_.pair_symmetries_ && one_pair(mode.members_, owner, flipped)) continue;
    Candidate cand;
    cand.params_ = p;
    cand.seeds_ = std::move(seeds);
    out.push_back(std::move(cand));
  }
  return out;
}

bool Detector::inverted(SymmetryType type, const Affine& t) const {
  switch (type) {
    case SymmetryType::kReflection: return false;  // an involution
    case SymmetryType::kRotation: {
      const double angle = rotation_angle(t) * kDeg;
      return angle < 0 && angle > -180.0 + o_.bandwidth_angle_;  // a half turn is an involution
    }
    case SymmetryType::kTranslation: return t[4] < 0 || (t[4] == 0 && t[5] < 0);
    case SymmetryType::kScaling: return similarity_scale(t) < 1;
  }
  return false;
}

bool Detector::one_pair(const std::vector<std::size_t>& members, const std::vector<std::size_t>& owner,
              const std::vector<char>& flipped) const {
  std::map<std::pair<std::size_t, std::size_t>, int> pairs;
  for (std::size_t k : members) {
    const Match& m = matches_[owner[k]];
    std::size_t a = shape_[curve_of(m.i_)], b = shape_[curve_of(m.j_)];
    if (flipped[k]) std::swap(a, b);
    ++pairs[{a, b}];
  }
  const int least = std::max(o_.min_cluster_size_, int(members.size() / 10));
  std::set<std::size_t> from, to;
  for (const auto& [pair, n] : pairs) {
    if (n < least) continue;
    if (pair.first == pair.second) return false;  // a shape onto itself: verify
    from.insert(pair.first);
    to.insert(pair.second);
  }
  if (from.empty()) return false;
  for (std::size_t a : from)
    if (to.count(a)) return false;  // chains or closes: a structure
  return true;
}

bool Detector::trivial(const Params& p) const {
  switch (p.type_) {
    case SymmetryType::kReflection: return false;
    case SymmetryType::kRotation: return p.angle_ < 1.0;
    case SymmetryType::kTranslation: return Geom::L2(p.vector_) < 2 * eps_;
    case SymmetryType::kScaling: return p.log_scale_ < 0.01;
  }
  return false;
}

}  // namespace vecsym::symmetry_detail
