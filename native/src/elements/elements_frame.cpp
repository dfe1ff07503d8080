// Frames of elements relative to their class prototype (paper §4.4).
#include "element_classes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "transform_fit.h"

namespace vecsym {

Frame frame_from_affine(const Affine& from_prototype) {
  Frame f;
  f.mirrored_ = is_mirrored(from_prototype);
  f.scale_ = similarity_scale(from_prototype);
  f.angle_deg_ = rotation_angle(from_prototype) / kDegree;
  return f;
}

void build_classes(Elements& out, const std::vector<Correspondence>& ranked, double scaled_class) {
  const std::size_t n = out.elements_.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::vector<std::pair<std::size_t, Affine>>> tree(n);  // spanning forest
  for (const Correspondence& l : ranked) {
    const std::size_t ra = root(l.a_), rb = root(l.b_);
    if (ra == rb) continue;
    parent[std::max(ra, rb)] = std::min(ra, rb);
    tree[l.a_].push_back({l.b_, l.t_});
    tree[l.b_].push_back({l.a_, l.t_.inverse()});
  }
  std::vector<bool> placed(n, false);
  for (std::size_t proto = 0; proto < n; ++proto) {
    if (placed[proto]) continue;
    ElementClass cls;
    cls.prototype_ = proto;
    std::vector<std::size_t> stack{proto};
    out.elements_[proto].from_prototype_ = Affine::identity();
    placed[proto] = true;
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      cls.elements_.push_back(a);
      for (const auto& [b, t] : tree[a]) {
        if (placed[b]) continue;
        placed[b] = true;
        // x_b = x_a · t, so prototype → b is (prototype → a) then t.
        out.elements_[b].from_prototype_ = out.elements_[a].from_prototype_ * t;
        stack.push_back(b);
      }
    }
    std::sort(cls.elements_.begin(), cls.elements_.end());
    for (std::size_t e : cls.elements_) {
      Element& el = out.elements_[e];
      el.class_ = out.classes_.size();
      // Scales composed along the correspondences drift (closest-point fits slide along the
      // curves); the ratio of curve lengths is the element's scale (§4.6 "size of the elements").
      const double by_length = el.length_ / std::max(out.elements_[proto].length_, 1e-300);
      const double fitted = similarity_scale(el.from_prototype_);
      if (std::abs(std::log(fitted)) > std::log1p(scaled_class) && fitted > 0)
        el.from_prototype_ = el.from_prototype_ * Geom::Translate(-el.centroid_) *
                             Geom::Scale(by_length / fitted) * Geom::Translate(el.centroid_);
      el.frame_ = frame_from_affine(el.from_prototype_);
    }
    out.classes_.push_back(std::move(cls));
  }
}

}  // namespace vecsym
