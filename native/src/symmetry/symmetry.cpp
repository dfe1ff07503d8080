/// Matches ─► transformation spaces ─► mean-shift ─► verified symmetries (paper §3, §4.3;
/// clustering and patch growing after Mitra et al. 2006): the phased run over all modes.
#include "symmetry_detector.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include <Eigen/Dense>

#include "mean_shift.h"
#include "parallel.h"

namespace vecsym::symmetry_detail {

std::vector<Symmetry> Detector::run() {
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
  // Figures whose order is read off the figure itself (intrinsic_groups) come first: their
  // rotations and, where one is found, their mirrors imply those modes too.
  std::vector<Candidate> intrinsic;
  {
    Marks marks(s_.size());
    intrinsic = intrinsic_groups(marks);
  }
  std::vector<std::pair<Point, int>> cyclic;  // centres of cyclic groups of high order, and orders
  std::vector<char> mirrored;                 // per centre: a mirror through it is verified
  for (const Candidate& c : intrinsic)
    if (c.params_.type_ == SymmetryType::kRotation) {
      cyclic.push_back({c.params_.center_, c.order_});
      mirrored.push_back(0);
    } else {
      mirrored.back() = 1;  // a mirror follows its rotation
    }
  const std::size_t intrinsic_centres = cyclic.size();
  // The shapes that are a figure of high order by themselves, with its centre. Every symmetry of
  // a bounded figure fixes its centroid: a mode seeded on one such shape alone that moves the
  // centre maps a piece of the figure onto another piece (the crossings of a star's strokes),
  // no symmetry of the figure, and is not verified.
  std::map<std::size_t, Point> figure_centre;  // shape -> centre
  std::vector<char> sole(cyclic.size(), 0);    // per centre: of a figure that is one shape
  std::vector<char> whole(cyclic.size(), 0);   // per centre: of a group verified on all the art
  for (std::size_t q = 0, r = 0; q < intrinsic.size(); ++q)
    if (intrinsic[q].params_.type_ == SymmetryType::kRotation) whole[r++] = intrinsic[q].seeds_.size() == s_.size();
  for (const Candidate& c : intrinsic) {
    if (c.params_.type_ != SymmetryType::kRotation) continue;
    const std::size_t shape = shape_[curve_of(c.seeds_.front())];
    bool one = true;
    for (std::uint32_t i : c.seeds_) one = one && shape_[curve_of(i)] == shape;
    if (!one) continue;
    figure_centre[shape] = c.params_.center_;
    for (std::size_t q = 0; q < intrinsic_centres; ++q)
      sole[q] = sole[q] || Geom::L2(cyclic[q].first - c.params_.center_) < 1e-9;
  }
  auto within_figure = [&](const Candidate& c) {
    if (figure_centre.empty() || c.seeds_.empty()) return false;
    const auto it = figure_centre.find(shape_[curve_of(c.seeds_.front())]);
    if (it == figure_centre.end()) return false;
    for (std::uint32_t i : c.seeds_)
      if (shape_[curve_of(i)] != it->first) return false;
    const Point centre = it->second;
    return Geom::L2(centre * transform_of(c.params_, ref_) - centre) >= 4 * eps_;
  };
  // Is rotation `p` a power of one of the cyclic groups? About the centre of a figure that is
  // one shape, every rotation is: the figure's group is the whole of its rotations, and a mode
  // between two of its powers (modes of neighbouring powers blend when the step is near the
  // angle bandwidth) is one of them or none.
  auto implied = [&](const Params& p) {
    for (std::size_t q = 0; q < cyclic.size(); ++q) {
      const auto& [centre, n] = cyclic[q];
      if (!(Geom::L2(centre - p.center_) < 2 * eps_)) continue;
      const double r = p.angle_ * n / 360.0;
      if ((q < sole.size() && sole[q]) || std::abs(r - std::round(r)) * 360.0 / n < order_tolerance(n)) return true;
    }
    return false;
  };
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
    if (implied(p) || within_figure(per_type[modes[k].first][modes[k].second])) continue;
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
  // About the centre of a group verified on all the art, a rotation θ is a symmetry of a part
  // exactly where its residual θ − m·360/n (the nearest power taken off) is one of another part,
  // and its inverse where it is: modes with one residual, up to sign, are verified one for all (the one of most seeds first), and the
  // others only where it holds. A star of straight strokes drawn as clones gives dozens of
  // modes half a step between powers, where strokes slide along strokes; they fail as one.
  std::map<std::pair<std::size_t, long>, std::vector<std::size_t>> residual;  // (centre, bucket) -> modes
  auto residual_class = [&](const Params& p) -> std::optional<std::pair<std::size_t, long>> {
    for (std::size_t q = 0; q < intrinsic_centres; ++q) {
      const auto& [centre, n] = cyclic[q];
      if (!whole[q] || !(Geom::L2(centre - p.center_) < 2 * eps_)) continue;
      const double step = 360.0 / n, r = p.angle_ - std::round(p.angle_ / step) * step;
      return std::pair{q, long(std::lround(std::abs(r) / order_tolerance(n)))};  // θ⁻¹ holds where θ does
    }
    return std::nullopt;
  };
  std::vector<std::vector<std::size_t>> through(cyclic.size());  // mirror modes through each centre
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const SymmetryType type = kTypes[modes[k].first];
    const Candidate& c = per_type[modes[k].first][modes[k].second];
    const Params& p = c.params_;
    if (within_figure(c)) continue;
    if (type == SymmetryType::kRotation && !is_head[k]) {
      if (implied(p)) continue;
      if (const auto bucket = residual_class(p)) residual[*bucket].push_back(k);
      else later.push_back(k);
    } else if (type == SymmetryType::kReflection) {
      const Affine t = transform_of(p, ref_);
      long on = -1;
      for (std::size_t q = 0; q < cyclic.size() && on < 0; ++q)
        if (Geom::L2(cyclic[q].first * t - cyclic[q].first) < 4 * eps_) on = long(q);
      if (on < 0) later.push_back(k);
      else through[std::size_t(on)].push_back(k);
    }
  }
  auto most_seeds = [&](std::size_t x, std::size_t y) {
    return per_type[modes[x].first][modes[x].second].seeds_.size() >
           per_type[modes[y].first][modes[y].second].seeds_.size();
  };
  std::vector<std::size_t> behind;  // modes whose residual's representative is verified first
  for (auto& [bucket, list] : residual) {
    std::stable_sort(list.begin(), list.end(), most_seeds);
    later.push_back(list.front());
  }
  std::sort(later.begin(), later.end());
  verify_all(later);
  for (const auto& [bucket, list] : residual)
    if (passed[list.front()]) behind.insert(behind.end(), list.begin() + 1, list.end());
  std::sort(behind.begin(), behind.end());
  verify_all(behind);
  // Through each centre, the mirrors with the most seeds first, in batches of 1, 2, 4, … until
  // one verifies: it and the rotation imply the others.
  for (std::vector<std::size_t>& list : through) std::stable_sort(list.begin(), list.end(), most_seeds);
  std::vector<std::size_t> next(cyclic.size(), 0);
  std::vector<char> found(cyclic.size(), 0);
  for (std::size_t q = 0; q < intrinsic_centres; ++q) found[q] = mirrored[q];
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
  for (Candidate& c : intrinsic)
    per_type[c.params_.type_ == SymmetryType::kRotation ? 1 : 0].push_back(std::move(c));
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

}  // namespace vecsym::symmetry_detail

namespace vecsym {
using symmetry_detail::Detector;

std::vector<Symmetry> detect_symmetries(const Scene& scene, const Samples& samples,
                                        const std::vector<Match>& matches,
                                        const SymmetryOptions& options, int threads,
                                        const std::vector<std::pair<std::size_t, std::size_t>>& outlines) {
  if (samples.size() == 0) return {};
  return Detector(scene, samples, matches, options, threads, outlines).run();
}

}  // namespace vecsym
