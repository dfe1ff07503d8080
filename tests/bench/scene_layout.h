#pragma once
/// How a generated benchmark scene of N elements is laid out: N elements at constant density, in
/// square tiles that each hold one arrangement, plus one distractor in ten scattered over the
/// canvas. The canvas grows with √N. (The SVG itself: generated_scene.h.)

namespace vecsym::bench {

struct SceneLayout {
  int elements_ = 0;      ///< motif instances + distractors (= the N asked for)
  int arranged_ = 0;      ///< motif instances
  int distractors_ = 0;
  int arrangements_ = 0;  ///< tiles, one arrangement each
  int columns_ = 0;       ///< tiles per row (and at most as many rows)
  int tile_elements_ = 0; ///< elements per full tile
  double tile_ = 0.0;     ///< side of one tile, user units
  double canvas_ = 0.0;   ///< side of the square canvas; a one-tile scene has canvas_ == tile_
};

SceneLayout scene_layout(int n);

}  // namespace vecsym::bench
