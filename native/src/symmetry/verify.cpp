/// Verification of a mode on the art (paper §4.3 after Mitra et al. 2006): patches grown from
/// the seeds, refits, the score; and the cyclic order of a rotation.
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
namespace {
/// Each growth of a verification uses this fraction of the tolerance of the one before.
constexpr double kShrink = 5.0;
/// A patch grown with a refitted map whose score is below this share of the one needed stops the
/// verification (the tighter growths after it only shrink patches).
constexpr double kEarlyScoreShare = 0.8;
}  // namespace

bool Detector::grow(const Affine& t, double tolerance, const std::vector<std::uint32_t>& seeds,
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

Affine Detector::refit(SymmetryType type, const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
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

bool Detector::verify(Candidate& c, Marks& marks, double start) const {
  const SymmetryType type = c.params_.type_;
  Affine t = transform_of(c.params_, ref_);
  std::vector<std::uint32_t> a, b;
  std::vector<Point> foot;
  // One round at d_ε from the mode, then the tolerance shrinks by fifths to the tight one (a
  // refit from loose correspondences can be off by more than the tight tolerance), one refit
  // there, and the final patches grown with it: 5 growths (8, then 6 by thirds, before; the
  // evaluation suites give the same numbers). A mode whose patch, once refitted, covers too
  // little of its shapes to reach the score stops there: tighter growths only shrink it.
  const double first = start > 0 ? std::clamp(start, tight_, eps_) : eps_;
  std::vector<double> schedule = {first};
  for (double tol = first / kShrink; tol > tight_; tol /= kShrink) schedule.push_back(tol);
  if (first > tight_) schedule.push_back(tight_);
  if (start > 0 && start <= tight_) schedule.clear();  // exact already: the final growth alone
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    if (!grow(t, schedule[k], c.seeds_, a, b, foot, marks) || a.size() < 3) return false;
    if (k == 1) {  // grown with a refitted map
      Candidate trial = c;
      trial.a_ = a;
      trial.b_ = b;
      trial.transform_ = t;
      if (!could_score(trial)) return false;
    }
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

bool Detector::could_score(Candidate& c) const {
  c.score_ = 0.0;
  score(c);
  return c.score_ >= kEarlyScoreShare * o_.min_score_;
}

bool Detector::score(Candidate& c) const {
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
  // turned by a few degrees): trivial. Not so for a figure's own rotation of high order, which
  // moves its samples little by nature and whose corners have told it from a round figure.
  if (!c.intrinsic_ && moved / length < o_.min_displacement_ * size_) return false;
  return c.length_ >= o_.min_support_length_ * size_ && c.score_ >= o_.min_score_;
}

double Detector::coverage(const Affine& t, const std::vector<std::uint32_t>& patch) const {
  double hit = 0.0, total = 0.0;
  for (std::uint32_t i : patch) {
    std::uint32_t j;
    Point f;
    total += s_.weight_[i];
    if (index_.maps_onto(i, t, tight_, j, f)) hit += s_.weight_[i];
  }
  return total > 0 ? hit / total : 0.0;
}

std::vector<std::uint32_t> Detector::sorted(std::vector<std::uint32_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

int Detector::cyclic_order(Point centre, double angle, const std::vector<std::uint32_t>& whole_patch) const {
  // Every power is tested on at most 256 of the patch's samples, evenly spread: a star of 97
  // spikes tests 96 powers and the orders near 97, each on the whole star otherwise.
  const std::vector<std::uint32_t> patch = evenly(whole_patch, 256);
  // The orders whose m·360/n lies within tolerance, nearest first: next to a high order the
  // fractions crowd (5° is 1·360/72, and 1·360/65 is within 36/65° of it), and the powers of a
  // wrong neighbour can still cover a figure close to round.
  std::vector<std::pair<double, int>> orders;  // (|angle − m·360/n|, n)
  for (int n = 2; n <= o_.max_order_; ++n) {
    const int m = int(std::lround(angle * n / 360.0));
    const double error = std::abs(angle - 360.0 * m / n);
    if (m >= 1 && std::gcd(m, n) == 1 && error <= order_tolerance(n)) orders.push_back({error, n});
  }
  std::stable_sort(orders.begin(), orders.end());
  for (const auto& [error, n] : orders) {
    bool all = true;
    for (int k = 1; k < n && all; ++k) all = coverage(rotation_about(centre, 2 * kPi * k / n), patch) >= 0.5;
    if (all) return n;
  }
  return 0;
}

}  // namespace vecsym::symmetry_detail
