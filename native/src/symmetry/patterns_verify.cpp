// Lattices, pattern regions and the verification of candidate isometries on the art, for
// find_patterns (patterns.cpp). After Liu, Collins & Tsin (PAMI 2004): each candidate linear part
// that the lattice allows gets its translation part by voting on corresponding samples, and holds
// when it maps enough of the pattern onto itself.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "patterns_detail.h"
#include "points_by_x.h"

namespace vecsym::patterns_detail {

namespace {
/// Samples tested per candidate map, and reference samples voting for its translation part.
constexpr std::size_t kMaxTested = 900;
/// Every kRefineStride-th of the tested samples refines a map's translation part (Gauss-Newton on
/// two unknowns: 300 samples fix it as well as 900, at a third of the loose look-ups).
constexpr std::size_t kRefineStride = 3;
constexpr std::size_t kRefs = 48;
/// Translation parts proposed by the vote per linear part, each refined and tested.
constexpr std::size_t kProposals = 32;
/// Slack of the curvature-slope match, as a share of |κ| per sample spacing.
constexpr double kSlopeSlack = 0.1;
/// Least share of the tested subset whose images must fall inside the region.
constexpr double kMinTested = 0.2;
/// A map holds when its agreement is within this of the lattice translations' (and at least
/// PatternOptions::min_agreement_).
constexpr double kBaselineMargin = 0.08;
}  // namespace

Iso Iso::after(const Iso& o) const {
  Iso r;
  r.m00 = m00 * o.m00 + m01 * o.m10;
  r.m01 = m00 * o.m01 + m01 * o.m11;
  r.m10 = m10 * o.m00 + m11 * o.m10;
  r.m11 = m10 * o.m01 + m11 * o.m11;
  r.u = linear(o.u) + u;
  return r;
}

Iso Iso::rotation(double a) {
  Iso r;
  r.m00 = std::cos(a), r.m01 = -std::sin(a), r.m10 = std::sin(a), r.m11 = std::cos(a);
  return r;
}

Iso Iso::reflection(double a) {
  Iso r;
  r.m00 = std::cos(2 * a), r.m01 = std::sin(2 * a), r.m10 = std::sin(2 * a), r.m11 = -std::cos(2 * a);
  return r;
}

bool Iso::same_linear(const Iso& o, double eps) const {
  return std::abs(m00 - o.m00) < eps && std::abs(m01 - o.m01) < eps && std::abs(m10 - o.m10) < eps &&
         std::abs(m11 - o.m11) < eps;
}

void gauss_reduce(Point& a, Point& b) {
  if (Geom::L2sq(a) > Geom::L2sq(b)) std::swap(a, b);
  for (int guard = 0; guard < 64; ++guard) {
    const double m = std::round(Geom::dot(a, b) / Geom::L2sq(a));
    b -= m * a;
    if (Geom::L2sq(b) < Geom::L2sq(a)) {
      std::swap(a, b);
    } else {
      break;
    }
  }
}

Point Lattice::coords(Point v) const {
  if (!two_) {
    const double l2 = Geom::L2sq(t1_);
    return {Geom::dot(v, t1_) / l2, Geom::cross(t1_, v) / l2};
  }
  const double det = Geom::cross(t1_, t2_);
  return {Geom::cross(v, t2_) / det, Geom::cross(t1_, v) / det};
}

Point Lattice::reduce(Point v) const {
  const Point c = coords(v);
  if (!two_) return v - std::round(c.x()) * t1_;
  // The nearest lattice vector: the rounded coordinates and their neighbours (the basis is reduced).
  Point best = v;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) {
      const Point r = v - (std::round(c.x()) + i) * t1_ - (std::round(c.y()) + j) * t2_;
      if (Geom::L2sq(r) < Geom::L2sq(best) - 1e-12) best = r;
    }
  return best;
}

bool Lattice::contains(Point v, double tol) const { return Geom::L2(reduce(v)) <= tol; }

bool Lattice::preserved_by(const Iso& l, double rel) const {
  const double tol = rel * Geom::L2(t1_);
  if (!contains(l.linear(t1_), tol)) return false;
  return !two_ || contains(l.linear(t2_), tol);
}

double Lattice::projection_step(Point d) const {
  double best = 0;
  const int r = two_ ? 4 : 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -r; j <= r; ++j) {
      const double p = std::abs(Geom::dot(double(i) * t1_ + double(j) * t2_, d));
      if (p > 1e-3 * Geom::L2(t1_) && (best == 0 || p < best)) best = p;
    }
  return best;
}

double Lattice::length_along(Point d) const {
  double best = 0;
  const int r = two_ ? 4 : 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -r; j <= r; ++j) {
      const Point v = double(i) * t1_ + double(j) * t2_;
      const double len = Geom::L2(v);
      if (len < 1e-9 || std::abs(Geom::cross(v, d)) > 0.02 * len) continue;
      if (best == 0 || len < best) best = len;
    }
  return best;
}

Region::Region(const Samples& s, const std::vector<std::uint32_t>& members, const Lattice& lattice)
    : lattice_(lattice) {
  const double period = Geom::L2(lattice.t1_);
  if (!lattice.two_) {
    dir_ = lattice.t1_ / period;
    lo_ = 1e300, hi_ = -1e300;
    for (std::uint32_t i : members) {
      const double p = Geom::dot(s.point(i), dir_);
      lo_ = std::min(lo_, p), hi_ = std::max(hi_, p);
    }
    lo_ += 0.5 * period, hi_ -= 0.5 * period;
    return;
  }
  const double height = lattice.area() / period;
  cell_ = std::max(std::min(period, height) / 4, 1e-9);
  double x1 = -1e300, y1 = -1e300;
  x0_ = 1e300, y0_ = 1e300;
  for (std::uint32_t i : members) {
    x0_ = std::min(x0_, s.x_[i]), y0_ = std::min(y0_, s.y_[i]);
    x1 = std::max(x1, s.x_[i]), y1 = std::max(y1, s.y_[i]);
  }
  // Grid of at most ~1000 cells a side; closing and erosion radii in cells.
  cell_ = std::max(cell_, std::max(x1 - x0_, y1 - y0_) / 1000);
  const long close = std::max(1L, std::lround(period / cell_)), erode = std::max(1L, std::lround(0.5 * period / cell_));
  const long pad = close + 1;
  x0_ -= pad * cell_, y0_ -= pad * cell_;
  nx_ = long((x1 - x0_) / cell_) + pad + 1, ny_ = long((y1 - y0_) / cell_) + pad + 1;
  std::vector<std::uint8_t> occ(std::size_t(nx_ * ny_), 0);
  for (std::uint32_t i : members) {
    const long cx = long((s.x_[i] - x0_) / cell_), cy = long((s.y_[i] - y0_) / cell_);
    occ[std::size_t(cy * nx_ + cx)] = 1;
  }
  // Square max/min filters, separable: dilate by `close`, then erode by close + erode.
  auto filter = [&](std::vector<std::uint8_t> in, long r, bool dilate) {
    std::vector<std::uint8_t> tmp(in.size()), out(in.size());
    for (long y = 0; y < ny_; ++y)
      for (long x = 0; x < nx_; ++x) {
        std::uint8_t v = dilate ? 0 : 1;
        for (long k = std::max(0L, x - r); k <= std::min(nx_ - 1, x + r); ++k)
          v = dilate ? std::max(v, in[std::size_t(y * nx_ + k)]) : std::min(v, in[std::size_t(y * nx_ + k)]);
        if (!dilate && (x - r < 0 || x + r >= nx_)) v = 0;
        tmp[std::size_t(y * nx_ + x)] = v;
      }
    for (long y = 0; y < ny_; ++y)
      for (long x = 0; x < nx_; ++x) {
        std::uint8_t v = dilate ? 0 : 1;
        for (long k = std::max(0L, y - r); k <= std::min(ny_ - 1, y + r); ++k)
          v = dilate ? std::max(v, tmp[std::size_t(k * nx_ + x)]) : std::min(v, tmp[std::size_t(k * nx_ + x)]);
        if (!dilate && (y - r < 0 || y + r >= ny_)) v = 0;
        out[std::size_t(y * nx_ + x)] = v;
      }
    return out;
  };
  mask_ = filter(filter(std::move(occ), close, true), close + erode, false);
}

bool Region::inside(Point p) const {
  if (!lattice_.two_) {
    const double t = Geom::dot(p, dir_);
    return t >= lo_ && t <= hi_;
  }
  const double fx = (p.x() - x0_) / cell_, fy = (p.y() - y0_) / cell_;
  if (!(fx >= 0 && fy >= 0 && fx < double(nx_) && fy < double(ny_))) return false;
  return mask_[std::size_t(long(fy) * nx_ + long(fx))] != 0;
}

Verifier::Verifier(const Samples& s, const SampleIndex& index, std::vector<std::uint32_t> members,
                   const Lattice& lattice, const PatternOptions& options, double period_share)
    : s_(s), index_(index), members_(std::move(members)), lattice_(lattice), region_(s, members_, lattice),
      options_(options) {
  tol_ = std::min(s.scale_.length(options.tolerance_), period_share * Geom::L2(lattice.t1_));
  Point sum(0, 0);
  double w = 0;
  for (std::uint32_t i : members_) sum += s.weight_[i] * s.point(i), w += s.weight_[i];
  centroid_ = w > 0 ? sum / w : Point(0, 0);
  const std::size_t step = std::max<std::size_t>(1, members_.size() / kMaxTested);
  for (std::size_t k = 0; k < members_.size(); k += step) subset_.push_back(members_[k]);
  // References: inside the region, curved (a line gives no unique correspondence, paper §4.2), not at
  // corners; evenly spread over the eligible ones.
  std::vector<std::uint32_t> eligible;
  for (std::uint32_t i : members_)
    if (!(s.flags_[i] & (kLineFlag | kCornerFlag)) && region_.inside(s.point(i))) eligible.push_back(i);
  const std::size_t rstep = std::max<std::size_t>(1, eligible.size() / kRefs);
  for (std::size_t k = rstep / 2; k < eligible.size() && refs_.size() < kRefs; k += rstep) refs_.push_back(eligible[k]);
  // The lattice's own translations set the bar: on dense ornament a wrong map still lands most
  // samples near some curve, while a true one does about as well as the translations do.
  threshold_ = options.min_agreement_;
  double baseline = 1;
  for (const Point& t : lattice.two_ ? std::vector<Point>{lattice.t1_, lattice.t2_} : std::vector<Point>{lattice.t1_}) {
    Iso map;
    map.u = t;
    double tested = 0;
    baseline = std::min(baseline, agreement(map, tol_, tested));
  }
  threshold_ = std::max(options.min_agreement_, baseline - kBaselineMargin);
}

double Verifier::agreement(const Iso& map, double tol, double& tested) const {
  const Affine t = map.affine();
  double all = 0, in = 0, hit = 0;
  for (std::uint32_t i : subset_) {
    all += s_.weight_[i];
    if (!region_.inside(map.apply(s_.point(i)))) continue;
    in += s_.weight_[i];
    std::uint32_t j;
    Point foot;
    if (index_.maps_onto(i, t, tol, j, foot)) hit += s_.weight_[i];
  }
  tested = all > 0 ? in / all : 0;
  return in > 0 ? hit / in : 0;
}

void Verifier::set_centres(std::vector<Point> centres, bool decisive) {
  sort_by_x(centres);
  centres_ = std::move(centres);
  decisive_ = decisive && centres_.size() >= 3;
}

double Verifier::centre_agreement(const Iso& map) const {
  std::size_t inside = 0, hit = 0;
  for (Point c : centres_) {
    const Point q = map.apply(c);
    if (!region_.inside(q)) continue;
    ++inside;
    hit += point_near(centres_, q, tol_);
  }
  return inside ? double(hit) / double(inside) : -1.0;
}

bool Verifier::holds(const Iso& map) const {
  if (decisive_) {
    const double a = centre_agreement(map);
    return a >= threshold_ && a * double(centres_.size()) >= 3;
  }
  double tested = 0;
  const double a = agreement(map, tol_, tested);
  return tested >= kMinTested && a >= threshold_;
}

Iso Verifier::centred(Iso map) const {
  // The lattice vector t nearest to c − (L·c + u) moves the centroid c least.
  const Point shift = centroid_ - map.apply(centroid_);
  map.u += shift - lattice_.reduce(shift);
  return map;
}

Iso Verifier::refine(Iso map) const {
  const double loose = 2 * s_.spacing_ + tol_;
  for (int iteration = 0; iteration < 4; ++iteration) {
    const Affine t = map.affine();
    // Point-to-curve Gauss-Newton on the translation: Σ w n nᵀ δ = Σ w n (n·r).
    double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0;
    for (std::size_t k = 0; k < subset_.size(); k += kRefineStride) {
      const std::uint32_t i = subset_[k];
      const Point q = map.apply(s_.point(i));
      if (!region_.inside(q)) continue;
      std::uint32_t j;
      Point foot;
      if (!index_.maps_onto(i, t, loose, j, foot)) continue;
      const Point n = s_.normal(j), r = foot - q;
      const double w = s_.weight_[i], nr = Geom::dot(n, r);
      a00 += w * n.x() * n.x(), a01 += w * n.x() * n.y(), a11 += w * n.y() * n.y();
      b0 += w * n.x() * nr, b1 += w * n.y() * nr;
    }
    const double det = a00 * a11 - a01 * a01;
    if (!(det > 1e-12 * (a00 + a11) * (a00 + a11))) break;
    const Point delta((a11 * b0 - a01 * b1) / det, (a00 * b1 - a01 * b0) / det);
    map.u += delta;
    if (Geom::L2(delta) < 1e-3 * tol_) break;
  }
  return map;
}

std::vector<Iso> Verifier::find(const Iso& linear, int cap, bool verify) const {
  std::vector<Iso> out;
  std::vector<std::pair<double, Iso>> proposals;  // (−agreement, map)
  auto propose = [&](Point u) {
    Iso map = linear;
    map.u = u;
    map = centred(refine(centred(map)));
    double tested = 0;
    const double a = agreement(map, tol_, tested);
    proposals.push_back({tested >= kMinTested ? -a : 0.0, map});
  };
  auto rank = [&]() {
    std::stable_sort(proposals.begin(), proposals.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < proposals.size() && int(out.size()) < cap; ++k) {
      const Iso& map = proposals[k].second;
      if (!verify || holds(map)) out.push_back(map);
    }
  };
  // From the element centres, where the curves cannot vote (straight strokes) or the centres
  // decide (dots): the one nearest the pattern's centroid onto each, modulo the lattice, one
  // proposal per distinct translation part. Elsewhere the votes of the curves propose: a motif
  // nearly symmetric in itself has centres that propose maps the art only nearly has.
  if (!centres_.empty() && (refs_.size() < 3 || decisive_)) {
    const Point anchor = *std::min_element(centres_.begin(), centres_.end(), [&](Point a, Point b) {
      return Geom::L2sq(a - centroid_) < Geom::L2sq(b - centroid_);
    });
    const Point image = linear.linear(anchor);
    std::vector<Point> parts;
    for (Point q : centres_) {
      const Point u = lattice_.reduce(q - image);
      bool seen = false;
      for (Point v : parts) seen = seen || lattice_.contains(u - v, tol_);
      if (!seen && parts.size() < kProposals) parts.push_back(u);
    }
    for (Point u : parts) propose(u);
  }
  if (refs_.size() < 3) {
    rank();
    return out;
  }
  // Votes for u = q − L·p over pairs (reference p, sample q) of like curvature and normal line,
  // binned in lattice coordinates modulo the lattice (one bin ≈ one sample spacing).
  const double period = Geom::L2(lattice_.t1_);
  const long b1 = std::clamp(long(std::ceil(period / s_.spacing_)), 4L, 400L);
  const long b2 = lattice_.two_
                      ? std::clamp(long(std::ceil(lattice_.area() / period / s_.spacing_)), 4L, 400L)
                      : 0L;
  const double across_bin = s_.spacing_ / period;  // frieze: coordinate across, in units of |t1|
  std::map<std::pair<long, long>, std::uint64_t> votes;  // bin → references (bit set)
  std::map<std::pair<long, long>, std::vector<std::pair<std::size_t, Point>>> members;
  constexpr double kCos = 0.94;  // ≈ 20°
  for (std::size_t r = 0; r < refs_.size(); ++r) {
    const std::uint32_t p = refs_[r];
    const double kp = std::abs(s_.curvature_[p]), sp = std::abs(s_.curvature_slope_[p]);
    const Point np = linear.linear(s_.normal(p)), lp = linear.linear(s_.point(p));
    for (std::uint32_t q : members_) {
      if (s_.flags_[q] & kLineFlag) continue;
      if (std::abs(std::abs(s_.curvature_[q]) - kp) > 0.15 * kp) continue;
      // |dκ/ds| is kept by every isometry and by reversing the curve (the paper §4.3 scaling index
      // uses it too); the slack covers a sample half a spacing off along the curve.
      if (std::abs(std::abs(s_.curvature_slope_[q]) - sp) > 0.3 * sp + kSlopeSlack * kp / s_.spacing_) continue;
      if (std::abs(Geom::dot(np, s_.normal(q))) < kCos) continue;
      const Point u = lattice_.reduce(s_.point(q) - lp);
      const Point c = lattice_.coords(u);
      std::pair<long, long> bin;
      if (lattice_.two_) {
        bin = {((long(std::floor(c.x() * double(b1))) % b1) + b1) % b1, ((long(std::floor(c.y() * double(b2))) % b2) + b2) % b2};
      } else {
        bin = {((long(std::floor(c.x() * double(b1))) % b1) + b1) % b1, long(std::floor(c.y() / across_bin))};
      }
      votes[bin] |= std::uint64_t(1) << r;
      members[bin].push_back({r, u});
    }
  }
  // Score each bin by the references voting in it or its eight neighbours (wrapping).
  auto wrap = [&](std::pair<long, long> b) {
    b.first = (b.first % b1 + b1) % b1;
    if (lattice_.two_) b.second = (b.second % b2 + b2) % b2;
    return b;
  };
  std::vector<std::pair<int, std::pair<long, long>>> scored;
  for (const auto& [bin, bits] : votes) {
    std::uint64_t all = 0;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = votes.find(wrap({bin.first + dx, bin.second + dy}));
        if (it != votes.end()) all |= it->second;
      }
    scored.push_back({-__builtin_popcountll(all), bin});
  }
  std::sort(scored.begin(), scored.end());
  const int need = std::max(3, int(refs_.size()) / 2);
  // Proposals: the best-voted bins apart from each other, each the mean of its neighbourhood's
  // votes (one per reference), refined, and ranked by agreement: on dense ornament nearly every
  // bin gets most votes, so the vote only proposes and the art decides.
  std::vector<std::pair<long, long>> taken;
  const std::size_t from_centres = proposals.size();
  for (const auto& [neg, bin] : scored) {
    if (-neg < need || proposals.size() >= from_centres + kProposals) break;
    bool near = false;
    for (const auto& t : taken) {
      const long dx = std::min((bin.first - t.first + b1) % b1, (t.first - bin.first + b1) % b1);
      const long dy = lattice_.two_ ? std::min((bin.second - t.second + b2) % b2, (t.second - bin.second + b2) % b2)
                                    : std::abs(bin.second - t.second);
      near = near || (dx <= 2 && dy <= 2);
    }
    if (near) continue;
    taken.push_back(bin);
    const Point anchor = members.at(bin).front().second;
    std::vector<bool> seen(refs_.size(), false);
    Point sum(0, 0);
    int n = 0;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        auto it = members.find(wrap({bin.first + dx, bin.second + dy}));
        if (it == members.end()) continue;
        for (const auto& [r, u] : it->second) {
          if (seen[r]) continue;
          seen[r] = true;
          sum += anchor + lattice_.reduce(u - anchor);
          ++n;
        }
      }
    propose(sum / double(n));
  }
  rank();
  return out;
}

}  // namespace vecsym::patterns_detail
