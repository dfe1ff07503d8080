/// The symmetries a designer would name (symmetry_structure.cpp): kinds, elements, coverage,
/// pair maps left out, a class's own symmetries once, D_n, orders of any n, through the whole
/// pipeline on generated SVG with known truth.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <2geom/transforms.h>

#include "support/scenes.h"
#include "support/star_polygon.h"
#include "vecsym/pipeline.h"
#include "vecsym/symmetry.h"

using namespace vecsym;
using vecsym::testing::Encoding;
using vecsym::testing::GeneratedScene;
using vecsym::testing::run_detect;
using vecsym::testing::star_svg;

namespace {

Affine about(Point c, const Affine& linear) { return Geom::Translate(-c) * linear * Geom::Translate(c); }

std::string describe(const Detection& d) {
  std::string out;
  char buf[240];
  for (const Symmetry& s : d.symmetries_) {
    std::snprintf(buf, sizeof buf,
                  "%s %s elements %zu coverage %.3f order %d dihedral %d class %ld angle %.2f centre (%.1f %.1f) "
                  "score %.2f\n",
                  to_string(s.type_), to_string(s.kind_), s.elements_.size(), s.coverage_, s.order_,
                  s.dihedral_, s.class_, s.angle_deg_, s.center_[0], s.center_[1], s.score_);
    out += buf;
  }
  return out;
}

int count(const Detection& d, SymmetryType type) {
  int n = 0;
  for (const Symmetry& s : d.symmetries_) n += s.type_ == type;
  return n;
}

}  // namespace

TEST_CASE("a map between one pair of elements is not reported, and --pair-symmetries lists it",
          "[symmetry-structure]") {
  GeneratedScene g;
  const auto m = vecsym::testing::motif("hook");
  const Affine pose = Geom::Scale(90) * Geom::Translate(250, 300);
  g.place(m, {pose, pose * about(Point(500, 500), Geom::Rotate(1.1)) * Geom::Translate(80, 40)}, Encoding::kPaths, 0);
  const Detection d = run_detect(g.svg());
  INFO(describe(d));
  CHECK(d.symmetries_.empty());
  DetectOptions pairs;
  pairs.symmetry_.pair_symmetries_ = true;
  const Detection p = run_detect(g.svg(), pairs);
  INFO(describe(p));
  REQUIRE_FALSE(p.symmetries_.empty());
  for (const Symmetry& s : p.symmetries_) {
    CHECK(s.kind_ == SymmetryKind::kPair);
    CHECK(s.elements_.size() == 2);
  }
}

TEST_CASE("twelve leaves along a curve: no symmetry of a group", "[symmetry-structure]") {
  GeneratedScene g;
  const auto curve = vecsym::testing::sine_curve(Point(60, 500), 880, 140, 1.2, 0.1);
  g.place(vecsym::testing::motif("leaf"), vecsym::testing::along(curve, 12, 20, 72, 40), Encoding::kPaths, 0);
  const Detection d = run_detect(g.svg());
  INFO(describe(d));
  CHECK(d.elements_.classes_.size() == 1);
  for (const Symmetry& s : d.symmetries_) CHECK(s.kind_ == SymmetryKind::kIntrinsic);
}

TEST_CASE("ten squares in a row: one translation, and the squares' own D4 once for their class",
          "[symmetry-structure]") {
  GeneratedScene g;
  vecsym::testing::Motif square;
  square.name_ = "square";
  square.paths_ = Geom::PathVector(Geom::Path(Geom::Rect(Point(-0.5, -0.5), Point(0.5, 0.5))));
  std::vector<Affine> poses;
  const Point step(85, 12);
  for (int k = 0; k < 10; ++k) poses.push_back(Geom::Scale(50) * Geom::Rotate(0.3) * Geom::Translate(Point(80, 300) + step * k));
  g.place(square, poses, Encoding::kPaths, 0);
  const Detection d = run_detect(g.svg());
  INFO(describe(d));
  REQUIRE(count(d, SymmetryType::kTranslation) == 1);
  CHECK(count(d, SymmetryType::kScaling) == 0);
  CHECK(count(d, SymmetryType::kReflection) == 0);  // the D4 rotation stands for the axes
  REQUIRE(count(d, SymmetryType::kRotation) == 1);
  for (const Symmetry& s : d.symmetries_) {
    if (s.type_ == SymmetryType::kTranslation) {
      CHECK(s.kind_ != SymmetryKind::kIntrinsic);  // a group, global when the row is the whole drawing
      CHECK(s.kind_ != SymmetryKind::kPair);
      CHECK(std::min(Geom::L2(s.vector_ - step), Geom::L2(s.vector_ + step)) < 2.0);
      CHECK(s.elements_.size() == 10);
    } else {
      CHECK(s.kind_ == SymmetryKind::kIntrinsic);
      CHECK(s.order_ == 4);
      CHECK(s.dihedral_ == 4);
      CHECK(s.class_ == 0);
      CHECK(s.elements_.size() == 10);
    }
  }
}

TEST_CASE("a ring of twelve: one rotation of order 12 over all of them, also with the scene turned",
          "[symmetry-structure]") {
  for (double spin : {0.0, 0.7}) {
    INFO("scene turned by " << spin);
    GeneratedScene g;
    const Point centre(500, 500);
    const Affine pose = Geom::Scale(60) * Geom::Translate(centre + Point(0, -300));
    std::vector<Affine> poses;
    for (int k = 0; k < 12; ++k) poses.push_back(pose * about(centre, Geom::Rotate(2 * kPi * k / 12 + spin)));
    g.place(vecsym::testing::motif("drop"), poses, Encoding::kUse, 0);
    const Detection d = run_detect(g.svg());
    INFO(describe(d));
    REQUIRE(d.symmetries_.size() == 1);
    const Symmetry& s = d.symmetries_[0];
    CHECK(s.type_ == SymmetryType::kRotation);
    CHECK(s.order_ == 12);
    CHECK(s.dihedral_ == 0);
    CHECK(Geom::L2(s.center_ - centre) < 2.0);
    CHECK(s.kind_ == SymmetryKind::kGlobal);
    CHECK(s.elements_.size() == 12);
    CHECK(s.coverage_ > 0.9);
  }
}

TEST_CASE("round figures: a ring of Bézier circles has no rotation; a clock face is order 12 with D_12",
          "[symmetry-structure]") {
  auto circle = [](double r) {
    const double k = 0.5522847 * r, x = 500, y = 500;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "<path d=\"M %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g Z\"/>",
                  x + r, y, x + r, y + k, x + k, y + r, x, y + r, x - k, y + r, x - r, y + k, x - r, y, x - r, y - k,
                  x - k, y - r, x, y - r, x + k, y - r, x + r, y - k, x + r, y);
    return std::string(buf);
  };
  auto svg = [](const std::string& body) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"1000\" viewBox=\"0 0 1000 1000\">"
           "<g style=\"fill:none;stroke:#000;stroke-width:2\">" + body + "</g></svg>";
  };
  const std::string ring = circle(200) + circle(185);
  std::string ticks;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * kPi * k / 12;
    char buf[160];
    std::snprintf(buf, sizeof buf, "<path d=\"M %.4f %.4f L %.4f %.4f\"/>", 500 + 150 * std::cos(a),
                  500 + 150 * std::sin(a), 500 + 175 * std::cos(a), 500 + 175 * std::sin(a));
    ticks += buf;
  }
  const Detection round = run_detect(svg(ring));
  INFO(describe(round));
  CHECK(count(round, SymmetryType::kRotation) == 0);
  const Detection clock = run_detect(svg(ring + ticks));
  INFO(describe(clock));
  REQUIRE(count(clock, SymmetryType::kRotation) == 1);
  for (const Symmetry& s : clock.symmetries_) {
    if (s.type_ != SymmetryType::kRotation) continue;
    CHECK(s.order_ == 12);
    CHECK(s.dihedral_ == 12);
    CHECK(Geom::L2(s.center_ - Point(500, 500)) < 1.0);
  }
}

TEST_CASE("regular polygons and star polygons: order N and its N axes as D_N, nothing else",
          "[symmetry-structure]") {
  using vecsym::testing::StarDrawing;
  struct Case { int n, k; StarDrawing drawing; };
  // Polygons up to N = 120, whose corners turn by 3° (within the tolerance of a circle but for
  // the corners); stars {N/k} with sharp spikes up to N = 120; as one path, as separate edges
  // (straight strokes: no curvature to match) and as clones.
  const Case cases[] = {
      {3, 1, StarDrawing::kOnePath},   {5, 2, StarDrawing::kOnePath},  {6, 1, StarDrawing::kClones},
      {8, 3, StarDrawing::kOnePath},   {12, 5, StarDrawing::kClones},  {25, 1, StarDrawing::kOnePath},
      {31, 7, StarDrawing::kOnePath},  {30, 1, StarDrawing::kClones},  {48, 17, StarDrawing::kClones},
      {61, 30, StarDrawing::kOnePath}, {97, 48, StarDrawing::kOnePath}, {120, 49, StarDrawing::kOnePath},
      {120, 59, StarDrawing::kOnePath}, {72, 1, StarDrawing::kOnePath}, {120, 1, StarDrawing::kOnePath},
      {4, 1, StarDrawing::kEdges},     {7, 3, StarDrawing::kEdges},    {36, 1, StarDrawing::kEdges},
      {97, 48, StarDrawing::kEdges},   {120, 1, StarDrawing::kEdges}};
  const char* const kDrawing[] = {"one path", "edges", "clones"};
  for (const Case& c : cases) {
    INFO("{" << c.n << "/" << c.k << "} as " << kDrawing[int(c.drawing)]);
    const auto start = std::chrono::steady_clock::now();
    const Detection d = run_detect(star_svg(c.n, c.k, Point(500, 500), 400, 0.2, c.drawing));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    WARN("{" << c.n << "/" << c.k << "} " << kDrawing[int(c.drawing)] << ": " << ms << " ms, "
             << d.symmetries_.size() << " symmetries");
    INFO(describe(d));
    REQUIRE(d.symmetries_.size() == 1);
    const Symmetry& s = d.symmetries_[0];
    CHECK(s.type_ == SymmetryType::kRotation);
    CHECK(s.order_ == c.n);
    CHECK(s.dihedral_ == c.n);
    CHECK(Geom::L2(s.center_ - Point(500, 500)) < 2.0);
  }
}

TEST_CASE("every symmetry says what it covers, and the list is sorted by coverage", "[symmetry-structure]") {
  GeneratedScene g;
  const Point centre(300, 300);
  const Affine pose = Geom::Scale(50) * Geom::Translate(centre + Point(0, -180));
  std::vector<Affine> ring;
  for (int k = 0; k < 6; ++k) ring.push_back(pose * about(centre, Geom::Rotate(2 * kPi * k / 6)));
  g.place(vecsym::testing::motif("paisley"), ring, Encoding::kPaths, 0);
  std::vector<Affine> row;
  for (int k = 0; k < 4; ++k) row.push_back(Geom::Scale(40) * Geom::Rotate(0.4) * Geom::Translate(Point(620, 700) + Point(90, 20) * k));
  g.place(vecsym::testing::motif("hook"), row, Encoding::kPaths, 1);
  g.place(vecsym::testing::motif("heart"), {Geom::Scale(90) * Geom::Translate(750, 250)}, Encoding::kPaths, 2);
  const Detection d = run_detect(g.svg());
  INFO(describe(d));
  REQUIRE(d.symmetries_.size() == 3);
  for (std::size_t k = 0; k < d.symmetries_.size(); ++k) {
    const Symmetry& s = d.symmetries_[k];
    CHECK(s.coverage_ > 0);
    CHECK(s.coverage_ <= 1);
    if (k > 0) CHECK(s.coverage_ <= d.symmetries_[k - 1].coverage_);
  }
  CHECK(d.symmetries_[0].type_ == SymmetryType::kRotation);
  CHECK(d.symmetries_[0].elements_.size() == 6);
  CHECK(d.symmetries_[0].kind_ == SymmetryKind::kGlobal);  // the ring is most of the art
  CHECK(count(d, SymmetryType::kTranslation) == 1);
  CHECK(count(d, SymmetryType::kReflection) == 1);
  for (const Symmetry& s : d.symmetries_)
    if (s.type_ == SymmetryType::kReflection) CHECK(s.kind_ == SymmetryKind::kIntrinsic);
}
