// Phantom objects for mirrored pairs along a path (paper §4.5).
#include <algorithm>
#include <cmath>

#include "arrangement_detail.h"

namespace vecsym::arrangement_detail {

std::vector<Item> mirrored_phantoms(const Elements& elements, const ElementClass& element_class,
                                    const ArrangementOptions& options, int neighbours) {
  const auto& members = element_class.elements_;
  std::vector<Item> singles;
  for (std::size_t e : members)
    singles.push_back(element_item(elements, e));
  std::vector<Pair> pairs = candidate_pairs(singles, neighbours);
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& x, const Pair& y) { return x.distance_ < y.distance_; });

  const double max_size_jump = std::log1p(options.scale_tolerance_);
  // The map carrying element a onto element b that reverses orientation, if any: a's frame
  // undone, then b's (either of b's frames when the prototype is symmetric itself).
  auto reflection = [&](const Element& a, const Element& b) -> std::optional<Affine> {
    const Affine t = a.from_prototype_.inverse() * b.from_prototype_;
    if (t.det() < 0) return t;
    if (element_class.symmetric_) {
      const Affine m = a.from_prototype_.inverse() * element_class.self_reflection_ * b.from_prototype_;
      if (m.det() < 0) return m;
    }
    return std::nullopt;
  };

  std::vector<bool> used(singles.size(), false);
  std::vector<Item> phantoms;
  for (const Pair& p : pairs) {
    if (used[p.a_] || used[p.b_]) continue;
    const Element& a = elements.elements_[members[p.a_]];
    const Element& b = elements.elements_[members[p.b_]];
    if (std::abs(std::log(singles[p.a_].size_ / std::max(singles[p.b_].size_, 1e-300))) > max_size_jump)
      continue;
    const auto t = reflection(a, b);
    if (!t) continue;
    // A reflection is an involution: it also carries b back onto a. A glide reflection
    // (alternate leaves) moves C(b) past C(a) by twice its glide and is not a pair.
    if (Geom::distance(b.centroid_ * *t, a.centroid_) > options.distance_tolerance_ * p.distance_)
      continue;
    used[p.a_] = used[p.b_] = true;
    phantoms.push_back({0.5 * (a.centroid_ + b.centroid_), p.distance_,
                        {members[p.a_], members[p.b_]}});
  }
  return phantoms;
}

}  // namespace vecsym::arrangement_detail
