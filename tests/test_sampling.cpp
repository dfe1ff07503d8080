/// Sampling (paper §4.1–4.2): curvature (Eq. 1), spacing, flags, invariance under rigid motion.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <2geom/bezier-curve.h>
#include <2geom/elliptical-arc.h>

#include "support/scene_builder.h"
#include "vecsym/sampling.h"

using namespace vecsym;
using vecsym::test::make_scene;
using vecsym::test::parse_path;

namespace {
/// Curvature by central finite differences of the curve's points (independent of Eq. 1's code).
double numeric_curvature(const Geom::Curve& c, double t) {
  const double h = 1e-4;
  const Point a = c.pointAt(t - h), b = c.pointAt(t), d = c.pointAt(t + h);
  const Point d1 = (d - a) / (2 * h), d2 = (d - 2 * b + a) / (h * h);
  return (d1[Geom::X] * d2[Geom::Y] - d1[Geom::Y] * d2[Geom::X]) / std::pow(Geom::L2(d1), 3);
}
}  // namespace

TEST_CASE("curvature of circles is 1/r, signed by direction", "[sampling]") {
  for (double r : {0.5, 3.0, 40.0}) {
    Geom::EllipticalArc arc(Point(r, 0), r, r, 0, false, true, Point(-r, 0));
    for (double t : {0.1, 0.5, 0.9}) CHECK(std::abs(curvature_at(arc, t)) == Approx(1 / r).epsilon(1e-9));
    // Sampling a full circle drawn as two arcs: every sample has |κ| = 1/r.
    const Geom::PathVector pv = parse_path("M " + std::to_string(r) + " 0 A " + std::to_string(r) + " " +
                                           std::to_string(r) + " 0 0 1 " + std::to_string(-r) + " 0 A " +
                                           std::to_string(r) + " " + std::to_string(r) + " 0 0 1 " +
                                           std::to_string(r) + " 0 Z");
    const Scene scene = make_scene({pv});
    const Samples s = sample(scene);
    REQUIRE(s.size() > 50);
    for (std::size_t i = 0; i < s.size(); ++i) {
      CHECK(s.curvature_[i] == Approx(1 / r).epsilon(1e-6));
      CHECK((s.flags_[i] & kCornerFlag) == 0);
      // Normal points to the centre for a positively curved (left-turning) circle.
      CHECK(Geom::dot(s.normal(i), -s.point(i) / r) == Approx(1.0).epsilon(1e-6));
    }
  }
}

TEST_CASE("curvature of Béziers matches finite differences", "[sampling]") {
  Geom::CubicBezier c(Point(0, 0), Point(10, 30), Point(40, -20), Point(50, 10));
  Geom::QuadraticBezier q(Point(0, 0), Point(20, 40), Point(50, 0));
  for (double t = 0.05; t < 1; t += 0.1) {
    CHECK(curvature_at(c, t) == Approx(numeric_curvature(c, t)).epsilon(1e-4));
    CHECK(curvature_at(q, t) == Approx(numeric_curvature(q, t)).epsilon(1e-4));
  }
  Geom::LineSegment line(Point(0, 0), Point(3, 4));
  CHECK(curvature_at(line, 0.3) == 0.0);
}

TEST_CASE("samples are equally spaced, and corners carry samples and flags", "[sampling]") {
  const Scene scene = make_scene({parse_path("M 0 0 L 100 0 L 100 100 L 0 100 Z")});
  const Samples s = sample(scene);
  REQUIRE(s.runs_.size() == 1);
  CHECK(s.runs_[0].closed_);
  CHECK(s.spacing_ == Approx(0.01 * std::sqrt(2.0) * 100));
  CHECK(s.runs_[0].length_ == Approx(400));
  int corners = 0;
  double weight = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK((s.flags_[i] & kLineFlag));
    weight += s.weight_[i];
    if (s.flags_[i] & kCornerFlag) {
      ++corners;
      CHECK(s.turn_[i] == Approx(kPi / 2));
    }
  }
  CHECK(corners == 4);
  CHECK(weight == Approx(400));
  // Arc length grows by (nearly) d_s between neighbours.
  for (std::size_t i = 1; i < s.size(); ++i)
    CHECK(s.arclen_[i] - s.arclen_[i - 1] == Approx(s.spacing_).epsilon(0.05));
}

TEST_CASE("open paths include both ends, and neighbour() stops there", "[sampling]") {
  const Scene scene = make_scene({parse_path("M 0 0 C 30 50 70 50 100 0")});
  const Samples s = sample(scene);
  REQUIRE(s.size() > 10);
  CHECK(s.point(0) == Point(0, 0));
  CHECK(Geom::L2(s.point(s.size() - 1) - Point(100, 0)) < 1e-9);
  CHECK(s.neighbour(0, -1) == -1);
  CHECK(s.neighbour(s.size() - 1, 1) == -1);
  CHECK(s.neighbour(3, 2) == 5);
  Point mid;
  REQUIRE(s.point_along(3, 0.5 * (s.arclen_[4] - s.arclen_[3]), mid));
  CHECK(Geom::L2(mid - (s.point(3) + s.point(4)) / 2) < 0.05 * s.spacing_);
}

TEST_CASE("sampling is invariant under rigid motion and start point", "[sampling]") {
  const std::string d = "M 0 0 C 20 -30 60 -10 80 20 C 90 50 40 70 20 60 Q 0 50 0 0 Z";
  const Geom::PathVector shape = parse_path(d);
  const Geom::PathVector frame = parse_path("M -300 -300 L 300 -300 L 300 300 L -300 300 Z");
  const Samples a = sample(make_scene({frame, shape}));
  for (double angle : {0.7, 2.1, -1.3}) {
    Geom::PathVector moved = shape * Geom::Rotate(angle) * Geom::Translate(13, -7);
    const Samples b = sample(make_scene({frame, moved}));
    REQUIRE(a.size() == b.size());
    std::vector<double> ka(a.curvature_.begin() + long(a.runs_[1].begin_), a.curvature_.end());
    std::vector<double> kb(b.curvature_.begin() + long(b.runs_[1].begin_), b.curvature_.end());
    std::sort(ka.begin(), ka.end());
    std::sort(kb.begin(), kb.end());
    for (std::size_t k = 0; k < ka.size(); ++k) CHECK(ka[k] == Approx(kb[k]).margin(1e-9).epsilon(1e-6));
    // The same shape, start point moved: corner positions decide the run start.
    std::vector<Point> pa, pb;
    for (std::size_t i = a.runs_[1].begin_; i < a.size(); ++i) pa.push_back(a.point(i) * Geom::Rotate(angle) * Geom::Translate(13, -7));
    for (std::size_t i = b.runs_[1].begin_; i < b.size(); ++i) pb.push_back(b.point(i));
    for (std::size_t k = 0; k < pa.size(); ++k) CHECK(Geom::L2(pa[k] - pb[k]) < 1e-6);
  }
}

TEST_CASE("sampling that copies recurring curves gives exactly the samples of a full pass", "[sampling]") {
  // Both scenes share the frame (so one size and spacing) and two curves, at other indices.
  const Geom::PathVector frame(Geom::Path(Geom::Rect(0, 0, 1000, 1000)));
  const Geom::PathVector wave = parse_path("M 100 500 C 200 300 300 700 400 500 S 600 300 700 500");
  const Geom::PathVector ring = parse_path("M 500 200 A 80 80 0 1 0 660 200 A 80 80 0 1 0 500 200 Z");
  const Scene before = make_scene({frame, wave, ring});
  const Scene now = make_scene({frame, parse_path("M 100 100 L 300 150 L 200 300"), ring, wave});
  const Samples earlier_samples = sample(before);
  const Samples full = sample(now);
  EarlierSamples earlier{&earlier_samples, {0, -1, 2, 1}};
  for (int threads : {1, 2}) {
    const Samples copied = sample(now, {}, threads, earlier);
    REQUIRE(copied.size() == full.size());
    CHECK(copied.x_ == full.x_);
    CHECK(copied.y_ == full.y_);
    CHECK(copied.nx_ == full.nx_);
    CHECK(copied.curvature_ == full.curvature_);
    CHECK(copied.curvature_slope_ == full.curvature_slope_);
    CHECK(copied.weight_ == full.weight_);
    CHECK(copied.arclen_ == full.arclen_);
    CHECK(copied.turn_ == full.turn_);
    CHECK(copied.out_y_ == full.out_y_);
    CHECK(copied.flags_ == full.flags_);
    CHECK(copied.run_ == full.run_);
    REQUIRE(copied.runs_.size() == full.runs_.size());
    for (std::size_t r = 0; r < full.runs_.size(); ++r) {
      CHECK(copied.runs_[r].begin_ == full.runs_[r].begin_);
      CHECK(copied.runs_[r].end_ == full.runs_[r].end_);
      CHECK(copied.runs_[r].curve_ == full.runs_[r].curve_);
      CHECK(copied.runs_[r].closed_ == full.runs_[r].closed_);
      CHECK(copied.runs_[r].length_ == full.runs_[r].length_);
    }
  }
  // The runs really are copied: a mark in the earlier samples comes through, on its curve only.
  Samples marked = earlier_samples;
  for (double& w : marked.weight_) w += 1.0;
  const Samples copied = sample(now, {}, 1, EarlierSamples{&marked, earlier.run_of_curve_});
  for (std::size_t r = 0; r < full.runs_.size(); ++r)
    for (std::size_t k = full.runs_[r].begin_; k < full.runs_[r].end_; ++k)
      CHECK((copied.weight_[k] != full.weight_[k]) == (full.runs_[r].curve_ != 1));
}

TEST_CASE("Along gives point_along's points bit for bit, query after query", "[sampling]") {
  const Scene scene = make_scene({parse_path("M 100 500 C 200 300 300 700 400 500 S 600 300 700 500"),
                                  parse_path("M 500 200 A 80 80 0 1 0 660 200 A 80 80 0 1 0 500 200 Z"),
                                  parse_path("M 100 100 L 300 150 L 200 300 Z")});
  const Samples s = sample(scene);
  REQUIRE(s.runs_.size() == 3);
  for (const SampleRun& run : s.runs_)
    for (std::size_t i = run.begin_; i < run.end_; i += 3) {
      Samples::Along along(s, i);
      // Offsets that stay in a piece, step to the next, jump, wrap and fall off an open run.
      for (double offset : {0.0, 0.1, 0.2, -0.3, 1.7, 1.75, -2.5, 40.0, -40.0, 1e4, -1e4, 0.05}) {
        const double x = offset * s.spacing_;
        Point expected, got;
        const bool ok = s.point_along(i, x, expected);
        REQUIRE(along.at(x, got) == ok);
        if (ok) CHECK((got[Geom::X] == expected[Geom::X] && got[Geom::Y] == expected[Geom::Y]));
      }
    }
}
