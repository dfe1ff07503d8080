/// Elements that are no motif, and their removal: stacked copies of one shape (a card's
/// background layers, a shape drawn twice for its shadow) repeat nowhere a designer placed them,
/// and pieces of one closed outline in one class are the outline's own repeats.
#include <algorithm>
#include <cmath>
#include <map>

#include "vecsym/elements.h"

namespace vecsym {

void remove_elements(Elements& elements, std::vector<bool> drop) {
  for (const ElementClass& cls : elements.classes_) {
    std::size_t left = 0;
    for (std::size_t e : cls.elements_) left += !drop[e];
    if (left < 2)
      for (std::size_t e : cls.elements_) drop[e] = true;
  }
  Elements kept;
  std::vector<std::size_t> index(elements.elements_.size(), 0);
  for (std::size_t e = 0; e < elements.elements_.size(); ++e)
    if (!drop[e]) {
      index[e] = kept.elements_.size();
      kept.elements_.push_back(std::move(elements.elements_[e]));
    }
  for (ElementClass& cls : elements.classes_) {
    std::vector<std::size_t> members;
    for (std::size_t e : cls.elements_)
      if (!drop[e]) members.push_back(index[e]);
    if (members.empty()) continue;
    if (drop[cls.prototype_]) {  // x_e = x_p · F_p⁻¹ · F_e in terms of the new prototype p
      const Affine base = kept.elements_[members.front()].from_prototype_.inverse();
      for (std::size_t e : members) {
        kept.elements_[e].from_prototype_ = base * kept.elements_[e].from_prototype_;
        kept.elements_[e].frame_ = frame_from_affine(kept.elements_[e].from_prototype_);
      }
      if (cls.symmetric_) cls.self_reflection_ = base.inverse() * cls.self_reflection_ * base;
      cls.prototype_ = members.front();
    } else {
      cls.prototype_ = index[cls.prototype_];
    }
    cls.elements_ = std::move(members);
    for (std::size_t e : cls.elements_) kept.elements_[e].class_ = kept.classes_.size();
    kept.classes_.push_back(std::move(cls));
  }
  elements = std::move(kept);
}

void drop_stacked_copies(Elements& elements, double stack_distance) {
  if (stack_distance <= 0) return;
  std::vector<bool> drop(elements.elements_.size(), false);
  bool any = false;
  for (const ElementClass& cls : elements.classes_) {
    const std::vector<std::size_t>& members = cls.elements_;
    // Every member within stack_distance of the first, by anchor and by box diagonal: copies
    // stacked at one place. A class at two places or more is a motif (stacks there or not).
    const Element& first = elements.elements_[members.front()];
    const double size = std::hypot(first.bbox_.width(), first.bbox_.height());
    const bool stacked = std::all_of(members.begin(), members.end(), [&](std::size_t e) {
      const Element& el = elements.elements_[e];
      return std::abs(std::hypot(el.bbox_.width(), el.bbox_.height()) - size) <= stack_distance * size &&
             Geom::distance(el.centroid_, first.centroid_) <= stack_distance * size;
    });
    if (!stacked) continue;
    for (std::size_t e : members) drop[e] = true;
    any = true;
  }
  if (any) remove_elements(elements, std::move(drop));
}

void drop_outline_pieces(Elements& elements, const Samples& samples, double rigid_scale_tolerance) {
  std::vector<bool> drop(elements.elements_.size(), false);
  bool any = false;
  // The closed run an element is a piece of, or none.
  auto piece_of = [&](const Element& el) -> long {
    if (el.ranges_.size() != 1 || el.whole_subpaths_ || !el.members_.empty()) return -1;
    const std::size_t r = el.ranges_.front().run_;
    return samples.runs_[r].closed_ ? long(r) : -1;
  };
  for (const ElementClass& cls : elements.classes_) {
    // A pair, one a piece of a closed outline, the other at another size: one scaled look-alike
    // (half a heart and a stroke twice its size), no motif repeated at two sizes, which is
    // whole on both sides.
    if (cls.elements_.size() == 2) {
      const Element& a = elements.elements_[cls.elements_[0]];
      const Element& b = elements.elements_[cls.elements_[1]];
      const bool scaled = std::abs(std::log(b.frame_.scale_ / a.frame_.scale_)) > std::log1p(rigid_scale_tolerance);
      if (scaled && (piece_of(a) >= 0 || piece_of(b) >= 0)) {
        drop[cls.elements_[0]] = drop[cls.elements_[1]] = true;
        any = true;
        continue;
      }
    }
    // The longest piece of each closed run stays (the first of equal ones): it stands for the
    // outline in the class, as a whole curve would.
    std::map<long, std::size_t> longest;
    for (std::size_t e : cls.elements_) {
      const long r = piece_of(elements.elements_[e]);
      if (r < 0) continue;
      auto [at, fresh] = longest.emplace(r, e);
      if (!fresh && elements.elements_[e].length_ > elements.elements_[at->second].length_) at->second = e;
    }
    for (std::size_t e : cls.elements_) {
      const long r = piece_of(elements.elements_[e]);
      if (r >= 0 && longest.at(r) != e) {
        drop[e] = true;
        any = true;
      }
    }
  }
  if (any) remove_elements(elements, std::move(drop));
}

}  // namespace vecsym
