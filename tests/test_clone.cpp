// Repeats to clones (beyond the paper): the rendering does not change and every exact repeat of
// the prototype becomes a <use>; rotated, mirrored and scaled repeats included.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "edit_document.h"
#include "support/edit_checks.h"
#include "support/files.h"
#include "support/scenes.h"
#include "svg_write.h"
#include "vecsym/document.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

std::string clone_svg(const std::string& svg, CloneSummary* summary) {
  auto doc = load_document(svg);
  REQUIRE(doc);
  Document d = *doc;
  *summary = clone_document(d.xml_mutable(), {}, {});
  return serialize_document(d.xml());
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// Pixels that differ between the renderings of two SVGs (rsvg-convert, compare -metric AE) by
/// more than 2%: a `<use>` composes its transform with the prototype's at render time, and the
/// last-bit difference of that product moves anti-aliased edges by up to a few levels of 255
/// (measured: at most 1.4%, on 57 of 1.2 million pixels).
long differing_pixels(const std::string& a, const std::string& b, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = vecsym::testing::scratch_dir("vecsym_test_clone_" + name + "_");
  std::ofstream(dir / "a.svg") << a;
  std::ofstream(dir / "b.svg") << b;
  const std::string d = dir.string();
  const std::string cmd = "rsvg-convert -o " + d + "/a.png " + d + "/a.svg && rsvg-convert -o " + d + "/b.png " +
                          d + "/b.svg && compare -fuzz 2% -metric AE " + d + "/a.png " + d + "/b.png null: 2> " + d +
                          "/ae.txt; cat " + d + "/ae.txt > /dev/null";
  REQUIRE(std::system(cmd.c_str()) >= 0);
  std::ifstream in(dir / "ae.txt");
  double ae = -1;
  in >> ae;
  return static_cast<long>(ae);
}

Layout rotated_mirrored_scaled() {
  Layout l;
  l.count = 6;
  l.mirrored = true;
  l.offset = 16;
  l.scale_step = 1.1;
  l.spacing = 95;
  return l;
}

}  // namespace

TEST_CASE("clone: transformed repeats become uses, rendering unchanged") {
  GeneratedArrangement g = generate_arrangement(sine_curve(Point(100, 500), 950, 120, 1.0, 0.1), rotated_mirrored_scaled());
  const std::string before = tagged_svg(g);
  CloneSummary s;
  const std::string after = clone_svg(before, &s);
  CHECK(s.clones_ == 11);
  CHECK(s.classes_ == 1);
  CHECK(s.skipped_ == 0);
  CHECK(count(after, "<use ") == 11);
  CHECK(count(after, "<path id=\"p") == 1);
  for (int k = 2; k <= 12; ++k) CHECK(after.find("<use id=\"p" + std::to_string(k) + "\"") != std::string::npos);
  CHECK(differing_pixels(before, after, "transform") == 0);
}

TEST_CASE("clone: baked coordinates, stroke kept only where the map is an isometry") {
  GeneratedArrangement g = generate_arrangement(sine_curve(Point(100, 500), 950, 120, 1.0, 0.1), rotated_mirrored_scaled());
  TaggedSvgOptions t;
  t.baked_ = true;
  SECTION("stroked: only the prototype's mirror twin (same size) becomes a clone") {
    const std::string before = tagged_svg(g, t);
    CloneSummary s;
    const std::string after = clone_svg(before, &s);
    CHECK(s.clones_ == 1);
    CHECK(s.skipped_ == 10);
    CHECK(count(after, "<use ") == 1);
    CHECK(differing_pixels(before, after, "stroked") == 0);
  }
  SECTION("fill only: all repeats") {
    t.style_ = "fill:#2a7;stroke:none";
    const std::string before = tagged_svg(g, t);
    CloneSummary s;
    const std::string after = clone_svg(before, &s);
    CHECK(s.clones_ == 11);
    CHECK(count(after, "<use ") == 11);
    CHECK(differing_pixels(before, after, "filled") == 0);
  }
}

TEST_CASE("clone: a repeat painted differently stays") {
  GeneratedArrangement g = generate_arrangement(line_curve(Point(100, 300), Point(1000, 300)), Layout{});
  std::string before = tagged_svg(g);
  const std::string style = "style=\"fill:#2a7;stroke:#063;stroke-width:1\"";
  const auto third = before.find(style, before.find("id=\"p3\""));
  before.replace(third, style.size(), "style=\"fill:#c33;stroke:#063;stroke-width:1\"");
  CloneSummary s;
  const std::string after = clone_svg(before, &s);
  CHECK(s.clones_ == 5);
  CHECK(s.skipped_ == 1);
  CHECK(after.find("<path id=\"p3\"") != std::string::npos);
  CHECK(differing_pixels(before, after, "painted") == 0);
}

TEST_CASE("clone: sources listing every subpath are whole nodes, a part is not") {
  GeneratedArrangement g = generate_arrangement(line_curve(Point(100, 300), Point(1000, 300)), Layout{});
  const std::string plain = tagged_svg(g);
  for (const auto& [suffix, clones] : {std::pair<std::string, int>{":0,1", 6}, {":0", 0}}) {
    std::string svg = plain;
    for (int k = 1; k <= 7; ++k) {
      const std::string from = "vecsym:sources=\"p" + std::to_string(k) + "\"";
      svg.replace(svg.find(from), from.size(), "vecsym:sources=\"p" + std::to_string(k) + suffix + "\"");
    }
    CloneSummary s;
    clone_svg(svg, &s);
    CHECK(s.clones_ == clones);
  }
}
