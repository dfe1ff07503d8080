#include "support/scene_builder.h"

#include <2geom/svg-path-parser.h>

namespace vecsym::test {

Scene make_scene(const std::vector<Geom::PathVector>& shapes) {
  Scene scene;
  for (std::size_t n = 0; n < shapes.size(); ++n) {
    SceneNode node;
    node.id_ = "n" + std::to_string(n);
    scene.nodes_.push_back(node);
    int subpath = 0;
    for (const Geom::Path& path : shapes[n]) {
      SceneCurve curve;
      curve.path_ = path;
      curve.node_ = n;
      curve.subpath_ = subpath++;
      curve.closed_ = path.closed();
      Geom::OptRect box = path.boundsExact();
      if (box) scene.bbox_.unionWith(*box);
      scene.curves_.push_back(std::move(curve));
    }
  }
  scene.size_ = scene.bbox_ ? Geom::L2(scene.bbox_->dimensions()) : 0.0;
  return scene;
}

Geom::PathVector parse_path(const std::string& d) { return Geom::parse_svg_path(d.c_str()); }

std::vector<Geom::PathVector> transformed(const std::vector<Geom::PathVector>& shapes,
                                          const Geom::Affine& t) {
  std::vector<Geom::PathVector> out = shapes;
  for (Geom::PathVector& pv : out) pv *= t;
  return out;
}

}  // namespace vecsym::test
