// Offset paths (paper §6, the T shapes): the path at a fixed offset from the centroids,
// estimated from the element frames; generated T-shape scenes through the whole pipeline.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "arrangement_limits.h"
#include "support/scenes_offset.h"
#include "support/synthetic_elements.h"

using namespace vecsym;
using namespace vecsym::arrangement_detail;

namespace {


/// Poses along y = a·sin(x/w) at equal arc length, centroids `offset` to the left of the curve,
/// each turned with the tangent (the motif's offset is along its own −y).
std::vector<test::Pose> offset_poses(double offset, int n, double spacing) {
  auto f = [](double t) { return Point(800 * t, 70 * std::sin(2 * kPi * t)); };
  std::vector<double> s;
  for (int k = 0; k < n; ++k) s.push_back(40 + spacing * k);
  std::vector<test::Pose> poses;
  for (const test::CurvePoint& c : test::along_curve(f, 0, 1, s)) {
    const Point u(std::cos(c.tangent_), std::sin(c.tangent_));
    poses.push_back({c.point_ + offset * Geom::rot90(u), c.tangent_ / kDegree, 1.0, false});
  }
  return poses;
}


}  // namespace

TEST_CASE("the path offset is recovered from the element frames (§6)") {
  Elements elements;
  const auto poses = offset_poses(60.0, 8, 100.0);
  test::add_class(elements, poses, 120.0);
  const auto d = path_offset(elements, elements.classes_[0], {});
  REQUIRE(d);
  // In the prototype's frame (the first element's own) d leads from its centroid back to the curve.
  const Point expected = -60.0 * Geom::rot90(Point::polar(poses[0].angle_deg_ * kDegree));
  CHECK(Geom::distance(*d, expected) < 3.0);
  for (std::size_t e = 0; e < elements.elements_.size(); ++e) {
    const Item item = offset_item(elements, elements.classes_[0], e, *d);
    CHECK(std::abs(item.centroid_.y() - 70 * std::sin(2 * kPi * item.centroid_.x() / 800)) < 3.0);
  }
}

TEST_CASE("no offset for rows, rings and centroids on their path") {
  ArrangementOptions options;
  Elements row;
  std::vector<test::Pose> poses;
  for (int k = 0; k < 8; ++k) poses.push_back({Point(100.0 * k, 50.0), 0.0, 1.0, false});
  test::add_class(row, poses, 120.0);
  CHECK_FALSE(path_offset(row, row.classes_[0], options));
  Elements ring;
  poses.clear();
  for (int k = 0; k < 10; ++k)
    poses.push_back({Point(300 * std::cos(0.2 * kPi * k), 300 * std::sin(0.2 * kPi * k)), 36.0 * k + 90, 1.0, false});
  test::add_class(ring, poses, 120.0);
  CHECK_FALSE(path_offset(ring, ring.classes_[0], options));
  Elements on_path;
  test::add_class(on_path, offset_poses(0.0, 8, 100.0), 120.0);
  CHECK_FALSE(path_offset(on_path, on_path.classes_[0], options));
}

TEST_CASE("elements offset from a bending path are one arrangement, its path the curve") {
  Elements elements;
  test::add_class(elements, offset_poses(70.0, 8, 100.0), 120.0);
  ArrangementOptions options;
  options.offset_paths_ = true;
  const auto found = find_arrangements(elements, options);
  REQUIRE(found.size() == 1);
  CHECK(found[0].elements_.size() == 8);
  for (double t = 0.1; t < found[0].path_.size(); t += 0.5) {
    const Point p = found[0].path_.pointAt(t);
    CHECK(std::abs(p.y() - 70 * std::sin(2 * kPi * p.x() / 800)) < 4.0);
  }
  options.offset_paths_ = false;
  for (const Arrangement& a : find_arrangements(elements, options)) CHECK(a.elements_.size() < 7);
}

TEST_CASE("T shapes offset by 1-2 sizes along bending curves and rings") {
  for (const char* name : {"offset-curve", "offset-ring"}) {
    const auto& c = testing::offset_category(name);
    const auto on = testing::run_category(c);
    std::printf("%-14s on: %d/%d recovered, %d false\n", name, on.recovered_, on.truth_, on.false_);
    INFO(name);
    CHECK(on.recall() >= 0.85);
    CHECK(on.false_ * 10 <= on.scenes_);
  }
}

TEST_CASE("T shapes along bending curves fail with offset paths off") {
  const auto& c = testing::offset_category("offset-curve");
  const auto off = testing::run_category(c, c.off_);
  std::printf("offset-curve off: %d/%d recovered\n", off.recovered_, off.truth_);
  CHECK(off.recall() < 0.5);
}
