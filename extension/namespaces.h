#pragma once
/// XML namespace prefixes as a writer needs them. pugixml does not resolve namespaces, so the
/// writer looks up which prefix the document binds to a URI (Inkscape's own files use
/// `inkscape:`/`sodipodi:`, but any prefix is legal) and declares one on the root when missing.
#include <optional>
#include <string>
#include <string_view>

#include <pugixml.hpp>

namespace vecsym {

constexpr const char* kSodipodiNamespace = "http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd";

/// The prefix `element` itself declares for `uri` (`xmlns:p="uri"`), or nullopt.
std::optional<std::string> declared_prefix(pugi::xml_node element, std::string_view uri);

/// The prefix bound to `uri` on `root`; when there is none, declares `preferred` (or
/// `preferred` plus a number if that prefix is bound to another URI) and sets `*added`.
std::string ensure_prefix(pugi::xml_node root, std::string_view uri, std::string_view preferred,
                          bool* added);

/// `prefix:local`, or `local` when the prefix is empty.
std::string qualify(std::string_view prefix, std::string_view local);

/// The prefix of the root element's name ("svg" for `<svg:svg>`, "" for `<svg>`): new SVG
/// elements are named the same way.
std::string element_prefix(pugi::xml_node root);

}  // namespace vecsym
