// Circles, straight strokes and their composites as elements (analytic_shapes.h): recognition
// whatever the encoding, composites about one centre, classes and frames, their symmetries and
// lattices, editing a row of dots; then generated scenes with known truth per category, each
// encoded as <circle> (or <line>), as arc paths and as Bézier approximations.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <tuple>

#include "support/edit_checks.h"
#include "support/files.h"
#include "support/process.h"
#include "support/scene_fixture.h"
#include "support/scene_table.h"

using namespace vecsym;
using namespace vecsym::testing;
namespace fs = std::filesystem;

namespace {

std::string svg_of(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"1000\" viewBox=\"0 0 1000 1000\">\n" + body +
         "</svg>\n";
}

/// One circle of radius r at (x, y), written as `how`: "circle", "arc" (two half arcs), "bezier"
/// (Inkscape's four Béziers) or "sodipodi" (an Inkscape arc object with its Bézier data).
std::string circle_as(const std::string& how, double x, double y, double r, const std::string& id = "") {
  char buf[1024];
  const std::string attr = id.empty() ? "" : " id=\"" + id + "\"";
  const double k = 0.5522847 * r;
  if (how == "circle") {
    std::snprintf(buf, sizeof buf, "<circle%s cx=\"%g\" cy=\"%g\" r=\"%g\"/>\n", attr.c_str(), x, y, r);
  } else if (how == "arc") {
    std::snprintf(buf, sizeof buf, "<path%s d=\"M %g %g A %g %g 0 0 1 %g %g A %g %g 0 0 1 %g %g Z\"/>\n", attr.c_str(),
                  x + r, y, r, r, x - r, y, r, r, x + r, y);
  } else {
    std::snprintf(buf, sizeof buf,
                  "<path%s %sd=\"M %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g C %g %g %g %g %g %g Z\"/>\n",
                  attr.c_str(),
                  how == "sodipodi" ? "xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" sodipodi:type=\"arc\" " : "",
                  x + r, y, x + r, y + k, x + k, y + r, x, y + r, x - k, y + r, x - r, y + k, x - r, y, x - r, y - k,
                  x - k, y - r, x, y - r, x + k, y - r, x + r, y - k, x + r, y);
  }
  return buf;
}

std::size_t analytic_count(const Detection& d) {
  std::size_t n = 0;
  for (const Element& e : d.elements_.elements_) n += e.analytic_;
  return n;
}

std::size_t count_of(const Detection& d, SymmetryType type) {
  std::size_t n = 0;
  for (const Symmetry& s : d.symmetries_) n += s.type_ == type;
  return n;
}

}  // namespace

TEST_CASE("analytic: a circle is one whether drawn as <circle>, arcs, Béziers or an Inkscape arc") {
  std::string body;
  const std::vector<std::string> ways = {"circle", "arc", "bezier", "sodipodi"};
  for (std::size_t k = 0; k < ways.size(); ++k) body += circle_as(ways[k], 150 + 200.0 * double(k), 300, 25);
  const Detection d = run_detect(svg_of(body));
  REQUIRE(d.elements_.elements_.size() == 4);
  REQUIRE(d.elements_.classes_.size() == 1);
  for (std::size_t k = 0; k < 4; ++k) {
    const Element& e = d.elements_.elements_[k];
    CHECK(e.analytic_);
    CHECK(e.free_rotation_);
    CHECK(Geom::distance(e.centroid_, Point(150 + 200.0 * double(k), 300)) < 0.01);
    CHECK(e.length_ == Approx(2 * kPi * 25).epsilon(0.001));
    CHECK(e.frame_.scale_ == Approx(1.0).epsilon(0.001));
  }
}

TEST_CASE("analytic: ellipses, squares and wavy strokes are no circles or strokes") {
  std::string body;
  for (int k = 0; k < 4; ++k) {
    const double x = 150 + 200.0 * k;
    body += "<ellipse cx=\"" + std::to_string(x) + "\" cy=\"200\" rx=\"30\" ry=\"22\"/>\n";
    body += "<rect x=\"" + std::to_string(x - 20) + "\" y=\"400\" width=\"40\" height=\"40\"/>\n";
    body += "<path d=\"M " + std::to_string(x - 40) + " 700 C " + std::to_string(x - 20) + " 660 " +
            std::to_string(x + 20) + " 740 " + std::to_string(x + 40) + " 700\"/>\n";
  }
  const Detection d = run_detect(svg_of(body));
  CHECK(analytic_count(d) == 0);
}

TEST_CASE("analytic: a dot inside a ring is one element when the pair recurs, else its parts stand alone") {
  std::string body;
  for (int k = 0; k < 4; ++k) {
    body += circle_as("circle", 150 + 200.0 * k, 300, 8);
    body += circle_as("bezier", 150 + 200.0 * k, 300, 20);
  }
  Detection d = run_detect(svg_of(body));
  REQUIRE(d.elements_.elements_.size() == 4);
  REQUIRE(d.elements_.classes_.size() == 1);
  for (const Element& e : d.elements_.elements_) {
    CHECK(e.ranges_.size() == 2);
    CHECK(e.length_ == Approx(2 * kPi * 28).epsilon(0.001));
  }
  // One ring with a dot among plain dots and plain rings: the pair does not recur.
  body = circle_as("circle", 500, 700, 8) + circle_as("circle", 500, 700, 20);
  for (int k = 0; k < 3; ++k) body += circle_as("arc", 150 + 100.0 * k, 500, 8) + circle_as("arc", 650 + 100.0 * k, 500, 20);
  d = run_detect(svg_of(body));
  CHECK(d.elements_.elements_.size() == 8);
  REQUIRE(d.elements_.classes_.size() == 2);
  for (const ElementClass& c : d.elements_.classes_) CHECK(c.elements_.size() == 4);
}

TEST_CASE("analytic: strokes get midpoint, length and a frame turned with their direction") {
  std::string body;
  // Three strokes of length 100 at 0°, 30° and 120°, two of length 300 (a class of their own).
  const double angles[] = {0, 30, 120};
  for (int k = 0; k < 3; ++k) {
    const double a = angles[k] * kDegree, x = 200 + 250.0 * k, y = 300;
    char buf[256];
    std::snprintf(buf, sizeof buf, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\"/>\n", x - 50 * std::cos(a),
                  y - 50 * std::sin(a), x + 50 * std::cos(a), y + 50 * std::sin(a));
    body += buf;
  }
  body += "<path d=\"M 100 700 L 400 700\"/>\n<path d=\"M 500 650 L 800 650\"/>\n";
  const Detection d = run_detect(svg_of(body));
  REQUIRE(d.elements_.elements_.size() == 5);
  REQUIRE(d.elements_.classes_.size() == 2);
  const ElementClass& short_strokes = d.elements_.classes_[d.elements_.elements_[0].class_];
  REQUIRE(short_strokes.elements_.size() == 3);
  for (int k = 0; k < 3; ++k) {
    const Element& e = d.elements_.elements_[short_strokes.elements_[std::size_t(k)]];
    CHECK_FALSE(e.free_rotation_);
    CHECK(Geom::distance(e.centroid_, Point(200 + 250.0 * k, 300)) < 0.01);
    CHECK(std::remainder(e.frame_.angle_deg_ - angles[k], 180.0) == Approx(0.0).margin(0.01));
  }
}

TEST_CASE("analytic: dots' frames turn with their ring's tangent") {
  std::string body;
  const int n = 10;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    body += circle_as("circle", 500 + 300 * std::cos(a), 500 + 300 * std::sin(a), 15);
  }
  const Detection d = run_detect(svg_of(body));
  REQUIRE(d.elements_.elements_.size() == std::size_t(n));
  REQUIRE(d.arrangements_.size() == 1);
  // Consecutive dots differ by 360/n in their frames, as leaves on the ring would.
  std::set<long> steps;
  for (int k = 0; k + 1 < n; ++k) {
    const double da = d.elements_.elements_[std::size_t(k + 1)].frame_.angle_deg_ - d.elements_.elements_[std::size_t(k)].frame_.angle_deg_;
    CHECK(std::abs(std::remainder(da, 360.0)) == Approx(360.0 / n).margin(1.0));
  }
}

TEST_CASE("analytic: a row of dots reports its translation, a ring of dots its rotation with order, nothing else") {
  std::string row, ring;
  for (int k = 0; k < 9; ++k) row += circle_as("bezier", 100 + 90.0 * k, 500, 12);
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * kPi * k / 12;
    ring += circle_as("circle", 500 + 250 * std::cos(a), 500 + 250 * std::sin(a), 12);
  }
  const Detection r = run_detect(svg_of(row));
  REQUIRE(r.symmetries_.size() == 1);
  CHECK(r.symmetries_[0].type_ == SymmetryType::kTranslation);
  CHECK(Geom::distance(r.symmetries_[0].vector_, Point(90, 0)) < 0.5);
  const Detection g = run_detect(svg_of(ring));
  REQUIRE(g.symmetries_.size() == 1);
  CHECK(g.symmetries_[0].type_ == SymmetryType::kRotation);
  CHECK(g.symmetries_[0].order_ == 12);
  CHECK(Geom::distance(g.symmetries_[0].center_, Point(500, 500)) < 0.5);
}

TEST_CASE("analytic: polka-dot lattices name their wallpaper group") {
  struct Lattice {
    Point a_, b_;
    const char* group_;
    double radius_ = 14;  ///< a dot of 3 gets two or three samples: its centre decides
  };
  const Lattice lattices[] = {{Point(100, 0), Point(0, 100), "p4m"},
                              {Point(80, 0), Point(0, 130), "pmm"},
                              {Point(100, 0), Point(50, 86.6025), "p6m"},
                              {Point(100, 0), Point(0, 100), "p4m", 3},
                              {Point(100, 0), Point(50, 86.6025), "p6m", 3}};
  for (const Lattice& l : lattices) {
    INFO(l.group_ << " dots of radius " << l.radius_);
    std::string body;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 5; ++j) {
        const Point p = Point(150, 150) + double(i) * l.a_ + double(j) * l.b_;
        body += circle_as("circle", p.x(), p.y(), l.radius_);
      }
    const Detection d = run_detect(svg_of(body));
    CHECK(d.elements_.elements_.size() == 30);
    REQUIRE(d.patterns_.size() == 1);
    CHECK(d.patterns_[0].kind_ == PatternKind::kWallpaper);
    CHECK(d.patterns_[0].group_ == l.group_);
    CHECK(count_of(d, SymmetryType::kTranslation) == 2);
  }
}

TEST_CASE("analytic: hatching, a ladder's rungs and stripes are friezes of group p2mm") {
  std::string hatching, ladder = "<path d=\"M 100 100 L 100 700\"/><path d=\"M 200 100 L 200 700\"/>", stripes;
  for (int k = 0; k < 10; ++k) {
    const double x = 100 + 60.0 * k, y = 130 + 60.0 * k;
    hatching += "<path d=\"M " + std::to_string(x) + " 100 L " + std::to_string(x) + " 200\"/>";
    ladder += "<path d=\"M 100 " + std::to_string(y) + " L 200 " + std::to_string(y) + "\"/>";
  }
  for (int k = 0; k < 12; ++k) stripes += "<line x1=\"100\" x2=\"900\" y1=\"" + std::to_string(100 + 40 * k) +
                                          "\" y2=\"" + std::to_string(100 + 40 * k) + "\"/>";
  for (const auto& [name, body, period] : {std::tuple{"hatching", hatching, Point(60, 0)},
                                           std::tuple{"ladder", ladder, Point(0, 60)},
                                           std::tuple{"stripes", stripes, Point(0, 40)}}) {
    INFO(name);
    const Detection d = run_detect(svg_of(body));
    REQUIRE(d.patterns_.size() == 1);
    CHECK(d.patterns_[0].kind_ == PatternKind::kFrieze);
    CHECK(d.patterns_[0].group_ == "p2mm");
    REQUIRE(d.patterns_[0].vectors_.size() == 1);
    const Point v = d.patterns_[0].vectors_[0];
    CHECK(std::min(Geom::distance(v, period), Geom::distance(v, -period)) < 0.5);
  }
}

TEST_CASE("analytic: edit --spacing=0.8 on a row of dots moves the dots and keeps the anchor") {
  const fs::path dir = scratch_dir("vecsym_test_analytic_");
  std::string body;
  for (int k = 0; k < 7; ++k) body += circle_as("circle", 150 + 100.0 * k, 400, 15, "d" + std::to_string(k + 1));
  const fs::path in = write_file(dir / "row.svg", svg_of(body));
  const ProcessRun detected = run_vecsym({"detect", in.string()}, 60, "/dev/null", dir);
  REQUIRE(detected.code_ == 0);
  CHECK(detected.err_.empty());
  const fs::path tagged = write_file(dir / "row.tagged.svg", detected.out_);
  const ProcessRun edited = run_vecsym({"edit", "--spacing=0.8", "--id=d3", tagged.string()}, 60, "/dev/null", dir);
  REQUIRE(edited.code_ == 0);
  CHECK(edited.err_.empty());
  auto c = node_centroids(edited.out_);
  REQUIRE(c.size() >= 7);
  CHECK(Geom::distance(c["d3"], Point(350, 400)) < 0.01);
  for (int k = 0; k + 1 < 7; ++k) {
    const Point a = c["d" + std::to_string(k + 1)], b = c["d" + std::to_string(k + 2)];
    CHECK(Geom::distance(a, b) == Approx(80).epsilon(0.005));
    CHECK(b.y() == Approx(400).margin(0.01));
  }
}

namespace {

constexpr int kScenesPerEncoding = 6;

/// How a category's shapes are written: the motif's name and the encoding to use instead of the
/// rotating one (kShapes writes circles made of arcs as <circle>, single segments as <line>).
struct Variant {
  std::string name_;
  std::string suffix_;  ///< "-arc" or "-bezier" appended to dot motifs; strokes ignore it
  bool shapes_ = false; ///< force Encoding::kShapes
};

const std::vector<Variant>& dot_variants() {
  static const std::vector<Variant> v = {{"circle", "-arc", true}, {"arc", "-arc", false}, {"bezier", "-bezier", false}};
  return v;
}
const std::vector<Variant>& stroke_variants() {
  static const std::vector<Variant> v = {{"line", "", true}, {"path", "", false}};
  return v;
}

Encoding pick(const Variant& v, Encoding e) {
  if (v.shapes_) return Encoding::kShapes;
  return e == Encoding::kShapes ? Encoding::kPaths : e;
}

/// A row along a line through the centre: its translation is a truth symmetry.
void row_of(GeneratedScene& g, Rng& r, Encoding e, const Motif& m, const std::string& category, int n, double spacing,
            double size) {
  const double angle = r.uniform(-kPi, kPi);
  const Point dir(std::cos(angle), std::sin(angle));
  GuideCurve line = line_curve(Point(500, 500) - 0.5 * n * spacing * dir, Point(500, 500) + 0.5 * n * spacing * dir);
  g.arrangements_.push_back({category, g.place(m, along(line, n, 0.5 * spacing, spacing, size, 0.0), e, 0), false, false});
  g.add_translation(spacing * dir);
}

/// A ring about the centre: its rotation of order n is a truth symmetry.
void ring_of(GeneratedScene& g, Rng& r, Encoding e, const Motif& m, const std::string& category, double size) {
  const int n = r.integer(6, 16);
  GuideCurve c = circle_curve(Point(500, 500), std::max(150.0, n * 85.0 / (2 * kPi)), r.uniform(0, 2 * kPi));
  g.arrangements_.push_back({category, g.place(m, along(c, n, 0.0, c.length() / n, size, 0.0), e, 0), true, false});
  g.add_rotation(Point(500, 500), n);
}

/// Along a curve, at constant spacing, each `step` times the size of the one before.
void curve_of(GeneratedScene& g, Rng& r, Encoding e, const Motif& m, const std::string& category, double size, double step) {
  GuideCurve curve = s_curve(Point(150, 500), 750, r.uniform(80, 160), r.uniform(-0.5, 0.5));
  const double spacing = step > 1 ? 105 : r.uniform(85, 110);
  const int n = step > 1 ? 7 : std::min(int(curve.length() / spacing) - 1, 10);
  const double start = step > 1 ? 40 : 0.5 * (curve.length() - (n - 1) * spacing);
  g.arrangements_.push_back({category, g.place(m, along(curve, n, start, spacing, size, 0.0, step), e, 0), false, false});
}

/// Rungs between two rails: the rails are drawn, the rungs' ends lie on them.
void ladder(GeneratedScene& g, Rng& r, Encoding e, const Motif& m, const std::string& category) {
  const double angle = r.uniform(-kPi, kPi), spacing = r.uniform(50, 70), width = 80;
  const int n = r.integer(6, 10);
  const Point u(std::cos(angle), std::sin(angle)), w(-u.y(), u.x());
  const Point a = Point(500, 500) - 0.5 * (n + 1) * spacing * u, b = Point(500, 500) + 0.5 * (n + 1) * spacing * u;
  for (double side : {-0.5, 0.5}) g.add_path(line_curve(a + side * width * w, b + side * width * w).as_path());
  g.arrangements_.push_back({category, g.place(m, along(line_curve(a, b), n, spacing, spacing, width, 0.0), e, 0), false, false});
  g.add_translation(spacing * u);
}

/// The rows of a rectangular polka-dot lattice (rows closer than the lattice's columns are apart)
/// and its two translations.
void lattice(GeneratedScene& g, Rng& r, Encoding e, const Motif& m, const std::string& category) {
  const double angle = r.uniform(-0.5 * kPi, 0.5 * kPi), along_row = r.uniform(70, 85), across = 1.5 * along_row;
  const Point u(std::cos(angle), std::sin(angle)), w(-u.y(), u.x());
  const int n = 6, rows = 4;
  for (int j = 0; j < rows; ++j) {
    const Point c = Point(500, 500) + (j - 0.5 * (rows - 1)) * across * w;
    GuideCurve line = line_curve(c - 0.5 * n * along_row * u, c + 0.5 * n * along_row * u);
    g.arrangements_.push_back({category, g.place(m, along(line, n, 0.5 * along_row, along_row, 28, 0.0), e, j), false, false});
  }
  g.add_translation(along_row * u);
  g.add_translation(across * w);
}

using ShapeMaker = std::function<void(GeneratedScene&, Rng&, Encoding, const Motif&, const std::string&)>;

struct AnalyticCategory {
  std::string name_;
  std::string motif_;  ///< "dot" and "ring-dot" take the variant's suffix; strokes are as named
  ShapeMaker make_;
};

const std::vector<AnalyticCategory>& analytic_categories() {
  using G = GeneratedScene;
  using M = Motif;
  using S = std::string;
  static const std::vector<AnalyticCategory> c = {
      {"dots-row", "dot", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { row_of(g, r, e, m, n, r.integer(6, 10), r.uniform(70, 110), 30); }},
      {"dots-curve", "dot", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { curve_of(g, r, e, m, n, 30, 1.0); }},
      {"dots-ring", "dot", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { ring_of(g, r, e, m, n, 30); }},
      {"dots-growing", "dot", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { curve_of(g, r, e, m, n, 20, r.uniform(1.08, 1.14)); }},
      {"dot-in-ring-ring", "ring-dot", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { ring_of(g, r, e, m, n, 45); }},
      {"hatching", "hatch", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { row_of(g, r, e, m, n, r.integer(8, 12), r.uniform(30, 45), 60); }},
      {"ladder", "rung", ladder},
      {"stripes", "rung", [](G& g, Rng& r, Encoding e, const M& m, const S& n) { row_of(g, r, e, m, n, r.integer(6, 9), r.uniform(40, 60), 300); }},
      {"polka-lattice", "dot", lattice},
  };
  return c;
}

}  // namespace

TEST_CASE("analytic: generated dots, rings and strokes per category and encoding", "[evaluation]") {
  std::printf("analytic shapes end to end (%d scenes per encoding, jitter 0.3%%, 2 distractors)\n", kScenesPerEncoding);
  std::printf("category          encoding  elements recall  arrangements  F1     symmetries  false\n");
  for (const AnalyticCategory& c : analytic_categories()) {
    const bool dots = c.motif_.find("dot") != std::string::npos;
    for (const Variant& v : dots ? dot_variants() : stroke_variants()) {
      const std::string name = c.name_ + "/" + v.name_;
      const Motif m = motif(dots ? c.motif_ + v.suffix_ : c.motif_);
      const ShapeMaker make = c.make_;
      SceneCategory row = placed_category(
          name, [make, v, m, c](GeneratedScene& g, Rng& r, Encoding e) { make(g, r, pick(v, e), m, c.name_); });
      row.scenes_ = kScenesPerEncoding;
      const CategoryTally t = run_category(row);
      std::printf("%-17s %-8s %4d/%-4d %5.1f%%  %3d/%-3d    %5.3f  %3d/%-3d  %5d\n", c.name_.c_str(), v.name_.c_str(),
                  t.elements_found_, t.elements_truth_, 100.0 * t.element_recall(), t.recovered_, t.truth_, t.f1(),
                  t.symmetry_recalled_, t.symmetry_truth_, t.false_);
      INFO(name);
      CHECK(t.element_recall() >= 0.95);
      CHECK(t.f1() >= 0.95);
      CHECK(t.symmetry_recall() >= 0.95);
    }
  }
}
