/// Mean-shift clustering (native/src/symmetry/mean_shift.h): modes, members, merging, determinism.
#include <catch2/catch.hpp>

#include <random>

#include "mean_shift.h"  // private header of the library, tested directly

using namespace vecsym;

namespace {
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
}
}  // namespace

TEST_CASE("1-D clusters of distances are found with their members", "[mean_shift]") {
  std::mt19937_64 rng(3);
  std::vector<double> pts;
  for (int k = 0; k < 50; ++k) pts.push_back(10 + uniform(rng, -0.3, 0.3));
  for (int k = 0; k < 30; ++k) pts.push_back(25 + uniform(rng, -0.3, 0.3));
  pts.push_back(60);  // an outlier
  MeanShiftOptions o;
  o.bandwidth_ = {1.0};
  o.min_weight_ = 2;
  const auto modes = mean_shift(pts, 1, {}, o);
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].center_[0] == Approx(10).margin(0.1));
  CHECK(modes[0].members_.size() == 50);
  CHECK(modes[1].center_[0] == Approx(25).margin(0.1));
  CHECK(modes[1].members_.size() == 30);
}

TEST_CASE("per-dimension bandwidths and weights", "[mean_shift]") {
  // Two clusters 3 apart in x (bandwidth 1) but only 0.3 apart in y (bandwidth 0.01).
  std::vector<double> pts, w;
  for (int k = 0; k < 20; ++k) {
    pts.insert(pts.end(), {0.0 + 0.01 * k, 0.0});
    w.push_back(1.0);
    pts.insert(pts.end(), {3.0, 0.3 + 0.0001 * k});
    w.push_back(3.0);
  }
  MeanShiftOptions o;
  o.bandwidth_ = {1.0, 0.01};
  const auto modes = mean_shift(pts, 2, w, o);
  REQUIRE(modes.size() == 2);
  CHECK(modes[0].weight_ == Approx(60));  // the heavier cluster first
  CHECK(modes[0].center_[0] == Approx(3.0));
  CHECK(modes[1].center_[0] == Approx(0.095).margin(1e-6));
}

TEST_CASE("mean-shift agrees with a brute-force window mean and is deterministic", "[mean_shift]") {
  std::mt19937_64 rng(9);
  std::vector<double> pts;
  for (int k = 0; k < 400; ++k) {
    const double cx = (k % 4) * 5.0, cy = (k % 3) * 5.0;
    pts.insert(pts.end(), {cx + uniform(rng, -0.4, 0.4), cy + uniform(rng, -0.4, 0.4), uniform(rng, -0.2, 0.2)});
  }
  const auto a = mean_shift(pts, 3, {});
  const auto b = mean_shift(pts, 3, {});
  REQUIRE(a.size() == b.size());
  CHECK(a.size() == 12);
  for (std::size_t m = 0; m < a.size(); ++m) {
    CHECK(a[m].center_ == b[m].center_);
    CHECK(a[m].members_ == b[m].members_);
    // A mode is the mean of the points within one bandwidth of it (brute force).
    double sum[3] = {0, 0, 0};
    int n = 0;
    for (std::size_t i = 0; i < pts.size() / 3; ++i) {
      double d2 = 0;
      for (int d = 0; d < 3; ++d) d2 += (pts[i * 3 + d] - a[m].center_[d]) * (pts[i * 3 + d] - a[m].center_[d]);
      if (d2 <= 1.0) {
        for (int d = 0; d < 3; ++d) sum[d] += pts[i * 3 + d];
        ++n;
      }
    }
    REQUIRE(n > 0);
    for (int d = 0; d < 3; ++d) CHECK(a[m].center_[d] == Approx(sum[d] / n).margin(1e-3));
  }
}

TEST_CASE("in 1 to 4 dimensions, windows across cells and columns hold every point within one bandwidth",
          "[mean_shift]") {
  // A dense cloud a few bandwidths wide: every window spans cells of several columns, so a
  // neighbour cell left out of a window would move a mode off its window's mean.
  for (std::size_t dim = 1; dim <= 4; ++dim) {
    INFO("dimension " << dim);
    std::mt19937_64 rng(31 + dim);
    std::vector<double> pts;
    const std::size_t n = 600;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t d = 0; d < dim; ++d) pts.push_back(uniform(rng, -3.0, 3.0) + (k % 2) * 7.0);
    const auto modes = mean_shift(pts, dim, {});
    REQUIRE_FALSE(modes.empty());
    auto dist2 = [&](std::size_t i, const std::vector<double>& c) {
      double d2 = 0.0;
      for (std::size_t d = 0; d < dim; ++d) d2 += (pts[i * dim + d] - c[d]) * (pts[i * dim + d] - c[d]);
      return d2;
    };
    std::vector<long> owner(n, -1);
    for (std::size_t m = 0; m < modes.size(); ++m) {
      // The mode is the mean of the points within one bandwidth of it, and its weight their number.
      std::vector<double> sum(dim, 0.0);
      double count = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (dist2(i, modes[m].center_) <= 1.0) {
          for (std::size_t d = 0; d < dim; ++d) sum[d] += pts[i * dim + d];
          ++count;
        }
      REQUIRE(count > 0);
      CHECK(modes[m].weight_ == count);
      for (std::size_t d = 0; d < dim; ++d) CHECK(modes[m].center_[d] == Approx(sum[d] / count).margin(1e-3));
      for (std::size_t i : modes[m].members_) owner[i] = long(m);
    }
    // Each point belongs to its nearest mode within one bandwidth (the first of equals), or none.
    for (std::size_t i = 0; i < n; ++i) {
      long nearest = -1;
      double best = 1.0;
      for (std::size_t m = 0; m < modes.size(); ++m) {
        const double d2 = dist2(i, modes[m].center_);
        if (d2 <= 1.0 && (nearest < 0 || d2 < best)) {
          nearest = long(m);
          best = d2;
        }
      }
      CHECK(owner[i] == nearest);
    }
  }
}
