/// Verified candidates ─► symmetries: duplicates and equivalent maps dropped, rotations about one
/// centre merged into a cyclic group with its order, translations into their generator.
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

double Detector::difference(const Params& p, const Params& q) const {
  const double pos = 2 * eps_;
  switch (p.type_) {
    case SymmetryType::kReflection: {
      double da = p.angle_ - q.angle_, off = q.offset_;
      if (da > 90) { da -= 180; off = -off; }
      if (da < -90) { da += 180; off = -off; }
      return std::max(std::abs(da) / 1.5, std::abs(p.offset_ - off) / pos);
    }
    case SymmetryType::kRotation:
      return std::max(Geom::L2(p.center_ - q.center_) / pos, std::abs(p.angle_ - q.angle_) / 1.5);
    case SymmetryType::kTranslation:
      return std::min(Geom::L2(p.vector_ - q.vector_), Geom::L2(p.vector_ + q.vector_)) / pos;
    case SymmetryType::kScaling: {
      double da = std::fmod(std::abs(p.angle_ - q.angle_), 360.0);
      da = std::min(da, 360 - da);
      return std::max({Geom::L2(p.center_ - q.center_) / pos, da / 1.5,
                       std::abs(p.log_scale_ - q.log_scale_) / 0.02});
    }
  }
  return 1e9;
}

bool Detector::same_symmetry(const Params& p, const Params& q) const {
  const double pos = 2 * eps_, far2 = pos * pos * (1 + 1e-9);
  switch (p.type_) {
    case SymmetryType::kRotation:
    case SymmetryType::kScaling:
      if (Geom::L2sq(p.center_ - q.center_) > far2) return false;
      if (p.type_ == SymmetryType::kRotation && std::abs(p.angle_ - q.angle_) / 1.5 > 1.0) return false;
      break;
    case SymmetryType::kTranslation:
      if (Geom::L2sq(p.vector_ - q.vector_) > far2 && Geom::L2sq(p.vector_ + q.vector_) > far2) return false;
      break;
    case SymmetryType::kReflection: break;
  }
  return difference(p, q) <= 1.0;
}

std::vector<Candidate> Detector::deduplicate(std::vector<Candidate> in) const {
  std::stable_sort(in.begin(), in.end(),
                   [&](const Candidate& x, const Candidate& y) { return strength(x) > strength(y); });
  std::vector<Candidate> out;
  for (Candidate& c : in) {
    bool same = false;
    for (const Candidate& k : out)
      if (same_symmetry(k.params_, c.params_)) { same = true; break; }
    if (!same) out.push_back(std::move(c));
  }
  return out;
}

std::vector<Candidate> Detector::drop_equivalent(std::vector<Candidate> in) const {
  std::vector<std::size_t> order(in.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return strength(in[x]) > strength(in[y]); });
  std::vector<char> keep(in.size(), 1);
  const double near2 = 4 * tight_ * tight_;  // (2 · tight)², squared: no square roots here
  std::vector<Point> mapped;
  for (std::size_t a = 0; a < order.size(); ++a) {
    const Candidate& c = in[order[a]];
    double total = 0.0;
    mapped.clear();
    for (std::uint32_t i : c.a_) {
      total += s_.weight_[i];
      mapped.push_back(transformed(s_.point(i), c.transform_));
    }
    if (!(total > 0)) continue;
    Geom::Rect box(s_.point(c.a_.front()), s_.point(c.a_.front()));
    for (std::uint32_t i : c.a_) box.expandTo(s_.point(i));
    // The patch lies within `radius` of `centre`. Where two maps part by more than twice the
    // agreement distance everywhere within it, every sample disagrees: no need to map them.
    const Point centre = box.midpoint();
    double radius2 = 0.0;
    for (std::uint32_t i : c.a_) radius2 = std::max(radius2, Geom::L2sq(s_.point(i) - centre));
    const double radius = std::sqrt(radius2);
    const Point centre_c = transformed(centre, c.transform_);
    // Agreement on 0.8 of the weight is out of reach once more than 0.2 disagrees (with a
    // margin far above the rounding of the sums): most pairs differ from the first sample on.
    const double out_of_reach = (0.2 + 1e-9) * total;
    for (std::size_t b = 0; b < a && keep[order[a]]; ++b) {
      if (!keep[order[b]]) continue;
      const Candidate& k = in[order[b]];
      if (apart_on(c.transform_, k.transform_, centre, centre_c, radius, 4 * tight_)) continue;
      double agree = 0.0, disagree = 0.0;
      for (std::size_t n = 0; n < c.a_.size() && disagree <= out_of_reach; ++n) {
        const std::uint32_t i = c.a_[n];
        const Point d = mapped[n] - transformed(s_.point(i), k.transform_);
        (Geom::dot(d, d) < near2 ? agree : disagree) += s_.weight_[i];
      }
      if (disagree <= out_of_reach && agree >= 0.8 * total) keep[order[a]] = 0;
    }
  }
  std::vector<Candidate> out;
  for (std::size_t k = 0; k < in.size(); ++k)
    if (keep[k]) out.push_back(std::move(in[k]));
  return out;
}

bool Detector::apart_on(const Affine& t, const Affine& u, Point centre, Point centre_t, double radius,
                     double distance) {
  const Point d = centre_t - transformed(centre, u);
  double norm2 = 0.0;
  for (int k = 0; k < 4; ++k) norm2 += (t[k] - u[k]) * (t[k] - u[k]);
  const double reach = std::sqrt(norm2) * radius + distance;
  return Geom::L2sq(d) > reach * reach;
}

std::vector<Candidate> Detector::merge_rotations(std::vector<Candidate> in) const {
  std::stable_sort(in.begin(), in.end(), [](const Candidate& x, const Candidate& y) {
    return x.params_.angle_ < y.params_.angle_;
  });
  std::vector<char> used(in.size(), 0);
  std::vector<Candidate> out;
  // Centres further apart than this, squared, are certainly 2·d_ε apart (no hypot needed).
  const double near2 = 4 * eps_ * eps_ * (1 + 1e-9);
  for (std::size_t g = 0; g < in.size(); ++g) {
    if (used[g]) continue;
    used[g] = 1;
    Candidate base = in[g];
    std::vector<std::size_t> group{g};
    for (std::size_t h = g + 1; h < in.size(); ++h)
      if (!used[h] && Geom::L2sq(in[h].params_.center_ - base.params_.center_) <= near2 &&
          Geom::L2(in[h].params_.center_ - base.params_.center_) < 2 * eps_) {
        group.push_back(h);
      }
    std::vector<std::uint32_t> patch;
    for (std::size_t h : group) patch.insert(patch.end(), in[h].a_.begin(), in[h].a_.end());
    std::sort(patch.begin(), patch.end());
    patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
    // Order: the smallest n with base angle ≈ m·360/n, gcd(m, n) = 1, whose powers all verify.
    const double angle = base.params_.angle_;
    int order = 0;
    // On the patches of the whole group, then on the base's own: a square's quarter turn is
    // cyclic on the square even where a half turn about its centre also maps a row of squares.
    std::vector<std::uint32_t> own = base.a_;
    std::sort(own.begin(), own.end());
    bool whole = false;  // the order holds on the patches of the whole group
    // A figure's own group (intrinsic_groups) has its order already.
    for (const std::vector<std::uint32_t>* on : {&patch, &own}) {
      if (base.intrinsic_ && base.order_ > 0) {
        order = base.order_;
        whole = true;
        break;
      }
      order = cyclic_order(base.params_.center_, angle, *on);
      whole = order && on == &patch;
      if (order || on == &own || own.size() == patch.size()) break;
    }
    // Members that are multiples of the generator are the same symmetry group: merge them.
    const double unit = order ? 360.0 / order : angle;
    const double within = order ? order_tolerance(order) : o_.order_tolerance_deg_;
    for (std::size_t h : group) {
      if (h == g) continue;
      const double r = in[h].params_.angle_ / unit;
      bool multiple = std::abs(r - std::round(r)) * unit < within;
      if (!multiple && order) {
        const double back = (360.0 - in[h].params_.angle_) / unit;
        multiple = std::abs(back - std::round(back)) * unit < within;
      }
      if (!multiple) continue;
      // Unless the order holds on the whole group, a multiple joins the base only where the
      // base carries the multiple's patch too (a partial ring's steps); a half turn about a square's centre
      // that maps a row of squares is no power of the square's own quarter turn.
      if (!whole && coverage(base.transform_, in[h].a_) < 0.5) continue;
      used[h] = 1;
      base.a_.insert(base.a_.end(), in[h].a_.begin(), in[h].a_.end());
      base.b_.insert(base.b_.end(), in[h].b_.begin(), in[h].b_.end());
      base.score_ = std::max(base.score_, in[h].score_);
    }
    // A patch that the turn by half a step maps onto the art too is round about the centre (a
    // circle, a ring drawn as Béziers): its continuous symmetry is no finding, at any order.
    if (!base.intrinsic_ && round_about(base.params_.center_, 0.5 * unit, sorted(base.a_))) continue;
    if (order) {
      base.order_ = order;
      base.params_.angle_ = 360.0 / order;
      base.transform_ = rotation_about(base.params_.center_, 2 * kPi / order);
    }
    out.push_back(std::move(base));
  }
  return out;
}

bool Detector::round_about(Point centre, double angle_deg, const std::vector<std::uint32_t>& whole_patch) const {
  return coverage(rotation_about(centre, angle_deg / kDeg), evenly(whole_patch, 256)) >= kRoundCoverage;
}

std::vector<Candidate> Detector::merge_translations(std::vector<Candidate> in) const {
  std::stable_sort(in.begin(), in.end(), [](const Candidate& x, const Candidate& y) {
    return Geom::L2(x.params_.vector_) < Geom::L2(y.params_.vector_);
  });
  std::vector<Candidate> out;
  for (Candidate& c : in) {
    bool merged = false;
    for (Candidate& k : out) {
      const Point u = k.params_.vector_;
      const double r = Geom::dot(c.params_.vector_, u) / Geom::dot(u, u);
      const double n = std::round(r);
      if (std::abs(n) >= 2 && Geom::L2(c.params_.vector_ - u * n) < 2 * eps_) {
        k.a_.insert(k.a_.end(), c.a_.begin(), c.a_.end());
        k.b_.insert(k.b_.end(), c.b_.begin(), c.b_.end());
        merged = true;
        break;
      }
    }
    if (!merged) out.push_back(std::move(c));
  }
  return out;
}

Symmetry Detector::to_symmetry(const Candidate& c) const {
  Symmetry s;
  s.type_ = c.params_.type_;
  s.transform_ = c.transform_;
  s.score_ = c.score_;
  s.patch_a_ = c.a_;
  s.patch_b_ = c.b_;
  switch (s.type_) {
    case SymmetryType::kReflection: {
      const double a = c.params_.angle_ / kDeg;
      s.axis_direction_ = Point(std::cos(a), std::sin(a));
      const Point nu(-std::sin(a), std::cos(a));
      s.axis_point_ = ref_ + nu * c.params_.offset_;
      break;
    }
    case SymmetryType::kRotation:
      s.center_ = c.params_.center_;
      s.angle_deg_ = c.params_.angle_;
      s.order_ = c.order_;
      break;
    case SymmetryType::kTranslation: s.vector_ = c.params_.vector_; break;
    case SymmetryType::kScaling:
      s.center_ = c.params_.center_;
      s.angle_deg_ = c.params_.angle_;
      s.factor_ = std::exp(c.params_.log_scale_);
      break;
  }
  // Support: the (node, subpath) pairs that either side of the patches lies on.
  std::map<std::size_t, std::vector<int>> by_node;
  for (const auto* side : {&c.a_, &c.b_})
    for (std::uint32_t i : *side) {
      const SceneCurve& curve = scene_.curves_[s_.runs_[s_.run_[i]].curve_];
      by_node[curve.node_].push_back(curve.subpath_);
    }
  for (auto& [node, subs] : by_node) {
    std::sort(subs.begin(), subs.end());
    subs.erase(std::unique(subs.begin(), subs.end()), subs.end());
    s.support_.push_back({node, subs});
  }
  return s;
}

}  // namespace vecsym::symmetry_detail
