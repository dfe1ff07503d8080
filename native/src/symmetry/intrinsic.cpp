/// Rotation groups of high order read off the figure itself (past paper §4.3, where a figure of
/// order n gives about n/2 rotation modes about its centre and n mirror modes through it, each
/// verified on the whole figure, and where a polygon of many sides, whose corners turn by a few
/// degrees, gives no modes at all): the order is found by trying the rotations by 360/n about the
/// figure's centroid, largest n first, then verified once.
#include "symmetry_detector.h"
#include "points_by_x.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace vecsym::symmetry_detail {
namespace {

/// Samples a candidate order or axis is tried on before it is verified on the whole figure.
constexpr std::size_t kProbes = 64;
/// Smallest order looked for: half turns are left to the modes (a half turn about a figure's
/// centroid is common and cheap to verify there).
constexpr int kMinOrder = 3;
/// Fewest samples of a figure tried.
constexpr std::size_t kMinFigureSamples = 4 * kVerifiedOrders;
/// A figure whose inertia is less isotropic than this (smallest over largest principal moment)
/// has no rotation of order 3 or more: every such figure has an isotropic inertia tensor. The
/// margin is for the sampling.
constexpr double kMinIsotropy = 0.9;

/// Share of the probes that may miss: where many strokes cross (the middle of a star {N/k} with
/// k near N/2), the nearest samples to a mapped probe lie on other strokes.
constexpr double kProbeMisses = 0.1;
/// A path node where the tangent turns by more than this (radians) is a corner of the figure. A
/// polygon of 120 sides turns by 3° at each; the nodes of a circle drawn as Bézier arcs turn by 0.
constexpr double kNodeCornerTurn = 0.1 * kPi / 180.0;

/// Corners are path nodes, exact where samples are not: they are held to this share of the
/// probes' tolerance. Only the centroid's error moves them, and a small turn moves that little.
constexpr double kCornerShare = 0.25;

/// A rotation that held on the probes at the tight tolerance starts its verification at this
/// many times it (two growths and refits instead of five from d_ε).
constexpr double kStartShare = 3.0;

/// Every `stride`-th sample of `figure`, at most kProbes of them.
std::vector<std::uint32_t> probes_of(const std::vector<std::uint32_t>& figure) {
  std::vector<std::uint32_t> out;
  const std::size_t stride = std::max<std::size_t>(1, figure.size() / kProbes);
  for (std::size_t k = 0; k < figure.size() && out.size() < kProbes; k += stride) out.push_back(figure[k]);
  return out;
}

}  // namespace

bool Detector::maps_all(const Affine& t, const std::vector<std::uint32_t>& probes, double tolerance) const {
  std::uint32_t hit;
  Point foot;
  const std::size_t allowed = std::size_t(kProbeMisses * double(probes.size()));
  std::size_t misses = 0;
  for (std::uint32_t i : probes)
    if (!index_.maps_onto(i, t, tolerance, hit, foot) && ++misses > allowed) return false;
  return true;
}

namespace {

/// The nodes of `curves` where the tangent turns (kNodeCornerTurn), sorted by x.
std::vector<Point> node_corners(const Scene& scene, const std::vector<std::size_t>& curves) {
  std::vector<Point> out;
  for (std::size_t c : curves) {
    const Geom::Path& path = scene.curves_[c].path_;
    const std::size_t n = path.size_default();
    for (std::size_t k = 0; k < n; ++k) {
      if (k == 0 && !scene.curves_[c].closed_) {  // the ends of a stroke are corners too
        out.push_back(path.initialPoint());
        out.push_back(path.finalPoint());
        continue;
      }
      const Geom::Curve& before = path[k == 0 ? n - 1 : k - 1];
      const Geom::Curve& after = path[k];
      if (before.isDegenerate() || after.isDegenerate()) continue;
      const Point in = before.unitTangentAt(1), out_t = after.unitTangentAt(0);
      const double turn = std::atan2(Geom::cross(in, out_t), Geom::dot(in, out_t));
      if (std::abs(turn) > kNodeCornerTurn) out.push_back(after.initialPoint());
    }
  }
  sort_by_x(out);
  return out;
}

/// Does `t` map every corner (sorted by x) within `tolerance` of a corner?
bool corners_map(const Affine& t, const std::vector<Point>& corners, double tolerance) {
  for (Point p : corners)
    if (!point_near(corners, p * t, tolerance)) return false;
  return true;
}

}  // namespace

std::vector<Candidate> Detector::intrinsic_groups(Marks& marks) const {
  // Figures: each closed shape, and the whole art when it has more than one shape (a star drawn
  // as separate edges, a rosette of clones).
  std::map<std::size_t, std::vector<std::uint32_t>> by_shape;
  std::map<std::size_t, std::vector<std::size_t>> curves_of;
  std::map<std::size_t, bool> closed;
  std::vector<std::uint32_t> all;
  std::vector<std::size_t> all_curves;
  for (const SampleRun& run : s_.runs_) {
    const std::size_t shape = shape_[run.curve_];
    curves_of[shape].push_back(run.curve_);
    all_curves.push_back(run.curve_);
    std::vector<std::uint32_t>& samples = by_shape[shape];
    for (std::size_t i = run.begin_; i < run.end_; ++i) {
      samples.push_back(std::uint32_t(i));
      all.push_back(std::uint32_t(i));
    }
    const auto [it, fresh] = closed.insert({shape, run.closed_});
    if (!fresh) it->second = it->second && run.closed_;
  }
  std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::size_t>>> figures;
  for (auto& [shape, samples] : by_shape)
    if (closed[shape] && samples.size() >= kMinFigureSamples)
      figures.push_back({std::move(samples), std::move(curves_of[shape])});
  if (by_shape.size() > 1 && all.size() >= kMinFigureSamples) figures.push_back({std::move(all), all_curves});

  std::vector<Candidate> out;
  for (const auto& [figure, curves] : figures) {
    if (o_.deadline_.expired()) break;
    // Centroid and inertia, by arc length.
    double w = 0.0;
    Point c(0, 0);
    for (std::uint32_t i : figure) {
      w += s_.weight_[i];
      c += s_.weight_[i] * s_.point(i);
    }
    if (!(w > 0)) continue;
    c /= w;
    double xx = 0.0, xy = 0.0, yy = 0.0;
    for (std::uint32_t i : figure) {
      const Point d = s_.point(i) - c;
      xx += s_.weight_[i] * d[Geom::X] * d[Geom::X];
      xy += s_.weight_[i] * d[Geom::X] * d[Geom::Y];
      yy += s_.weight_[i] * d[Geom::Y] * d[Geom::Y];
    }
    const double mean = 0.5 * (xx + yy), spread = std::hypot(0.5 * (xx - yy), xy);
    if (!(mean > 0) || (mean - spread) < kMinIsotropy * (mean + spread)) continue;
    const std::vector<std::uint32_t> probes = probes_of(figure);
    // Corners decide where the samples cannot: a polygon of many sides lies within the
    // tolerance of its circumcircle, but its corners map onto corners only under its rotations.
    const std::vector<Point> corners = node_corners(scene_, curves);
    auto holds = [&](const Affine& t, double tolerance) {
      return maps_all(t, probes, tolerance) && corners_map(t, corners, kCornerShare * tolerance);
    };
    // The largest order whose rotation holds on the probes within the verification tolerance (a
    // small turn moves the samples little, and the centroid's error less). One that holds at
    // max_order_ is a round figure (a circle), whose continuous symmetry is no finding.
    // Candidates from the largest order down; orders next to the true one can hold on the
    // probes (at N = 120 the turns by 3° and 2.975° differ by less than the tolerance), so the
    // first few that hold are verified until one does.
    constexpr int kAttempts = 4;
    Candidate rotation;
    int attempts = 0;
    for (int n = o_.max_order_; n >= kMinOrder && attempts < kAttempts && rotation.order_ == 0; --n) {
      if (!holds(rotation_about(c, 2 * kPi / n), tight_)) continue;
      if (n == o_.max_order_) break;  // round
      ++attempts;
      Candidate trial;
      trial.params_.type_ = SymmetryType::kRotation;
      trial.params_.center_ = c;
      trial.params_.angle_ = 360.0 / n;
      trial.seeds_ = figure;
      trial.intrinsic_ = true;
      // It held on the probes at the tight tolerance: verified as it is, and else refitted from
      // near it (the centroid of a sampled figure is off by a little).
      const Candidate exact = trial;
      if (!verify(trial, marks, tight_) && !verify(trial = exact, marks, kStartShare * tight_)) continue;
      // The order from the turn that held on the corners, not from the refitted one: on a
      // polygon close to round, the refit slides along the sides. Its powers are tried on the
      // probes of the patch: exact turns of a figure that held on its corners.
      const int order = cyclic_order(trial.params_.center_, 360.0 / n, probes_of(sorted(trial.a_)));
      if (order < kMinOrder) continue;
      trial.order_ = order;
      trial.params_.angle_ = 360.0 / order;
      trial.transform_ = rotation_about(trial.params_.center_, 2 * kPi / order);
      rotation = std::move(trial);
    }
    if (rotation.order_ == 0) continue;
    // A mirror through the centre crosses the figure at right angles, where the distance to the
    // centre is extreme: tried through the farthest and the nearest corner (path nodes, exact),
    // then through the farthest and the nearest sample, on the probes (a sample lies up to half
    // a spacing off the crossing: within d_ε; verification refits the axis).
    const Point centre = rotation.params_.center_;
    std::vector<Point> through;
    auto extremes = [&](const auto& points, auto at) {
      if (points.empty()) return;
      Point far = at(points.front()), near = far;
      for (const auto& p : points) {
        const double r = Geom::L2sq(at(p) - centre);
        if (r > Geom::L2sq(far - centre)) far = at(p);
        if (r < Geom::L2sq(near - centre)) near = at(p);
      }
      through.push_back(far);
      through.push_back(near);
    };
    extremes(corners, [](Point p) { return p; });
    extremes(figure, [&](std::uint32_t i) { return s_.point(i); });
    out.push_back(std::move(rotation));
    for (Point on : through) {
      const Point d = on - centre;
      if (!(Geom::L2(d) > eps_)) continue;
      Candidate mirror;
      mirror.params_.type_ = SymmetryType::kReflection;
      double angle = std::atan2(d[Geom::Y], d[Geom::X]) * kDeg;
      angle = std::fmod(angle + 360.0, 180.0);
      const double a = angle / kDeg;
      const Point nu(-std::sin(a), std::cos(a));
      mirror.params_.angle_ = angle;
      mirror.params_.offset_ = Geom::dot(centre, nu) - Geom::dot(ref_, nu);
      const Affine t = transform_of(mirror.params_, ref_);
      mirror.seeds_ = figure;
      const Candidate axis = mirror;
      if (holds(t, tight_) && verify(mirror, marks, tight_)) {
        out.push_back(std::move(mirror));
        break;
      }
      mirror = axis;
      const double start = holds(t, kStartShare * tight_) ? kStartShare * tight_ : eps_;
      if (start == eps_ && !holds(t, eps_)) continue;
      if (!verify(mirror, marks, start)) continue;
      out.push_back(std::move(mirror));
      break;
    }
  }
  return out;
}

}  // namespace vecsym::symmetry_detail
