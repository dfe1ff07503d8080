#pragma once
/// Harder distractors for the arrangement categories: congruent decoys at random poses, a second
/// class of a similar size, and clutter along each true arrangement's path.
#include "support/scene_table.h"

namespace vecsym::testing {

/// Adds, after what `make` placed: three decoys congruent to the last motif placed and three
/// instances of a curved motif no category arranges ("wave" or "fern") at a similar size
/// (×0.9–1.1), each at a random pose at
/// least 2.2 sizes from every element placed before; and clutter along the path: a small unique
/// shape beside every second step of each true arrangement, alternately left and right, one
/// size off the line between the two elements.
void add_hard_distractors(GeneratedScene& g, Rng& rng);

/// A category whose scene k is category_scene(name, make, k) with add_hard_distractors().
SceneCategory cluttered_category(const std::string& name, const SceneMaker& make);

/// F1 of a tally: 2·recovered / (truth + recovered + false), each recovered arrangement one
/// detection.
double arrangement_f1(const CategoryTally& t);

}  // namespace vecsym::testing
