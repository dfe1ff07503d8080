/// Periodic patterns (patterns.h; Liu, Collins & Tsin, PAMI 2004): tilings of an asymmetric motif
/// for each of the 17 wallpaper groups and the 7 frieze groups, written as Inkscape's Tiled Clones
/// writes them (the motif once in <defs>, one <use transform=…> per copy), run through the whole
/// pipeline; the group find_patterns names must be the one the tiling was built with. Also the
/// Inkscape examples that name their group (tesselation-P3, art-nouveau-P3, eastern-motive-P4G).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <2geom/transforms.h>

#include "support/scenes.h"
#include "vecsym/document.h"
#include "vecsym/patterns.h"

using namespace vecsym;
using vecsym::testing::Encoding;
using vecsym::testing::GeneratedScene;

namespace {

/// Rotation by `deg` about c (lib2geom maps compose left to right: p * A * B applies A first).
Affine rot(double deg, Point c = Point(0, 0)) { return Geom::Translate(-c) * Geom::Rotate(deg * kDegree) * Geom::Translate(c); }
/// Reflection across the line through c with direction angle `deg`, then a slide `glide` along it.
Affine mirror(double deg, Point c = Point(0, 0), double glide = 0) {
  return Geom::Translate(-c) * Geom::Rotate(-deg * kDegree) * Geom::Scale(1, -1) * Geom::Translate(glide, 0) *
         Geom::Rotate(deg * kDegree) * Geom::Translate(c);
}

/// A group by its lattice and one representative per coset of the translations (the orbit of the
/// motif within one cell), in cell units.
struct GroupSpec {
  std::string name_;
  Point a_, b_;             ///< lattice; b_ unused for friezes
  std::vector<Affine> reps_;
  bool frieze_ = false;
};

/// The representatives of ⟨r⟩·{I, m}: r^k and m followed by r^k.
std::vector<Affine> cyclic(int n, Point c = Point(0, 0)) {
  std::vector<Affine> out;
  for (int k = 0; k < n; ++k) out.push_back(rot(360.0 * k / n, c));
  return out;
}
std::vector<Affine> dihedral(int n, const Affine& m) {
  std::vector<Affine> out = cyclic(n);
  for (int k = 0; k < n; ++k) out.push_back(m * rot(360.0 * k / n));
  return out;
}

std::vector<GroupSpec> wallpaper_groups() {
  const Point x(1, 0), oblique(0.3, 0.85), rect(0, 0.8), centred(0.5, 0.75), square(0, 1);
  const Point hex(0.5, std::sqrt(3.0) / 2);
  const Affine id = Affine::identity();
  const Affine vertical = mirror(90);  // axis x = 0
  return {
      {"p1", x, oblique, {id}},
      {"p2", x, oblique, {id, rot(180)}},
      {"pm", x, rect, {id, vertical}},
      {"pg", x, rect, {id, mirror(90, Point(0, 0), 0.4)}},  // glide by half of b along x = 0
      {"cm", x, centred, {id, vertical}},
      {"pmm", x, rect, {id, vertical, mirror(0), rot(180)}},
      // pmg: mirrors x = 0 (mod 1/2), 2-fold centres at (1/4, 0) off them, glides along y = 0.
      {"pmg", x, rect, {id, vertical, rot(180, Point(0.25, 0)), vertical * rot(180, Point(0.25, 0))}},
      // pgg: 2-fold centre at the origin, glide axes x = 1/4 and y = −1/4 (no mirrors).
      {"pgg", x, rect, {id, rot(180), mirror(90, Point(0.25, 0), 0.4), mirror(90, Point(0.25, 0), 0.4) * rot(180)}},
      {"cmm", x, centred, {id, vertical, mirror(0), rot(180)}},
      {"p4", x, square, cyclic(4)},
      {"p4m", x, square, dihedral(4, vertical)},
      // p4g: 4-fold centres at the origin and (1/2, 1/2); mirrors x + y = 1/2 through the 2-fold
      // centres only.
      {"p4g", x, square, dihedral(4, mirror(135, Point(0.5, 0)))},
      {"p3", x, hex, cyclic(3)},
      // p3m1: every 3-fold centre (0, (a+b)/3, 2(a+b)/3) on a mirror: the axis through the origin at 30°.
      {"p3m1", x, hex, dihedral(3, mirror(30))},
      // p31m: the mirror along a (through the origin), the centres (a+b)/3, 2(a+b)/3 off every mirror.
      {"p31m", x, hex, dihedral(3, mirror(0))},
      {"p6", x, hex, cyclic(6)},
      {"p6m", x, hex, dihedral(6, mirror(0))},
  };
}

std::vector<GroupSpec> frieze_groups() {
  const Point x(1, 0), none(0, 0);
  const Affine id = Affine::identity();
  const Affine vertical = mirror(90), horizontal = mirror(0);
  return {
      {"p1", x, none, {id}, true},
      {"p11g", x, none, {id, mirror(0, Point(0, 0), 0.5)}, true},
      {"p1m1", x, none, {id, vertical}, true},
      {"p11m", x, none, {id, horizontal}, true},
      {"p2", x, none, {id, rot(180)}, true},
      {"p2mg", x, none, {id, vertical, rot(180, Point(0.25, 0)), vertical * rot(180, Point(0.25, 0))}, true},
      {"p2mm", x, none, {id, vertical, horizontal, rot(180)}, true},
  };
}

constexpr double kCell = 160.0;  ///< one lattice cell, px

/// The copies of the "leaf" motif tiling `spec` in cols × rows cells (rows = 1 for a frieze),
/// the first cell's corner at `corner` (px).
std::vector<Affine> tiling(const GroupSpec& spec, int cols, int rows, Point corner = Point(150, 200),
                           const std::string& motif = "leaf", double turn_deg = 0) {
  const std::size_t orbit = spec.reps_.size();
  // Smaller motifs for larger orbits, so that copies in one cell stay apart.
  const double size = orbit <= 2 ? 0.34 : orbit <= 4 ? 0.26 : orbit <= 6 ? 0.2 : orbit <= 8 ? 0.18 : 0.14;
  // The motif in a general position of the cell (on no axis, at no centre), turned 20°.
  const Point at = spec.frieze_ ? Point(0.3, 0.22) : orbit >= 6 ? Point(0.36, 0.12) : Point(0.3, 0.19);
  const Point centre = motif == "leaf" ? Point(0.5, 0) : Point(0, 0);  // the leaf spans x in [0, 1]
  const Affine base = Geom::Translate(-centre) * Geom::Scale(size) * Geom::Rotate(20 * kDegree) * Geom::Translate(at);
  std::vector<Affine> placed;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      for (const Affine& r : spec.reps_)
        placed.push_back(base * r * Geom::Translate(double(i) * spec.a_ + double(j) * spec.b_) * Geom::Scale(kCell) *
                         Geom::Rotate(turn_deg * kDegree) * Geom::Translate(corner));
  return placed;
}

std::string tiling_svg(const GroupSpec& spec, int cols, int rows, const std::string& motif = "leaf") {
  GeneratedScene g;
  g.place(testing::motif(motif), tiling(spec, cols, rows, Point(150, 200), motif), Encoding::kUse, 0);
  return g.svg();
}

struct Outcome {
  std::string found_;
  double measure_ = 0;           ///< the lattice's cell area (wallpaper) or period (frieze)
  std::size_t elements_ = 0;     ///< elements the pattern covers
  std::size_t all_elements_ = 0; ///< elements the detection found (the whole drawing is the pattern)
  bool translations_listed_ = false;  ///< every lattice translation reported is in symmetries_
  std::size_t translations_ = 0, copies_ = 0;
  double detect_ms_ = 0, patterns_ms_ = 0;
  std::string stages_;  ///< per-stage times and where the time limit stopped detection
};

/// Keep only the translations along the shortest one (a detector that reports one direction).
std::vector<Symmetry> one_direction(const std::vector<Symmetry>& symmetries) {
  Point shortest(0, 0);
  for (const Symmetry& s : symmetries)
    if (s.type_ == SymmetryType::kTranslation && (shortest == Point(0, 0) || Geom::L2(s.vector_) < Geom::L2(shortest)))
      shortest = s.vector_;
  std::vector<Symmetry> out;
  for (const Symmetry& s : symmetries)
    if (s.type_ != SymmetryType::kTranslation || std::abs(Geom::cross(s.vector_, shortest)) < 1e-3 * Geom::L2sq(shortest))
      out.push_back(s);
  return out;
}

/// `time_limit` < 0: the pipeline's default limit.
Outcome classify(const std::string& svg, std::size_t copies, bool only_one_direction = false, double time_limit = -1) {
  DetectOptions options;
  options.unwarping_ = false;
  options.threads_ = 1;
  if (time_limit >= 0) options.time_limit_ = time_limit;
  // VECSYM_PATTERN_TIME_LIMIT=seconds overrides the detection's limit (0: none), to measure.
  if (const char* limit = std::getenv("VECSYM_PATTERN_TIME_LIMIT")) options.time_limit_ = std::atof(limit);
  const auto t0 = std::chrono::steady_clock::now();
  const Detection d = testing::run_detect(svg, options);
  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<Symmetry> symmetries = only_one_direction ? one_direction(d.symmetries_) : d.symmetries_;
  const std::vector<Pattern> patterns = find_patterns(d.scene_, d.samples_, symmetries, d.elements_);
  const auto t2 = std::chrono::steady_clock::now();
  Outcome o;
  o.copies_ = copies;
  o.all_elements_ = d.elements_.elements_.size();
  for (const Symmetry& s : d.symmetries_) o.translations_ += s.type_ == SymmetryType::kTranslation;
  // The pattern covering the most elements is the drawing's.
  std::size_t best = 0;
  for (const Pattern& p : patterns)
    if (o.found_.empty() || p.elements_.size() > best) {
      o.found_ = (p.kind_ == PatternKind::kFrieze ? "frieze " : "wallpaper ") + p.group_;
      best = o.elements_ = p.elements_.size();
      o.measure_ = p.vectors_.size() == 2 ? std::abs(Geom::cross(p.vectors_[0], p.vectors_[1])) : Geom::L2(p.vectors_[0]);
      o.translations_listed_ = true;
      for (std::size_t i = 0; i < symmetries.size(); ++i)
        if (symmetries[i].type_ == SymmetryType::kTranslation &&
            std::find(p.symmetries_.begin(), p.symmetries_.end(), i) == p.symmetries_.end())
          o.translations_listed_ = false;
    }
  if (o.found_.empty()) o.found_ = "(none)";
  for (const auto& [stage, ms] : d.timing_ms_) o.stages_ += " " + stage + " " + std::to_string(long(ms)) + " ms";
  if (!d.stopped_at_.empty()) o.stages_ += "; stopped at " + d.stopped_at_;
  o.detect_ms_ = std::chrono::duration<double, std::milli>(t1 - t0).count();
  o.patterns_ms_ = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return o;
}

std::string row(const std::string& expected, const Outcome& o) {
  char line[256];
  std::snprintf(line, sizeof line, "%-15s %-15s %-5s copies %3zu transl %2zu detect %6.0f ms patterns %4.0f ms\n",
                expected.c_str(), o.found_.c_str(), o.found_ == expected ? "ok" : "WRONG", o.copies_,
                o.translations_, o.detect_ms_, o.patterns_ms_);
  return line;
}

/// VECSYM_PATTERN=name runs that group alone (to iterate on one).
bool selected(const std::string& name) {
  const char* only = std::getenv("VECSYM_PATTERN");
  return !only || name == only;
}

}  // namespace

/// Every wallpaper group tiled 4 × 4 with `motif`: the group named, and the primitive cell's
/// area; with `whole`, also every copy covered and every reported translation listed.
void check_wallpaper_groups(const std::string& motif, bool whole) {
  std::string table = "expected               found                        \n";
  int right = 0, total = 0;
  for (const GroupSpec& spec : wallpaper_groups()) {
    if (!selected(spec.name_)) continue;
    const Outcome o = classify(tiling_svg(spec, 4, 4, motif), 16 * spec.reps_.size());
    const std::string expected = "wallpaper " + spec.name_;
    table += row(expected, o);
    ++total;
    right += o.found_ == expected;
    INFO(spec.name_);
    CHECK(o.found_ == expected);
    CHECK(o.measure_ == Approx(std::abs(Geom::cross(spec.a_, spec.b_)) * kCell * kCell).epsilon(0.01));
    if (!whole) continue;
    CHECK(o.elements_ == o.all_elements_);
    CHECK(o.translations_listed_);
  }
  WARN(table << right << " of " << total << " wallpaper groups named right");
}

TEST_CASE("patterns: the 17 wallpaper groups of a tiled leaf") { check_wallpaper_groups("leaf", true); }

TEST_CASE("patterns: the 17 wallpaper groups of a tiled hook") { check_wallpaper_groups("hook", false); }

TEST_CASE("patterns: tilings turned by 30 degrees name the same groups") {
  std::string table;
  std::vector<GroupSpec> specs;
  for (const GroupSpec& g : wallpaper_groups())
    if (g.name_ == "pmg" || g.name_ == "cmm" || g.name_ == "p4g" || g.name_ == "p31m") specs.push_back(g);
  for (const GroupSpec& g : frieze_groups())
    if (g.name_ == "p11g" || g.name_ == "p2mg") specs.push_back(g);
  for (const GroupSpec& spec : specs) {
    if (!selected(spec.name_)) continue;
    GeneratedScene g;
    const int cols = spec.frieze_ ? 7 : 4, rows = spec.frieze_ ? 1 : 4;
    g.place(testing::motif("leaf"), tiling(spec, cols, rows, Point(500, 150), "leaf", 30), Encoding::kUse, 0);
    const Outcome o = classify(g.svg(), std::size_t(cols * rows) * spec.reps_.size());
    const std::string expected = (spec.frieze_ ? "frieze " : "wallpaper ") + spec.name_;
    table += row(expected, o);
    INFO(spec.name_);
    CHECK(o.found_ == expected);
  }
  WARN(table);
}

TEST_CASE("patterns: the 7 frieze groups of a tiled leaf") {
  std::string table = "expected               found                        \n";
  int right = 0, total = 0;
  for (const GroupSpec& spec : frieze_groups()) {
    if (!selected(spec.name_)) continue;
    const Outcome o = classify(tiling_svg(spec, 7, 1), 7 * spec.reps_.size());
    const std::string expected = "frieze " + spec.name_;
    table += row(expected, o);
    ++total;
    right += o.found_ == expected;
    INFO(spec.name_);
    CHECK(o.found_ == expected);
    CHECK(o.measure_ == Approx(kCell).epsilon(0.01));
    CHECK(o.elements_ == o.all_elements_);
    CHECK(o.translations_listed_);
  }
  WARN(table << right << " of " << total << " frieze groups named right");
}

TEST_CASE("patterns: translations reported along one direction only still make the wallpaper lattice") {
  std::string table;
  for (const GroupSpec& spec : wallpaper_groups()) {
    if (spec.name_ != "p1" && spec.name_ != "pmg" && spec.name_ != "cm" && spec.name_ != "p4g" && spec.name_ != "p31m") continue;
    if (!selected(spec.name_)) continue;
    const Outcome o = classify(tiling_svg(spec, 4, 4), 16 * spec.reps_.size(), true);
    table += row("wallpaper " + spec.name_, o);
    INFO(spec.name_);
    CHECK(o.found_ == "wallpaper " + spec.name_);
    CHECK(o.measure_ == Approx(std::abs(Geom::cross(spec.a_, spec.b_)) * kCell * kCell).epsilon(0.01));
  }
  WARN(table);
}

TEST_CASE("patterns: a wallpaper pattern and a frieze apart in one drawing are two patterns") {
  const GroupSpec p4 = wallpaper_groups()[9], p2mm = frieze_groups()[6];
  REQUIRE(p4.name_ == "p4");
  REQUIRE(p2mm.name_ == "p2mm");
  GeneratedScene g;
  g.place(testing::motif("leaf"), tiling(p4, 4, 4, Point(150, 150)), Encoding::kUse, 0);
  g.place(testing::motif("hook"), tiling(p2mm, 7, 1, Point(150, 1400)), Encoding::kUse, 1);
  DetectOptions options;
  options.unwarping_ = false;
  options.threads_ = 1;
  const Detection d = testing::run_detect(g.svg(), options);
  const std::vector<Pattern> patterns = find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_);
  std::vector<std::string> names;
  for (const Pattern& p : patterns) names.push_back(p.group_);
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"p2mm", "p4"});
  // Each covers its own elements only.
  if (patterns.size() == 2) {
    std::vector<std::size_t> both;
    std::set_intersection(patterns[0].elements_.begin(), patterns[0].elements_.end(), patterns[1].elements_.begin(),
                          patterns[1].elements_.end(), std::back_inserter(both));
    CHECK(both.empty());
  }
}

TEST_CASE("patterns: reported rotations and reflections are listed when they are group isometries") {
  const GroupSpec spec = wallpaper_groups()[11];  // p4g
  REQUIRE(spec.name_ == "p4g");
  DetectOptions options;
  options.unwarping_ = false;
  options.threads_ = 1;
  const Detection d = testing::run_detect(tiling_svg(spec, 4, 4), options);
  std::vector<Symmetry> symmetries = d.symmetries_;
  const Symmetry* translation = nullptr;
  for (const Symmetry& s : d.symmetries_)
    if (s.type_ == SymmetryType::kTranslation) translation = &s;
  REQUIRE(translation != nullptr);
  // Cell units → px, as tiling() places the copies.
  const Affine cell = Geom::Scale(kCell) * Geom::Translate(150, 200);
  auto reported = [&](SymmetryType type, const Affine& in_cell) {
    Symmetry s;
    s.type_ = type;
    s.transform_ = cell.inverse() * in_cell * cell;
    s.patch_a_ = translation->patch_a_;
    s.patch_b_ = translation->patch_b_;
    symmetries.push_back(s);
    return symmetries.size() - 1;
  };
  // p4g: 4-fold centres at lattice points, mirrors x + y = 1/2; glides (no mirrors) along y = 0
  // and no 4-fold centre at (1/4, 0).
  const std::size_t r90 = reported(SymmetryType::kRotation, rot(90));
  const std::size_t diagonal = reported(SymmetryType::kReflection, mirror(135, Point(0.5, 0)));
  const std::size_t off_centre = reported(SymmetryType::kRotation, rot(90, Point(0.25, 0)));
  const std::size_t side = reported(SymmetryType::kReflection, mirror(0));
  const std::vector<Pattern> patterns = find_patterns(d.scene_, d.samples_, symmetries, d.elements_);
  REQUIRE(patterns.size() == 1);
  const std::vector<std::size_t>& listed = patterns[0].symmetries_;
  auto has = [&](std::size_t i) { return std::find(listed.begin(), listed.end(), i) != listed.end(); };
  CHECK(has(r90));
  CHECK(has(diagonal));
  CHECK_FALSE(has(off_centre));
  CHECK_FALSE(has(side));
}

TEST_CASE("patterns: deterministic, and a passed deadline stops before the first candidate") {
  const GroupSpec spec = wallpaper_groups()[11];  // p4g
  REQUIRE(spec.name_ == "p4g");
  DetectOptions options;
  options.unwarping_ = false;
  options.threads_ = 1;
  const Detection d = testing::run_detect(tiling_svg(spec, 4, 4), options);
  const std::vector<Pattern> a = find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_);
  const std::vector<Pattern> b = find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_);
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a[0].group_ == b[0].group_);
  CHECK(a[0].vectors_ == b[0].vectors_);
  CHECK(a[0].origin_ == b[0].origin_);
  CHECK(a[0].elements_ == b[0].elements_);
  CHECK(a[0].symmetries_ == b[0].symmetries_);
  CHECK(std::is_sorted(a[0].elements_.begin(), a[0].elements_.end()));
  CHECK(std::is_sorted(a[0].symmetries_.begin(), a[0].symmetries_.end()));
  PatternOptions expired;
  expired.deadline_ = Deadline::after(1e-9);
  CHECK(find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_, expired).empty());
}

/// One of Inkscape's examples through the whole pipeline; `expected` as the file name says.
void inkscape_example(const std::string& file, const std::string& expected, double time_limit = -1) {
  const std::string path = "/usr/share/inkscape/examples/" + file;
  std::ifstream in(path);
  if (!in) {
    WARN("missing " << path);
    return;
  }
  std::stringstream text;
  text << in.rdbuf();
  const Outcome o = classify(text.str(), 0, false, time_limit);
  WARN(file + ": " + row(expected, o) + "  stages:" + o.stages_);
  CHECK(o.found_ == expected);
}

TEST_CASE("patterns: Inkscape's P3 examples") {
  if (selected("tesselation-P3.svg")) inkscape_example("tesselation-P3.svg", "wallpaper p3");
  if (selected("art-nouveau-P3.svg")) inkscape_example("art-nouveau-P3.svg", "wallpaper p3");
}

// Slow: with the pipeline's default 30 s limit, detection stops in the symmetry stage (measured
// 32.7 s, one thread) before it reports a translation, and no pattern can be found; this case
// lifts the limit (measured 64–97 s: symmetry 34–61 s, elements 15–25 s; 103 translations
// reported). Then the lattice is the clones' (92.2, ±92.2) and the group p4g. Exclude it with
// "~[slow]" when iterating.
TEST_CASE("patterns: Inkscape's eastern-motive-P4G example, without the detection time limit", "[slow]") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("skipped in the sanitizer build: its detection takes minutes there");  // the release pass runs it
#else
  if (selected("eastern-motive-P4G.svg")) inkscape_example("eastern-motive-P4G.svg", "wallpaper p4g", 0.0);
#endif
}

TEST_CASE("patterns: no translations, no pattern, and a lone pair of copies is no frieze") {
  GeneratedScene g;
  g.place(testing::motif("leaf"), {Geom::Scale(100) * Geom::Translate(200, 200), Geom::Scale(100) * Geom::Translate(400, 200)},
          Encoding::kUse, 0);
  DetectOptions options;
  options.unwarping_ = false;
  options.threads_ = 1;
  const Detection d = testing::run_detect(g.svg(), options);
  CHECK(find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_).empty());
  CHECK(find_patterns(d.scene_, d.samples_, {}, d.elements_).empty());
}
