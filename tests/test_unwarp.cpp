// Un-warping (paper §4.8): the path frame is an inverse pair of maps, and straightening a
// curved band gives straight rows.
#include <catch2/catch.hpp>

#include <2geom/path.h>

#include "support/scenes.h"
#include "vecsym/unwarp.h"

using namespace vecsym;
using namespace vecsym::testing;

TEST_CASE("unwarp: to_plane inverts to_straight near the path") {
  GuideCurve c = sine_curve(Point(100, 500), 800, 120, 1.0, 0.3);
  PathFrame frame(c.as_path()[0], 1.0);
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    double s = rng.uniform(20, frame.length() - 20), d = rng.uniform(-30, 30);
    Point p = c.at(s) + Point(-c.tangent(s).y(), c.tangent(s).x()) * d;
    Point q = frame.to_straight(p);
    CHECK(q.x() == Approx(s).margin(2.0));
    CHECK(q.y() == Approx(d).margin(0.5));
    CHECK(Geom::distance(frame.to_plane(q), p) < 0.5);
  }
}

TEST_CASE("unwarp: beyond the ends the path continues along its end tangents") {
  Geom::Path line(Point(0, 0));
  line.appendNew<Geom::LineSegment>(Point(100, 0));
  PathFrame frame(line, 1.0);
  Point q = frame.to_straight(Point(-10, 5));
  CHECK(q.x() == Approx(-10));
  CHECK(q.y() == Approx(5));
  CHECK(frame.to_straight(Point(130, -4)).x() == Approx(130));
  CHECK(Geom::distance(frame.to_plane(Point(130, -4)), Point(130, -4)) < 1e-9);
}

TEST_CASE("unwarp: curves offset from an arc become straight lines in the band") {
  GuideCurve arc = circle_curve(Point(500, 500), 300);
  PathFrame frame(arc.as_path()[0], 1.0);
  Scene scene;
  scene.size_ = 1000;
  SceneNode node;
  node.id_ = "offset";
  scene.nodes_ = {node};
  // A concentric circle 20 units inside: at distance 20 everywhere.
  Geom::PathVector inner = circle_curve(Point(500, 500), 280).as_path();
  scene.curves_.push_back({inner[0], 0, 0, false});
  // A far curve outside the band.
  scene.curves_.push_back({circle_curve(Point(500, 500), 100).as_path()[0], 0, 1, false});
  Scene flat = unwarp_scene(scene, frame, 40, 2.0, 30.0);
  REQUIRE(!flat.curves_.empty());
  for (const SceneCurve& c : flat.curves_) {
    CHECK(c.subpath_ == 0);
    for (double t = 0; t <= c.path_.size(); t += 0.25) {
      Point p = c.path_.pointAt(std::min<double>(t, c.path_.size()));
      CHECK(std::abs(std::abs(p.y()) - 20) < 1.0);
    }
  }
}
