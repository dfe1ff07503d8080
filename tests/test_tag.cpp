// Tagging and clearing (extension/tag.h, extension/clear.h) with hand-made detections, so that the
// invariants of docs/design "SVG written back" are checked independently of detection quality.
#include <catch2/catch.hpp>

#include <map>

#include <set>

#include "clear.h"
#include "support/canonical.h"
#include "support/scene_fixture.h"
#include "svg_write.h"
#include "tag.h"
#include "vecsym/document.h"
#include "vecsym/report.h"

using namespace vecsym;
using vecsym::test::canonical_xml;

namespace {

const char* kBody = R"svg(
  <!-- leaves -->
  <g id="layer1" inkscape:groupmode="layer" inkscape:label="Layer 1">
    <path id="p1" d="M 0 0 L 10 0 L 10 10 Z" style="fill:#008000"/>
    <path id="p2" d="M 20 0 L 30 0 L 30 10 Z" transform="translate(0,1)"/>
    <path id="p3" d="M 40 0 L 50 0 L 50 10 Z"/>
    <rect id="r1" x="0" y="50" width="5" height="5"/>
    <path id="p4" d="M 60 0 L 70 0 L 70 10 Z"/>
    <path id="multi" d="M 0 80 L 5 80 L 5 85 Z M 20 80 L 25 80 L 25 85 Z"/>
    <text id="t1" x="0" y="100">words &amp; more</text>
  </g>
)svg";

/// An element made of whole nodes (all their subpaths), or of the given subpaths of one node.
Element element_of(const Scene& scene, const std::vector<std::string>& ids, std::size_t cls,
                   std::vector<int> subpaths = {}) {
  Element e;
  e.class_ = cls;
  Geom::OptRect box;
  for (const auto& id : ids) {
    for (std::size_t n = 0; n < scene.nodes_.size(); ++n) {
      if (scene.nodes_[n].id_ != id) continue;
      SourceRef ref;
      ref.node_ = n;
      for (const auto& c : scene.curves_)
        if (c.node_ == n && (subpaths.empty() || std::count(subpaths.begin(), subpaths.end(), c.subpath_))) {
          ref.subpaths_.push_back(c.subpath_);
          box.unionWith(c.path_.boundsFast());
        }
      e.sources_.push_back(ref);
    }
  }
  REQUIRE(box);
  e.bbox_ = *box;
  e.centroid_ = box->midpoint();
  return e;
}

Arrangement arrangement_of(const std::string& id, std::vector<std::size_t> elements,
                           const Elements& all) {
  Arrangement a;
  a.id_ = id;
  a.kind_ = ArrangementKind::kLinear;
  a.elements_ = elements;
  a.spacing_ = 20;
  Geom::Path path(all.elements_[elements.front()].centroid_);
  a.positions_.push_back(0);
  for (std::size_t k = 1; k < elements.size(); ++k) {
    path.appendNew<Geom::LineSegment>(all.elements_[elements[k]].centroid_);
    a.positions_.push_back(a.spacing_ * static_cast<double>(k));  // as stored, not re-measured
  }
  a.path_ = path;
  return a;
}

/// The hand-made findings for kBody: e1..e4 the triangles (class c1), e5, e6 the two subpaths of
/// `multi` (class c2); a1 = e1 e2 e3 (consecutive), a2 = e5 e6 (one path: tagged in place).
Detection findings(const Document& doc) {
  Detection d;
  d.scene_ = scan(doc);
  auto& els = d.elements_;
  for (const char* id : {"p1", "p2", "p3", "p4"}) els.elements_.push_back(element_of(d.scene_, {id}, 0));
  els.elements_.push_back(element_of(d.scene_, {"multi"}, 1, {0}));
  els.elements_.push_back(element_of(d.scene_, {"multi"}, 1, {1}));
  els.elements_[4].whole_subpaths_ = els.elements_[5].whole_subpaths_ = true;
  els.classes_ = {ElementClass{{0, 1, 2, 3}, 0}, ElementClass{{4, 5}, 4}};
  d.arrangements_ = {arrangement_of("a1", {0, 1, 2}, els), arrangement_of("a2", {4, 5}, els)};
  Symmetry r;
  r.type_ = SymmetryType::kReflection;
  r.axis_point_ = Point(35, 0);
  r.axis_direction_ = Point(0, 1);
  Symmetry rot;
  rot.type_ = SymmetryType::kRotation;
  rot.center_ = Point(5, 5);
  rot.angle_deg_ = 90;
  rot.order_ = 4;
  Symmetry t;
  t.type_ = SymmetryType::kTranslation;
  t.vector_ = Point(20, 0);
  d.symmetries_ = {r, rot, t};
  return d;
}

pugi::xml_node by_id(const pugi::xml_document& xml, const char* id) {
  return xml.find_node([&](pugi::xml_node n) { return std::string_view(n.attribute("id").value()) == id; });
}

/// Ids of drawn elements (path, rect, text, circle) in document order, outside the overlay.
std::vector<std::string> paint_order(const pugi::xml_document& xml) {
  std::vector<std::string> ids;
  std::vector<pugi::xml_node> stack{xml.document_element()};
  while (!stack.empty()) {
    auto n = stack.back();
    stack.pop_back();
    if (std::string_view(n.attribute("vecsym:role").value()) == "overlay") continue;
    std::string_view name = local_name(n);
    if (name == "path" || name == "rect" || name == "text" || name == "circle") ids.push_back(n.attribute("id").value());
    std::vector<pugi::xml_node> kids;
    for (auto c : n.children())
      if (c.type() == pugi::node_element) kids.push_back(c);
    stack.insert(stack.end(), kids.rbegin(), kids.rend());
  }
  return ids;
}

struct Tagged {
  std::string input, output;
  Document doc;
  TagSummary summary;
};

Tagged tag_text(const std::string& input, const TagOptions& options = {}) {
  Tagged t{input, {}, test::load_ok(input), {}};
  Detection d = findings(t.doc);
  t.summary = tag_document(t.doc.xml_mutable(), d, options);
  t.output = serialize_document(t.doc.xml());
  return t;
}

std::string cleared(const std::string& bytes) {
  Document doc = test::load_ok(bytes);
  clear_tagging(doc.xml_mutable());
  return serialize_document(doc.xml());
}

}  // namespace

TEST_CASE("elements become groups where paint order allows, tags in place elsewhere") {
  Tagged t = tag_text(test::svg_document(kBody));
  const auto& xml = t.doc.xml();
  for (const char* id : {"p1", "p2", "p3", "p4"}) {
    pugi::xml_node g = by_id(xml, id).parent();
    CHECK(std::string(g.attribute("vecsym:role").value()) == "element");
    CHECK(std::string(g.attribute("vecsym:class").value()) == "c1");
  }
  pugi::xml_node e1 = by_id(xml, "p1").parent();
  CHECK(std::string(e1.attribute("inkscape:label").value()) == "Element e1 · class c1");
  CHECK(std::string(e1.attribute("vecsym:element").value()) == "e1");
  CHECK(std::string(e1.attribute("vecsym:arrangement").value()) == "a1");
  pugi::xml_node a1 = e1.parent();
  CHECK(std::string(a1.attribute("vecsym:role").value()) == "arrangement");
  CHECK(std::string(a1.attribute("inkscape:label").value()) == "Arrangement a1 · 3 elements · spacing 20");
  CHECK(by_id(xml, "p3").parent().parent() == a1);
  // p4 is not in a1; the rect stays between groups.
  CHECK(by_id(xml, "p4").parent().parent() == by_id(xml, "layer1"));
  // Two elements in one path: tagged in place, path untouched otherwise.
  pugi::xml_node multi = by_id(xml, "multi");
  CHECK(std::string(multi.parent().attribute("id").value()) == "layer1");
  CHECK(std::string(multi.attribute("vecsym:element").value()) == "e5 e6");
  CHECK(std::string(multi.attribute("vecsym:class").value()) == "c2 c2");
  CHECK(std::string(multi.attribute("vecsym:arrangement").value()) == "a2 a2");
  CHECK(t.summary.element_groups_ == 4);
  CHECK(t.summary.elements_in_place_ == 2);
  CHECK(t.summary.arrangement_groups_ == 1);
}

TEST_CASE("tagging keeps paint order and every node") {
  Tagged t = tag_text(test::svg_document(kBody));
  Document before = test::load_ok(t.input);
  CHECK(paint_order(t.doc.xml()) == paint_order(before.xml()));
  CHECK(t.output.find("<!-- leaves -->") != std::string::npos);
  CHECK(t.output.find("words &amp; more") != std::string::npos);
  CHECK(t.output.find("style=\"fill:#008000\"") != std::string::npos);
  CHECK(t.output.find("transform=\"translate(0,1)\"") != std::string::npos);
}

TEST_CASE("the overlay is one locked layer, drawn last, items naming what they show") {
  Tagged t = tag_text(test::svg_document(kBody));
  pugi::xml_node root = t.doc.root();
  pugi::xml_node overlay = root.last_child();
  REQUIRE(overlay.type() == pugi::node_element);
  CHECK(std::string(overlay.attribute("vecsym:role").value()) == "overlay");
  CHECK(std::string(overlay.attribute("inkscape:groupmode").value()) == "layer");
  CHECK(std::string(overlay.attribute("sodipodi:insensitive").value()) == "true");
  CHECK(std::string(overlay.attribute("inkscape:label").value()) == "vecsym detections");
  std::multiset<std::string> shown;
  // Texts name no finding of their own: the order beside a rotation centre, an arrangement's
  // element numbers and caption.
  std::map<std::string, std::string> texts;
  for (auto item : overlay.children()) {
    if (std::string(item.name()) == "text") {
      texts[item.attribute("vecsym:shows").value()] += std::string(item.text().get()) + "|";
      continue;
    }
    shown.insert(item.attribute("vecsym:shows").value());
  }
  CHECK(shown == std::multiset<std::string>{"a1", "a2", "e1", "e2", "e3", "e4", "e5", "e6", "s1", "s2", "s3"});
  auto path = overlay.find_child_by_attribute("vecsym:shows", "a1");
  CHECK(std::string(path.attribute("vecsym:elements").value()) == "e1 e2 e3");
  CHECK(std::string(path.attribute("vecsym:positions").value()) == "0 20 40");
  CHECK(std::string(path.attribute("vecsym:spacing-rule").value()) == "constant");
  CHECK(std::string(path.attribute("d").value()) == path.attribute("vecsym:path").value());
  CHECK(std::string(path.attribute("style").value()).find("stroke-dasharray") != std::string::npos);
  auto mark = overlay.find_child_by_attribute("vecsym:shows", "e2");
  CHECK(std::string(mark.attribute("vecsym:position").value()) == "20");
  CHECK(std::string(mark.attribute("vecsym:sources").value()) == "p2:0");
  CHECK(std::string(mark.attribute("vecsym:frame").value()) == "0 1 0");
  auto e5 = overlay.find_child_by_attribute("vecsym:shows", "e5");
  CHECK(std::string(e5.attribute("vecsym:sources").value()) == "multi:0");
  // Colours per class: c1 and c2 differ.
  CHECK(std::string(mark.attribute("style").value()) != e5.attribute("style").value());
  auto axis = overlay.find_child_by_attribute("vecsym:shows", "s1");
  CHECK(std::string(axis.attribute("vecsym:type").value()) == "reflection");
  CHECK(std::string(axis.attribute("d").value()).rfind("M 35 ", 0) == 0);
  auto rot = overlay.find_child_by_attribute("vecsym:shows", "s2");
  CHECK(std::string(rot.attribute("vecsym:order").value()) == "4");
  CHECK(texts["s2"] == "\u00d74|");
  CHECK(texts["a1"] == "1|2|3|a1 \u00b7 3 elements \u00b7 spacing 20|");
}

TEST_CASE("ids are unique and never collide with existing ones") {
  std::string body = std::string(kBody) + R"(<path id="vecsym-e1" d="M 0 200 L 1 200"/><g id="vecsym-overlay"/>)";
  Tagged t = tag_text(test::svg_document(body));
  std::multiset<std::string> ids;
  std::vector<pugi::xml_node> stack{t.doc.root()};
  while (!stack.empty()) {
    auto n = stack.back();
    stack.pop_back();
    if (auto id = n.attribute("id")) ids.insert(id.value());
    for (auto c : n.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  for (const auto& id : ids) CHECK(ids.count(id) == 1);
  CHECK(std::string(by_id(t.doc.xml(), "p1").parent().attribute("id").value()) == "vecsym-e1-2");
}

TEST_CASE("clear gives back the input after canonicalisation, byte for byte here") {
  for (std::string input : {test::svg_document(kBody),
                            // no inkscape/sodipodi declarations: tagging declares them, clear removes them
                            std::string("<svg xmlns=\"http://www.w3.org/2000/svg\">\n  <path id=\"p1\" d=\"M 0 0 L 10 0 L 10 10 Z\"/>\n"
                                        "  <path id=\"p2\" d=\"M 20 0 L 30 0 L 30 10 Z\"/>\n  <path id=\"p3\" d=\"M 40 0 L 50 0 L 50 10 Z\"/>\n"
                                        "  <rect id=\"r1\" x=\"0\" y=\"50\" width=\"5\" height=\"5\"/>\n  <path id=\"p4\" d=\"M 60 0 L 70 0 L 70 10 Z\"/>\n"
                                        "  <path id=\"multi\" d=\"M 0 80 L 5 80 L 5 85 Z M 20 80 L 25 80 L 25 85 Z\"/>\n</svg>\n")}) {
    Tagged t = tag_text(input);
    REQUIRE(t.output != serialize_document(test::load_ok(input).xml()));
    std::string back = cleared(t.output);
    CHECK(canonical_xml(back) == canonical_xml(input));
    CHECK(back == serialize_document(test::load_ok(input).xml()));
    CHECK(back.find("vecsym") == std::string::npos);
  }
}

TEST_CASE("clear declares nothing it did not remove: inkscape and sodipodi added by tagging go again") {
  std::string input = "<svg xmlns=\"http://www.w3.org/2000/svg\"><path id=\"p1\" d=\"M 0 0 L 10 0 L 10 10 Z\"/>"
                      "<path id=\"p2\" d=\"M 20 0 L 30 0 L 30 10 Z\"/><path id=\"p3\" d=\"M 40 0 L 50 0 L 50 10 Z\"/>"
                      "<path id=\"p4\" d=\"M 60 0 L 70 0 L 70 10 Z\"/><path id=\"multi\" d=\"M 0 80 L 5 80 Z M 20 80 L 25 80 Z\"/></svg>";
  Tagged t = tag_text(input);
  CHECK(t.output.find("xmlns:inkscape=") != std::string::npos);
  std::string back = cleared(t.output);
  CHECK(back.find("xmlns:inkscape") == std::string::npos);
  CHECK(back.find("xmlns:sodipodi") == std::string::npos);
}

TEST_CASE("re-running replaces the earlier tagging, groups never nest deeper") {
  Tagged first = tag_text(test::svg_document(kBody));
  Document again = test::load_ok(first.output);
  ClearResult c = clear_tagging(again.xml_mutable());
  CHECK(c.changed_);
  Detection d = findings(again);
  tag_document(again.xml_mutable(), d);
  CHECK(serialize_document(again.xml()) == first.output);
}

TEST_CASE("nothing found leaves the document untouched") {
  Document doc = test::load_ok(test::svg_document(kBody));
  std::string before = serialize_document(doc.xml());
  Detection d;
  d.scene_ = scan(doc);
  TagSummary s = tag_document(doc.xml_mutable(), d);
  CHECK_FALSE(s.changed_);
  CHECK(serialize_document(doc.xml()) == before);
  ClearResult c = clear_tagging(doc.xml_mutable());
  CHECK_FALSE(c.changed_);
}

TEST_CASE("interleaved nodes are not grouped") {
  Document doc = test::load_ok(test::svg_document(kBody));
  Detection d = findings(doc);
  // e1 = p1 + p3 (p2 lies between them): wrapping would lift p3 under p2.
  d.elements_.elements_[0] = element_of(d.scene_, {"p1", "p3"}, 0);
  d.elements_.elements_.erase(d.elements_.elements_.begin() + 2);
  d.elements_.classes_ = {ElementClass{{0, 1, 2}, 0}, ElementClass{{3, 4}, 3}};
  d.arrangements_.clear();
  tag_document(doc.xml_mutable(), d);
  CHECK(std::string(by_id(doc.xml(), "p1").parent().attribute("id").value()) == "layer1");
  CHECK(std::string(by_id(doc.xml(), "p3").attribute("vecsym:element").value()) == "e1");
  CHECK(std::string(by_id(doc.xml(), "p2").parent().attribute("vecsym:role").value()) == "element");
}

TEST_CASE("style sheets with structural selectors switch grouping off") {
  std::string body = std::string("<style>g > path { stroke: red }</style>") + kBody;
  Tagged t = tag_text(test::svg_document(body));
  CHECK(t.summary.element_groups_ == 0);
  CHECK(std::string(by_id(t.doc.xml(), "p1").attribute("vecsym:element").value()) == "e1");
  CHECK(canonical_xml(cleared(t.output)) == canonical_xml(t.input));
  Document plain = test::load_ok(test::svg_document("<style>.leaf { fill: green } #p1 { stroke: red }</style>"));
  CHECK_FALSE(styles_depend_on_structure(plain.root()));
}

TEST_CASE("prefixed SVG roots get prefixed new elements") {
  std::string input = "<svg:svg xmlns:svg=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\">"
                      "<svg:path id=\"p1\" d=\"M 0 0 L 10 0 L 10 10 Z\"/><svg:path id=\"p2\" d=\"M 20 0 L 30 0 L 30 10 Z\"/>"
                      "<svg:path id=\"p3\" d=\"M 40 0 L 50 0 L 50 10 Z\"/><svg:path id=\"p4\" d=\"M 60 0 L 70 0 L 70 10 Z\"/>"
                      "<svg:path id=\"multi\" d=\"M 0 80 L 5 80 Z M 20 80 L 25 80 Z\"/></svg:svg>";
  Tagged t = tag_text(input);
  CHECK(std::string(by_id(t.doc.xml(), "p1").parent().name()) == "svg:g");
  CHECK(std::string(t.doc.root().last_child().name()) == "svg:g");
  CHECK(canonical_xml(cleared(t.output)) == canonical_xml(input));
}

TEST_CASE("clear pushes a transform given to a vecsym group down, keeps groups a person styled") {
  Tagged t = tag_text(test::svg_document(kBody));
  Document doc = test::load_ok(t.output);
  by_id(doc.xml(), "p2").parent().append_attribute("transform").set_value("translate(5,0)");
  by_id(doc.xml(), "p3").parent().append_attribute("style").set_value("opacity:0.5");
  std::string p3_group = by_id(doc.xml(), "p3").parent().attribute("id").value();
  clear_tagging(doc.xml_mutable());
  CHECK(std::string(by_id(doc.xml(), "p2").attribute("transform").value()) == "translate(5,0) translate(0,1)");
  pugi::xml_node kept = by_id(doc.xml(), p3_group.c_str());
  REQUIRE(kept);
  CHECK(std::string(kept.attribute("style").value()) == "opacity:0.5");
  CHECK_FALSE(kept.attribute("vecsym:role"));
}

TEST_CASE("a selection of vecsym groups carries over to their contents") {
  Tagged t = tag_text(test::svg_document(kBody));
  Document doc = test::load_ok(t.output);
  std::string a1 = by_id(doc.xml(), "p1").parent().parent().attribute("id").value();
  std::string e4 = by_id(doc.xml(), "p4").parent().attribute("id").value();
  ClearResult c = clear_tagging(doc.xml_mutable());
  CHECK(carry_selection({a1, "multi", e4, "vecsym-overlay", "vecsym-s1"}, c) ==
        std::vector<std::string>{"p1", "p2", "p3", "multi", "p4"});
}

TEST_CASE("nodes without ids get one for the record and lose it on clear") {
  std::string input = test::svg_document(R"(<path d="M 0 0 L 10 0 L 10 10 Z"/><path id="p2" d="M 20 0 L 30 0 L 30 10 Z"/>)");
  Document doc = test::load_ok(input);
  Detection d;
  d.scene_ = scan(doc);
  REQUIRE(d.scene_.nodes_.size() == 2);
  for (std::size_t n = 0; n < 2; ++n) {
    Element e;
    e.sources_ = {SourceRef{n, {0}}};
    e.bbox_ = Geom::Rect(Point(0, 0), Point(1, 1));
    d.elements_.elements_.push_back(e);
  }
  d.elements_.classes_ = {ElementClass{{0, 1}, 0}};
  tag_document(doc.xml_mutable(), d);
  std::string tagged = serialize_document(doc.xml());
  CHECK(tagged.find("vecsym:sources=\"vecsym-path:0\"") != std::string::npos);
  CHECK(canonical_xml(cleared(tagged)) == canonical_xml(input));
}
