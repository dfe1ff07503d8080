// The Inkscape descriptors in inx/: schema-valid, ids Inkscape accepts as action names, and every
// parameter one that the command they run understands (an unknown one would be silently ignored).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>

#include <pugixml.hpp>

#include "support/process.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kSchema = "/usr/share/inkscape/extensions/inkscape.extension.rng";

std::vector<fs::path> descriptors() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(VECSYM_SOURCE_DIR) / "inx"))
    if (e.path().extension() == ".inx") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

using vecsym::testing::capture;

/// Parameters Inkscape passes as --name=value: every <param> except notebooks.
std::vector<pugi::xml_node> params(const pugi::xml_document& doc) {
  std::vector<pugi::xml_node> out;
  for (auto x : doc.select_nodes("//param"))
    if (std::string_view(x.node().attribute("type").value()) != "notebook") out.push_back(x.node());
  return out;
}

}  // namespace

TEST_CASE("the descriptors exist: detect and clear at least") {
  std::set<std::string> ids;
  for (const auto& p : descriptors()) {
    pugi::xml_document doc;
    REQUIRE(doc.load_file(p.c_str()));
    ids.insert(doc.child("inkscape-extension").child_value("id"));
  }
  CHECK(ids.count("org.vecsym.detect"));
  CHECK(ids.count("org.vecsym.clear"));
}

TEST_CASE("every .inx validates against Inkscape's schema") {
  if (!fs::exists(kSchema)) FAIL("Inkscape's schema is missing: install inkscape");
  for (const auto& p : descriptors()) {
    INFO(p);
    std::string cmd = "xmllint --noout --relaxng " + std::string(kSchema) + " '" + p.string() + "'";
    INFO(capture(cmd + " 2>&1"));
    CHECK(std::system((cmd + " >/dev/null 2>&1").c_str()) == 0);
  }
}

TEST_CASE("ids, menu, command and parameters fit the executable") {
  const std::regex id_chars("[a-z0-9.-]+");
  for (const auto& p : descriptors()) {
    INFO(p);
    pugi::xml_document doc;
    REQUIRE(doc.load_file(p.c_str()));
    auto ext = doc.child("inkscape-extension");
    std::string id = ext.child_value("id");
    CHECK(std::regex_match(id, id_chars));
    CHECK(id.rfind("org.vecsym.", 0) == 0);
    CHECK(std::string(ext.child("effect").child("effects-menu").child("submenu").attribute("name").value()) ==
          "Symmetry & Arrangements");
    auto command = ext.child("script").child("command");
    CHECK(std::string(command.attribute("location").value()) == "inx");
    CHECK(std::string(command.child_value()) == "vecsym");
    CHECK_FALSE(command.attribute("interpreter"));

    // The hidden parameter names the subcommand.
    auto hidden = doc.select_node("//param[@name='command']").node();
    REQUIRE(hidden);
    CHECK(std::string(hidden.attribute("gui-hidden").value()) == "true");
    std::string subcommand = hidden.child_value();
    CHECK(id == "org.vecsym." + subcommand);
    std::string help = capture(std::string("'") + VECSYM_EXE + "' " + subcommand + " --help");
    REQUIRE(help.find("Usage:") != std::string::npos);
    // A Help tab in plain words.
    CHECK(doc.select_node("//page[@name='help']/label"));
    for (auto param : params(doc)) {
      std::string name = param.attribute("name").value();
      if (name == "command") continue;
      INFO(name);
      CHECK(help.find("--" + name + " ") != std::string::npos);
    }
  }
}

TEST_CASE("detect's defaults in the .inx are the executable's defaults") {
  pugi::xml_document doc;
  REQUIRE(doc.load_file((fs::path(VECSYM_SOURCE_DIR) / "inx" / "vecsym_detect.inx").c_str()));
  std::string help = capture(std::string("'") + VECSYM_EXE + "' detect --help");
  for (auto param : params(doc)) {
    std::string name = param.attribute("name").value(), type = param.attribute("type").value();
    if (name == "command" || type == "color" || type == "path") continue;
    INFO(name);
    auto at = help.find("--" + name + " ");
    REQUIRE(at != std::string::npos);
    std::string line = help.substr(at, help.find('\n', at) - at);
    auto d = line.find("(default: ");
    REQUIRE(d != std::string::npos);
    std::string value = line.substr(d + 10, line.find(')', d) - d - 10);
    if (type == "float") CHECK(std::stod(value) == Approx(std::stod(param.child_value())));
    else CHECK(value == param.child_value());
  }
}
