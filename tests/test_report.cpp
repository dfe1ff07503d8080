// The JSON report (report.h): contract fields, schema validity, number hygiene, determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <unistd.h>

#include <2geom/path.h>

#include "vecsym/options.h"
#include "support/files.h"
#include "vecsym/report.h"

using namespace vecsym;

namespace {

/// A detection by hand: one of every kind of finding.
Detection sample_detection() {
  Detection d;
  d.scene_.size_ = 1000;
  d.scene_.viewbox_ = std::array<double, 4>{0, 0, 800, 600};
  SceneNode n;
  n.id_ = "path12";
  d.scene_.nodes_ = {n, n};
  d.scene_.nodes_[1].id_ = "path13";
  Element e;
  e.centroid_ = Point(120.5, 88.0);
  e.length_ = 64.2;
  e.bbox_ = Geom::Rect(100, 70, 141, 106);
  e.frame_ = {30.0, 1.0, false};
  e.sources_ = {{0, {2, 0}}, {1, {1}}, {0, {3}}};
  d.elements_.elements_ = {e, e, e};
  d.elements_.classes_ = {{{0, 1, 2}, 0}};
  Symmetry r;
  r.type_ = SymmetryType::kReflection;
  r.axis_point_ = Point(400, 0);
  r.axis_direction_ = Point(0, 1);
  r.score_ = std::numeric_limits<double>::quiet_NaN();  // must come out finite
  Symmetry rot;
  rot.type_ = SymmetryType::kRotation;
  rot.center_ = Point(400, 300);
  rot.angle_deg_ = 120;
  rot.order_ = 3;
  rot.elements_ = {0, 1};
  Symmetry t;
  t.type_ = SymmetryType::kTranslation;
  t.vector_ = Point(40, -0.0);
  Symmetry s;
  s.type_ = SymmetryType::kScaling;
  s.center_ = Point(10, 10);
  s.factor_ = 1.25;
  d.symmetries_ = {r, rot, t, s};
  Arrangement a;
  a.id_ = "a1";
  a.kind_ = ArrangementKind::kCircular;
  a.elements_ = {2, 0, 1};
  a.closed_ = true;
  a.spacing_ = 12.5;
  a.path_ = Geom::Path(Point(10, 20));
  a.path_.appendNew<Geom::CubicBezier>(Point(30, 40), Point(50, 60), Point(70, 80));
  a.merged_from_ = {"a2"};
  d.arrangements_ = {a};
  d.timing_ms_ = {{"total", 1.5}};
  return d;
}

bool validates(const std::string& text) {
  // One file per call in this process's scratch directory: ctest runs test cases in parallel.
  static int calls = 0;
  const std::string path =
      (vecsym::testing::scratch_dir("vecsym_test_report_") / ("report_" + std::to_string(++calls) + ".json")).string();
  std::ofstream(path) << text;
  const std::string cmd = "/usr/bin/python3 " VECSYM_SOURCE_DIR "/tests/validate_report.py " + path;
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

TEST_CASE("report: every contract field, in the contract's shape") {
  DetectOptions options;
  auto j = make_report(sample_detection(), options);
  CHECK(j["format"] == "vecsym-report");
  CHECK(j["version"] == 1);
  CHECK(j["document"]["scene_size"] == 1000.0);
  CHECK(j["document"]["viewBox"].size() == 4);
  CHECK(j["elements"][0]["id"] == "e1");
  CHECK(j["elements"][0]["class"] == "c1");
  // Sources merge per node id, subpaths sorted and unique.
  REQUIRE(j["elements"][0]["sources"].size() == 2);
  CHECK(j["elements"][0]["sources"][0]["node"] == "path12");
  CHECK(j["elements"][0]["sources"][0]["subpaths"] == nlohmann::json({0, 2, 3}));
  CHECK(j["classes"][0]["prototype"] == "e1");
  CHECK(j["symmetries"][1]["order"] == 3);
  CHECK(j["symmetries"][1]["elements"] == nlohmann::json({"e1", "e2"}));
  CHECK(j["arrangements"][0]["kind"] == "circular");
  CHECK(j["arrangements"][0]["elements"] == nlohmann::json({"e3", "e1", "e2"}));
  CHECK(j["arrangements"][0]["merged_from"] == nlohmann::json({"a2"}));
  CHECK(j["arrangements"][0]["path"].get<std::string>().rfind("M", 0) == 0);
  CHECK_FALSE(j.contains("timing_ms"));
  CHECK(make_report(sample_detection(), options, {true}).contains("timing_ms"));
}

TEST_CASE("report: numbers are finite and -0 is written as 0") {
  std::string text = dump_report(make_report(sample_detection(), DetectOptions{}));
  CHECK(text.find("NaN") == std::string::npos);
  CHECK(text.find("null,") == std::string::npos);  // NaN would dump as null
  CHECK(text.find("-0.0") == std::string::npos);
  CHECK(text.find("-0,") == std::string::npos);
}

TEST_CASE("report: parameters list every option of the option table") {
  DetectOptions options;
  auto j = make_report(sample_detection(), options);
  int count = 0;
  for_each_option(options, [&](const OptionInfo& info) {
    ++count;
    CHECK(j["parameters"].contains(info.name_));
  });
  CHECK(count > 30);
}

TEST_CASE("report: validates against the shared schema, an empty one too") {
  CHECK(validates(dump_report(make_report(sample_detection(), DetectOptions{}, {true}))));
  CHECK(validates(dump_report(make_report(Detection{}, DetectOptions{}))));
}

TEST_CASE("report: the schema check can fail") {
  auto j = make_report(sample_detection(), DetectOptions{});
  j["arrangements"][0]["kind"] = "zigzag";
  CHECK_FALSE(validates(j.dump()));
}

TEST_CASE("report: identical detections give identical bytes") {
  CHECK(dump_report(make_report(sample_detection(), DetectOptions{})) ==
        dump_report(make_report(sample_detection(), DetectOptions{})));
}
