// Runs that repeat an earlier run under a rotation and a translation (run_copies.h).
#include "run_copies.h"

#include <cmath>
#include <map>

#include "transform_fit.h"

namespace vecsym {
namespace {

/// The points of run r, in order.
std::vector<Point> run_points(const Samples& s, const SampleRun& r) {
  std::vector<Point> out;
  out.reserve(r.size());
  for (std::size_t i = r.begin_; i < r.end_; ++i) out.push_back(s.point(i));
  return out;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

bool near(Point a, Point b, double tol) { return Geom::L2(a - b) <= tol; }

/// Whether run `b` is run `a` carried by `t`: every field of every sample the same numbers moved.
bool repeats(const Samples& s, const SampleRun& a, const SampleRun& b, const Affine& t, double tolerance) {
  const double size = s.scale_.scene_size_ > 0 ? s.scale_.scene_size_ : 1.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::size_t i = a.begin_ + k, j = b.begin_ + k;
    if (s.flags_[i] != s.flags_[j]) return false;
    if (!near(transformed(s.point(i), t), s.point(j), tolerance)) return false;
    if (!near(transformed_direction(s.normal(i), t), s.normal(j), kCopyNormal)) return false;
    if (!near(transformed_direction(Point(s.in_x_[i], s.in_y_[i]), t), Point(s.in_x_[j], s.in_y_[j]), kCopyNormal) ||
        !near(transformed_direction(Point(s.out_x_[i], s.out_y_[i]), t), Point(s.out_x_[j], s.out_y_[j]), kCopyNormal))
      return false;
    if (!near(s.curvature_[i], s.curvature_[j], kCopyCurvature * (std::abs(s.curvature_[i]) + 1 / size))) return false;
    if (!near(s.curvature_slope_[i], s.curvature_slope_[j],
              kCopyCurvature * (std::abs(s.curvature_slope_[i]) + 1 / (size * size))))
      return false;
    if (!near(s.turn_[i], s.turn_[j], kCopyTurn)) return false;
    if (!near(s.weight_[i], s.weight_[j], tolerance) || !near(s.arclen_[i], s.arclen_[j], tolerance)) return false;
  }
  return true;
}

}  // namespace

bool RunCopies::any() const {
  for (long o : original_)
    if (o >= 0) return true;
  return false;
}

long RunCopies::twin(const Samples& s, std::size_t i) const {
  const std::size_t r = s.run_[i];
  if (r >= original_.size() || original_[r] < 0) return -1;
  return long(s.runs_[std::size_t(original_[r])].begin_ + (i - s.runs_[r].begin_));
}

RunCopies find_run_copies(const Samples& s, double tolerance) {
  RunCopies out;
  const std::size_t n = s.runs_.size();
  out.original_.assign(n, -1);
  out.placement_.assign(n, Affine::identity());
  out.copied_.assign(n, 0);
  // Originals by sample count and closure, then by length (equal lengths in drawing order).
  std::map<std::pair<std::size_t, bool>, std::multimap<double, std::size_t>> originals;
  for (std::size_t r = 0; r < n; ++r) {
    const SampleRun& run = s.runs_[r];
    std::multimap<double, std::size_t>& same = originals[{run.size(), run.closed_}];
    if (run.size() >= 2) {
      int tries = 0;
      const std::vector<Point> to = run_points(s, run);
      for (auto it = same.lower_bound(run.length_ - tolerance);
           it != same.end() && it->first <= run.length_ + tolerance && tries < kCopyTries; ++it, ++tries) {
        const SampleRun& a = s.runs_[it->second];
        const TransformFit fit = fit_similarity(run_points(s, a), to, false, false);
        if (!fit.ok_ || fit.max_error_ > tolerance || !repeats(s, a, run, fit.transform_, tolerance)) continue;
        out.original_[r] = long(it->second);
        out.placement_[r] = fit.transform_;
        out.copied_[it->second] = 1;
        break;
      }
    }
    if (out.original_[r] < 0) same.emplace(run.length_, r);
  }
  return out;
}

}  // namespace vecsym
