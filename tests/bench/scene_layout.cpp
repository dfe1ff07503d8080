// scene_layout(): the arithmetic of tiles and canvas.
#include "scene_layout.h"

#include <algorithm>
#include <cmath>

namespace vecsym::bench {
namespace {

constexpr double kTile = 400.0;       ///< tile side, user units
constexpr int kTileElements = 12;     ///< elements per arrangement (fewer in the last tile)
constexpr int kDistractorEvery = 10;  ///< one element in this many is a distractor

}  // namespace

SceneLayout scene_layout(int n) {
  SceneLayout l;
  l.elements_ = n;
  l.distractors_ = n / kDistractorEvery;
  l.arranged_ = n - l.distractors_;
  l.tile_elements_ = kTileElements;
  l.arrangements_ = (l.arranged_ + kTileElements - 1) / kTileElements;
  l.columns_ = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(l.arrangements_)))));
  l.tile_ = kTile;
  l.canvas_ = l.columns_ * kTile;
  return l;
}

}  // namespace vecsym::bench
