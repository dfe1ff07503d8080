/// Matches ─► transformation spaces ─► mean-shift ─► verified symmetries (paper §3, §4.3;
/// clustering and patch growing after Mitra et al. 2006).
#include "vecsym/symmetry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <Eigen/Dense>

#include "mean_shift.h"
#include "parallel.h"
#include "sample_index.h"
#include "transform_fit.h"

namespace vecsym {
namespace {

constexpr double kDeg = 180.0 / kPi;
/// Rotation groups up to this order verify every mode about their centre; above it (a star of
/// 97 spikes: 48 rotation modes, 97 mirror modes) one head implies its multiples and one mirror
/// the others (Detector::run).
constexpr int kVerifiedOrders = 12;
/// Weight of the point-to-point error against the point-to-plane one in refits.
constexpr double kPointToPoint = 0.05;

/// Canonical parameters of a symmetry (one parametrisation per transformation space, §3).
struct Params {
  SymmetryType type_ = SymmetryType::kReflection;
  double angle_ = 0.0;   ///< degrees: reflection axis [0,180); rotation (0,180]; scaling (−180,180]
  double offset_ = 0.0;  ///< reflection: signed distance of the axis from the reference point
  Point center_;         ///< rotation / scaling centre
  Point vector_;         ///< translation
  double log_scale_ = 0.0;
};

/// Fixed point of x ↦ L·x + t (L − I invertible).
Point fixed_point(const Affine& t) {
  const double a = 1 - t[0], b = -t[2], c = -t[1], d = 1 - t[3];
  const double det = a * d - b * c;
  if (std::abs(det) < 1e-15) return Point(0, 0);
  return Point((d * t[4] - b * t[5]) / det, (-c * t[4] + a * t[5]) / det);
}

Affine rotation_about(Point c, double angle_rad, double scale = 1.0) {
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

/// Parameters of a transform of the given type. `ref`: reference point (scene centre).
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

/// A verified candidate.
struct Candidate {
  Params params_;
  Affine transform_;
  std::vector<std::uint32_t> a_, b_;  ///< corresponding samples
  double length_ = 0.0;               ///< arc length of patch a
  double score_ = 0.0;
  std::vector<std::uint32_t> seeds_;
  int order_ = 0;
};

class Detector {
 public:
  Detector(const Scene& scene, const Samples& samples, const std::vector<Match>& matches,
           const SymmetryOptions& options, int threads,
           const std::vector<std::pair<std::size_t, std::size_t>>& outlines)
      : scene_(scene), s_(samples), matches_(matches), o_(options), index_(samples), threads_(threads) {
    size_ = samples.scale_.scene_size_ > 0 ? samples.scale_.scene_size_ : 1.0;
    eps_ = o_.distance_tolerance_ * size_;
    tight_ = std::min(eps_, o_.verify_tolerance_ * size_);
    ref_ = scene.bbox_ ? scene.bbox_->midpoint() : Point(0, 0);
    group_shapes(outlines);
    shape_length_.assign(scene.curves_.size(), 0.0);
    for (const SampleRun& run : samples.runs_) shape_length_[shape_[run.curve_]] += run.length_;
  }

  std::vector<Symmetry> run() {
    // The four spaces are independent: one task each, combined in this order.
    constexpr SymmetryType kTypes[] = {SymmetryType::kReflection, SymmetryType::kRotation,
                                       SymmetryType::kTranslation, SymmetryType::kScaling};
    std::vector<std::vector<Candidate>> per_type(std::size(kTypes));
    parallel_for(per_type.size(), threads_, [&](std::size_t k) { per_type[k] = cluster(kTypes[k]); });
    // Verification, the bulk of the work, is independent per mode: all modes of all spaces are
    // shared out among the threads, each keeps its slot, and the spaces keep their order.
    std::vector<std::pair<std::size_t, std::size_t>> modes;  // (space, mode)
    for (std::size_t k = 0; k < per_type.size(); ++k)
      for (std::size_t m = 0; m < per_type[k].size(); ++m) modes.push_back({k, m});
    std::vector<char> passed(modes.size(), 0);
    // In chunks of modes, so that one set of marks (a word per sample, cleared by generation)
    // serves many modes: one per mode was a clear of every sample per verification.
    auto verify_all = [&](const std::vector<std::size_t>& which) {
      parallel_for_chunks(which.size(), 16, threads_, [&](std::size_t, std::size_t begin, std::size_t end) {
        Marks marks(s_.size());
        for (std::size_t k = begin; k < end; ++k) {
          if (o_.deadline_.expired()) return;  // out of time: the modes left are dropped
          const auto [space, mode] = modes[which[k]];
          passed[which[k]] = verify(per_type[space][mode], marks);
        }
      });
    };
    // Shapes of high order (a star of 97 spikes: 48 rotation modes about one centre and 97
    // mirror axes through it) verify in work of one group, not of every mode: first the
    // smallest rotation about each centre and everything but rotations and reflections; a head
    // whose powers close a cyclic group of order n implies the other rotations about its centre
    // that are multiples of 360/n, and one mirror through that centre verified implies the
    // others (the group is D_n, name_symmetries reports it once). What is implied is not
    // verified; what is not implied is, as before.
    std::vector<std::size_t> first, later;
    std::vector<long> group_of(modes.size(), -1);  // rotation mode -> its centre's group in heads
    std::vector<std::size_t> heads;                // per centre: the mode of smallest angle
    std::vector<Point> centre_of_group;
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const SymmetryType type = kTypes[modes[k].first];
      if (type == SymmetryType::kReflection) continue;
      if (type != SymmetryType::kRotation) {
        first.push_back(k);
        continue;
      }
      const Params& p = per_type[modes[k].first][modes[k].second].params_;
      for (std::size_t g = 0; g < heads.size() && group_of[k] < 0; ++g)
        if (Geom::L2(centre_of_group[g] - p.center_) < 2 * eps_) group_of[k] = long(g);
      if (group_of[k] < 0) {
        group_of[k] = long(heads.size());
        heads.push_back(k);
        centre_of_group.push_back(p.center_);
      } else {
        std::size_t& h = heads[std::size_t(group_of[k])];
        if (p.angle_ < per_type[modes[h].first][modes[h].second].params_.angle_) h = k;
      }
    }
    std::vector<char> is_head(modes.size(), 0);
    for (std::size_t h : heads) is_head[h] = 1;
    for (std::size_t h : heads) first.push_back(h);
    std::sort(first.begin(), first.end());
    verify_all(first);
    // Verified heads of a cyclic order: their centres and orders.
    std::vector<std::pair<Point, int>> cyclic;
    for (std::size_t h : heads) {
      if (!passed[h]) continue;
      Candidate& c = per_type[modes[h].first][modes[h].second];
      const int n = cyclic_order(c.params_.center_, c.params_.angle_, sorted(c.a_));
      if (n <= kVerifiedOrders) continue;  // few multiples: each is verified, as any mode
      cyclic.push_back({c.params_.center_, n});
      // The multiples are not verified: the head's patch is grown on around the whole orbit
      // instead (seeded by its images, until it stops growing), so that its support is the
      // ring's, as the multiples' patches would have made it.
      Marks marks(s_.size());
      std::vector<std::uint32_t> a, b;
      std::vector<Point> foot;
      for (int round = 0; round < n; ++round) {
        std::vector<std::uint32_t> seeds = c.a_;
        seeds.insert(seeds.end(), c.b_.begin(), c.b_.end());
        std::sort(seeds.begin(), seeds.end());
        seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
        grow(c.transform_, tight_, seeds, a, b, foot, marks);
        if (a.size() <= c.a_.size()) break;
        c.a_ = a;
        c.b_ = b;
      }
    }
    later.clear();
    std::vector<std::vector<std::size_t>> through(cyclic.size());  // mirror modes through each centre
    for (std::size_t k = 0; k < modes.size(); ++k) {
      const SymmetryType type = kTypes[modes[k].first];
      const Candidate& c = per_type[modes[k].first][modes[k].second];
      const Params& p = c.params_;
      if (type == SymmetryType::kRotation && !is_head[k]) {
        bool implied = false;
        for (const auto& [centre, n] : cyclic) {
          const double r = p.angle_ * n / 360.0;
          implied = implied || (Geom::L2(centre - p.center_) < 2 * eps_ &&
                                std::abs(r - std::round(r)) * 360.0 / n < order_tolerance(n));
        }
        if (!implied) later.push_back(k);
      } else if (type == SymmetryType::kReflection) {
        const Affine t = transform_of(p, ref_);
        long on = -1;
        for (std::size_t q = 0; q < cyclic.size() && on < 0; ++q)
          if (Geom::L2(cyclic[q].first * t - cyclic[q].first) < 4 * eps_) on = long(q);
        if (on < 0) later.push_back(k);
        else through[std::size_t(on)].push_back(k);
      }
    }
    verify_all(later);
    // Through each centre, the mirrors with the most seeds first, in batches of 1, 2, 4, … until
    // one verifies: it and the rotation imply the others.
    for (std::vector<std::size_t>& list : through)
      std::stable_sort(list.begin(), list.end(), [&](std::size_t x, std::size_t y) {
        return per_type[modes[x].first][modes[x].second].seeds_.size() >
               per_type[modes[y].first][modes[y].second].seeds_.size();
      });
    std::vector<std::size_t> next(cyclic.size(), 0);
    std::vector<char> found(cyclic.size(), 0);
    for (std::size_t batch = 1;; batch *= 2) {
      std::vector<std::size_t> round;
      for (std::size_t q = 0; q < cyclic.size(); ++q)
        for (std::size_t b = 0; b < batch && !found[q] && next[q] < through[q].size(); ++b)
          round.push_back(through[q][next[q]++]);
      if (round.empty()) break;
      std::sort(round.begin(), round.end());
      verify_all(round);
      for (std::size_t q = 0; q < cyclic.size(); ++q)
        for (std::size_t i = 0; i < next[q]; ++i) found[q] = found[q] || passed[through[q][i]];
    }
    for (std::size_t k = 0; k < per_type.size(); ++k) {
      std::vector<Candidate> kept;
      for (std::size_t m = 0; m < modes.size(); ++m)
        if (modes[m].first == k && passed[m]) kept.push_back(std::move(per_type[k][modes[m].second]));
      per_type[k] = std::move(kept);
    }
    parallel_for(per_type.size(), threads_, [&](std::size_t k) {
      const SymmetryType type = kTypes[k];
      std::vector<Candidate> found = deduplicate(std::move(per_type[k]));
      if (type == SymmetryType::kRotation) found = merge_rotations(std::move(found));
      if (type == SymmetryType::kTranslation) found = merge_translations(std::move(found));
      per_type[k] = std::move(found);
    });
    std::vector<Candidate> verified;
    for (std::vector<Candidate>& found : per_type)
      for (Candidate& c : found) verified.push_back(std::move(c));
    std::vector<Symmetry> out;
    for (const Candidate& c : drop_equivalent(std::move(verified))) out.push_back(to_symmetry(c));
    return out;
  }

 private:
  const Scene& scene_;
  const Samples& s_;
  const std::vector<Match>& matches_;
  const SymmetryOptions& o_;
  SampleIndex index_;
  int threads_ = 1;
  double size_ = 1.0, eps_ = 0.01, tight_ = 0.001;
  Point ref_;
  std::vector<std::size_t> shape_;    ///< per scene curve: its shape (a representative curve)
  std::vector<double> shape_length_;  ///< sampled arc length per shape (indexed by representative)

  /// Shapes: the subpaths of one node whose bounding boxes overlap (transitively, boxes grown by
  /// d_ε). A leaf's outline and vein are one shape; instances written as subpaths of one path
  /// lie apart and are separate shapes. Sweep over boxes sorted by x per node (near-linear).
  /// Motifs, for patch growing: the shapes joined by `outlines`, the pieces of an outline drawn
  /// across gaps (§5, §6) in whatever nodes they were written. A patch that reaches one piece
  /// tries them all; scores still count each piece as its shape (a bridge between two curves
  /// that only touch end to end does not make them one shape).
  void group_shapes(const std::vector<std::pair<std::size_t, std::size_t>>& outlines) {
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
  std::vector<long> curve_run_;                         ///< per scene curve: its sample run or −1
  std::vector<std::size_t> motif_;                      ///< per scene curve: its motif (a representative)
  std::vector<std::vector<std::size_t>> motif_curves_;  ///< per motif representative: its curves
  /// Generation marks for "visited" while growing patches, one set per task.
  struct Marks {
    explicit Marks(std::size_t n) : mark_(n, 0) {}
    std::vector<std::uint32_t> mark_;
    std::uint32_t generation_ = 0;
  };

  /// Points of one transformation space (in bandwidth units) with seam twins; mean-shift: the
  /// modes, to be verified.
  std::vector<Candidate> cluster(SymmetryType type) const {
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

  /// True when the canonical parameters of type `type` describe the inverse of `t` (rotations
  /// by −θ, translations by −v, shrinking scalings): the match then runs from j to i.
  static bool inverted(SymmetryType type, const Affine& t) {
    switch (type) {
      case SymmetryType::kReflection: return false;  // an involution
      case SymmetryType::kRotation: return rotation_angle(t) < 0;
      case SymmetryType::kTranslation: return t[4] < 0 || (t[4] == 0 && t[5] < 0);
      case SymmetryType::kScaling: return similarity_scale(t) < 1;
    }
    return false;
  }

  /// A mode whose matches all carry shapes onto other shapes that it does not carry on in turn
  /// (in the direction of the canonical map: no chain, no swap) maps one motif onto another: not
  /// reported (SymmetryOptions::pair_symmetries_, name_symmetries), so not verified either. Shapes stand in for elements here, which are not known yet: a
  /// motif drawn as several shapes gives several pairs and is verified, and the naming stage
  /// (name_symmetries) decides. A pair whose matches are fewer than a tenth of the mode's (and
  /// than min_cluster_size_) is noise, not a second pair.
  bool one_pair(const std::vector<std::size_t>& members, const std::vector<std::size_t>& owner,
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

  bool trivial(const Params& p) const {
    switch (p.type_) {
      case SymmetryType::kReflection: return false;
      case SymmetryType::kRotation: return p.angle_ < 1.0;
      case SymmetryType::kTranslation: return Geom::L2(p.vector_) < 2 * eps_;
      case SymmetryType::kScaling: return p.log_scale_ < 0.01;
    }
    return false;
  }

  /// Grow patches from the seeds under T (Mitra et al. 2006): walk along each seed's run in both
  /// directions while samples map onto samples; stop after two misses in a row. False when the
  /// deadline passed first (looked at every kDeadlineSeeds seeds: one mode of a million repeated
  /// leaves has a million seeds); the patches are then partial and the mode is dropped.
  bool grow(const Affine& t, double tolerance, const std::vector<std::uint32_t>& seeds,
            std::vector<std::uint32_t>& a, std::vector<std::uint32_t>& b, std::vector<Point>& foot,
            Marks& marks) const {
    constexpr std::size_t kDeadlineSeeds = 1024;
    a.clear();
    b.clear();
    foot.clear();
    std::vector<std::uint32_t>& mark = marks.mark_;
    const std::uint32_t generation = ++marks.generation_;
    const double tol = tolerance * std::max(1.0, similarity_scale(t));
    auto visit = [&](std::size_t i) -> bool {
      std::uint32_t hit;
      Point f;
      if (!index_.maps_onto(i, t, tol, hit, f)) return false;
      a.push_back(static_cast<std::uint32_t>(i));
      b.push_back(hit);
      foot.push_back(f);
      return true;
    };
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      if (k % kDeadlineSeeds == kDeadlineSeeds - 1 && o_.deadline_.expired()) return false;
      const std::uint32_t seed = seeds[k];
      if (mark[seed] == generation) continue;
      mark[seed] = generation;
      if (!visit(seed)) continue;
      const SampleRun& run = s_.runs_[s_.run_[seed]];
      for (int dir = -1; dir <= 1; dir += 2) {
        int misses = 0;
        for (long k = 1; k < long(run.size()); ++k) {
          const long nb = s_.neighbour(seed, dir * k);
          if (nb < 0 || mark[nb] == generation) break;
          mark[nb] = generation;
          if (visit(std::size_t(nb))) {
            misses = 0;
          } else if (++misses >= 2) {
            break;
          }
        }
      }
    }
    // The other subpaths of the motifs reached (a leaf's vein when the seeds lie on its outline,
    // the other pieces of an outline cut by gaps) are part of the same motif: try them too.
    std::vector<std::size_t> motifs;
    for (std::uint32_t i : a) motifs.push_back(motif_[curve_of(i)]);
    std::sort(motifs.begin(), motifs.end());
    motifs.erase(std::unique(motifs.begin(), motifs.end()), motifs.end());
    for (std::size_t motif : motifs)
      for (std::size_t curve : motif_curves_[motif]) {
        const SampleRun& run = s_.runs_[std::size_t(curve_run_[curve])];
        for (std::size_t i = run.begin_; i < run.end_; ++i) {
          if (mark[i] == generation) continue;
          mark[i] = generation;
          visit(i);
        }
      }
    return true;
  }

  /// Refit T of the candidate's type to the patch correspondences (sample a_k ↦ foot point on
  /// the curve through sample b_k). Point-to-plane (Chen & Medioni): the mapped samples may slide
  /// along the curves, so one Gauss–Newton step removes the error that point-to-point fits to
  /// closest points only shrink slowly (a turn along a motif's long side). A small share of the
  /// point-to-point error keeps the step defined on straight patches. T is composed with a small
  /// similarity Δ about the centroid of the mapped samples: x ↦ x + α·⊥(x − c) + β·(x − c) + δ
  /// (β only for scalings, α not for translations); reflections are then made pure again.
  Affine refit(SymmetryType type, const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
               const std::vector<Point>& foot, const Affine& current) const {
    if (a.size() < 3) return current;
    const bool turn = type != SymmetryType::kTranslation, grow = type == SymmetryType::kScaling;
    Point c(0, 0);
    double ws = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      c += s_.weight_[a[k]] * (s_.point(a[k]) * current);
      ws += s_.weight_[a[k]];
    }
    if (!(ws > 0)) return current;
    c /= ws;
    // Parameters (δx, δy, α, β); unknowns not in the family stay 0.
    Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
    Eigen::Vector4d atb = Eigen::Vector4d::Zero();
    auto row = [&](const Eigen::Vector4d& j, double r, double w) {
      ata += w * j * j.transpose();
      atb -= w * j * r;
    };
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double w = s_.weight_[a[k]];
      const Point m = s_.point(a[k]) * current, d = m - c, e = m - foot[k];
      const Point perp(-d[Geom::Y], d[Geom::X]);
      const Point n = s_.normal(b[k]);
      row({n[Geom::X], n[Geom::Y], Geom::dot(n, perp), Geom::dot(n, d)}, Geom::dot(n, e), w);
      for (int axis = 0; axis < 2; ++axis)
        row({axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, perp[axis], d[axis]}, e[axis],
            kPointToPoint * w);
    }
    for (int p = 2; p < 4; ++p)
      if ((p == 2 && !turn) || (p == 3 && !grow)) {
        ata.row(p).setZero();
        ata.col(p).setZero();
        ata(p, p) = 1.0;
        atb[p] = 0.0;
      }
    const Eigen::Vector4d x = ata.ldlt().solve(atb);
    if (!x.allFinite() || 1 + x[3] <= 0) return current;
    const Affine delta = Geom::Translate(-c) * Geom::Rotate(x[2]) * Geom::Scale(1 + x[3]) *
                         Geom::Translate(c + Point(x[0], x[1]));
    const Affine t = current * delta;
    if (type == SymmetryType::kReflection) return transform_of(params_of(type, t, ref_), ref_);  // no glide
    return t;
  }

  /// Verify a mode: grow, refit, regrow; fill patches, score and final parameters.
  bool verify(Candidate& c, Marks& marks) const {
    const SymmetryType type = c.params_.type_;
    Affine t = transform_of(c.params_, ref_);
    std::vector<std::uint32_t> a, b;
    std::vector<Point> foot;
    // One round at d_ε from the mode, then the tolerance shrinks by thirds to the tight one (a
    // refit from loose correspondences can be off by more than the tight tolerance), one refit
    // there, and the final patches grown with it: 6 growths (8 before, with a second round at
    // d_ε and at the tight tolerance; the evaluation suites give the same numbers without them).
    std::vector<double> schedule = {eps_};
    for (double tol = eps_ / 3; tol > tight_; tol /= 3) schedule.push_back(tol);
    schedule.push_back(tight_);
    for (double tol : schedule) {
      if (!grow(t, tol, c.seeds_, a, b, foot, marks) || a.size() < 3) return false;
      t = refit(type, a, b, foot, t);
    }
    if (!grow(t, tight_, c.seeds_, a, b, foot, marks)) return false;
    c.transform_ = t;
    c.params_ = params_of(type, t, ref_);
    if (trivial(c.params_)) return false;
    c.a_ = a;
    c.b_ = b;
    return score(c);
  }

  /// Score (§4.3 verification): how completely the patches cover the shapes they touch (see
  /// group_shapes), the mean of both sides' covered fractions of arc length (side b measured
  /// through the map, so a scaled copy counts its full length). Per shape, not per node:
  /// instances written as subpaths of one path still count in full, while a single stroke of a
  /// motif that happens to be symmetric does not make the motif symmetric. A shape touched on
  /// less than min_shape_share_ of its length is a crossing the image passes (a scaled copy
  /// drawn over the original), not a part of the patch: it counts on neither side.
  bool score(Candidate& c) const {
    const double scale = similarity_scale(c.transform_);
    std::map<std::size_t, double> covered_a, covered_b;  // shape -> covered arc length
    double moved = 0.0, length = 0.0;
    for (std::size_t k = 0; k < c.a_.size(); ++k) {
      const double w = s_.weight_[c.a_[k]];
      length += w;
      moved += w * Geom::L2(s_.point(c.a_[k]) * c.transform_ - s_.point(c.a_[k]));
      covered_a[shape_[curve_of(c.a_[k])]] += w;
      covered_b[shape_[curve_of(c.b_[k])]] += scale * w;
    }
    auto fraction = [&](const std::map<std::size_t, double>& covered, double& touched) {
      double hit = 0.0, total = 0.0;
      for (const auto& [shape, l] : covered) {
        if (l < o_.min_shape_share_ * shape_length_[shape]) continue;
        hit += l;
        total += shape_length_[shape];
      }
      touched = hit;
      return total > 0 ? std::min(1.0, hit / total) : 0.0;
    };
    double length_a = 0.0, length_b = 0.0;
    const double fa = fraction(covered_a, length_a), fb = fraction(covered_b, length_b);
    if (!(length_a > 0) || !(length_b > 0)) return false;
    c.length_ = length_a;
    c.score_ = 0.5 * (fa + fb);
    // A map that hardly moves its patch is the identity within tolerance (e.g. a round shape
    // turned by a few degrees): trivial.
    if (moved / length < o_.min_displacement_ * size_) return false;
    return c.length_ >= o_.min_support_length_ * size_ && c.score_ >= o_.min_score_;
  }

  std::size_t curve_of(std::uint32_t i) const { return s_.runs_[s_.run_[i]].curve_; }

  double strength(const Candidate& c) const { return c.length_ * c.score_; }

  /// Distance between two parameter sets of one type, in "tolerances" (≤ 1: same symmetry).
  double difference(const Params& p, const Params& q) const {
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

  /// difference(p, q) ≤ 1, with the square roots left out where a squared distance decides:
  /// deduplicate compares every pair of a space's candidates, and on the wreath the hypot calls
  /// of difference() were most of its serial tail. The shortcuts only answer "no" where
  /// difference() is certainly above 1 (a margin of 10⁻⁹ covers hypot's rounding), so the
  /// answers are difference()'s.
  bool same_symmetry(const Params& p, const Params& q) const {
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

  /// Keep the strongest of candidates that describe the same symmetry; merge their patches.
  std::vector<Candidate> deduplicate(std::vector<Candidate> in) const {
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

  /// Across types: a candidate whose map agrees with a stronger one's on its own patch (e.g. a
  /// rotation by 3° about a far centre that is really a translation) is the same finding.
  std::vector<Candidate> drop_equivalent(std::vector<Candidate> in) const {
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

  /// True when maps `t` and `u` send every point within `radius` of `centre` (which `t` maps to
  /// `centre_t`) further than `distance` apart: |(t − u)(x)| ≥ |(t − u)(centre)| − ‖t − u‖·radius,
  /// with the Frobenius norm of the linear parts' difference bounding its operator norm.
  static bool apart_on(const Affine& t, const Affine& u, Point centre, Point centre_t, double radius,
                       double distance) {
    const Point d = centre_t - transformed(centre, u);
    double norm2 = 0.0;
    for (int k = 0; k < 4; ++k) norm2 += (t[k] - u[k]) * (t[k] - u[k]);
    const double reach = std::sqrt(norm2) * radius + distance;
    return Geom::L2sq(d) > reach * reach;
  }

  /// Fraction of the patch samples (weighted) that rotation `t` maps onto samples.
  double coverage(const Affine& t, const std::vector<std::uint32_t>& patch) const {
    double hit = 0.0, total = 0.0;
    for (std::uint32_t i : patch) {
      std::uint32_t j;
      Point f;
      total += s_.weight_[i];
      if (index_.maps_onto(i, t, tight_, j, f)) hit += s_.weight_[i];
    }
    return total > 0 ? hit / total : 0.0;
  }

  static std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    return v;
  }

  /// The smallest n with `angle` ≈ m·360/n, gcd(m, n) = 1, whose powers (rotations by k·360/n
  /// about `centre`) all map at least half of `patch` onto the art; 0 when there is none.
  int cyclic_order(Point centre, double angle, const std::vector<std::uint32_t>& whole_patch) const {
    // Every power is tested on at most 256 of the patch's samples, evenly spread: a star of 97
    // spikes tests 96 powers and the orders near 97, each on the whole star otherwise.
    std::vector<std::uint32_t> patch;
    const std::size_t stride = std::max<std::size_t>(1, whole_patch.size() / 256);
    for (std::size_t k = 0; k < whole_patch.size(); k += stride) patch.push_back(whole_patch[k]);
    for (int n = 2; n <= o_.max_order_; ++n) {
      const int m = int(std::lround(angle * n / 360.0));
      if (m < 1 || std::gcd(m, n) != 1 || std::abs(angle - 360.0 * m / n) > order_tolerance(n)) continue;
      bool all = true;
      for (int k = 1; k < n && all; ++k) all = coverage(rotation_about(centre, 2 * kPi * k / n), patch) >= 0.5;
      if (all) return n;
    }
    return 0;
  }

  /// Angle tolerance of order n: the option, but at most a tenth of the step 360/n, so that
  /// n and n + 1 stay apart for any order (the verification of every power decides between them).
  double order_tolerance(int n) const { return std::min(o_.order_tolerance_deg_, 36.0 / n); }

  /// Rotations about one centre: the smallest angle generates the others; when some power of it
  /// closes the circle (m·360/n) and every power maps the patches onto the art, report order n.
  std::vector<Candidate> merge_rotations(std::vector<Candidate> in) const {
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
      for (const std::vector<std::uint32_t>* on : {&patch, &own}) {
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
      if (order) {
        base.order_ = order;
        base.params_.angle_ = 360.0 / order;
        base.transform_ = rotation_about(base.params_.center_, 2 * kPi / order);
      }
      out.push_back(std::move(base));
    }
    return out;
  }

  /// Translations that are multiples k·v of a shorter verified one are its powers: keep v.
  std::vector<Candidate> merge_translations(std::vector<Candidate> in) const {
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

  Symmetry to_symmetry(const Candidate& c) const {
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
};

}  // namespace

std::vector<Symmetry> detect_symmetries(const Scene& scene, const Samples& samples,
                                        const std::vector<Match>& matches,
                                        const SymmetryOptions& options, int threads,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& outlines) {
  if (samples.size() == 0 || matches.empty()) return {};
  return Detector(scene, samples, matches, options, threads, outlines).run();
}

}  // namespace vecsym
