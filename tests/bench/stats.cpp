// summarize() and log_log_slope().
#include "stats.h"

#include <algorithm>
#include <cmath>

namespace vecsym::bench {

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.count_ = static_cast<int>(n);
  s.min_ = values.front();
  s.max_ = values.back();
  s.median_ = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const std::size_t i = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  return values[i];
}

std::optional<LogLogFit> log_log_slope(const std::vector<double>& x, const std::vector<double>& y, double lo,
                                    double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  LogLogFit fit;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (x[i] < lo || x[i] > hi || !(x[i] > 0) || !(y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    fit.x_min_ = n ? std::min(fit.x_min_, x[i]) : x[i];
    fit.x_max_ = n ? std::max(fit.x_max_, x[i]) : x[i];
    ++n;
  }
  const double denom = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(denom) > 1e-12)) return std::nullopt;
  fit.slope_ = (n * sxy - sx * sy) / denom;
  fit.points_ = n;
  return fit;
}

}  // namespace vecsym::bench
