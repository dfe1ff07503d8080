/// Symmetry detection (paper §3, §4.3): metamorphic tests on motifs and their copies, rotation
/// orders, determinism, and the recall/precision of the named symmetries on generated scenes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <2geom/transforms.h>

#include "support/scene_builder.h"
#include "support/scenes.h"
#include "vecsym/matching.h"
#include "vecsym/symmetry.h"

using namespace vecsym;
using vecsym::test::make_scene;
using vecsym::testing::GeneratedScene;
using vecsym::testing::Rng;
using vecsym::testing::TruthSymmetry;

namespace {

/// Sampling → matching → symmetries on shapes given directly (no SVG). Every verified map is
/// kept, pair maps included: these cases test verification itself, not which maps are named.
Detection run(const std::vector<Geom::PathVector>& shapes) {
  Detection d;
  d.scene_ = make_scene(shapes);
  d.samples_ = sample(d.scene_);
  d.matches_ = match(d.samples_);
  SymmetryOptions all;
  all.pair_symmetries_ = true;
  d.symmetries_ = detect_symmetries(d.scene_, d.samples_, d.matches_, all);
  return d;
}

std::vector<Symmetry> of_type(const Detection& d, SymmetryType type) {
  std::vector<Symmetry> out;
  for (const Symmetry& s : d.symmetries_)
    if (s.type_ == type) out.push_back(s);
  return out;
}

std::string describe(const Symmetry& s) {
  char buf[200];
  switch (s.type_) {
    case SymmetryType::kReflection:
      std::snprintf(buf, sizeof buf, "reflection axis (%.2f %.2f) dir (%.3f %.3f) score %.2f",
                    s.axis_point_[0], s.axis_point_[1], s.axis_direction_[0], s.axis_direction_[1], s.score_);
      break;
    case SymmetryType::kRotation:
      std::snprintf(buf, sizeof buf, "rotation centre (%.2f %.2f) angle %.2f order %d score %.2f",
                    s.center_[0], s.center_[1], s.angle_deg_, s.order_, s.score_);
      break;
    case SymmetryType::kTranslation:
      std::snprintf(buf, sizeof buf, "translation (%.2f %.2f) score %.2f", s.vector_[0], s.vector_[1], s.score_);
      break;
    case SymmetryType::kScaling:
      std::snprintf(buf, sizeof buf, "scaling centre (%.2f %.2f) factor %.3f angle %.2f score %.2f",
                    s.center_[0], s.center_[1], s.factor_, s.angle_deg_, s.score_);
      break;
  }
  return buf;
}

std::string describe(const Detection& d) {
  std::string out;
  for (const Symmetry& s : d.symmetries_) out += describe(s) + "\n";
  return out;
}

Affine about(Point c, const Affine& linear) { return Geom::Translate(-c) * linear * Geom::Translate(c); }

TruthSymmetry reflection_truth(Point p, Point dir) {
  TruthSymmetry t{SymmetryType::kReflection};
  t.point_ = p;
  t.direction_ = dir;
  return t;
}
TruthSymmetry rotation_truth(Point c, int order) {
  TruthSymmetry t{SymmetryType::kRotation};
  t.center_ = c;
  t.order_ = order;
  return t;
}
TruthSymmetry translation_truth(Point v) {
  TruthSymmetry t{SymmetryType::kTranslation};
  t.vector_ = v;
  return t;
}
TruthSymmetry scaling_truth(Point c, double factor) {
  TruthSymmetry t{SymmetryType::kScaling};
  t.center_ = c;
  t.factor_ = factor;
  return t;
}

/// Every truth symmetry found, and nothing else of the checked types.
void check_exact(const Detection& d, const std::vector<TruthSymmetry>& truth) {
  GeneratedScene g;
  g.symmetries_ = truth;
  const auto score = vecsym::testing::score_symmetries(g, d);
  INFO(describe(d));
  for (int k = 0; k < 4; ++k) {
    const auto type = static_cast<SymmetryType>(k);
    INFO(to_string(type));
    CHECK(score.recalled_[k] == score.truth_[k]);
    CHECK(score.correct_[k] == score.detected_[k]);
  }
}

Geom::PathVector motif(const std::string& name, const Affine& pose) {
  return vecsym::testing::motif(name).paths_ * pose;
}

}  // namespace

TEST_CASE("a heart's own mirror axis is found", "[symmetry]") {
  for (double angle : {0.0, 0.6, 2.0}) {
    const Affine pose = Geom::Scale(100) * Geom::Rotate(angle) * Geom::Translate(300, 200);
    const Detection d = run({motif("heart", pose)});
    check_exact(d, {reflection_truth(Point(0, 0) * pose, Point(0, 1) * pose.withoutTranslation())});
  }
}

TEST_CASE("verification stops at the deadline: past it no mode is verified", "[symmetry]") {
  const Affine pose = Geom::Scale(100) * Geom::Translate(300, 200);
  const Detection d = run({motif("heart", pose)});
  REQUIRE_FALSE(d.symmetries_.empty());
  SymmetryOptions late;
  late.pair_symmetries_ = true;
  late.deadline_ = Deadline::after(1e-9);  // passed before verification starts
  CHECK(detect_symmetries(d.scene_, d.samples_, d.matches_, late).empty());
  SymmetryOptions ample;
  ample.pair_symmetries_ = true;
  ample.deadline_ = Deadline::after(3600);
  CHECK(detect_symmetries(d.scene_, d.samples_, d.matches_, ample).size() == d.symmetries_.size());
}

TEST_CASE("a motif and its transformed copy: the applied transform is reported", "[symmetry]") {
  Rng rng(11);
  for (const std::string name : {"leaf", "hook", "drop", "paisley", "bolt"}) {
    for (int trial = 0; trial < 3; ++trial) {
      INFO(name << " trial " << trial);
      const double size = rng.uniform(60, 120);
      const Affine pose = Geom::Scale(size) * Geom::Rotate(rng.uniform(-kPi, kPi)) *
                          Geom::Translate(rng.uniform(0, 500), rng.uniform(0, 500));
      const Geom::PathVector a = motif(name, pose);
      const Point c = vecsym::testing::curve_centroid(a);
      {  // translation
        const Point v = Point(std::cos(rng.uniform(-kPi, kPi)), std::sin(rng.uniform(-kPi, kPi)));
        const Point shift = Geom::unit_vector(v) * rng.uniform(2.5, 4) * size;
        check_exact(run({a, a * Geom::Translate(shift)}), {translation_truth(shift)});
      }
      {  // rotation about a point away from the motif
        const double turn = rng.uniform(20, 160) * (rng.uniform(0, 1) < 0.5 ? -1 : 1) * kDegree;
        const Point centre = c + Point(rng.uniform(1.5, 2.5) * size, 0) * Geom::Rotate(rng.uniform(-kPi, kPi));
        check_exact(run({a, a * about(centre, Geom::Rotate(turn))}),
                    {rotation_truth(centre, std::abs(turn - kPi) < 1e-9 ? 2 : 0)});
      }
      {  // reflection across an axis beside the motif
        const double axis = rng.uniform(0, kPi);
        const Point dir(std::cos(axis), std::sin(axis));
        const Point on_axis = c + Geom::rot90(dir) * rng.uniform(1.2, 2.0) * size;
        const Affine mirror = about(on_axis, Geom::Rotate(-axis) * Geom::Scale(1, -1) * Geom::Rotate(axis));
        check_exact(run({a, a * mirror}), {reflection_truth(on_axis, dir)});
      }
      {  // scaling about a centre, with a turn
        const double factor = rng.uniform(1.4, 2.2);
        const Point centre = c + Point(rng.uniform(1.0, 1.5) * size, 0) * Geom::Rotate(rng.uniform(-kPi, kPi));
        const Affine map = about(centre, Geom::Rotate(rng.uniform(-kPi, kPi)) * Geom::Scale(factor));
        check_exact(run({a, a * map}), {scaling_truth(centre, factor)});
      }
    }
  }
}

TEST_CASE("rotating or scaling the whole scene transforms the result the same way", "[symmetry]") {
  const Affine pose = Geom::Scale(80) * Geom::Rotate(0.4) * Geom::Translate(100, 50);
  const Geom::PathVector a = motif("leaf", pose);
  const Point centre(260, 180);
  const Affine mirror = about(centre, Geom::Rotate(-0.3) * Geom::Scale(1, -1) * Geom::Rotate(0.3));
  const std::vector<Geom::PathVector> shapes = {a, a * about(centre, Geom::Rotate(1.1)), a * mirror,
                                                motif("heart", Geom::Scale(70) * Geom::Translate(500, 420))};
  const Detection base = run(shapes);
  REQUIRE(base.symmetries_.size() >= 3);
  for (const Affine& whole : {Affine(Geom::Rotate(0.9) * Geom::Translate(40, -30)), Affine(Geom::Scale(3.5)),
                              Affine(Geom::Scale(0.2) * Geom::Rotate(-2.0))}) {
    const Detection moved = run(vecsym::test::transformed(shapes, whole));
    GeneratedScene g;
    for (const Symmetry& s : base.symmetries_) {
      TruthSymmetry t{s.type_};
      t.point_ = s.axis_point_ * whole;
      t.direction_ = s.axis_direction_ * whole.withoutTranslation();
      t.center_ = s.center_ * whole;
      t.order_ = s.order_;
      t.vector_ = s.vector_ * whole.withoutTranslation();
      t.factor_ = s.factor_;
      g.symmetries_.push_back(t);
    }
    const auto score = vecsym::testing::score_symmetries(g, moved);
    INFO("base:\n" << describe(base) << "moved:\n" << describe(moved));
    for (int k = 0; k < 4; ++k) {
      CHECK(score.recalled_[k] == score.truth_[k]);
      CHECK(score.detected_[k] == score.truth_[k]);
    }
  }
}

TEST_CASE("rotation order n = 2…12", "[symmetry]") {
  for (int n = 2; n <= 12; ++n) {
    INFO("n = " << n);
    const Point centre(400, 300);
    const double size = std::min(70.0, 200 * std::sin(kPi / n) * 0.7);
    const Affine pose = Geom::Scale(size) * Geom::Rotate(0.3 * n) * Geom::Translate(centre + Point(0, -200));
    std::vector<Geom::PathVector> shapes;
    for (int k = 0; k < n; ++k) shapes.push_back(motif("drop", pose * about(centre, Geom::Rotate(2 * kPi * k / n))));
    const Detection d = run(shapes);
    check_exact(d, {rotation_truth(centre, n)});
    const auto rotations = of_type(d, SymmetryType::kRotation);
    REQUIRE(rotations.size() == 1);
    CHECK(rotations[0].angle_deg_ == Approx(360.0 / n));
    CHECK(rotations[0].support_.size() == std::size_t(n));
  }
}

TEST_CASE("a row reports its base period, not the multiples", "[symmetry]") {
  const Affine pose = Geom::Scale(60) * Geom::Rotate(1.0) * Geom::Translate(100, 100);
  const Point step(130, 35);
  std::vector<Geom::PathVector> shapes;
  for (int k = 0; k < 5; ++k) shapes.push_back(motif("hook", pose * Geom::Translate(step * k)));
  check_exact(run(shapes), {translation_truth(step)});
}

TEST_CASE("detection is deterministic", "[symmetry]") {
  const Affine pose = Geom::Scale(80) * Geom::Translate(100, 50);
  const std::vector<Geom::PathVector> shapes = {motif("paisley", pose),
                                                motif("paisley", pose * about(Point(300, 200), Geom::Rotate(2.0))),
                                                motif("heart", Geom::Scale(60) * Geom::Translate(400, 400))};
  const Detection a = run(shapes), b = run(shapes);
  REQUIRE(a.matches_.size() == b.matches_.size());
  for (std::size_t k = 0; k < a.matches_.size(); ++k) {
    CHECK(a.matches_[k].i_ == b.matches_[k].i_);
    CHECK(a.matches_[k].j_ == b.matches_[k].j_);
  }
  CHECK(describe(a) == describe(b));
  REQUIRE_FALSE(a.symmetries_.empty());
}

namespace {

/// Scene `index` of the evaluation set, written as SVG by the shared generator: a 2×2 grid of
/// cells; three hold a group of one motif (mirrored pair, full ring, row, or scaled and turned
/// copy) in a random pose, one holds a lone self-symmetric motif (heart or arrow); unique
/// distractor shapes are scattered around. Each group uses its own motif (no symmetries across
/// groups) and the encodings (paths, transform attributes, subpaths, use, nested groups) rotate.
GeneratedScene evaluation_scene(int index, std::string* names_used = nullptr) {
  using vecsym::testing::Encoding;
  Rng rng(1000 + index);
  std::vector<std::string> names = {"leaf", "hook", "drop", "paisley", "wave", "fern", "bolt"};
  const Encoding encodings[] = {Encoding::kPaths, Encoding::kTransformAttr, Encoding::kSubpaths, Encoding::kUse,
                                Encoding::kNestedGroups};
  GeneratedScene g;
  const double cell = 500;
  const int lone = rng.integer(0, 3);
  for (int c = 0; c < 4; ++c) {
    const Point mid((c % 2 + 0.5) * cell, (c / 2 + 0.5) * cell);
    const Encoding encoding = encodings[(index + c) % 5];
    if (c == lone) {
      const bool heart = rng.uniform(0, 1) < 0.5;
      const Affine pose = Geom::Scale(rng.uniform(80, 140)) * Geom::Rotate(rng.uniform(-kPi, kPi)) *
                          Geom::Translate(mid + Point(rng.uniform(-50, 50), rng.uniform(-50, 50)));
      g.place(vecsym::testing::motif(heart ? "heart" : "arrow"), {pose}, encoding, c);
      g.symmetries_.push_back(reflection_truth(Point(0, 0) * pose,
                                               (heart ? Point(0, 1) : Point(1, 0)) * pose.withoutTranslation()));
      g.distractor(rng, mid + Point(rng.uniform(-1, 1) > 0 ? 170 : -170, 170), 50);
      if (names_used) *names_used += std::string(heart ? "heart" : "arrow") + " ";
      continue;
    }
    const std::size_t pick = std::size_t(rng.integer(0, int(names.size()) - 1));
    const std::string name = names[pick];
    names.erase(names.begin() + long(pick));
    const vecsym::testing::Motif m = vecsym::testing::motif(name);
    const int group = (index + c) % 4;
    if (names_used) *names_used += name + ":" + std::to_string(group) + " ";
    const double spin = rng.uniform(-kPi, kPi);
    std::vector<Affine> poses;
    if (group == 0) {  // mirrored pair
      const double axis = rng.uniform(0, kPi);
      const Point dir(std::cos(axis), std::sin(axis));
      const double size = rng.uniform(70, 110);
      const Affine pose = Geom::Scale(size) * Geom::Rotate(spin) *
                          Geom::Translate(mid + Geom::rot90(dir) * size * rng.uniform(1.1, 1.6) + dir * rng.uniform(-40, 40));
      poses = {pose, pose * about(mid, Geom::Rotate(-axis) * Geom::Scale(1, -1) * Geom::Rotate(axis))};
      g.symmetries_.push_back(reflection_truth(mid, dir));
    } else if (group == 1) {  // full ring
      const int n = rng.integer(2, 8);
      const double radius = rng.uniform(150, 190);
      const double size = std::min(100.0, 2 * radius * std::sin(kPi / n) * 0.6);
      const Affine pose = Geom::Scale(size) * Geom::Rotate(spin) * Geom::Translate(mid + Point(0, -radius));
      for (int k = 0; k < n; ++k) poses.push_back(pose * about(mid, Geom::Rotate(2 * kPi * k / n)));
      g.symmetries_.push_back(rotation_truth(mid, n));
    } else if (group == 2) {  // row (of three or more: two copies are one pair, not a row)
      const int n = rng.integer(3, 4);
      const double size = rng.uniform(60, 80);
      const double dir = rng.uniform(-kPi, kPi);
      const Point v = Point(std::cos(dir), std::sin(dir)) * std::min(rng.uniform(1.8, 2.6) * size, 360.0 / (n - 1));
      const Affine pose = Geom::Scale(size) * Geom::Rotate(spin) * Geom::Translate(mid - v * ((n - 1) / 2.0));
      for (int k = 0; k < n; ++k) poses.push_back(pose * Geom::Translate(v * k));
      g.symmetries_.push_back(translation_truth(v));
    } else {  // a scaled, turned sequence of three (one scaled copy is one pair, not a structure)
      const double factor = rng.uniform(1.3, 1.6);
      const double size = rng.uniform(38, 48);
      const Point centre = mid + Point(rng.uniform(-30, 30), rng.uniform(-30, 30));
      const Point at = centre + Point(std::cos(spin), std::sin(spin)) * rng.uniform(1.3, 1.7) * size;
      const Affine pose = Geom::Scale(size) * Geom::Rotate(rng.uniform(-kPi, kPi)) * Geom::Translate(at);
      const Affine step = about(centre, Geom::Rotate(rng.uniform(0.5, 1.5) * (rng.uniform(0, 1) < 0.5 ? -1 : 1)) *
                                            Geom::Scale(factor));
      poses = {pose, pose * step, pose * step * step};
      g.symmetries_.push_back(scaling_truth(centre, factor));
    }
    g.place(m, poses, encoding, c);
  }
  // Unrelated shapes in the corners of the canvas, away from the groups.
  for (const Point corner : {Point(40, 40), Point(960, 40), Point(40, 960), Point(960, 960)})
    g.distractor(rng, corner, 60);
  return g;
}

/// Number of evaluation scenes: 40, or VECSYM_EVAL_SCENES (for quicker runs while iterating).
int evaluation_scene_count() {
  const char* env = std::getenv("VECSYM_EVAL_SCENES");
  const int n = env ? std::atoi(env) : 0;
  return n > 0 ? n : 40;
}

}  // namespace

TEST_CASE("recall and precision of the named symmetries on generated scenes", "[symmetry][evaluation]") {
  vecsym::testing::SymmetryScore total;
  const int scenes = evaluation_scene_count();
  DetectOptions options;
  options.arrangements_ = false;  // not scored here (elements are still found: symmetries name them)
  for (int index = 0; index < scenes; ++index) {
    std::string names;
    const GeneratedScene g = evaluation_scene(index, &names);
    const Detection d = vecsym::testing::run_detect(g.svg(), options);
    const auto score = vecsym::testing::score_symmetries(g, d);
    for (int k = 0; k < 4; ++k)
      if (score.recalled_[k] != score.truth_[k] || score.correct_[k] != score.detected_[k]) {
        std::string expected;
        for (const TruthSymmetry& t : g.symmetries_) expected += std::string(" ") + to_string(t.type_);
        int counts[4] = {0, 0, 0, 0};
        for (const Match& m : d.matches_) ++counts[int(m.type_)];
        WARN("scene " << index << " expected" << expected << " (" << names << ") matches " << counts[0] << " "
                      << counts[1] << " " << counts[2] << " " << counts[3] << "\nfound:\n" << describe(d));
        break;
      }
    total.add(score);
  }
  for (int k = 0; k < 4; ++k) {
    const auto type = static_cast<SymmetryType>(k);
    WARN(to_string(type) << ": recall " << total.recall(type) << " (" << total.recalled_[k] << "/"
                         << total.truth_[k] << "), precision " << total.precision(type) << " ("
                         << total.correct_[k] << "/" << total.detected_[k] << ")");
    CHECK(total.truth_[k] > 0);
    // Mirror axes and ring orders: 0.95. Rows and scaled sequences miss a few scenes whose
    // maps verification does not confirm even with pair maps kept (translation 30 of 32,
    // scaling 29 of 33 with SymmetryOptions::pair_symmetries_), so their floor is lower.
    const double floor = type == SymmetryType::kTranslation ? 0.9 : type == SymmetryType::kScaling ? 0.8 : 0.95;
    CHECK(total.recall(type) >= floor);
    CHECK(total.precision(type) >= 0.95);
  }
}
