// "Nothing moves on screen" and "clear gives back the input" (docs/design "SVG written back —
// invariants") on real drawings: the input and the tagged output with the overlay hidden render
// pixel-identically (rsvg-convert, ImageMagick `compare -metric AE`), and clear after detect
// equals the input after canonicalisation. Run through the executable (real detection) and
// through the tagger with every node made an element (so that grouping is exercised whatever
// detection finds).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/files.h"
#include "support/process.h"
#include "clear.h"
#include "support/canonical.h"
#include "svg_write.h"
#include "tag.h"
#include "vecsym/document.h"
#include "vecsym/report.h"

namespace fs = std::filesystem;
using namespace vecsym;

namespace {

const fs::path kClipart = "/usr/share/openclipart/svg";

/// A dozen openclipart drawings with repeated motifs (wreaths, chains, tiles, knots, stars).
const char* kDrawings[] = {
    "decorations/wreath_of_evergreen_with_red_berries_01.svg",
    "decorations/evergreen_wreath_with_large_holly_01.svg",
    "signs_and_symbols/money/gold_chain_curved_as_a__01.svg",
    "recreation/holiday/valentines/heart_tiles_jon_phillips_01.svg",
    "decorations/motivo_geometrico_archit_01.svg",
    "decorations/celtic_triskell_01.svg",
    "decorations/sunwheel_vikingdread_01.svg",
    "decorations/sakura_01.svg",
    "decorations/solomons_knot_ganson.svg",
    "decorations/flourish_two_horizontal_01.svg",
    "shapes/star_double_tom_webb_.svg",
    "shapes/stars/star_49pt05step.svg",
};

fs::path scratch() {
  static const fs::path dir = vecsym::testing::scratch_dir("vecsym_test_render_");
  return dir;
}

using vecsym::testing::read_file;

using vecsym::testing::write_file;

using vecsym::testing::capture;

/// Copy of `svg` with the overlay layer hidden.
std::string hide_overlay(const std::string& svg) {
  Document doc = *load_document(svg);
  bool found = false;
  std::vector<pugi::xml_node> stack{doc.root()};
  while (!stack.empty()) {
    auto n = stack.back();
    stack.pop_back();
    if (std::string_view(n.attribute("vecsym:role").value()) == "overlay") {
      n.append_attribute("style").set_value("display:none");
      found = true;
    }
    for (auto c : n.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  REQUIRE(found);
  return serialize_document(doc.xml());
}

/// Number of differing pixels between the renders of two SVG texts (-1: a render failed).
long pixel_difference(const std::string& a, const std::string& b, const std::string& tag) {
  fs::path sa = scratch() / (tag + "_a.svg"), sb = scratch() / (tag + "_b.svg");
  fs::path pa = scratch() / (tag + "_a.png"), pb = scratch() / (tag + "_b.png");
  write_file(sa, a);
  write_file(sb, b);
  for (auto [s, p] : {std::pair{sa, pa}, std::pair{sb, pb}}) {
    std::string cmd = "timeout 120 rsvg-convert -w 400 -o '" + p.string() + "' '" + s.string() + "' 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) return -1;
  }
  std::string out = capture("timeout 120 compare -metric AE '" + pa.string() + "' '" + pb.string() + "' null: 2>&1");
  try {
    return std::stol(out);
  } catch (...) {
    return -1;
  }
}

std::string run_vecsym(const std::string& args, const fs::path& in) {
  fs::path out = scratch() / "vecsym_out.svg";
  std::string cmd = "timeout 300 '" + std::string(VECSYM_EXE) + "' " + args + " '" + in.string() + "' > '" + out.string() + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return read_file(out);
}

/// Every scene node its own element (one class), consecutive runs of them arrangements:
/// the most grouping a document can get.
Detection everything_an_element(const Document& doc) {
  Detection d;
  d.scene_ = scan(doc);
  std::vector<bool> seen(d.scene_.nodes_.size(), false);
  for (const auto& c : d.scene_.curves_) {
    if (seen[c.node_]) continue;
    seen[c.node_] = true;
    Element e;
    SourceRef ref{c.node_, {}};
    for (const auto& k : d.scene_.curves_)
      if (k.node_ == c.node_) ref.subpaths_.push_back(k.subpath_);
    e.sources_ = {ref};
    e.bbox_ = c.path_.boundsFast() ? *c.path_.boundsFast() : Geom::Rect(Point(0, 0), Point(1, 1));
    e.centroid_ = e.bbox_.midpoint();
    d.elements_.elements_.push_back(e);
  }
  ElementClass cls;
  for (std::size_t i = 0; i < d.elements_.elements_.size(); ++i) cls.elements_.push_back(i);
  d.elements_.classes_ = {cls};
  for (std::size_t i = 0; i + 3 <= d.elements_.elements_.size(); i += 3) {
    Arrangement a;
    a.id_ = "a" + std::to_string(d.arrangements_.size() + 1);
    a.elements_ = {i, i + 1, i + 2};
    a.path_ = Geom::Path(d.elements_.elements_[i].centroid_);
    a.path_.appendNew<Geom::LineSegment>(d.elements_.elements_[i + 2].centroid_);
    a.positions_ = {0, 1, 2};
    d.arrangements_.push_back(a);
  }
  return d;
}

std::vector<fs::path> inputs() {
  std::vector<fs::path> out{fs::path(VECSYM_SOURCE_DIR) / "tests/data/examples/leaves.svg"};
  for (const char* d : kDrawings)
    if (fs::exists(kClipart / d)) out.push_back(kClipart / d);
  return out;
}

}  // namespace

TEST_CASE("detect renders unchanged with the overlay hidden, and clear gives back the input") {
  if (!fs::exists(kClipart)) WARN("openclipart-svg is not installed: only the bundled example runs");
  for (const auto& in : inputs()) {
    INFO(in);
    std::string input = read_file(in);
    std::string tagged = run_vecsym("detect", in);
    if (tagged != input) {
      CHECK(pixel_difference(input, hide_overlay(tagged), "detect") == 0);
    }
    fs::path t = scratch() / "tagged.svg";
    write_file(t, tagged);
    std::string back = run_vecsym("clear", t);
    CHECK(test::canonical_xml(back) == test::canonical_xml(input));
  }
}

TEST_CASE("maximal grouping never changes the rendering and clears back exactly") {
  for (const auto& in : inputs()) {
    INFO(in);
    std::string input = read_file(in);
    Document doc = *load_document(input);
    Detection d = everything_an_element(doc);
    TagSummary s = tag_document(doc.xml_mutable(), d);
    std::string tagged = serialize_document(doc.xml());
    INFO("element groups " << s.element_groups_ << ", in place " << s.elements_in_place_
                           << ", arrangement groups " << s.arrangement_groups_);
    CHECK(s.element_groups_ + s.elements_in_place_ == static_cast<int>(d.elements_.elements_.size()));
    CHECK(pixel_difference(input, hide_overlay(tagged), "grouped") == 0);
    Document again = *load_document(tagged);
    clear_tagging(again.xml_mutable());
    CHECK(test::canonical_xml(serialize_document(again.xml())) == test::canonical_xml(input));
  }
}
