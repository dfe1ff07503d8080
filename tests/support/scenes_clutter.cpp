#include "support/scenes_clutter.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace vecsym::testing {

namespace {

/// Tries for a pose far enough from every placed element.
constexpr int kPoseTries = 60;

/// A random pose of a motif of `size`, at least `clearance` from every element in `g`; none when
/// no try finds room.
std::optional<Affine> free_pose(const GeneratedScene& g, Rng& rng, double size, double clearance) {
  for (int t = 0; t < kPoseTries; ++t) {
    const Point p(rng.uniform(80, 920), rng.uniform(80, 920));
    const double a = rng.uniform(-kPi, kPi);
    const bool room = std::all_of(g.elements_.begin(), g.elements_.end(), [&](const TruthElement& e) {
      return Geom::distance(e.centroid_, p) >= clearance;
    });
    if (room) return Affine(std::cos(a) * size, std::sin(a) * size, -std::sin(a) * size, std::cos(a) * size, p.x(), p.y());
  }
  return std::nullopt;
}

}  // namespace

void add_hard_distractors(GeneratedScene& g, Rng& rng) {
  if (g.elements_.empty()) return;
  const std::vector<TruthArrangement> truth = g.arrangements_;
  double size = 0.0;
  for (const TruthElement& e : g.elements_) size = std::max(size, e.size_);
  const std::string last = g.last_motif_;
  // The second class: a curved motif none of the categories arranges.
  const std::vector<std::string> names = {"wave", "fern"};
  const std::string other = names[std::size_t(rng.integer(0, int(names.size()) - 1))];
  // Clutter along the paths first, so that the decoys keep clear of it too.
  for (const TruthArrangement& t : truth)
    for (std::size_t k = 0; k + 1 < t.elements_.size(); k += 2) {
      const Point a = g.elements_[std::size_t(t.elements_[k])].centroid_;
      const Point b = g.elements_[std::size_t(t.elements_[k + 1])].centroid_;
      const Point d = b - a;
      const double len = Geom::L2(d);
      if (len <= 0) continue;
      const Point n = Geom::rot90(d / len) * ((k / 2) % 2 ? size : -size);
      g.distractor(rng, 0.5 * (a + b) + n, 0.5 * size);
    }
  const std::vector<std::pair<std::string, double>> decoys = {{last, 1.0}, {other, rng.uniform(0.9, 1.1)}};
  for (const auto& [name, scale] : decoys) {
    if (name.empty()) continue;
    std::vector<Affine> poses;
    for (int k = 0; k < 3; ++k)
      if (const auto pose = free_pose(g, rng, scale * size, 2.2 * size)) poses.push_back(*pose);
    g.place(motif(name), poses, Encoding::kPaths, -1);
  }
  g.arrangements_ = truth;
}

SceneCategory cluttered_category(const std::string& name, const SceneMaker& make) {
  return {name, [name, make](int k) {
            GeneratedScene g = category_scene(name, make, k);
            Rng rng(std::uint64_t(7000 + k) * 131 + std::hash<std::string>{}(name) % 1000);
            add_hard_distractors(g, rng);
            return g;
          }};
}

double arrangement_f1(const CategoryTally& t) {
  const int denominator = t.truth_ + t.recovered_ + t.false_;
  return denominator ? 2.0 * t.recovered_ / denominator : 1.0;
}

}  // namespace vecsym::testing
