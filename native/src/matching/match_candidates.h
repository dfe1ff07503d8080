#pragma once
/// The signature indices of matching (matching.cpp, paper §4.3): sorted keys, and the nearest
/// keys of a range, nearest first.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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

}  // namespace vecsym
