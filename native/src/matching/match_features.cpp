// The per-sample features of matching (match_features.h).
#include "match_features.h"

#include <algorithm>
#include <cmath>

namespace vecsym {
namespace {

/// Usable sources: corners, and curve samples that are neither straight nor on a circular arc
/// spanning the whole neighbourhood (both leave the transform undetermined, §4.2).
void classify_samples(const Samples& s, const MatchOptions& o, MatchFeatures& f) {
  const double size = s.scale_.scene_size_ > 0 ? s.scale_.scene_size_ : 1.0;
  const int half = std::clamp(o.neighbourhood_ / 2, 1, 31);
  const std::size_t n = s.size();
  f.usable_.assign(n, 0);
  f.corner_.assign(n, 0);
  f.feature_.assign(n, Point(0, 0));
  std::vector<double> kappas;
  for (std::size_t i = 0; i < n; ++i) {
    const Point normal = s.normal(i);
    if (o.corners_ && (s.flags_[i] & kCornerFlag)) {
      f.corner_[i] = 1;
      f.usable_[i] = 1;
      f.feature_[i] = s.turn_[i] > 0 ? normal : -normal;
      continue;
    }
    if (s.flags_[i] & (kLineFlag | kCornerFlag)) continue;
    const double k = s.curvature_[i];
    bool arc = true;
    for (int d = -half; d <= half && arc; ++d) {
      const long nb = s.neighbour(i, d);
      if (nb < 0) continue;
      if ((s.flags_[nb] & kCornerFlag) || std::abs(s.curvature_[nb] - k) > 0.01 * std::abs(k))
        arc = false;
    }
    if (arc) continue;
    f.usable_[i] = 1;
    f.feature_[i] = k > 0 ? normal : -normal;
    kappas.push_back(std::abs(k) * size);
  }
  f.feature_angle_.resize(n);
  for (std::size_t i = 0; i < n; ++i) f.feature_angle_[i] = std::atan2(f.feature_[i][Geom::Y], f.feature_[i][Geom::X]);
  if (!kappas.empty()) {
    std::sort(kappas.begin(), kappas.end());
    f.kappa_ref_ = std::max(1e-9, kappas[std::min(kappas.size() - 1, kappas.size() * 9 / 10)]);
  }
}

void build_indices(const Samples& s, MatchFeatures& f) {
  const double size = s.scale_.scene_size_ > 0 ? s.scale_.scene_size_ : 1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!f.usable_[i]) continue;
    const auto idx = static_cast<std::uint32_t>(i);
    if (f.corner_[i]) {
      f.by_turn_.push_back({std::abs(s.turn_[i]), idx});
    } else {
      const double k = s.curvature_[i];
      f.by_curvature_.push_back({std::abs(k) * size, idx});
      f.by_slope_.push_back({std::abs(s.curvature_slope_[i]) / (k * k), idx});
    }
  }
  std::sort(f.by_curvature_.begin(), f.by_curvature_.end());
  std::sort(f.by_turn_.begin(), f.by_turn_.end());
  std::sort(f.by_slope_.begin(), f.by_slope_.end());
}

/// Corners: arc length to the previous and the next corner of the run.
void measure_edges(const Samples& s, MatchFeatures& f) {
  f.edge_.assign(s.size(), {0.0, 0.0});
  for (const SampleRun& run : s.runs_) {
    std::vector<std::size_t> corners;
    for (std::size_t i = run.begin_; i < run.end_; ++i)
      if (f.corner_[i]) corners.push_back(i);
    const std::size_t n = corners.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t c = corners[k];
      auto gap = [&](std::size_t from, std::size_t to) {  // arc length from → to, forward
        double d = s.arclen_[to] - s.arclen_[from];
        return d <= 0 ? d + run.length_ : d;
      };
      if (run.closed_) {
        f.edge_[c].first = gap(corners[(k + n - 1) % n], c);
        f.edge_[c].second = gap(c, corners[(k + 1) % n]);
      } else {
        if (k > 0) f.edge_[c].first = s.arclen_[c] - s.arclen_[corners[k - 1]];
        if (k + 1 < n) f.edge_[c].second = s.arclen_[corners[k + 1]] - s.arclen_[c];
      }
    }
  }
}

}  // namespace

MatchFeatures match_features(const Samples& samples, const MatchOptions& options) {
  MatchFeatures f;
  classify_samples(samples, options, f);
  measure_edges(samples, f);
  build_indices(samples, f);
  return f;
}

}  // namespace vecsym
