#pragma once
/// Build a Scene directly from geometry (tests only), bypassing the SVG loader: one SceneNode
/// per PathVector, one SceneCurve per subpath, bbox_ and size_ filled as scan() would.
#include <string>
#include <vector>

#include <2geom/pathvector.h>

#include "vecsym/scene.h"

namespace vecsym::test {

/// Scene with one node per entry of `shapes` (ids "n0", "n1", …), subpaths in order.
Scene make_scene(const std::vector<Geom::PathVector>& shapes);

/// Parse SVG path data with lib2geom (throws on bad data: tests only).
Geom::PathVector parse_path(const std::string& d);

/// `shapes` with every path mapped by `t`.
std::vector<Geom::PathVector> transformed(const std::vector<Geom::PathVector>& shapes,
                                          const Geom::Affine& t);

}  // namespace vecsym::test
