// generated_svg(): tiles of arrangements built with the test scene generator (tests/support).
#include "generated_scene.h"
#include "scene_layout.h"

#include <algorithm>
#include <cmath>

#include "support/scenes.h"

namespace vecsym::bench {
namespace {

using testing::Encoding;
using testing::GeneratedScene;
using testing::motif;

constexpr double kMotifSize = 0.14;  ///< motif size as a fraction of the tile
/// Strokes stay one unit wide whatever the instance transform (only the rendering cares).
constexpr const char* kStyle = "fill:none;stroke:#000;stroke-width:1;vector-effect:non-scaling-stroke";
constexpr Encoding kEncodings[] = {Encoding::kPaths, Encoding::kTransformAttr, Encoding::kUse,
                                   Encoding::kNestedGroups, Encoding::kPaths};

/// One arrangement of `count` elements in the tile whose top-left corner is `o`.
void add_tile(GeneratedScene& g, int kind, Point o, double tile, int count, int group) {
  using namespace testing;
  const double motif_size = kMotifSize * tile;
  const Point c = o + Point(tile, tile) * 0.5;
  const Encoding enc = kEncodings[kind % std::size(kEncodings)];
  switch (kind % 5) {
    case 0: {  // ring of leaves, rotated with the tangent
      GuideCurve ring = circle_curve(c, 0.35 * tile);
      g.place(motif("leaf"), along(ring, count, 0.0, ring.length() / count, motif_size), enc, group, kStyle);
      break;
    }
    case 1: {  // hearts on a drawn sine-wave stem
      GuideCurve wave = sine_curve(o + Point(0.08, 0.5) * tile, 0.84 * tile, 0.12 * tile, 1.5, 0.0);
      g.add_path(wave.as_path());
      g.place(motif("heart"), along(wave, count, 0.02 * wave.length(), wave.length() / count, 0.7 * motif_size,
                                    0.35 * motif_size),
              enc, group, kStyle);
      break;
    }
    case 2: {  // drops along a spiral, growing, proportionally spaced
      GuideCurve spiral = spiral_curve(c, 0.1 * tile, 0.42 * tile, 1.2);
      const double step = 1.05;
      double total = 0.0;
      for (int k = 0; k < count; ++k) total += std::pow(step, k);
      g.place(motif("drop"),
              along(spiral, count, 0.0, 0.95 * spiral.length() / total, 0.5 * motif_size, 0.0, step, true), enc,
              group, kStyle);
      break;
    }
    case 3: {  // a diagonal row of stars
      GuideCurve row = line_curve(o + Point(0.1, 0.1) * tile, o + Point(0.9, 0.9) * tile);
      g.place(motif("star"), along(row, count, 0.0, row.length() / std::max(1, count - 1), 0.6 * motif_size), enc,
              group, kStyle);
      break;
    }
    default: {  // mirrored pairs of ferns on both sides of a drawn S curve
      GuideCurve s = s_curve(o + Point(0.1, 0.5) * tile, 0.8 * tile, 0.15 * tile, 0.0);
      g.add_path(s.as_path());
      const int left = (count + 1) / 2, right = count - left;
      const double spacing = s.length() / (left + 0.5);
      g.place(motif("fern"), along(s, left, 0.3 * spacing, spacing, 0.8 * motif_size, 0.4 * motif_size), enc,
              group, kStyle);
      if (right > 0)
        g.place(motif("fern"),
                along(s, right, 0.3 * spacing, spacing, 0.8 * motif_size, 0.4 * motif_size, 1.0, false, true), enc,
                group, kStyle);
      break;
    }
  }
}

}  // namespace

std::string generated_svg(int n) {
  const SceneLayout l = scene_layout(n);
  GeneratedScene g;
  g.size_ = l.canvas_;
  int left = l.arranged_;
  for (int t = 0; t < l.arrangements_; ++t) {
    const int count = std::min(l.tile_elements_, left);
    left -= count;
    add_tile(g, t, Point(t % l.columns_, t / l.columns_) * l.tile_, l.tile_, count, t);
  }
  testing::Rng rng(static_cast<std::uint64_t>(n));
  for (int k = 0; k < l.distractors_; ++k)
    g.distractor(rng, Point(rng.uniform(0, l.canvas_), rng.uniform(0, l.canvas_)), kMotifSize * l.tile_);
  return g.svg();
}

}  // namespace vecsym::bench
