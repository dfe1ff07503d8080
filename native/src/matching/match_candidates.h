#pragma once
/// The signature indices of matching (matching.cpp, paper §4.3): sorted keys, the nearest keys
/// of a range, nearest first, and the best of them by curvature and slope together.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "vecsym/sampling.h"

namespace vecsym {

/// One entry of a signature index: the key and the sample.
struct Keyed {
  double key_;
  std::uint32_t index_;
  bool operator<(const Keyed& o) const {
    return key_ < o.key_ || (key_ == o.key_ && index_ < o.index_);
  }
};

/// Indices in [lo, hi] of `index`, nearest `key` first (ties: smaller index first), at most
/// `cap`. `index` is sorted, so the nearest keys lie on both sides of `key`: merge
/// outwards from there in O(cap + log n). (Copying the whole range first made matching
/// quadratic when many samples share a signature, e.g. a path of 1,000,000 equal corners.)
inline std::vector<std::uint32_t> nearest_keys(const std::vector<Keyed>& index, double key, double lo, double hi,
                                               std::size_t cap) {
  auto first = std::lower_bound(index.begin(), index.end(), Keyed{lo, 0});
  auto last = std::upper_bound(index.begin(), index.end(), Keyed{hi, UINT32_MAX});
  if (first >= last) return {};
  auto nearer = [key](const Keyed& a, const Keyed& b) {
    const double da = std::abs(a.key_ - key), db = std::abs(b.key_ - key);
    return da < db || (da == db && a.index_ < b.index_);
  };
  auto pos = std::lower_bound(first, last, Keyed{key, 0});
  // Right of pos: keys grow, equal keys by index, i.e. nearest first. Left of pos: one run of
  // equal keys at a time, [group_begin, group_end), emitted from its smallest index.
  auto right = pos, group_begin = pos, group_end = pos, left = pos;
  std::vector<std::uint32_t> out;
  out.reserve(std::min(cap, static_cast<std::size_t>(last - first)));
  while (out.size() < cap) {
    if (left == group_end && group_begin != first) {
      group_end = group_begin;
      group_begin = std::lower_bound(first, group_end, Keyed{(group_end - 1)->key_, 0});
      left = group_begin;
    }
    const bool have_left = left != group_end, have_right = right != last;
    if (!have_left && !have_right) break;
    if (have_right && (!have_left || nearer(*right, *left)))
      out.push_back((right++)->index_);
    else
      out.push_back((left++)->index_);
  }
  return out;
}

/// |dκ/ds|/κ² of sample i: the slope signature, invariant under similarity.
inline double slope_signature(const Samples& s, std::uint32_t i) {
  const double k = s.curvature_[i];
  return std::abs(s.curvature_slope_[i]) / (k * k);
}

/// A source's signature and tolerances: |κ|·scene size and the slope signature σ.
struct Signature {
  double curvature_, curvature_tolerance_, slope_, slope_tolerance_;
};

/// The best `keep` of `pool` by |Δκ|·size / tol + |Δσ| / stol (ties: pool order, nearest
/// curvature first): where many shapes share a curvature, the slope tells a copy's own point
/// from others'.
inline std::vector<std::uint32_t> best_by_slope(const Samples& s, double size, std::vector<std::uint32_t> pool,
                                                const Signature& at, std::size_t keep) {
  if (pool.size() <= keep) return pool;
  std::vector<std::pair<double, std::uint32_t>> scored;
  scored.reserve(pool.size());
  for (std::uint32_t j : pool)
    scored.push_back({std::abs(std::abs(s.curvature_[j]) * size - at.curvature_) / at.curvature_tolerance_ +
                          std::abs(slope_signature(s, j) - at.slope_) / at.slope_tolerance_,
                      j});
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  pool.resize(keep);
  for (std::size_t n = 0; n < keep; ++n) pool[n] = scored[n].second;
  return pool;
}

}  // namespace vecsym
