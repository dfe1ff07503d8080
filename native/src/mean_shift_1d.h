#pragma once
/// One-dimensional mean-shift with a flat kernel (paper §4.4: "we cluster only in the distance
/// dimension"). Private to the arrangement stage until it is unified with the core stage's
/// multi-dimensional mean-shift.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace vecsym {

struct Mode1d {
  double value_ = 0.0;       ///< converged mode
  std::size_t support_ = 0;  ///< values within the window around the mode
};

/// Modes of `values` under a flat kernel whose half-width may vary with position
/// (`half_width(x)` > 0). Every value seeds one climb; modes closer than half a window are
/// merged (the better supported one stays). Sorted by value; deterministic.
/// O(n log n) per iteration: the window mean comes from prefix sums over the sorted values.
inline std::vector<Mode1d> mean_shift_1d(std::vector<double> values,
                                         const std::function<double(double)>& half_width,
                                         int max_iterations = 100) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + values[i];
  auto window = [&](double x, double h, std::size_t& lo, std::size_t& hi) {
    lo = std::lower_bound(values.begin(), values.end(), x - h) - values.begin();
    hi = std::upper_bound(values.begin(), values.end(), x + h) - values.begin();
  };
  std::vector<Mode1d> climbed;
  climbed.reserve(n);
  double last_seed = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    // Equal seeds climb to the same mode: skip repeats.
    if (s > 0 && values[s] == last_seed) continue;
    last_seed = values[s];
    double x = values[s];
    std::size_t lo = 0, hi = 0;
    for (int it = 0; it < max_iterations; ++it) {
      const double h = half_width(x);
      window(x, h, lo, hi);
      if (hi <= lo) break;
      const double next = (prefix[hi] - prefix[lo]) / double(hi - lo);
      const bool done = std::abs(next - x) <= 1e-9 * std::max(1.0, std::abs(x)) + 1e-6 * h;
      x = next;
      if (done) break;
    }
    window(x, half_width(x), lo, hi);
    climbed.push_back({x, hi - lo});
  }
  std::sort(climbed.begin(), climbed.end(),
            [](const Mode1d& a, const Mode1d& b) { return a.value_ < b.value_; });
  // Merge modes within half a window, keeping the best supported representative.
  std::vector<Mode1d> modes;
  for (const Mode1d& m : climbed) {
    if (!modes.empty() && m.value_ - modes.back().value_ <= 0.5 * half_width(m.value_)) {
      if (m.support_ > modes.back().support_) modes.back() = m;
      continue;
    }
    modes.push_back(m);
  }
  return modes;
}

}  // namespace vecsym
