#include "support/scene_fixture.h"

#include <catch2/catch.hpp>

namespace vecsym::test {

std::string svg_document(std::string_view body, std::string_view root_attributes) {
  std::string out =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
      "xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" ";
  out += root_attributes;
  out += ">";
  out += body;
  out += "</svg>";
  return out;
}

Document load_ok(std::string_view bytes) {
  auto loaded = load_document(bytes);
  INFO((loaded ? std::string() : loaded.error().message_));
  REQUIRE(loaded.ok());
  return *loaded;
}

Scene scan_svg(std::string_view body, const ScanOptions& options) {
  return scan(load_ok(svg_document(body)), options);
}

}  // namespace vecsym::test
