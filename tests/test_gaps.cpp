// Gap bridging (paper §5, §6; gaps.h): open ends joined across short gaps when the gap continues
// their tangents or hides a corner; joined pieces are one curve for element detection, whatever
// order and direction they were drawn in. End to end: outlines cut by 1–3% gaps, pieces shuffled,
// recover ≥ 85% of their arrangements, and fail with bridging off.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <set>

#include <2geom/svg-path-parser.h>

#include "support/scene_builder.h"
#include "support/scenes_limits.h"
#include "vecsym/gaps.h"

using namespace vecsym;
using namespace vecsym::testing;
using vecsym::test::make_scene;

namespace {

/// A circle of radius 100 at (500, 500) cut into three arcs with 6-unit gaps, drawn in the order
/// and directions given (`reverse` bit k reverses arc k).
std::vector<Geom::PathVector> cut_circle(const std::vector<int>& order, unsigned reverse) {
  std::vector<Geom::PathVector> arcs;
  const double gap = 6.0 / 100.0;  // radians at radius 100
  for (int k = 0; k < 3; ++k) {
    const double a0 = 2 * kPi * k / 3 + gap / 2, a1 = 2 * kPi * (k + 1) / 3 - gap / 2;
    Geom::Path p(Point(500, 500) + 100 * Point(std::cos(a0), std::sin(a0)));
    const int n = 8;
    for (int s = 1; s <= n; ++s) {
      const double a = a0 + (a1 - a0) * s / n, b = a0 + (a1 - a0) * (s - 0.5) / n;
      // Quadratic through the arc's mid-angle control point: close enough to a circle.
      const double h = (a1 - a0) / n / 2;
      p.appendNew<Geom::QuadraticBezier>(Point(500, 500) + 100 / std::cos(h) * Point(std::cos(b), std::sin(b)),
                                         Point(500, 500) + 100 * Point(std::cos(a), std::sin(a)));
    }
    arcs.push_back(Geom::PathVector((reverse >> k) & 1 ? p.reversed() : p));
  }
  std::vector<Geom::PathVector> out;
  for (int k : order) out.push_back(arcs[std::size_t(k)]);
  return out;
}

/// Positions of the bridged end pairs, order-free.
std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> bridge_positions(const Samples& s,
                                                                                     const std::vector<GapBridge>& bridges) {
  std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> out;
  auto at = [&](const RunEnd& e) {
    const SampleRun& run = s.runs_[e.run_];
    const Point p = s.point(e.at_end_ ? run.end_ - 1 : run.begin_);
    return std::pair<long, long>(std::lround(p.x()), std::lround(p.y()));
  };
  for (const GapBridge& b : bridges) {
    const auto p = at(b.a_), q = at(b.b_);
    out.insert({std::min(p, q), std::max(p, q)});
  }
  return out;
}

}  // namespace

TEST_CASE("gaps: the arcs of a cut circle are joined into one closed curve, whatever their order", "[gaps]") {
  std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> first;
  for (unsigned reverse : {0u, 1u, 5u, 6u}) {
    for (const std::vector<int>& order : {std::vector<int>{0, 1, 2}, {2, 0, 1}, {1, 2, 0}}) {
      const Scene scene = make_scene(cut_circle(order, reverse));
      SampleOptions so;
      so.spacing_ = 0.01;
      const Samples samples = sample(scene, so);  // spacing 2.8: gaps of 6 lie between samples
      const std::vector<GapBridge> bridges = find_gap_bridges(samples, 10.0, 30.0);
      REQUIRE(bridges.size() == 3);
      const auto positions = bridge_positions(samples, bridges);
      if (first.empty()) first = positions;
      CHECK(positions == first);
      const JoinedScene joined = join_gaps(scene, samples, bridges);
      REQUIRE(joined.scene_.curves_.size() == 1);
      REQUIRE(joined.pieces_.size() == 1);
      CHECK(joined.pieces_[0].size() == 3);
      CHECK(joined.scene_.curves_[0].closed_);
      // One continuous curve, travelled one way: sampled as a single closed run whose normals
      // all point to the same side of the centre.
      const Samples js = sample(joined.scene_, so);
      REQUIRE(js.runs_.size() == 1);
      CHECK(js.runs_[0].closed_);
      CHECK(js.runs_[0].length_ == Approx(2 * kPi * 100).epsilon(0.02));
      int inward = 0;
      for (std::size_t k = 0; k < js.size(); ++k) inward += Geom::dot(js.normal(k), Point(500, 500) - js.point(k)) > 0;
      CHECK((inward == 0 || inward == int(js.size())));
    }
  }
}

TEST_CASE("gaps: ends are bridged only along their tangents or across a lost corner", "[gaps]") {
  auto bridges_of = [](const std::string& d) {
    const Scene scene = make_scene({Geom::parse_svg_path(d.c_str())});
    const Samples samples = sample(scene);
    return find_gap_bridges(samples, 20.0, 30.0).size();
  };
  // Collinear, 8 apart: bridged.
  CHECK(bridges_of("M 0 0 L 300 0 M 308 0 L 600 0 M 0 400 L 1 400") == 1);
  // Too far apart (30 > 20): not bridged.
  CHECK(bridges_of("M 0 0 L 300 0 M 330 0 L 600 0 M 0 400 L 1 400") == 0);
  // Parallel strokes side by side, ends 8 apart across the strokes: not bridged.
  CHECK(bridges_of("M 0 0 L 300 0 M 300 8 L 0 8 M 0 400 L 1 400") == 0);
  // An L whose corner was cut away (ends 5 short of the corner on both arms): bridged.
  CHECK(bridges_of("M 0 0 L 295 0 M 300 5 L 300 300 M 0 400 L 1 400") == 1);
  // Ends that meet up to rounding (clones placed by transforms), the noise pointing the tiny gap
  // off the tangents: one line, bridged.
  CHECK(bridges_of("M 0 0 L 300 0 M 300.0000001 0.0000002 L 600 0 M 0 400 L 1 400") == 1);
  // Meeting up to rounding but turned back along themselves: not one curve.
  CHECK(bridges_of("M 0 0 L 300 0 M 300.0000001 0.0000002 L 0 0.0000002 M 0 400 L 1 400") == 0);
}

TEST_CASE("gaps: elements across gaps name every piece as their source", "[gaps]") {
  // Four drops cut into pieces along a row: each element covers all pieces of its drop.
  GeneratedScene g;
  GapCuts cuts;
  g.reshape_ = [&](const Geom::PathVector& pv, int i) { return cut_gaps(pv, cuts, i); };
  const auto ids = g.place(motif("drop"), along(line_curve(Point(100, 500), Point(900, 500)), 6, 60, 130, 60), Encoding::kPaths, 0);
  g.arrangements_.push_back({"row", ids, false, false});
  const Detection d = run_detect(g.svg());
  CHECK(score_arrangements(g, d).recovered_ == 1);
  std::map<std::size_t, std::size_t> pieces;  // node -> subpaths drawn
  for (const SceneCurve& c : d.scene_.curves_) ++pieces[c.node_];
  int whole = 0, cut = 0;
  for (const Element& e : d.elements_.elements_) {
    bool all = e.whole_subpaths_ && !e.sources_.empty();
    for (const SourceRef& r : e.sources_) {
      all = all && r.subpaths_.size() == pieces[r.node_];
      cut += pieces[r.node_] > 1;
    }
    whole += all;
  }
  CHECK(cut >= 3);  // the pieces really are separate subpaths
  CHECK(whole >= 5);
}

namespace {

/// Results per category (12 scenes) with bridging on and off, computed once for the cases below.
const std::vector<ComparisonRow>& results() {
  static const auto table = [] {
    const std::vector<ComparisonRow> rows = compare(gap_categories(), {});
    std::printf("%s", comparison_table(rows).c_str());
    return rows;
  }();
  return table;
}

}  // namespace

TEST_CASE("gaps: cut and shuffled outlines recover their arrangements with bridging", "[evaluation]") {
  for (const ComparisonRow& r : results()) {
    INFO(comparison_line(r));
    CHECK(r.on_.recall() >= 0.85);
    CHECK(r.on_.false_ * 10 <= r.on_.scenes_);
  }
}

TEST_CASE("gaps: without bridging the cut outlines fail", "[evaluation]") {
  for (const ComparisonRow& r : results()) {
    INFO(comparison_line(r));
    CHECK(r.off_.recall() < 0.85);
  }
}

// Symmetry patches grown onto one piece of a bridged outline try its other pieces, also when
// they were written as separate elements (polygons; §5, §6): a ring of cut outlines keeps its
// rotation.
TEST_CASE("gaps: the symmetries of cut rings", "[evaluation]") {
  for (const ComparisonRow& r : results()) {
    INFO(comparison_line(r));
    CHECK(r.on_.symmetry_recall() >= 0.85);
  }
}

TEST_CASE("gaps: the drawing order and direction of the pieces do not change what is found", "[evaluation]") {
  int differ = 0, scenes = 0;
  for (const SceneCategory& c : gap_categories()) {
    const std::string& category = c.name_;
    for (int s = 0; s < 6; ++s) {
      const GeneratedScene a = gap_scene(category, s, 1), b = gap_scene(category, s, 2);
      REQUIRE(a.svg() != b.svg());
      const Detection da = run_detect(a.svg()), db = run_detect(b.svg());
      const ArrangementScore sa = score_arrangements(a, da), sb = score_arrangements(b, db);
      ++scenes;
      if (sa.recovered_ != sb.recovered_ || sa.false_ != sb.false_ ||
          da.elements_.elements_.size() != db.elements_.elements_.size()) {
        ++differ;
        WARN(category << " " << s << ": recovered " << sa.recovered_ << " vs " << sb.recovered_ << ", false "
                      << sa.false_ << " vs " << sb.false_ << ", elements " << da.elements_.elements_.size() << " vs "
                      << db.elements_.elements_.size());
      }
    }
  }
  INFO(differ << " of " << scenes << " scenes changed with the drawing order");
  CHECK(differ == 0);
}
