// Units of the arrangement stage: the path through the centroids and its kind (§4.4, §5.1),
// phantoms for mirrored pairs (§4.5) and the Eq. 5 path similarity (§4.7).
#include <catch2/catch.hpp>

#include <cmath>

#include "arrangement_detail.h"
#include "support/synthetic_elements.h"
#include "vecsym/curve_length.h"

using namespace vecsym;
using namespace vecsym::arrangement_detail;

namespace {

double path_length(const Geom::Path& p) {
  double len = 0.0;
  for (const Geom::Curve& c : p) len += vecsym::curve_length(c, 1e-5);
  return len;
}

/// Largest distance from a point to the path.
double distance_to(const Geom::Path& path, Point p) {
  return Geom::distance(path.pointAt(path.nearestTime(p)), p);
}

}  // namespace

TEST_CASE("a straight row is a line from the first to the last centroid") {
  std::vector<Point> p;
  for (int k = 0; k < 5; ++k) p.push_back(Point(10, 20) + k * Point(30, 40));
  const FittedPath f = fit_path(p, false, {});
  CHECK(f.kind_ == ArrangementKind::kLinear);
  CHECK(f.path_.size() == 1);
  CHECK(Geom::distance(f.path_.initialPoint(), p.front()) < 1e-9);
  CHECK(Geom::distance(f.path_.finalPoint(), p.back()) < 1e-9);
  for (int k = 0; k < 5; ++k) CHECK(f.positions_[std::size_t(k)] == Approx(50.0 * k));
}

TEST_CASE("a ring is a closed circle starting at the first element, and an arc is an arc") {
  for (int sign : {1, -1}) {
    std::vector<Point> p;
    for (int k = 0; k < 8; ++k) {
      const double th = sign * 2 * kPi * k / 8 + 0.3;
      p.push_back(Point(200, 100) + 50.0 * Point(std::cos(th), std::sin(th)));
    }
    const FittedPath ring = fit_path(p, true, {});
    CHECK(ring.kind_ == ArrangementKind::kCircular);
    CHECK(ring.path_.closed());
    CHECK(Geom::distance(ring.path_.initialPoint(), p.front()) < 1e-6);
    CHECK(path_length(ring.path_) == Approx(2 * kPi * 50).epsilon(1e-4));
    for (std::size_t k = 0; k < p.size(); ++k) {
      CHECK(distance_to(ring.path_, p[k]) < 1e-4);
      CHECK(ring.positions_[k] == Approx(2 * kPi * 50 * double(k) / 8).epsilon(1e-6));
      // The path runs through the elements in order (two half-circle arcs, time ∝ angle).
      CHECK(Geom::distance(ring.path_.pointAt(double(k) / 4.0), p[k]) < 1e-4);
    }
    const std::vector<Point> half(p.begin(), p.begin() + 5);
    const FittedPath arc = fit_path(half, false, {});
    CHECK(arc.kind_ == ArrangementKind::kCircular);
    CHECK_FALSE(arc.path_.closed());
    CHECK(path_length(arc.path_) == Approx(kPi * 50).epsilon(1e-4));
    CHECK(distance_to(arc.path_, half[2]) < 1e-6);
    CHECK(Geom::distance(arc.path_.pointAt(arc.path_.size() / 2.0), half[2]) < 1e-6);
  }
}

TEST_CASE("a sine wave is a spline through every centroid, and positions are arc lengths") {
  std::vector<Point> p;
  for (int k = 0; k < 9; ++k) p.emplace_back(40.0 * k, 30.0 * std::sin(0.6 * k));
  const FittedPath f = fit_path(p, false, {});
  CHECK(f.kind_ == ArrangementKind::kCurvilinear);
  REQUIRE(f.path_.size() == p.size() - 1);
  for (std::size_t k = 0; k < p.size(); ++k) {
    CHECK(Geom::distance(f.path_.pointAt(double(k)), p[k]) < 1e-9);
    if (k > 0) CHECK(f.positions_[k] - f.positions_[k - 1] >= Geom::distance(p[k], p[k - 1]) - 1e-9);
  }
  CHECK(f.positions_.back() == Approx(path_length(f.path_)).epsilon(1e-4));
}

TEST_CASE("phantoms pair reflected elements, not glide-reflected ones (§4.5)") {
  using namespace vecsym::test;
  Elements elements;
  // Pairs across the x axis; then a left row alone shifted half a step (alternate leaves).
  std::vector<Pose> poses;
  for (int k = 0; k < 4; ++k) {
    poses.push_back({Point(100.0 * k, 30.0), 40.0, 1.0, false});
    poses.push_back({Point(100.0 * k, -30.0), -40.0, 1.0, true});
  }
  add_class(elements, poses, 30.0);
  auto phantoms = mirrored_phantoms(elements, elements.classes_[0], {}, 10);
  REQUIRE(phantoms.size() == 4);
  for (const Item& ph : phantoms) {
    CHECK(std::abs(ph.centroid_.y()) < 1e-9);
    CHECK(ph.size_ == Approx(60.0));
    CHECK(ph.elements_[0] / 2 == ph.elements_[1] / 2);  // the pair across the axis
  }
  Elements alternate;
  poses.clear();
  for (int k = 0; k < 4; ++k) {
    poses.push_back({Point(100.0 * k, 30.0), 40.0, 1.0, false});
    poses.push_back({Point(100.0 * k + 50.0, -30.0), -40.0, 1.0, true});
  }
  add_class(alternate, poses, 30.0);
  CHECK(mirrored_phantoms(alternate, alternate.classes_[0], {}, 10).empty());
}

TEST_CASE("Eq. 5: paths side by side at a steady distance are similar") {
  std::vector<Point> p, q, far, crossing;
  for (int k = 0; k < 8; ++k) {
    const double x = 40.0 * k;
    p.emplace_back(x, 20.0 * std::sin(0.01 * x * 6));
    q.emplace_back(x + 20.0, 20.0 * std::sin(0.01 * (x + 20.0) * 6));
    far.emplace_back(x, 300.0);
    crossing.emplace_back(x + 20.0, 5.0 * k);
  }
  CHECK(path_dissimilarity(p, q, 40.0) < 0.1);
  CHECK(std::isinf(path_dissimilarity(p, far, 40.0)));
  CHECK(path_dissimilarity(p, crossing, 40.0) > 0.1);
}
