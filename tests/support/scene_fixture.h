#pragma once
/// Test helpers for the document and scene stages: documents from literal SVG text.
#include <string>
#include <string_view>

#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym::test {

/// `body` wrapped in an `<svg>` root with the SVG, XLink, Inkscape and Sodipodi namespaces.
std::string svg_document(std::string_view body, std::string_view root_attributes = "");

/// Load (REQUIRE that it loads) and scan.
Scene scan_svg(std::string_view body, const ScanOptions& options = {});

/// Load a whole document; REQUIRE that it loads.
Document load_ok(std::string_view bytes);

}  // namespace vecsym::test
