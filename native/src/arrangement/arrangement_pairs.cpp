// Centroid pairs and their 1-D transformation spaces (paper §4.4 "Clustering", §4.6 case 2),
// and the removal of redundant chord clusters (§4.4).
#include <algorithm>
#include <cmath>
#include <iterator>


#include "rtree.h"
#include "arrangement_detail.h"
#include "mean_shift.h"

namespace vecsym::arrangement_detail {
namespace {

using Value = std::pair<BPoint, std::uint32_t>;

/// Log-space window of a relative tolerance: |log x − log m| ≤ log(1 + tol).
double log_window(double relative) { return std::log1p(std::max(relative, 1e-6)); }

/// Modes of 1-D log-values under mean-shift with log-space bandwidth log(1 + window), ascending.
std::vector<double> modes_1d(const std::vector<double>& values, double window) {
  MeanShiftOptions ms;
  ms.bandwidth_ = {log_window(window)};
  std::vector<double> modes;
  for (const MeanShiftMode& m : mean_shift(values, 1, {}, ms)) modes.push_back(m.center_[0]);
  std::sort(modes.begin(), modes.end());
  return modes;
}

/// Per mode, the edges of `pairs` whose log-value read forward or backward lies within
/// log(1 + distance_tolerance_) of it.
std::vector<Cluster> collect(const std::vector<double>& modes, const std::vector<Pair>& pairs,
                             const std::vector<double>& forward, const std::vector<double>& backward,
                             double tolerance) {
  const double h = log_window(tolerance);
  std::vector<Cluster> clusters;
  for (double mode : modes) {
    Cluster c;
    c.mode_ = std::exp(mode);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const bool f = std::abs(forward[k] - mode) <= h;
      const bool b = std::abs(backward[k] - mode) <= h;
      if (f || b) c.edges_.push_back({pairs[k].a_, pairs[k].b_, f, b});
    }
    if (!c.edges_.empty()) clusters.push_back(std::move(c));
  }
  return clusters;
}

}  // namespace

CentroidTree centroid_tree(const Elements& elements, const std::vector<std::size_t>* which) {
  std::vector<std::pair<BPoint, std::size_t>> entries;
  const std::size_t n = which ? which->size() : elements.elements_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point c = elements.elements_[which ? (*which)[k] : k].centroid_;
    entries.push_back({BPoint(c.x(), c.y()), k});
  }
  return CentroidTree(entries.begin(), entries.end());
}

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

std::vector<Cluster> distance_clusters(const std::vector<Pair>& pairs, const ArrangementOptions& options) {
  std::vector<double> logs;
  logs.reserve(pairs.size());
  for (const Pair& p : pairs) logs.push_back(std::log(p.distance_));
  return collect(modes_1d(logs, options.cluster_window_), pairs, logs, logs, options.distance_tolerance_);
}

std::vector<Cluster> ratio_clusters(const std::vector<Item>& items, const std::vector<Pair>& pairs,
                                    const ArrangementOptions& options) {
  std::vector<double> forward, backward;
  for (const Pair& p : pairs) {
    const double wa = std::max(items[p.a_].size_, 1e-300), wb = std::max(items[p.b_].size_, 1e-300);
    forward.push_back(std::log(p.distance_ / wa));
    backward.push_back(std::log(p.distance_ / wb));
  }
  std::vector<double> all = forward;
  all.insert(all.end(), backward.begin(), backward.end());  // two points per pair (§4.6)
  return collect(modes_1d(all, options.cluster_window_), pairs, forward, backward,
                 options.distance_tolerance_);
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
