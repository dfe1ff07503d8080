// Centroid pairs and their 1-D transformation spaces (paper §4.4 "Clustering", §4.6 case 2),
// and the removal of redundant chord clusters (§4.4).
#include <algorithm>
#include <cmath>
#include <iterator>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "arrangement_detail.h"
#include "mean_shift_1d.h"

namespace vecsym::arrangement_detail {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using Value = std::pair<BPoint, std::uint32_t>;

/// Log-space window of a relative tolerance: |log x − log m| ≤ log(1 + tol).
double log_window(double relative) { return std::log1p(std::max(relative, 1e-6)); }

/// Edges of `pairs` whose value(s) lie in each mode's window, given log-values per direction.
std::vector<Cluster> collect(const std::vector<Mode1d>& modes, const std::vector<Pair>& pairs,
                             const std::vector<double>& forward, const std::vector<double>& backward,
                             const std::function<double(double)>& half_width) {
  std::vector<Cluster> clusters;
  for (const Mode1d& mode : modes) {
    Cluster c;
    c.mode_ = std::exp(mode.value_);
    const double h = half_width(mode.value_);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const bool f = std::abs(forward[k] - mode.value_) <= h;
      const bool b = std::abs(backward[k] - mode.value_) <= h;
      if (f || b) c.edges_.push_back({pairs[k].a_, pairs[k].b_, f, b});
    }
    if (!c.edges_.empty()) clusters.push_back(std::move(c));
  }
  return clusters;
}

}  // namespace

std::vector<Pair> candidate_pairs(const std::vector<Item>& items, int neighbours) {
  std::vector<Value> values;
  values.reserve(items.size());
  for (std::uint32_t i = 0; i < items.size(); ++i)
    values.emplace_back(BPoint(items[i].centroid_.x(), items[i].centroid_.y()), i);
  bgi::rtree<Value, bgi::quadratic<16>> tree(values.begin(), values.end());
  std::vector<Pair> pairs;
  const unsigned k = unsigned(std::max(neighbours, 1)) + 1;  // the item itself is a hit
  std::vector<Value> hits;
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    hits.clear();
    tree.query(bgi::nearest(values[i].first, k), std::back_inserter(hits));
    for (const Value& v : hits) {
      if (v.second == i) continue;
      const std::uint32_t a = std::min(i, v.second), b = std::max(i, v.second);
      const double d = Geom::distance(items[a].centroid_, items[b].centroid_);
      if (d > 0.0) pairs.push_back({a, b, d});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.a_ != y.a_ ? x.a_ < y.a_ : x.b_ < y.b_;
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const Pair& x, const Pair& y) { return x.a_ == y.a_ && x.b_ == y.b_; }),
              pairs.end());
  return pairs;
}

std::vector<Cluster> distance_clusters(const std::vector<Pair>& pairs,
                                       const ArrangementOptions& options, double scene_size) {
  std::vector<double> logs;
  logs.reserve(pairs.size());
  for (const Pair& p : pairs) logs.push_back(std::log(p.distance_));
  const double window = options.cluster_window_ * scene_size;
  auto half_width = [&](double log_d) {
    const double d = std::exp(log_d);
    return log_window(std::min(options.distance_tolerance_, window / d));
  };
  return collect(mean_shift_1d(logs, half_width), pairs, logs, logs, half_width);
}

std::vector<Cluster> ratio_clusters(const std::vector<Item>& items, const std::vector<Pair>& pairs,
                                    const ArrangementOptions& options) {
  std::vector<double> forward, backward, all;
  for (const Pair& p : pairs) {
    const double wa = std::max(items[p.a_].size_, 1e-300), wb = std::max(items[p.b_].size_, 1e-300);
    forward.push_back(std::log(p.distance_ / wa));
    backward.push_back(std::log(p.distance_ / wb));
  }
  all = forward;
  all.insert(all.end(), backward.begin(), backward.end());  // two points per pair (§4.6)
  const double h = log_window(options.distance_tolerance_);
  auto half_width = [h](double) { return h; };
  return collect(mean_shift_1d(all, half_width), pairs, forward, backward, half_width);
}

std::vector<Edge> remove_redundant(const std::vector<Edge>& edges, const std::vector<int>& chain_of) {
  std::vector<Edge> kept;
  kept.reserve(edges.size());
  for (const Edge& e : edges) {
    if (chain_of[e.a_] >= 0 || chain_of[e.b_] >= 0) continue;
    kept.push_back(e);
  }
  return kept;
}

}  // namespace vecsym::arrangement_detail
