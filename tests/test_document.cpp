/// load_document, Document::clone, local_name: the hostile-input catalogue for
/// the loader (empty, garbage, truncated, not SVG, prefixed root, BOM, encodings, entities).
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "support/scene_fixture.h"
#include "vecsym/document.h"

using namespace vecsym;

namespace {

Error load_error(std::string_view bytes, const LoadOptions& options = {}) {
  auto loaded = load_document(bytes, options);
  REQUIRE_FALSE(loaded.ok());
  CHECK_FALSE(loaded.error().message_.empty());
  return loaded.error();
}

std::string serialize(const Document& document) {
  std::ostringstream out;
  document.xml().save(out, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
  return out.str();
}

}  // namespace

TEST_CASE("a plain SVG document loads") {
  auto loaded = load_document("<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0L1 1'/></svg>");
  REQUIRE(loaded.ok());
  CHECK(std::string(loaded->root().name()) == "svg");
  CHECK(std::string(loaded->root().first_child().name()) == "path");
}

TEST_CASE("empty and whitespace-only input is an error") {
  CHECK(load_error("").message_ == "empty document");
  CHECK(load_error(" \n\t\r\n").message_ == "empty document");
  CHECK(load_error("\xEF\xBB\xBF").message_ == "empty document");
}

TEST_CASE("binary garbage is an error, not a crash") {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage.push_back(static_cast<char>((i * 7919 + 13) % 256));
  load_error(garbage);
  load_error(std::string("\0\0\0\0", 4));
  load_error("not xml at all");
}

TEST_CASE("truncated XML reports where it ends") {
  const std::string doc = "<svg xmlns='http://www.w3.org/2000/svg'>\n  <g>\n    <path d='M0 0";
  const Error e = load_error(doc);
  CHECK(e.line_ == 3);
  CHECK(e.column_ >= 1);
  load_error("<svg xmlns='http://www.w3.org/2000/svg'><g></svg>");
  load_error("<svg");
}

TEST_CASE("error positions are 1-based line and column") {
  // The bad character '<' inside the attribute value sits on line 2.
  const Error e = load_error("<svg xmlns='http://www.w3.org/2000/svg'>\n<path d='M0 0'/><g <></svg>");
  CHECK(e.line_ == 2);
  CHECK(e.column_ > 1);
  CHECK(e.column_ < 30);
}

TEST_CASE("a root that is not svg is an error naming it") {
  const Error e = load_error("<?xml version='1.0'?>\n<html><body/></html>");
  CHECK(e.message_.find("html") != std::string::npos);
  CHECK(e.line_ == 2);
  CHECK(e.column_ == 1);
  load_error("<svgx/>");
  load_error("<foo:svgx xmlns:foo='x'/>");
}

TEST_CASE("prefixed svg:svg roots load") {
  auto loaded = load_document(
      "<svg:svg xmlns:svg='http://www.w3.org/2000/svg'><svg:rect width='1' height='1'/></svg:svg>");
  REQUIRE(loaded.ok());
  CHECK(local_name(loaded->root()) == "svg");
  CHECK(local_name(loaded->root().first_child()) == "rect");
}

TEST_CASE("local_name strips the prefix") {
  pugi::xml_document doc;
  doc.load_string("<a:b><c/><sodipodi:namedview/></a:b>");
  CHECK(local_name(doc.document_element()) == "b");
  CHECK(local_name(doc.document_element().first_child()) == "c");
  CHECK(local_name(doc.document_element().last_child()) == "namedview");
  CHECK(local_name(pugi::xml_node()) == "");
}

TEST_CASE("a UTF-8 byte order mark is accepted and not counted in columns") {
  auto loaded = load_document("\xEF\xBB\xBF<svg xmlns='http://www.w3.org/2000/svg'/>");
  REQUIRE(loaded.ok());
  const Error e = load_error("\xEF\xBB\xBF<svg <");
  CHECK(e.line_ == 1);
  const Error plain = load_error("<svg <");
  CHECK(e.column_ == plain.column_);
}

TEST_CASE("UTF-16 with a BOM loads") {
  const std::string ascii = "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 L 5 5'/></svg>";
  std::string utf16 = "\xFF\xFE";
  for (char c : ascii) {
    utf16.push_back(c);
    utf16.push_back('\0');
  }
  auto loaded = load_document(utf16);
  REQUIRE(loaded.ok());
  CHECK(std::string(loaded->root().first_child().attribute("d").value()) == "M0 0 L 5 5");
}

TEST_CASE("bytes that are not UTF-8 are an error naming the offset, unless the encoding is declared") {
  const std::string body =
      "<svg xmlns='http://www.w3.org/2000/svg'><title>caf\xE9 \xFF\xFE\x80</title>"
      "<path id='p\xC3' d='M0 0 L 1 1'/></svg>";
  const Error e = load_error(body);
  CHECK(e.message_.rfind("invalid UTF-8 at byte offset 50:", 0) == 0);
  CHECK(e.line_ == 1);
  auto latin1 = load_document("<?xml version='1.0' encoding='ISO-8859-1'?>" + body);
  REQUIRE(latin1.ok());
  CHECK(std::string(latin1->root().child("title").text().get()) == "caf\xC3\xA9 \xC3\xBF\xC3\xBE\xC2\x80");
  CHECK(scan(*latin1).curves_.size() == 1);
  CHECK(load_document("<svg xmlns='http://www.w3.org/2000/svg'><title>caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x8D\x83</title></svg>").ok());
}

TEST_CASE("a billion-laughs DOCTYPE stays harmless") {
  std::string doc = "<?xml version='1.0'?>\n<!DOCTYPE svg [\n<!ENTITY lol0 'lol'>\n";
  for (int i = 1; i < 10; ++i) {
    doc += "<!ENTITY lol" + std::to_string(i) + " '";
    for (int k = 0; k < 10; ++k) doc += "&lol" + std::to_string(i - 1) + ";";
    doc += "'>\n";
  }
  doc += "]>\n<svg xmlns='http://www.w3.org/2000/svg'><title>&lol9;</title><path d='M0 0 L 1 1'/></svg>";
  auto loaded = load_document(doc);
  REQUIRE(loaded.ok());
  // The entity is not expanded: the title holds the reference text itself.
  const std::string title = loaded->root().child("title").text().get();
  CHECK(title == "&lol9;");
  CHECK(serialize(*loaded).size() < 2 * doc.size());
}

TEST_CASE("external entities are never fetched") {
  const std::string doc =
      "<?xml version='1.0'?><!DOCTYPE svg [<!ENTITY xxe SYSTEM 'file:///etc/passwd'>]>"
      "<svg xmlns='http://www.w3.org/2000/svg'><title>&xxe;</title></svg>";
  auto loaded = load_document(doc);
  REQUIRE(loaded.ok());
  CHECK(std::string(loaded->root().child("title").text().get()) == "&xxe;");
}

TEST_CASE("the document round-trips: comments, PIs, doctype, whitespace") {
  const std::string doc =
      "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" \"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">"
      "<?xml-stylesheet href=\"a.css\"?><!-- c1 --><svg xmlns=\"http://www.w3.org/2000/svg\">\n  <!-- c2 -->\n"
      "  <g>\n    <path d=\"M0 0\"/>\n  </g>\n</svg>";
  CHECK(serialize(test::load_ok(doc)) == doc);
}

TEST_CASE("the size limit applies") {
  const std::string doc = "<svg xmlns='http://www.w3.org/2000/svg'/>";
  LoadOptions options;
  options.max_bytes_ = doc.size() - 1;
  CHECK(load_error(doc, options).message_.find("limit") != std::string::npos);
  options.max_bytes_ = doc.size();
  CHECK(load_document(doc, options).ok());
}

TEST_CASE("clone is deep") {
  Document original = test::load_ok("<svg xmlns='http://www.w3.org/2000/svg'><path id='a' d='M0 0'/></svg>");
  Document copy = original.clone();
  copy.xml_mutable().document_element().first_child().attribute("id").set_value("changed");
  CHECK(std::string(original.root().first_child().attribute("id").value()) == "a");
  CHECK(std::string(copy.root().first_child().attribute("id").value()) == "changed");
}

TEST_CASE("10,000 nested groups load, clone and serialize") {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\">";
  for (int i = 0; i < 10000; ++i) doc += "<g>";
  doc += "<path d=\"M0 0 L 1 1\"/>";
  for (int i = 0; i < 10000; ++i) doc += "</g>";
  doc += "</svg>";
  Document loaded = test::load_ok(doc);
  Document copy = loaded.clone();
  const bool same = serialize(copy) == doc;  // not CHECK(a == b): the failure text would be 100 kB
  CHECK(same);
}
