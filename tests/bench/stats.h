#pragma once
/// Summary statistics of repeated timings, and the log-log slope of time against size.
#include <optional>
#include <vector>

namespace vecsym::bench {

struct Summary {
  int count_ = 0;
  double median_ = 0.0, min_ = 0.0, max_ = 0.0;
};

/// Median (mean of the middle two for an even count), min and max; count 0 for no values.
Summary summarize(std::vector<double> values);

/// The p-th percentile (0 < p <= 100) by nearest rank: the smallest value with at least p% of the
/// values at or below it; 0 for no values.
double percentile(std::vector<double> values, double p);

struct LogLogFit {
  double slope_ = 0.0;
  double x_min_ = 0.0, x_max_ = 0.0;  ///< range of the points used
  int points_ = 0;
};

/// Least-squares slope of log(y) against log(x) over the points with lo <= x <= hi and x, y > 0;
/// empty when fewer than two distinct x remain.
std::optional<LogLogFit> log_log_slope(const std::vector<double>& x, const std::vector<double>& y, double lo,
                                    double hi);

}  // namespace vecsym::bench
